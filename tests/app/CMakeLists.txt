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
# play: a project performance through the live loop, its JSON fields; a recording round trip
add_test(NAME cli.play_json COMMAND kinectwalker play --input ${PROJECT_SOURCE_DIR}/data/performances/wave.csv --fast --seconds 4 --json)
set_tests_properties(cli.play_json PROPERTIES PASS_REGULAR_EXPRESSION
  "\"P_max\".*\"P_mean\".*\"calibrated\":true.*\"falls\".*\"frames\":120.*\"input_frames_reused\".*\"latency_ms_p50\".*\"latency_ms_p99\".*\"pelvis_offset_error_m\".*\"realtime_factor\".*\"upper_body_error_deg\"")
# --copy none: the walk alone, nothing of the person (the baseline θ walks the whole file; the
# default table's P = 0 θ falls twice in it, docs/live.md); a bad part refused
add_test(NAME cli.play_copy_none COMMAND kinectwalker play --input ${PROJECT_SOURCE_DIR}/data/performances/mixed.csv --copy none --theta ${PROJECT_SOURCE_DIR}/data/theta/default.json --fast --json)
set_tests_properties(cli.play_copy_none PROPERTIES PASS_REGULAR_EXPRESSION "\"copy\":\"none\".*\"falls\":0,")
# a table walks on the base walk it was optimised on (the older shipped tables: the surging walk);
# a θ file on the shipped base walk
add_test(NAME cli.play_table_walks_its_own_base_walk COMMAND kinectwalker play --input routine:wave
         --seconds 1 --fast --json --params ${PROJECT_SOURCE_DIR}/data/params/paper_grid_robust.json)
set_tests_properties(cli.play_table_walks_its_own_base_walk PROPERTIES PASS_REGULAR_EXPRESSION
  "\"controller\":\"parameterized\".*\"reference\":\"[^\"]*data/base_walk_surging\.bvh\"")
add_test(NAME cli.play_theta_walks_the_base_walk COMMAND kinectwalker play --input routine:wave
         --seconds 1 --fast --json --theta ${PROJECT_SOURCE_DIR}/data/theta/default.json)
set_tests_properties(cli.play_theta_walks_the_base_walk PROPERTIES PASS_REGULAR_EXPRESSION
  "\"reference\":\"[^\"]*data/base_walk\.bvh\"")
add_test(NAME cli.walk_table_walks_its_own_base_walk COMMAND kinectwalker walk --seconds 1 --json
         --params ${PROJECT_SOURCE_DIR}/data/params/paper_grid_robust.json)
set_tests_properties(cli.walk_table_walks_its_own_base_walk PROPERTIES PASS_REGULAR_EXPRESSION
  "\"reference\":\"[^\"]*data/base_walk_surging\.bvh\"")
add_test(NAME cli.walk_table_on_another_walk_says_so COMMAND kinectwalker walk --seconds 0.5 --json
         --params ${PROJECT_SOURCE_DIR}/data/params/paper_grid_robust.json
         --reference ${PROJECT_SOURCE_DIR}/data/base_walk.bvh)
set_tests_properties(cli.walk_table_on_another_walk_says_so PROPERTIES PASS_REGULAR_EXPRESSION
  "base_walk\\.bvh is not the base walk the table was optimised on \\(data/base_walk_surging\\.bvh\\)")
add_test(NAME cli.play_bad_copy_is_an_error COMMAND kinectwalker play --input routine:wave --copy arms,legs)
set_tests_properties(cli.play_bad_copy_is_an_error PROPERTIES WILL_FAIL TRUE)
# --theta: one θ file for every P (here the baseline's gains written out, so the result must equal
# the baseline's: same frames and falls)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/theta_kstb.json "{\"theta\": {\"K_stb_pos\": 0.6267}}")
add_test(NAME cli.play_theta_file COMMAND kinectwalker play --input routine:wave --seconds 3 --fast --json
         --theta ${CMAKE_CURRENT_BINARY_DIR}/theta_kstb.json)
set_tests_properties(cli.play_theta_file PROPERTIES PASS_REGULAR_EXPRESSION "\"controller\":\"theta:[^\"]*theta_kstb.json\".*\"frames\":90")
add_test(NAME cli.play_theta_and_baseline_is_an_error COMMAND kinectwalker play --input routine:wave --baseline
         --theta ${CMAKE_CURRENT_BINARY_DIR}/theta_kstb.json)
