#include "optimize/generation_evaluator.h"

#include "optimize/parallel_evaluation.h"
#include "reference/modulated_reference.h"

namespace kw {

ReferenceMotion reference_for(const Skeleton& skeleton, const Motion& base_walk,
                              const ModulationParams& p) {
  if (p.x == 0 && p.y == 0 && p.z == 0) return ReferenceMotion(skeleton, base_walk);
  return ReferenceMotion(skeleton, modulate_reference(skeleton, base_walk, p).motion);
}

Theta theta_of(const Eigen::VectorXd& x) {
  std::array<double, Theta::kSize> v;
  for (int i = 0; i < Theta::kSize; ++i) v[i] = x[i];
  return Theta::from_array(v);
}

ThreadedEvaluator::ThreadedEvaluator(const ObjectiveProblem& problem, int threads)
    : problem_(problem), threads_(resolve_thread_count(threads)) {}

const ReferenceMotion& ThreadedEvaluator::reference(const ModulationParams& p) {
  if (!cached_p_ || cached_p_->x != p.x || cached_p_->y != p.y || cached_p_->z != p.z) {
    cached_reference_ =
        std::make_unique<ReferenceMotion>(reference_for(problem_.skeleton, problem_.base_walk, p));
    cached_p_ = p;
  }
  return *cached_reference_;
}

std::vector<double> ThreadedEvaluator::evaluate(const ModulationParams& p,
                                                const std::vector<Theta>& candidates) {
  return evaluate_share(p, candidates, 0, 1);
}

std::vector<double> ThreadedEvaluator::evaluate_share(const ModulationParams& p,
                                                      const std::vector<Theta>& candidates,
                                                      int offset, int stride) {
  const ReferenceMotion& ref = reference(p);
  // this rank's candidates: offset, offset + stride, …
  std::vector<int> mine;
  for (int i = offset; i < static_cast<int>(candidates.size()); i += stride) mine.push_back(i);
  const std::vector<double> e =
      evaluate_in_parallel(static_cast<int>(mine.size()), threads_, [&](int k) {
        return evaluate_objective(problem_.skeleton, problem_.model.get(), ref, candidates[mine[k]],
                                  problem_.objective)
            .E;
      });
  std::vector<double> out(candidates.size(), 0.0);
  for (size_t k = 0; k < mine.size(); ++k) out[mine[k]] = e[k];
  return out;
}

}  // namespace kw
