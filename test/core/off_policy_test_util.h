#pragma once
// The off-policy algorithms' tests: what the replay loop refuses a config with, the checkpoint of
// a run on the point mass (for the resume tests), and a trained policy's return there.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "gail_vr/core/algorithm.h"
#include "gail_vr/core/off_policy_trainer.h"
#include "gail_vr/core/trainer.h"
#include "point_mass_env.h"

namespace gail_vr::testing {

// A short replay-loop run of `algo` for the point mass: iterations of 250 vector steps, updates
// from 1000 env steps on, batches of 64, 64x64 SAC and TD3 networks.
inline TrainerConfig smallReplayConfig(const std::string& algo, int64_t steps) {
  TrainerConfig c = defaultConfig(algo);
  c.total_env_steps = steps;
  c.num_steps = 250;
  c.replay.learning_starts = 1000;
  c.replay.batch_size = 64;
  c.sac.hidden = c.td3.hidden = {64, 64};
  return c;
}

// The message of the std::invalid_argument OffPolicyTrainer's constructor throws on one point
// mass, or "no error".
inline std::string offPolicyRefusal(const TrainerConfig& c, const Demonstrations* demos) {
  PointMassEnv env(1, 1);
  try {
    OffPolicyTrainer t(c, env, demos, 1);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no error";
}

// A test failure unless the refusal names `words`.
inline void expectRefusal(const TrainerConfig& c, const Demonstrations* demos, const std::string& words) {
  const std::string what = offPolicyRefusal(c, demos);
  EXPECT_NE(what.find(words), std::string::npos) << what;
}

// The final checkpoint of `steps` env steps of c on a fresh 2-env point mass and trainer, from
// `from` when given (which then sets the env's state and the seed).
inline Checkpoint trainedCheckpoint(TrainerConfig c, const Demonstrations& demos, int64_t steps, uint64_t env_seed,
                                    uint64_t seed, const Checkpoint* from) {
  c.total_env_steps = steps;
  PointMassEnv env(2, env_seed);
  OffPolicyTrainer t(c, env, &demos, seed);
  if (from) t.load(*from);
  t.train(nullptr);
  Checkpoint ck;
  t.save(ck);
  return ck;
}

// The mean return of the loop's policy (mean actions) over 16 episodes of 8 point masses of `seed`.
inline double pointMassReturn(TrainingLoop& t, uint64_t seed) {
  PointMassEnv env(8, seed);
  Rng rng(seed);
  const std::vector<double> r = evaluatePolicy(t.policy(), t.obsNormalizer(), env, 16, true, rng);
  double sum = 0;
  for (double v : r) sum += v;
  return sum / double(r.size());
}

// Trains c on 2 point masses (env seed 1, seed 1) from demos; `last` gets the last iteration's
// statistics, and the result is pointMassReturn's of the trained policy.
inline double trainedPointMassReturn(const TrainerConfig& c, const Demonstrations& demos, IterationStats& last) {
  PointMassEnv env(2, 1);
  OffPolicyTrainer t(c, env, &demos, 1);
  t.train([&](const IterationStats& s) { last = s; });
  return pointMassReturn(t, 97);
}

}  // namespace gail_vr::testing
