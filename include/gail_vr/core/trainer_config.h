#pragma once
// What a training session is told (TrainerConfig) and what each iteration reports
// (IterationStats): shared by the trainer and its parts (reward_model.h, policy_updater.h).
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "gail_vr/core/bc.h"
#include "gail_vr/core/discriminator.h"
#include "gail_vr/core/mlp.h"
#include "gail_vr/core/optimizer.h"
#include "gail_vr/core/ppo.h"
#include "gail_vr/core/sac.h"
#include "gail_vr/core/td3.h"
#include "gail_vr/core/variance_regularizer.h"

namespace gail_vr {

// How the rewards PPO learns from are scaled (scaleRewardsByReturnStd, core/rollout.h): not at
// all, by the run's running std of the discounted return, or by that std over each rollout alone.
enum class RewardNormalization { None, ReturnStd, BatchReturnStd };
RewardNormalization parseRewardNormalization(const std::string& name);  // none | return_std | batch_return_std
std::string rewardNormalizationName(RewardNormalization n);

// The observation statistics the discriminator's inputs are normalized with. shared: the running
// normalizer of policy and critic (it moves whenever the policy's states shift, under the
// discriminator's weights). expert: the demonstrations' statistics, fixed for the whole run.
// none: raw observations (the replay loop's dac only), so that the gradient penalty bounds the
// discriminator's slope in the simulator's own units, as DAC's does.
enum class DiscObsNormalizer { Shared, Expert, None };
DiscObsNormalizer parseDiscObsNormalizer(const std::string& name);  // shared | expert | none
std::string discObsNormalizerName(DiscObsNormalizer n);

constexpr double kGailVrLambda = 0.1;

// DAgger (Ross et al. 2011): iteration i's rollout takes the expert's action at each step with
// probability beta_i = beta_decay^(i-1) (iteration 1 is the expert's own), the learner's
// otherwise; the expert labels every visited state, every keep_every-th step of each env joins
// the dataset (which starts as the demonstrations), and the policy takes `updates` behaviour-
// cloning steps (bc.batch_size, bc.optimizer) on minibatches drawn from the whole dataset, its
// raw observations normalized with the policy's running statistics (which follow the rollouts).
// MGAIL (mgail.h): the forward model and the policy's backpropagation through it. Each iteration
// the model takes model_epochs passes over the rollout's transitions in model_minibatches, then
// the policy `epochs` passes over the rollout cut in chunks of `horizon` steps, in `minibatches`
// (policy_optimizer, its learning rate annealed as PPO's; ppo.max_grad_norm clips).
struct MgailConfig {
  std::vector<int> model_hidden{200, 200};
  OptimizerConfig model_optimizer{OptimizerType::Adam, 1e-3, 0.9, 0.999, 0.99, 1e-8};
  int model_epochs = 5, model_minibatches = 32;
  int horizon = 16;
  int epochs = 5, minibatches = 8;
  int chunks = 16;               // mgail_replay: chunks of `horizon` steps in each update's policy step
  bool straight_through = true;  // an action clipped at the bounds passes its gradient to the policy
  // mgail_replay, beyond the paper: twin critics (sac's sizes, critic learning rate and tau) of the
  // reward -log(1 - D) value each chain's last step (mgailPolicyLoss), as SVG(H) and value
  // expansion do.
  bool critic = false;
  // mgail_replay: floor on the policy's log-std after each step (-inf: none). Its own, not
  // ppo.min_log_std, which every task file sets to -2 for the policy-gradient learners: mgail's
  // runs so far had none, and keep it.
  double min_log_std = -std::numeric_limits<double>::infinity();
};

struct DaggerConfig {
  double beta_decay = 0.9;
  int updates = 200;
  int keep_every = 20;  // as the demonstrations' subsample: consecutive states are near copies
};

// The off-policy loop (sac, td3; off_policy_trainer.h): every env step's transition joins a
// replay buffer of the last `size`; the first learning_starts env steps act uniformly at random,
// after them every update_every-th vector step is followed by updates_per_step updates per env on
// batches of batch_size: update_every 2 is half an update an env step, half an off-policy run's
// cost (its updates are most of it).
struct ReplayConfig {
  int64_t size = 1000000;
  int64_t learning_starts = 10000;
  int batch_size = 256;
  int updates_per_step = 1;
  int update_every = 1;
  // The buffer is part of the checkpoint, so that a resumed run continues bit for bit; false
  // saves its memory's worth of disk, and a resumed run restarts with an empty buffer.
  bool save = true;
};

// dac (Kostrikov et al. 2019): the off-policy learner its discriminator's reward trains.
struct DacConfig {
  std::string learner = "sac";  // sac | td3 (as DAC published it), with the sac/ or td3/ settings
  // The actions of the policy's pairs the discriminator learns from: sampled (the replay's, as
  // DAC does) or mean (the actor's current mean action at the replay's states, so that the
  // exploration noise is no cue). The reward is always the stored pair's.
  std::string disc_actions = "sampled";
};

struct TrainerConfig {
  std::string algorithm = "gail_vr";  // a registered recipe's name (algorithm.h); its defaults: defaultConfig()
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
  double reward_clip = 10.0;  // after return_std or batch_return_std scaling

