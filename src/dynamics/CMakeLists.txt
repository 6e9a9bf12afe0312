kw_add_library(kw_dynamics DEPS kw_sim kw_reference)
