// evaluate_policy: runs a policy checkpoint for K episodes (mean action by default) on its task
// and prints every return and their mean and standard deviation.
//   rosrun gail_vr evaluate_policy --policy data/experts/hopper.ck --episodes 10
#include <cmath>
#include <cstdio>
#include <numeric>

#include "gail_vr/core/policy_io.h"
#include "gail_vr/core/trainer.h"
#include "gail_vr/sim/mujoco_vec_env.h"
#include "gail_vr/tools/cli.h"
#include "gail_vr/tools/policy_task.h"

using namespace gail_vr;

int main(int argc, char** argv) {
  Cli cli("evaluate_policy", "Evaluates a policy checkpoint on its MuJoCo task.");
  const std::string& path = cli.option("policy", "", "policy or trainer checkpoint (required)");
  const std::string& task_opt = cli.option("task", "", "task (default: the checkpoint's)");
  const int64_t& episodes = cli.integer("episodes", 10, "episodes");
  const int64_t& seed = cli.integer("seed", 1000, "seed of the reset noise");
  const int64_t& stochastic = cli.integer("stochastic", 0, "1: sample actions instead of the mean");
  const std::string& model_dir = cli.option("model-dir", defaultModelDir(), "directory of the task models");
  const std::string& expert_opt =
      cli.option("expert", "", "expert checkpoint for the normalized score (default: the shipped data/experts/<task>.ck)");
  const int64_t& baselines = cli.integer("baselines", 1, "1: also evaluate the expert and a random policy");
  if (!cli.parse(argc, argv)) return cli.exitCode();
  try {
    if (path.empty()) throw std::invalid_argument("--policy is required");
    PolicySnapshot snap = readPolicy(Checkpoint::read(path));
    PolicyTask task = makePolicyTask(snap, path, task_opt, model_dir, uint64_t(seed), int(std::min<int64_t>(episodes, 8)), 0);
    const SimConfig& sim = task.sim;
    MujocoVecEnv& env = *task.env;
    Rng rng{uint64_t(seed)};
    const std::vector<double> r = evaluatePolicy(snap.policy, snap.obs_norm, env, int(episodes), stochastic == 0, rng);
    const double mean = std::accumulate(r.begin(), r.end(), 0.0) / double(r.size());
    double var = 0;
    for (double v : r) var += (v - mean) * (v - mean) / double(r.size());
    for (size_t k = 0; k < r.size(); ++k) std::printf("episode %2zu  return %10.2f\n", k, r[k]);
    std::printf("%s on %s: mean return %.2f +- %.2f over %zu episodes (%s actions, seed %lld)\n", path.c_str(),
                sim.task.c_str(), mean, std::sqrt(var), r.size(), stochastic ? "sampled" : "mean",
                (long long)seed);
    if (baselines) {
      // The same episodes (reset seed) for the expert and for uniform random actions.
      const std::string expert_path =
          expert_opt.empty() ? std::string(GAIL_VR_SOURCE_DIR) + "/data/experts/" + sim.task + ".ck" : expert_opt;
      PolicySnapshot expert = readPolicy(Checkpoint::read(expert_path));
      MujocoVecEnv expert_env(sim), random_env(sim);
      Rng expert_rng{uint64_t(seed)}, random_rng{uint64_t(seed)};
      const std::vector<double> er = evaluatePolicy(expert.policy, expert.obs_norm, expert_env, int(episodes), true, expert_rng);
      const std::vector<double> rr = evaluateRandom(random_env, int(episodes), random_rng);
      const double expert_mean = std::accumulate(er.begin(), er.end(), 0.0) / double(er.size());
      const double random_mean = std::accumulate(rr.begin(), rr.end(), 0.0) / double(rr.size());
      std::printf("expert %s: %.2f, random policy: %.2f, normalized score %.3f\n", expert_path.c_str(), expert_mean,
                  random_mean, (mean - random_mean) / (expert_mean - random_mean));
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "evaluate_policy: %s\n", e.what());
    return 1;
  }
  return 0;
}
