kw_add_test(report_test DEPS kw_report kw_render)
