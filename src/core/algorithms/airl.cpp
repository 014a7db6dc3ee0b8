// airl: AIRL (Fu et al. 2018), D = e^f / (e^f + pi(a|s)) with f = g(s, a) + gamma h(s') - h(s),
// on PPO (AirlReward, core/airl.h).
#include "gail_vr/core/algorithm.h"

namespace gail_vr {

AlgorithmRecipe airlRecipe() {
  AlgorithmRecipe r;
  r.name = "airl";
  r.summary = "AIRL: a shaped discriminator of transitions, reward f - log pi, PPO";
  r.adversarial = true;
  r.section = "airl";
  r.validate = [](const TrainerConfig& c) {
    if (c.discriminator.gp_coef != 0)
      throw std::invalid_argument(
          "invalid trainer config: discriminator.gp_coef must be 0 for airl (the gradient penalty is gail_gp's and "
          "wgail's)");
  };
  r.reward = [](TrainerParts& p) {
    return std::make_unique<AirlReward>(p.config, *p.demos, p.obs_norm, p.policy, p.rng);
  };
  r.updater = [](TrainerParts& p) {
    return std::make_unique<PpoUpdater>(p.config, p.env.numEnvs(), p.policy, p.value, std::move(p.bc));
  };
  return r;
}

}  // namespace gail_vr
