#pragma once
// TD3 (Fujimoto et al. 2018) as the off-policy learner's update, on a replay batch:
//   a deterministic actor  a(s) = centre + half_range tanh(mu(s))
//   targets  y = r + gamma (1 - terminated) min_j Qbar_j(s', a'), a' the target actor's action
//            plus clipped noise (target-policy smoothing), in the squashed [-1, 1] units
//   critics  twin Q_j on mean (Q_j - y)^2 (twin_critic.h)
//   actor    -mean Q_1(s, a(s)), and the Polyak targets, every policy_delay-th update
// Exploration noise belongs to the loop that acts, not here. Templated on the scalar as SacT.
#include <Eigen/Dense>
#include <vector>

#include "gail_vr/core/action_scale.h"
#include "gail_vr/core/replay_buffer.h"
#include "gail_vr/core/twin_critic.h"

namespace gail_vr {

struct Td3Config {
  std::vector<int> hidden{256, 256};
  Activation activation = Activation::Relu;
  OptimizerConfig actor_optimizer{OptimizerType::Adam, 3e-4, 0.9, 0.999, 0.99, 1e-8};
  OptimizerConfig critic_optimizer{OptimizerType::Adam, 3e-4, 0.9, 0.999, 0.99, 1e-8};
  double gamma = 0.99, tau = 0.005;
  double policy_noise = 0.2, noise_clip = 0.5;  // target-policy smoothing, in [-1, 1] units
  int policy_delay = 2;
  // The loop's exploration (off_policy_trainer.h): Gaussian noise of this std on the actor's
  // squashed action, in [-1, 1] units, clipped to the bounds.
  double exploration_noise = 0.1;
  // The observations' absorbing indicator row (replay_buffer.h's realStates), or -1: set by the
  // learner when the loop runs with absorbing states.
  int absorbing_row = -1;
  void validate() const;  // throws std::invalid_argument naming the field
};

struct Td3Stats {
  double q1 = 0, q2 = 0, critic_loss = 0;
  double actor_loss = 0;       // of the last actor update
  bool actor_updated = false;  // this update was a policy_delay-th one
};

template <typename Scalar>
class Td3T {
public:
  using Matrix = typename MlpT<Scalar>::Matrix;
  using Vector = typename MlpT<Scalar>::Vector;
  using Batch = ReplayBatchT<Scalar>;

  Td3T(int obs_dim, const Eigen::VectorXd& low, const Eigen::VectorXd& high, const Td3Config& config, Rng& rng);

  Td3Stats update(const Batch& batch, Rng& rng);
  Vector tdTargets(const Batch& batch, Rng& rng);
  // -mean Q_1(s, a(s)) at the batch's states; leaves its gradient in actor().grad().
  double actorLossAndGrad(const Batch& batch);
  // The actor's (or its target's) env actions at normalized observations.
  Matrix act(const Matrix& obs) { return scaled(actor_, obs); }

  MlpT<Scalar>& actor() { return actor_; }
  const MlpT<Scalar>& actor() const { return actor_; }
  MlpT<Scalar>& actorTarget() { return actor_target_; }
  TwinCriticT<Scalar>& critics() { return critics_; }
  const TwinCriticT<Scalar>& critics() const { return critics_; }
  int64_t updates() const { return updates_; }

  void save(Checkpoint& ck, const std::string& prefix) const;
  void load(const Checkpoint& ck, const std::string& prefix);  // throws CheckpointError

private:
  Matrix scaled(MlpT<Scalar>& net, const Matrix& obs) { return scale_.toEnv(net.forward(obs).array().tanh().matrix()); }
  Td3Config config_;
  ActionScaleT<Scalar> scale_;
  MlpT<Scalar> actor_, actor_target_;
  TwinCriticT<Scalar> critics_;
  OptimizerT<Scalar> actor_opt_;
  int64_t updates_ = 0;
  double last_actor_loss_ = 0;
};

extern template class Td3T<double>;
extern template class Td3T<float>;
using Td3 = Td3T<float>;

}  // namespace gail_vr
