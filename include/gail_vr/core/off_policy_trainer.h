#pragma once
// The off-policy loop (sac, td3, dac): step the N envs, store every transition in a replay buffer with
// its terminated and truncated flags apart (a truncated one bootstraps from its true final
// observation), act uniformly at random for the first replay.learning_starts env steps and with
// the learner's exploration after them, and after every vector step take
// replay.updates_per_step x N updates on uniform batches. An iteration is num_steps vector steps.
// Observations go to the buffer, the learner and the saved policy through one frozen normalizer
// (the identity, clipped at obs_clip): stored entries never go stale. One Rng drives the random
// actions, the exploration, the batches and the learner, so the same seed gives the same numbers
// bit for bit, and a resumed run (the buffer is in the checkpoint) continues them.
// With config.absorbing (dac), the buffer and the learner see the observations with the absorbing
// indicator (absorbing.h): a terminated episode's last transition leads, not terminated, into the
// absorbing state, which is stored looping into itself under a zero action with reward 0.
#include <memory>
#include <vector>

#include "gail_vr/core/absorbing.h"
#include "gail_vr/core/algorithm.h"
#include "gail_vr/core/off_policy_learner.h"
#include "gail_vr/core/replay_buffer.h"
#include "gail_vr/core/training_loop.h"

namespace gail_vr {

class OffPolicyTrainer : public TrainingLoop {
public:
  // Throws std::invalid_argument for a config the loop cannot run (the recipe's rules, a replay
  // buffer larger than memory, action bounds that are not finite, demonstrations missing when the
  // recipe needs them). demos must outlive this.
  OffPolicyTrainer(const TrainerConfig& config, VecEnv& env, const Demonstrations* demos, uint64_t seed);

  IterationStats iterate() override;
  bool done() const override { return env_steps_ >= config_.total_env_steps; }
  void save(Checkpoint& ck) const override;
  void load(const Checkpoint& ck) override;
  std::string resumeCaveat() const override;

  GaussianPolicy& policy() override { return policy_; }
  const RunningNormalizer& obsNormalizer() const override { return obs_norm_; }
  const TrainerConfig& config() const override { return config_; }
  int64_t envSteps() const override { return env_steps_; }
  int64_t iteration() const override { return iteration_; }
  OffPolicyLearner& learner() { return *learner_; }
  const ReplayBuffer& replay() const { return replay_; }

private:
  void chooseActions(Eigen::MatrixXd& actions);
  // The learner's view of observations: with the indicator row when absorbing.
  int learnerObsDim() const { return env_.obsDim() + (config_.absorbing ? 1 : 0); }
  Eigen::MatrixXd learnerObs(const Eigen::MatrixXd& obs) const { return config_.absorbing ? withIndicator(obs) : obs; }

  TrainerConfig config_;
  const AlgorithmRecipe& recipe_;
  VecEnv& env_;
  Rng rng_;
  int64_t iteration_ = 0, env_steps_ = 0;
  bool replay_restarted_ = false;  // the checkpoint loaded held no replay buffer
  std::unique_ptr<OffPolicyLearner> learner_;
  ReplayBuffer replay_;
  RunningNormalizer obs_norm_;
  GaussianPolicy policy_;  // the learner's actor as exported after the last iteration

  Eigen::MatrixXd obs_;             // (obs x N) current normalized observations
  Eigen::VectorXd episode_return_;  // (N) true return of the running episodes
  std::vector<double> finished_returns_;
  StepResult step_;
  ReplayBatch batch_;  // the last update's (empty before the first)
  Eigen::MatrixXf obs_f_, actions_f_;
};

}  // namespace gail_vr
