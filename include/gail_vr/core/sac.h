#pragma once
// Soft actor-critic (Haarnoja et al. 2018) as the off-policy learner's update, on a replay batch:
//   targets   y = r + gamma (1 - terminated) (min_j Qbar_j(s', a') - alpha log pi(a'|s')), a' ~ pi(s')
//             (a truncated transition bootstraps: s' is the true final observation; an absorbing
//             s' takes a' = 0 and log pi = 0, or -target_entropy with absorbing_entropy target)
//   critics   twin Q_j(s, a), each on mean (Q_j - y)^2
//   actor     mean(alpha log pi(a|s) - min_j Q_j(s, a)), a ~ pi(s) reparameterized (squashed_gaussian.h)
//   alpha     log alpha on mean(-log alpha (log pi + target_entropy)) when learned, else fixed;
//             held at or below max_alpha
//   targets   Qbar_j <- (1 - tau) Qbar_j + tau Q_j after every update
// Templated on the scalar: float for training, double for the finite-difference tests.
#include <Eigen/Dense>
#include <limits>
#include <string>
#include <vector>

#include "gail_vr/core/checkpoint.h"
#include "gail_vr/core/mlp.h"
#include "gail_vr/core/optimizer.h"
#include "gail_vr/core/replay_buffer.h"
#include "gail_vr/core/rng.h"
#include "gail_vr/core/squashed_gaussian.h"
#include "gail_vr/core/twin_critic.h"

namespace gail_vr {

struct SacConfig {
  std::vector<int> hidden{256, 256};
  Activation activation = Activation::Relu;
  OptimizerConfig actor_optimizer{OptimizerType::Adam, 3e-4, 0.9, 0.999, 0.99, 1e-8};
  OptimizerConfig critic_optimizer{OptimizerType::Adam, 1e-3, 0.9, 0.999, 0.99, 1e-8};
  OptimizerConfig alpha_optimizer{OptimizerType::Adam, 1e-3, 0.9, 0.999, 0.99, 1e-8};
  double gamma = 0.99, tau = 0.005;
  double init_alpha = 1.0;
  bool learn_alpha = true;
  // A ceiling on the learned alpha (infinity: none). Where the policy wants less entropy than the
  // target, alpha climbs, and the entropy term then outweighs the reward.
  double max_alpha = std::numeric_limits<double>::infinity();
  // The entropy alpha is tuned to keep; NaN: -act_dim.
  double target_entropy = std::numeric_limits<double>::quiet_NaN();
  // The observations' absorbing indicator row (replay_buffer.h's realStates), or -1: set by the
  // learner when the loop runs with absorbing states.
  int absorbing_row = -1;
  // What the absorbing state's one action pays in the targets' entropy term: zero (none), or
  // target (target_entropy, what a live state pays on average once alpha has tuned it: the
  // temperature then gives no reason to live or to fall, and the reward alone decides).
  std::string absorbing_entropy = "zero";
  void validate() const;  // throws std::invalid_argument naming the field
};

struct SacStats {
  double q1 = 0, q2 = 0;                          // mean Q of the batch's pairs
  double critic_loss = 0;                         // sum of the twins' mean squared TD errors
  double actor_loss = 0, alpha = 0, entropy = 0;  // entropy: -mean log pi of the actor's samples
};

template <typename Scalar>
class SacT {
public:
  using Matrix = typename MlpT<Scalar>::Matrix;
  using Vector = typename MlpT<Scalar>::Vector;
  using Batch = ReplayBatchT<Scalar>;

  SacT(int obs_dim, const Eigen::VectorXd& low, const Eigen::VectorXd& high, const SacConfig& config, Rng& rng);

  // One update of critics, actor and alpha on the batch (observations normalized), then the targets.
  SacStats update(const Batch& batch, Rng& rng);

  // Its parts, for the tests and for imitation learners that change the reward.
  Vector tdTargets(const Batch& batch, Rng& rng);
  // Mean squared TD error of critic j against y; leaves its gradient in critic(j).grad().
  double criticLossAndGrad(int j, const Batch& batch, const Vector& y);
  // The actor's loss on a fresh reparameterized sample at the batch's states; leaves its gradient
  // in actor().net().grad() and the sample's log-probabilities in log_probs.
  double actorLossAndGrad(const Batch& batch, Rng& rng, Vector& log_probs);

  SquashedGaussianT<Scalar>& actor() { return actor_; }
  const SquashedGaussianT<Scalar>& actor() const { return actor_; }
  MlpT<Scalar>& critic(int j) { return critics_.net(j); }
  const MlpT<Scalar>& critic(int j) const { return critics_.net(j); }
  MlpT<Scalar>& target(int j) { return critics_.target(j); }
  TwinCriticT<Scalar>& critics() { return critics_; }
  double alpha() const { return std::exp(double(log_alpha_[0])); }

  void save(Checkpoint& ck, const std::string& prefix) const;
  void load(const Checkpoint& ck, const std::string& prefix);  // throws CheckpointError

private:
  SacConfig config_;
  double target_entropy_;
  double absorbing_log_prob_;  // log pi of the absorbing state's one action in the targets
  Scalar log_max_alpha_;       // the ceiling on log alpha (infinity: none)
  SquashedGaussianT<Scalar> actor_;
  TwinCriticT<Scalar> critics_;
  Vector log_alpha_;
  OptimizerT<Scalar> actor_opt_, alpha_opt_;
  // The mean over the last actorLossAndGrad's real states (all, without absorbing states).
  double realMean(const Vector& v) const;
  Matrix next_actions_, actions_;
  Vector next_log_probs_, real_;
};

extern template class SacT<double>;
extern template class SacT<float>;
using Sac = SacT<float>;

}  // namespace gail_vr
