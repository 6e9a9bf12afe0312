cmake_minimum_required(VERSION 3.22)
project(kinectwalker VERSION 0.1 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 QUIET)
find_package(mujoco REQUIRED)
find_package(GTest REQUIRED)
find_package(Threads REQUIRED)

include(cmake/kw.cmake)

# Fuzzing build (issue 8, fuzz/CMakeLists.txt): clang, every library with AddressSanitizer and
# UBSan and libFuzzer's coverage, in a build folder of its own (./kw fuzz configures build-fuzz/).
# The normal build leaves this off and is unchanged.
option(KW_FUZZ "build the libFuzzer targets of fuzz/ with sanitizers (clang only)" OFF)
if(KW_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "KW_FUZZ needs clang (cmake -DCMAKE_CXX_COMPILER=clang++ ...)")
  endif()
  # UBSan findings stop the run like a crash, so libFuzzer keeps the input
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
                      -fsanitize=fuzzer-no-link -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
  set(KW_WITH_MPI OFF CACHE BOOL "" FORCE)
endif()

# Where the tests find data: the project's own and the shared folder beside the checkout.
set(KW_DATA_DIR "${CMAKE_SOURCE_DIR}/data")
# (a cache variable: a checkout elsewhere, e.g. a git worktree, passes -DKW_SHARED_DATA_DIR=...)
set(KW_SHARED_DATA_DIR "${CMAKE_SOURCE_DIR}/../shared/data" CACHE PATH
    "the shared recordings the tests read when present (never committed)")

enable_testing()
add_subdirectory(src)
add_subdirectory(fuzz)
if(NOT KW_FUZZ)
  add_subdirectory(bench)
  add_subdirectory(tests)
endif()
