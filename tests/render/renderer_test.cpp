#include "render/renderer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <unistd.h>
#include <iostream>
#include <memory>
#include <set>
#include <stdexcept>

#include "character/character.h"
#include "character/mjcf.h"
#include "render/image_io.h"
#include "sim/mujoco_model.h"

namespace kw {
namespace {

// the character standing with flat feet on the floor, as in tests/sim/mujoco_model_test.cpp
struct World {
  Skeleton sk = make_character();
  ModelPtr model;
  DataPtr data;

  explicit World(const MjcfOptions& o = {}) {
    model = load_model(make_mjcf(sk, o));
    data = make_data(model.get());
  }
  double standing_height() const {
    return -(sk[kShinL].offset.z() + sk[kFootL].offset.z()) + flat_foot_ankle_height(sk);
  }
  // the rest pose standing at (x, y) on the floor
  void stand_at(double x, double y) {
    pose_to_qpos(sk, model.get(), Pose::rest(sk, Vec3(x, y, standing_height())), data->qpos);
    mj_forward(model.get(), data.get());
  }
};

// a renderer, or null with the reason when this machine has no headless OpenGL
std::unique_ptr<OffscreenRenderer> try_renderer(const mjModel* m, const RenderOptions& o,
                                                std::string& why) {
  try {
    return std::make_unique<OffscreenRenderer>(m, o);
  } catch (const std::runtime_error& e) {
    why = e.what();
    return nullptr;
  }
}

#define KW_REQUIRE_RENDERER(r, model, options)                                   \
  std::string why_##r;                                                           \
  auto r = try_renderer(model, options, why_##r);                                \
  if (!r)                                                                        \
  GTEST_SKIP() << "skipped: no headless OpenGL context on this machine (EGL or " \
                  "OSMesa; Debian libegl1 + libegl-mesa0 or libosmesa6): "       \
               << why_##r

// sum over channels of |a - b| at one pixel
int pixel_difference(const Image& a, const Image& b, int x, int y) {
  int sum = 0;
  for (int c = 0; c < 3; ++c) sum += std::abs(int(a.at(x, y)[c]) - int(b.at(x, y)[c]));
  return sum;
}

// share of pixels that differ by more than `threshold` (summed over channels)
double changed_fraction(const Image& a, const Image& b, int threshold = 30) {
  int changed = 0;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) changed += pixel_difference(a, b, x, y) > threshold;
  return double(changed) / (a.width * a.height);
}

double mean_abs_difference(const Image& a, const Image& b) {
  double sum = 0;
  for (size_t i = 0; i < a.rgb.size(); ++i) sum += std::abs(int(a.rgb[i]) - int(b.rgb[i]));
  return sum / a.rgb.size();
}

// pixels of the character's colour (RenderOptions::default_geom_rgba is orange: red well above
// blue), which neither the grey-blue floor nor the background has
int orange_pixels(const Image& im) {
  int n = 0;
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x) n += int(im.at(x, y)[0]) - int(im.at(x, y)[2]) > 60;
  return n;
}

// a camera fixed on the origin, so that moving the character moves it out of the picture
RenderOptions fixed_camera() {
  RenderOptions o;
  o.track_body = "";
  o.lookat = Vec3(0, 0, 0.9);
  return o;
}

TEST(OffscreenContext, BackendNamesAndEnvironment) {
  EXPECT_STREQ(gl_backend_name(GlBackend::kEgl), "egl");
  EXPECT_STREQ(gl_backend_name(GlBackend::kOsmesa), "osmesa");
  const char* old = std::getenv("MUJOCO_GL");
  const std::string saved = old ? old : "";
  setenv("MUJOCO_GL", "osmesa", 1);
  EXPECT_EQ(gl_backend_from_environment(), GlBackend::kOsmesa);
  setenv("MUJOCO_GL", "egl", 1);
  EXPECT_EQ(gl_backend_from_environment(), GlBackend::kEgl);
  setenv("MUJOCO_GL", "glfw", 1);
  EXPECT_THROW(gl_backend_from_environment(), std::runtime_error);
  unsetenv("MUJOCO_GL");
  EXPECT_EQ(gl_backend_from_environment(), GlBackend::kAuto);
  if (old) setenv("MUJOCO_GL", saved.c_str(), 1);
}

TEST(Renderer, RejectsBadOptionsBeforeTouchingOpenGL) {
  World w;
  RenderOptions o;
  o.track_body = "no_such_body";
  EXPECT_THROW(OffscreenRenderer(w.model.get(), o), std::invalid_argument);
  o = RenderOptions();
  o.width = 0;
  EXPECT_THROW(OffscreenRenderer(w.model.get(), o), std::invalid_argument);
}

TEST(Renderer, StandingCharacterIsDrawn) {
  World w;
  KW_REQUIRE_RENDERER(r, w.model.get(), fixed_camera());
  std::cout << "[ renderer ] " << gl_backend_name(r->context().backend()) << ": "
            << r->context().description() << "\n";
  if (gl_backend_from_environment() != GlBackend::kAuto)
    EXPECT_EQ(r->context().backend(), gl_backend_from_environment());

  w.stand_at(0, 0);
  const Image standing = r->render(w.data.get());
  ASSERT_EQ(standing.width, 640);
  ASSERT_EQ(standing.height, 480);
  ASSERT_EQ(standing.rgb.size(), 640u * 480u * 3u);
  // libpng must read back the same picture (a file per process: ctest runs backends in parallel)
  const std::string png = (std::filesystem::temp_directory_path() /
                           ("render_standing_" + std::to_string(::getpid()) + ".png"))
                              .string();
  write_png(standing, png);
  const Image decoded = read_png(png);
  EXPECT_EQ(decoded.width, 640);
  EXPECT_EQ(decoded.height, 480);
  EXPECT_EQ(decoded.rgb, standing.rgb);
  std::filesystem::remove(png);

  // not blank: many distinct colours (checker, shading, character)
  std::set<int> colours;
  for (size_t i = 0; i < standing.rgb.size(); i += 3)
    colours.insert(standing.rgb[i] << 16 | standing.rgb[i + 1] << 8 | standing.rgb[i + 2]);
  EXPECT_GT(colours.size(), 100u);

  // the same view with the character 100 m away is floor and background only
  w.stand_at(100, 0);
  const Image empty = r->render(w.data.get());
  EXPECT_GT(orange_pixels(standing), 2000);
  EXPECT_LT(orange_pixels(empty), 10);
  // the character stands in the middle of the picture: the centre column changes most
  int centre_changed = 0, edge_changed = 0;
  for (int y = 0; y < 480; ++y) {
    centre_changed += pixel_difference(standing, empty, 320, y) > 30;
    edge_changed += pixel_difference(standing, empty, 10, y) > 30;
  }
  EXPECT_GT(centre_changed, 100);  // the character is ~1.7 m tall in a ~2.9 m high view
  EXPECT_EQ(edge_changed, 0);
}

TEST(Renderer, RowsRunFromTheTop) {
  World w;
  KW_REQUIRE_RENDERER(r, w.model.get(), fixed_camera());
  w.stand_at(0, 0);
  const Image im = r->render(w.data.get());
  // the camera looks slightly down: sky (the plain background) at the top, floor at the bottom
  const auto& bg = r->options().background;
  double top_error = 0, bottom_error = 0;
  for (int x = 0; x < im.width; ++x)
    for (int c = 0; c < 3; ++c) {
      top_error += std::abs(im.at(x, 0)[c] - 255.0 * bg[c]);
      bottom_error += std::abs(im.at(x, im.height - 1)[c] - 255.0 * bg[c]);
    }
  EXPECT_LT(top_error / (3 * im.width), 3.0);
  EXPECT_GT(bottom_error / (3 * im.width), 10.0);
}

TEST(Renderer, ShadowsDarkenTheFloor) {
  World w;
  RenderOptions with = fixed_camera(), without = fixed_camera();
  without.shadows = false;
  KW_REQUIRE_RENDERER(r_with, w.model.get(), with);
  auto r_without = std::make_unique<OffscreenRenderer>(w.model.get(), without);
  w.stand_at(0, 0);
  const Image a = r_with->render(w.data.get());
  const Image b = r_without->render(w.data.get());
  // the shadow only removes light: where the images differ, the shadowed one is darker
  int darker = 0, lighter = 0;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      const int da = a.at(x, y)[0] + a.at(x, y)[1] + a.at(x, y)[2];
      const int db = b.at(x, y)[0] + b.at(x, y)[1] + b.at(x, y)[2];
      darker += da < db - 30;
      lighter += da > db + 30;
    }
  EXPECT_GT(darker, 1000);
  EXPECT_LT(lighter, darker / 20);
}

