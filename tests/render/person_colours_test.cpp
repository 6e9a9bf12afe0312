#include "render/person_colours.h"

#include <gtest/gtest.h>

#include <array>

#include "character/character.h"
#include "character/mjcf.h"
#include "sim/mujoco_model.h"

namespace kw {
namespace {

std::array<float, 4> rgba_of(const mjModel* m, const char* body) {
  const int g = m->body_geomadr[mj_name2id(m, mjOBJ_BODY, body)];
  return {m->geom_rgba[4 * g], m->geom_rgba[4 * g + 1], m->geom_rgba[4 * g + 2],
          m->geom_rgba[4 * g + 3]};
}

TEST(DressAsPerson, SkinShirtTrousersAndShoesTheFloorUnchanged) {
  const Skeleton sk = make_character();
  ModelPtr model = load_model(make_mjcf(sk));
  const int floor = mj_name2id(model.get(), mjOBJ_GEOM, kFloorGeomName);
  const std::array<float, 4> floor_before = {
      model->geom_rgba[4 * floor], model->geom_rgba[4 * floor + 1], model->geom_rgba[4 * floor + 2],
      model->geom_rgba[4 * floor + 3]};
  const PersonColours c;
  dress_as_person(model.get(), c);
  EXPECT_EQ(rgba_of(model.get(), "head"), c.skin);
  EXPECT_EQ(rgba_of(model.get(), "forearm_l"), c.skin);
  EXPECT_EQ(rgba_of(model.get(), "chest"), c.shirt);
  EXPECT_EQ(rgba_of(model.get(), "foot_r"), c.shoes);
  EXPECT_EQ(rgba_of(model.get(), "shin_l"), c.trousers);
  for (int k = 0; k < 4; ++k) EXPECT_EQ(model->geom_rgba[4 * floor + k], floor_before[k]);
}

}  // namespace
}  // namespace kw