  DiscriminatorConfig discriminator;  // airl: its g and h networks (loss and gp_coef unused)
  bool airl_state_only = false;       // airl: g(s) instead of g(s, a), the reward that transfers
  // airl: the rollout's lowest reward is its zero (as wgail's, docs/ARCHITECTURE.md §4.2). AIRL's f - log pi has
  // either sign, and on a task that terminates a negative per-step reward pays the policy to end
  // its episodes (docs/RESULTS.md); false is AIRL as published (config/algorithms/airl.yaml
  // ships true).
  bool airl_reward_floor = false;
  // airl: the policy's reward. true: D's logit f - log pi, as published, which pays the policy's
  // entropy at weight 1 in f's units; false: f alone (as the imitation library trains AIRL's
  // generator), which does not reward noise (docs/RESULTS.md, study airl_entropy; not shipped).
  bool airl_entropy_bonus = true;
  // ppo: train on the reward an airl session learned (the g of its checkpoint, LearnedReward)
  // instead of the environment's, which is then only monitored (true_return).
  std::string reward_checkpoint;
  DiscObsNormalizer disc_obs_normalizer = DiscObsNormalizer::Shared;
  int disc_epochs = 1;
  int disc_minibatches = 4;
  // Every adversarial algorithm: > 0 adds the variance regularizer to its discriminator, whose
  // loss becomes L - vr_lambda * vrTerm(vr_scale, gamma, f) (docs/ARCHITECTURE.md §4.2; for wgail L is the
  // Wasserstein loss, for gail_gp it includes the penalty). gail_vr is gail with it, so needs > 0
  // (kGailVrLambda is its shipped value); 0 leaves gail, gail_gp and wgail as published.
  double vr_lambda = 0.0;  // (airl: on its reward f - log pi; mgail has no critic, so 0)
  VrScale vr_scale = VrScale::PerStep;
  bool vr_center = false;  // f the variance of Rhat - V instead of its mean square (variance_regularizer.h)

  BcConfig bc;  // bc: the algorithm itself; adversarial: warm start when bc.epochs > 0; dagger: its steps
  DaggerConfig dagger;
  MgailConfig mgail;
  // sac, td3: their networks and updates (gamma is the one above), and the replay loop's settings.
  SacConfig sac;
  Td3Config td3;
  ReplayConfig replay;
  DacConfig dac;
  // Absorbing states (absorbing.h, DAC's §4.2) for gail, gail_vr, gail_gp, wgail and dac: an
  // episode that terminates goes on in an absorbing state whose transitions the discriminator
  // judges, so the learned reward, not its sign, decides what ending an episode is worth.
  bool absorbing = false;
  int reward_histogram_bins = 20;
  int return_window = 10;  // episodes in the running mean of the true return

  // The shared rules, then the algorithm's own (its recipe's); throws std::invalid_argument naming
  // the bad field, or the unknown algorithm.
  void validate() const;
};

// An off-policy iteration's updates (means over them; zero before learning_starts).
struct OffPolicyStats {
  int64_t updates = 0;        // this iteration's
  double update_to_data = 0;  // updates per env step this iteration
  int64_t replay_size = 0;    // transitions in the buffer after it
  double q1 = 0, q2 = 0;      // the twin critics' mean Q on the batches
  double critic_loss = 0, actor_loss = 0;
  double alpha = 0, entropy = 0;  // sac: the temperature and -mean log pi of the actor's samples
};

struct IterationStats {
  int64_t iteration = 0, env_steps = 0;
  double env_steps_per_sec = 0;  // wall clock, the only non-deterministic field
  double learning_rate = 0;
  // True environment return (never used for training).
  int episodes = 0;        // episodes finished this iteration
  int diverged_envs = 0;   // env steps whose physics diverged (the env was reset, docs/ARCHITECTURE.md §6)
  double true_return = 0;  // mean over the last return_window finished episodes
  // Discriminator (adversarial algorithms).
  double d_loss = 0, disc_gp = 0;
  double vr_term = 0;  // vrTerm(vr_scale, gamma, f) of the final fake rewards (every adversarial algorithm)
  double disc_expert_accuracy = 0, disc_policy_accuracy = 0;
  // Training reward statistics (fake reward for adversarial, scaled true reward for ppo).
  double reward_mean = 0, reward_std = 0, reward_median = 0, reward_min = 0, reward_max = 0;
  std::vector<double> reward_histogram;  // counts in equal bins over [reward_min, reward_max]
  double advantage_variance = 0;         // before advantage normalization
  PpoStats ppo;
  BcStats bc;
  // dagger
  double expert_share = 0;    // beta: the probability that a step of this rollout took the expert's action
  int64_t dataset_pairs = 0;  // labelled pairs in the aggregated dataset after this iteration
  double model_loss = 0;      // mgail: the forward model's mean squared error (normalized units)
  OffPolicyStats off;         // sac, td3
};

}  // namespace gail_vr
