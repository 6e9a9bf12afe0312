// Mends of defects in how the controller feeds the tracked motion forward (docs/walking.md, "The
// feed-forward mended"), and their names on the command line and in θ files' controller blocks.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace kw {

// Mends of defects in how the tracked motion is fed forward (docs/walking.md, "The feed-forward
// mended"). Each is off in the legacy controller, whose θ and tables were tuned with the defects;
// mended_controller_settings() turns them all on. Each has a test that fails without it.
struct FeedforwardMends {
  // the reference before its first frame is extrapolated quadratically from frames 0..2, so the
  // first frame's rates are second-order one-sided differences (a one-sided difference gave half
  // the rate and a spurious acceleration), and the start velocity is the same rate
  bool first_frame_rates = false;
  // rule 1 aims the stance foot at slerp(simulated, reference, g): its ankle gets g of the
  // reference's feed-forward rates (the reference flattening the foot after heel strike drove
  // the already flat simulated foot past flat into the floor)
  bool stance_foot_weight = false;
  // a step being extended feeds forward its own continuation (constant joint rates, the stance
  // leg held) and its own velocity, not the next step's frozen loading frame; v_d in an extension
  // is one frame's displacement, not n frames' (it came out n times too large)
  bool extension_rates = false;
  // v_d alone of extension_rates: one frame's displacement of the extension, the feed-forward
  // left as legacy (the feed-forward part costs pushes and friction 0.5, this part nothing:
  // docs/walking.md, "The extension's two mends")
  bool extension_velocity = false;
  // the start pose is moved vertically so the lowest sole corner is on the floor (the CMU walk
  // started 15.5 mm inside it)
  bool start_on_floor = false;

  static FeedforwardMends all() { return {true, true, true, true, true}; }
  bool any() const {
    return first_frame_rates || stance_foot_weight || extension_rates || extension_velocity ||
           start_on_floor;
  }
  // v_d in an extension is mended by either extension mend
  bool extension_velocity_mended() const { return extension_rates || extension_velocity; }
  bool operator==(const FeedforwardMends&) const = default;
};

// The mends' names, in the order of the struct: first_frame_rates, stance_foot_weight,
// extension_rates, extension_velocity, start_on_floor.
const std::vector<std::string>& feedforward_mend_names();
// The names of the mends `m` has on.
std::vector<std::string> names_of(const FeedforwardMends& m);
// Turns the mend `name` on in `m`; false (and `m` unchanged) for a name that is none.
bool set_mend(std::string_view name, FeedforwardMends& m);

}  // namespace kw
