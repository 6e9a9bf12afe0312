# The viewer's server and the live pose endpoint (issues 5, 6, 8): Debian's libcivetweb-dev.
# Its CMake package file names a civetweb executable that Debian does not ship, so the library and
# header are found directly.
find_library(CIVETWEB_LIBRARY NAMES civetweb REQUIRED)
find_path(CIVETWEB_INCLUDE_DIR NAMES civetweb.h REQUIRED)
if(NOT TARGET kw_civetweb)
  add_library(kw_civetweb INTERFACE)
  target_include_directories(kw_civetweb SYSTEM INTERFACE ${CIVETWEB_INCLUDE_DIR})
  target_link_libraries(kw_civetweb INTERFACE ${CIVETWEB_LIBRARY} Threads::Threads ${CMAKE_DL_LIBS})
endif()

kw_add_library(kw_net DEPS kw_core kw_input kw_civetweb nlohmann_json::nlohmann_json Threads::Threads)
