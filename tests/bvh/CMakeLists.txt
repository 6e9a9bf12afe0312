kw_add_test(bvh_test DEPS kw_bvh kw_kinematics)
