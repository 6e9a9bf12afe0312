#!/usr/bin/env bash
# The live loop on every performance: the project's own (data/performances) and the real Kinect v2
# recordings beside the checkout (../shared/data/kinect2), one markdown row each, from
# `./kw play --input FILE --fast --json` with play's default controller, or with --params TABLE,
# --theta FILE or --baseline if given; --copy LIST and --reference FILE are passed on
# (docs/live.md). The last line sums the falls.
#   tools/live_table.sh [--params TABLE | --theta FILE | --baseline] [--copy trunk,arms,knees|none] [--reference FILE]
set -euo pipefail
cd "$(dirname "$0")/.."
controller=()
extra=()
reference=()
while [ $# -gt 0 ]; do
  case "$1" in
    --params) controller=(--params "$2"); shift 2 ;;
    --theta) controller=(--theta "$2"); shift 2 ;;
    --baseline) controller=(--baseline); shift ;;
    --copy) extra+=(--copy "$2"); shift 2 ;;
    --reference) reference=(--reference "$2"); shift 2 ;;
    *) echo "usage: $0 [--params TABLE | --theta FILE | --baseline] [--copy LIST] [--reference FILE]" >&2; exit 2 ;;
  esac
done
files=(data/performances/*.csv)
[ -d ../shared/data/kinect2 ] && files+=(../shared/data/kinect2/labanotation/*.csv ../shared/data/kinect2/keraal/*.txt)
echo "| performance | seconds | falls | upper-body error ° | pelvis offset error m | P_max (x, y, z) m | frames reused | latency p99 ms | real-time factor |"
echo "|---|---|---|---|---|---|---|---|---|"
total=0
for f in "${files[@]}"; do
  row=$(./kw play --input "$f" ${controller[@]+"${controller[@]}"} ${reference[@]+"${reference[@]}"} ${extra[@]+"${extra[@]}"} --fast --json | tail -n 1 | python3 -c "
import json, sys
d = json.load(sys.stdin)
p = ', '.join('%.3f' % v for v in d['P_max'])
print('%d | %s | %.1f | %d | %.1f | %.3f | %s | %d | %.3f | %.1f |' % (d['falls'], '$(basename "$f")', d['seconds'], d['falls'],
      d['upper_body_error_deg'], d['pelvis_offset_error_m'], p, d['input_frames_reused'], d['latency_ms_p99'], d['realtime_factor']))")
  total=$((total + ${row%% |*}))
  echo "| ${row#* | }"
done
echo "falls in all: $total (${#files[@]} performances)"
