#!/usr/bin/env bash
# optimize_under_theta.sh OFFLINE THETA: the smoke grid optimised under a θ file's controller
# (kw optimize --theta): the table's settings carry the file's whole controller block and its
# gains as the start θ, and a resume under another controller is refused.
set -euo pipefail
offline="$1" theta="$2"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$offline" optimize --grid smoke --theta "$theta" --threads 1 --out "$work/t.json" >/dev/null 2>&1
python3 - "$work/t.json" "$theta" <<'PY'
import json, sys
table, theta = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))
settings, block = table["settings"], theta["controller"]
for key, value in block.items():
    assert settings.get(key) == value, f"settings[{key!r}] = {settings.get(key)!r}, want {value!r}"
names = sorted(theta["theta"])  # Theta's order is not the names' order: compare as a set
start = settings["start_theta"]
assert len(start) == 10, start
assert sorted(start) == sorted(theta["theta"][n] for n in names), (start, theta["theta"])
print("table under the θ file's controller:", {k: settings[k] for k in block})
PY
# the checkpoint was made under the file's controller: resuming under the legacy one is refused
if "$offline" optimize --grid smoke --threads 1 --out "$work/t.json" --resume >"$work/err" 2>&1; then
  echo "FAIL: a resume under another controller was accepted" >&2
  exit 1
fi
grep -q -i 'settings\|checkpoint' "$work/err" || { cat "$work/err" >&2; exit 1; }
echo "resume under another controller refused: $(head -c 200 "$work/err")"
