// Hybrid dynamics (docs/design.md §6; Lee, Kim & Lee 2010, §5): the root moves freely, every
// internal joint has its acceleration prescribed, and the joint torques that realise those
// accelerations are found with MuJoCo's own inverse dynamics, contacts included.
//
// With M q̈ + c = [0; τ] + Jᵀf split into dynamic rows d (the free root, and any DoF that is not
// the character's, e.g. a game object) and prescribed rows p (the character's internal joints),
// one physics step is:
//   1. mj_step1: position and velocity stages at the current state;
//   2. q̈_p = q̈_desired; first guess q̈_d = M_dd⁻¹ (e_d + f_d − c_d − M_dp q̈_p), with f the
//      last forward pass's qfrc_constraint, c = qfrc_bias − qfrc_passive and e the generalised
//      perturbation forces (xfrc_applied);
//   3. Newton on q̈_d: mj_inverse (skipping the position/velocity stages) gives the generalised
//      force r = qfrc_inverse − e that would be needed; its dynamic rows must vanish, because
//      nothing pushes the root. Jacobian H = M_dd + Σ efc_D · J_d J_dᵀ over the constraint rows
//      in their quadratic (active) state (plus the cone Hessian of elliptic contacts in their
//      middle zone); q̈_d ← q̈_d − H⁻¹ r_d until max |r_d| < tolerance;
//      Only the dynamic DoFs coupled to the character take part: the root's, and those of every
//      free object (its own kinematic tree) joined to the character through a chain of
//      constraint rows this step (an object touching a hand, or a stone touching that object).
//      M has no entries between trees, so the character's rows of the inverse dynamics do not
//      depend on any other object's acceleration, and those objects' motion comes from MuJoCo's
//      forward solve in step 5 as for any passive body; a parked game pool adds nothing to
//      the Newton step;
//   4. τ = r_p, clamped to the torque limits, written to qfrc_applied (dynamic rows zero);
//   5. mj_step2: MuJoCo's forward solve, which reproduces q̈_p (where no limit bound) because
//      its soft contact model is the exact inverse of mj_inverse's, then Euler integration.
// A lagged contact force f does not work: MuJoCo's soft contacts cancel most of a torque whose
// far side touches the ground within the same step (docs/design.md §6, "what is known").
//
// Compliant joints (optional, JointCompliance): an internal DoF i may instead obey
//   τ_i = τ̄_i + k_i (q̈_desired,i − q̈_i),
// a joint that realises its desired acceleration only as far as an apparent inertia k_i (kg m²)
// lets it: a sudden load (a heel strike) makes it yield by Δτ / (k_i + its own inertia) instead of
// passing the load through a rigid chain. τ̄ is the caller's slow torque (the low-passed torque the
// joint applied, rollout/leg_compliance.h), so at low frequency the joint still tracks exactly.
// Such a DoF joins the dynamic rows of the Newton step with residual qfrc_inverse_i − e_i − τ_i,
// whose derivative in q̈_i gains k_i on the diagonal (positive: H stays positive definite); k → ∞
// is the prescribed joint, k = 0 a joint driven by τ̄ alone.
//
// Requirements, checked by the constructor: Euler integration (mj_step2 integrates with Euler,
// and other integrators' accelerations differ from mj_inverse's) and no joint damping (Euler
// integrates damping implicitly, which mj_inverse in MuJoCo 2.2.2 does not model). The forward
// solve must converge (Newton solver, tight tolerance: MjcfOptions' defaults).
#pragma once

#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include "sim/simulation.h"

