kw_add_test(params_test DEPS kw_params)