set_tests_properties(cli.play_theta_and_baseline_is_an_error PROPERTIES WILL_FAIL TRUE)
# a θ file's controller settings (Kt, heading gain) go with it: walk and play apply them, the
# command line overrides them, tune writes them; out-of-range or unknown settings are refused
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/theta_stiff.json
     "{\"theta\": {}, \"controller\": {\"kt\": 400, \"heading_gain\": 0.1}}")
add_test(NAME cli.walk_applies_theta_controller COMMAND kinectwalker walk --seconds 0.5 --json
         --theta ${CMAKE_CURRENT_BINARY_DIR}/theta_stiff.json)
set_tests_properties(cli.walk_applies_theta_controller PROPERTIES PASS_REGULAR_EXPRESSION
  "\"controller\":{\"heading_gain\":0\\.1,\"kt\":400\\.0}")
add_test(NAME cli.walk_kt_overrides_theta_controller COMMAND kinectwalker walk --seconds 0.5 --json
         --kt 200 --theta ${CMAKE_CURRENT_BINARY_DIR}/theta_stiff.json)
set_tests_properties(cli.walk_kt_overrides_theta_controller PROPERTIES PASS_REGULAR_EXPRESSION
  "\"controller\":{\"heading_gain\":0\\.1,\"kt\":200\\.0}")
# the shipped θ file and its controller unless told otherwise; --baseline is the old default
add_test(NAME cli.walk_default_controller COMMAND kinectwalker walk --seconds 0.5 --json)
set_tests_properties(cli.walk_default_controller PROPERTIES PASS_REGULAR_EXPRESSION
  "\"controller\":{\"compliance\":\\[0\\.5,0\\.5,0\\.5,0\\.05\\],\"compliance_before_touchdown_m\":0\\.01,\"compliance_stance_ankle_pitch\":2\\.0,\"compliance_swing_leg_only\":true,\"early_coronal_placement\":true,\"feedforward_mends\":\\[\"extension_velocity\"\\],\"heading_gain\":0\\.1,\"kt\":400\\.0}.*\"theta_file\":\"[^\"]*data/theta/default\\.json\"")
add_test(NAME cli.walk_baseline_is_the_old_default COMMAND kinectwalker walk --seconds 0.5 --json --baseline)
set_tests_properties(cli.walk_baseline_is_the_old_default PROPERTIES PASS_REGULAR_EXPRESSION
  "\"controller\":{\"heading_gain\":0\\.0,\"kt\":120\\.0}.*\"theta_file\":null")
add_test(NAME cli.walk_theta_or_baseline COMMAND kinectwalker walk --seconds 0.5 --baseline
         --theta ${PROJECT_SOURCE_DIR}/data/theta/default.json)
set_tests_properties(cli.walk_theta_or_baseline PROPERTIES PASS_REGULAR_EXPRESSION
  "give one of --theta, --params or --baseline")
add_test(NAME cli.play_applies_theta_controller COMMAND kinectwalker play --input routine:wave --seconds 1
         --fast --json --theta ${CMAKE_CURRENT_BINARY_DIR}/theta_stiff.json)
set_tests_properties(cli.play_applies_theta_controller PROPERTIES PASS_REGULAR_EXPRESSION
  "\"controller_settings\":{\"heading_gain\":0\\.1,\"kt\":400\\.0}")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/theta_bad_kt.json "{\"theta\": {}, \"controller\": {\"kt\": -5}}")
add_test(NAME cli.theta_bad_kt_is_refused COMMAND kinectwalker walk --seconds 0.5
         --theta ${CMAKE_CURRENT_BINARY_DIR}/theta_bad_kt.json)
set_tests_properties(cli.theta_bad_kt_is_refused PROPERTIES PASS_REGULAR_EXPRESSION
  "theta_bad_kt.json: controller.kt: -5 is outside \\[1, 10000\\]")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/theta_bad_key.json "{\"theta\": {}, \"controller\": {\"Kt\": 400}}")
add_test(NAME cli.theta_unknown_controller_field_is_refused COMMAND kinectwalker play --input routine:wave
         --theta ${CMAKE_CURRENT_BINARY_DIR}/theta_bad_key.json)
