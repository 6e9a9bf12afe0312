// Putting a captured walk's feet on the character's floor (docs/design.md §4). The character's
// foot is one rigid box from heel to toe tip; a person's foot bends at the toes. Retargeted
// rotation for rotation, a push-off's heel rise turns the box about the ankle and sinks its toe
// corner ~3 cm below the sole of the flat foot, and a capture's floor need not be level in the
// clip's frame (CMU 02_01 rises 6 cm over 3 m). Both would leave the flat stance foot hovering.
// And the box has no subtalar joint: a captured foot's inversion or eversion about its long axis
// (CMU 02_01: about 20 degrees in stance) stands it on one edge.
#pragma once

#include "character/skeleton.h"
#include "motion/motion.h"

namespace kw {

// Levels every foot about its long axis (the heel-to-toe axis keeps its yaw and pitch), then
// shifts every frame vertically so the feet that stand flat and still stand on z = 0 (the floor
// followed over the clip, not fitted once), then turns any foot whose sole corner is still below
// the floor about its own lateral axis through the ankle until that corner is on it: the push-off
// pivots on the toe tip, the heel strike on the heel, as a rigid foot can. In mid-swing the floor
// is raised for this by up to a person's minimum toe clearance, 1.3 cm: the box's toe end, longer
// and stiffer than toes, would otherwise graze the floor where the person's toes cleared it.
void ground_feet(const Skeleton& skeleton, Motion& motion);

}  // namespace kw
