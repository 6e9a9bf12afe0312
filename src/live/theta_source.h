// Where the live controller's θ comes from (docs/design.md §9): the optimised table blended by
// inverse distance at the person's P, or one θ for every P (the baseline, or one from `kw tune`).
#pragma once

#include <memory>

#include "controller/theta.h"
#include "params/idw.h"

namespace kw {

class ThetaSource {
 public:
  // the baseline θ everywhere
  ThetaSource() = default;
  // the table's blend (the table is shared, read-only); with the table switched off, `off` (the
  // baseline θ unless given)
  explicit ThetaSource(std::shared_ptr<const ParamTable> table, const Theta& off = baseline_theta())
      : table_(std::move(table)), fixed_(off) {}
  // this θ everywhere instead of the baseline
  explicit ThetaSource(const Theta& fixed) : fixed_(fixed) {}

  Theta at(const ModulationParams& p) const {
    return table_ && use_table_ ? blend_theta(*table_, p) : fixed_;
  }
  bool has_table() const { return table_ != nullptr; }
  // switch between the table and the baseline (the viewer's controller switch); a source
  // without a table stays on the baseline
  void use_table(bool on) { use_table_ = on; }
  bool parameterized() const { return table_ && use_table_; }

 private:
  std::shared_ptr<const ParamTable> table_;
  Theta fixed_ = baseline_theta();  // without a table, or with it switched off
  bool use_table_ = true;
};

}  // namespace kw
