#pragma once
// MGAIL (Baram et al. 2017): the policy is trained by backpropagating the discriminator's reward
// through a learned, differentiable forward model of the environment instead of by PPO.
//   ForwardModel        s' = s + m([s; a]) on normalized observations, an MLP trained by
//                       regression on the rollouts' transitions
//   mgailPolicyLoss     L = -(1/C) sum_chunks sum_k gamma^k log D(s_k, a_k) over chunks of H real
//                       steps, a_k = mu(s_k) + sigma eps_k with eps_k the rollout's own noise
//                       (reparameterization), and the gradient dL/dtheta through the chain
//                       s_{k+1} = f(s_k, a_k) + [s_{k+1} - f(s_k, a_k)]_held: the values are the
//                       real states, the derivatives the model's (the paper's correction)
//   MgailUpdater        both each iteration, on the GAIL discriminator of the AdversarialReward
// mgail_replay (src/core/algorithms/mgail_replay.cpp) takes the model and the loss to the replay loop.
// log D = -softplus(-logit), the non-saturating score: gail's reward -log(1 - D) has slope D, which
// vanishes where the discriminator is sure a pair is the policy's, and a pathwise gradient needs
// the slope (inverted_pendulum seed 1: 0.009 with -log(1 - D), 0.035 with log D; the point mass
// 0.84 and 1.04). Actions are clipped to the bounds where they enter the discriminator and the
// model, with the gradient passed straight through.
#include <Eigen/Dense>
#include <vector>

#include "gail_vr/core/discriminator.h"
#include "gail_vr/core/gaussian_policy.h"
#include "gail_vr/core/mlp.h"
#include "gail_vr/core/normalizer.h"
#include "gail_vr/core/optimizer.h"
#include "gail_vr/core/policy_updater.h"
#include "gail_vr/core/twin_critic.h"

namespace gail_vr {

class ForwardModel {
public:
  ForwardModel() = default;
  ForwardModel(int obs_dim, int act_dim, const std::vector<int>& hidden, Activation activation,
               const OptimizerConfig& optimizer, Rng& rng);
  // Next normalized observations (obs x B) of normalized obs and actions.
  Eigen::MatrixXd predict(const Eigen::MatrixXd& obs, const Eigen::MatrixXd& actions);
  // Mean squared error (per component) of predict against next_obs and its gradient in net().grad().
  double lossAndGradient(const Eigen::MatrixXd& obs, const Eigen::MatrixXd& actions, const Eigen::MatrixXd& next_obs);
  // `epochs` passes of shuffled minibatches (n / minibatches columns), one Adam step each;
  // returns the last epoch's mean loss.
  double train(const Eigen::MatrixXd& obs, const Eigen::MatrixXd& actions, const Eigen::MatrixXd& next_obs, int epochs,
               int minibatches, Rng& rng);
  // Given dL/ds' (obs x B) at (obs, actions), the vector-Jacobian products dL/ds and dL/da.
  void vjp(const Eigen::MatrixXd& obs, const Eigen::MatrixXd& actions, const Eigen::MatrixXd& dnext,
           Eigen::MatrixXd& dobs, Eigen::MatrixXd& dactions);

  Mlp& net() { return net_; }
  const Mlp& net() const { return net_; }
  Optimizer& optimizer() { return optimizer_; }
  const Optimizer& optimizer() const { return optimizer_; }

private:
  int obs_dim_ = 0;
  Mlp net_;
  Optimizer optimizer_;
  Eigen::MatrixXd x_;
};

// One minibatch of chunks for mgailPolicyLoss: per step k (H of them), the normalized
// observations (obs x C), the noise (act x C), whether chunk c has step k (valid), and whether its
// episode goes on from step k to k+1 (cont).
struct MgailChunks {
  std::vector<Eigen::MatrixXd> obs, noise;
  std::vector<Eigen::VectorXd> valid, cont;
  int horizon() const { return int(obs.size()); }
};

// L and dL/dtheta (added to policy.net().grad(), after zeroGrad) of the chunks; low/high bound the
// actions, and an action clipped there passes its gradient on to the policy (straight_through)
// or none (the clip's own derivative). The discriminator's and the model's own gradients are
// left zeroed. With a critic (mgail_replay's mgail.critic), the chain's last step is valued by
// its first twin Q_1(s_{H-1}, a_{H-1}), the score there and all beyond, instead of log D: the
// term -gamma^(H-1) Q_1, its gradient carried back through the chain like the scores'; the
// critic's own gradients are not touched.
double mgailPolicyLoss(GaussianPolicy& policy, Discriminator& disc, ForwardModel& model, const MgailChunks& chunks,
                       double gamma, const Eigen::VectorXd& low, const Eigen::VectorXd& high,
                       bool straight_through = true, TwinCriticT<double>* critic = nullptr);

class MgailUpdater : public PolicyUpdater {
public:
  // disc and obs_norm (the shared normalizer of policy and discriminator) must outlive this.
  MgailUpdater(const TrainerConfig& config, const GaussianPolicy& policy, Discriminator& disc,
               const RunningNormalizer& obs_norm, const Eigen::VectorXd& low, const Eigen::VectorXd& high, Rng& rng);
  double schedule(double progress) override;
  void beforeRollout(int64_t, GaussianPolicy&, Rng&, IterationStats&) override {}
  void update(GaussianPolicy& policy, Mlp& value, RolloutBuffer& rollout, Rng& rng, IterationStats& stats) override;
  bool done(int64_t, int64_t env_steps) const override { return env_steps >= config_.total_env_steps; }
  void save(Checkpoint& ck) const override;  // "policy_opt", "mgail_model", "mgail_model_opt"
  void load(const Checkpoint& ck) override;
  ForwardModel& model() { return model_; }

private:
  TrainerConfig config_;
  Discriminator& disc_;
  const RunningNormalizer& obs_norm_;
  Eigen::VectorXd low_, high_;
  Optimizer policy_opt_;
  ForwardModel model_;
};

}  // namespace gail_vr
