#include "gail_vr/core/ppo.h"

#include <cmath>
#include <numeric>
#include <stdexcept>
#include <vector>

namespace gail_vr {

double surrogateLoss(const Eigen::VectorXd& log_probs, const Eigen::VectorXd& old_log_probs,
                     const Eigen::VectorXd& advantages, double clip, Eigen::VectorXd& dlogp, double* clip_fraction,
                     double* approx_kl) {
  const Eigen::Index B = log_probs.size();
  dlogp.resize(B);
  double loss = 0, clipped = 0, kl = 0;
  for (Eigen::Index b = 0; b < B; ++b) {
    const double log_ratio = log_probs[b] - old_log_probs[b];
    const double ratio = std::exp(log_ratio);
    const double A = advantages[b];
    const double unclipped_loss = -A * ratio;
    const double clipped_loss = -A * std::min(std::max(ratio, 1.0 - clip), 1.0 + clip);
    // The max picks the clipped (constant) branch only when it is strictly larger.
    if (clipped_loss > unclipped_loss) {
      loss += clipped_loss;
      dlogp[b] = 0.0;
    } else {
      loss += unclipped_loss;
      dlogp[b] = -A * ratio / double(B);
    }
    clipped += std::abs(ratio - 1.0) > clip;
    kl += (ratio - 1.0) - log_ratio;
  }
  if (clip_fraction) *clip_fraction = clipped / double(B);
  if (approx_kl) *approx_kl = kl / double(B);
  return loss / double(B);
}

double valueLoss(const Eigen::VectorXd& values, const Eigen::VectorXd& old_values, const Eigen::VectorXd& returns,
                 double clip, bool clip_value_loss, Eigen::VectorXd& dvalue) {
  const Eigen::Index B = values.size();
  dvalue.resize(B);
  double loss = 0;
  for (Eigen::Index b = 0; b < B; ++b) {
    const double err = values[b] - returns[b];
    double sq = err * err, grad = err;
    if (clip_value_loss) {
      const double clipped_v = old_values[b] + std::min(std::max(values[b] - old_values[b], -clip), clip);
      const double err_c = clipped_v - returns[b];
      if (err_c * err_c > sq) {
        sq = err_c * err_c;
        // d clipped_v / dV is 1 inside the clip range, 0 outside.
        grad = std::abs(values[b] - old_values[b]) < clip ? err_c : 0.0;
      }
    }
    loss += 0.5 * sq;
    dvalue[b] = grad / double(B);
  }
  return loss / double(B);
}

PpoStats Ppo::update(GaussianPolicy& policy, Mlp& value, Optimizer& policy_opt, Optimizer& value_opt,
                     const RolloutBuffer& buffer, Rng& rng) {
  const Eigen::Index n = buffer.size();
  const Eigen::Index mb_size = n / config_.minibatches;
  if (mb_size < 2) throw std::invalid_argument("PPO minibatches: fewer than 2 samples per minibatch");
  std::vector<Eigen::Index> order(n);
  std::iota(order.begin(), order.end(), 0);

  PpoStats stats;
  double sum_pl = 0, sum_vl = 0, sum_kl = 0, sum_cf = 0, sum_pgn = 0, sum_vgn = 0;
  int steps = 0;
  for (int epoch = 0; epoch < config_.epochs; ++epoch) {
    rng.shuffle(order);
    double epoch_kl = 0;
    for (int m = 0; m < config_.minibatches; ++m) {
      mb_obs_.resize(buffer.obs.rows(), mb_size);
      mb_act_.resize(buffer.actions.rows(), mb_size);
      mb_logp_old_.resize(mb_size);
      mb_adv_.resize(mb_size);
      mb_ret_.resize(mb_size);
      mb_v_old_.resize(mb_size);
      for (Eigen::Index k = 0; k < mb_size; ++k) {
        const Eigen::Index i = order[m * mb_size + k];
        mb_obs_.col(k) = buffer.obs.col(i);
        mb_act_.col(k) = buffer.actions.col(i);
        mb_logp_old_[k] = buffer.log_probs[i];
        mb_adv_[k] = buffer.advantages[i];
        mb_ret_[k] = buffer.returns[i];
        mb_v_old_[k] = buffer.values[i];
      }
      if (config_.normalize_advantages) {
        const double mean = mb_adv_.mean();
        const double std = std::sqrt((mb_adv_.array() - mean).square().sum() / double(mb_size - 1));
        mb_adv_ = (mb_adv_.array() - mean) / (std + 1e-8);
      }
      // Policy: surrogate - entropy_coef * H.
      policy.logProb(mb_obs_, mb_act_, logp_);
      double cf = 0, kl = 0;
      sum_pl += surrogateLoss(logp_, mb_logp_old_, mb_adv_, config_.clip, dlogp_, &cf, &kl);
      sum_cf += cf;
      sum_kl += kl;
      epoch_kl += kl;
      policy.net().zeroGrad();
      policy.backward(mb_act_, dlogp_, -config_.entropy_coef);
      sum_pgn += clipGradNorm(policy.net().grad(), config_.max_grad_norm);
      policy_opt.step(policy.net().params(), policy.net().grad());
      // The log-std's floor and ceiling (+-inf when off: max(x, -inf) and min(x, inf) are x).
      policy.net().extra() = policy.net().extra().cwiseMax(config_.min_log_std).cwiseMin(config_.max_log_std);
      // Critic: value_coef * value loss.
      const Eigen::VectorXd v = value.forward(mb_obs_).row(0).transpose();
      sum_vl += valueLoss(v, mb_v_old_, mb_ret_, config_.clip, config_.clip_value_loss, dv_);
      value.zeroGrad();
      value.backward(config_.value_coef * dv_.transpose());
      sum_vgn += clipGradNorm(value.grad(), config_.max_grad_norm);
      value_opt.step(value.params(), value.grad());
      ++steps;
    }
    stats.epochs_run = epoch + 1;
    if (config_.target_kl > 0 && epoch_kl / config_.minibatches > config_.target_kl) break;
  }
  stats.policy_loss = sum_pl / steps;
  stats.value_loss = sum_vl / steps;
  stats.approx_kl = sum_kl / steps;
  stats.clip_fraction = sum_cf / steps;
  stats.policy_grad_norm = sum_pgn / steps;
  stats.value_grad_norm = sum_vgn / steps;
  stats.entropy = policy.entropy();
  stats.explained_variance = explainedVariance(buffer.values, buffer.returns);
  return stats;
}

}  // namespace gail_vr
