# The command-line program end to end: each command prints its JSON fields as documented.
# (the reference check: the measured offset within 5e-5 m of the requested 0.2 m, both axes)
add_test(NAME cli.reference_json COMMAND kinectwalker reference --P 0.2,-0.2,0.2 --json)
set_tests_properties(cli.reference_json PROPERTIES PASS_REGULAR_EXPRESSION
  "\"upper_body_com_offset_m\":\\[0\\.(1999[5-9]|200[0-4])[0-9]*,0\\.(1999[5-9]|200[0-4])[0-9]*\\]")
add_test(NAME cli.walk_json COMMAND kinectwalker walk --seconds 2 --json)
set_tests_properties(cli.walk_json PROPERTIES PASS_REGULAR_EXPRESSION
  "\"E_track\".*\"distance_m\".*\"fall_time_s\":null.*\"fell\":false.*\"realtime_factor\".*\"sim_steps_per_s\".*\"torque_limit_hits\"")
add_test(NAME cli.bad_bvh_is_an_error COMMAND kinectwalker reference ${PROJECT_SOURCE_DIR}/tests/data/broken/nan_value.bvh)
set_tests_properties(cli.bad_bvh_is_an_error PROPERTIES WILL_FAIL TRUE)
add_test(NAME cli.bad_option_is_an_error COMMAND kinectwalker walk --P 1,x,3)
set_tests_properties(cli.bad_option_is_an_error PROPERTIES WILL_FAIL TRUE)
# the soak's 15 s of input, unpaced (./kw soak --minutes 60 is the real one and the pace is
# tests/faults' business, docs/reliability.md): bad input of every kind handled, the server up
add_test(NAME cli.soak_short COMMAND kinectwalker soak --minutes 0.25 --fast --json)
set_tests_properties(cli.soak_short PROPERTIES TIMEOUT 120 PASS_REGULAR_EXPRESSION
  "\"frames\":450.*\"ok\":true.*\"server_up\":true")
