// lqr_expert: the linear-quadratic regulator of a balancing task (sim/lqr.h) written as a policy
// checkpoint, so that evaluate_policy, record_demonstrations and dagger use it like any expert:
// a Gaussian policy without hidden layers whose mean is the regulator's feedback on the raw
// observation (its normalizer is the identity: no statistics, unit variance).
//   rosrun gail_vr lqr_expert --task inverted_double_pendulum --output data/experts/inverted_double_pendulum.ck
#include <cstdio>

#include "gail_vr/sim/lqr.h"
#include "gail_vr/sim/mujoco_vec_env.h"
#include "gail_vr/tools/cli.h"

using namespace gail_vr;

int main(int argc, char** argv) {
  Cli cli("lqr_expert", "Writes the linear-quadratic regulator of a balancing task as a policy checkpoint.");
  const std::string& task = cli.option("task", "inverted_double_pendulum", "task name");
  const std::string& output_opt = cli.option("output", "", "checkpoint path (empty: <task>_expert.ck)");
  const std::string& model_dir =
      cli.option("model-dir", defaultModelDir(), "directory of the task models", "the package's models/");
  const double& action_cost =
      cli.real("action-cost", 1.0, 1e-12, 1e12, "weight of a'a against s's in the regulator's cost");
  const double& log_std =
      cli.real("log-std", -3.0, -20, 5, "log standard deviation of sampled actions (mean actions ignore it)");
  if (!cli.parse(argc, argv)) return cli.exitCode();
  const std::string output = output_opt.empty() ? task + "_expert.ck" : output_opt;
  try {
    SimConfig sim;
    sim.task = task;
    sim.model_dir = model_dir;
    MujocoVecEnv env(sim);
    const ObservationFeedback fb = lqrFeedback(env.env(0).model(), env.env(0).task(), action_cost);
    const PolicySnapshot expert = feedbackPolicy(fb, log_std);
    Checkpoint ck;
    writePolicy(ck, expert.policy, expert.obs_norm);
    ck.putBytes("task", task);
    ck.putBytes("algorithm", "lqr");
    ck.write(output);
    std::printf("closed-loop spectral radius %.4f; gain on the observation:", fb.spectral_radius);
    for (Eigen::Index i = 0; i < fb.gain.size(); ++i) std::printf(" %.4f", fb.gain.data()[i]);
    std::printf("\nwrote %s\n", output.c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "lqr_expert: %s\n", e.what());
    return 1;
  }
  return 0;
}
