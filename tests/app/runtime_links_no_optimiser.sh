#!/usr/bin/env bash
# runtime_links_no_optimiser.sh RUNTIME OFFLINE: the runtime program links neither MPI (no
# libmpi among its shared libraries) nor the optimiser (none of kw_optimize's CMA-ES or grid
# symbols), while the offline program does have them (so the symbol check can fail).
set -euo pipefail
runtime="$1" offline="$2"
optimiser='kw::ThreadedEvaluator::|kw::paper_grid_settings|kw::Cmaes::'
# (each listing whole in a variable: a pipe that stops reading early fails under pipefail)
libraries=$(ldd "$runtime")
if grep -i 'libmpi' <<<"$libraries"; then
  echo "FAIL: $runtime links MPI" >&2
  exit 1
fi
runtime_symbols=$(nm -C "$runtime")
if grep -E "$optimiser" <<<"$runtime_symbols"; then
  echo "FAIL: $runtime contains the optimiser (kw_optimize)" >&2
  exit 1
fi
offline_symbols=$(nm -C "$offline")
if ! grep -qE "$optimiser" <<<"$offline_symbols"; then
  echo "FAIL: $offline has no optimiser symbols: the check above proves nothing" >&2
  exit 1
fi
echo "the runtime program links neither kw_optimize nor MPI"
