#pragma once
// The learning loop over an abstract VecEnv: PPO on the environment reward (experts), the
// adversarial family (gail_vr, gail, gail_gp, wgail) on a demonstration set, and BC.
// One Rng drives everything, so the same seed gives the same numbers bit for bit.
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "gail_vr/core/bc.h"
#include "gail_vr/core/checkpoint.h"
#include "gail_vr/core/demonstrations.h"
#include "gail_vr/core/discriminator.h"
#include "gail_vr/core/gaussian_policy.h"
#include "gail_vr/core/normalizer.h"
#include "gail_vr/core/ppo.h"
#include "gail_vr/core/rollout.h"
#include "gail_vr/core/variance_regularizer.h"
#include "gail_vr/core/vec_env.h"

namespace gail_vr {

enum class Algorithm { Ppo, GailVr, Gail, GailGp, Wgail, Bc };
Algorithm parseAlgorithm(const std::string& name);  // ppo | gail_vr | gail | gail_gp | wgail | bc
std::string algorithmName(Algorithm a);
bool isAdversarial(Algorithm a);

enum class RewardNormalization { None, ReturnStd };
RewardNormalization parseRewardNormalization(const std::string& name);  // none | return_std

// The observation statistics the discriminator's inputs are normalized with. shared: the running
// normalizer of policy and critic (it moves whenever the policy's states shift, under the
// discriminator's weights). expert: the demonstrations' statistics, fixed for the whole run.
enum class DiscObsNormalizer { Shared, Expert };
DiscObsNormalizer parseDiscObsNormalizer(const std::string& name);  // shared | expert

struct TrainerConfig {
  Algorithm algorithm = Algorithm::GailVr;
  int64_t total_env_steps = 1000000;
  int num_steps = 2048;  // T: steps per env per iteration
  // The envs are stepped in up to this many groups (one per env at most), in turn: pipelining,
  // a simulator node steps one group while the trainer computes the next one's actions. The
  // group sizes round the last bits of the policy's matrix products, so results are bitwise
  // reproducible for a given env_groups (in-process or through nodes), not across values.
  int env_groups = 1;
  double gamma = 0.99, gae_lambda = 0.95;

  std::vector<int> policy_hidden{64, 64}, value_hidden{64, 64};
  Activation activation = Activation::Tanh;
  double init_log_std = 0.0;
  OptimizerConfig policy_optimizer, value_optimizer;
  bool anneal_learning_rate = true;
  PpoConfig ppo;

  bool normalize_obs = true;
  double obs_clip = 10.0;
  RewardNormalization reward_normalization = RewardNormalization::None;
  double reward_clip = 10.0;  // after return_std scaling

  DiscriminatorConfig discriminator;
  DiscObsNormalizer disc_obs_normalizer = DiscObsNormalizer::Shared;
  int disc_epochs = 1;
  int disc_minibatches = 4;
  double vr_lambda = 0.1;  // gail_vr only: the loss is BCE - vr_lambda * vrTerm(vr_scale, gamma, f)
  VrScale vr_scale = VrScale::PerStep;
  bool vr_center = false;  // f the variance of Rhat - V instead of its mean square (variance_regularizer.h)

  BcConfig bc;  // bc: the algorithm itself; adversarial: warm start when bc.epochs > 0
  int reward_histogram_bins = 20;
  int return_window = 10;  // episodes in the running mean of the true return

