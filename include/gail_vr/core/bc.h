#pragma once
// Behaviour cloning: maximize the log-likelihood of expert actions under the Gaussian policy,
// with a held-out validation split. Also the warm start of the adversarial algorithms.
#include <Eigen/Dense>
#include <vector>

#include "gail_vr/core/checkpoint.h"
#include "gail_vr/core/gaussian_policy.h"
#include "gail_vr/core/optimizer.h"

namespace gail_vr {

struct BcConfig {
  int epochs = 0;  // as a warm start: 0 disables it
  int batch_size = 64;
  OptimizerConfig optimizer{OptimizerType::Adam, 1e-3, 0.9, 0.999, 0.99, 1e-8};
  double validation_fraction = 0.1;
};

struct BcStats {
  double train_nll = 0, validation_nll = 0;  // mean negative log-likelihood per pair
  int epoch = 0;
};

// One optimizer step on the mean negative log-likelihood of actions (act x B) at normalized obs;
// returns that NLL before the step. The step of bc, its warm start, and dagger.
double behaviourCloningStep(GaussianPolicy& policy, Optimizer& optimizer, const Eigen::MatrixXd& obs,
                            const Eigen::MatrixXd& actions);

class BehaviorCloning {
public:
  // obs: normalized expert observations (obs x M), actions (act x M).
  BehaviorCloning(const BcConfig& config, const Eigen::MatrixXd& obs, const Eigen::MatrixXd& actions,
                  Eigen::Index num_policy_params, Rng& rng);
  // One pass over the training split in shuffled minibatches.
  BcStats epoch(GaussianPolicy& policy, Rng& rng);
  // Mean negative log-likelihood of the given columns.
  double nll(GaussianPolicy& policy, const std::vector<Eigen::Index>& columns);
  Optimizer& optimizer() { return optimizer_; }
  // The per-run state (optimizer, epoch count, the training split's current order) under `prefix`.
  void save(Checkpoint& ck, const std::string& prefix) const;
  void load(const Checkpoint& ck, const std::string& prefix);  // throws CheckpointError

private:
  BcConfig config_;
  Eigen::MatrixXd obs_, actions_;
  std::vector<Eigen::Index> train_, validation_;
  Optimizer optimizer_;
  int epochs_done_ = 0;
};

}  // namespace gail_vr
