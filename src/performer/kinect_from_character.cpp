#include "performer/kinect_from_character.h"

#include "character/anthropometry.h"
#include "character/character.h"
#include "kinematics/forward_kinematics.h"

namespace kw {

Vec3 VirtualCamera::to_camera(const Vec3& w) const {
  // the level camera looks along world -x, back at the person: its x (the sensor's left) is
  // world -y, its y is up, its z (toward the person) is world -x
  const Vec3 rel = w - Vec3(distance, 0.0, height);
  const Vec3 level(-rel.y(), rel.z(), -rel.x());
  // pitched down by tilt (a positive turn about the camera's x lowers its z), then rolled
  const Quat pitch(Eigen::AngleAxisd(deg(tilt_deg), Vec3::UnitX()));
  const Quat roll(Eigen::AngleAxisd(deg(roll_deg), Vec3::UnitZ()));
  return (roll * pitch).conjugate() * level;
}

PersonFrame kinect_frame(const Skeleton& sk, const Pose& pose, const VirtualCamera& cam, double t) {
  namespace A = anthropometry;
  const GlobalPose g = forward_kinematics(sk, pose);
  auto point = [&](int body, const Vec3& local) {
    return Vec3(g.positions[body] + g.orientations[body] * local);
  };
  const double s = sk.bodies[kShinL].offset.norm() / A::kThigh.length;  // character scale
  PersonFrame f;
  f.time_s = t;
  auto set = [&](Joint j, const Vec3& world) {
    f.at(j) = cam.to_camera(world);
    f.tracking[static_cast<int>(j)] = TrackingState::kTracked;
  };
  // the spine joints as the camera estimates them: along each trunk segment's axis from the
  // spine base (so the bone directions are the segments' own)
  const Vec3 spine_base = g.positions[kPelvis];
  const Vec3 spine_mid = spine_base + g.orientations[kAbdomen] *
                                          Vec3(0, 0, sk.bodies[kAbdomen].offset.norm() +
                                                         sk.bodies[kChest].offset.norm());
  const Vec3 spine_shoulder =
      spine_mid + g.orientations[kChest] * Vec3(0, 0, sk.bodies[kHead].offset.norm());
  set(Joint::kSpineBase, spine_base);
  set(Joint::kSpineMid, spine_mid);
  set(Joint::kSpineShoulder, spine_shoulder);
  set(Joint::kNeck, spine_shoulder + g.orientations[kHead] * Vec3(0, 0, 0.04 * s));
  set(Joint::kHead, spine_shoulder + g.orientations[kHead] * Vec3(0, 0, 0.13 * s));
  const double forearm = A::kForearm.length * s, hand = A::kHand.length * s;
  for (auto [upper, fore, shoulder, elbow, wrist, hand_j, tip, thumb, y] :
       {std::tuple{kUpperArmL, kForearmL, Joint::kShoulderLeft, Joint::kElbowLeft,
                   Joint::kWristLeft, Joint::kHandLeft, Joint::kHandTipLeft, Joint::kThumbLeft,
                   1.0},
        std::tuple{kUpperArmR, kForearmR, Joint::kShoulderRight, Joint::kElbowRight,
                   Joint::kWristRight, Joint::kHandRight, Joint::kHandTipRight, Joint::kThumbRight,
                   -1.0}}) {
    set(shoulder, g.positions[upper]);
    set(elbow, g.positions[fore]);
    set(wrist, point(fore, {0, 0, -forearm}));
    set(hand_j, point(fore, {0, 0, -forearm - 0.5 * hand}));
    set(tip, point(fore, {0, 0, -forearm - hand}));
    set(thumb, point(fore, {0.03 * s, 0.02 * y * s, -forearm - 0.4 * hand}));
  }
  for (auto [thigh, shin, foot, hip, knee, ankle, toe] :
       {std::tuple{kThighL, kShinL, kFootL, Joint::kHipLeft, Joint::kKneeLeft, Joint::kAnkleLeft,
                   Joint::kFootLeft},
        std::tuple{kThighR, kShinR, kFootR, Joint::kHipRight, Joint::kKneeRight, Joint::kAnkleRight,
                   Joint::kFootRight}}) {
    set(hip, g.positions[thigh]);
    set(knee, g.positions[shin]);
    set(ankle, g.positions[foot]);
    set(toe, point(foot, {0.12 * s, 0, -0.05 * s}));
  }
  f.hand_left = f.hand_right = HandState::kOpen;
  return f;
}

}  // namespace kw
