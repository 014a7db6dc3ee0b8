// record_demonstrations: runs a policy checkpoint on its task for K whole episodes in one
// in-process MuJoCo env and records every step (observation before the step, the action sent
// after clipping to the bounds, true reward, end flags, simulated time) to a demonstration bag
// (gail_vr/demo/bag_format.h), then the info message. Prints each episode's return and the mean.
//   rosrun gail_vr record_demonstrations --policy data/experts/hopper.ck --episodes 25 --output hopper.bag
#include <cstdio>
#include <stdexcept>

#include "gail_vr/core/policy_io.h"
#include "gail_vr/demo/bag_writer.h"
#include "gail_vr/sim/mujoco_vec_env.h"
#include "gail_vr/tools/cli.h"
#include "gail_vr/tools/policy_task.h"

using namespace gail_vr;

int main(int argc, char** argv) {
  Cli cli("record_demonstrations", "Records a policy checkpoint's episodes to a demonstration bag.");
  const std::string& path = cli.option("policy", "", "policy or trainer checkpoint (required)");
  const int64_t& episodes = cli.integer("episodes", 10, "whole episodes to record");
  const std::string& output = cli.option("output", "", "bag file to write (required)");
  const std::string& task_opt = cli.option("task", "", "task (default: the checkpoint's)");
  const int64_t& stochastic = cli.integer("stochastic", 0, "1: sample actions instead of the mean");
  const int64_t& seed = cli.integer("seed", 1000, "seed of the reset noise and of the action sampling");
  const std::string& format = cli.option("format", "native", "native | joint_state");
  const std::string& compression = cli.option("compression", "lz4", "lz4 | bz2 | none");
  const int64_t& max_steps = cli.integer("max-episode-steps", 0, "episode time limit (0: the task's)");
  const std::string& model_dir = cli.option("model-dir", defaultModelDir(), "directory of the task models");
  if (!cli.parse(argc, argv)) return cli.exitCode();
  try {
    if (path.empty()) throw std::invalid_argument("--policy is required");
    if (output.empty()) throw std::invalid_argument("--output is required");
    if (episodes < 1) throw std::invalid_argument("--episodes must be >= 1, got " + std::to_string(episodes));
    if (stochastic != 0 && stochastic != 1)
      throw std::invalid_argument("--stochastic must be 0 or 1, got " + std::to_string(stochastic));
    DemonstrationWriterOptions wopt;
    wopt.format = parseBagFormat(format);
    wopt.compression = parseBagCompression(compression);

    PolicySnapshot snap = readPolicy(Checkpoint::read(path));
    PolicyTask task = makePolicyTask(snap, path, task_opt, model_dir, uint64_t(seed), 1, int(max_steps));
    const SimConfig& sim = task.sim;
    MujocoVecEnv& env = *task.env;

    DemonstrationWriter writer(output, env.obsDim(), env.actDim(), wopt);
    writer.setSource(sim.task, path, stochastic == 0, uint64_t(seed));
    const Eigen::VectorXd low = env.actionLow(), high = env.actionHigh();
    Rng rng{uint64_t(seed)};
    Eigen::MatrixXd obs, actions;
    Eigen::VectorXd log_probs;
    StepResult step;
    env.reset(obs);
    while (writer.numEpisodes() < episodes) {
      const double sim_time = env.env(0).data()->time;  // of the observation about to be acted on
      if (stochastic == 0) {
        actions = snap.act(obs, low, high);
      } else {
        snap.policy.sample(snap.obs_norm.normalize(obs), rng, actions, log_probs);
        actions = actions.cwiseMax(low.replicate(1, actions.cols())).cwiseMin(high.replicate(1, actions.cols()));
      }
      env.step(actions, step);
      if (!step.diverged.empty())
        throw std::runtime_error("the simulation diverged in episode " + std::to_string(writer.numEpisodes()) +
                                 " (MuJoCo reset the env); not recording it. The completed episodes are in " + output +
                                 ".partial");
      writer.write(obs.col(0), actions.col(0), step.reward[0], step.terminated[0], step.truncated[0], sim_time);
      if (step.terminated[0] || step.truncated[0]) {
        const int k = writer.numEpisodes() - 1;
        std::printf("episode %3d  return %10.2f  length %4u  %s\n", k, writer.episodeReturns()[size_t(k)],
                    writer.episodeLengths()[size_t(k)], step.terminated[0] ? "terminated" : "truncated");
      }
      obs = step.obs;
    }
    writer.close();
    double mean = 0;
    for (double r : writer.episodeReturns()) mean += r / double(writer.numEpisodes());
    std::printf("%s on %s: mean return %.2f over %d episodes (%s actions, seed %lld); wrote %s (%lld steps, %s, %s)\n",
                path.c_str(), sim.task.c_str(), mean, writer.numEpisodes(), stochastic ? "sampled" : "mean",
                (long long)seed, output.c_str(), (long long)writer.numSteps(), format.c_str(), compression.c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "record_demonstrations: %s\n", e.what());
    return 1;
  }
  return 0;
}
