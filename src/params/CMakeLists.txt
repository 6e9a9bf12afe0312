# The parameter table (Lee & Kwon 2017 §4, §6): optimised θ per grid point and its run-time blend.
# Runtime side only: it does not link the optimiser (CMA-ES, MPI).
kw_add_library(kw_params DEPS kw_rollout kw_controller kw_reference kw_core)
