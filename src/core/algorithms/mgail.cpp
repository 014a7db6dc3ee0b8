// mgail: MGAIL (Baram et al. 2017), gail's discriminator and a policy trained by backpropagating
// its score through a learned forward model (core/mgail.h) instead of PPO.
#include "gail_vr/core/mgail.h"
#include "gail_vr/core/algorithm.h"

namespace gail_vr {

AlgorithmRecipe mgailRecipe() {
  AlgorithmRecipe r;
  r.name = "mgail";
  r.summary = "MGAIL: gail's discriminator, the policy through a learned forward model";
  r.adversarial = true;
  r.learns_from_rewards = false;
  r.section = "mgail";
  r.validate = [](const TrainerConfig& c) {
    auto require = [](bool ok, const std::string& what) {
      if (!ok) throw std::invalid_argument("invalid trainer config: " + what);
    };
    require(c.disc_obs_normalizer == DiscObsNormalizer::Shared,
            "disc_obs_normalizer must be shared for mgail (policy, model and discriminator see the same inputs)");
    require(c.bc.epochs == 0, "bc.epochs must be 0 for mgail");
    require(c.vr_lambda == 0,
            "vr_lambda must be 0 for mgail (the regularizer keeps a critic's advantages alive; mgail has no critic)");
    require(c.discriminator.gp_coef == 0,
            "discriminator.gp_coef must be 0 for mgail (the gradient penalty is gail_gp's and wgail's)");
  };
  r.reward = [](TrainerParts& p) {
    return std::make_unique<AdversarialReward>(p.config, *p.demos, p.obs_norm, DiscriminatorLoss::Bce, p.rng);
  };
  r.updater = [](TrainerParts& p) {
    auto& adversarial = dynamic_cast<AdversarialReward&>(*p.reward);
    return std::make_unique<MgailUpdater>(p.config, p.policy, adversarial.discriminator(), p.obs_norm,
                                          p.env.actionLow(), p.env.actionHigh(), p.rng);
  };
  return r;
}

}  // namespace gail_vr
