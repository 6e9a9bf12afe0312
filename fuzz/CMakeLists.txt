# Fuzzing (issue 8, docs/reliability.md). The harnesses (fuzz_harness.h) build in every
# configuration, for the regression test that replays tests/data/fuzz_regressions/; the libFuzzer
# executables only with -DKW_FUZZ=ON and clang (every library then has ASan and UBSan, see the
# top-level CMakeLists.txt), in a build folder of their own (./kw fuzz uses build-fuzz/).
add_library(kw_fuzz_harness STATIC fuzz_harness.cpp)
target_include_directories(kw_fuzz_harness PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(kw_fuzz_harness PRIVATE -Wall -Wextra)
target_link_libraries(kw_fuzz_harness PUBLIC kw_bvh kw_input kw_params kw_optimize kw_net)

if(NOT KW_FUZZ)
  return()
endif()

# the seeds no sample file provides (tables, checkpoints, client messages, a recording)
add_executable(kw_fuzz_seeds make_fuzz_seeds.cpp)
target_link_libraries(kw_fuzz_seeds PRIVATE kw_fuzz_harness)

set(KW_FUZZ_TARGETS bvh kinect_csv keraal ntu blazepose recording param_table checkpoint
    theta_file client_message)
set(KW_FUZZ_CORPUS ${CMAKE_BINARY_DIR}/fuzz-seeds)
# how many inputs each target runs under ctest (./kw test): a short, fixed smoke run
set(KW_FUZZ_TEST_RUNS 2000 CACHE STRING "inputs per fuzz target in the ctest run")

add_test(NAME fuzz.seed_corpus
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/seed_corpus.sh ${PROJECT_SOURCE_DIR}
                 $<TARGET_FILE:kw_fuzz_seeds> ${KW_FUZZ_CORPUS})
set_tests_properties(fuzz.seed_corpus PROPERTIES FIXTURES_SETUP fuzz_seeds)

foreach(t ${KW_FUZZ_TARGETS})
  add_executable(fuzz_${t} fuzz_target.cpp)
  target_compile_definitions(fuzz_${t} PRIVATE KW_FUZZ_HARNESS=kw::fuzz::fuzz_${t})
  target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(fuzz_${t} PRIVATE kw_fuzz_harness)
  # new inputs go to a scratch corpus, so the seeds stay as made; -seed fixes the mutations
  add_test(NAME fuzz.${t}
           COMMAND sh -c "rm -rf work_${t} && mkdir -p work_${t} && exec $<TARGET_FILE:fuzz_${t}> \
-runs=${KW_FUZZ_TEST_RUNS} -seed=1 -timeout=10 -max_len=65536 work_${t} ${KW_FUZZ_CORPUS}/${t}")
  set_tests_properties(fuzz.${t} PROPERTIES FIXTURES_REQUIRED fuzz_seeds)
endforeach()