set_tests_properties(cli.theta_unknown_controller_field_is_refused PROPERTIES PASS_REGULAR_EXPRESSION
  "controller: unknown field 'Kt'")
# the shipped default θ walks its base walk 3 cm lower through the whole 20 s evaluation and the
# wave performance without a fall (these tests walked the research θ robust.json on the surging
# walk before the default walked better than it)
add_test(NAME cli.default_walks_a_lower_reference COMMAND kinectwalker walk --P 0,-0.03,0 --json
         --theta ${PROJECT_SOURCE_DIR}/data/theta/default.json)
set_tests_properties(cli.default_walks_a_lower_reference PROPERTIES PASS_REGULAR_EXPRESSION
  "\"fall_time_s\":null,\"fell\":false,\"floor\"")
add_test(NAME cli.default_plays_wave_without_falls COMMAND kinectwalker play --fast --json
         --input ${PROJECT_SOURCE_DIR}/data/performances/wave.csv --theta ${PROJECT_SOURCE_DIR}/data/theta/default.json)
set_tests_properties(cli.default_plays_wave_without_falls PROPERTIES PASS_REGULAR_EXPRESSION
  "\"falls\":0,")
# tune --also: θ scored on extra modulated references (1 generation of 0.5 s halves)
add_test(NAME cli.tune_also_references COMMAND kinectwalker-offline tune --also "0,-0.005,0;0,0,0.005" --iterations 1
         --threads 2 --half-seconds 0.5 --out ${CMAKE_CURRENT_BINARY_DIR}/tuned.json)
set_tests_properties(cli.tune_also_references PROPERTIES PASS_REGULAR_EXPRESSION
  "\"heading_gain\":0\\.1,\"kt\":400\\.0}.*\"references\":3")
set_tests_properties(cli.tune_also_references PROPERTIES FIXTURES_SETUP tuned_theta)
# tune --also-reference: θ scored on other walks too (here the surging base walk)
add_test(NAME cli.tune_also_other_walks COMMAND kinectwalker-offline tune
         --also-reference ${PROJECT_SOURCE_DIR}/data/base_walk_surging.bvh --iterations 1
         --threads 2 --half-seconds 0.5 --out ${CMAKE_CURRENT_BINARY_DIR}/tuned_other_walks.json)
set_tests_properties(cli.tune_also_other_walks PROPERTIES PASS_REGULAR_EXPRESSION
  "\"also_references\":\\[\"[^\"]*base_walk_surging\.bvh\"\\].*\"references\":2")
add_test(NAME cli.tune_also_a_missing_walk_is_an_error COMMAND kinectwalker-offline tune
         --also-reference ${CMAKE_CURRENT_BINARY_DIR}/no_such_walk.bvh --iterations 1)
set_tests_properties(cli.tune_also_a_missing_walk_is_an_error PROPERTIES PASS_REGULAR_EXPRESSION
  "no_such_walk\.bvh")
# what tune writes is a kw-theta version 2 file that walk reads back, with its controller
add_test(NAME cli.walk_reads_what_tune_wrote COMMAND kinectwalker walk --seconds 0.5 --json
         --theta ${CMAKE_CURRENT_BINARY_DIR}/tuned.json)
set_tests_properties(cli.walk_reads_what_tune_wrote PROPERTIES FIXTURES_REQUIRED tuned_theta
  PASS_REGULAR_EXPRESSION "\"heading_gain\":0\\.1,\"kt\":400\\.0}")
# the command line's controller settings are checked where they come in
add_test(NAME cli.walk_kt_must_be_positive COMMAND kinectwalker walk --seconds 0.5 --kt 0)
set_tests_properties(cli.walk_kt_must_be_positive PROPERTIES PASS_REGULAR_EXPRESSION "--kt: must be positive")
add_test(NAME cli.walk_negative_heading_gain_is_refused COMMAND kinectwalker walk --seconds 0.5 --heading-gain -1)
set_tests_properties(cli.walk_negative_heading_gain_is_refused PROPERTIES PASS_REGULAR_EXPRESSION "--heading-gain: must not be negative")
add_test(NAME cli.play_bad_file_is_an_error COMMAND kinectwalker play --input ${PROJECT_SOURCE_DIR}/tests/data/broken/nan_value.bvh --fast)
set_tests_properties(cli.play_bad_file_is_an_error PROPERTIES WILL_FAIL TRUE)
add_test(NAME cli.convert_csv_to_rec COMMAND kinectwalker convert ${PROJECT_SOURCE_DIR}/data/performances/squat.csv ${CMAKE_CURRENT_BINARY_DIR}/squat.rec)
# the viewer's side of play and demo: served on a free port, the state streamed at 60 Hz (two
# states per 30 Hz frame), the URL printed; the demo blends θ from the shipped table
add_test(NAME cli.play_serves_states
         COMMAND kinectwalker play --input routine:wave --seconds 2 --fast --serve 127.0.0.1:0 --json)
