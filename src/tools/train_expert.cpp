// train_expert: PPO, SAC or TD3 on a task's true reward, in-process, writing a checkpoint of the policy.
//   rosrun gail_vr train_expert --task hopper --steps 1000000 --seed 1 --output hopper.ck
//   rosrun gail_vr train_expert --task hopper --init-from hopper.ck --lr 1e-4 --output tuned.ck
//   rosrun gail_vr train_expert --task hopper --algo td3 --num-envs 1 --output hopper_td3.ck
// The defaults are the shipped experts' common settings; scripts/make_experts.sh gives the
// per-task ones.
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <sstream>
#include <string>

#include "gail_vr/core/policy_io.h"
#include "gail_vr/core/trainer.h"
#include "gail_vr/sim/mujoco_vec_env.h"
#include "gail_vr/tools/cli.h"

using namespace gail_vr;

namespace {
std::vector<int> parseSizes(const std::string& text) {
  std::vector<int> sizes;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    char* end = nullptr;
    const long v = std::strtol(item.c_str(), &end, 10);
    if (item.empty() || *end || v < 1 || v > 4096)
      throw std::invalid_argument("--hidden needs comma-separated layer sizes in [1, 4096], got '" + text + "'");
    sizes.push_back(int(v));
  }
  if (sizes.empty()) throw std::invalid_argument("--hidden needs at least one layer size");
  return sizes;
}
}  // namespace

