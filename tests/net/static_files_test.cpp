#include "net/static_files.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "net/web_root.h"

namespace kw {
namespace {

class StaticFiles : public ::testing::Test {
 protected:
  test::TempWebRoot web_;
  std::string root_ = real_web_root(web_.root());
  int status(const char* path) { return resolve_static_path(root_, path).status; }
};

TEST_F(StaticFiles, FilesInsideTheRoot) {
  const StaticLookup app = resolve_static_path(root_, "/app.js");
  EXPECT_EQ(app.status, 200);
  EXPECT_EQ(app.path, root_ + "/app.js");
  EXPECT_EQ(resolve_static_path(root_, "/").path, root_ + "/index.html");
  EXPECT_EQ(resolve_static_path(root_, "/sub/").path, root_ + "/sub/index.html");
  EXPECT_EQ(resolve_static_path(root_, "/sub").path, root_ + "/sub/index.html");
  // a symlink that stays inside is fine
  EXPECT_EQ(status("/inner/index.html"), 200);
}

TEST_F(StaticFiles, TraversalIsForbidden) {
  EXPECT_EQ(status("/../outside/secret.txt"), 403);
  EXPECT_EQ(status("/sub/../../outside/secret.txt"), 403);
  EXPECT_EQ(status("/sub/../app.js"), 403);  // any dot segment, even one that stays inside
  EXPECT_EQ(status("/./app.js"), 403);
  EXPECT_EQ(status("/..\\outside\\secret.txt"), 403);
  EXPECT_EQ(status("/.."), 403);
}

TEST_F(StaticFiles, SymlinksLeavingTheRootAreForbidden) {
  EXPECT_EQ(status("/out/secret.txt"), 403);
  EXPECT_EQ(status("/passwd"), 403);
}

TEST_F(StaticFiles, MissingHiddenAndFoldersWithoutIndexAreNotFound) {
  EXPECT_EQ(status("/nothing.js"), 404);
  EXPECT_EQ(status("/.secret"), 404);
  EXPECT_EQ(status("/empty/"), 404);                     // no listing
  EXPECT_EQ(status("/%2e%2e/outside/secret.txt"), 404);  // decoded once only: a literal name
  EXPECT_EQ(status("relative"), 400);
  EXPECT_EQ(status(""), 400);
}

TEST(StaticFilesRoot, RootMustBeAFolder) {
  EXPECT_THROW(real_web_root("/nonexistent/kw_web_root"), InputError);
}

}  // namespace
}  // namespace kw
