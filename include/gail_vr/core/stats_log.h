#pragma once
// Per-iteration statistics as text: the CSV a run leaves behind (one row per iteration) and the
// console progress line.
#include <ostream>
#include <string>
#include <vector>

#include "gail_vr/core/trainer.h"

// Every scalar of IterationStats `s` in CSV column order, as X(name, value): the one list from
// which the CSV header and rows (here) and the trainer's gail_vr/TrainingStats message (whose
// fields carry the same names; test_trainer checks the .msg against this list) are made.
#define GAIL_VR_ITERATION_SCALARS(X)              \
  X(iteration, s.iteration)                       \
  X(env_steps, s.env_steps)                       \
  X(env_steps_per_sec, s.env_steps_per_sec)       \
  X(learning_rate, s.learning_rate)               \
  X(episodes, s.episodes)                         \
  X(diverged_envs, s.diverged_envs)               \
  X(true_return, s.true_return)                   \
  X(d_loss, s.d_loss)                             \
  X(disc_gp, s.disc_gp)                           \
  X(vr_term, s.vr_term)                           \
  X(disc_expert_accuracy, s.disc_expert_accuracy) \
  X(disc_policy_accuracy, s.disc_policy_accuracy) \
  X(reward_mean, s.reward_mean)                   \
  X(reward_std, s.reward_std)                     \
  X(reward_median, s.reward_median)               \
  X(reward_min, s.reward_min)                     \
  X(reward_max, s.reward_max)                     \
  X(advantage_variance, s.advantage_variance)     \
  X(value_loss, s.ppo.value_loss)                 \
  X(policy_loss, s.ppo.policy_loss)               \
  X(policy_grad_norm, s.ppo.policy_grad_norm)     \
  X(entropy, s.ppo.entropy)                       \
  X(approx_kl, s.ppo.approx_kl)                   \
  X(clip_fraction, s.ppo.clip_fraction)           \
  X(explained_variance, s.ppo.explained_variance) \
  X(bc_train_nll, s.bc.train_nll)                 \
  X(bc_validation_nll, s.bc.validation_nll)       \
  X(expert_share, s.expert_share)                 \
  X(dataset_pairs, s.dataset_pairs)               \
  X(model_loss, s.model_loss)                     \
  X(updates, s.off.updates)                       \
  X(update_to_data, s.off.update_to_data)         \
  X(replay_size, s.off.replay_size)               \
  X(q1, s.off.q1)                                 \
  X(q2, s.off.q2)                                 \
  X(critic_loss, s.off.critic_loss)               \
  X(actor_loss, s.off.actor_loss)                 \
  X(alpha, s.off.alpha)                           \
  X(sac_entropy, s.off.entropy)

namespace gail_vr {

// The names of GAIL_VR_ITERATION_SCALARS, in order.
std::vector<std::string> iterationScalarNames();

// The CSV header line (no newline) and one row: every scalar of IterationStats; the reward
// histogram goes to its own columns (hist_0 .. hist_{bins-1}) after the scalars.
std::string csvHeader(int histogram_bins);
std::string csvRow(const IterationStats& s);

// "iter 12 | 24576/1000000 steps (2.5%) | 5123 steps/s | ETA 3m10s | return 312.4 | ...": then what
// the algorithm learns from: the discriminator's loss and the advantages' variance (adversarial),
// the critics' Q and loss (off-policy), the cloning loss (bc, dagger), the critic's loss (ppo).
std::string progressLine(const IterationStats& s, int64_t total_env_steps, double average_steps_per_sec,
                         const std::string& algorithm);

}  // namespace gail_vr
