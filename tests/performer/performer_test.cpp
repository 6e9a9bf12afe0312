#include <gtest/gtest.h>

#include <cmath>

#include "character/character.h"
#include "character/mjcf.h"
#include "kinematics/center_of_mass.h"
#include "kinematics/forward_kinematics.h"
#include "performer/calibration.h"
#include "performer/performance_edit.h"
#include "performer/performance_script.h"
#include "sim/fall_detector.h"

namespace kw {
namespace {

class PerformerTest : public ::testing::Test {
 protected:
  Skeleton sk = make_character();

  // the person standing, then holding `key`, seen by `camera`; returns the held frame's pose
  PersonPose seen_holding(const PerformanceKey& key, const VirtualCamera& camera,
                          Calibration* calibration_out = nullptr) {
    std::vector<PersonFrame> standing;
    for (int i = 0; i < 30; ++i)
      standing.push_back(kinect_frame(sk, performance_pose(sk, {}), camera, i / 30.0));
    const Calibration c = calibrate(standing, sk);
    if (calibration_out) *calibration_out = c;
    return person_pose(kinect_frame(sk, performance_pose(sk, key), camera, 1.0), c);
  }
};

TEST_F(PerformerTest, CalibrationRecoversCameraTiltFloorAndScale) {
  VirtualCamera camera;
  camera.tilt_deg = 12.0;
  camera.roll_deg = 3.0;
  const std::vector<PersonFrame> frames = render_performance(sk, "stand", camera, 0.004, 7);
  const Calibration c = calibrate(frames, sk);
  const double expected_tilt = to_deg(std::acos(std::cos(deg(12.0)) * std::cos(deg(3.0))));
  EXPECT_NEAR(c.tilt_deg, expected_tilt, 0.7);
  EXPECT_NEAR(c.scale, 1.0, 0.02);
  EXPECT_NEAR(c.standing_pelvis_height * c.scale, standing_pelvis_height(sk), 0.02);
  EXPECT_TRUE(c.legs_tracked);
  // the calibrated world puts the standing pelvis over the origin at its height
  const Vec3 pelvis = c.to_world(frames[10].at(Joint::kSpineBase));
  EXPECT_NEAR(pelvis.head<2>().norm(), 0.0, 0.02);
  EXPECT_NEAR(pelvis.z(), standing_pelvis_height(sk), 0.02);
}

TEST_F(PerformerTest, CalibrationRefusesAnEmptyStart) {
  std::vector<PersonFrame> frames(40);
  for (PersonFrame& f : frames) f.body_present = false;
  EXPECT_THROW(calibrate(frames, sk), std::invalid_argument);
}

TEST_F(PerformerTest, UpperBodyIsCopiedFromTheBoneDirections) {
  VirtualCamera camera;
  camera.tilt_deg = 10.0;
  for (const char* name : {"wave", "lean_sideways", "lean_forward_back"}) {
    for (const PerformanceKey& key : performance_keys(name)) {
      const PersonPose person = seen_holding(key, camera);
      Pose pose = Pose::rest(sk, Vec3(0, 0, 0.9));
      apply_upper_body(sk, person, pose);
      EXPECT_LT(upper_body_error_deg(sk, person, pose), 2.0) << name << " at " << key.t;
    }
  }
}

TEST_F(PerformerTest, PerformanceParametersOfALeanEqualTheLean) {
  for (auto [forward, left] : {std::pair{20.0, 0.0}, {-10.0, 0.0}, {0.0, 15.0}, {0.0, -15.0}}) {
    PerformanceKey lean;
    lean.lean_forward = forward;
    lean.lean_left = left;
    const PersonPose person = seen_holding(lean, VirtualCamera{});
    const Pose base = Pose::rest(sk, Vec3(0, 0, standing_pelvis_height(sk)));
    Pose performed = base;
    apply_upper_body(sk, person, performed);
    const ModulationParams p = performance_parameters(sk, performed, base, 0.0);
    // the character's own lean, measured directly
    const Eigen::Vector2d truth = upper_body_com_offset(sk, performance_pose(sk, lean), base);
    EXPECT_NEAR(p.x, truth.x(), 0.01) << forward << " " << left;
    EXPECT_NEAR(p.z, truth.y(), 0.01) << forward << " " << left;
    // and it has the lean's direction and a sensible size
    if (forward != 0.0) EXPECT_GT(p.z * forward, 0.02 * std::abs(forward) / 20.0);
    if (left != 0.0) EXPECT_GT(p.x * left, 0.0);
  }
}

TEST_F(PerformerTest, SquatGivesThePelvisOffset) {
  PerformanceKey squat;
  squat.pelvis_drop = 0.15;
  Calibration c;
  const PersonPose person = seen_holding(squat, VirtualCamera{}, &c);
  EXPECT_NEAR(pelvis_offset(person, c), -0.15, 0.01);
}

TEST_F(PerformerTest, ClampToGridKeepsTheOptimisedRange) {
  const ModulationParams p = clamp_to_grid({0.5, 0.3, -0.9});
  EXPECT_DOUBLE_EQ(p.x, 0.2);
  EXPECT_DOUBLE_EQ(p.y, 0.0);
  EXPECT_DOUBLE_EQ(p.z, -0.2);
}

TEST_F(PerformerTest, PerformancesAreDeterministicAndStartStanding) {
  for (const std::string& name : performance_names()) {
    const auto a = render_performance(sk, name);
    const auto b = render_performance(sk, name);
    ASSERT_EQ(a.size(), b.size());
    EXPECT_GT(a.size(), 300u) << name;
    EXPECT_EQ(a[100].positions, b[100].positions);
    EXPECT_NO_THROW(calibrate(a, sk)) << name;
  }
  EXPECT_GT(render_performance(sk, "mixed").size() / kPoseRateHz, 50.0);
  EXPECT_THROW(performance_keys("juggle"), std::invalid_argument);
}

// the routine posed at 30 Hz as qpos (kw render --performance): both ends included, each frame
// pose_to_qpos of the pose at its time (after the 1.5 s of standing), nothing for a backward range
TEST_F(PerformerTest, PerformanceQposPosesEveryThirtiethOfASecond) {
  const ModelPtr model = load_model(make_mjcf(sk));
  const std::vector<PerformanceKey> keys = performance_keys("wave");
  const std::vector<std::vector<double>> qpos = performance_qpos(sk, model.get(), keys, 2.0, 3.0);
  ASSERT_EQ(qpos.size(), 31u);
  std::vector<double> expected(model->qpos0, model->qpos0 + model->nq);
  pose_to_qpos(sk, model.get(), performance_pose(sk, performance_key_at(keys, 2.0 + 10 / 30.0)),
               expected.data());
  EXPECT_EQ(qpos[10], expected);
  EXPECT_NE(qpos[0], qpos[30]);
  EXPECT_TRUE(performance_qpos(sk, model.get(), keys, 1.0, 0.5).empty());
  EXPECT_TRUE(performance_qpos(sk, model.get(), keys, -0.1, 0.5).empty());
}

}  // namespace
}  // namespace kw
