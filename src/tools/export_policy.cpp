// export_policy: writes a policy checkpoint's mean-action network, with its observation
// normalization, squashing and the task's control range, as a NumPy .npz archive that numpy alone
// can run (docs/DEPLOY.md has the forward pass), with the task's layout as metadata, or as an
// ONNX model (float32) for an inference runtime.
//   rosrun gail_vr export_policy --policy data/experts/hopper.ck --output hopper_policy.npz
//   rosrun gail_vr export_policy --policy data/experts/hopper.ck --format onnx --output hopper_policy.onnx
//   rosrun gail_vr export_policy --policy run/checkpoint.ck --model robot.urdf --output robot_policy.npz
// npz arrays: obs_mean, obs_inv_std, obs_clip; layers; w<k> (out x in) and b<k> for each layer k;
// squash_low and squash_high (empty unless the actor is squashed, sac/td3/dac); action_low and
// action_high; metadata (UTF-8 JSON bytes: task, activation, dims, dt, names).
// ONNX: input "observation" (batch x obs_dim), output "action" (batch x act_dim), opset 11, the
// same computation from Gemm, Tanh/Relu, Add and Mul nodes only (every runtime has them): a
// clip max(x, lo) is x + relu(lo - x), min(y, hi) is y - relu(y - hi).
#include <cstdio>
#include <string>
#include <vector>

#include "gail_vr/core/policy_io.h"
#include "gail_vr/sim/mujoco_vec_env.h"
#include "gail_vr/tools/cli.h"
#include "gail_vr/tools/npz.h"
#include "gail_vr/tools/onnx_writer.h"
#include "gail_vr/tools/policy_task.h"

using namespace gail_vr;

namespace {

std::string quoted(const std::string& s) {
  std::string q = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') q += '\\';
    q += c;
  }
  return q + "\"";
}

std::string list(const std::vector<std::string>& names) {
  std::string out = "[";
  for (size_t i = 0; i < names.size(); ++i) out += (i ? ", " : "") + quoted(names[i]);
  return out + "]";
}

// The npz archive of the header's list.
void writeNpz(const PolicySnapshot& snap, const TaskInfo& info, const std::string& checkpoint,
              const std::string& output) {
  const Mlp& net = snap.policy.net();
  NpzWriter npz;
  npz.add("obs_mean", snap.obs_norm.mean());
  npz.add("obs_inv_std", snap.obs_norm.invStd());
  npz.addScalar("obs_clip", snap.obs_norm.clip());
  npz.addScalar("layers", net.numLayers());
  for (int l = 0; l < net.numLayers(); ++l) {
    npz.add("w" + std::to_string(l), Eigen::MatrixXd(net.weights(l)));
    npz.add("b" + std::to_string(l), Eigen::VectorXd(net.biases(l)));
  }
  npz.add("squash_low", snap.policy.squashLow());
  npz.add("squash_high", snap.policy.squashHigh());
  npz.add("action_low", info.action_low);
  npz.add("action_high", info.action_high);
  char dt[32];
  std::snprintf(dt, sizeof dt, "%.17g", info.dt);
  npz.addBytes("metadata", "{\"task\": " + quoted(info.task) + ", \"checkpoint\": " + quoted(checkpoint) +
                               ", \"activation\": " + quoted(activationName(net.activation())) + ", \"obs_dim\": " +
                               std::to_string(info.obs_dim) + ", \"act_dim\": " + std::to_string(info.act_dim) +
                               ", \"dt\": " + dt + ", \"joint_names\": " + list(info.joint_names) +
                               ", \"actuator_names\": " + list(info.actuator_names) +
                               ", \"observation_names\": " + list(info.observation_names) + "}");
  npz.write(output);
}

