#include "gail_vr/core/trainer_config.h"

#include "gail_vr/core/algorithm.h"

#include <stdexcept>

namespace gail_vr {

RewardNormalization parseRewardNormalization(const std::string& name) {
  if (name == "none") return RewardNormalization::None;
  if (name == "return_std") return RewardNormalization::ReturnStd;
  if (name == "batch_return_std") return RewardNormalization::BatchReturnStd;
  throw std::invalid_argument("unknown reward_normalization '" + name +
                              "' (expected none, return_std or batch_return_std)");
}

std::string rewardNormalizationName(RewardNormalization n) {
  return n == RewardNormalization::None        ? "none"
         : n == RewardNormalization::ReturnStd ? "return_std"
                                               : "batch_return_std";
}

std::string discObsNormalizerName(DiscObsNormalizer n) {
  return n == DiscObsNormalizer::Shared ? "shared" : n == DiscObsNormalizer::Expert ? "expert" : "none";
}

DiscObsNormalizer parseDiscObsNormalizer(const std::string& name) {
  if (name == "shared") return DiscObsNormalizer::Shared;
  if (name == "expert") return DiscObsNormalizer::Expert;
  if (name == "none") return DiscObsNormalizer::None;
  throw std::invalid_argument("unknown disc_obs_normalizer '" + name + "' (expected shared, expert or none)");
}

void TrainerConfig::validate() const {
  auto require = [](bool ok, const std::string& what) {
    if (!ok) throw std::invalid_argument("invalid trainer config: " + what);
  };
  require(total_env_steps > 0, "total_env_steps must be > 0");
  require(num_steps > 0, "num_steps must be > 0");
  require(env_groups > 0, "env_groups must be > 0");
  require(gamma > 0 && gamma <= 1, "gamma must be in (0, 1]");
  require(gae_lambda >= 0 && gae_lambda <= 1, "gae_lambda must be in [0, 1]");
  require(ppo.epochs > 0, "ppo.epochs must be > 0");
  require(ppo.minibatches > 0, "ppo.minibatches must be > 0");
  require(ppo.clip > 0, "ppo.clip must be > 0");
  require(ppo.value_coef >= 0, "ppo.value_coef must be >= 0");
  require(ppo.min_log_std <= 5, "ppo.min_log_std must be a number <= 5 (-inf: no floor)");
  require(ppo.min_log_std <= ppo.max_log_std, "ppo.max_log_std must be >= ppo.min_log_std");
  require(disc_epochs > 0, "disc_epochs must be > 0");
  require(disc_minibatches > 0, "disc_minibatches must be > 0");
  require(vr_lambda >= 0, "vr_lambda must be >= 0");
  const AlgorithmRecipe& recipe = findAlgorithm(algorithm);
  require(recipe.adversarial || vr_lambda == 0,
          "vr_lambda must be 0 for " + algorithm + " (the regularizer acts on a discriminator's reward)");
  require(recipe.bce_reward || discriminator.reward_form == RewardForm::Gail,
          "reward_form must be gail for " + algorithm +
              " (the other forms map a BCE discriminator's logit: gail, gail_vr and gail_gp)");
  require(!absorbing || recipe.absorbing_states,
          "absorbing must be false for " + algorithm +
              " (absorbing states are judged by a discriminator of pairs: gail, gail_vr, gail_gp, wgail and dac)");
  require(!absorbing || gamma < 1, "gamma must be < 1 with absorbing (the absorbing state's value is r / (1 - gamma))");
  require(algorithm == "dac" || (dac.learner == "sac" && dac.disc_actions == "sampled"),
          "dac.learner and dac.disc_actions are dac's");
  require(
      sac.absorbing_entropy != "target" || (algorithm == "dac" && absorbing && dac.learner == "sac"),
      "sac.absorbing_entropy target is dac's with absorbing and dac.learner sac (the one sac with absorbing states)");
  require(algorithm == "dac" || disc_obs_normalizer != DiscObsNormalizer::None,
          "disc_obs_normalizer none is dac's (the on-policy discriminators see the policy's normalized inputs)");
  require(reward_histogram_bins > 0, "reward_histogram_bins must be > 0");
  require(return_window > 0, "return_window must be > 0");
  require(obs_clip > 0, "obs_clip must be > 0");
  // Fields that belong to one algorithm (the ROS reader refuses their keys for any other).
  require(algorithm == "airl" || (!airl_state_only && !airl_reward_floor && airl_entropy_bonus),
          "airl_state_only, airl_reward_floor and airl_entropy_bonus are airl's");
  require(algorithm == "ppo" || reward_checkpoint.empty(),
          "reward_checkpoint is ppo's (it trains on a learned reward instead of the environment's)");
  require(mgail.horizon > 0 && mgail.epochs > 0 && mgail.minibatches > 0 && mgail.model_epochs > 0 &&
              mgail.model_minibatches > 0 && mgail.chunks > 0,
          "mgail.horizon, epochs, minibatches, model_epochs, model_minibatches and chunks must be > 0");
  for (int h : mgail.model_hidden) require(h > 0, "mgail.model_hidden sizes must be > 0");
  require(mgail.min_log_std <= 5, "mgail.min_log_std must be a number <= 5 (-inf: no floor)");
  const MgailConfig unset;  // what the on-policy mgail leaves these two at
  require(algorithm == "mgail_replay" || (mgail.critic == unset.critic && mgail.min_log_std == unset.min_log_std),
          "mgail.critic and mgail.min_log_std are mgail_replay's");
  require(dagger.beta_decay >= 0 && dagger.beta_decay <= 1, "dagger.beta_decay must be in [0, 1]");
  require(dagger.updates > 0, "dagger.updates must be > 0");
  require(dagger.keep_every > 0, "dagger.keep_every must be > 0");
  for (int h : policy_hidden) require(h > 0, "policy_hidden sizes must be > 0");
  for (int h : value_hidden) require(h > 0, "value_hidden sizes must be > 0");
  for (int h : discriminator.hidden) require(h > 0, "discriminator.hidden sizes must be > 0");
  recipe.validate(*this);
}

}  // namespace gail_vr