namespace kw {

struct HybridDynamicsOptions {
  // Newton stops when every dynamic row of the inverse-dynamics force is below this, N or N m
  double root_tolerance = 1e-9;
  // Newton updates per step at most; one is typical, more when contacts switch state
  int max_newton_iterations = 10;
  // torque limits, N m: for a ball joint the norm of its torque vector (clamped along its
  // direction), for a hinge its absolute value. Prescribed accelerations make the legs rigid at
  // heel strike: the baseline walk peaks at ~1.5 kN·m for a few steps of each impact (human
  // joints: ~0.1–0.3 kN·m), so the limit only guards against blow-ups; walk reports how often
  // it binds (docs/walking.md)
  double ball_torque_limit = 2000.0;
  double hinge_torque_limit = 2000.0;
  // optional per skeleton body multiplier of its joint's limit (empty: 1 everywhere)
  std::vector<double> torque_limit_scale;
  // start MuJoCo's forward constraint solver at the solved acceleration (qacc_warmstart), which
  // is its solution up to the Newton tolerance; saves solver iterations, changes no result beyond
  // the solver's tolerance
  bool warmstart_forward_solver = true;
};

inline HybridDynamicsOptions default_hybrid_dynamics_options() {
  return {};
}

// Per-step compliance of internal joints (see above); nv entries each.
struct JointCompliance {
  Eigen::VectorXd inertia;  // k_i, kg m² (0: the DoF is prescribed)
  Eigen::VectorXd torque;   // τ̄_i, N m
};

struct HybridStepResult {
  int newton_iterations = 0;   // Newton updates of the root acceleration this step
  double root_residual = 0.0;  // final max |dynamic row of qfrc_inverse − perturbation|, N or N m
  bool converged = false;      // root_residual < root_tolerance
  int torque_limit_hits = 0;   // internal joints whose torque was clamped this step
};

// The hybrid-dynamics stepper. Holds only preallocated scratch memory and the limits: nothing
// carries from one step to the next, so one HybridDynamics can step any Simulation of the model it
// was made for (one thread at a time; give each thread its own). A step allocates no heap memory
// (with game objects: except when the number of objects touching the character changes).
class HybridDynamics {
 public:
  // Throws std::invalid_argument if the model does not meet the requirements above.
  explicit HybridDynamics(const Simulation& sim,
                          const HybridDynamicsOptions& options = default_hybrid_dynamics_options());

  // One physics step realising `qacc_desired` (nv entries; only the character's internal DoFs are
  // read, see joint_tracking.h). Root rows of qfrc_applied are always exactly zero.
  // With `compliance`, the DoFs with k_i > 0 obey the compliant law instead.
  HybridStepResult step(Simulation& sim, const Eigen::VectorXd& qacc_desired,
                        const JointCompliance* compliance = nullptr);

  // the torques applied in the last step (nv entries, zero on the dynamic rows), N m
  const Eigen::VectorXd& torques() const { return tau_; }
  const HybridDynamicsOptions& options() const { return options_; }

 private:
  using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  // one torque limit per internal joint over its DoFs [first, first + count)
  struct JointLimit {
    int first, count;
    double limit;  // N m
  };

  // xfrc_applied as generalised forces into ext_
  void accumulate_perturbations(const mjModel* m, mjData* d);
  // H = M_dd + Σ_active efc_D J_d J_dᵀ at the current constraint states, plus the cone Hessian of
  // elliptic contacts in their middle zone
  void build_newton_matrix(const mjModel* m, const mjData* d);
  void add_elliptic_cone(const mjModel* m, const mjData* d, const mjContact& contact);
  // a constraint row's entries in the dynamic columns into out (nd); false if all are zero
  bool gather_dynamic_columns(const mjModel* m, const mjData* d, int row, double* out) const;
  // a constraint row times the current qacc
  double row_times_qacc(const mjModel* m, const mjData* d, int row) const;
  // the dynamic DoFs of the trees that constraint rows join to the character this step, into
  // active_dofs_ and dynamic_index_
  // dq_ = H⁻¹ r over the leading nd rows
  void solve_newton_system(int nd);
  void find_coupled_dofs(const mjModel* m, const mjData* d);
  int tree_root(int tree);

  HybridDynamicsOptions options_;
  int nv_;
  std::vector<int> dynamic_dofs_;     // the root's six and any non-character DoF
  std::vector<int> prescribed_dofs_;  // the character's internal DoFs
  std::vector<int> compliant_dofs_;   // this step: the internal DoFs with k_i > 0
  // kinematic trees (a body below the world and its descendants): 0 is the character's
  std::vector<int> dof_tree_;                // per DoF: its tree
  std::vector<std::vector<int>> tree_dofs_;  // per tree: its dynamic DoFs
  std::vector<int> tree_parent_;             // union-find over trees joined by constraint rows
  // this step: the dynamic DoFs coupled to the character (the root's first)
  std::vector<int> active_dofs_;
  std::vector<int> dynamic_index_;  // per DoF: its index among active_dofs_, -1 otherwise
  std::vector<JointLimit> limits_;
  bool sparse_jacobian_;

  // scratch
  // nd: the number of dynamic and internal DoFs; each step uses the leading blocks for its
  // active DoFs
  RowMatrix M_;                                     // nv × nv dense inertia (mj_fullM)
  Eigen::MatrixXd H_;                               // nd × nd
  Eigen::VectorXd r_;                               // nd
  Eigen::VectorXd dq_;                              // nd
  Eigen::VectorXd jd_;                              // nd: one constraint row's dynamic columns
  RowMatrix Jc_;                                    // 6 × nd: one contact's rows' dynamic columns
  Eigen::VectorXd ext_;                             // nv
  Eigen::VectorXd tau_;                             // nv
  std::vector<Eigen::LDLT<Eigen::MatrixXd>> ldlt_;  // per system size
};

}  // namespace kw
