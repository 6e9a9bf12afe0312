// The error a reader gives for a file's text, for the tests of the params file readers (tables,
// θ files): each must refuse with an InputError that names the file.
#pragma once

#include <gtest/gtest.h>

#include <fstream>
#include <functional>
#include <string>

#include "core/error.h"
#include "support/scratch_dir.h"

namespace kw::test {

// The message of `read` on a file holding `text`, "" if it was accepted.
inline std::string read_error(const std::string& suite, const std::string& text,
                              const std::function<void(const std::string&)>& read) {
  const std::string path = (scratch_dir(suite, "bad") / "bad.json").string();
  std::ofstream(path, std::ios::binary) << text;
  try {
    read(path);
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), path);
    return e.what();
  }
  return "";
}

}  // namespace kw::test
