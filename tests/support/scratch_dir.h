// A fresh, empty folder for a test's files: <temp>/kw_<suite>_<pid>/<name>. Per process, because
// ctest runs test executables in parallel; emptied when asked for again, so a rerun starts clean.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <string>

namespace kw::test {

inline std::filesystem::path scratch_dir(const std::string& suite, const std::string& name) {
  const std::filesystem::path d = std::filesystem::temp_directory_path() /
                                  ("kw_" + suite + "_" + std::to_string(::getpid())) / name;
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

}  // namespace kw::test
