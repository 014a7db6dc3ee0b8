#pragma once
// The learning loop over an abstract VecEnv. An algorithm is a recipe of the registry
// (algorithm.h): a RewardModel (where the rollout's training rewards come from, reward_model.h),
// a PolicyUpdater (how the policy learns from them, policy_updater.h) and, where the rollout does
// not simply act with the policy, an ActionSource (action_source.h; dagger's expert mixing). The
// recipes live in src/core/algorithms/, one file each.
// The Trainer owns what every algorithm shares: the policy and critic, the observation
// normalizer, the rollout, episode bookkeeping, reward scaling and the checkpoint's frame. One
// Rng drives everything, so the same seed gives the same numbers bit for bit.
#include <cstdint>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "gail_vr/core/algorithm.h"
#include "gail_vr/core/checkpoint.h"
#include "gail_vr/core/demonstrations.h"
#include "gail_vr/core/expert.h"
#include "gail_vr/core/gaussian_policy.h"
#include "gail_vr/core/normalizer.h"
#include "gail_vr/core/policy_updater.h"
#include "gail_vr/core/reward_model.h"
#include "gail_vr/core/rollout.h"
#include "gail_vr/core/trainer_config.h"
#include "gail_vr/core/training_loop.h"
#include "gail_vr/core/vec_env.h"

namespace gail_vr {

// An iteration left the policy's or the critic's weights non-finite. Thrown before the weights
// can be used or saved: the last checkpoint written is the last finite state.
class TrainingDiverged : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

class Trainer : public TrainingLoop {
public:
  // demos is required where the recipe needs demonstrations (every algorithm but ppo), expert
  // where it needs an expert (dagger); both must outlive the trainer.
  Trainer(const TrainerConfig& config, VecEnv& env, const Demonstrations* demos, uint64_t seed,
          ExpertPolicy* expert = nullptr);

  IterationStats iterate() override;
  // bc: after bc.epochs iterations (one epoch each); otherwise after total_env_steps.
  bool done() const override { return updater_->done(iteration_, env_steps_); }

  void save(Checkpoint& ck) const override;
  void load(const Checkpoint& ck) override;  // throws CheckpointError on any mismatch
  // Continues from a trained policy and the observation statistics it was trained with
  // (train_expert --init-from); the critic and the optimizers start fresh. Throws
  // std::invalid_argument when its layers or activation differ from the configured ones.
  void warmStart(const GaussianPolicy& policy, const RunningNormalizer& obs_norm);

  GaussianPolicy& policy() override { return policy_; }
  Mlp& value() { return value_; }
  // The GAIL family's discriminator (AdversarialReward's), or null (ppo, bc, airl, dagger).
  Discriminator* discriminator() { return adversarial_ ? &adversarial_->discriminator() : nullptr; }
  RewardModel& rewardModel() { return *reward_; }
  const RunningNormalizer& obsNormalizer() const override { return obs_norm_; }
  // The statistics the discriminator's inputs are normalized with (disc_obs_normalizer).
  const RunningNormalizer& discObsNormalizer() const {
    return reward_->inputNormalizer() ? *reward_->inputNormalizer() : obs_norm_;
  }
  const TrainerConfig& config() const override { return config_; }
  int64_t envSteps() const override { return env_steps_; }
  int64_t iteration() const override { return iteration_; }
  const RolloutBuffer& buffer() const { return buffer_; }
  Rng& rng() { return rng_; }

private:
  void rollout(IterationStats& stats);

  TrainerConfig config_;
  const AlgorithmRecipe& recipe_;
  VecEnv& env_;
  const Demonstrations* demos_;
  Rng rng_;
  int64_t iteration_ = 0, env_steps_ = 0, num_iterations_ = 1;

  GaussianPolicy policy_;
  Mlp value_;
  RunningNormalizer obs_norm_;
  std::unique_ptr<RewardModel> reward_;
  AdversarialReward* adversarial_ = nullptr;  // reward_, when it is adversarial
  std::unique_ptr<PolicyUpdater> updater_;
  std::unique_ptr<ActionSource> actions_;
  RunningNormalizer return_norm_;   // running std of the discounted return, for return_std
  Eigen::VectorXd running_return_;  // (N)

  RolloutBuffer buffer_;
  Eigen::MatrixXd obs_;                   // (obs x N) current raw observations
  Eigen::VectorXd episode_return_;        // (N) true return of the running episodes
  std::vector<double> finished_returns_;  // the last return_window finished episodes
  StepResult step_;
};

// A warning when the demonstrations are too few for the algorithm's minibatches (fewer than 2
// expert pairs per discriminator minibatch, or fewer pairs than one behaviour-cloning batch): a
// one-pair bag trains against a one-step "expert". Empty when they are enough.
std::string demonstrationSizeWarning(const TrainerConfig& config, Eigen::Index pairs);

// Mean-action (deterministic) or sampled evaluation: the true returns of the first `episodes`
// episodes started (env e starts episode e at the reset, a finished env starts the next one), in
// that order, whatever order they finish in.
std::vector<double> evaluatePolicy(GaussianPolicy& policy, const RunningNormalizer& obs_norm, VecEnv& env, int episodes,
                                   bool deterministic, Rng& rng);
// The random-policy baseline the same way: uniform actions within the bounds (+-1 where unbounded).
std::vector<double> evaluateRandom(VecEnv& env, int episodes, Rng& rng);

}  // namespace gail_vr
