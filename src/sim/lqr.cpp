#include "gail_vr/sim/lqr.h"

#include <stdexcept>
#include <string>

#include "gail_vr/sim/mujoco_env.h"

namespace gail_vr {

namespace {

constexpr double kStep = 1e-6;  // central differences: error ~ kStep^2 against rounding ~ 1e-16 / kStep

// Without mj_forward: a step computes what it needs itself, an observation calls it.
void setState(const mjModel* m, mjData* d, const Eigen::VectorXd& s) {
  mj_resetData(m, d);
  for (int i = 0; i < m->nq; ++i) d->qpos[i] = m->qpos0[i] + s[i];
  for (int i = 0; i < m->nv; ++i) d->qvel[i] = s[m->nq + i];
}

Eigen::VectorXd stepFrom(const mjModel* m, mjData* d, const Task& task, const Eigen::VectorXd& s,
                         const Eigen::VectorXd& a) {
  setState(m, d, s);
  task.step(m, d, a.data());
  Eigen::VectorXd next(m->nq + m->nv);
  for (int i = 0; i < m->nq; ++i) next[i] = d->qpos[i] - m->qpos0[i];
  for (int i = 0; i < m->nv; ++i) next[m->nq + i] = d->qvel[i];
  return next;
}

Eigen::VectorXd observeAt(const mjModel* m, mjData* d, const Task& task, int obs_dim, const Eigen::VectorXd& s) {
  setState(m, d, s);
  mj_forward(m, d);
  Eigen::VectorXd obs(obs_dim);
  task.observe(m, d, obs.data());
  return obs;
}

}  // namespace

Linearization linearizeAtRest(const mjModel* m, const Task& task) {
  if (m->nq != m->nv)
    throw std::runtime_error("lqr: " + task.name() + " has nq " + std::to_string(m->nq) + " != nv " +
                             std::to_string(m->nv) + " (free or ball joints); the regulator needs nq == nv");
  DataPtr d(mj_makeData(m));
  const int n = 2 * m->nv, nu = m->nu, obs_dim = task.obsDim(m);
  const Eigen::VectorXd rest = Eigen::VectorXd::Zero(n), no_action = Eigen::VectorXd::Zero(nu);
  Linearization lin;
  lin.A.resize(n, n);
  lin.B.resize(n, nu);
  lin.obs_at_rest = observeAt(m, d.get(), task, obs_dim, rest);
  lin.C.resize(obs_dim, n);
  for (int j = 0; j < n; ++j) {
    const Eigen::VectorXd e = Eigen::VectorXd::Unit(n, j) * kStep;
    lin.A.col(j) = (stepFrom(m, d.get(), task, rest + e, no_action) - stepFrom(m, d.get(), task, rest - e, no_action)) /
                   (2 * kStep);
    lin.C.col(j) =
        (observeAt(m, d.get(), task, obs_dim, rest + e) - observeAt(m, d.get(), task, obs_dim, rest - e)) / (2 * kStep);
  }
  for (int j = 0; j < nu; ++j) {
    const Eigen::VectorXd e = Eigen::VectorXd::Unit(nu, j) * kStep;
    lin.B.col(j) = (stepFrom(m, d.get(), task, rest, e) - stepFrom(m, d.get(), task, rest, -e)) / (2 * kStep);
  }
  return lin;
}

ObservationFeedback lqrFeedback(const mjModel* m, const Task& task, double action_cost) {
  if (!(action_cost > 0)) throw std::invalid_argument("lqr: action_cost must be > 0");
  const Linearization lin = linearizeAtRest(m, task);
  const Eigen::MatrixXd& A = lin.A;
  const Eigen::MatrixXd& B = lin.B;
  const Eigen::MatrixXd Q = Eigen::MatrixXd::Identity(A.rows(), A.rows());
  const Eigen::MatrixXd R = Eigen::MatrixXd::Identity(B.cols(), B.cols()) * action_cost;
  // Riccati iteration P <- Q + A'P(A - BK), K = (R + B'PB)^-1 B'PA, from P = Q until it settles.
  const auto gain = [&](const Eigen::MatrixXd& P) -> Eigen::MatrixXd {
    return (R + B.transpose() * P * B).ldlt().solve(B.transpose() * P * A);
  };
  Eigen::MatrixXd P = Q;
  bool settled = false;
  for (int it = 0; it < 100000 && !settled; ++it) {
    const Eigen::MatrixXd next = Q + A.transpose() * P * (A - B * gain(P));
    if (!next.allFinite()) break;
    settled = (next - P).norm() <= 1e-12 * next.norm();
    P = next;
  }
  if (!settled) throw std::runtime_error("lqr: the Riccati iteration of " + task.name() + " does not converge");
  const Eigen::MatrixXd K = gain(P);
  ObservationFeedback fb;
  fb.spectral_radius = (A - B * K).eigenvalues().cwiseAbs().maxCoeff();
  if (!(fb.spectral_radius < 1))
    throw std::runtime_error("lqr: the closed loop of " + task.name() + " is not stable (spectral radius " +
                             std::to_string(fb.spectral_radius) + ")");
  fb.gain = -K * lin.C.completeOrthogonalDecomposition().pseudoInverse();
  if ((fb.gain * lin.C + K).norm() > 1e-6 * K.norm())
    throw std::runtime_error("lqr: the observation of " + task.name() + " does not determine its state to first order");
  fb.offset = -fb.gain * lin.obs_at_rest;
  return fb;
}

PolicySnapshot feedbackPolicy(const ObservationFeedback& fb, double log_std) {
  const int obs_dim = int(fb.gain.cols()), act_dim = int(fb.gain.rows());
  PolicySnapshot snap;
  snap.policy = GaussianPolicy(obs_dim, act_dim, {}, Activation::Tanh, log_std);
  Eigen::VectorXd& params = snap.policy.net().params();  // one layer: weights (column-major), bias, log-std
  params.head(fb.gain.size()) = Eigen::Map<const Eigen::VectorXd>(fb.gain.data(), fb.gain.size());
  params.segment(fb.gain.size(), act_dim) = fb.offset;
  snap.obs_norm = RunningNormalizer(obs_dim);
  snap.obs_norm.setFrozen(true);
  return snap;
}

}  // namespace gail_vr
