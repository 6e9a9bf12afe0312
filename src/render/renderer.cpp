#include "render/renderer.h"

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <utility>

namespace kw {
namespace {

// MuJoCo's default geom colour (mjCGeom), which the character's geoms keep
bool is_default_grey(const float* rgba) {
  return rgba[0] == 0.5f && rgba[1] == 0.5f && rgba[2] == 0.5f && rgba[3] == 1.0f;
}

void set3(float* dst, float a, float b, float c) {
  dst[0] = a;
  dst[1] = b;
  dst[2] = c;
}

}  // namespace

OffscreenRenderer::OffscreenRenderer(const mjModel* model, RenderOptions options)
    : options_(std::move(options)) {
  if (model == nullptr) throw std::invalid_argument("OffscreenRenderer: no model");
  if (options_.width <= 0 || options_.height <= 0)
    throw std::invalid_argument("OffscreenRenderer: image size " + std::to_string(options_.width) +
                                " x " + std::to_string(options_.height) + " is not positive");
  if (!(options_.distance > 0) || !(options_.shadow_extent > 0) || options_.shadow_map_size < 1 ||
      options_.multisamples < 0 || !(options_.fog_end > options_.fog_start))
    throw std::invalid_argument(
        "OffscreenRenderer: distance, shadow_extent and shadow_map_size must be positive, "
        "multisamples not negative and fog_end beyond fog_start");
  if (!options_.track_body.empty()) {
    track_body_ = mj_name2id(model, mjOBJ_BODY, options_.track_body.c_str());
    if (track_body_ < 0)
      throw std::invalid_argument("OffscreenRenderer: the model has no body '" +
                                  options_.track_body + "' to track");
  }

  // the copy carries the visual settings; its structure is the caller's, so their mjData fit it
  model_.reset(mj_copyModel(nullptr, model));
  if (!model_) throw std::runtime_error("OffscreenRenderer: could not copy the model");
  mjVisual& vis = model_->vis;
  vis.global.offwidth = std::max(vis.global.offwidth, options_.width);
  vis.global.offheight = std::max(vis.global.offheight, options_.height);
  vis.global.fovy = static_cast<float>(options_.fovy);
  vis.quality.shadowsize = options_.shadow_map_size;
  vis.quality.offsamples = options_.multisamples;
  vis.headlight.active = 1;
  const float amb = options_.headlight_ambient, dif = options_.headlight_diffuse,
              spec = options_.headlight_specular;
  set3(vis.headlight.ambient, amb, amb, amb);
  set3(vis.headlight.diffuse, dif, dif, dif);
  set3(vis.headlight.specular, spec, spec, spec);
  // MuJoCo scales the fog distances by the model's extent
  const double extent = model_->stat.extent > 0 ? model_->stat.extent : 1.0;
  vis.map.fogstart = static_cast<float>(options_.fog_start / extent);
  vis.map.fogend = static_cast<float>(options_.fog_end / extent);
  // a directional light's shadow map covers +-extent * shadowclip about the light's axis
  vis.map.shadowclip = static_cast<float>(options_.shadow_extent / extent);
  for (int i = 0; i < 3; ++i) vis.rgba.fog[i] = options_.background[i];
  vis.rgba.fog[3] = 1.0f;

  // the GL context must be current before MuJoCo's render context is made
  context_ = std::make_unique<OffscreenContext>(options_.backend);

  mjv_defaultScene(&scene_);
  mjv_defaultCamera(&camera_);
  mjv_defaultOption(&vis_options_);
  mjr_defaultContext(&render_context_);
  mjv_makeScene(model_.get(), &scene_, options_.max_geoms);
  mjr_makeContext(model_.get(), &render_context_, mjFONTSCALE_100);
  if (render_context_.offWidth < options_.width || render_context_.offHeight < options_.height) {
    mjr_freeContext(&render_context_);
    mjv_freeScene(&scene_);
    throw std::runtime_error("OffscreenRenderer: MuJoCo made a smaller offscreen buffer than " +
                             std::to_string(options_.width) + " x " +
                             std::to_string(options_.height));
  }
  mjr_setBuffer(mjFB_OFFSCREEN, &render_context_);

  scene_.flags[mjRND_SHADOW] = options_.shadows;
  scene_.flags[mjRND_FOG] = options_.fog;
  scene_.flags[mjRND_SKYBOX] = 1;
}

OffscreenRenderer::~OffscreenRenderer() {
  // MuJoCo frees GL objects, so the context has to be current
  try {
    context_->make_current();
  } catch (...) {
    // nothing better to do in a destructor; the GL objects die with the context
  }
  mjr_freeContext(&render_context_);
  mjv_freeScene(&scene_);
}

void OffscreenRenderer::place_camera(const mjData* d) {
  camera_.type = mjCAMERA_FREE;
  Vec3 lookat = options_.lookat;
  if (track_body_ >= 0) {
    const mjtNum* p = d->xpos + 3 * track_body_;
    lookat = Vec3(p[0], p[1], options_.lookat_height >= 0 ? options_.lookat_height : p[2]);
  }
  for (int i = 0; i < 3; ++i) camera_.lookat[i] = lookat[i];
  camera_.distance = options_.distance;
  camera_.azimuth = options_.azimuth;
  camera_.elevation = options_.elevation;
}

void OffscreenRenderer::adjust_scene() {
  // the character's geoms keep MuJoCo's grey in the model; give them a colour that reads well
  if (options_.default_geom_rgba[3] > 0.0f) {
    for (int i = 0; i < scene_.ngeom; ++i) {
      mjvGeom& g = scene_.geoms[i];
      if (g.objtype != mjOBJ_GEOM || g.objid < 0) continue;
      // the world's geoms (the floor) and geoms with a material or a colour of their own stay
      const int id = g.objid;
      if (model_->geom_bodyid[id] == 0 || model_->geom_matid[id] >= 0 ||
          !is_default_grey(model_->geom_rgba + 4 * id))
        continue;
      std::copy(options_.default_geom_rgba.begin(), options_.default_geom_rgba.end(), g.rgba);
    }
  }

  // the key light follows the look-at point, so its shadow map always covers the character
  if (options_.key_light && scene_.nlight < mjMAXLIGHT) {
    mjvLight& light = scene_.lights[scene_.nlight++];
    std::memset(&light, 0, sizeof light);
    const Vec3 target(camera_.lookat[0], camera_.lookat[1], camera_.lookat[2]);
    const Vec3 pos = target + options_.key_light_offset;
    const Vec3 dir = (target - pos).normalized();
    for (int i = 0; i < 3; ++i) {
      light.pos[i] = static_cast<float>(pos[i]);
      light.dir[i] = static_cast<float>(dir[i]);
    }
    // a sun: even light everywhere, unlike a spot light whose cone edge shows on the floor
    light.directional = 1;
    set3(light.attenuation, 1.0f, 0.0f, 0.0f);
    light.cutoff = 180.0f;
    const float k = options_.key_light_diffuse;
    set3(light.diffuse, k, k, k);
    set3(light.specular, 0.2f, 0.2f, 0.2f);
    light.castshadow = options_.shadows;
  }
}

Image OffscreenRenderer::render_qpos(const std::vector<double>& qpos) {
  if (static_cast<int>(qpos.size()) != model_->nq)
    throw std::invalid_argument("OffscreenRenderer::render_qpos: " + std::to_string(qpos.size()) +
                                " values for nq " + std::to_string(model_->nq));
  if (!posed_) posed_ = make_data(model_.get());
  std::copy(qpos.begin(), qpos.end(), posed_->qpos);
  mj_forward(model_.get(), posed_.get());
  return render(posed_.get());
}

Image OffscreenRenderer::render(const mjData* data) {
  if (data == nullptr) throw std::invalid_argument("OffscreenRenderer::render: no data");
  context_->make_current();
  place_camera(data);
  // mjv_updateScene only reads the data, though its signature is not const
  mjv_updateScene(model_.get(), const_cast<mjData*>(data), &vis_options_, nullptr, &camera_,
                  mjCAT_ALL, &scene_);
  adjust_scene();

  const mjrRect viewport = {0, 0, options_.width, options_.height};
  mjr_setBuffer(mjFB_OFFSCREEN, &render_context_);
  mjr_render(viewport, &scene_, &render_context_);

  const int w = options_.width, h = options_.height;
  rgb_.resize(3 * static_cast<size_t>(w) * h);
  mjr_readPixels(rgb_.data(), nullptr, viewport, &render_context_);

  // OpenGL's rows start at the bottom
  Image image(w, h);
  const size_t row = 3 * static_cast<size_t>(w);
  for (int y = 0; y < h; ++y)
    std::memcpy(image.rgb.data() + y * row, rgb_.data() + (h - 1 - y) * row, row);
  return image;
}

}  // namespace kw
