// Pictures of the simulation drawn by MuJoCo's own renderer (mjv_updateScene + mjr_render) into
// an offscreen framebuffer, with no window or display (offscreen_context.h).
//
// The camera follows a body (the pelvis by default) at a fixed distance and angle, and a sun-like
// light above the look-at point moves with it, so the character keeps its shadow wherever it
// walks. The floor's checker texture and the plain sky come from the model
// (MjcfOptions::floor_checker, plain_sky); the lights, colours and camera from RenderOptions.
#pragma once

#include <mujoco/mujoco.h>

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "core/conventions.h"
#include "render/image.h"
#include "render/offscreen_context.h"
#include "sim/mujoco_model.h"

namespace kw {

// How a picture is taken. Angles follow MuJoCo's free camera: the camera looks along
// (cos az cos el, sin az cos el, sin el), so with the walk along +x (core/conventions.h) an
// azimuth of 90 deg is a side view of the character's right side, 180 deg looks at it from
// straight ahead, and a negative elevation looks down.
struct RenderOptions {
  int width = 640;   // px
  int height = 480;  // px

  // camera
  std::string track_body = "pelvis";  // body the camera follows; empty: it looks at `lookat`
  Vec3 lookat = Vec3(0.0, 0.0, 0.9);  // m; the look-at point when track_body is empty
  // m; height of the look-at point while tracking, fixed so the view does not bob with the
  // pelvis; negative: the tracked body's own height
  double lookat_height = 0.9;
  double distance = 3.5;     // m; from the camera to the look-at point
  double azimuth = 120.0;    // deg; three-quarter view of the character's right front
  double elevation = -12.0;  // deg; slightly from above
  double fovy = 45.0;        // deg; vertical field of view (MuJoCo's default)

  // lighting and colours
  bool shadows = true;  // the key light casts shadows (MuJoCo's shadow map)
  // a sun (directional light) shining from key_light_offset above and beside the look-at point
  // towards it; it moves with the look-at point so its shadow map stays on the character
  bool key_light = true;
  // m; from behind the character (-x), on the camera's side (-y) and high up
  Vec3 key_light_offset = Vec3(-1.0, -2.0, 4.5);
  float key_light_diffuse = 0.7f;  // 0..1 per channel
  double shadow_extent = 4.0;  // m; half-size of the square about the look-at point with shadows
  // px; edge of the shadow map over that square (4 mm a texel); MuJoCo's default 4096 adds
  // ~15 ms to a 640 x 480 frame (~80 ms) in Mesa's software renderer
  int shadow_map_size = 2048;
  // anti-aliasing samples per pixel (MuJoCo's offsamples); 0: none, ~25 ms faster in software
  int multisamples = 4;
  float headlight_ambient = 0.35f;  // the camera's headlight, which fills the shadows, 0..1
  float headlight_diffuse = 0.3f;
  float headlight_specular = 0.05f;
  // background colour, rgb 0..1; the scene fades to it with distance (MuJoCo's fog), so the far
  // floor meets a plain horizon instead of a hard edge. MuJoCo clears to black, so the sky takes
  // this colour only where the model has a skybox (MjcfOptions::plain_sky), which the fog covers
  std::array<float, 3> background = {0.88f, 0.91f, 0.95f};
  bool fog = true;
  double fog_start = 8.0;  // m from the camera where the fade begins
  double fog_end = 30.0;   // m from the camera where only the background is left
  // rgba 0..1 given to every geom of a body (not of the world) that the model leaves at MuJoCo's
  // default grey without a material: the character's; game objects with their own colour keep
  // it. Alpha 0 disables it
  std::array<float, 4> default_geom_rgba = {0.80f, 0.50f, 0.28f, 1.0f};

  int max_geoms = 1000;                  // room in MuJoCo's scene for decorative and model geoms
  GlBackend backend = GlBackend::kAuto;  // which headless OpenGL (offscreen_context.h)
};

inline RenderOptions default_render_options() {
  return {};
}

// Draws one model's states. It owns its OpenGL context, MuJoCo scene and render context, and a
// copy of the model taken at construction (whose visual settings, <visual> in MJCF, it sets from
// the options: offscreen buffer size, field of view, headlight, fog). Not copyable; use from one
// thread at a time (each render makes the renderer's context current on the calling thread).
class OffscreenRenderer {
 public:
  // Throws std::invalid_argument for bad options or an unknown track_body, and std::runtime_error
  // if no OpenGL context can be made (the message says why; callers without a headless OpenGL
  // may skip rendering on it). An OpenGL too old for MuJoCo (before 1.5 with framebuffer objects)
  // ends the process in mjr_makeContext, MuJoCo's way; Mesa and NVIDIA's drivers are far newer.
  OffscreenRenderer(const mjModel* model, RenderOptions options = default_render_options());
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  // A picture of `data`, a state of the model given at construction (or of one with the same
  // structure) whose positions are computed (mj_forward, mj_step, or mj_kinematics after writing
  // qpos). The data is only read.
  Image render(const mjData* data);
  // A picture of the model posed at `qpos` (nq values, e.g. a rollout's recorded frames): the
  // renderer's own state set to it and mj_forward'ed, then render(). Throws std::invalid_argument
  // for a wrong size.
  Image render_qpos(const std::vector<double>& qpos);

  const RenderOptions& options() const { return options_; }
  // the OpenGL backend in use and the GL renderer's name, for logs
  const OffscreenContext& context() const { return *context_; }

 private:
  void place_camera(const mjData* data);
  void adjust_scene();

  ModelPtr model_;  // the renderer's own copy
  RenderOptions options_;
  int track_body_ = -1;  // MuJoCo body id, or -1
  std::unique_ptr<OffscreenContext> context_;
  mjvScene scene_;
  mjvCamera camera_;
  mjvOption vis_options_;
  mjrContext render_context_;
  std::vector<uint8_t> rgb_;  // bottom-up pixels read back from OpenGL
  DataPtr posed_;             // render_qpos's state, made when first needed
};

}  // namespace kw
