// bc: behaviour cloning on the demonstrations, one epoch per iteration; the rollout only measures
// the true return.
#include "gail_vr/core/algorithm.h"

namespace gail_vr {

AlgorithmRecipe bcRecipe() {
  AlgorithmRecipe r;
  r.name = "bc";
  r.summary = "behaviour cloning of the demonstrations (bc.epochs epochs)";
  r.learns_from_rewards = false;
  r.freezes_obs_norm = true;  // it learns on the demonstrations' statistics: the saved policy must see those
  r.defaults = [](TrainerConfig& c) { c.bc.epochs = 100; };
  r.validate = [](const TrainerConfig& c) {
    if (c.bc.epochs <= 0) throw std::invalid_argument("invalid trainer config: bc.epochs must be > 0 for algorithm bc");
  };
  r.reward = [](TrainerParts&) { return std::make_unique<EnvironmentReward>(); };  // monitored only
  r.updater = [](TrainerParts& p) { return std::make_unique<BcUpdater>(p.config, std::move(p.bc)); };
  return r;
}

}  // namespace gail_vr
