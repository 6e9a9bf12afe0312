#!/usr/bin/env bash
# The loaded-leg research options side by side on the robustness suite (docs/walking.md, "Loaded
# legs"): one line per configuration, "θ options : walked/cases, max push forward/back/left/right
# N, p99 torque N m", from `./kw robustness --json`. Extra arguments go to every run (e.g.
# --threads 1). KW=path/to/kinectwalker-offline (robustness is the offline program's) skips
# ./kw's rebuild.
set -euo pipefail
cd "$(dirname "$0")/.."
KW=${KW:-./kw}
# the configurations were measured before the plausible walk became data/base_walk.bvh: those
# without a reference of their own walk the surging walk they were measured on
surging="--reference data/base_walk_surging.bvh"
plausible="--reference data/base_walk.bvh --controller mended"
configs=(
  "baseline|$surging"
  "baseline|$plausible"
  "baseline|$plausible --compliance 2,2,0.5"
  "baseline|$plausible --compliance 5,5,20"
  "baseline|$plausible --compliance 0.5,0.5,0.2,0.05,swing"
  "baseline|$plausible --stance-height 1"
  "baseline|$plausible --flat-stance-foot"
  "data/theta/robust.json|$surging"
  "data/theta/robust.json|$surging --flat-stance-foot"
  "data/theta/robust.json|$surging --compliance 10,10,20"
  "data/theta/robust.json|$surging --stance-height 1"
  "data/theta/robust.json|$surging --hold-swing-hip"
)
configs+=(
  "data/theta/robust_flat_suite.json|$surging"
  "data/theta/robust_flat_suite.json|$surging --compliance 1,1,1,0.05,swing"
  "data/theta/robust_flat_suite.json|$surging --compliance 0.5,0.5,0.5,0.05,swing"
  "data/theta/robust_flat_suite.json|$surging --compliance 0.5,0.5,0.5,0.05,swing:0.05"
  "data/theta/robust_trailing_leg.json|$surging"
  "data/theta/trailing_leg_heel_rise.json|$surging"
  "data/theta/robust_trailing_leg.json|--reference data/base_walk.bvh"
  "data/theta/plausible_trailing_leg.json|--reference data/base_walk.bvh"
  "data/theta/trailing_leg_heel_rise.json|$surging --compliance 0.5,0.5,0.5,0.05,swing,before:0.01"
  "data/theta/landing_leg_yields.json|$surging"
  "data/theta/default_surging_walk.json|$surging"
)
for c in "${configs[@]}"; do
  theta=${c%%|*}
  opts=${c#*|}
  targ=$([ "$theta" = baseline ] && echo "--baseline" || echo "--theta $theta")
  $KW robustness $targ $opts "$@" --json | python3 -c "
import json, sys
d = json.loads(sys.stdin.read().strip().splitlines()[-1])
p = d['max_push_N']
print('$theta', '$opts' or '(defaults)', ':', f\"{d['walked']}/{d['cases']}\",
      f\"push {p['forward']:.0f}/{p['back']:.0f}/{p['left']:.0f}/{p['right']:.0f} N\",
      f\"p99 {d['p99_torque_nm']:.0f} N m\")"
done
