#include "sim/fall_detector.h"

#include <cmath>
#include <cstdio>

#include "character/character.h"

namespace kw {
namespace {

const char* warning_name(int w) {
  switch (w) {
    case mjWARN_INERTIA:
      return "singular inertia";
    case mjWARN_CONTACTFULL:
      return "contact list full";
    case mjWARN_CNSTRFULL:
      return "constraint list full";
    case mjWARN_VGEOMFULL:
      return "visual geom list full";
    case mjWARN_BADQPOS:
      return "bad qpos";
    case mjWARN_BADQVEL:
      return "bad qvel";
    case mjWARN_BADQACC:
      return "bad qacc";
    case mjWARN_BADCTRL:
      return "bad ctrl";
  }
  return "unknown warning";
}

// index of the first non-finite entry, -1 if all are finite
int first_non_finite(const double* v, int n) {
  for (int i = 0; i < n; ++i)
    if (!std::isfinite(v[i])) return i;
  return -1;
}

FallCheck fall(FallReason reason, const char* format, auto... args) {
  char text[160];
  std::snprintf(text, sizeof text, format, args...);
  return {true, reason, text};
}

}  // namespace

double standing_pelvis_height(const Skeleton& sk) {
  // rest pose: every frame is aligned with the world, so the heights are the offsets' z
  const Leg l = kLeftLeg;
  const double hip_to_ankle =
      sk[l.thigh].offset.z() + sk[l.shin].offset.z() + sk[l.foot].offset.z();
  return -hip_to_ankle + flat_foot_ankle_height(sk);
}

FallCheck check_fall(const Simulation& sim, const FallOptions& o) {
  const mjModel* m = sim.model();
  const mjData* d = sim.data();

  // diverged numbers first: nothing else can be trusted then
  const struct {
    const char* name;
    const double* v;
    int n;
  } arrays[] = {{"qpos", d->qpos, m->nq}, {"qvel", d->qvel, m->nv}, {"qacc", d->qacc, m->nv}};
  for (const auto& a : arrays)
    if (const int i = first_non_finite(a.v, a.n); i >= 0)
      return fall(FallReason::kNonFinite, "%s[%d] is %g", a.name, i, a.v[i]);

  // MuJoCo resets the state when it meets bad numbers, so its warning is the only trace
  if (o.mujoco_warning_is_fall)
    for (int w = 0; w < mjNWARNING; ++w)
      // a viewer's full scene says nothing about the simulation
      if (w != mjWARN_VGEOMFULL && d->warning[w].number > 0)
        return fall(FallReason::kMujocoWarning, "MuJoCo warning: %s (%d times, last info %d)",
                    warning_name(w), d->warning[w].number, d->warning[w].lastinfo);

  // the character's DoFs only: a game's small stone may spin far faster than any joint
  const int root = sim.body_map().dof_adr[0];
  const auto too_fast = [&](int i) { return std::abs(d->qvel[i]) > o.max_speed; };
  for (int i = root; i < root + 6; ++i)
    if (too_fast(i))
      return fall(FallReason::kExcessiveSpeed, "qvel[%d] = %g, above %g", i, d->qvel[i],
                  o.max_speed);
  for (int i : sim.internal_dofs())
    if (too_fast(i))
      return fall(FallReason::kExcessiveSpeed, "qvel[%d] = %g, above %g", i, d->qvel[i],
                  o.max_speed);

  const double floor_height = o.min_pelvis_height_fraction * standing_pelvis_height(sim.skeleton());
  const double pelvis = sim.root_position().z();
  if (pelvis < floor_height)
    return fall(FallReason::kPelvisLow, "pelvis at %.3f m, below %.3f m", pelvis, floor_height);

  if (int body = -1; o.non_foot_contact_is_fall && sim.non_foot_floor_contact(&body))
    return fall(FallReason::kBodyContact, "%s touches the floor",
                sim.skeleton()[body].name.c_str());

  return {};
}

const char* fall_reason_name(FallReason r) {
  switch (r) {
    case FallReason::kNone:
      return "none";
    case FallReason::kNonFinite:
      return "non-finite";
    case FallReason::kMujocoWarning:
      return "mujoco-warning";
    case FallReason::kExcessiveSpeed:
      return "excessive-speed";
    case FallReason::kPelvisLow:
      return "pelvis-low";
    case FallReason::kBodyContact:
      return "body-contact";
  }
  return "unknown";
}

}  // namespace kw