  void validate() const;  // throws std::invalid_argument naming the bad field
};

struct IterationStats {
  int64_t iteration = 0, env_steps = 0;
  double env_steps_per_sec = 0;  // wall clock, the only non-deterministic field
  double learning_rate = 0;
  // True environment return (never used for training).
  int episodes = 0;                   // episodes finished this iteration
  int diverged_envs = 0;              // env steps whose physics diverged (the env was reset, DESIGN 6)
  double true_return = 0;             // mean over the last return_window finished episodes
  // Discriminator (adversarial algorithms).
  double d_loss = 0, disc_gp = 0;
  double vr_term = 0;  // vrTerm(vr_scale, gamma, f) of the final fake rewards (every adversarial algorithm)
  double disc_expert_accuracy = 0, disc_policy_accuracy = 0;
  // Training reward statistics (fake reward for adversarial, scaled true reward for ppo).
  double reward_mean = 0, reward_std = 0, reward_median = 0, reward_min = 0, reward_max = 0;
  std::vector<double> reward_histogram;  // counts in equal bins over [reward_min, reward_max]
  double advantage_variance = 0;          // before advantage normalization
  PpoStats ppo;
  BcStats bc;
};

// An iteration left the policy's or the critic's weights non-finite. Thrown before the weights
// can be used or saved: the last checkpoint written is the last finite state.
class TrainingDiverged : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

class Trainer {
public:
  // demos is required for the adversarial algorithms and bc; it must outlive the trainer.
  Trainer(const TrainerConfig& config, VecEnv& env, const Demonstrations* demos, uint64_t seed);

  IterationStats iterate();
  // bc: after bc.epochs iterations (one epoch each); otherwise after total_env_steps.
  bool done() const {
    return config_.algorithm == Algorithm::Bc ? iteration_ >= config_.bc.epochs : env_steps_ >= config_.total_env_steps;
  }
  // Iterates until done(), calling on_iteration after each iteration.
  void train(const std::function<void(const IterationStats&)>& on_iteration);

  void save(Checkpoint& ck) const;
  void load(const Checkpoint& ck);  // throws CheckpointError on any mismatch

  GaussianPolicy& policy() { return policy_; }
  Mlp& value() { return value_; }
  Discriminator* discriminator() { return disc_ ? &*disc_ : nullptr; }
  const RunningNormalizer& obsNormalizer() const { return obs_norm_; }
  // The statistics the discriminator's inputs are normalized with (disc_obs_normalizer).
  const RunningNormalizer& discObsNormalizer() const {
    return config_.disc_obs_normalizer == DiscObsNormalizer::Expert ? disc_norm_ : obs_norm_;
  }
  const TrainerConfig& config() const { return config_; }
  int64_t envSteps() const { return env_steps_; }
  int64_t iteration() const { return iteration_; }
  const RolloutBuffer& buffer() const { return buffer_; }
  Rng& rng() { return rng_; }

private:
  void rollout(IterationStats& stats);
  void updateDiscriminator(IterationStats& stats);
  void scaleRewards();
  void fillRewardStats(IterationStats& stats) const;

  TrainerConfig config_;
  VecEnv& env_;
  const Demonstrations* demos_;
  Rng rng_;
  int64_t iteration_ = 0, env_steps_ = 0, num_iterations_ = 1;

  GaussianPolicy policy_;
  Mlp value_;
  Optimizer policy_opt_, value_opt_;
  Ppo ppo_;
  std::optional<Discriminator> disc_;
  std::unique_ptr<BehaviorCloning> bc_;
  RunningNormalizer obs_norm_;
  RunningNormalizer return_norm_;  // running std of the discounted return, for return_std
  RunningNormalizer disc_norm_;    // disc_obs_normalizer expert: the demonstrations' statistics, frozen
  Eigen::VectorXd running_return_;  // (N)

  RolloutBuffer buffer_;
  Eigen::MatrixXd obs_;          // (obs x N) current raw observations
  Eigen::MatrixXd raw_obs_;      // (obs x n) raw observations of the rollout, for the normalizer
  Eigen::VectorXd episode_return_;  // (N) true return of the running episodes
  std::vector<double> finished_returns_;  // the last return_window finished episodes
  Eigen::MatrixXd expert_x_, policy_x_;
  StepResult step_;
};

// Mean-action (deterministic) or sampled evaluation: the true returns of the first `episodes`
// episodes started (env e starts episode e at the reset, a finished env starts the next one), in
// that order, whatever order they finish in.
std::vector<double> evaluatePolicy(GaussianPolicy& policy, const RunningNormalizer& obs_norm, VecEnv& env,
                                   int episodes, bool deterministic, Rng& rng);
// The random-policy baseline the same way: uniform actions within the bounds (+-1 where unbounded).
std::vector<double> evaluateRandom(VecEnv& env, int episodes, Rng& rng);

}  // namespace gail_vr
