// record_demonstrations: runs a policy checkpoint on its task (or, for a URDF robot, a scripted
// PD controller) for K whole episodes in one in-process MuJoCo env and records every step
// (observation before the step, the action sent after clipping to the bounds, true reward, end
// flags, simulated time) to a demonstration bag (gail_vr/demo/bag_format.h), then the info
// message. Prints each episode's return and the mean.
//   rosrun gail_vr record_demonstrations --policy data/experts/hopper.ck --episodes 25 --output hopper.bag
//   rosrun gail_vr record_demonstrations --task urdf --model robot.urdf --pd-target 0.8,-0.6
//       --format joint_state --output robot.bag      (one command: a robot's /joint_states + /expert/action)
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "gail_vr/core/policy_io.h"
#include "gail_vr/demo/bag_writer.h"
#include "gail_vr/sim/mujoco_vec_env.h"
#include "gail_vr/tools/cli.h"
#include "gail_vr/tools/policy_task.h"

using namespace gail_vr;

namespace {

std::vector<double> parseNumbers(const std::string& option, const std::string& text) {
  std::vector<double> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    size_t used = 0;
    double v = 0;
    try {
      v = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != item.size() || !std::isfinite(v))
      throw std::invalid_argument("--" + option + ": '" + item + "' is not a finite number");
    out.push_back(v);
  }
  return out;
}

// u = kp (target - q) - kd qdot per actuated joint, within the control range: a posture
// controller standing in for a robot's own.
struct PdController {
  std::vector<int> qpos, dof;  // per actuator
  std::vector<double> target;
  double kp, kd;
  PdController(const mjModel* m, std::vector<double> t, double kp_, double kd_)
      : target(std::move(t)), kp(kp_), kd(kd_) {
    if (int(target.size()) != m->nu)
      throw std::invalid_argument("--pd-target has " + std::to_string(target.size()) + " values, the robot has " +
                                  std::to_string(m->nu) + " actuated joints");
    for (int a = 0; a < m->nu; ++a) {
      const int j = m->actuator_trnid[2 * a];
      qpos.push_back(m->jnt_qposadr[j]);
      dof.push_back(m->jnt_dofadr[j]);
    }
  }
  Eigen::MatrixXd act(const mjModel* m, const Eigen::MatrixXd& obs) const {
    Eigen::MatrixXd u(m->nu, 1);
    for (int a = 0; a < m->nu; ++a)
      u(a, 0) = kp * (target[size_t(a)] - obs(qpos[size_t(a)], 0)) - kd * obs(m->nq + dof[size_t(a)], 0);
    return u;
  }
};

}  // namespace

int main(int argc, char** argv) {
  Cli cli("record_demonstrations", "Records a policy checkpoint's episodes to a demonstration bag.");
  const std::string& path = cli.option("policy", "", "policy or trainer checkpoint (or --pd-target)");
  const std::string& pd_target =
      cli.option("pd-target", "", "urdf task: a PD controller's joint targets, one per actuator");
  const double& kp = cli.real("kp", 20, 0, 1e9, "--pd-target: position gain [N m / rad]");
  const double& kd = cli.real("kd", 2, 0, 1e9, "--pd-target: velocity gain [N m s / rad]");
  const std::string& model =
      cli.option("model", "", "urdf task: the URDF file (package:// meshes need ROS_PACKAGE_PATH)");
  const double& default_effort = cli.real("default-effort", 0, 0, 1e9, "urdf task: effort of joints without a limit");
  const int64_t& episodes = cli.integer("episodes", 10, 1, 1 << 20, "whole episodes to record");
  const std::string& output = cli.required("output", "bag file to write");
  const std::string& task_opt = cli.option("task", "", "task", "the checkpoint's");
  const int64_t& stochastic = cli.integer("stochastic", 0, 0, 1, "1: sample actions instead of the mean");
  const int64_t& seed = cli.integer("seed", 1000, 0, INT64_MAX, "seed of the reset noise and of the action sampling");
  const std::string& format = cli.option("format", "native", "native | joint_state");
  const std::string& compression = cli.option("compression", "lz4", "lz4 | bz2 | none");
  const int64_t& max_steps = cli.integer("max-episode-steps", 0, 0, INT32_MAX, "episode time limit (0: the task's)");
  const std::string& model_dir =
      cli.option("model-dir", defaultModelDir(), "directory of the task models", "the package's models/");
  if (!cli.parse(argc, argv)) return cli.exitCode();
  try {
    if (path.empty() == pd_target.empty()) throw std::invalid_argument("give one of --policy and --pd-target");
    if (!pd_target.empty() && task_opt != "urdf")
      throw std::invalid_argument("--pd-target drives a URDF robot: give --task urdf --model FILE");
    if (stochastic != 0 && stochastic != 1)
      throw std::invalid_argument("--stochastic must be 0 or 1, got " + std::to_string(stochastic));
    DemonstrationWriterOptions wopt;
    wopt.format = parseBagFormat(format);
    wopt.compression = parseBagCompression(compression);

    SimConfig config = toolSimConfig(task_opt, model, model_dir, uint64_t(seed), default_effort);
    config.max_episode_steps = int(max_steps);
    PolicyTask task;
    PolicySnapshot snap;
    std::unique_ptr<PdController> pd;
    if (pd_target.empty()) {
      snap = readPolicy(Checkpoint::read(path));
      task = makePolicyTask(snap, path, config);
    } else {
      task.sim = config;
      task.env = std::make_unique<MujocoVecEnv>(task.sim);
      pd = std::make_unique<PdController>(task.env->model().get(), parseNumbers("pd-target", pd_target), kp, kd);
    }
    for (const std::string& w : task.env->info().warnings)
      std::fprintf(stderr, "record_demonstrations: %s\n", w.c_str());
    const SimConfig& sim = task.sim;
    MujocoVecEnv& env = *task.env;
    if (sim.task == "urdf" && wopt.format == BagFormat::kJointState) {
      const mjModel* m = env.model().get();
      if (m->nq != m->njnt || m->nv != m->njnt) throw std::invalid_argument("the robot has joints with several dofs");
      wopt.joint_names = env.info().joint_names;
    }

    DemonstrationWriter writer(output, env.obsDim(), env.actDim(), wopt);
    const std::string source = pd ? "pd-target " + pd_target : path;
    writer.setSource(sim.task, source, pd || stochastic == 0, uint64_t(seed));
    const Eigen::VectorXd low = env.actionLow(), high = env.actionHigh();
    Rng rng{uint64_t(seed)};
    Eigen::MatrixXd obs, actions;
    Eigen::VectorXd log_probs;
    StepResult step;
    env.reset(obs);
    while (writer.numEpisodes() < episodes) {
      const double sim_time = env.env(0).data()->time;  // of the observation about to be acted on
      if (pd) {
        actions = pd->act(env.model().get(), obs).cwiseMax(low).cwiseMin(high);
      } else if (stochastic == 0) {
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
                source.c_str(), sim.task.c_str(), mean, writer.numEpisodes(), stochastic ? "sampled" : "mean",
                (long long)seed, output.c_str(), (long long)writer.numSteps(), format.c_str(), compression.c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "record_demonstrations: %s\n", e.what());
    return 1;
  }
  return 0;
}