TEST(Renderer, SameStateSamePicture) {
  World w;
  KW_REQUIRE_RENDERER(r, w.model.get(), RenderOptions());
  w.stand_at(0, 0);
  const Image a = r->render(w.data.get());
  const Image b = r->render(w.data.get());
  EXPECT_EQ(a.rgb, b.rgb);
}

// a recorded qpos drawn as the state it came from; the wrong number of values refused
TEST(Renderer, QposIsDrawnAsItsState) {
  World w;
  KW_REQUIRE_RENDERER(r, w.model.get(), RenderOptions());
  w.stand_at(0.3, 0);
  const std::vector<double> qpos(w.data->qpos, w.data->qpos + w.model->nq);
  EXPECT_EQ(r->render_qpos(qpos).rgb, r->render(w.data.get()).rgb);
  EXPECT_THROW(r->render_qpos(std::vector<double>(3, 0.0)), std::invalid_argument);
}

TEST(Renderer, CameraAndLightFollowTheTrackedBody) {
  World w;
  KW_REQUIRE_RENDERER(r, w.model.get(), RenderOptions());
  // 3 m along the walk is a whole number of checker periods (1 m), so the pictures match
  w.stand_at(0, 0);
  const Image here = r->render(w.data.get());
  w.stand_at(3, 0);
  const Image there = r->render(w.data.get());
  EXPECT_LT(mean_abs_difference(here, there), 1.0);
  EXPECT_LT(changed_fraction(here, there), 0.002);
  // while a fixed camera loses it
  KW_REQUIRE_RENDERER(fixed, w.model.get(), fixed_camera());
  EXPECT_GT(changed_fraction(fixed->render(w.data.get()), here), 0.02);
}

