#include "live/viewer_stream.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "character/character.h"
#include "character/mjcf.h"
#include "live/file_source.h"
#include "motion/retarget.h"
#include "performer/performance_script.h"
#include "sim/mujoco_model.h"

namespace kw {
namespace {

TEST(ViewerStream, SceneListsEveryBodyAndTheChoices) {
  const Skeleton sk = make_character();
  ViewerStream v(sk, "routine:mixed");
  v.set_choices({"mixed", "wave", "live"}, {"none"});
  const nlohmann::json scene = nlohmann::json::parse(v.scene_message());
  EXPECT_EQ(scene["type"], "scene");
  EXPECT_EQ(scene["version"], 1);
  ASSERT_EQ(scene["bodies"].size(), static_cast<size_t>(sk.size()));
  EXPECT_EQ(scene["bodies"][0]["name"], sk.bodies[0].name);
  EXPECT_EQ(scene["bodies"][0]["parent"], -1);
  EXPECT_EQ(scene["source"], "routine:mixed");
  EXPECT_EQ(scene["recordings"], nlohmann::json({"mixed", "wave", "live"}));
  EXPECT_EQ(scene["games"], nlohmann::json({"none"}));
  v.set_source("ws");
  EXPECT_EQ(nlohmann::json::parse(v.scene_message())["source"], "ws");
}

TEST(FileSource, PlaysAPerformanceFromMemory) {
  const Skeleton sk = make_character();
  Performance p;
  p.frames = render_performance(sk, "stand");
  p.format = "routine";
  const size_t n = p.frames.size();
  FileSource source(std::move(p), /*loop=*/false);
  EXPECT_NEAR(source.duration_s(), n / kPoseRateHz, 1e-9);
  size_t played = 0;
  while (!source.ended()) played += source.next() != nullptr;
  EXPECT_EQ(played, n);
}

}  // namespace
}  // namespace kw
