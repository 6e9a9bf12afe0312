# The offline optimiser: CMA-ES, the grid schedule, generation evaluators (threads, MPI) and the
# resumable grid optimisation. The runtime (params/) does not link it.
kw_add_library(kw_optimize DEPS kw_core kw_params kw_rollout Threads::Threads)

# Scale-out over several processes/machines with MPI (OpenMPI from Debian: libopenmpi-dev,
# openmpi-bin). Optional: without it the optimiser runs on the threads of one process.
option(KW_WITH_MPI "build the MPI generation evaluator (needs an MPI implementation)" ON)
if(KW_WITH_MPI)
  find_package(MPI COMPONENTS CXX QUIET)
  if(MPI_CXX_FOUND)
    target_link_libraries(kw_optimize PUBLIC MPI::MPI_CXX)
    target_compile_definitions(kw_optimize PRIVATE KW_HAVE_MPI=1)
    message(STATUS "kinectwalker: MPI evaluator enabled (${MPI_CXX_LIBRARY_VERSION_STRING})")
  else()
    message(STATUS "kinectwalker: MPI not found, the optimiser runs on threads only")
  endif()
endif()
