// MJCF text for MuJoCo, generated from the one skeleton definition (docs/design.md §3), so the
// simulated body's masses, centres of mass, joints and shapes are the skeleton's by construction.
//
// The model has no actuators: the controller writes joint torques into qfrc_applied
// (docs/design.md §6), and torque limits are a controller setting, not part of the model. Game
// objects (docs/design.md §11) are added through MjcfOptions::extra_bodies_xml.
//
// Collision filtering: MuJoCo makes a contact between two geoms when
// (contype1 & conaffinity2) || (contype2 & conaffinity1). With the defaults below the character
// (contype 2, conaffinity 1) never collides with itself (2 & 1 == 0), does collide with the floor
// (contype 1, conaffinity 3), and collides with any extra body that keeps MuJoCo's geom defaults
// (contype 1, conaffinity 1).
#pragma once

#include <cmath>

#include <string>
#include <utility>
#include <vector>

#include "character/skeleton.h"

namespace kw {

// Time integration of the simulation (MuJoCo's mjtIntegrator).
enum class MjIntegrator { kEuler, kRk4, kImplicit };
// Constraint solver (mjtSolver); the hybrid dynamics relies on Newton converging
// (docs/design.md §6).
enum class MjSolver { kPgs, kCg, kNewton };
// Friction cone (mjtCone).
enum class MjCone { kPyramidal, kElliptic };

// Everything about the simulated world that is not the character itself.
struct MjcfOptions {
  // physics
  double timestep = 1.0 / (kPoseRateHz * kSubstepsPerPose);  // s; 1/900 (docs/design.md §2)
  Vec3 gravity = -kGravity * kUp;                            // m/s^2
  MjIntegrator integrator = MjIntegrator::kEuler;
  MjSolver solver = MjSolver::kNewton;
  MjCone cone = MjCone::kPyramidal;
  int solver_iterations = 100;  // maximum constraint solver iterations per step
  // the solver's early-termination threshold; tight because Newton converges quadratically and
  // the hybrid dynamics (docs/design.md §6) needs a converged forward solve
  double solver_tolerance = 1e-10;

  // contacts (applied to every geom through the model's default class)
  double friction = 1.0;             // sliding friction coefficient (MuJoCo takes a pair's max)
  double rolling_friction = 0.0001;  // m; MuJoCo's default
  double solref_timeconst = 0.02;    // s; contact time constant (much softer is unstable, §6)
  double solref_dampratio = 1.0;     // contact damping ratio (1 = critical)
  // A sole bears on the floor over a patch, not at the box's corners, and a patch resists
  // spinning: with point contacts alone (condim 3) a foot on its edge or a corner turned freely
  // under the swinging leg's yaw torque and the walk turned with it (docs/walking.md, "The stance
  // foot spins"). condim 4 adds torsional friction, its coefficient (a length) that of a disc of
  // this radius under uniform pressure with the sliding friction: (2/3) mu R (Coulomb). 6 cm is
  // the disc of half the character's sole (25.8 x 9.6 cm): the heel or the forefoot bearing alone.
  int condim = 4;  // contact dimensionality: normal, 2-D sliding friction, torsional friction
  double contact_patch_radius = 0.06;  // m
  double torsional_friction() const { return 2.0 / 3.0 * friction * contact_patch_radius; }
  // room in mjData's contact list and constraint arrays: 100 contacts of 6 pyramidal rows each
  // (2 (condim - 1)) plus joint limits; raise them for scenes with many game objects
  int max_contacts = 100;         // nconmax: contacts the model has room for
  int max_constraint_rows = 700;  // njmax: scalar constraint rows

  // floor
  bool include_floor = true;
  double floor_half_size = 50.0;  // m; the plane collides everywhere, this is only its drawn extent
  int floor_contype = 1;
  int floor_conaffinity = 3;

  // drawing only, no effect on the physics (render/renderer.h)
  bool floor_checker = true;        // a checker texture on the floor
  double floor_checker_size = 0.5;  // m; edge of one checker square
  // a plain light sky (a flat skybox texture) instead of MuJoCo's black background; with fog on,
  // the renderer paints it in its own background colour
  bool plain_sky = true;
  Vec3 sky_rgb = Vec3(0.88, 0.91, 0.95);  // 0..1

  // character
  int character_contype = 2;
  int character_conaffinity = 1;
  // kg m^2 on every internal joint DoF (never on the free root). It adds to M_ii only, so under the
  // hybrid dynamics (docs/design.md §6) it changes an internal torque by armature * qacc but never
  // the root's motion; for a PD servo it keeps the light feet and forearms stable at 1/900 s.
  double joint_armature = 0.001;
  // N m s/rad on every internal joint DoF. Kept 0: MuJoCo's Euler step integrates damping
  // implicitly, so with damping the step's accelerations differ from mj_inverse's
  // (docs/design.md §6).
  double joint_damping = 0.0;

  // MJCF appended inside <worldbody> after the character and the floor (game objects)
  std::string extra_bodies_xml;
  // MJCF appended inside a skeleton body, after its joint and geom: (body name, xml) pairs, e.g.
  // a game's stick or gun as a jointless child body of a forearm, welded to it so that its mass
  // and inertia are part of the character's dynamics. Names that are not the skeleton's are
  // refused by make_mjcf
  std::vector<std::pair<std::string, std::string>> body_attachments_xml;
  std::string model_name = "kinectwalker";
};

// Contact stiffness × `factor`: MuJoCo's contact spring goes as 1/timeconst² at a fixed damping
// ratio, so the time constant shrinks by √factor (the suite's and the commands'
// --contact-stiffness).
inline void scale_contact_stiffness(MjcfOptions& o, double factor) {
  o.solref_timeconst /= std::sqrt(factor);
}

// The soles' contact patch of `radius` m (torsional friction); 0 gives point contacts, condim 3
// (the commands' --contact-patch).
inline void set_contact_patch(MjcfOptions& o, double radius) {
  o.condim = radius > 0.0 ? 4 : 3;
  o.contact_patch_radius = radius;
}

inline MjcfOptions default_mjcf_options() {
  return {};
}

// MuJoCo names derived from the skeleton's body names: the body has the skeleton's name, its
// joint is "<body>_joint" and its geom "<body>_geom". The floor geom is named kFloorGeomName.
inline constexpr const char* kFloorGeomName = "floor";
std::string mjcf_joint_name(const Body& body);
std::string mjcf_geom_name(const Body& body);

// Numbers in MJCF attributes: 17 significant digits (every double reads back the same), -0 as 0;
// a vector as "x y z". For other code that writes MJCF (the games' objects).
std::string mjcf_number(double x);
std::string mjcf_vec(const Vec3& v);

// The MJCF document of the skeleton in the world described by `options`: one <body> per skeleton
// body nested by parent at its offset (identity orientation, so qpos = 0 / identity quaternions is
// the rest pose), a free joint on the root, ball joints and limited hinges at the body origins, and
// one geom per body whose mass is the body's and whose centre is Body::com_local(). Numbers are
// written with 17 significant digits, so the model reproduces the skeleton exactly. Throws
// std::invalid_argument if the skeleton is not one tree with a free root listed parent first.
std::string make_mjcf(const Skeleton& skeleton,
                      const MjcfOptions& options = default_mjcf_options());

}  // namespace kw
