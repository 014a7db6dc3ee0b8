#include "gail_vr/core/sac.h"

#include <cmath>
#include <stdexcept>


namespace gail_vr {

void SacConfig::validate() const {
  auto require = [](bool ok, const std::string& what) {
    if (!ok) throw std::invalid_argument("invalid sac config: " + what);
  };
  require(gamma > 0 && gamma <= 1, "gamma must be in (0, 1]");
  require(tau > 0 && tau <= 1, "tau must be in (0, 1]");
  require(init_alpha > 0 && std::isfinite(init_alpha), "init_alpha must be > 0");
  require(!hidden.empty(), "hidden must name at least one layer");
  for (int h : hidden) require(h > 0, "hidden sizes must be > 0");
}

template <typename Scalar>
SacT<Scalar>::SacT(int obs_dim, const Eigen::VectorXd& low, const Eigen::VectorXd& high, const SacConfig& config,
                   Rng& rng)
    : config_(config),
      target_entropy_(std::isnan(config.target_entropy) ? -double(low.size()) : config.target_entropy),
      actor_(obs_dim, config.hidden, config.activation, low, high) {
  config_.validate();
  const int act_dim = int(low.size());
  // Weights drawn in this order: actor, critic 1, critic 2; the targets start as copies.
  actor_.net().initOrthogonal(rng, std::sqrt(2.0), 0.01);
  for (int j = 0; j < 2; ++j) {
    critics_.emplace_back(layerSizes(obs_dim + act_dim, config.hidden, 1), config.activation);
    critics_.back().initOrthogonal(rng, std::sqrt(2.0), 1.0);
    critic_opts_.emplace_back(config.critic_optimizer, critics_.back().numParams());
  }
  targets_ = critics_;
  log_alpha_ = Vector::Constant(1, Scalar(std::log(config.init_alpha)));
  actor_opt_ = OptimizerT<Scalar>(config.actor_optimizer, actor_.net().numParams());
  alpha_opt_ = OptimizerT<Scalar>(config.alpha_optimizer, 1);
}

template <typename Scalar>
const typename SacT<Scalar>::Matrix& SacT<Scalar>::q(MlpT<Scalar>& net, const Matrix& obs, const Matrix& actions) {
  x_.resize(obs.rows() + actions.rows(), obs.cols());
  x_.topRows(obs.rows()) = obs;
  x_.bottomRows(actions.rows()) = actions;
  return net.forward(x_);
}

template <typename Scalar>
typename SacT<Scalar>::Vector SacT<Scalar>::tdTargets(const Batch& batch, Rng& rng) {
  actor_.sample(batch.next_obs, rng, next_actions_, next_log_probs_);
  const Vector q1 = q(targets_[0], batch.next_obs, next_actions_).row(0).transpose();
  const Vector q2 = q(targets_[1], batch.next_obs, next_actions_).row(0).transpose();
  const Scalar alpha = Scalar(this->alpha()), gamma = Scalar(config_.gamma);
  const Vector soft = q1.cwiseMin(q2) - alpha * next_log_probs_;
  return batch.rewards + (gamma * (Scalar(1) - batch.terminated.array()) * soft.array()).matrix();
}

template <typename Scalar>
double SacT<Scalar>::criticLossAndGrad(int j, const Batch& batch, const Vector& y) {
  MlpT<Scalar>& net = critics_[size_t(j)];
  const Vector err = q(net, batch.obs, batch.actions).row(0).transpose() - y;
  const Scalar B = Scalar(err.size());
  net.zeroGrad();
  net.backward((Scalar(2) / B * err).transpose());
  return double(err.squaredNorm() / B);
}

template <typename Scalar>
double SacT<Scalar>::actorLossAndGrad(const Batch& batch, Rng& rng, Vector& log_probs) {
  actor_.sample(batch.obs, rng, actions_, log_probs);
  const Eigen::Index B = log_probs.size();
  const int ad = int(actions_.rows());
  const Vector q1 = q(critics_[0], batch.obs, actions_).row(0).transpose();
  // The loss's Q is the smaller twin's, per sample: the gradient reaches the action through it.
  Matrix d_actions = Matrix::Zero(ad, B), d_x;
  Vector q2;
  for (int j = 1; j >= 0; --j) {  // critic 1 last, so that its forward is the one backward() uses
    const Matrix& out = q(critics_[size_t(j)], batch.obs, actions_);
    if (j == 1) q2 = out.row(0).transpose();
    Matrix d_out(1, B);
    for (Eigen::Index b = 0; b < B; ++b) d_out(0, b) = (j == 0) == (q1[b] <= q2[b]) ? Scalar(-1) / Scalar(B) : Scalar(0);
    critics_[size_t(j)].backward(d_out, &d_x);
    d_actions += d_x.bottomRows(ad);
  }
  const Scalar alpha = Scalar(this->alpha());
  actor_.net().zeroGrad();
  actor_.backward(d_actions, Vector::Constant(B, alpha / Scalar(B)));
  return double((alpha * log_probs - q1.cwiseMin(q2)).mean());
}

template <typename Scalar>
SacStats SacT<Scalar>::update(const Batch& batch, Rng& rng) {
  SacStats s;
  const Vector y = tdTargets(batch, rng);
  for (int j = 0; j < 2; ++j) {
    s.critic_loss += criticLossAndGrad(j, batch, y);
    (j == 0 ? s.q1 : s.q2) = double(critics_[size_t(j)].output().mean());
    critic_opts_[size_t(j)].step(critics_[size_t(j)].params(), critics_[size_t(j)].grad());
  }
  Vector log_probs;
  s.actor_loss = actorLossAndGrad(batch, rng, log_probs);
  actor_opt_.step(actor_.net().params(), actor_.net().grad());
  s.entropy = -double(log_probs.mean());
  if (config_.learn_alpha) {  // d/d log alpha of mean(-log alpha (log pi + target entropy))
    const Vector grad = Vector::Constant(1, Scalar(-(double(log_probs.mean()) + target_entropy_)));
    alpha_opt_.step(log_alpha_, grad);
  }
  s.alpha = alpha();
  const Scalar tau = Scalar(config_.tau);
  for (int j = 0; j < 2; ++j)
    targets_[size_t(j)].params() = (Scalar(1) - tau) * targets_[size_t(j)].params() + tau * critics_[size_t(j)].params();
  return s;
}

namespace {
template <typename V>
void putVector(Checkpoint& ck, const std::string& name, const V& v) {
  ck.put(name, v.template cast<double>());
}
template <typename V>
void getVector(const Checkpoint& ck, const std::string& name, V& v) {
  v = ck.get(name, v.size()).template cast<typename V::Scalar>();
}
template <typename O>
void putOpt(Checkpoint& ck, const std::string& name, const O& opt) {
  putVector(ck, name + ".m", opt.firstMoment());
  putVector(ck, name + ".v", opt.secondMoment());
  ck.putInt(name + ".steps", opt.steps());
  ck.putDouble(name + ".lr", opt.learningRate());
}
template <typename O>
void getOpt(const Checkpoint& ck, const std::string& name, O& opt) {
  getVector(ck, name + ".m", opt.firstMoment());
  getVector(ck, name + ".v", opt.secondMoment());
  opt.setSteps(ck.getCount(name + ".steps"));
  opt.setLearningRate(ck.getDouble(name + ".lr"));
}
}  // namespace

// Parameters and optimizer states, widened to double (exact) in the checkpoint.
template <typename Scalar>
void SacT<Scalar>::save(Checkpoint& ck, const std::string& prefix) const {
  putVector(ck, prefix + ".actor", actor_.net().params());
  putOpt(ck, prefix + ".actor_opt", actor_opt_);
  for (int j = 0; j < 2; ++j) {
    const std::string k = std::to_string(j + 1);
    putVector(ck, prefix + ".critic" + k, critics_[size_t(j)].params());
    putVector(ck, prefix + ".target" + k, targets_[size_t(j)].params());
    putOpt(ck, prefix + ".critic" + k + "_opt", critic_opts_[size_t(j)]);
  }
  putVector(ck, prefix + ".log_alpha", log_alpha_);
  putOpt(ck, prefix + ".alpha_opt", alpha_opt_);
}

template <typename Scalar>
void SacT<Scalar>::load(const Checkpoint& ck, const std::string& prefix) {
  getVector(ck, prefix + ".actor", actor_.net().params());
  getOpt(ck, prefix + ".actor_opt", actor_opt_);
  for (int j = 0; j < 2; ++j) {
    const std::string k = std::to_string(j + 1);
    getVector(ck, prefix + ".critic" + k, critics_[size_t(j)].params());
    getVector(ck, prefix + ".target" + k, targets_[size_t(j)].params());
    getOpt(ck, prefix + ".critic" + k + "_opt", critic_opts_[size_t(j)]);
  }
  getVector(ck, prefix + ".log_alpha", log_alpha_);
  getOpt(ck, prefix + ".alpha_opt", alpha_opt_);
}

template class SacT<double>;
template class SacT<float>;

}  // namespace gail_vr
