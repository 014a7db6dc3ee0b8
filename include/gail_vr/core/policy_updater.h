#pragma once
// How the policy learns from a labelled rollout: the other half of an algorithm (reward_model.h
// is the first; the Trainer composes the two).
//   PpoUpdater   GAE on the rollout's rewards, then PPO on policy and critic; with bc.epochs > 0
//                a behaviour-cloning warm start before the first rollout
//   BcUpdater    behaviour cloning on the demonstrations, one epoch per iteration; the rollout is
//                only monitored
//   DaggerUpdater  DAgger: behaviour cloning on the demonstrations and the expert's labels of the
//                states the rollouts visited (trainer_config.h, DaggerConfig; the rollout's
//                expert mixing is dagger's action source, src/core/algorithms/dagger.cpp)
#include <cstdint>
#include <memory>

#include "gail_vr/core/bc.h"
#include "gail_vr/core/checkpoint.h"
#include "gail_vr/core/gaussian_policy.h"
#include "gail_vr/core/mlp.h"
#include "gail_vr/core/normalizer.h"
#include "gail_vr/core/optimizer.h"
#include "gail_vr/core/ppo.h"
#include "gail_vr/core/rollout.h"
#include "gail_vr/core/trainer_config.h"

namespace gail_vr {

// An optimizer's learning rate at this fraction of the run: linearly to 0 with
// anneal_learning_rate, constant without.
double scheduledRate(const TrainerConfig& config, const OptimizerConfig& optimizer, double progress);

class PolicyUpdater {
public:
  virtual ~PolicyUpdater() = default;
  // Sets the learning rates for this fraction of the run; returns the policy's.
  virtual double schedule(double progress) = 0;
  // Before the rollout of iteration `iteration` (from 1).
  virtual void beforeRollout(int64_t iteration, GaussianPolicy& policy, Rng& rng, IterationStats& stats) = 0;
  // After the rollout, its rewards set.
  virtual void update(GaussianPolicy& policy, Mlp& value, RolloutBuffer& rollout, Rng& rng, IterationStats& stats) = 0;
  virtual bool done(int64_t iteration, int64_t env_steps) const = 0;
  virtual void save(Checkpoint& ck) const = 0;
  virtual void load(const Checkpoint& ck) = 0;  // throws CheckpointError on any mismatch
};

class PpoUpdater : public PolicyUpdater {
public:
  // warm_start: behaviour cloning run for config.bc.epochs before the first rollout, or null.
  // Throws std::invalid_argument when ppo.minibatches leaves fewer than 2 of the num_envs x
  // num_steps samples per minibatch.
  PpoUpdater(const TrainerConfig& config, int num_envs, const GaussianPolicy& policy, const Mlp& value,
             std::unique_ptr<BehaviorCloning> warm_start);
  double schedule(double progress) override;
  void beforeRollout(int64_t iteration, GaussianPolicy& policy, Rng& rng, IterationStats& stats) override;
  void update(GaussianPolicy& policy, Mlp& value, RolloutBuffer& rollout, Rng& rng, IterationStats& stats) override;
  bool done(int64_t, int64_t env_steps) const override { return env_steps >= config_.total_env_steps; }
  void save(Checkpoint& ck) const override;  // "policy_opt", "value_opt", and the warm start's "bc/"
  void load(const Checkpoint& ck) override;

private:
  TrainerConfig config_;
  Optimizer policy_opt_, value_opt_;
  Ppo ppo_;
  std::unique_ptr<BehaviorCloning> warm_start_;
};

class BcUpdater : public PolicyUpdater {
public:
  explicit BcUpdater(const TrainerConfig& config, std::unique_ptr<BehaviorCloning> bc)
      : config_(config), bc_(std::move(bc)) {}
  double schedule(double) override { return config_.bc.optimizer.learning_rate; }
  void beforeRollout(int64_t, GaussianPolicy& policy, Rng& rng, IterationStats& stats) override {
    stats.bc = bc_->epoch(policy, rng);
  }
  void update(GaussianPolicy&, Mlp&, RolloutBuffer&, Rng&, IterationStats&) override {}
  bool done(int64_t iteration, int64_t) const override { return iteration >= config_.bc.epochs; }
  void save(Checkpoint& ck) const override { bc_->save(ck, "bc"); }
  void load(const Checkpoint& ck) override { bc_->load(ck, "bc"); }

private:
  TrainerConfig config_;
  std::unique_ptr<BehaviorCloning> bc_;
};

class DaggerUpdater : public PolicyUpdater {
public:
  // The dataset starts with the demonstrations (raw observations) and is stored raw: its
  // minibatches are normalized with obs_norm (the policy's running statistics, which must outlive
  // this) when they are used, so that states far from the demonstrations' are not clipped away.
  DaggerUpdater(const TrainerConfig& config, const Eigen::MatrixXd& demo_obs, const Eigen::MatrixXd& demo_actions,
                const RunningNormalizer& obs_norm, Eigen::Index num_policy_params);
  double schedule(double) override { return config_.bc.optimizer.learning_rate; }
  void beforeRollout(int64_t, GaussianPolicy&, Rng&, IterationStats&) override {}
  // Adds every keep_every-th step of each env (from a random offset) with its expert label, then
  // takes the behaviour-cloning steps. rollout.expert_actions must hold the labels.
  void update(GaussianPolicy& policy, Mlp& value, RolloutBuffer& rollout, Rng& rng, IterationStats& stats) override;
  bool done(int64_t, int64_t env_steps) const override { return env_steps >= config_.total_env_steps; }
  void save(Checkpoint& ck) const override;  // "dagger.obs", "dagger.actions", "dagger.opt"
  void load(const Checkpoint& ck) override;

private:
  TrainerConfig config_;
  const RunningNormalizer& obs_norm_;
  Optimizer optimizer_;
  Eigen::MatrixXd obs_, actions_;  // the dataset, with spare capacity beyond pairs_
  Eigen::Index pairs_ = 0, demo_pairs_ = 0;
};

}  // namespace gail_vr
