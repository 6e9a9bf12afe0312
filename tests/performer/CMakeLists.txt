kw_add_test(performer_test DEPS kw_performer)
