# the raw-socket WebSocket/HTTP client the server tests talk through
add_library(kw_net_test_client STATIC ws_test_client.cpp)
target_include_directories(kw_net_test_client PUBLIC ${PROJECT_SOURCE_DIR}/tests)
target_compile_options(kw_net_test_client PRIVATE -Wall -Wextra)

kw_add_test(net_test DEPS kw_net kw_net_test_client)
