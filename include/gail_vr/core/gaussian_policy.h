#pragma once
// Diagonal Gaussian policy: an MLP gives the mean, a state-independent log-std (the MLP's extra
// parameters) the spread. log pi(a|s) = sum_i -(a_i - mu_i)^2 / (2 sigma_i^2) - log sigma_i - log(2 pi)/2.
// A squashed policy is an off-policy actor (sac, td3) exported for evaluation and deployment: its
// mean action is centre + half_range tanh(mu(s)) within the action bounds, its samples
// centre + half_range tanh(mu + sigma eps). It acts (mean, sample); it does not train.
#include <Eigen/Dense>
#include <vector>

#include "gail_vr/core/action_scale.h"
#include "gail_vr/core/mlp.h"

namespace gail_vr {

class GaussianPolicy {
public:
  GaussianPolicy() = default;
  GaussianPolicy(int obs_dim, int act_dim, const std::vector<int>& hidden, Activation activation,
                 double init_log_std = 0.0);
  // Orthogonal init with gain sqrt(2) on hidden layers and 0.01 on the mean layer (as in PPO).
  void init(Rng& rng);

  int obsDim() const { return net_.inputDim(); }
  int actDim() const { return net_.outputDim(); }
  Mlp& net() { return net_; }
  const Mlp& net() const { return net_; }
  Eigen::Map<const Eigen::VectorXd> logStd() const { return net_.extra(); }

  // Squashes mean and samples into [low, high] (finite, low < high; std::invalid_argument otherwise).
  void squashTo(const Eigen::VectorXd& low, const Eigen::VectorXd& high);
  bool squashed() const { return squash_low_.size() > 0; }
  const Eigen::VectorXd& squashLow() const { return squash_low_; }
  const Eigen::VectorXd& squashHigh() const { return squash_high_; }

  // Mean actions (act x B) of normalized observations (obs x B); caches for backward().
  const Eigen::MatrixXd& mean(const Eigen::MatrixXd& obs);

  // Draws actions (act x B) and their log-probabilities (of the squashed density when squashed).
  void sample(const Eigen::MatrixXd& obs, Rng& rng, Eigen::MatrixXd& actions, Eigen::VectorXd& log_probs);

  // log pi(actions | obs) per column; caches for backward(). Not for a squashed policy (logic_error).
  void logProb(const Eigen::MatrixXd& obs, const Eigen::MatrixXd& actions, Eigen::VectorXd& log_probs);

  // Entropy of the (state-independent) distribution: sum_i log sigma_i + d (1 + log 2 pi) / 2.
  double entropy() const;

  // Adds to net().grad() the gradient of L given dL/dlogp (per column of the last logProb call,
  // with the same actions) and dL/dentropy.
  void backward(const Eigen::MatrixXd& actions, const Eigen::VectorXd& dlogp, double dentropy);

private:
  void requireUnsquashed(const char* what) const;
  Mlp net_;
  Eigen::VectorXd squash_low_, squash_high_;  // empty: not squashed
  ActionScaleT<double> squash_;
  Eigen::MatrixXd squashed_mean_;
};

}  // namespace gail_vr
