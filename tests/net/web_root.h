// A temporary web root for the static-file tests:
//   ROOT/index.html, ROOT/app.js, ROOT/sub/index.html, ROOT/empty/, ROOT/.secret,
//   ROOT/out -> a folder outside ROOT (symlink), ROOT/passwd -> a file outside ROOT (symlink),
//   ROOT/inner -> ROOT/sub (symlink that stays inside), and OUTSIDE/secret.txt beside ROOT.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace kw::test {

class TempWebRoot {
 public:
  TempWebRoot() {
    namespace fs = std::filesystem;
    base_ = fs::temp_directory_path() /
            ("kw_web_root_" + std::to_string(getpid()) + "_" + std::to_string(counter()++));
    fs::create_directories(base_ / "root" / "sub");
    fs::create_directories(base_ / "root" / "empty");
    fs::create_directories(base_ / "outside");
    write("root/index.html", "<html>kinectwalker</html>");
    write("root/app.js", "console.log('hi');");
    write("root/sub/index.html", "sub index");
    write("root/.secret", "hidden");
    write("outside/secret.txt", "TOP SECRET");
    fs::create_directory_symlink(base_ / "outside", base_ / "root" / "out");
    fs::create_symlink(base_ / "outside" / "secret.txt", base_ / "root" / "passwd");
    fs::create_directory_symlink(base_ / "root" / "sub", base_ / "root" / "inner");
  }
  ~TempWebRoot() {
    std::error_code ignored;
    std::filesystem::remove_all(base_, ignored);
  }
  std::string root() const { return (base_ / "root").string(); }

 private:
  static int& counter() {
    static int n = 0;
    return n;
  }
  void write(const std::string& relative, const std::string& text) {
    std::ofstream(base_ / relative) << text;
  }
  std::filesystem::path base_;
};

}  // namespace kw::test