set_tests_properties(cli.play_serves_states PROPERTIES PASS_REGULAR_EXPRESSION
  "\"frames\":60,.*\"viewer\":\\{[^}]*\"states\":120")
add_test(NAME cli.demo_prints_the_viewer_url
         COMMAND kinectwalker demo --fast --seconds 2 --serve 127.0.0.1:0)
set_tests_properties(cli.demo_prints_the_viewer_url PROPERTIES PASS_REGULAR_EXPRESSION
  "base walk .*from [^)]*data/params/paper_grid_default\\.json\\).*viewer: http://127\\.0\\.0\\.1:[0-9]+/ .*\"frames\":60")
# play without a θ source plays the shipped table (the one demo plays) and says so on stderr and
# in its JSON; --baseline opts out (the bare default θ with its controller), and then no table is
# named
add_test(NAME cli.play_defaults_to_the_shipped_table
         COMMAND kinectwalker play --input routine:wave --seconds 1 --fast --json)
set_tests_properties(cli.play_defaults_to_the_shipped_table PROPERTIES PASS_REGULAR_EXPRESSION
  "controller: table [^\n]*data/params/paper_grid_default\\.json \\(45 of 45 points successful\\).*\"controller\":\"parameterized\".*\"table\":\"[^\"]*data/params/paper_grid_default\\.json\"")
add_test(NAME cli.play_baseline_opts_out_of_the_table
         COMMAND kinectwalker play --input routine:wave --seconds 1 --fast --json --baseline)
set_tests_properties(cli.play_baseline_opts_out_of_the_table PROPERTIES
  PASS_REGULAR_EXPRESSION "controller: baseline: the default θ file [^\n]*data/theta/default\.json.*\"controller\":\"baseline\".*\"kt\":400\.0"
  FAIL_REGULAR_EXPRESSION "\"table\":")
add_test(NAME cli.unknown_routine_is_an_error COMMAND kinectwalker play --input routine:nope)
set_tests_properties(cli.unknown_routine_is_an_error PROPERTIES WILL_FAIL TRUE)
add_test(NAME cli.render_performance
         COMMAND kinectwalker render --performance wave --from 0 --to 0.3 --no-video --frames 2
                 --width 64 --height 48 --out ${CMAKE_CURRENT_BINARY_DIR}/performance.png)
set_tests_properties(cli.render_performance PROPERTIES PASS_REGULAR_EXPRESSION "wave, 0.00..0.30 s: 10 frames")
# the soak's 15 s of input, unpaced (./kw soak --minutes 60 is the real one and the pace is
# tests/faults' business, docs/reliability.md): bad input of every kind handled, the server up
add_test(NAME cli.soak_short COMMAND kinectwalker soak --minutes 0.25 --fast --json)
set_tests_properties(cli.soak_short PROPERTIES TIMEOUT 120 PASS_REGULAR_EXPRESSION
  "\"frames\":450.*\"ok\":true.*\"server_up\":true")
add_test(NAME cli.render_play
         COMMAND kinectwalker render --play ${PROJECT_SOURCE_DIR}/data/performances/wave.csv --seconds 1
                 --no-video --frames 2 --width 64 --height 48 --out ${CMAKE_CURRENT_BINARY_DIR}/play.png)
set_tests_properties(cli.render_play PROPERTIES PASS_REGULAR_EXPRESSION "wave.csv: 30 frames, [0-9]+ falls")
# --loop without --seconds plays on past the file's end until stopped (here by SIGTERM after 8 s,
# which ends the loop cleanly and prints the JSON; wave.csv is 315 frames)
add_test(NAME cli.play_loop_goes_on COMMAND timeout -s TERM 8 $<TARGET_FILE:kinectwalker> play
         --input ${PROJECT_SOURCE_DIR}/data/performances/wave.csv --loop --fast --json)
