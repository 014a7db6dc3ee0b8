// ppo: PPO on the environment's reward (how the shipped experts are made), or with
// reward_checkpoint on the reward an airl session learned (LearnedReward).
#include "gail_vr/core/algorithm.h"

namespace gail_vr {

AlgorithmRecipe ppoRecipe() {
  AlgorithmRecipe r;
  r.name = "ppo";
  r.summary = "PPO on the environment's reward (the experts), or on an airl run's learned reward";
  r.needs_demonstrations = false;
  r.defaults = [](TrainerConfig& c) { c.reward_normalization = RewardNormalization::ReturnStd; };
  r.reward = [](TrainerParts& p) -> std::unique_ptr<RewardModel> {
    if (p.config.reward_checkpoint.empty()) return std::make_unique<EnvironmentReward>();
    return std::make_unique<LearnedReward>(Checkpoint::read(p.config.reward_checkpoint), p.env.obsDim(),
                                           p.env.actDim());
  };
  r.updater = [](TrainerParts& p) {
    return std::make_unique<PpoUpdater>(p.config, p.env.numEnvs(), p.policy, p.value, nullptr);
  };
  return r;
}

}  // namespace gail_vr
