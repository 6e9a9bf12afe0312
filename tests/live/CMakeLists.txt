kw_add_test(live_test DEPS kw_live)