set_tests_properties(cli.play_loop_goes_on PROPERTIES PASS_REGULAR_EXPRESSION "\"frames\":[0-9][0-9][0-9][0-9]+")
# --loop with the viewer served loops the same (it serves until Ctrl-C)
add_test(NAME cli.play_serve_loop_goes_on COMMAND timeout -s TERM 8 $<TARGET_FILE:kinectwalker> play
         --input ${PROJECT_SOURCE_DIR}/data/performances/wave.csv --serve 127.0.0.1:0 --loop --fast --json)
set_tests_properties(cli.play_serve_loop_goes_on PROPERTIES PASS_REGULAR_EXPRESSION "\"frames\":[0-9][0-9][0-9][0-9]+.*\"viewer\"")
# the feed-forward mends (docs/walking.md): a mended controller says so in its JSON, a θ file
# may name it, an unknown mend is refused
add_test(NAME cli.walk_mended_controller COMMAND kinectwalker walk --seconds 0.5 --controller mended --json)
set_tests_properties(cli.walk_mended_controller PROPERTIES PASS_REGULAR_EXPRESSION
  "\"compliance_swing_leg_only\":true,\"early_coronal_placement\":true,\"feedforward_mended\":true,\"heading_gain\":0\\.1,\"kt\":400\\.0}.*\"peak_floor_force_bw\"")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/theta_mended.json "{\"theta\": {}, \"controller\": {\"feedforward_mended\": true}}")
add_test(NAME cli.walk_applies_theta_mends COMMAND kinectwalker walk --seconds 0.5 --json
         --theta ${CMAKE_CURRENT_BINARY_DIR}/theta_mended.json)
set_tests_properties(cli.walk_applies_theta_mends PROPERTIES PASS_REGULAR_EXPRESSION "\"feedforward_mended\":true")
add_test(NAME cli.walk_unknown_mend_is_refused COMMAND kinectwalker walk --seconds 0.5 --controller start_on_moon)
set_tests_properties(cli.walk_unknown_mend_is_refused PROPERTIES PASS_REGULAR_EXPRESSION "'start_on_moon' is not legacy, mended or a mend")
# the loaded-leg options (docs/walking.md, "Loaded legs"): a θ file's controller block carries
# them into the walk, and a bad --compliance is refused
add_test(NAME cli.theta_file_carries_the_flat_stance_foot COMMAND kinectwalker walk --theta ${PROJECT_SOURCE_DIR}/data/theta/robust_flat_suite.json --seconds 1 --json)
set_tests_properties(cli.theta_file_carries_the_flat_stance_foot PROPERTIES PASS_REGULAR_EXPRESSION
  "\"controller\":\\{\"flat_stance_foot\":true,\"heading_gain\":0\\.1,\"kt\":400\\.0\\}")
add_test(NAME cli.compliance_is_recorded COMMAND kinectwalker walk --compliance 2,2,0.5 --seconds 1 --json)
set_tests_properties(cli.compliance_is_recorded PROPERTIES PASS_REGULAR_EXPRESSION
  "\"compliance\":\\[2\\.0,2\\.0,0\\.5,0\\.05\\]")
add_test(NAME cli.trailing_leg_compliance_is_recorded
  COMMAND kinectwalker walk --compliance 0.5,0.5,0.5,swing:0.05 --seconds 1 --json)
set_tests_properties(cli.trailing_leg_compliance_is_recorded PROPERTIES PASS_REGULAR_EXPRESSION
  "\"compliance_swing_leg_only\":true,\"compliance_touchdown_s\":0\\.05")
add_test(NAME cli.compliance_before_touchdown_is_recorded
  COMMAND kinectwalker walk --compliance 0.5,0.5,0.5,swing,before:0.01 --seconds 1 --json)
set_tests_properties(cli.compliance_before_touchdown_is_recorded PROPERTIES PASS_REGULAR_EXPRESSION
  "\"compliance_before_touchdown_m\":0\.01,\"compliance_swing_leg_only\":true")
