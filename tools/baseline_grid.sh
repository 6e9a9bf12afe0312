#!/usr/bin/env bash
# The baseline θ on the 45 modulated references of the paper's grid (docs/design.md §7): one line
# per point, "P_x P_y P_z fell seconds E", from `./kw walk --P ... --json` (the 20 s evaluation),
# modulating the surging walk the baseline θ was tuned on (data/base_walk_surging.bvh).
set -euo pipefail
cd "$(dirname "$0")/.."
for x in 0 0.1 0.2; do
  for y in 0 -0.1 -0.2; do
    for z in -0.2 -0.1 0 0.1 0.2; do
      ./kw walk --baseline --reference data/base_walk_surging.bvh --P "$x,$y,$z" --json | python3 -c "
import json, sys
d = json.loads(sys.stdin.read().strip().splitlines()[-1])
print('$x $y $z', 'fell' if d['fell'] else 'walks', round(d['seconds'], 2), round(d['E'], 1))"
    done
  done
done
