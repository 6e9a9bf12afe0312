find_package(benchmark REQUIRED)
add_executable(kw_bench walk_bench.cpp)
target_link_libraries(kw_bench PRIVATE kw_rollout kw_params benchmark::benchmark)
target_compile_definitions(kw_bench PRIVATE KW_DATA_DIR="${KW_DATA_DIR}")