add_test(NAME cli.stance_ankle_pitch_compliance_is_recorded
  COMMAND kinectwalker walk --compliance 0.5,0.5,0.5,swing,stance-ankle-pitch:0.5 --seconds 1 --json)
set_tests_properties(cli.stance_ankle_pitch_compliance_is_recorded PROPERTIES PASS_REGULAR_EXPRESSION
  "\"compliance_stance_ankle_pitch\":0\\.5,\"compliance_swing_leg_only\":true")
# where the walk's peak joint torque was: the DoF and the time
add_test(NAME cli.walk_says_where_the_peak_torque_was COMMAND kinectwalker walk --seconds 1 --json)
set_tests_properties(cli.walk_says_where_the_peak_torque_was PROPERTIES PASS_REGULAR_EXPRESSION
  "\"peak_torque_at\":{\"dof\":\"[a-z_]+_joint(\\[[0-2]\\])?\",\"time_s\":[0-9.]+}")
add_test(NAME cli.compliance_before_without_height_is_an_error
  COMMAND kinectwalker walk --compliance 0.5,0.5,0.5,before --seconds 1)
set_tests_properties(cli.compliance_before_without_height_is_an_error PROPERTIES
  PASS_REGULAR_EXPRESSION "',before' needs a height")
add_test(NAME cli.shipped_trailing_leg_theta_carries_its_compliance
  COMMAND kinectwalker walk --theta ${PROJECT_SOURCE_DIR}/data/theta/robust_trailing_leg.json --seconds 1 --json)
set_tests_properties(cli.shipped_trailing_leg_theta_carries_its_compliance PROPERTIES
  PASS_REGULAR_EXPRESSION "\"compliance\":\\[0\\.5,0\\.5,0\\.5,0\\.05\\],\"compliance_swing_leg_only\":true")
add_test(NAME cli.shipped_landing_leg_theta_yields_before_touchdown
  COMMAND kinectwalker walk --theta ${PROJECT_SOURCE_DIR}/data/theta/landing_leg_yields.json --seconds 1 --json)
set_tests_properties(cli.shipped_landing_leg_theta_yields_before_touchdown PROPERTIES
  PASS_REGULAR_EXPRESSION "\"compliance_before_touchdown_m\":0\.01,\"compliance_swing_leg_only\":true")
add_test(NAME cli.quadratic_target_is_recorded
  COMMAND kinectwalker walk --quadratic-target --seconds 1 --json)
set_tests_properties(cli.quadratic_target_is_recorded PROPERTIES PASS_REGULAR_EXPRESSION
  "\"quadratic_target\":true")
add_test(NAME cli.single_mend_is_recorded_by_name
  COMMAND kinectwalker walk --controller extension_rates --seconds 1 --json)
set_tests_properties(cli.single_mend_is_recorded_by_name PROPERTIES PASS_REGULAR_EXPRESSION
  "\"feedforward_mends\":\\[\"extension_rates\"\\]")
add_test(NAME cli.walk_on_another_floor_reports_it
  COMMAND kinectwalker walk --friction 0.5 --contact-stiffness 4 --contact-patch 0.03 --seconds 1 --json)
set_tests_properties(cli.walk_on_another_floor_reports_it PROPERTIES PASS_REGULAR_EXPRESSION
  "\"floor\":\\{\"contact_patch_m\":0\.03,\"contact_time_constant_s\":0\.01,\"friction\":0\.5\\}")
# point contacts (the contacts before the soles' patches) are reported as a patch of 0
add_test(NAME cli.walk_on_point_contacts_reports_it
  COMMAND kinectwalker walk --contact-patch 0 --seconds 1 --json)
set_tests_properties(cli.walk_on_point_contacts_reports_it PROPERTIES PASS_REGULAR_EXPRESSION
  "\"contact_patch_m\":0\.0,")
add_test(NAME cli.bad_contact_patch_is_an_error COMMAND kinectwalker walk --contact-patch -0.1 --seconds 1)
set_tests_properties(cli.bad_contact_patch_is_an_error PROPERTIES PASS_REGULAR_EXPRESSION
  "--contact-patch.*need 0 <= radius <= 0.5 m")
add_test(NAME cli.bad_friction_is_an_error COMMAND kinectwalker walk --friction -1 --seconds 1)
set_tests_properties(cli.bad_friction_is_an_error PROPERTIES PASS_REGULAR_EXPRESSION
  "--friction.*need 0 < friction < 100")
