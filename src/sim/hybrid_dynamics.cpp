#include "sim/hybrid_dynamics.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <stdexcept>

namespace kw {

HybridDynamics::HybridDynamics(const Simulation& sim, const HybridDynamicsOptions& options)
    : options_(options), nv_(sim.model()->nv) {
  const mjModel* m = sim.model();
  const Skeleton& sk = sim.skeleton();
  const BodyMap& map = sim.body_map();

  // mj_step2 integrates with Euler (RK4 would silently fall back to it) or the implicit
  // integrator, and only Euler without damping keeps the step's accelerations mj_inverse's
  // (docs/design.md §6)
  if (m->opt.integrator != mjINT_EULER)
    throw std::invalid_argument("HybridDynamics: the model must use the Euler integrator");
  for (int i = 0; i < m->nv; ++i)
    if (m->dof_damping[i] != 0.0)
      throw std::invalid_argument("HybridDynamics: joint damping is not supported (DoF " +
                                  std::to_string(i) + ")");
  if (options.max_newton_iterations < 0 || !(options.root_tolerance > 0.0))
    throw std::invalid_argument("HybridDynamics: bad Newton settings");
  if (!options.torque_limit_scale.empty() &&
      static_cast<int>(options.torque_limit_scale.size()) != sk.size())
    throw std::invalid_argument("HybridDynamics: torque_limit_scale needs one entry per body");

  // prescribed: the character's internal DoFs; dynamic: everything else (root, game objects)
  prescribed_dofs_ = sim.internal_dofs();
  std::vector<bool> prescribed(m->nv, false);
  for (int i : prescribed_dofs_) prescribed[i] = true;
  for (int i = 0; i < m->nv; ++i)
    if (!prescribed[i]) dynamic_dofs_.push_back(i);

  // kinematic trees by their top body (MuJoCo's body_rootid), the character's first
  const int character_top = m->body_rootid[map.body[0]];
  std::vector<int> tree_of_top(m->nbody, -1);
  tree_of_top[character_top] = 0;
  tree_dofs_.emplace_back();
  dof_tree_.resize(m->nv);
  for (int i = 0; i < m->nv; ++i) {
    const int top = m->body_rootid[m->dof_bodyid[i]];
    if (tree_of_top[top] < 0) {
      tree_of_top[top] = static_cast<int>(tree_dofs_.size());
      tree_dofs_.emplace_back();
    }
    dof_tree_[i] = tree_of_top[top];
    if (!prescribed[i]) tree_dofs_[dof_tree_[i]].push_back(i);
  }
  tree_parent_.resize(tree_dofs_.size());
  active_dofs_.reserve(dynamic_dofs_.size());
  dynamic_index_.assign(m->nv, -1);

  for (int b = 1; b < sk.size(); ++b) {
    const double scale = options.torque_limit_scale.empty() ? 1.0 : options.torque_limit_scale[b];
    if (sk[b].joint == JointType::kBall)
      limits_.push_back({map.dof_adr[b], 3, scale * options.ball_torque_limit});
    else if (sk[b].joint == JointType::kHinge)
      limits_.push_back({map.dof_adr[b], 1, scale * options.hinge_torque_limit});
  }
  sparse_jacobian_ = mj_isSparse(m);

  // every buffer a step uses, sized once (compliant joints join the dynamic DoFs)
  const int nd = static_cast<int>(dynamic_dofs_.size() + prescribed_dofs_.size());
  compliant_dofs_.reserve(prescribed_dofs_.size());
  active_dofs_.reserve(nd);
  M_.resize(nv_, nv_);
  H_.resize(nd, nd);
  r_.resize(nd);
  dq_.resize(nd);
  jd_.resize(nd);
  Jc_.resize(6, nd);
  ext_.setZero(nv_);
  tau_.setZero(nv_);
  ldlt_.reserve(nd + 1);
  for (int n = 0; n <= nd; ++n) ldlt_.emplace_back(n);
}

int HybridDynamics::tree_root(int tree) {
  while (tree_parent_[tree] != tree) tree = tree_parent_[tree] = tree_parent_[tree_parent_[tree]];
  return tree;
}

void HybridDynamics::find_coupled_dofs(const mjModel* m, const mjData* d) {
  // join the trees that share a constraint row (a contact between two of them)
  for (size_t t = 0; t < tree_parent_.size(); ++t) tree_parent_[t] = static_cast<int>(t);
  if (tree_parent_.size() > 1)
    for (int k = 0; k < d->nefc; ++k) {
      int first = -1;
      const auto join = [&](int dof) {
        const int t = tree_root(dof_tree_[dof]);
        if (first < 0)
          first = t;
        else if (t != first)
          tree_parent_[t] = first;
      };
      if (sparse_jacobian_) {
        const int adr = d->efc_J_rowadr[k];
        for (int e = 0; e < d->efc_J_rownnz[k]; ++e) join(d->efc_J_colind[adr + e]);
      } else {
        const double* J = d->efc_J + static_cast<std::ptrdiff_t>(k) * m->nv;
        for (int i = 0; i < m->nv; ++i)
          if (J[i] != 0.0) join(i);
      }
    }
  // the character's tree and all joined to it, the root's DoFs first
  for (int i : active_dofs_) dynamic_index_[i] = -1;
  active_dofs_.clear();
  const int character = tree_root(0);
  for (size_t t = 0; t < tree_dofs_.size(); ++t)
    if (tree_root(static_cast<int>(t)) == character)
      for (int i : tree_dofs_[t]) {
        dynamic_index_[i] = static_cast<int>(active_dofs_.size());
        active_dofs_.push_back(i);
      }
}

void HybridDynamics::accumulate_perturbations(const mjModel* m, mjData* d) {
  ext_.setZero();
  // xfrc_applied acts at each body's centre of mass, as in MuJoCo's forward pass
  for (int b = 1; b < m->nbody; ++b) {
    const double* f = d->xfrc_applied + 6 * b;
    if (f[0] == 0.0 && f[1] == 0.0 && f[2] == 0.0 && f[3] == 0.0 && f[4] == 0.0 && f[5] == 0.0)
      continue;
    mj_applyFT(m, d, f, f + 3, d->xipos + 3 * b, b, ext_.data());
  }
}

bool HybridDynamics::gather_dynamic_columns(const mjModel* m, const mjData* d, int row,
                                            double* out) const {
  const int nd = static_cast<int>(active_dofs_.size());
  std::fill(out, out + nd, 0.0);
  bool any = false;
  if (sparse_jacobian_) {
    const int adr = d->efc_J_rowadr[row];
    for (int e = 0; e < d->efc_J_rownnz[row]; ++e) {
      const int a = dynamic_index_[d->efc_J_colind[adr + e]];
      if (a < 0) continue;
      out[a] = d->efc_J[adr + e];
      any = true;
    }
  } else {
    const double* J = d->efc_J + static_cast<std::ptrdiff_t>(row) * m->nv;
    for (int a = 0; a < nd; ++a) {
      out[a] = J[active_dofs_[a]];
      any |= out[a] != 0.0;
    }
  }
  return any;
}

double HybridDynamics::row_times_qacc(const mjModel* m, const mjData* d, int row) const {
  double sum = 0.0;
  if (sparse_jacobian_) {
    const int adr = d->efc_J_rowadr[row];
    for (int e = 0; e < d->efc_J_rownnz[row]; ++e)
      sum += d->efc_J[adr + e] * d->qacc[d->efc_J_colind[adr + e]];
  } else {
    const double* J = d->efc_J + static_cast<std::ptrdiff_t>(row) * m->nv;
    for (int i = 0; i < m->nv; ++i) sum += J[i] * d->qacc[i];
  }
  return sum;
}

void HybridDynamics::add_elliptic_cone(const mjModel* m, const mjData* d, const mjContact& con) {
  // MuJoCo's middle zone of an elliptic cone (engine_core_constraint.c): with U = S jar,
  // S = diag(mu, friction), N = U0, T = |U_t|, the cost is ½ Dm (N − mu T)²,
  // Dm = efc_D / (mu² (1 + mu²)); its Hessian in U is
  //   Dm [[1, g_tᵀ], [g_t, (mu² − mu N / T) I + mu N / T³ U_t U_tᵀ]],  g_t = −mu U_t / T,
  // and the residual's Jacobian gains J_dᵀ S (that) S J_d
  const int k = con.efc_address, dim = con.dim;
  const int nd = static_cast<int>(active_dofs_.size());
  const double mu = con.mu;
  double scale[6], U[6];
  scale[0] = mu;
  for (int j = 1; j < dim; ++j) scale[j] = con.friction[j - 1];
  for (int j = 0; j < dim; ++j)
    U[j] = scale[j] * (row_times_qacc(m, d, k + j) - d->efc_aref[k + j]);
  double T = 0.0;
  for (int j = 1; j < dim; ++j) T += U[j] * U[j];
  T = std::sqrt(T);
  if (!(T > 0.0)) return;  // not in the middle zone after all
  const double N = U[0], Dm = d->efc_D[k] / (mu * mu * (1.0 + mu * mu));

  double g[6], Hc[6][6];
  g[0] = 1.0;
  for (int j = 1; j < dim; ++j) g[j] = -mu / T * U[j];
  for (int a = 0; a < dim; ++a)
    for (int b = 0; b < dim; ++b) {
      // the tangential block of g gᵀ cancels against part of the curvature term
      const double h = a > 0 && b > 0 ? mu * N / (T * T * T) * U[a] * U[b] +
                                            (a == b ? mu * mu - mu * N / T : 0.0)
                                      : g[a] * g[b];
      Hc[a][b] = Dm * scale[a] * scale[b] * h;
    }

  bool any = false;
  for (int j = 0; j < dim; ++j) any |= gather_dynamic_columns(m, d, k + j, Jc_.row(j).data());
  if (!any) return;
  for (int a = 0; a < nd; ++a)
    for (int b = 0; b < nd; ++b) {
      double sum = 0.0;
      for (int i = 0; i < dim; ++i)
        for (int j = 0; j < dim; ++j) sum += Jc_(i, a) * Hc[i][j] * Jc_(j, b);
      H_(a, b) += sum;
    }
}

void HybridDynamics::solve_newton_system(int nd) {
  // one factorisation per system size, each sized once: a step allocates nothing
  Eigen::LDLT<Eigen::MatrixXd>& ldlt = ldlt_[nd];
  if (nd == H_.rows()) {
    ldlt.compute(H_);
    dq_ = ldlt.solve(r_);
  } else {
    ldlt.compute(H_.topLeftCorner(nd, nd));
    dq_.head(nd) = ldlt.solve(r_.head(nd));
  }
}

void HybridDynamics::build_newton_matrix(const mjModel* m, const mjData* d) {
  const int nd = static_cast<int>(active_dofs_.size());
  for (int a = 0; a < nd; ++a)
    for (int c = 0; c < nd; ++c) H_(a, c) = M_(active_dofs_[a], active_dofs_[c]);

  for (int k = 0; k < d->nefc; ++k) {
    const int state = d->efc_state[k];
    if (state == mjCNSTRSTATE_QUADRATIC) {
      // an active row's force is −efc_D (J q̈ − aref): it adds efc_D J_d J_dᵀ to the derivative
      // of the dynamic rows' residual
      if (!gather_dynamic_columns(m, d, k, jd_.data())) continue;
      const double D = d->efc_D[k];
      for (int a = 0; a < nd; ++a)
        for (int c = 0; c < nd; ++c) H_(a, c) += D * jd_[a] * jd_[c];
    } else if (state == mjCNSTRSTATE_CONE && d->efc_type[k] == mjCNSTR_CONTACT_ELLIPTIC) {
      // an elliptic contact in its cone zone couples its rows: once, at its first row
      const mjContact& con = d->contact[d->efc_id[k]];
      if (con.efc_address == k) add_elliptic_cone(m, d, con);
    }
  }
}

HybridStepResult HybridDynamics::step(Simulation& sim, const Eigen::VectorXd& qacc_desired,
                                      const JointCompliance* compliance) {
  const mjModel* m = sim.model();
  mjData* d = sim.data();
  assert(m->nv == nv_ && qacc_desired.size() == nv_);
  assert(!compliance || (compliance->inertia.size() == nv_ && compliance->torque.size() == nv_));
  HybridStepResult result;

  // position and velocity stages at the current state (docs/design.md §6)
  mj_step1(m, d);
  find_coupled_dofs(m, d);
  // the free DoFs' first guess below treats every internal DoF as prescribed
  const int nd_free = static_cast<int>(active_dofs_.size());
  // the one dense inertia of this step
  mj_fullM(m, M_.data(), d->qM);
  accumulate_perturbations(m, d);

  // prescribed accelerations, and the first guess of the free ones:
  // M_dd q̈_d = e_d + f_d − c_d − M_dp q̈_p with the last forward pass's contact force f
  for (int i : prescribed_dofs_) d->qacc[i] = qacc_desired[i];
  for (int a = 0; a < nd_free; ++a) {
    const int i = active_dofs_[a];
    double rhs = ext_[i] + d->qfrc_constraint[i] - d->qfrc_bias[i] + d->qfrc_passive[i];
    for (int p : prescribed_dofs_) rhs -= M_(i, p) * d->qacc[p];
    r_[a] = rhs;
    for (int c = 0; c < nd_free; ++c) H_(a, c) = M_(i, active_dofs_[c]);
  }
  solve_newton_system(nd_free);
  for (int a = 0; a < nd_free; ++a) d->qacc[active_dofs_[a]] = dq_[a];

  // compliant joints join the Newton step, starting from their desired acceleration
  compliant_dofs_.clear();
  if (compliance)
    for (int i : prescribed_dofs_)
      if (compliance->inertia[i] > 0.0) {
        dynamic_index_[i] = static_cast<int>(active_dofs_.size());
        active_dofs_.push_back(i);
        compliant_dofs_.push_back(i);
      }
  const int nd = static_cast<int>(active_dofs_.size());

  // Newton on the free accelerations: MuJoCo's inverse dynamics, contacts included, must need no
  // force on the dynamic rows (docs/design.md §6)
  double residual = 0.0;
  for (int iteration = 0;; ++iteration) {
    // position/velocity stages are current from mj_step1; sensors are not needed
    mj_inverseSkip(m, d, mjSTAGE_VEL, 1);
    residual = 0.0;
    for (int a = 0; a < nd; ++a) {
      const int i = active_dofs_[a];
      r_[a] = d->qfrc_inverse[i] - ext_[i];
      if (a >= nd_free)  // a compliant joint: τ̄ + k (q̈_desired − q̈) is its torque
        r_[a] -= compliance->torque[i] + compliance->inertia[i] * (qacc_desired[i] - d->qacc[i]);
      // written so that a NaN residual counts as not converged
      if (!(std::abs(r_[a]) <= residual)) residual = std::abs(r_[a]);
    }
    if (residual < options_.root_tolerance || iteration == options_.max_newton_iterations) break;
    build_newton_matrix(m, d);
    for (int a = nd_free; a < nd; ++a) H_(a, a) += compliance->inertia[active_dofs_[a]];
    solve_newton_system(nd);
    for (int a = 0; a < nd; ++a) d->qacc[active_dofs_[a]] -= dq_[a];
    result.newton_iterations = iteration + 1;
  }
  result.root_residual = residual;
  result.converged = residual < options_.root_tolerance;

  // the internal rows of the inverse dynamics are the joint torques, within their limits
  tau_.setZero();
  for (int i : prescribed_dofs_) tau_[i] = d->qfrc_inverse[i] - ext_[i];
  for (const JointLimit& l : limits_) {
    double norm = 0.0;
    for (int k = 0; k < l.count; ++k) norm += tau_[l.first + k] * tau_[l.first + k];
    norm = std::sqrt(norm);
    if (!(norm > l.limit)) continue;
    // ball joints keep the torque's direction
    const double s = l.limit / norm;
    for (int k = 0; k < l.count; ++k) tau_[l.first + k] *= s;
    ++result.torque_limit_hits;
  }

  // qfrc_applied persists between steps: rewrite all of it; nothing on the root (docs/design.md §3)
  for (int i = 0; i < nv_; ++i) d->qfrc_applied[i] = tau_[i];
  for (int i : dynamic_dofs_) {
    assert(tau_[i] == 0.0);
    d->qfrc_applied[i] = 0.0;
  }

  // the forward solve's answer is the acceleration just solved for: start it there
  // (objects not coupled to the character keep the forward solve's own warm start)
  if (options_.warmstart_forward_solver) {
    for (int i : prescribed_dofs_) d->qacc_warmstart[i] = d->qacc[i];
    for (int i : active_dofs_) d->qacc_warmstart[i] = d->qacc[i];
  }
  mj_step2(m, d);
  // the next step's coupled set starts without this step's compliant joints
  for (int i : compliant_dofs_) dynamic_index_[i] = -1;
  active_dofs_.resize(nd_free);
  return result;
}

}  // namespace kw
