#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "character/character.h"
#include "character/mjcf.h"
#include "input/recording.h"
#include "live/file_source.h"
#include "live/play_session.h"
#include "motion/retarget.h"
#include "performer/performance_script.h"
#include "sim/mujoco_model.h"

namespace kw {
namespace {

struct World {
  Skeleton sk = make_character();
  ModelPtr model = load_model(make_mjcf(sk));
  std::shared_ptr<const ReferenceMotion> walk = std::make_shared<const ReferenceMotion>(
      // the surging base walk: the walk the baseline θ these tests play with was tuned on
      sk, load_motion_bvh(sk, std::string(KW_DATA_DIR) + "/base_walk_surging.bvh"));
};

World& world() {
  static World w;
  return w;
}

PlaySession session() {
  return PlaySession(world().sk, world().model.get(), world().walk, ThetaSource());
}

// plays `frames` (nullptr entries: missing) and returns the session's stats
PlayStats play(const std::vector<const PersonFrame*>& frames) {
  PlaySession s = session();
  for (const PersonFrame* f : frames) s.tick(f);
  return s.stats();
}

std::vector<const PersonFrame*> pointers(const std::vector<PersonFrame>& frames) {
  std::vector<const PersonFrame*> p;
  for (const PersonFrame& f : frames) p.push_back(&f);
  return p;
}

TEST(PlaySession, CalibratesThenCopiesTheWave) {
  const auto frames = render_performance(world().sk, "wave");
  PlaySession s = session();
  for (const PersonFrame& f : frames) s.tick(&f);
  EXPECT_TRUE(s.calibrated());
  EXPECT_EQ(s.stats().frames, static_cast<long>(frames.size()));
  EXPECT_EQ(s.stats().input_frames_reused, 0);
  EXPECT_GT(s.stats().compared_frames, 200);
  // the biped's arms follow the person's within tracking lag
  EXPECT_LT(s.stats().upper_body_error_deg(), 25.0);
  EXPECT_EQ(s.stats().latency_ms.size(), frames.size());
}

TEST(PlaySession, MidFrameRunsOnceHalfwayThroughEachTick) {
  PlaySession s = session();
  std::vector<double> at;
  for (int k = 0; k < 3; ++k)
    s.tick(nullptr, [&] { at.push_back(s.walker().simulation().time()); });
  ASSERT_EQ(at.size(), 3u);
  // halfway through the 30 Hz frame: the viewer's 60 Hz state
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(at[k], (k + 0.5) / kPoseRateHz, 1.5e-3);
  EXPECT_NEAR(s.walker().simulation().time(), 3.0 / kPoseRateHz, 1e-9);
}

TEST(PlaySession, MissingFramesAreReusedAndCounted) {
  const auto frames = render_performance(world().sk, "wave");
  auto p = pointers(frames);
  int dropped = 0;
  for (size_t i = 60; i < p.size(); i += 7, ++dropped) p[i] = nullptr;
  const PlayStats s = play(p);
  EXPECT_EQ(s.input_frames_reused, dropped);
  EXPECT_EQ(s.frames, static_cast<long>(p.size()));
}

TEST(PlaySession, TrackingLossHoldsThenEasesBackToTheWalk) {
  auto frames = render_performance(world().sk, "wave");
  for (size_t i = 90; i < frames.size(); ++i) frames[i].tracking.fill(TrackingState::kNotTracked);
  PlaySession s = session();
  for (size_t i = 0; i < frames.size(); ++i) {
    s.tick(&frames[i]);
    if (i == 90 + 15) EXPECT_DOUBLE_EQ(s.person_weight(), 1.0);  // held
    if (i == 90 + 45) {
      EXPECT_GT(s.person_weight(), 0.0);  // easing out
      EXPECT_LT(s.person_weight(), 1.0);
    }
  }
  EXPECT_DOUBLE_EQ(s.person_weight(), 0.0);
  EXPECT_EQ(s.stats().tracking_lost_frames, static_cast<long>(frames.size() - 90));
}

TEST(PlaySession, NanJointsNeverReachTheTarget) {
  auto frames = render_performance(world().sk, "wave");
  for (size_t i = 80; i < frames.size(); i += 3)
    frames[i].at(Joint::kElbowLeft).x() = std::numeric_limits<double>::quiet_NaN();
  PlaySession s = session();
  for (const PersonFrame& f : frames) {
    s.tick(&f);
    ASSERT_TRUE(s.walker().simulation().qpos().allFinite());
  }
  EXPECT_GT(s.stats().tracking_lost_frames, 50);
}

TEST(PlaySession, SameInputGivesTheSameRun) {
  const auto frames = render_performance(world().sk, "lean_sideways");
  PlaySession a = session(), b = session();
  for (const PersonFrame& f : frames) {
    a.tick(&f);
    b.tick(&f);
  }
  EXPECT_EQ(a.walker().simulation().qpos(), b.walker().simulation().qpos());
  EXPECT_EQ(a.stats().falls, b.stats().falls);
}

TEST(PlaySession, LeaningGivesPAndSquattingBendsTheKnees) {
  const auto lean = render_performance(world().sk, "lean_sideways");
  PlaySession s = session();
  double max_x = 0.0;
  for (const PersonFrame& f : lean) {
    s.tick(&f);
    max_x = std::max(max_x, std::abs(s.p().x));
  }
  EXPECT_GT(max_x, 0.02);
  const auto squat = render_performance(world().sk, "squat");
  PlaySession q = session();
  double min_y = 0.0;
  for (const PersonFrame& f : squat) {
    q.tick(&f);
    min_y = std::min(min_y, q.p().y);
  }
  EXPECT_LT(min_y, -0.1);
}

TEST(PlaySession, AFallResetsTheBipedUprightAndPlayGoesOn) {
  PlaySession s = session();
  // a shove no walker survives: 3 kN sideways for 0.2 s
  s.walker().push_once(Vec3(0, 3000, 0), 0.2);
  for (int i = 0; i < 90; ++i) s.tick(nullptr);
  EXPECT_GE(s.stats().falls, 1);
  EXPECT_GT(s.walker().simulation().root_position().z(), 0.7);  // up again
  // when and why, for the result
  ASSERT_EQ(s.stats().fall_times_s.size(), static_cast<size_t>(s.stats().falls));
  EXPECT_GT(s.stats().fall_times_s[0], 0.0);
  EXPECT_LE(s.stats().fall_times_s[0], 3.0);
  EXPECT_FALSE(s.stats().first_fall_reason.empty());
}

}  // namespace
}  // namespace kw

namespace kw {
namespace {

TEST(PlaySession, ARecordedSessionReplaysExactly) {
  // play a file, recording the frames the loop used; replay the recording: the same run
  const std::string wave = std::string(KW_DATA_DIR) + "/performances/wave.csv";
  FileSource source(wave, InputFormat::kAuto, false);
  PlaySession a = session();
  std::vector<PersonFrame> recorded;
  while (!source.ended()) {
    const PersonFrame* f = source.next();
    if (f) recorded.push_back(*f);
    a.tick(f);
  }
  const std::string rec = ::testing::TempDir() + "/replay.rec";
  write_recording(rec, recorded);
  FileSource replay(rec, InputFormat::kAuto, false);
  PlaySession b = session();
  while (!replay.ended()) b.tick(replay.next());
  EXPECT_EQ(a.stats().frames, b.stats().frames);
  EXPECT_EQ(a.stats().falls, b.stats().falls);
  EXPECT_EQ(a.walker().simulation().qpos(), b.walker().simulation().qpos());
}

}  // namespace
}  // namespace kw
