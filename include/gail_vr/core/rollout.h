#pragma once
// On-policy storage of N envs x T steps, and the two backward/forward passes over it: GAE and
// the GAIL-VR variance term. Sample i = t * N + e (time-major).
//
// Episode segments: a step ends its segment when the episode terminated (no bootstrap: the
// value after it is 0), was truncated by the time limit, or is the last step of the rollout
// (both bootstrap with bootstrap_values[i] = V(true next observation)).
#include "gail_vr/core/normalizer.h"

#include <Eigen/Dense>
#include <cstdint>
#include <vector>

namespace gail_vr {

struct RolloutBuffer {
  RolloutBuffer() = default;
  RolloutBuffer(int num_envs, int num_steps, int obs_dim, int act_dim);

  int num_envs = 0, num_steps = 0;
  Eigen::Index size() const { return Eigen::Index(num_envs) * num_steps; }
  Eigen::Index index(int t, int e) const { return Eigen::Index(t) * num_envs + e; }

  Eigen::MatrixXd obs;                  // (obs_dim x n) normalized observations seen by the networks
  Eigen::MatrixXd raw_obs;              // (obs_dim x n) the same unnormalized (for the normalizer)
  Eigen::MatrixXd raw_next_obs;         // (obs_dim x n) unnormalized observation after each step (the
                                        // episode's final one where it ended): AIRL's s'
  Eigen::MatrixXd actions;              // (act_dim x n) sampled actions (before clipping to the bounds)
  Eigen::MatrixXd env_actions;          // (act_dim x n) actions sent to the env (clipped to the bounds)
  Eigen::MatrixXd expert_actions;       // (act_dim x n) dagger: the expert's action at every state (clipped);
                                        // empty for the other algorithms
  Eigen::VectorXd log_probs;            // (n) log pi_old(a|s)
  Eigen::VectorXd values;               // (n) V_old(s)
  Eigen::VectorXd rewards;              // (n) training reward (true or discriminator's)
  Eigen::VectorXd true_rewards;         // (n) environment reward, for reporting only
  std::vector<uint8_t> terminated;      // (n) episode ended in a terminal state
  std::vector<uint8_t> truncated;       // (n) episode ended by the time limit
  Eigen::VectorXd bootstrap_values;     // (n) V(next obs) where a segment is cut with bootstrap
  Eigen::VectorXd advantages, returns;  // (n) from computeGae()

  bool endsSegment(Eigen::Index i) const { return terminated[i] || truncated[i] || i >= size() - num_envs; }
  // Value that follows sample i inside its trajectory: 0 after termination, the bootstrap after
  // a cut, else V of the next step.
  double nextValue(Eigen::Index i) const {
    if (terminated[i]) return 0.0;
    if (endsSegment(i)) return bootstrap_values[i];
    return values[i + num_envs];
  }

  // Generalized advantage estimation; fills advantages and returns (= advantages + values).
  void computeGae(double gamma, double lambda);
};

// The GAIL-VR term of docs/ARCHITECTURE.md §4.2 for fake rewards r (n): with
//   Rhat(l) = sum_{t=l}^{e} gamma^{t-l} r_t + [cut with bootstrap] gamma^{e-l+1} V(s_{e+1}),
//   f = (1/n) sum_l (Rhat(l) - V(s_l))^2 and df/dr_t = g_t = (2/n) sum_{l<=t, same segment} gamma^{t-l} (Rhat(l) -
//   V(s_l)).
// centered: the deviations d_l = Rhat(l) - V(s_l) less their mean, f their variance; g has the same
// form with the centered deviations (the mean's own derivative sums to zero).
struct VarianceTerm {
  double f = 0.0;
  Eigen::VectorXd g;  // (n)
};
VarianceTerm varianceTerm(const RolloutBuffer& buffer, const Eigen::VectorXd& rewards, double gamma,
                          bool centered = false);

// Divides buffer.rewards by a std of the discounted return, then clips them to [-clip, clip].
// The return runs per env in time order, carried across rollouts in running_return (N) and
// restarted after every episode's end. history non-null (reward_normalization return_std): the
// std is history's, updated with each time step's N returns before that step is scaled, so it
// holds every return of the run. history null (batch_return_std): the std of this rollout's
// n returns alone, one scale for the rollout, which forgets earlier rollouts' rewards (wgail's
// critic drifts: docs/RESULTS.md, wgail_reward_norm).
void scaleRewardsByReturnStd(RolloutBuffer& buffer, double gamma, double clip, Eigen::VectorXd& running_return,
                             RunningNormalizer* history);

// 1 - Var(y - y_pred) / Var(y); NaN when Var(y) is 0.
double explainedVariance(const Eigen::VectorXd& y_pred, const Eigen::VectorXd& y);
double variance(const Eigen::VectorXd& x);

}  // namespace gail_vr
