kw_add_test(rollout_test DEPS kw_rollout kw_params)
