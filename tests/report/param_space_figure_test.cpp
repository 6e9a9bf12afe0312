#include "report/param_space_figure.h"

#include <filesystem>

#include <gtest/gtest.h>

#include "core/error.h"
#include "params/test_table.h"
#include "render/image_io.h"

namespace kw {
namespace {

std::string temp_png(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("kw_report_" + name + ".png")).string();
}

// pixels whose channels differ by more than 40: coloured, not grey, white or black
int coloured_pixels(const Image& image) {
  int n = 0;
  for (int v = 0; v < image.height; ++v)
    for (int u = 0; u < image.width; ++u) {
      const uint8_t* p = image.at(u, v);
      if (std::abs(p[0] - p[1]) > 40 || std::abs(p[1] - p[2]) > 40) ++n;
    }
  return n;
}

TEST(ParamSpaceFigure, DrawsDonePointsInColourAndPendingOnesNot) {
  ParamTable t = test::make_test_table();
  t.points.resize(10);  // the rest is "not optimised yet"
  t.points[3].success = false;
  ParamSpaceFigure f;
  f.title = "test";
  const std::string path = temp_png("figure");
  write_param_space_png(t, f, path);
  const Image image = read_png(path);
  EXPECT_EQ(image.width, f.width);
  EXPECT_EQ(image.height, f.height);
  // coloured pixels appear: the done points' discs and the colour bar
  EXPECT_GT(coloured_pixels(image), 2000);
  std::filesystem::remove(path);
}

TEST(ParamSpaceFigure, AllPendingHasOnlyTheColourBarInColour) {
  ParamTable done = test::make_test_table();
  ParamTable pending = done;
  pending.points.clear();
  const auto count_coloured = [](const ParamTable& t) {
    const std::string path = temp_png("count");
    write_param_space_png(t, ParamSpaceFigure{}, path);
    const int coloured = coloured_pixels(read_png(path));
    std::filesystem::remove(path);
    return coloured;
  };
  // 45 discs of radius 13 add well over 45·300 coloured pixels
  EXPECT_GT(count_coloured(done), count_coloured(pending) + 45 * 300);
}

TEST(ParamSpaceFigure, UnwritablePathIsAnInputError) {
  EXPECT_THROW(write_param_space_png(test::make_test_table(), ParamSpaceFigure{},
                                     "/proc/kw_no/such/figure.png"),
               InputError);
}

}  // namespace
}  // namespace kw
