// Is a reference walk one a body could produce (docs/design.md §4, "Plausibility": checked with
// inverse dynamics, root free, before anything is tuned on it)? The external wrench the floor must
// supply follows from the motion and the character's masses alone: set each 30 Hz frame's
// configuration, velocities and accelerations by finite differences, run MuJoCo's inverse dynamics
// with every constraint off (no contacts, no joint limits); the six free-root rows of qfrc_inverse
// are that wrench (Newton–Euler: the rate of the whole body's momentum minus gravity). From it: the
// ground reaction force, its centre of pressure on the floor and whether that lies under the feet.
//
// Ends of the clip: velocities and accelerations are central differences of the neighbouring
// frames, so only frames 1 .. n-2 are evaluated; the first and last frame (whose one-sided
// differences would be less accurate) are left out, and no difference ever reaches past the
// clip's ends, so the seam where an endless reference (reference_motion.h) wraps its cycle is
// never differenced.
#pragma once

#include <nlohmann/json.hpp>
#include <vector>

#include "motion/foot_contact.h"
#include "motion/motion.h"

namespace kw {

struct ReferenceDynamicsOptions {
  // a centre of pressure up to this far outside the support polygon still counts as inside, m
  // (the sole corners are a box's, and the contact detection is kinematic)
  double cop_tolerance_m = 0.01;
  // friction_needed only counts frames whose vertical force is at least this share of body
  // weight: near lift-off both forces go to zero and their ratio means nothing
  double friction_min_vertical_bw = 0.2;
  // which feet are on the floor (motion/foot_contact.h; docs/design.md §4's h_ref and v_ref): the
  // steady steps, and the support polygon if support == kFootContacts
  FootContactOptions contacts;
  // what the support polygon is made of
  enum class Support {
    // the sole corners that touch the floor: a rolling foot supports on its heel or toe edge
    // only, and a foot counts from the frame its heel touches down to the frame its toe leaves
    kSoleCorners,
    // all four sole corners of each foot the kinematic detection puts down (ankle low and slow):
    // it misses heel strike and push-off, when the ankle moves fast while the foot is down
    kFootContacts,
  };
  Support support = Support::kSoleCorners;
  double sole_contact_height_m = 0.01;  // kSoleCorners: a corner this low is on the floor, m
  double sole_contact_speed_mps = 0.3;  // ... if its horizontal speed (the slower of the frame's
                                        // two intervals) is below this, m/s: a swing foot
                                        // skimming the floor does not support
};

// The floor's action on the body at one evaluated frame.
struct FloorWrench {
  int frame = 0;
  Vec3 force = Vec3::Zero();   // N, world frame: the ground reaction force
  Vec3 cop = Vec3::Zero();     // centre of pressure on the floor plane z = 0 (valid if F_z > 0)
  double free_moment = 0.0;    // N m about the vertical at the COP
  bool cop_inside = false;     // within the support polygon (+ tolerance)
  double cop_outside_m = 0.0;  // distance outside the support polygon, m (0 inside); if no
                               // foot is in contact, the distance to the nearest sole corner
  int feet_in_contact = 0;     // 0, 1 or 2
  bool left_down = false, right_down = false;  // which feet the detection puts on the floor
  double sole_height_m[2] = {0.0, 0.0};        // each foot's lowest sole corner (left, right), m
  Vec3 com = Vec3::Zero();                     // whole-body centre of mass, m
};

struct ReferenceDynamics {
  double mass_kg = 0.0;      // character mass
  int frames_evaluated = 0;  // frames 1 .. n-2 of the clip
  Vec3 forward = kForward;   // the walk's mean horizontal direction (unit)
  // forward speed (m/s) over the steady steps: the swing steps without the clip's first and last
  double pelvis_speed_min_mps = 0.0, pelvis_speed_max_mps = 0.0;
  double cm_speed_min_mps = 0.0, cm_speed_max_mps = 0.0;
  double mean_speed_mps = 0.0;  // mean forward CM speed over the same frames
  // ground reaction force over the evaluated frames
  double grf_vertical_min_bw = 0.0, grf_vertical_max_bw = 0.0;  // F_z / (m g)
  double grf_horizontal_max_g = 0.0;                            // |F_h| / (m g)
  int grf_horizontal_max_frame = -1;
  double cop_outside_share = 0.0;  // share of evaluated frames whose COP is outside
  double cop_outside_max_m = 0.0;  // worst distance outside
  double friction_needed = 0.0;    // max |F_h| / F_z over frames with F_z >= min_vertical
  // the floor's moment about the vertical at the COP: its largest size, N m, and the torsional
  // friction coefficient it needs (max |M_z| / F_z over the same frames, m; MuJoCo's torsional
  // coefficient, docs/walking.md "The stance foot spins", compares with it)
  double free_moment_max_nm = 0.0;
  double torsion_needed_m = 0.0;
  std::vector<FloorWrench> wrenches;  // per evaluated frame
};

// Throws std::invalid_argument if the motion has fewer than 3 frames.
ReferenceDynamics reference_dynamics(const Skeleton& skeleton, const Motion& motion,
                                     const ReferenceDynamicsOptions& options = {});

// The summary figures (not the per-frame wrenches), field names as in `kinectwalker reference
// --json`.
nlohmann::json to_json(const ReferenceDynamics& dynamics);

// One evaluated frame's wrench, contacts and CM (`kinectwalker reference --frames`): to see where
// and when the centre of pressure leaves the feet.
nlohmann::json to_json(const FloorWrench& wrench);

}  // namespace kw
