#pragma once
// The algorithm registry: one recipe per algorithm, in one list (src/core/algorithms/registry.cpp)
// that the trainer, the ROS parameter reader, the tools and the tests all read. A recipe says what
// the algorithm needs, its defaults and rules over TrainerConfig, and how its parts are made: the
// reward model (reward_model.h), the policy updater (policy_updater.h) and, where the rollout's
// actions are not simply the policy's, an action source (action_source.h); or, for an off-policy
// algorithm, its learner (off_policy_learner.h), which the replay loop drives instead. Adding an
// algorithm is one file under src/core/algorithms/ and one line of the registry.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "gail_vr/core/action_source.h"
#include "gail_vr/core/bc.h"
#include "gail_vr/core/demonstrations.h"
#include "gail_vr/core/expert.h"
#include "gail_vr/core/gaussian_policy.h"
#include "gail_vr/core/mlp.h"
#include "gail_vr/core/normalizer.h"
#include "gail_vr/core/off_policy_learner.h"
#include "gail_vr/core/policy_updater.h"
#include "gail_vr/core/reward_model.h"
#include "gail_vr/core/trainer_config.h"
#include "gail_vr/core/vec_env.h"

namespace gail_vr {

// What a recipe builds its parts from: the Trainer's shared state, in the order it is made.
struct TrainerParts {
  const TrainerConfig& config;
  VecEnv& env;
  const Demonstrations* demos;  // set whenever the recipe needs demonstrations
  GaussianPolicy& policy;
  Mlp& value;
  RunningNormalizer& obs_norm;
  Rng& rng;
  ExpertPolicy* expert;                 // set whenever the recipe needs an expert
  RewardModel* reward = nullptr;        // built before the updater
  std::unique_ptr<BehaviorCloning> bc;  // behaviour cloning of bc.epochs on the demonstrations, or null
};

struct AlgorithmRecipe {
  std::string name;     // as the parameter `algorithm` and the checkpoint name it
  std::string summary;  // one line, for --help listings
  bool needs_demonstrations = true;
  bool needs_expert = false;        // an expert policy labels the visited states (dagger)
  bool adversarial = false;         // a discriminator's reward, which the variance regularizer may regularize
  bool bce_reward = false;          // the reward is a BCE discriminator's logit mapped by discriminator.reward_form
  bool absorbing_states = false;    // its discriminator can judge absorbing states (absorbing.h): `absorbing` allowed
  bool learns_from_rewards = true;  // the rollout's rewards drive the update (reward_normalization scales them)
  bool freezes_obs_norm = false;    // learns from the demonstrations alone: rollouts must not move the statistics
  // The parameter section that belongs to this algorithm alone ("airl" for ~airl/...), or empty.
  std::string section;
  // Other algorithms' sections it reads too (dac: sac/ and td3/, for the learner under it).
  std::vector<std::string> borrowed_sections;
  // Its defaults over TrainerConfig's, applied before any parameter is read.
  std::function<void(TrainerConfig&)> defaults = [](TrainerConfig&) {};
  // Its own cross-field rules (TrainerConfig::validate checks the shared ones first); throws
  // std::invalid_argument naming the field.
  std::function<void(const TrainerConfig&)> validate = [](const TrainerConfig&) {};
  // Made in this order, so that every initial weight is drawn from the Trainer's Rng in a fixed order.
  std::function<std::unique_ptr<RewardModel>(TrainerParts&)> reward;
  std::function<std::unique_ptr<PolicyUpdater>(TrainerParts&)> updater;
  // How the rollout chooses its actions; null: the policy's samples.
  std::function<std::unique_ptr<ActionSource>(TrainerParts&)> actions;
  // Off-policy (sac, td3, dac): the learner the replay loop drives (off_policy_trainer.h), set
  // instead of reward and updater; it draws its initial weights from parts.rng.
  std::function<std::unique_ptr<OffPolicyLearner>(const LearnerParts&)> learner;
  bool offPolicy() const { return bool(learner); }
};

// Every registered algorithm, in the registry's order.
const std::vector<AlgorithmRecipe>& algorithms();
// Throws std::invalid_argument naming the unknown name and listing the known ones.
const AlgorithmRecipe& findAlgorithm(const std::string& name);
// "ppo, gail_vr, ... or mgail", for messages.
std::string algorithmList();

// The start of an off-policy recipe (sac, td3, dac): no demonstrations, its own parameter section
// (the name), and the replay loop's defaults: raw observations (normalize_obs false, no clip),
// iterations of 1000 vector steps.
AlgorithmRecipe offPolicyRecipe(const std::string& name, const std::string& summary);
// The replay loop's rules over TrainerConfig (replay.*, and the on-policy options it cannot
// honour); throws std::invalid_argument naming the field.
void validateReplayLoop(const TrainerConfig& c);
// The learners of sac and td3, for dac to wrap.
std::unique_ptr<OffPolicyLearner> makeSacLearner(const LearnerParts& parts);
std::unique_ptr<OffPolicyLearner> makeTd3Learner(const LearnerParts& parts);

// A TrainerConfig with the algorithm's defaults applied.
TrainerConfig defaultConfig(const std::string& algorithm);

}  // namespace gail_vr
