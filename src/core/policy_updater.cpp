#include "gail_vr/core/policy_updater.h"

#include "gail_vr/core/policy_io.h"

namespace gail_vr {

PpoUpdater::PpoUpdater(const TrainerConfig& config, const GaussianPolicy& policy, const Mlp& value,
                       std::unique_ptr<BehaviorCloning> warm_start)
    : config_(config),
      policy_opt_(config.policy_optimizer, policy.net().numParams()),
      value_opt_(config.value_optimizer, value.numParams()),
      ppo_(config.ppo),
      warm_start_(std::move(warm_start)) {}

double PpoUpdater::schedule(double progress) {
  auto rate = [&](const OptimizerConfig& c) {
    return config_.anneal_learning_rate ? linearDecay(c.learning_rate, progress) : c.learning_rate;
  };
  policy_opt_.setLearningRate(rate(config_.policy_optimizer));
  value_opt_.setLearningRate(rate(config_.value_optimizer));
  return rate(config_.policy_optimizer);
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

}  // namespace gail_vr
