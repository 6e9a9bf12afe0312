#!/usr/bin/env bash
# The feed-forward mends one at a time and together (docs/walking.md, "The feed-forward
# mended"): per controller, a 20 s walk with the baseline θ and with every feedback gain zero,
# "controller feedback fall_s peak_floor_force_bw airborne_% peak_torque_nm", from
# `./kw walk --baseline --seconds 20 --controller C [--zero-feedback] --json`. Extra arguments go to every
# walk (e.g. --reference FILE, --kt 20); without --reference, the surging walk the baseline θ was
# tuned on (data/base_walk_surging.bvh, the base walk when these figures were measured).
set -euo pipefail
cd "$(dirname "$0")/.."
[[ " $* " == *" --reference "* ]] || set -- --reference data/base_walk_surging.bvh "$@"
for c in legacy first_frame_rates stance_foot_weight extension_rates start_on_floor mended; do
  for z in "" --zero-feedback; do
    ./kw walk --baseline --seconds 20 --controller "$c" $z "$@" --json | python3 -c "
import json, sys
d = json.loads(sys.stdin.read().strip().splitlines()[-1])
fall = round(d['fall_time_s'], 2) if d['fell'] else 'walks'
print('$c', 'zero' if '$z' else 'baseline', fall, round(d['peak_floor_force_bw'], 2),
      round(100 * d['airborne_share'], 1), round(d['peak_torque_nm']))"
  done
done
