kw_add_test(input_test DEPS kw_input kw_kinematics)
