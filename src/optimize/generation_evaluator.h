// Who evaluates a generation: the optimiser hands over the candidates θ of one CMA-ES generation
// for one grid point P and gets their objective values E back in the same order
// (docs/design.md §8). The threaded evaluator runs them on the cores of this process;
// mpi_evaluator.h spreads them over the ranks of an MPI job. Either way E depends only on (P, θ),
// never on how the work was split.
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "reference/modulated_reference.h"
#include "reference/reference_motion.h"
#include "rollout/objective.h"
#include "sim/mujoco_model.h"

namespace kw {

// What every rollout of the optimisation shares, immutable while it runs: the character, its
// MuJoCo model (read-only; each rollout has its own mjData), the base walk and the objective.
struct ObjectiveProblem {
  Skeleton skeleton;
  ModelPtr model;
  Motion base_walk;
  ObjectiveOptions objective;  // half_seconds etc.; 10 s halves in the paper set-up
};

// The reference walk for grid point P: the base walk modulated by P (docs/design.md §7), the base
// walk itself at P = 0 (as `walk --P 0,0,0` does).
ReferenceMotion reference_for(const Skeleton& skeleton, const Motion& base_walk,
                              const ModulationParams& p);

// The θ a CMA-ES candidate (or mean) stands for: its ten coordinates in Theta's order.
Theta theta_of(const Eigen::VectorXd& x);

class GenerationEvaluator {
 public:
  virtual ~GenerationEvaluator() = default;
  // E(θ) of each candidate on the reference for p (objective.h), same order
  virtual std::vector<double> evaluate(const ModulationParams& p,
                                       const std::vector<Theta>& candidates) = 0;
};

// Evaluates on `threads` threads of this process. Keeps the reference of the last P, since a
// point's generations all share it.
class ThreadedEvaluator : public GenerationEvaluator {
 public:
  // `problem` must outlive the evaluator; threads ≤ 0: every core
  ThreadedEvaluator(const ObjectiveProblem& problem, int threads);

  std::vector<double> evaluate(const ModulationParams& p,
                               const std::vector<Theta>& candidates) override;
  // only the candidates i with i % stride == offset; the others are left 0 (an MPI rank's share)
  std::vector<double> evaluate_share(const ModulationParams& p,
                                     const std::vector<Theta>& candidates, int offset, int stride);

  int threads() const { return threads_; }

 private:
  const ReferenceMotion& reference(const ModulationParams& p);

  const ObjectiveProblem& problem_;
  int threads_;
  std::optional<ModulationParams> cached_p_;
  std::unique_ptr<ReferenceMotion> cached_reference_;
};

}  // namespace kw
