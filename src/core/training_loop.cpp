#include "gail_vr/core/training_loop.h"

#include <algorithm>
#include <cmath>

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

std::unique_ptr<TrainingLoop> makeTrainingLoop(const TrainerConfig& config, VecEnv& env, const Demonstrations* demos,
                                               uint64_t seed, ExpertPolicy* expert) {
  if (findAlgorithm(config.algorithm).offPolicy()) return std::make_unique<OffPolicyTrainer>(config, env, seed);
  return std::make_unique<Trainer>(config, env, demos, seed, expert);
}

}  // namespace gail_vr
