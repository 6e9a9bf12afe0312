kw_add_test(dynamics_test DEPS kw_dynamics)
