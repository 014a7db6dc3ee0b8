#include "gail_vr/core/td3.h"

#include <cmath>
#include <stdexcept>

namespace gail_vr {

void Td3Config::validate() const {
  auto require = [](bool ok, const std::string& what) {
    if (!ok) throw std::invalid_argument("invalid td3 config: " + what);
  };
  require(gamma > 0 && gamma <= 1, "gamma must be in (0, 1]");
  require(tau > 0 && tau <= 1, "tau must be in (0, 1]");
  require(policy_noise >= 0 && std::isfinite(policy_noise), "policy_noise must be >= 0");
  require(noise_clip >= 0 && std::isfinite(noise_clip), "noise_clip must be >= 0");
  require(policy_delay >= 1, "policy_delay must be >= 1");
  require(exploration_noise >= 0 && std::isfinite(exploration_noise), "exploration_noise must be >= 0");
  require(!hidden.empty(), "hidden must name at least one layer");
  for (int h : hidden) require(h > 0, "hidden sizes must be > 0");
}

template <typename Scalar>
Td3T<Scalar>::Td3T(int obs_dim, const Eigen::VectorXd& low, const Eigen::VectorXd& high, const Td3Config& config,
                   Rng& rng)
    : config_((config.validate(), config)),  // validated before any part is built
      scale_(low, high, "td3"),
      actor_(layerSizes(obs_dim, config.hidden, int(low.size())), config.activation) {
  // Weights drawn in this order: actor, critic 1, critic 2; the targets start as copies.
  actor_.initOrthogonal(rng, std::sqrt(2.0), 0.01);
  actor_target_ = actor_;
  critics_ =
      TwinCriticT<Scalar>(obs_dim, int(low.size()), config.hidden, config.activation, config.critic_optimizer, rng);
  actor_opt_ = OptimizerT<Scalar>(config.actor_optimizer, actor_.numParams());
}

template <typename Scalar>
typename Td3T<Scalar>::Vector Td3T<Scalar>::tdTargets(const Batch& batch, Rng& rng) {
  Matrix squashed = actor_target_.forward(batch.next_obs).array().tanh().matrix();
  const double c = config_.noise_clip;
  for (Eigen::Index j = 0; j < squashed.cols(); ++j)
    for (Eigen::Index i = 0; i < squashed.rows(); ++i) {
      const double noise = std::min(c, std::max(-c, config_.policy_noise * rng.normal()));
      squashed(i, j) = Scalar(std::min(1.0, std::max(-1.0, double(squashed(i, j)) + noise)));
    }
  Matrix next_actions = scale_.toEnv(squashed);
  if (config_.absorbing_row >= 0) {  // the absorbing state's one action is zero
    const Vector real = realStates(batch.next_obs, config_.absorbing_row);
    for (Eigen::Index j = 0; j < real.size(); ++j)
      if (real[j] == Scalar(0)) next_actions.col(j).setZero();
  }
  const Vector q = critics_.targetMin(batch.next_obs, next_actions);
  return batch.rewards + (Scalar(config_.gamma) * (Scalar(1) - batch.terminated.array()) * q.array()).matrix();
}

template <typename Scalar>
double Td3T<Scalar>::actorLossAndGrad(const Batch& batch) {
  const Matrix squashed = actor_.forward(batch.obs).array().tanh().matrix();  // its cache serves backward
  const Matrix actions = scale_.toEnv(squashed);
  const Eigen::Index B = actions.cols();
  const Vector q1 = critics_.q(0, batch.obs, actions);
  const Vector real = realStates(batch.obs, config_.absorbing_row);
  const Scalar n = std::max(real.sum(), Scalar(1));
  Matrix weights = Matrix::Zero(2, B);
  weights.row(0) = -real.transpose() / n;
  const Matrix d_actions = critics_.actionGradient(batch.obs, actions, weights);
  // a = centre + half_range tanh(out): d a / d out = half_range (1 - tanh(out)^2)
  const Matrix d_out =
      ((d_actions.array().colwise() * scale_.halfRange().array()) * (Scalar(1) - squashed.array().square())).matrix();
  actor_.zeroGrad();
  actor_.backward(d_out);
  return config_.absorbing_row < 0 ? -double(q1.mean()) : -double(q1.cwiseProduct(real).sum() / n);
}

template <typename Scalar>
Td3Stats Td3T<Scalar>::update(const Batch& batch, Rng& rng) {
  Td3Stats s;
  s.critic_loss = critics_.train(batch.obs, batch.actions, tdTargets(batch, rng), s.q1, s.q2);
  if (++updates_ % config_.policy_delay == 0) {
    last_actor_loss_ = actorLossAndGrad(batch);
    actor_opt_.step(actor_.params(), actor_.grad());
    const Scalar tau = Scalar(config_.tau);
    actor_target_.params() = (Scalar(1) - tau) * actor_target_.params() + tau * actor_.params();
    critics_.polyak(config_.tau);
    s.actor_updated = true;
  }
  s.actor_loss = last_actor_loss_;
  return s;
}

template <typename Scalar>
void Td3T<Scalar>::save(Checkpoint& ck, const std::string& prefix) const {
  putScalars(ck, prefix + ".actor", actor_.params());
  putScalars(ck, prefix + ".actor_target", actor_target_.params());
  putOptimizerT(ck, prefix + ".actor_opt", actor_opt_);
  critics_.save(ck, prefix);
  ck.putInt(prefix + ".updates", updates_);
  ck.putDouble(prefix + ".actor_loss", last_actor_loss_);
}

template <typename Scalar>
void Td3T<Scalar>::load(const Checkpoint& ck, const std::string& prefix) {
  getScalars(ck, prefix + ".actor", actor_.params());
  getScalars(ck, prefix + ".actor_target", actor_target_.params());
  getOptimizerT(ck, prefix + ".actor_opt", actor_opt_);
  critics_.load(ck, prefix);
  updates_ = ck.getCount(prefix + ".updates");
  last_actor_loss_ = ck.getDouble(prefix + ".actor_loss");
}

template class Td3T<double>;
template class Td3T<float>;

}  // namespace gail_vr
