#pragma once
// Proximal policy optimization (clipped surrogate) on a filled RolloutBuffer.
#include <Eigen/Dense>
#include <limits>

#include "gail_vr/core/gaussian_policy.h"
#include "gail_vr/core/mlp.h"
#include "gail_vr/core/optimizer.h"
#include "gail_vr/core/rollout.h"

namespace gail_vr {

struct PpoConfig {
  int epochs = 10;
  int minibatches = 32;
  double clip = 0.2;
  bool clip_value_loss = true;
  double value_coef = 0.5;
  double entropy_coef = 0.0;
  double max_grad_norm = 0.5;
  double target_kl = 0.0;  // > 0: stop the epochs once the approximate KL exceeds it
  bool normalize_advantages = true;
  // Floor on the policy's log standard deviation, enforced after every step (-inf: none). Against
  // mean-action demonstrations the GAIL family drives the noise towards 0, and without noise
  // inverted_double_pendulum's policy never recovers once it falls (docs/RESULTS.md, idp_log_std).
  double min_log_std = -std::numeric_limits<double>::infinity();
  // Ceiling on it (+inf: none). AIRL's reward f - log pi pays for entropy, and on half_cheetah,
  // swimmer and reacher its noise grows without bound; a ceiling of 0 did not fix that (its
  // discriminator saturates instead: docs/RESULTS.md, airl_log_std), so none ships.
  double max_log_std = std::numeric_limits<double>::infinity();
};

struct PpoStats {
  double policy_loss = 0, value_loss = 0, entropy = 0;
  double approx_kl = 0, clip_fraction = 0, explained_variance = 0;
  double policy_grad_norm = 0, value_grad_norm = 0;  // mean over minibatches, before clipping
  int epochs_run = 0;
};

// Loss pieces of one minibatch, exposed for tests. Writes dL/dlogp_new (B) and dL/dV (B).
// Policy loss: mean_b max(-A_b r_b, -A_b clip(r_b, 1-eps, 1+eps)), r_b = exp(logp_new - logp_old).
double surrogateLoss(const Eigen::VectorXd& log_probs, const Eigen::VectorXd& old_log_probs,
                     const Eigen::VectorXd& advantages, double clip, Eigen::VectorXd& dlogp,
                     double* clip_fraction = nullptr, double* approx_kl = nullptr);
// Value loss: 0.5 mean_b max((V - R)^2, (V_old + clip(V - V_old, -eps, eps) - R)^2), or without clipping
// 0.5 mean_b (V - R)^2.
double valueLoss(const Eigen::VectorXd& values, const Eigen::VectorXd& old_values, const Eigen::VectorXd& returns,
                 double clip, bool clip_value_loss, Eigen::VectorXd& dvalue);

class Ppo {
public:
  explicit Ppo(const PpoConfig& config) : config_(config) {}
  // Uses buffer.obs, actions, log_probs, values, advantages, returns.
  PpoStats update(GaussianPolicy& policy, Mlp& value, Optimizer& policy_opt, Optimizer& value_opt,
                  const RolloutBuffer& buffer, Rng& rng);
  const PpoConfig& config() const { return config_; }

private:
  PpoConfig config_;
  // Minibatch workspace, reused across updates.
  Eigen::MatrixXd mb_obs_, mb_act_;
  Eigen::VectorXd mb_logp_old_, mb_adv_, mb_ret_, mb_v_old_, logp_, dlogp_, dv_;
};

}  // namespace gail_vr
