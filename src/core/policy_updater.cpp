#include "gail_vr/core/policy_updater.h"

#include "gail_vr/core/policy_io.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace gail_vr {

PpoUpdater::PpoUpdater(const TrainerConfig& config, int num_envs, const GaussianPolicy& policy, const Mlp& value,
                       std::unique_ptr<BehaviorCloning> warm_start)
    : config_(config),
      policy_opt_(config.policy_optimizer, policy.net().numParams()),
      value_opt_(config.value_optimizer, value.numParams()),
      ppo_(config.ppo),
      warm_start_(std::move(warm_start)) {
  // Known now, not only after the first rollout: PPO needs 2 samples a minibatch.
  const int64_t n = int64_t(num_envs) * config.num_steps;
  if (n / config.ppo.minibatches < 2)
    throw std::invalid_argument("ppo/minibatches " + std::to_string(config.ppo.minibatches) +
                                " leaves fewer than 2 samples per minibatch of the " + std::to_string(n) +
                                "-sample rollout (num_envs " + std::to_string(num_envs) + " x num_steps " +
                                std::to_string(config.num_steps) + ")");
}

double scheduledRate(const TrainerConfig& config, const OptimizerConfig& optimizer, double progress) {
  return config.anneal_learning_rate ? linearDecay(optimizer.learning_rate, progress) : optimizer.learning_rate;
}

double PpoUpdater::schedule(double progress) {
  policy_opt_.setLearningRate(scheduledRate(config_, config_.policy_optimizer, progress));
  value_opt_.setLearningRate(scheduledRate(config_, config_.value_optimizer, progress));
  return scheduledRate(config_, config_.policy_optimizer, progress);
}

void PpoUpdater::beforeRollout(int64_t iteration, GaussianPolicy& policy, Rng& rng, IterationStats& stats) {
  if (warm_start_ && iteration == 1)
    for (int k = 0; k < config_.bc.epochs; ++k) stats.bc = warm_start_->epoch(policy, rng);
}

void PpoUpdater::update(GaussianPolicy& policy, Mlp& value, RolloutBuffer& rollout, Rng& rng, IterationStats& stats) {
  rollout.computeGae(config_.gamma, config_.gae_lambda);
  stats.advantage_variance = variance(rollout.advantages);
  stats.ppo = ppo_.update(policy, value, policy_opt_, value_opt_, rollout, rng);
}

void PpoUpdater::save(Checkpoint& ck) const {
  putOptimizer(ck, "policy_opt", policy_opt_);
  putOptimizer(ck, "value_opt", value_opt_);
  if (warm_start_) warm_start_->save(ck, "bc");
}

void PpoUpdater::load(const Checkpoint& ck) {
  getOptimizer(ck, "policy_opt", policy_opt_);
  getOptimizer(ck, "value_opt", value_opt_);
  if (warm_start_) warm_start_->load(ck, "bc");
}

DaggerUpdater::DaggerUpdater(const TrainerConfig& config, const Eigen::MatrixXd& demo_obs,
                             const Eigen::MatrixXd& demo_actions, const RunningNormalizer& obs_norm,
                             Eigen::Index num_policy_params)
    : config_(config),
      obs_norm_(obs_norm),
      optimizer_(config.bc.optimizer, num_policy_params),
      obs_(demo_obs),
      actions_(demo_actions),
      pairs_(demo_obs.cols()),
      demo_pairs_(demo_obs.cols()) {
  if (demo_obs.cols() != demo_actions.cols() || demo_obs.cols() == 0)
    throw std::invalid_argument("dagger needs a non-empty demonstration set");
}

void DaggerUpdater::update(GaussianPolicy& policy, Mlp&, RolloutBuffer& rollout, Rng& rng, IterationStats& stats) {
  const int N = rollout.num_envs, T = rollout.num_steps, k = config_.dagger.keep_every;
  if (rollout.expert_actions.cols() != rollout.size())
    throw std::invalid_argument("dagger: the rollout carries no expert labels");
  const int offset = int(rng.below(uint64_t(std::min(k, T))));
  const Eigen::Index added = Eigen::Index((T - offset + k - 1) / k) * N;
  if (pairs_ + added > obs_.cols()) {  // grow geometrically: an iteration copies the dataset rarely
    const Eigen::Index capacity = std::max(pairs_ + added, 2 * obs_.cols());
    obs_.conservativeResize(Eigen::NoChange, capacity);
    actions_.conservativeResize(Eigen::NoChange, capacity);
  }
  for (int t = offset; t < T; t += k)
    for (int e = 0; e < N; ++e) {
      obs_.col(pairs_) = rollout.raw_obs.col(rollout.index(t, e));
      actions_.col(pairs_++) = rollout.expert_actions.col(rollout.index(t, e));
    }
  const int B = config_.bc.batch_size;
  Eigen::MatrixXd o(obs_.rows(), B), a(actions_.rows(), B);
  Eigen::VectorXd logp;
  double nll = 0;
  for (int u = 0; u < config_.dagger.updates; ++u) {
    for (int b = 0; b < B; ++b) {
      const Eigen::Index j = Eigen::Index(rng.below(uint64_t(pairs_)));
      o.col(b) = obs_.col(j);
      a.col(b) = actions_.col(j);
    }
    nll += behaviourCloningStep(policy, optimizer_, obs_norm_.normalize(o), a);
  }
  policy.logProb(obs_norm_.normalize(obs_.leftCols(demo_pairs_)), actions_.leftCols(demo_pairs_), logp);
  stats.ppo.entropy = policy.entropy();
  stats.bc.train_nll = nll / config_.dagger.updates;
  stats.bc.validation_nll = -logp.mean();
  stats.dataset_pairs = pairs_;
}

void DaggerUpdater::save(Checkpoint& ck) const {
  const Eigen::MatrixXd o = obs_.leftCols(pairs_), a = actions_.leftCols(pairs_);
  ck.put("dagger.obs", Eigen::Map<const Eigen::VectorXd>(o.data(), o.size()));
  ck.put("dagger.actions", Eigen::Map<const Eigen::VectorXd>(a.data(), a.size()));
  putOptimizer(ck, "dagger.opt", optimizer_);
}

void DaggerUpdater::load(const Checkpoint& ck) {
  const Eigen::VectorXd o = ck.get("dagger.obs", -1), a = ck.get("dagger.actions", -1);
  const Eigen::Index od = obs_.rows(), ad = actions_.rows();
  if (o.size() % od != 0 || a.size() != o.size() / od * ad || o.size() / od < demo_pairs_)
    throw CheckpointError("dagger.obs and dagger.actions do not hold one dataset of this run's dimensions");
  const Eigen::Index pairs = o.size() / od;
  // The dataset begins with this run's demonstrations, or the checkpoint is another run's.
  const Eigen::Map<const Eigen::MatrixXd> obs(o.data(), od, pairs), actions(a.data(), ad, pairs);
  if (obs.leftCols(demo_pairs_) != obs_.leftCols(demo_pairs_) ||
      actions.leftCols(demo_pairs_) != actions_.leftCols(demo_pairs_))
    throw CheckpointError("dagger.obs does not begin with this run's demonstrations");
  getOptimizer(ck, "dagger.opt", optimizer_);
  obs_ = obs;
  actions_ = actions;
  pairs_ = pairs;
}

}  // namespace gail_vr
