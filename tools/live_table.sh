#!/usr/bin/env bash
# The live loop on every performance: the project's own (data/performances) and the real Kinect v2
# recordings beside the checkout (../shared/data/kinect2), one markdown row each, from
# `./kw play --input FILE --fast --json` with the baseline θ, or with --params TABLE if given.
set -euo pipefail
cd "$(dirname "$0")/.."
controller=(--baseline)
[ $# -ge 2 ] && [ "$1" = "--params" ] && controller=(--params "$2")
files=(data/performances/*.csv)
[ -d ../shared/data/kinect2 ] && files+=(../shared/data/kinect2/labanotation/*.csv ../shared/data/kinect2/keraal/*.txt)
echo "| performance | seconds | falls | upper-body error ° | pelvis offset error m | P_max (x, y, z) m | frames reused | latency p99 ms | real-time factor |"
echo "|---|---|---|---|---|---|---|---|---|"
for f in "${files[@]}"; do
  ./kw play --input "$f" "${controller[@]}" --fast --json | tail -n 1 | python3 -c "
import json, sys
d = json.load(sys.stdin)
p = ', '.join('%.3f' % v for v in d['P_max'])
print('| %s | %.1f | %d | %.1f | %.3f | %s | %d | %.3f | %.1f |' % ('$(basename "$f")', d['seconds'], d['falls'],
      d['upper_body_error_deg'], d['pelvis_offset_error_m'], p, d['input_frames_reused'], d['latency_ms_p99'], d['realtime_factor']))"
done
