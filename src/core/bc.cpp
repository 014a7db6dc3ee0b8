#include "gail_vr/core/bc.h"

#include "gail_vr/core/policy_io.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace gail_vr {

double behaviourCloningStep(GaussianPolicy& policy, Optimizer& optimizer, const Eigen::MatrixXd& obs,
                            const Eigen::MatrixXd& actions) {
  Eigen::VectorXd logp;
  policy.logProb(obs, actions, logp);
  policy.net().zeroGrad();
  policy.backward(actions, Eigen::VectorXd::Constant(logp.size(), -1.0 / double(logp.size())), 0.0);
  optimizer.step(policy.net().params(), policy.net().grad());
  return -logp.mean();
}

BehaviorCloning::BehaviorCloning(const BcConfig& config, const Eigen::MatrixXd& obs, const Eigen::MatrixXd& actions,
                                 Eigen::Index num_policy_params, Rng& rng)
    : config_(config), obs_(obs), actions_(actions), optimizer_(config.optimizer, num_policy_params) {
  if (obs.cols() != actions.cols() || obs.cols() < 2)
    throw std::invalid_argument("behaviour cloning needs at least 2 expert pairs");
  if (config.batch_size < 1) throw std::invalid_argument("bc batch_size must be >= 1");
  if (!(config.validation_fraction >= 0 && config.validation_fraction < 1))
    throw std::invalid_argument("bc validation_fraction must be in [0, 1)");
  std::vector<Eigen::Index> all(obs.cols());
  std::iota(all.begin(), all.end(), 0);
  rng.shuffle(all);
  const size_t num_val = size_t(config.validation_fraction * double(all.size()));
  validation_.assign(all.begin(), all.begin() + num_val);
  train_.assign(all.begin() + num_val, all.end());
}

double BehaviorCloning::nll(GaussianPolicy& policy, const std::vector<Eigen::Index>& columns) {
  if (columns.empty()) return 0.0;
  Eigen::MatrixXd o, a;
  gatherColumns(obs_, columns.data(), columns.size(), o);
  gatherColumns(actions_, columns.data(), columns.size(), a);
  Eigen::VectorXd logp;
  policy.logProb(o, a, logp);
  return -logp.mean();
}

BcStats BehaviorCloning::epoch(GaussianPolicy& policy, Rng& rng) {
  rng.shuffle(train_);
  Eigen::MatrixXd o, a;
  for (size_t begin = 0; begin < train_.size(); begin += size_t(config_.batch_size)) {
    const size_t end = std::min(train_.size(), begin + size_t(config_.batch_size));
    gatherColumns(obs_, train_.data() + begin, end - begin, o);
    gatherColumns(actions_, train_.data() + begin, end - begin, a);
    behaviourCloningStep(policy, optimizer_, o, a);
  }
  BcStats stats;
  stats.epoch = ++epochs_done_;
  stats.train_nll = nll(policy, train_);
  stats.validation_nll = nll(policy, validation_);
  return stats;
}

namespace {
Eigen::VectorXd toVector(const std::vector<Eigen::Index>& v) {
  Eigen::VectorXd out(Eigen::Index(v.size()));
  for (size_t k = 0; k < v.size(); ++k) out[Eigen::Index(k)] = double(v[k]);
  return out;
}
// Column indices below n; anything else (a cast of 1e300 would be undefined) is refused.
std::vector<Eigen::Index> toColumns(const Eigen::VectorXd& v, Eigen::Index n, const std::string& what) {
  std::vector<Eigen::Index> out(size_t(v.size()));
  for (size_t k = 0; k < out.size(); ++k) {
    const double x = v[Eigen::Index(k)];
    if (!(x >= 0 && x < double(n) && x == std::floor(x)))
      throw CheckpointError(what + " holds " + std::to_string(x) + ", not a column of this run's " + std::to_string(n) +
                            " demonstration pairs");
    out[k] = Eigen::Index(x);
  }
  return out;
}
}  // namespace

void BehaviorCloning::save(Checkpoint& ck, const std::string& prefix) const {
  putOptimizer(ck, prefix + ".opt", optimizer_);
  ck.putInt(prefix + ".epochs", epochs_done_);
  ck.put(prefix + ".train_order", toVector(train_));
  ck.put(prefix + ".validation", toVector(validation_));
}

void BehaviorCloning::load(const Checkpoint& ck, const std::string& prefix) {
  const Eigen::Index n = obs_.cols();
  std::vector<Eigen::Index> train =
      toColumns(ck.get(prefix + ".train_order", Eigen::Index(train_.size())), n, ck.label(prefix + ".train_order"));
  std::vector<Eigen::Index> validation =
      toColumns(ck.get(prefix + ".validation", Eigen::Index(validation_.size())), n, ck.label(prefix + ".validation"));
  // Together the two splits must hold every pair once, or the checkpoint has other demonstrations.
  std::vector<Eigen::Index> all = train;
  all.insert(all.end(), validation.begin(), validation.end());
  std::sort(all.begin(), all.end());
  for (size_t k = 0; k < all.size(); ++k)
    if (all[k] != Eigen::Index(k))
      throw CheckpointError(prefix + ".train_order and " + prefix + ".validation do not split this run's " +
                            std::to_string(obs_.cols()) + " demonstration pairs");
  getOptimizer(ck, prefix + ".opt", optimizer_);
  epochs_done_ = int(ck.getCount(prefix + ".epochs"));
  train_ = std::move(train);
  validation_ = std::move(validation);
}

}  // namespace gail_vr
