#include "gail_vr/core/training_loop.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "gail_vr/core/off_policy_trainer.h"
#include "gail_vr/core/rollout.h"
#include "gail_vr/core/trainer.h"

namespace gail_vr {

void fillRewardStats(const Eigen::VectorXd& r, int bins, IterationStats& stats) {
  std::vector<double> sorted(r.data(), r.data() + r.size());
  std::sort(sorted.begin(), sorted.end());
  const size_t n = sorted.size();
  stats.reward_mean = r.mean();
  stats.reward_std = std::sqrt(variance(r));
  stats.reward_median = n % 2 ? sorted[n / 2] : 0.5 * (sorted[n / 2 - 1] + sorted[n / 2]);
  stats.reward_min = sorted.front();
  stats.reward_max = sorted.back();
  stats.reward_histogram.assign(size_t(bins), 0.0);
  const double width = (stats.reward_max - stats.reward_min) / bins;
  for (double v : sorted) {
    const int bin = width > 0 ? std::min(bins - 1, int((v - stats.reward_min) / width)) : 0;
    stats.reward_histogram[size_t(bin)] += 1.0;
  }
}

void putLoopFrame(Checkpoint& ck, const std::string& algorithm, const VecEnv& env, const LoopFrame& frame) {
  ck.putBytes("algorithm", algorithm);
  ck.putInt("obs_dim", env.obsDim());
  ck.putInt("act_dim", env.actDim());
  ck.putInt("num_envs", env.numEnvs());
  ck.putInt("iteration", frame.iteration);
  ck.putInt("env_steps", frame.env_steps);
  ck.putBytes("rng", frame.rng);
}

LoopFrame readLoopFrame(const Checkpoint& ck, const std::string& algorithm, const VecEnv& env) {
  if (ck.getBytes("algorithm") != algorithm)
    throw CheckpointError("checkpoint was written by algorithm '" + ck.getBytes("algorithm") + "', this run is '" +
                          algorithm + "'");
  if (ck.getInt("obs_dim") != env.obsDim() || ck.getInt("act_dim") != env.actDim() ||
      ck.getInt("num_envs") != env.numEnvs())
    throw CheckpointError("checkpoint dimensions (obs, act, envs) differ from this environment's");
  LoopFrame frame;
  frame.iteration = ck.getCount("iteration");
  frame.env_steps = ck.getCount("env_steps");
  frame.rng = ck.getBytes("rng");
  try {
    Rng(0).setState(frame.rng);
  } catch (const std::invalid_argument& e) {
    throw CheckpointError(ck.label("rng") + ": " + e.what());
  }
  return frame;
}

double windowMean(std::vector<double>& finished_returns, int window) {
  if (finished_returns.size() > size_t(window))
    finished_returns.erase(finished_returns.begin(), finished_returns.end() - window);
  if (finished_returns.empty()) return std::nan("");
  return std::accumulate(finished_returns.begin(), finished_returns.end(), 0.0) / double(finished_returns.size());
}

std::unique_ptr<TrainingLoop> makeTrainingLoop(const TrainerConfig& config, VecEnv& env, const Demonstrations* demos,
                                               uint64_t seed, ExpertPolicy* expert) {
  if (findAlgorithm(config.algorithm).offPolicy()) return std::make_unique<OffPolicyTrainer>(config, env, demos, seed);
  return std::make_unique<Trainer>(config, env, demos, seed, expert);
}

}  // namespace gail_vr
