#pragma once
// What a training session drives: an algorithm's loop over a VecEnv, iteration by iteration, with
// its checkpoint. Two loops implement it: the on-policy Trainer (trainer.h: rollouts of num_steps,
// then the recipe's update) and the OffPolicyTrainer (off_policy_trainer.h: a replay buffer and
// updates after every env step). makeTrainingLoop picks the one the algorithm's recipe asks for.
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "gail_vr/core/checkpoint.h"
#include "gail_vr/core/demonstrations.h"
#include "gail_vr/core/expert.h"
#include "gail_vr/core/gaussian_policy.h"
#include "gail_vr/core/normalizer.h"
#include "gail_vr/core/trainer_config.h"
#include "gail_vr/core/vec_env.h"

namespace gail_vr {

class TrainingLoop {
public:
  virtual ~TrainingLoop() = default;
  virtual IterationStats iterate() = 0;
  virtual bool done() const = 0;
  // Iterates until done(), calling on_iteration after each iteration.
  void train(const std::function<void(const IterationStats&)>& on_iteration) {
    while (!done()) {
      const IterationStats s = iterate();
      if (on_iteration) on_iteration(s);
    }
  }
  // Every checkpoint is also a policy checkpoint (policy_io.h).
  virtual void save(Checkpoint& ck) const = 0;
  virtual void load(const Checkpoint& ck) = 0;  // throws CheckpointError on any mismatch
  // What a resumed run does not continue (for the log), or empty: it continues bit for bit.
  virtual std::string resumeCaveat() const { return ""; }

  // The policy as evaluated and saved, and the statistics its observations are normalized with.
  virtual GaussianPolicy& policy() = 0;
  virtual const RunningNormalizer& obsNormalizer() const = 0;
  virtual const TrainerConfig& config() const = 0;
  virtual int64_t envSteps() const = 0;
  virtual int64_t iteration() const = 0;
};

// The frame of every loop's checkpoint: the algorithm, the environment's dimensions, the counters
// and the Rng's state. readLoopFrame throws CheckpointError for another algorithm's or
// environment's checkpoint, or an Rng state that does not parse, and changes nothing.
struct LoopFrame {
  int64_t iteration = 0, env_steps = 0;
  std::string rng;  // Rng::state()
};
void putLoopFrame(Checkpoint& ck, const std::string& algorithm, const VecEnv& env, const LoopFrame& frame);
LoopFrame readLoopFrame(const Checkpoint& ck, const std::string& algorithm, const VecEnv& env);

// Keeps the last `window` finished episodes' true returns and gives their mean (NaN before any).
double windowMean(std::vector<double>& finished_returns, int window);

// The training rewards' statistics of an iteration: reward_mean, _std, _median, _min, _max and
// the histogram of `bins` equal bins.
void fillRewardStats(const Eigen::VectorXd& rewards, int bins, IterationStats& stats);

// The algorithm's loop (config.algorithm's recipe); the arguments as Trainer's.
std::unique_ptr<TrainingLoop> makeTrainingLoop(const TrainerConfig& config, VecEnv& env, const Demonstrations* demos,
                                               uint64_t seed, ExpertPolicy* expert = nullptr);

}  // namespace gail_vr
