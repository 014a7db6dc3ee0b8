#include "gail_vr/core/sac.h"

#include <algorithm>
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
  require(max_alpha >= init_alpha, "max_alpha must be >= init_alpha");
  require(!hidden.empty(), "hidden must name at least one layer");
  for (int h : hidden) require(h > 0, "hidden sizes must be > 0");
  require(absorbing_entropy == "zero" || absorbing_entropy == "target",
          "absorbing_entropy must be zero or target (it is '" + absorbing_entropy + "')");
}

template <typename Scalar>
SacT<Scalar>::SacT(int obs_dim, const Eigen::VectorXd& low, const Eigen::VectorXd& high, const SacConfig& config,
                   Rng& rng)
    : config_((config.validate(), config)),  // validated before any part is built
      target_entropy_(std::isnan(config.target_entropy) ? -double(low.size()) : config.target_entropy),
      absorbing_log_prob_(config.absorbing_entropy == "target" ? -target_entropy_ : 0.0),
      log_max_alpha_(Scalar(std::log(config.max_alpha))),
      actor_(obs_dim, config.hidden, config.activation, low, high) {
  // Weights drawn in this order: actor, critic 1, critic 2.
  actor_.net().initOrthogonal(rng, std::sqrt(2.0), 0.01);
  critics_ =
      TwinCriticT<Scalar>(obs_dim, int(low.size()), config.hidden, config.activation, config.critic_optimizer, rng);
  log_alpha_ = Vector::Constant(1, Scalar(std::log(config.init_alpha)));
  actor_opt_ = OptimizerT<Scalar>(config.actor_optimizer, actor_.net().numParams());
  alpha_opt_ = OptimizerT<Scalar>(config.alpha_optimizer, 1);
}

template <typename Scalar>
typename SacT<Scalar>::Vector SacT<Scalar>::tdTargets(const Batch& batch, Rng& rng) {
  actor_.sample(batch.next_obs, rng, next_actions_, next_log_probs_);
  if (config_.absorbing_row >= 0) {  // the absorbing state's one action, zero, and its entropy
    const Vector real = realStates(batch.next_obs, config_.absorbing_row);
    for (Eigen::Index j = 0; j < real.size(); ++j)
      if (real[j] == Scalar(0)) next_actions_.col(j).setZero(), next_log_probs_[j] = Scalar(absorbing_log_prob_);
  }
  const Scalar alpha = Scalar(this->alpha()), gamma = Scalar(config_.gamma);
  const Vector soft = critics_.targetMin(batch.next_obs, next_actions_) - alpha * next_log_probs_;
  return batch.rewards + (gamma * (Scalar(1) - batch.terminated.array()) * soft.array()).matrix();
}

template <typename Scalar>
double SacT<Scalar>::criticLossAndGrad(int j, const Batch& batch, const Vector& y) {
  return critics_.lossAndGrad(j, batch.obs, batch.actions, y);
}

template <typename Scalar>
double SacT<Scalar>::actorLossAndGrad(const Batch& batch, Rng& rng, Vector& log_probs) {
  actor_.sample(batch.obs, rng, actions_, log_probs);
  const Eigen::Index B = log_probs.size();
  real_ = realStates(batch.obs, config_.absorbing_row);
  const Scalar n = std::max(real_.sum(), Scalar(1));
  const Vector q1 = critics_.q(0, batch.obs, actions_), q2 = critics_.q(1, batch.obs, actions_);
  // The loss's Q is the smaller twin's, per sample: the gradient reaches the action through it.
  Matrix weights = Matrix::Zero(2, B);
  for (Eigen::Index b = 0; b < B; ++b) weights(q1[b] <= q2[b] ? 0 : 1, b) = -real_[b] / n;
  const Scalar alpha = Scalar(this->alpha());
  actor_.net().zeroGrad();
  actor_.backward(critics_.actionGradient(batch.obs, actions_, weights), real_ * (alpha / n));
  return realMean(alpha * log_probs - q1.cwiseMin(q2));
}

template <typename Scalar>
double SacT<Scalar>::realMean(const Vector& v) const {
  return config_.absorbing_row < 0 ? double(v.mean())
                                   : double(v.cwiseProduct(real_).sum() / std::max(real_.sum(), Scalar(1)));
}

template <typename Scalar>
SacStats SacT<Scalar>::update(const Batch& batch, Rng& rng) {
  SacStats s;
  s.critic_loss = critics_.train(batch.obs, batch.actions, tdTargets(batch, rng), s.q1, s.q2);
  Vector log_probs;
  s.actor_loss = actorLossAndGrad(batch, rng, log_probs);
  actor_opt_.step(actor_.net().params(), actor_.net().grad());
  s.entropy = -realMean(log_probs);
  if (config_.learn_alpha) {  // d/d log alpha of mean(-log alpha (log pi + target entropy))
    const Vector grad = Vector::Constant(1, Scalar(-(realMean(log_probs) + target_entropy_)));
    alpha_opt_.step(log_alpha_, grad);
    log_alpha_[0] = std::min(log_alpha_[0], log_max_alpha_);  // infinity: unchanged
  }
  s.alpha = alpha();
  critics_.polyak(config_.tau);
  return s;
}

// Parameters and optimizer states, widened to double (exact) in the checkpoint.
template <typename Scalar>
void SacT<Scalar>::save(Checkpoint& ck, const std::string& prefix) const {
  putScalars(ck, prefix + ".actor", actor_.net().params());
  putOptimizerT(ck, prefix + ".actor_opt", actor_opt_);
  critics_.save(ck, prefix);
  putScalars(ck, prefix + ".log_alpha", log_alpha_);
  putOptimizerT(ck, prefix + ".alpha_opt", alpha_opt_);
}

template <typename Scalar>
void SacT<Scalar>::load(const Checkpoint& ck, const std::string& prefix) {
  getScalars(ck, prefix + ".actor", actor_.net().params());
  getOptimizerT(ck, prefix + ".actor_opt", actor_opt_);
  critics_.load(ck, prefix);
  getScalars(ck, prefix + ".log_alpha", log_alpha_);
  getOptimizerT(ck, prefix + ".alpha_opt", alpha_opt_);
}

template class SacT<double>;
template class SacT<float>;

}  // namespace gail_vr
