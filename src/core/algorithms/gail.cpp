// The GAIL family on PPO: a discriminator of expert vs. policy pairs (AdversarialReward), the
// variance regularizer on it when vr_lambda > 0.
//   gail     BCE discriminator, reward -log(1 - D) (Ho & Ermon 2016), or another reward_form of its logit
//   gail_vr  gail with the variance regularizer (Zhang, Luo & Yu 2022): vr_lambda > 0
//   gail_gp  gail with a gradient penalty on interpolates
//   wgail    a Wasserstein critic with gradient penalty, reward the critic's output
#include "gail_vr/core/algorithm.h"

namespace gail_vr {

namespace {
AlgorithmRecipe adversarialOnPpo(const std::string& name, const std::string& summary, DiscriminatorLoss loss) {
  AlgorithmRecipe r;
  r.name = name;
  r.summary = summary;
  r.adversarial = true;
  r.bce_reward = loss == DiscriminatorLoss::Bce;
  r.absorbing_states = true;
  r.reward = [loss](TrainerParts& p) {
    return std::make_unique<AdversarialReward>(p.config, *p.demos, p.obs_norm, loss, p.rng);
  };
  r.updater = [](TrainerParts& p) {
    return std::make_unique<PpoUpdater>(p.config, p.env.numEnvs(), p.policy, p.value, std::move(p.bc));
  };
  return r;
}

void requireNoGradientPenalty(const TrainerConfig& c) {
  if (c.discriminator.gp_coef != 0)
    throw std::invalid_argument("invalid trainer config: discriminator.gp_coef must be 0 for " + c.algorithm +
                                " (the gradient penalty is gail_gp's and wgail's)");
}
}  // namespace

AlgorithmRecipe gailRecipe() {
  AlgorithmRecipe r =
      adversarialOnPpo("gail", "GAIL: BCE discriminator, reward -log(1 - D), PPO", DiscriminatorLoss::Bce);
  r.validate = requireNoGradientPenalty;
  return r;
}

AlgorithmRecipe gailVrRecipe() {
  AlgorithmRecipe r = adversarialOnPpo("gail_vr", "GAIL-VR: gail whose discriminator keeps the advantages' variance",
                                       DiscriminatorLoss::Bce);
  r.defaults = [](TrainerConfig& c) { c.vr_lambda = kGailVrLambda; };
  r.validate = [](const TrainerConfig& c) {
    if (!(c.vr_lambda > 0))
      throw std::invalid_argument(
          "invalid trainer config: vr_lambda must be > 0 for gail_vr (gail_vr is gail with the variance "
          "regularizer; algorithm gail is the one without)");
    requireNoGradientPenalty(c);
  };
  return r;
}

AlgorithmRecipe gailGpRecipe() {
  AlgorithmRecipe r =
      adversarialOnPpo("gail_gp", "gail with a gradient penalty on interpolates", DiscriminatorLoss::Bce);
  r.defaults = [](TrainerConfig& c) { c.discriminator.gp_coef = 10.0; };
  return r;
}

AlgorithmRecipe wgailRecipe() {
  AlgorithmRecipe r =
      adversarialOnPpo("wgail", "WGAIL: Wasserstein critic with gradient penalty", DiscriminatorLoss::Wasserstein);
  r.defaults = [](TrainerConfig& c) { c.discriminator.gp_coef = 10.0; };
  return r;
}

}  // namespace gail_vr