// The policy's computation as ONNX nodes, from "observation" to "action".
void writeOnnx(const PolicySnapshot& snap, const TaskInfo& info, const std::string& output) {
  const Mlp& net = snap.policy.net();
  OnnxGraph g;
  int id = 0;
  std::string x = "observation";
  auto add = [&](const std::string& op, const std::vector<std::string>& extra, const Eigen::VectorXd* constant) {
    std::vector<std::string> inputs{x};
    if (constant) {
      const std::string c = "c" + std::to_string(id);
      g.constant(c, *constant);
      inputs.push_back(c);
    }
    inputs.insert(inputs.end(), extra.begin(), extra.end());
    x = op + std::to_string(id++);
    g.node(op, inputs, x);
  };
  // x clipped to [lo, hi] per component: y = x + relu(lo - x), then y - relu(y - hi). Each is x
  // itself, exactly, where its bound does not bind (a float32 lo + relu(x - lo) would round x to
  // the bound's resolution: the replay loop's observation clip is 1e6).
  auto clip = [&](const Eigen::VectorXd& lo, const Eigen::VectorXd& hi) {
    const Eigen::VectorXd minus_hi = -hi, minus_one = Eigen::VectorXd::Constant(lo.size(), -1.0);
    const std::string in = x;
    add("Mul", {}, &minus_one);
    add("Add", {}, &lo);
    add("Relu", {}, nullptr);
    add("Add", {in}, nullptr);
    const std::string above = x;
    add("Add", {}, &minus_hi);
    add("Relu", {}, nullptr);
    add("Mul", {}, &minus_one);
    add("Add", {above}, nullptr);
  };
  const Eigen::VectorXd minus_mean = -snap.obs_norm.mean(), inv_std = snap.obs_norm.invStd();
  const Eigen::VectorXd c = Eigen::VectorXd::Constant(info.obs_dim, snap.obs_norm.clip());
  add("Add", {}, &minus_mean);
  add("Mul", {}, &inv_std);
  clip(-c, c);
  for (int l = 0; l < net.numLayers(); ++l) {
    const std::string w = "w" + std::to_string(l), b = "b" + std::to_string(l);
    g.constant(w, Eigen::MatrixXd(net.weights(l)));
    g.constant(b, Eigen::VectorXd(net.biases(l)));
    const std::string in = x;
    x = "Gemm" + std::to_string(id++);
    g.node("Gemm", {in, w, b}, x, {{"transB", 1}});
    if (l + 1 < net.numLayers()) add(net.activation() == Activation::Tanh ? "Tanh" : "Relu", {}, nullptr);
  }
  if (snap.policy.squashed()) {
    const Eigen::VectorXd lo = snap.policy.squashLow(), hi = snap.policy.squashHigh();
    const Eigen::VectorXd half = (hi - lo) / 2, centre = (hi + lo) / 2;
    add("Tanh", {}, nullptr);
    add("Mul", {}, &half);
    add("Add", {}, &centre);
  }
  clip(info.action_low, info.action_high);
  g.node("Identity", {x}, "action");
  g.write(output, "observation", info.obs_dim, "action", info.act_dim, 11, "gail_vr export_policy");
}

}  // namespace

int main(int argc, char** argv) {
  Cli cli("export_policy",
          "Writes a policy checkpoint's mean-action network as a NumPy .npz archive or an ONNX model.");
  const std::string& path = cli.required("policy", "policy or trainer checkpoint");
  const std::string& output = cli.required("output", "the file to write (.npz or .onnx)");
  const std::string& format = cli.option("format", "npz", "npz | onnx");
  const std::string& task_opt = cli.option("task", "", "task", "the checkpoint's");
  const std::string& model_dir =
      cli.option("model-dir", defaultModelDir(), "directory of the task models", "the package's models/");
  const std::string& model =
      cli.option("model", "", "urdf task: the URDF file (package:// meshes need ROS_PACKAGE_PATH)");
  const double& default_effort = cli.real("default-effort", 0, 0, 1e9, "urdf task: effort of joints without a limit");
  if (!cli.parse(argc, argv)) return cli.exitCode();
  try {
    if (format != "npz" && format != "onnx")
      throw std::invalid_argument("--format '" + format + "' is not known (npz | onnx)");
    const PolicySnapshot snap = readPolicy(Checkpoint::read(path));
    const PolicyTask task = makePolicyTask(snap, path, toolSimConfig(task_opt, model, model_dir, 0, default_effort));
    const TaskInfo& info = task.env->info();
    const Mlp& net = snap.policy.net();
    if (format == "onnx") {
      if (!info.action_low.allFinite() || !info.action_high.allFinite())
        throw std::invalid_argument("task " + info.task +
                                    " has an unlimited actuator: ONNX needs a finite control range");
      writeOnnx(snap, info, output);
    } else {
      writeNpz(snap, info, path, output);
    }
    std::printf("wrote %s: %s policy of task %s, obs %d -> act %d, %d layers (%s)%s\n", output.c_str(),
                snap.policy.squashed() ? "a squashed" : "a Gaussian", info.task.c_str(), info.obs_dim, info.act_dim,
                net.numLayers(), activationName(net.activation()).c_str(), format == "onnx" ? ", ONNX opset 11" : "");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "export_policy: %s\n", e.what());
    return 1;
  }
  return 0;
}
