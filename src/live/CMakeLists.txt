kw_add_library(kw_live DEPS kw_performer kw_params kw_rollout kw_input kw_net)
