kw_add_test(optimize_test DEPS kw_optimize)
# the end-to-end tests run the command-line programs (and mpirun when it is installed): the
# offline one for optimize, refine, compare and report, the runtime one for walk
find_program(KW_MPIRUN_EXECUTABLE NAMES mpirun mpiexec)
if(NOT KW_MPIRUN_EXECUTABLE)
  set(KW_MPIRUN_EXECUTABLE "")
endif()
add_dependencies(optimize_test kinectwalker kinectwalker-offline)
target_compile_definitions(optimize_test PRIVATE KW_BINARY="$<TARGET_FILE:kinectwalker>"
                                                 KW_OFFLINE_BINARY="$<TARGET_FILE:kinectwalker-offline>"
                                                 KW_MPIRUN="${KW_MPIRUN_EXECUTABLE}")
