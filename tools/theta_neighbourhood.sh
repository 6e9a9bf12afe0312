#!/usr/bin/env bash
# Is a θ's robustness-suite count a peak or a plateau? (docs/walking.md, "The shipped default")
# Each of the ten gains of the θ file F scaled by each FACTOR in turn (default 0.8 and 1.25), one
# at a time, each variant through `./kw robustness --json`: one line per variant, "gain xFACTOR:
# walked/cases, max push N forward/back/left/right", then the count's mean, min and max over the
# variants. Extra arguments go to every run (e.g. --reference FILE, --threads 1).
# usage: tools/theta_neighbourhood.sh F [--factors 0.8,1.25] [robustness options...]
set -euo pipefail
cd "$(dirname "$0")/.."
[ $# -ge 1 ] || { echo "usage: $0 THETA_FILE [--factors A,B] [robustness options...]" >&2; exit 2; }
theta=$1
shift
factors=0.8,1.25
if [ "${1:-}" = --factors ]; then
  factors=$2
  shift 2
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
gains=$(python3 -c "import json, sys; print(' '.join(sorted(json.load(open(sys.argv[1]))['theta'])))" "$theta")
for g in $gains; do
  for f in ${factors//,/ }; do
    python3 -c "
import json, sys
j = json.load(open(sys.argv[1]))
j['theta'][sys.argv[2]] *= float(sys.argv[3])
json.dump(j, open(sys.argv[4], 'w'))" "$theta" "$g" "$f" "$work/theta.json"
    ./kw robustness --theta "$work/theta.json" "$@" --json | python3 -c "
import json, sys
d = json.loads(sys.stdin.read().strip().splitlines()[-1])
p = d['max_push_N']
print('$g x$f:', f\"{d['walked']}/{d['cases']},\", '/'.join(str(round(p[k])) for k in ('forward', 'back', 'left', 'right')), 'N')"
  done
done | tee "$work/lines.txt"
python3 -c "
import sys
n = [int(l.split()[2].split('/')[0]) for l in open(sys.argv[1])]
print(f'{len(n)} variants: walked mean {sum(n) / len(n):.1f}, min {min(n)}, max {max(n)}')" "$work/lines.txt"
