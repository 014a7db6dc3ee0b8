// The trainer node's parameters (config/algorithms/*.yaml and config/tasks/*.yaml are loaded
// into its private namespace by train.launch). Every one is read once and validated here.
#include <algorithm>
#include <map>
#include <set>
#include <sstream>

#include "gail_vr/ros/trainer_ros.h"

namespace gail_vr {

namespace {
const int kMaxLayer = 4096;

OptimizerConfig readOptimizer(const ros::NodeHandle& pnh, const std::string& prefix, OptimizerConfig c) {
  const std::string type = readStringParam(pnh, prefix + "optimizer", c.type == OptimizerType::Adam ? "adam" : "rmsprop");
  try {
    c.type = parseOptimizerType(type);
  } catch (const std::invalid_argument& e) {
    throw ConfigError(paramLabel(prefix + "optimizer") + ": " + e.what());
  }
  c.learning_rate = readDoubleParam(pnh, prefix + "learning_rate", c.learning_rate, 1e-12, 10);
  c.eps = readDoubleParam(pnh, prefix + "eps", c.eps, 1e-16, 1);
  c.alpha = readDoubleParam(pnh, prefix + "alpha", c.alpha, 0, 1);
  c.beta1 = readDoubleParam(pnh, prefix + "beta1", c.beta1, 0, 1);
  c.beta2 = readDoubleParam(pnh, prefix + "beta2", c.beta2, 0, 1);
  return c;
}

template <typename Parse>
auto readEnum(const ros::NodeHandle& pnh, const std::string& name, const std::string& def, Parse parse) {
  const std::string value = readStringParam(pnh, name, def);
  try {
    return parse(value);
  } catch (const std::invalid_argument& e) {
    throw ConfigError(paramLabel(name) + ": " + e.what());
  }
}
}  // namespace

TrainerRosConfig loadTrainerRosConfig(const ros::NodeHandle& pnh) {
  TrainerRosConfig out;
  TrainerConfig& c = out.trainer;
  TrainerNodeOptions& o = out.node;

  c.algorithm = readStringParam(pnh, "algorithm", c.algorithm);
  try {
    findAlgorithm(c.algorithm).defaults(c);
  } catch (const std::invalid_argument& e) {
    throw ConfigError(paramLabel("algorithm") + ": " + e.what());
  }
  const int64_t max_steps = int64_t(1) << 40;
  c.total_env_steps = int64_t(readDoubleParam(pnh, "total_env_steps", double(c.total_env_steps), 1, double(max_steps)));
  c.num_steps = readIntParam(pnh, "num_steps", c.num_steps, 1, 1 << 20);
  c.env_groups = readIntParam(pnh, "env_groups", c.env_groups, 1, 4096);
  c.gamma = readDoubleParam(pnh, "gamma", c.gamma, 1e-6, 1);
  c.gae_lambda = readDoubleParam(pnh, "gae_lambda", c.gae_lambda, 0, 1);
  c.policy_hidden = readIntListParam(pnh, "policy_hidden", c.policy_hidden, 1, kMaxLayer);
  c.value_hidden = readIntListParam(pnh, "value_hidden", c.value_hidden, 1, kMaxLayer);
  c.activation = readEnum(pnh, "activation", "tanh", parseActivation);
  c.init_log_std = readDoubleParam(pnh, "init_log_std", c.init_log_std, -10, 5);
  c.policy_optimizer = readOptimizer(pnh, "policy/", c.policy_optimizer);
  c.value_optimizer = readOptimizer(pnh, "value/", c.value_optimizer);
  c.anneal_learning_rate = readBoolParam(pnh, "anneal_learning_rate", c.anneal_learning_rate);

  c.ppo.epochs = readIntParam(pnh, "ppo/epochs", c.ppo.epochs, 1, 1000);
  c.ppo.minibatches = readIntParam(pnh, "ppo/minibatches", c.ppo.minibatches, 1, 1 << 20);
  c.ppo.clip = readDoubleParam(pnh, "ppo/clip", c.ppo.clip, 1e-6, 10);
  c.ppo.clip_value_loss = readBoolParam(pnh, "ppo/clip_value_loss", c.ppo.clip_value_loss);
  c.ppo.value_coef = readDoubleParam(pnh, "ppo/value_coef", c.ppo.value_coef, 0, 1e3);
  c.ppo.entropy_coef = readDoubleParam(pnh, "ppo/entropy_coef", c.ppo.entropy_coef, -1, 1);
  c.ppo.max_grad_norm = readDoubleParam(pnh, "ppo/max_grad_norm", c.ppo.max_grad_norm, 0, 1e6);
  c.ppo.target_kl = readDoubleParam(pnh, "ppo/target_kl", c.ppo.target_kl, 0, 10);
  c.ppo.min_log_std = readDoubleParam(pnh, "ppo/min_log_std", c.ppo.min_log_std, -20, 5);
  c.ppo.max_log_std = readDoubleParam(pnh, "ppo/max_log_std", c.ppo.max_log_std, -20, 5);
  c.ppo.normalize_advantages = readBoolParam(pnh, "ppo/normalize_advantages", c.ppo.normalize_advantages);

  c.normalize_obs = readBoolParam(pnh, "normalize_obs", c.normalize_obs);
  c.obs_clip = readDoubleParam(pnh, "obs_clip", c.obs_clip, 1e-3, 1e6);
  c.reward_normalization = readEnum(pnh, "reward_normalization", rewardNormalizationName(c.reward_normalization),
                                    parseRewardNormalization);
  c.reward_clip = readDoubleParam(pnh, "reward_clip", c.reward_clip, 1e-3, 1e9);

  c.discriminator.hidden = readIntListParam(pnh, "discriminator/hidden", c.discriminator.hidden, 1, kMaxLayer);
  c.discriminator.activation = readEnum(pnh, "discriminator/activation", "tanh", parseActivation);
  c.discriminator.optimizer = readOptimizer(pnh, "discriminator/", c.discriminator.optimizer);
  c.discriminator.gp_coef = readDoubleParam(pnh, "discriminator/gp_coef", c.discriminator.gp_coef, 0, 1e6);
  c.discriminator.max_grad_norm = readDoubleParam(pnh, "discriminator/max_grad_norm", 0.0, 0, 1e6);
  c.airl_state_only = readBoolParam(pnh, "airl/state_only", c.airl_state_only);
  c.airl_reward_floor = readBoolParam(pnh, "airl/reward_floor", c.airl_reward_floor);
  c.airl_entropy_bonus = readBoolParam(pnh, "airl/entropy_bonus", c.airl_entropy_bonus);
  c.reward_checkpoint = readStringParam(pnh, "reward_checkpoint", c.reward_checkpoint);
  c.disc_obs_normalizer = readEnum(pnh, "disc_obs_normalizer", "shared", parseDiscObsNormalizer);
  c.disc_epochs = readIntParam(pnh, "disc_epochs", c.disc_epochs, 1, 1000);
  c.disc_minibatches = readIntParam(pnh, "disc_minibatches", c.disc_minibatches, 1, 1 << 20);
  c.vr_lambda = readDoubleParam(pnh, "vr_lambda", c.vr_lambda, 0, 1e6);
  c.vr_scale = readEnum(pnh, "vr_scale", vrScaleName(c.vr_scale), parseVrScale);
  c.vr_center = readBoolParam(pnh, "vr_center", c.vr_center);

  c.bc.epochs = readIntParam(pnh, "bc/epochs", c.bc.epochs, 0, 1 << 20);
  c.bc.batch_size = readIntParam(pnh, "bc/batch_size", c.bc.batch_size, 1, 1 << 20);
  c.bc.optimizer = readOptimizer(pnh, "bc/", c.bc.optimizer);
  c.bc.validation_fraction = readDoubleParam(pnh, "bc/validation_fraction", c.bc.validation_fraction, 0, 0.99);
  c.mgail.model_hidden = readIntListParam(pnh, "mgail/model_hidden", c.mgail.model_hidden, 1, kMaxLayer);
  c.mgail.model_optimizer = readOptimizer(pnh, "mgail/model_", c.mgail.model_optimizer);
  c.mgail.model_epochs = readIntParam(pnh, "mgail/model_epochs", c.mgail.model_epochs, 1, 1000);
  c.mgail.model_minibatches = readIntParam(pnh, "mgail/model_minibatches", c.mgail.model_minibatches, 1, 1 << 20);
  c.mgail.horizon = readIntParam(pnh, "mgail/horizon", c.mgail.horizon, 1, 1 << 20);
  c.mgail.epochs = readIntParam(pnh, "mgail/epochs", c.mgail.epochs, 1, 1000);
  c.mgail.minibatches = readIntParam(pnh, "mgail/minibatches", c.mgail.minibatches, 1, 1 << 20);
  c.dagger.beta_decay = readDoubleParam(pnh, "dagger/beta_decay", c.dagger.beta_decay, 0, 1);
  c.dagger.updates = readIntParam(pnh, "dagger/updates", c.dagger.updates, 1, 1 << 24);
  c.dagger.keep_every = readIntParam(pnh, "dagger/keep_every", c.dagger.keep_every, 1, 1 << 20);
  c.reward_histogram_bins = readIntParam(pnh, "reward_histogram_bins", c.reward_histogram_bins, 1, 10000);
  c.return_window = readIntParam(pnh, "return_window", c.return_window, 1, 100000);

  const std::string sim_mode = readStringParam(pnh, "sim_mode", "ros");
  if (sim_mode != "ros" && sim_mode != "in_process")
    throw ConfigError(paramLabel("sim_mode") + " must be 'ros' or 'in_process', got '" + sim_mode + "'");
  o.sim_mode = sim_mode == "ros" ? SimMode::Ros : SimMode::InProcess;
  o.sim_namespaces = readStringListParam(pnh, "sim_namespaces", o.sim_namespaces);
  if (o.sim_namespaces.empty()) throw ConfigError(paramLabel("sim_namespaces") + " must name at least one simulator");
  for (const std::string& ns : o.sim_namespaces) checkNameParam("sim_namespaces", ns);
  o.sim.task = readStringParam(pnh, "task", "");
  if (o.sim_mode == SimMode::InProcess && o.sim.task.empty())
    throw ConfigError(paramLabel("task") + " is required with ~sim_mode in_process");
  o.sim.num_envs = readIntParam(pnh, "num_envs", 8, 1, 4096);
  o.sim.num_threads = readIntParam(pnh, "num_threads", 2, 1, 256);
  o.sim.max_episode_steps = readIntParam(pnh, "max_episode_steps", o.sim.max_episode_steps, 0, 1 << 30);
  o.sim.model_dir = readStringParam(pnh, "model_dir", o.sim.model_dir);
  o.seed = readUint64Param(pnh, "seed", o.seed);
  o.sim.seed = o.seed;
  o.demo_service = readNameParam(pnh, "demo_service", o.demo_service);
  o.expert_policy = readStringParam(pnh, "expert_policy", o.expert_policy);
  o.expert_service = readNameParam(pnh, "expert_service", o.expert_service);
  o.output_dir = readStringParam(pnh, "output_dir", o.output_dir);
  if (o.output_dir.empty()) throw ConfigError(paramLabel("output_dir") + " must not be empty");
  o.checkpoint_every = readIntParam(pnh, "checkpoint_every", o.checkpoint_every, 0, 1 << 30);
  o.resume = readBoolParam(pnh, "resume", o.resume);
  o.resume_force = readBoolParam(pnh, "resume_force", o.resume_force);
  o.connect_timeout = readDoubleParam(pnh, "connect_timeout", o.connect_timeout, 0.1, 86400);
  o.step_timeout = readDoubleParam(pnh, "step_timeout", o.step_timeout, 0.01, 86400);
  o.demo_timeout = readDoubleParam(pnh, "demo_timeout", o.demo_timeout, 0.1, 1e7);
  o.eval_episodes = readIntParam(pnh, "eval_episodes", o.eval_episodes, 0, 100000);
  o.plots = readBoolParam(pnh, "plots", o.plots);

  try {
    c.validate();
  } catch (const std::invalid_argument& e) {
    throw ConfigError(e.what());
  }
  for (const std::string& p :
       unknownParams(pnh, {"algorithm", "total_env_steps", "num_steps", "env_groups", "gamma", "gae_lambda",
                           "policy_hidden", "value_hidden", "activation", "init_log_std", "policy", "value",
                           "anneal_learning_rate", "ppo", "normalize_obs", "obs_clip", "reward_normalization",
                           "reward_clip", "discriminator", "airl", "reward_checkpoint", "disc_obs_normalizer",
                           "disc_epochs", "disc_minibatches", "vr_lambda", "vr_scale", "vr_center", "bc", "dagger",
                           "mgail", "reward_histogram_bins", "return_window", "sim_mode", "sim_namespaces", "task",
                           "num_envs", "num_threads", "max_episode_steps", "model_dir", "seed", "demo_service",
                           "expert_policy", "expert_service", "output_dir", "checkpoint_every", "resume",
                           "resume_force", "connect_timeout", "step_timeout", "demo_timeout", "eval_episodes",
                           "plots"}))
    ROS_WARN("%s: unknown parameter ~%s (a typo?) is ignored", ros::this_node::getName().c_str(), p.c_str());
  return out;
}

std::string learningParams(const ros::NodeHandle& pnh) {
  static const std::set<std::string> plumbing{
      "output_dir",   "resume",        "resume_force", "total_env_steps", "checkpoint_every", "plots",
      "eval_episodes", "sim_mode",     "sim_namespaces", "num_envs",      "num_threads",      "connect_timeout",
      "step_timeout", "demo_timeout",  "demo_service", "model_dir",    "task",
      "expert_service"};
  std::vector<std::string> names;
  if (!pnh.getParamNames(names)) return {};
  const std::string prefix = pnh.getNamespace() + "/";
  std::map<std::string, std::string> lines;
  for (const std::string& key : names) {
    if (key.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string name = key.substr(prefix.size());
    if (plumbing.count(name.substr(0, name.find('/')))) continue;
    XmlRpc::XmlRpcValue v;
    if (!pnh.getParam(name, v)) continue;
    std::ostringstream text;
    v.write(text);
    lines[name] = text.str();
  }
  std::string out;
  for (const auto& [name, value] : lines) out += name + ": " + value + "\n";
  return out;
}

std::string learningParamChanges(const std::string& before, const std::string& now) {
  auto parse = [](const std::string& text) {
    std::map<std::string, std::string> m;
    std::istringstream in(text);
    std::string line;
    while (std::getline(in, line)) {
      const size_t colon = line.find(": ");
      if (colon != std::string::npos) m[line.substr(0, colon)] = line.substr(colon + 2);
    }
    return m;
  };
  const auto a = parse(before), b = parse(now);
  std::set<std::string> keys;
  for (const auto& kv : a) keys.insert(kv.first);
  for (const auto& kv : b) keys.insert(kv.first);
  std::string out;
  for (const std::string& k : keys) {
    const auto x = a.find(k), y = b.find(k);
    const std::string old_value = x == a.end() ? "(unset)" : x->second, new_value = y == b.end() ? "(unset)" : y->second;
    if (old_value != new_value) out += (out.empty() ? "" : "; ") + k + ": " + old_value + " -> " + new_value;
  }
  return out;
}

}  // namespace gail_vr