add_test(NAME cli.push_with_its_first_time
  COMMAND kinectwalker walk --push 100,0.2,10,0.5 --seconds 1 --json)
set_tests_properties(cli.push_with_its_first_time PROPERTIES PASS_REGULAR_EXPRESSION
  "\"first_s\":0\.5")
add_test(NAME cli.stand_reports_the_largest_push_per_direction
  COMMAND kinectwalker-offline stand --seconds 1 --threads 2 --json)
set_tests_properties(cli.stand_reports_the_largest_push_per_direction PROPERTIES
  PASS_REGULAR_EXPRESSION "\"max_push_N\":\\{\"back\":[0-9.]+,\"forward\":[0-9.]+,\"left\":[0-9.]+,\"right\":[0-9.]+\\}")
add_test(NAME cli.bad_compliance_is_an_error COMMAND kinectwalker walk --compliance 1,-2,3 --seconds 1)
set_tests_properties(cli.bad_compliance_is_an_error PROPERTIES WILL_FAIL TRUE)
# Two programs (src/app/CMakeLists.txt): the runtime one has no offline command, the offline one
# has them, and the runtime one links neither the optimiser (kw_optimize) nor MPI
add_test(NAME cli.runtime_has_no_optimize COMMAND kinectwalker optimize --grid smoke)
set_tests_properties(cli.runtime_has_no_optimize PROPERTIES WILL_FAIL TRUE)
add_test(NAME cli.runtime_lists_no_offline_command COMMAND kinectwalker --help)
set_tests_properties(cli.runtime_lists_no_offline_command PROPERTIES
  PASS_REGULAR_EXPRESSION "kinectwalker-offline's"
  FAIL_REGULAR_EXPRESSION "\n  (robustness|tune|optimize|refine|compare|report) ")
add_test(NAME cli.offline_has_optimize COMMAND kinectwalker-offline optimize --help)
set_tests_properties(cli.offline_has_optimize PROPERTIES PASS_REGULAR_EXPRESSION "--grid")
# kw optimize --theta: the grid under a θ file's controller, from its gains
add_test(NAME cli.optimize_under_theta
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/optimize_under_theta.sh
                 $<TARGET_FILE:kinectwalker-offline> ${PROJECT_SOURCE_DIR}/data/theta/default.json)
add_test(NAME cli.runtime_links_no_optimiser
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/runtime_links_no_optimiser.sh
                 $<TARGET_FILE:kinectwalker> $<TARGET_FILE:kinectwalker-offline>)
# --mean-step-velocity: a research setting of the velocity error, recorded in the controller block
add_test(NAME cli.walk_mean_step_velocity COMMAND kinectwalker walk --seconds 0.5 --json --mean-step-velocity)
set_tests_properties(cli.walk_mean_step_velocity PROPERTIES PASS_REGULAR_EXPRESSION
  "\"kt\":400\\.0,\"mean_step_velocity\":true}")
# --swing-lift-airborne: rule 4's lift only after the swing foot's lift-off, recorded likewise
add_test(NAME cli.walk_early_coronal_placement COMMAND kinectwalker walk --seconds 0.5 --json --early-coronal-placement)
set_tests_properties(cli.walk_early_coronal_placement PROPERTIES PASS_REGULAR_EXPRESSION
  "\"early_coronal_placement\":true,")
add_test(NAME cli.walk_swing_lift_airborne COMMAND kinectwalker walk --seconds 0.5 --json --swing-lift-airborne)
set_tests_properties(cli.walk_swing_lift_airborne PROPERTIES PASS_REGULAR_EXPRESSION
  "\"kt\":400\\.0,\"swing_lift_airborne\":true}")
# kw optimize --half-seconds: checked before any work
add_test(NAME cli.optimize_bad_half_seconds_is_refused
         COMMAND kinectwalker-offline optimize --grid smoke --half-seconds -1
                 --out ${CMAKE_CURRENT_BINARY_DIR}/never.json)
set_tests_properties(cli.optimize_bad_half_seconds_is_refused PROPERTIES PASS_REGULAR_EXPRESSION
  "--half-seconds.*need 0 < seconds <= 600")
