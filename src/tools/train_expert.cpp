// train_expert: PPO on a task's true reward, in-process, writing a checkpoint of the policy.
//   rosrun gail_vr train_expert --task hopper --steps 1000000 --seed 1 --output hopper.ck
#include <cstdio>
#include <cstdlib>
#include <string>

#include "gail_vr/core/policy_io.h"
#include "gail_vr/core/trainer.h"
#include "gail_vr/sim/mujoco_vec_env.h"
#include "gail_vr/tools/cli.h"

using namespace gail_vr;

int main(int argc, char** argv) {
  Cli cli("train_expert", "Trains a PPO expert on a MuJoCo task's true reward and writes its checkpoint.");
  const std::string& task = cli.option("task", "hopper", "task name");
  const int64_t& steps = cli.integer("steps", 1000000, "total env steps");
  const int64_t& seed = cli.integer("seed", 1, "random seed");
  const int64_t& num_envs = cli.integer("num-envs", 4, "environments");
  const int64_t& threads = cli.integer("threads", 2, "simulation threads");
  const std::string& output_opt = cli.option("output", "", "checkpoint path (empty: <task>_expert.ck)");
  const std::string& model_dir = cli.option("model-dir", defaultModelDir(), "directory of the task models");
  const std::string& gamma = cli.option("gamma", "0.99", "discount factor");
  if (!cli.parse(argc, argv)) return cli.exitCode();
  const std::string output = output_opt.empty() ? task + "_expert.ck" : output_opt;
  try {
    SimConfig sim;
    sim.task = task;
    sim.model_dir = model_dir;
    sim.num_envs = int(num_envs);
    sim.num_threads = int(threads);
    sim.seed = uint64_t(seed);
    MujocoVecEnv env(sim);
    TrainerConfig cfg;
    cfg.algorithm = Algorithm::Ppo;
    cfg.total_env_steps = steps;
    cfg.num_steps = int(2048 / num_envs);
    cfg.reward_normalization = RewardNormalization::ReturnStd;
    cfg.gamma = std::stod(gamma);
    Trainer trainer(cfg, env, nullptr, uint64_t(seed));
    trainer.train([&](const IterationStats& s) {
      std::printf("iter %4lld  steps %8lld/%lld  return %9.2f  %6.0f steps/s  kl %.4f  ev %.3f\n",
                  (long long)s.iteration, (long long)s.env_steps, (long long)steps, s.true_return,
                  s.env_steps_per_sec, s.ppo.approx_kl, s.ppo.explained_variance);
      std::fflush(stdout);
    });
    // The shipped expert is the policy alone (with its observation normalizer), a few tens of kB.
    Checkpoint ck;
    writePolicy(ck, trainer.policy(), trainer.obsNormalizer());
    ck.putBytes("task", task);
    ck.putBytes("algorithm", "ppo");
    ck.putInt("env_steps", trainer.envSteps());
    ck.putInt("seed", int64_t(seed));
    ck.write(output);
    std::printf("wrote %s\n", output.c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "train_expert: %s\n", e.what());
    return 1;
  }
  return 0;
}
