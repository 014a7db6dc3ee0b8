#pragma once
// Where the rollout's training rewards come from: half of an algorithm (the other half is its
// PolicyUpdater, policy_updater.h; the Trainer composes the two). An algorithm with another
// reward (AIRL's shaped discriminator, say) is one more RewardModel.
//   EnvironmentReward    the environment's own reward (ppo; bc, where it is only monitored)
//   AdversarialReward    a discriminator of expert vs. policy pairs, updated on every rollout,
//                        with the variance regularizer when vr_lambda > 0 (gail_vr)
//   AirlReward           AIRL's discriminator of expert vs. policy transitions (airl.h), the
//                        same way
//   LearnedReward        a reward AIRL learned (its g, from an airl checkpoint), fixed: ppo with
//                        reward_checkpoint, e.g. on changed dynamics (the reward transfer)
#include <Eigen/Dense>
#include <memory>
#include <string>

#include "gail_vr/core/absorbing.h"
#include "gail_vr/core/airl.h"
#include "gail_vr/core/checkpoint.h"
#include "gail_vr/core/demonstrations.h"
#include "gail_vr/core/discriminator.h"
#include "gail_vr/core/gaussian_policy.h"
#include "gail_vr/core/normalizer.h"
#include "gail_vr/core/rollout.h"
#include "gail_vr/core/trainer_config.h"

namespace gail_vr {

// The demonstrations' observation statistics, frozen (disc_obs_normalizer expert), clipping at clip.
RunningNormalizer frozenStatistics(const Demonstrations& demos, double clip);

class RewardModel {
public:
  virtual ~RewardModel() = default;
  // Sets rollout.rewards for the rollout just collected (a learning model learns from it first)
  // and fills its part of stats.
  virtual void label(RolloutBuffer& rollout, Rng& rng, IterationStats& stats) = 0;
  // Its learned state in a checkpoint; load throws CheckpointError on any mismatch.
  virtual void save(Checkpoint&) const {}
  virtual void load(const Checkpoint&) {}
  // The statistics a learned model's observations are normalized with, or null.
  virtual const RunningNormalizer* inputNormalizer() const { return nullptr; }
};

class EnvironmentReward : public RewardModel {
public:
  void label(RolloutBuffer& rollout, Rng&, IterationStats&) override { rollout.rewards = rollout.true_rewards; }
};

class AdversarialReward : public RewardModel {
public:
  // The discriminator's inputs are [normalized obs; action]; with disc_obs_normalizer shared they
  // are normalized with policy_norm (the running statistics of policy and critic, which must
  // outlive this), with expert by the demonstrations' own, fixed. demos must outlive this too.
  // loss: BCE (gail and its kin) or Wasserstein (wgail). With config.absorbing (absorbing.h) the
  // inputs carry the indicator, the discriminator also judges the absorbing state of every
  // terminated episode, and a terminated step's reward gains the absorbing state's discounted
  // value gamma r_abs / (1 - gamma): the episode goes on there forever, under the current
  // discriminator, at r_abs per step.
  AdversarialReward(const TrainerConfig& config, const Demonstrations& demos, const RunningNormalizer& policy_norm,
                    DiscriminatorLoss loss, Rng& rng);
  void label(RolloutBuffer& rollout, Rng& rng, IterationStats& stats) override;
  void save(Checkpoint& ck) const override;  // "disc", "disc_opt"
  void load(const Checkpoint& ck) override;

  Discriminator& discriminator() { return disc_; }
  const RunningNormalizer* inputNormalizer() const override {
    return config_.disc_obs_normalizer == DiscObsNormalizer::Expert ? &expert_norm_ : &policy_norm_;
  }

private:
  // With absorbing: the inputs of the rollout's pairs and of one absorbing state per terminated
  // episode, at least one (policy_x_), and of the expert's pairs with theirs (expert_x_), under
  // norm. Returns the number of terminated episodes.
  Eigen::Index absorbingInputsOf(const RolloutBuffer& rollout, const RunningNormalizer& norm);

  TrainerConfig config_;
  const Demonstrations& demos_;
  const RunningNormalizer& policy_norm_;
  RunningNormalizer expert_norm_;  // disc_obs_normalizer expert: the demonstrations' statistics, frozen
  ExpertPairs expert_pairs_;       // with absorbing: the expert's absorbing pairs and the weights
  Discriminator disc_;
  Eigen::MatrixXd expert_x_, policy_x_;
};

class AirlReward : public RewardModel {
public:
  // As AdversarialReward; policy (which must outlive this) gives log pi(a|s) of the expert's
  // pairs, the rollout's own come with it. Only expert pairs with a successor (has_next) are
  // used; throws std::invalid_argument when there is none.
  AirlReward(const TrainerConfig& config, const Demonstrations& demos, const RunningNormalizer& policy_norm,
             GaussianPolicy& policy, Rng& rng);
  void label(RolloutBuffer& rollout, Rng& rng, IterationStats& stats) override;
  // "airl_g", "airl_h", "airl_g_opt", "airl_h_opt", and what LearnedReward needs besides g:
  // "airl_g.sizes", "airl_g.activation", "airl_state_only", "airl_reward_floor", "airl_norm"
  void save(Checkpoint& ck) const override;
  void load(const Checkpoint& ck) override;
  const RunningNormalizer* inputNormalizer() const override {
    return config_.disc_obs_normalizer == DiscObsNormalizer::Expert ? &expert_norm_ : &policy_norm_;
  }
  AirlDiscriminator& discriminator() { return disc_; }

private:
  TrainerConfig config_;
  const RunningNormalizer& policy_norm_;
  GaussianPolicy& policy_;
  RunningNormalizer expert_norm_;
  Eigen::MatrixXd expert_obs_, expert_actions_, expert_next_;  // raw, the pairs with a successor
  AirlDiscriminator disc_;
  Eigen::MatrixXd expert_x_, policy_x_;
};

class LearnedReward : public RewardModel {
public:
  // AIRL's g from a checkpoint an airl session wrote (with the session's reward_floor, if it had
  // one); throws CheckpointError when it holds none or its dimensions are not obs_dim / act_dim.
  LearnedReward(const Checkpoint& ck, int obs_dim, int act_dim);
  void label(RolloutBuffer& rollout, Rng& rng, IterationStats& stats) override;
  bool stateOnly() const { return state_only_; }

private:
  Mlp g_;
  RunningNormalizer norm_;  // the statistics g's inputs were normalized with, frozen
  bool state_only_ = false, floor_ = false;
  Eigen::MatrixXd x_;
};

}  // namespace gail_vr