int main(int argc, char** argv) {
  Cli cli("train_expert", "Trains a PPO, SAC or TD3 expert on a MuJoCo task's true reward and writes its checkpoint.");
  const std::string& task = cli.required("task", "task name");
  const std::string& algo = cli.option("algo", "ppo", "ppo, sac or td3");
  const int64_t& steps = cli.integer("steps", 1000000, 1, int64_t(1) << 40, "total env steps");
  const int64_t& seed = cli.integer("seed", 1, 0, INT64_MAX, "random seed");
  const int64_t& num_envs = cli.integer("num-envs", 4, 1, 4096, "environments");
  const int64_t& threads = cli.integer("threads", 2, 1, 256, "simulation threads");
  const std::string& output_opt = cli.option("output", "", "checkpoint path (empty: <task>_expert.ck)");
  const std::string& model_dir =
      cli.option("model-dir", defaultModelDir(), "directory of the task models", "the package's models/");
  const double& gamma = cli.real("gamma", 0.99, 1e-6, 1, "discount factor");
  const double& gae_lambda = cli.real("gae-lambda", 0.95, 0, 1, "ppo: GAE lambda");
  const int64_t& batch = cli.integer("batch", 2048, 1, 1 << 26, "ppo: samples per iteration (all envs)");
  const int64_t& epochs = cli.integer("epochs", 10, 1, 1000, "ppo: epochs per iteration");
  const int64_t& minibatches = cli.integer("minibatches", 32, 1, 1 << 20, "ppo: minibatches per epoch");
  const double& lr =
      cli.real("lr", 3e-4, 1e-12, 10, "ppo: Adam learning rate of policy and critic (annealed linearly to 0)");
  const double& clip = cli.real("clip", 0.2, 1e-6, 10, "ppo: clip range");
  const double& entropy = cli.real("entropy-coef", 0.0, -1, 1, "ppo: entropy bonus coefficient");
  const double& init_log_std =
      cli.real("init-log-std", 0.0, -10, 5, "ppo: initial log standard deviation of the policy");
  const double& min_log_std =
      cli.real("min-log-std", -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(), 5,
               "ppo: floor on the policy's log standard deviation (-inf: none)");
  const double& reset_noise_scale =
      cli.real("reset-noise-scale", 1.0, 0, 100, "multiplies the task's reset noise in training (1: the task's own)");
  const std::string& hidden = cli.option("hidden", "",
                                         "hidden layer sizes of policy and critic (empty: ppo 64,64, "
                                         "sac and td3 256,256)");
  const std::string& activation = cli.option("activation", "", "tanh or relu (empty: ppo tanh, sac and td3 relu)");
  const int64_t& learning_starts = cli.integer("learning-starts", 10000, 0, int64_t(1) << 40,
                                               "sac, td3: env steps of random actions before the first update");
  const int64_t& updates_per_step = cli.integer("updates-per-step", 1, 1, 1000, "sac, td3: updates per env step");
  const int64_t& save_every =
      cli.integer("save-every", 0, 0, int64_t(1) << 30,
                  "write the policy to --output every this many iterations too (0: at the end only)");
  const int64_t& replay_size = cli.integer("replay-size", 1000000, 1, int64_t(1) << 32, "sac, td3: replay buffer size");
  const std::string& init_from =
      cli.option("init-from", "",
                 "ppo: policy checkpoint to continue from (its layers must match --hidden and "
                 "--activation; the critic starts fresh)");
  if (!cli.parse(argc, argv)) return cli.exitCode();
  const std::string output = output_opt.empty() ? task + "_expert.ck" : output_opt;
  try {
    SimConfig sim;
    sim.task = task;
    sim.model_dir = model_dir;
    sim.num_envs = int(num_envs);
    sim.num_threads = int(threads);
    sim.seed = uint64_t(seed);
    sim.reset_noise_scale = reset_noise_scale;
    MujocoVecEnv env(sim);
    if (algo != "ppo" && algo != "sac" && algo != "td3")
      throw std::invalid_argument("--algo must be ppo, sac or td3, got '" + algo + "'");
    TrainerConfig cfg = defaultConfig(algo);
    cfg.total_env_steps = steps;
    cfg.gamma = gamma;
    if (algo == "ppo") {
      if (batch % num_envs != 0) throw std::invalid_argument("--batch must be a multiple of --num-envs");
      cfg.num_steps = int(batch / num_envs);
      cfg.gae_lambda = gae_lambda;
      cfg.ppo.epochs = int(epochs);
      cfg.ppo.minibatches = int(minibatches);
      cfg.ppo.clip = clip;
      cfg.ppo.entropy_coef = entropy;
      cfg.policy_optimizer.learning_rate = cfg.value_optimizer.learning_rate = lr;
      cfg.init_log_std = init_log_std;
      cfg.ppo.min_log_std = min_log_std;
      if (!hidden.empty()) cfg.policy_hidden = cfg.value_hidden = parseSizes(hidden);
      if (!activation.empty()) cfg.activation = parseActivation(activation);
    } else {
      if (!init_from.empty()) throw std::invalid_argument("--init-from continues a ppo policy; --algo is " + algo);
      cfg.num_steps = std::max(1, int(1000 / num_envs));  // a progress line every ~1000 env steps
      cfg.replay.learning_starts = learning_starts;
      cfg.replay.updates_per_step = int(updates_per_step);
      cfg.replay.size = replay_size;
      std::vector<int>& h = algo == "sac" ? cfg.sac.hidden : cfg.td3.hidden;
      Activation& a = algo == "sac" ? cfg.sac.activation : cfg.td3.activation;
      if (!hidden.empty()) h = parseSizes(hidden);
      if (!activation.empty()) a = parseActivation(activation);
    }
    const std::unique_ptr<TrainingLoop> trainer = makeTrainingLoop(cfg, env, nullptr, uint64_t(seed));
    if (!init_from.empty()) {
      const PolicySnapshot start = readPolicy(Checkpoint::read(init_from));
      static_cast<Trainer&>(*trainer).warmStart(start.policy, start.obs_norm);
    }
    // The shipped expert is the policy alone (with its observation normalizer), a few tens of kB.
    auto writeExpert = [&] {
      Checkpoint ck;
      writePolicy(ck, trainer->policy(), trainer->obsNormalizer());
      ck.putBytes("task", task);
      ck.putBytes("algorithm", algo);
      ck.putInt("env_steps", trainer->envSteps());
      ck.putInt("seed", int64_t(seed));
      ck.write(output);  // a temporary file renamed: a reader never sees half of it
    };
    const bool off_policy = algo != "ppo";
    trainer->train([&](const IterationStats& s) {
      if (off_policy)
        std::printf("iter %4lld  steps %8lld/%lld  return %9.2f  %6.0f steps/s  q %.2f  critic %.4g  alpha %.4g\n",
                    (long long)s.iteration, (long long)s.env_steps, (long long)steps, s.true_return,
                    s.env_steps_per_sec, 0.5 * (s.off.q1 + s.off.q2), s.off.critic_loss, s.off.alpha);
      else
        std::printf("iter %4lld  steps %8lld/%lld  return %9.2f  %6.0f steps/s  kl %.4f  ev %.3f\n",
                    (long long)s.iteration, (long long)s.env_steps, (long long)steps, s.true_return,
                    s.env_steps_per_sec, s.ppo.approx_kl, s.ppo.explained_variance);
      if (save_every > 0 && s.iteration % save_every == 0) writeExpert();
      std::fflush(stdout);
    });
    writeExpert();
    std::printf("wrote %s\n", output.c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "train_expert: %s\n", e.what());
    return 1;
  }
  return 0;
}
