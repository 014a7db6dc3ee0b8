#include "gail_vr/core/rollout.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace gail_vr {

RolloutBuffer::RolloutBuffer(int num_envs_, int num_steps_, int obs_dim, int act_dim)
    : num_envs(num_envs_), num_steps(num_steps_) {
  if (num_envs <= 0 || num_steps <= 0) throw std::invalid_argument("RolloutBuffer needs num_envs, num_steps > 0");
  const Eigen::Index n = size();
  obs.setZero(obs_dim, n);
  raw_obs.setZero(obs_dim, n);
  raw_next_obs.setZero(obs_dim, n);
  actions.setZero(act_dim, n);
  env_actions.setZero(act_dim, n);
  log_probs.setZero(n);
  values.setZero(n);
  rewards.setZero(n);
  true_rewards.setZero(n);
  terminated.assign(n, 0);
  truncated.assign(n, 0);
  bootstrap_values.setZero(n);
  advantages.setZero(n);
  returns.setZero(n);
}

void RolloutBuffer::computeGae(double gamma, double lambda) {
  advantages.resize(size());
  for (Eigen::Index i = size() - 1; i >= 0; --i) {
    const double delta = rewards[i] + gamma * nextValue(i) - values[i];
    const double carry = endsSegment(i) ? 0.0 : advantages[i + num_envs];
    advantages[i] = delta + gamma * lambda * carry;
  }
  returns = advantages + values;
}

VarianceTerm varianceTerm(const RolloutBuffer& buffer, const Eigen::VectorXd& rewards, double gamma, bool centered) {
  const Eigen::Index n = buffer.size(), N = buffer.num_envs;
  if (rewards.size() != n) throw std::invalid_argument("varianceTerm: reward count differs from the rollout's");
  // Backward pass: discounted reward-to-go with the segment's bootstrap.
  Eigen::VectorXd deviation(n);  // Rhat(l) - V(s_l)
  Eigen::VectorXd rhat(n);
  for (Eigen::Index i = n - 1; i >= 0; --i) {
    const double next = buffer.endsSegment(i) ? buffer.nextValue(i) : rhat[i + N];
    rhat[i] = rewards[i] + gamma * next;
    deviation[i] = rhat[i] - buffer.values[i];
  }
  if (centered) deviation.array() -= deviation.mean();
  VarianceTerm out;
  out.f = deviation.squaredNorm() / double(n);
  // Forward pass: discounted sum of the deviations of the segment's earlier samples.
  out.g.resize(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const bool starts_segment = i < N || buffer.endsSegment(i - N);
    out.g[i] = deviation[i] + (starts_segment ? 0.0 : gamma * out.g[i - N]);
  }
  out.g *= 2.0 / double(n);
  return out;
}

void scaleRewardsByReturnStd(RolloutBuffer& buffer, double gamma, double clip, Eigen::VectorXd& running_return,
                             RunningNormalizer* history) {
  const int N = buffer.num_envs;
  Eigen::VectorXd returns(buffer.size());
  for (int t = 0; t < buffer.num_steps; ++t) {
    const Eigen::Index c0 = buffer.index(t, 0);
    running_return = running_return * gamma + buffer.rewards.segment(c0, N);
    returns.segment(c0, N) = running_return;
    for (int e = 0; e < N; ++e)
      if (buffer.terminated[c0 + e] || buffer.truncated[c0 + e]) running_return[e] = 0.0;
  }
  const auto inverse_std = [](double var) { return 1.0 / std::sqrt(var + 1e-8); };
  double scale = history ? 0.0 : inverse_std(variance(returns));  // return_std: set step by step below
  for (int t = 0; t < buffer.num_steps; ++t) {
    const Eigen::Index c0 = buffer.index(t, 0);
    if (history) {
      history->update(returns.segment(c0, N).transpose());
      scale = inverse_std(history->variance()[0]);
    }
    for (int e = 0; e < N; ++e) buffer.rewards[c0 + e] = std::clamp(buffer.rewards[c0 + e] * scale, -clip, clip);
  }
}

double variance(const Eigen::VectorXd& x) {
  if (x.size() == 0) return std::numeric_limits<double>::quiet_NaN();
  return (x.array() - x.mean()).square().mean();
}

double explainedVariance(const Eigen::VectorXd& y_pred, const Eigen::VectorXd& y) {
  const double var_y = variance(y);
  if (!(var_y > 0)) return std::numeric_limits<double>::quiet_NaN();
  return 1.0 - variance(y - y_pred) / var_y;
}

}  // namespace gail_vr
