# Two programs (docs/design.md, "Architecture"): the runtime one, kinectwalker, which reads,
# simulates, plays and renders walks, and the offline one, kinectwalker-offline, whose commands
# need the optimiser (kw_optimize: CMA-ES, the grid, MPI) or the robustness suite built on it.
# The runtime program must not link kw_optimize or MPI (tests/app: cli.runtime_links_no_optimiser).
# ./kw dispatches each command to the program that has it.

# the command line's glue both programs share: main(), the walk options and their setup
add_library(kw_app_common STATIC cli_main.cpp cli_util.cpp walk_setup.cpp)
target_compile_options(kw_app_common PRIVATE -Wall -Wextra)
target_compile_definitions(kw_app_common PRIVATE KW_DATA_DIR="${KW_DATA_DIR}")
target_link_libraries(kw_app_common PUBLIC kw_rollout kw_params kw_reference)

set(runtime_commands
    base_walk_command.cpp convert_command.cpp demo_command.cpp performances_command.cpp
    play_command.cpp reference_command.cpp render_command.cpp soak_command.cpp walk_command.cpp)
add_executable(kinectwalker runtime_main.cpp ${runtime_commands})
target_compile_options(kinectwalker PRIVATE -Wall -Wextra)
target_compile_definitions(kinectwalker PRIVATE KW_DATA_DIR="${KW_DATA_DIR}")
target_link_libraries(kinectwalker PRIVATE kw_app_common kw_dynamics kw_render kw_params kw_input
                                           kw_live kw_games)

set(offline_commands
    compare_command.cpp optimize_command.cpp refine_command.cpp report_command.cpp
    robustness_command.cpp stand_command.cpp tune_command.cpp)
add_executable(kinectwalker-offline offline_main.cpp offline_setup.cpp ${offline_commands})
target_compile_options(kinectwalker-offline PRIVATE -Wall -Wextra)
target_compile_definitions(kinectwalker-offline PRIVATE KW_DATA_DIR="${KW_DATA_DIR}")
target_link_libraries(kinectwalker-offline PRIVATE kw_app_common kw_optimize kw_report
                                                   kw_robustness)

# At configure time too: neither kw_optimize nor MPI in the runtime program's link closure.
function(kw_link_closure target out)
  set(seen "")
  set(todo ${target})
  while(todo)
    list(POP_FRONT todo t)
    string(REGEX REPLACE "^\\$<LINK_ONLY:(.*)>$" "\\1" t "${t}")
    if(NOT TARGET "${t}" OR "${t}" IN_LIST seen)
      continue()
    endif()
    list(APPEND seen "${t}")
    get_target_property(type "${t}" TYPE)
    set(libs "")
    if(NOT type STREQUAL "INTERFACE_LIBRARY")
      get_target_property(libs "${t}" LINK_LIBRARIES)
    endif()
    get_target_property(interface_libs "${t}" INTERFACE_LINK_LIBRARIES)
    foreach(l IN LISTS libs interface_libs)
      if(l)
        list(APPEND todo "${l}")
      endif()
    endforeach()
  endwhile()
  set(${out} "${seen}" PARENT_SCOPE)
endfunction()
kw_link_closure(kinectwalker runtime_closure)
foreach(offline_only kw_optimize kw_robustness MPI::MPI_CXX)
  if(offline_only IN_LIST runtime_closure)
    message(FATAL_ERROR "the runtime program kinectwalker links ${offline_only}: only "
                        "kinectwalker-offline may (src/app/CMakeLists.txt)")
  endif()
endforeach()
# (the closure is right: the offline program's has the optimiser)
kw_link_closure(kinectwalker-offline offline_closure)
if(NOT kw_optimize IN_LIST offline_closure)
  message(FATAL_ERROR "kw_link_closure missed kw_optimize in kinectwalker-offline's libraries")
endif()
