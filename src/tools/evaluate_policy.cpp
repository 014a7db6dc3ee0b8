// evaluate_policy: runs a policy checkpoint for K episodes (mean action by default) on its task
// and prints every return and their mean and standard deviation. For a URDF robot (no reward)
// it measures how well the policy tracks recorded demonstrations instead.
//   rosrun gail_vr evaluate_policy --policy data/experts/hopper.ck --episodes 10
//   rosrun gail_vr evaluate_policy --policy run/checkpoint.ck --model robot.urdf
//       --reference robot.bag --reference-format joint_state     (one command)
#include <cmath>
#include <cstdio>
#include <numeric>

#include "gail_vr/core/policy_io.h"
#include "gail_vr/core/trainer.h"
#include "gail_vr/demo/bag_reader.h"
#include "gail_vr/sim/mujoco_vec_env.h"
#include "gail_vr/tools/cli.h"
#include "gail_vr/tools/policy_task.h"

using namespace gail_vr;

namespace {

// RMS joint-position error between the policy's episodes (one env, consecutive resets) and the
// first `episodes` reference trajectories, step by step over each reference's length; with
// policy null, zero torque (the robot left to itself) for a baseline.
double trackingError(PolicySnapshot* policy, MujocoVecEnv& env, const Demonstrations& ref, int episodes) {
  const int npos = env.model()->nq;
  const Eigen::VectorXd low = env.actionLow(), high = env.actionHigh();
  Eigen::MatrixXd obs, actions = Eigen::MatrixXd::Zero(env.actDim(), 1);
  StepResult step;
  double sum = 0;
  int64_t count = 0;
  for (int k = 0; k < episodes; ++k) {
    const Trajectory& tr = ref.trajectories[size_t(k)];
    env.reset(obs);
    for (Eigen::Index t = 0; t < tr.length; ++t) {
      sum += (obs.col(0).head(npos) - ref.obs.col(tr.start + t).head(npos)).squaredNorm();
      count += npos;
      if (policy) actions = policy->act(obs, low, high);
      env.step(actions, step);
      obs = step.obs;
    }
  }
  return std::sqrt(sum / double(count));
}

}  // namespace

int main(int argc, char** argv) {
  Cli cli("evaluate_policy", "Evaluates a policy checkpoint on its MuJoCo task.");
  const std::string& path = cli.required("policy", "policy or trainer checkpoint");
  const std::string& task_opt = cli.option("task", "", "task", "the checkpoint's");
  const int64_t& episodes = cli.integer("episodes", 10, 1, 100000, "episodes");
  const int64_t& seed = cli.integer("seed", 1000, 0, INT64_MAX, "seed of the reset noise");
  const int64_t& stochastic = cli.integer("stochastic", 0, 0, 1, "1: sample actions instead of the mean");
  const std::string& model_dir =
      cli.option("model-dir", defaultModelDir(), "directory of the task models", "the package's models/");
  const std::string& expert_opt =
      cli.option("expert", "", "expert checkpoint for the normalized score", "the shipped data/experts/<task>.ck");
  const int64_t& baselines = cli.integer("baselines", 1, 0, 1, "1: also evaluate the expert and a random policy");
  const std::string& model =
      cli.option("model", "", "urdf task: the URDF file (package:// meshes need ROS_PACKAGE_PATH)");
  const double& default_effort = cli.real("default-effort", 0, 0, 1e9, "urdf task: effort of joints without a limit");
  const std::string& reference =
      cli.option("reference", "", "urdf task: demonstration bag to measure tracking against");
  const std::string& reference_format = cli.option("reference-format", "native", "native | joint_state");
  if (!cli.parse(argc, argv)) return cli.exitCode();
  try {
    PolicySnapshot snap = readPolicy(Checkpoint::read(path));
    SimConfig config = toolSimConfig(task_opt, model, model_dir, uint64_t(seed), default_effort);
    // Tracking runs the episodes one after another in one env; returns are evaluated in parallel.
    config.num_envs = reference.empty() ? int(std::min<int64_t>(episodes, 8)) : 1;
    PolicyTask task = makePolicyTask(snap, path, config);
    const SimConfig& sim = task.sim;
    MujocoVecEnv& env = *task.env;
    if (reference.empty() && sim.task == "urdf")
      throw std::invalid_argument("the urdf task has no reward: give --reference BAG to measure joint tracking");
    if (!reference.empty()) {
      if (sim.task != "urdf") throw std::invalid_argument("--reference measures joint tracking on the urdf task");
      BagReadOptions ro;
      ro.bags = {reference};
      ro.format = parseBagFormat(reference_format);
      ro.obs_dim = env.obsDim();
      ro.act_dim = env.actDim();
      const LoadedDemonstrations ref = readDemonstrations(ro);
      const int k = int(std::min<int64_t>(episodes, int64_t(ref.set.trajectories.size())));
      MujocoVecEnv zero_env(sim);
      const double policy_error = trackingError(&snap, env, ref.set, k);
      const double zero_error = trackingError(nullptr, zero_env, ref.set, k);
      std::printf(
          "%s on %s: joint tracking error (RMS position) %.4f against %d episodes of %s; zero torque %.4f; "
          "ratio %.3f (seed %lld)\n",
          path.c_str(), env.info().model_path.c_str(), policy_error, k, reference.c_str(), zero_error,
          policy_error / zero_error, (long long)seed);
      return 0;
    }
    Rng rng{uint64_t(seed)};
    const std::vector<double> r = evaluatePolicy(snap.policy, snap.obs_norm, env, int(episodes), stochastic == 0, rng);
    const double mean = std::accumulate(r.begin(), r.end(), 0.0) / double(r.size());
    double var = 0;
    for (double v : r) var += (v - mean) * (v - mean) / double(r.size());
    for (size_t k = 0; k < r.size(); ++k) std::printf("episode %2zu  return %10.2f\n", k, r[k]);
    std::printf("%s on %s: mean return %.2f +- %.2f over %zu episodes (%s actions, seed %lld)\n", path.c_str(),
                sim.task.c_str(), mean, std::sqrt(var), r.size(), stochastic ? "sampled" : "mean", (long long)seed);
    if (baselines) {
      // The same episodes (reset seed) for the expert and for uniform random actions.
      const std::string expert_path =
          expert_opt.empty() ? packageDir() + "/data/experts/" + sim.task + ".ck" : expert_opt;
      PolicySnapshot expert = readPolicy(Checkpoint::read(expert_path));
      MujocoVecEnv expert_env(sim), random_env(sim);
      Rng expert_rng{uint64_t(seed)}, random_rng{uint64_t(seed)};
      const std::vector<double> er =
          evaluatePolicy(expert.policy, expert.obs_norm, expert_env, int(episodes), true, expert_rng);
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
