kw_add_test(robustness_test DEPS kw_robustness)