TEST(Renderer, PoseChangesThePicture) {
  World w;
  KW_REQUIRE_RENDERER(r, w.model.get(), RenderOptions());
  w.stand_at(0, 0);
  const Image rest = r->render(w.data.get());
  // raise the right arm sideways by 80 deg about the forward axis (kw conventions: x forward)
  Pose p = Pose::rest(w.sk, Vec3(0, 0, w.standing_height()));
  p.rotations[kUpperArmR] = Quat(Eigen::AngleAxisd(-deg(80), kForward));
  pose_to_qpos(w.sk, w.model.get(), p, w.data->qpos);
  mj_forward(w.model.get(), w.data.get());
  const Image raised = r->render(w.data.get());
  EXPECT_GT(changed_fraction(rest, raised), 0.002);
}

TEST(Renderer, LargerThanTheModelsOffscreenBuffer) {
  World w;
  RenderOptions o;
  o.width = 1000;  // the model asks for MuJoCo's default 640 x 480 buffer
  o.height = 700;
  KW_REQUIRE_RENDERER(r, w.model.get(), o);
  w.stand_at(0, 0);
  const Image im = r->render(w.data.get());
  EXPECT_EQ(im.width, 1000);
  EXPECT_EQ(im.height, 700);
  EXPECT_GT(orange_pixels(im), 4000);
}

}  // namespace
}  // namespace kw
