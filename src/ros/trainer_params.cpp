// The trainer node's parameters (config/algorithms/*.yaml and config/tasks/*.yaml are loaded
// into its private namespace by train.launch). Every one is read once and validated here.
#include <algorithm>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include "gail_vr/ros/param_table.h"
#include "gail_vr/ros/sim_params.h"
#include "gail_vr/ros/trainer_ros.h"

namespace gail_vr {

namespace {
const int kMaxLayer = 4096;
constexpr ParamRole L = ParamRole::Learning, P = ParamRole::Plumbing;

std::string optimizerTypeName(OptimizerType t) { return t == OptimizerType::Adam ? "adam" : "rmsprop"; }

// An optimizer's settings under `prefix` ("policy/": ~policy/learning_rate, ...).
void addOptimizer(ParamTable& t, const std::string& prefix, OptimizerConfig& c, const std::string& whose) {
  t.addChoice(prefix + "optimizer", c.type, parseOptimizerType, optimizerTypeName, "adam | rmsprop", L,
              whose + ": optimizer");
  t.add(prefix + "learning_rate", c.learning_rate, 1e-12, 10, L, whose + ": learning rate");
  t.add(prefix + "eps", c.eps, 1e-16, 1, L, whose + ": the optimizer's epsilon");
  t.add(prefix + "alpha", c.alpha, 0, 1, L, whose + ": RMSprop's smoothing");
  t.add(prefix + "beta1", c.beta1, 0, 1, L, whose + ": Adam's first-moment decay");
  t.add(prefix + "beta2", c.beta2, 0, 1, L, whose + ": Adam's second-moment decay");
}

// The trainer node's table; with pnh null it only declares (the --help listing, algorithm's defaults).
TrainerRosConfig readTrainerTable(ParamTable& t, const ros::NodeHandle* pnh) {
  TrainerRosConfig out;
  TrainerConfig& c = out.trainer;
  TrainerNodeOptions& o = out.node;

  t.add("algorithm", c.algorithm, L, "the algorithm: " + algorithmList());
  try {
    findAlgorithm(c.algorithm).defaults(c);  // what the later defaults below are
  } catch (const std::invalid_argument& e) {
    throw ConfigError(paramLabel("algorithm") + ": " + e.what());
  }
  // Sections of the other algorithms are not this session's.
  const std::vector<std::string>& borrowed = findAlgorithm(c.algorithm).borrowed_sections;
  for (const AlgorithmRecipe& r : algorithms())
    if (!r.section.empty() && r.name != c.algorithm &&
        std::find(borrowed.begin(), borrowed.end(), r.section) == borrowed.end())
      t.reserveSection(r.section, "is " + r.name + "'s, and this session runs " + c.algorithm);

  t.add("total_env_steps", c.total_env_steps, 1, int64_t(1) << 40, P, "env steps of the whole run");
  t.add("num_steps", c.num_steps, 1, 1 << 20, L, "steps per env per iteration (the rollout's length)");
  t.add("env_groups", c.env_groups, 1, 4096, L, "envs stepped in this many groups in turn (pipelining)");
  t.add("gamma", c.gamma, 1e-6, 1, L, "discount");
  t.add("gae_lambda", c.gae_lambda, 0, 1, L, "GAE's lambda");
  t.add("policy_hidden", c.policy_hidden, 1, kMaxLayer, L, "the policy's hidden layer sizes");
  t.add("value_hidden", c.value_hidden, 1, kMaxLayer, L, "the critic's hidden layer sizes");
  t.addChoice("activation", c.activation, parseActivation, activationName, "tanh | relu", L,
              "policy and critic activation");
  t.add("init_log_std", c.init_log_std, -10, 5, L, "the policy's initial log standard deviation");
  addOptimizer(t, "policy/", c.policy_optimizer, "policy");
  addOptimizer(t, "value/", c.value_optimizer, "critic");
  t.add("anneal_learning_rate", c.anneal_learning_rate, L, "learning rates decay linearly to 0 over the run");

  t.add("ppo/epochs", c.ppo.epochs, 1, 1000, L, "PPO epochs per iteration");
  t.add("ppo/minibatches", c.ppo.minibatches, 1, 1 << 20, L, "PPO minibatches per epoch");
  t.add("ppo/clip", c.ppo.clip, 1e-6, 10, L, "PPO's ratio clip");
  t.add("ppo/clip_value_loss", c.ppo.clip_value_loss, L, "clip the critic's loss as the ratio");
  t.add("ppo/value_coef", c.ppo.value_coef, 0, 1e3, L, "weight of the critic's loss");
  t.add("ppo/entropy_coef", c.ppo.entropy_coef, -1, 1, L, "weight of the entropy bonus");
  t.add("ppo/max_grad_norm", c.ppo.max_grad_norm, 0, 1e6, L, "gradient-norm clip (0: none)");
  t.add("ppo/target_kl", c.ppo.target_kl, 0, 10, L, "> 0: stop an iteration's epochs beyond this approximate KL");
  t.add("ppo/min_log_std", c.ppo.min_log_std, -20, 5, L, "floor on the policy's log-std");
  t.add("ppo/max_log_std", c.ppo.max_log_std, -20, 5, L, "ceiling on the policy's log-std");
  t.add("ppo/normalize_advantages", c.ppo.normalize_advantages, L, "normalize each minibatch's advantages");

  t.add("normalize_obs", c.normalize_obs, L, "running observation normalization");
  t.add("obs_clip", c.obs_clip, 1e-3, 1e6, L, "normalized observations are clipped to +-this");
  t.addChoice("reward_normalization", c.reward_normalization, parseRewardNormalization, rewardNormalizationName,
              "none | return_std | batch_return_std", L, "how the training rewards are scaled");
  t.add("reward_clip", c.reward_clip, 1e-3, 1e9, L, "scaled rewards are clipped to +-this");

  t.add("discriminator/hidden", c.discriminator.hidden, 1, kMaxLayer, L, "the discriminator's hidden layer sizes");
  t.addChoice("discriminator/activation", c.discriminator.activation, parseActivation, activationName, "tanh | relu", L,
              "the discriminator's activation");
  addOptimizer(t, "discriminator/", c.discriminator.optimizer, "discriminator");
  t.add("discriminator/gp_coef", c.discriminator.gp_coef, 0, 1e6, L, "gradient penalty weight (gail_gp, wgail)");
  t.add("discriminator/max_grad_norm", c.discriminator.max_grad_norm, 0, 1e6, L, "gradient-norm clip (0: none)");
  t.addChoice("reward_form", c.discriminator.reward_form, parseRewardForm, rewardFormName,
              "gail | airl_logit | positive_log", L,
              "the reward of a BCE discriminator's logit z: softplus(z) = -log(1 - D), z, or log D");
  t.add("airl/state_only", c.airl_state_only, L, "airl: g(s) instead of g(s, a), the reward that transfers");
  t.add("airl/reward_floor", c.airl_reward_floor, L, "airl: the rollout's lowest reward is its zero");
  t.add("airl/entropy_bonus", c.airl_entropy_bonus, L, "airl: the policy's reward is f - log pi (false: f)");
  t.add("reward_checkpoint", c.reward_checkpoint, L, "ppo: train on the reward of this airl checkpoint");
  t.addChoice("disc_obs_normalizer", c.disc_obs_normalizer, parseDiscObsNormalizer, discObsNormalizerName,
              "shared | expert | none", L, "the statistics the discriminator's inputs are normalized with");
  t.add("disc_epochs", c.disc_epochs, 1, 1000, L, "discriminator epochs per iteration");
  t.add("disc_minibatches", c.disc_minibatches, 1, 1 << 20, L, "discriminator minibatches per epoch");
  t.add("vr_lambda", c.vr_lambda, 0, 1e6, L, "weight of GAIL-VR's variance regularizer (> 0 for gail_vr)");
  t.addChoice("vr_scale", c.vr_scale, parseVrScale, vrScaleName, "paper | per_step | log", L, "the regularizer's form");
  t.add("vr_center", c.vr_center, L, "regularize the variance of Rhat - V instead of its mean square");

  t.add("bc/epochs", c.bc.epochs, 0, 1 << 20, L, "behaviour-cloning epochs (bc; a warm start for the others)");
  t.add("bc/batch_size", c.bc.batch_size, 1, 1 << 20, L, "behaviour-cloning minibatch size");
  addOptimizer(t, "bc/", c.bc.optimizer, "behaviour cloning");
  t.add("bc/validation_fraction", c.bc.validation_fraction, 0, 0.99, L, "demonstration pairs held out");
  t.add("mgail/model_hidden", c.mgail.model_hidden, 1, kMaxLayer, L, "mgail: the forward model's hidden sizes");
  addOptimizer(t, "mgail/model_", c.mgail.model_optimizer, "mgail's forward model");
  t.add("mgail/model_epochs", c.mgail.model_epochs, 1, 1000, L, "mgail: model epochs per iteration");
  t.add("mgail/model_minibatches", c.mgail.model_minibatches, 1, 1 << 20, L, "mgail: model minibatches per epoch");
  t.add("mgail/horizon", c.mgail.horizon, 1, 1 << 20, L, "mgail: steps backpropagated through the model");
  t.add("mgail/epochs", c.mgail.epochs, 1, 1000, L, "mgail: policy epochs per iteration");
  t.add("mgail/minibatches", c.mgail.minibatches, 1, 1 << 20, L, "mgail: policy minibatches per epoch");
  t.add("mgail/chunks", c.mgail.chunks, 1, 1 << 20, L,
        "mgail_replay: runs of mgail/horizon replayed steps in each update's policy step");
  t.add("mgail/straight_through", c.mgail.straight_through, L,
        "mgail_replay: an action clipped at the bounds passes its gradient to the policy (false: none)");
  t.add("mgail/min_log_std", c.mgail.min_log_std, -20, 5, L, "mgail_replay: floor on the policy's log-std");
  t.add("mgail/critic", c.mgail.critic, L, "mgail_replay: twin critics (sac's sizes) value each chain's last step");
  t.add("dagger/beta_decay", c.dagger.beta_decay, 0, 1, L, "dagger: the expert acts at beta_decay^(i-1) of the steps");
  t.add("dagger/updates", c.dagger.updates, 1, 1 << 24, L, "dagger: behaviour-cloning steps per iteration");
  t.add("dagger/keep_every", c.dagger.keep_every, 1, 1 << 20, L, "dagger: every k-th visited step joins the data");
  t.add("replay/size", c.replay.size, 1, int64_t(1) << 32, L,
        "sac, td3, dac, mgail_replay: transitions the replay buffer keeps");
  t.add("replay/learning_starts", c.replay.learning_starts, 0, int64_t(1) << 40, L,
        "sac, td3, dac, mgail_replay: env steps of uniform random actions before the first update");
  t.add("replay/batch_size", c.replay.batch_size, 1, 1 << 20, L, "sac, td3, dac, mgail_replay: transitions per update");
  t.add("replay/updates_per_step", c.replay.updates_per_step, 1, 1000, L,
        "sac, td3, dac, mgail_replay: updates per env step");
  t.add("replay/update_every", c.replay.update_every, 1, 1000, L,
        "sac, td3, dac, mgail_replay: updates follow every this-many-th vector step only (2: half an update an env "
        "step)");
  t.add("replay/save", c.replay.save, L,
        "sac, td3, dac, mgail_replay: checkpoints hold the buffer (false: a resume restarts it empty)");
  t.add("dac/learner", c.dac.learner, L, "dac: the off-policy learner under the discriminator, sac | td3");
  t.add("dac/disc_actions", c.dac.disc_actions, L,
        "dac: the policy pairs' actions the discriminator learns from, sampled (the replay's) | mean (the actor's)");
  t.add("absorbing", c.absorbing, L,
        "gail, gail_vr, gail_gp, wgail, dac: terminated episodes go on in an absorbing state the discriminator judges");
  t.add("sac/hidden", c.sac.hidden, 1, kMaxLayer, L, "sac: actor's and critics' hidden layer sizes");
  t.addChoice("sac/activation", c.sac.activation, parseActivation, activationName, "tanh | relu", L,
              "sac: the networks' activation");
  addOptimizer(t, "sac/actor_", c.sac.actor_optimizer, "sac's actor");
  addOptimizer(t, "sac/critic_", c.sac.critic_optimizer, "sac's critics");
  addOptimizer(t, "sac/alpha_", c.sac.alpha_optimizer, "sac's temperature");
  t.add("sac/tau", c.sac.tau, 1e-6, 1, L, "sac: Polyak rate of the target critics");
  t.add("sac/init_alpha", c.sac.init_alpha, 1e-8, 1e6, L, "sac: the initial (or fixed) temperature");
  t.add("sac/learn_alpha", c.sac.learn_alpha, L, "sac: tune the temperature to keep target_entropy");
  t.add("sac/max_alpha", c.sac.max_alpha, 1e-8, std::numeric_limits<double>::infinity(), L,
        "sac: a ceiling on the learned temperature, >= init_alpha (unset: none)");
  t.add("sac/target_entropy", c.sac.target_entropy, -1e6, 1e6, L, "sac: the entropy alpha keeps (unset: -act_dim)");
  t.add("sac/absorbing_entropy", c.sac.absorbing_entropy, L,
        "dac with absorbing: what the absorbing state pays in sac's entropy term, zero | target (target_entropy)");
  t.add("td3/hidden", c.td3.hidden, 1, kMaxLayer, L, "td3: actor's and critics' hidden layer sizes");
  t.addChoice("td3/activation", c.td3.activation, parseActivation, activationName, "tanh | relu", L,
              "td3: the networks' activation");
  addOptimizer(t, "td3/actor_", c.td3.actor_optimizer, "td3's actor");
  addOptimizer(t, "td3/critic_", c.td3.critic_optimizer, "td3's critics");
  t.add("td3/tau", c.td3.tau, 1e-6, 1, L, "td3: Polyak rate of the targets");
  t.add("td3/policy_noise", c.td3.policy_noise, 0, 10, L, "td3: target-policy smoothing noise ([-1, 1] units)");
  t.add("td3/noise_clip", c.td3.noise_clip, 0, 10, L, "td3: its clip");
  t.add("td3/policy_delay", c.td3.policy_delay, 1, 1000, L, "td3: critic updates per actor update");
  t.add("td3/exploration_noise", c.td3.exploration_noise, 0, 10, L, "td3: exploration noise's std ([-1, 1] units)");
  t.add("reward_histogram_bins", c.reward_histogram_bins, 1, 10000, L, "bins of the published reward histogram");
  t.add("return_window", c.return_window, 1, 100000, L, "episodes in the running mean of the true return");

  std::string sim_mode = "ros";
  t.add("sim_mode", sim_mode, P, "ros: simulator nodes; in_process: MuJoCo inside the trainer");
  if (sim_mode != "ros" && sim_mode != "in_process")
    throw ConfigError(paramLabel("sim_mode") + " must be 'ros' or 'in_process', got '" + sim_mode + "'");
  o.sim_mode = sim_mode == "ros" ? SimMode::Ros : SimMode::InProcess;
  t.add("sim_namespaces", o.sim_namespaces, P, "ros: the simulator nodes' namespaces");
  if (o.sim_namespaces.empty()) throw ConfigError(paramLabel("sim_namespaces") + " must name at least one simulator");
  for (const std::string& ns : o.sim_namespaces) checkNameParam("sim_namespaces", ns);
  o.sim.task = "";
  t.add("task", o.sim.task, P, "the task (required in_process; checked against the simulators in ros mode)");
  if (pnh && o.sim_mode == SimMode::InProcess && o.sim.task.empty())
    throw ConfigError(paramLabel("task") + " is required with ~sim_mode in_process");
  o.sim.num_envs = 8;
  t.add("num_envs", o.sim.num_envs, 1, 4096, P, "in_process: envs");
  o.sim.num_threads = 2;
  t.add("num_threads", o.sim.num_threads, 1, 256, P, "in_process: stepping threads");
  t.add("max_episode_steps", o.sim.max_episode_steps, 0, 1 << 30, L, "in_process: episode limit (0: the task's)");
  t.add("model_dir", o.sim.model_dir, P, "in_process: where the models are (empty: the package's)");
  addSimModelParams(t, o.sim, pnh, "in_process: ");
  t.add("seed", o.seed, L, "seed of the trainer and (in_process) the simulator");
  o.sim.seed = o.seed;
  t.addName("demo_service", o.demo_service, P, "the demonstration service");
  t.add("demo_task_unchecked", o.demo_task_unchecked, P, "train on demonstrations that name no task");
  t.add("expert_policy", o.expert_policy, L, "dagger: an expert checkpoint run in the trainer (empty: a service)");
  t.addName("expert_service", o.expert_service, P, "dagger: the expert's get_actions service");
  t.add("output_dir", o.output_dir, P, "where checkpoint.ck, progress.csv, plots and result.txt go");
  if (o.output_dir.empty()) throw ConfigError(paramLabel("output_dir") + " must not be empty");
  t.add("checkpoint_every", o.checkpoint_every, 0, 1 << 30, P, "iterations between checkpoints (0: at the end)");
  t.add("resume", o.resume, P, "continue from <output_dir>/checkpoint.ck");
  t.add("overwrite", o.overwrite, P, "move an earlier run's files in output_dir aside (else it is refused)");
  t.add("resume_force", o.resume_force, P, "resume despite other learning parameters or demonstrations");
  t.add("resume_keeps_budget", o.resume_keeps_budget, P,
        "a resume runs to the checkpoint's total_env_steps, not ~total_env_steps (train.launch: when its "
        "total_env_steps is not given)");
  t.add("connect_timeout", o.connect_timeout, 0.1, 86400, P,
        "[s] to find the simulators and services, and for a get_task_info or get_demonstrations answer");
  t.add("step_timeout", o.step_timeout, 0.01, 86400, P,
        "[s] for a simulator's step or reset reply, and dagger's expert's get_actions answer");
  t.add("demo_timeout", o.demo_timeout, 0.1, 1e7, P, "[s] the demonstrations may be pending (live)");
  t.add("eval_episodes", o.eval_episodes, 0, 100000, P, "episodes of the final evaluation");
  t.add("plots", o.plots, P, "PNG plots at the end (gnuplot)");
  t.finish();
  return out;
}
}  // namespace

TrainerRosConfig loadTrainerRosConfig(const ros::NodeHandle& pnh) {
  ParamTable table(&pnh);
  TrainerRosConfig out = readTrainerTable(table, &pnh);
  try {
    out.trainer.validate();
  } catch (const std::invalid_argument& e) {
    throw ConfigError(e.what());
  }
  const SimConfig& s = out.node.sim;
  const SimConfig unset;
  if (out.node.sim_mode == SimMode::Ros &&
      (!s.model.empty() || s.frame_skip != unset.frame_skip || s.urdf.default_effort != unset.urdf.default_effort ||
       !s.urdf.actuators.empty()))
    throw ConfigError(paramLabel("model") +
                      ", ~frame_skip, ~default_effort and ~actuators are the in-process "
                      "simulator's: with ~sim_mode ros the sim_node reads its own");
  out.learning_params = table.learningRecord();
  return out;
}

std::string describeTrainerParams() {
  ParamTable table(nullptr);
  readTrainerTable(table, nullptr);
  return table.describe();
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
    const std::string old_value = x == a.end() ? "(unset)" : x->second,
                      new_value = y == b.end() ? "(unset)" : y->second;
    if (old_value != new_value) out += (out.empty() ? "" : "; ") + k + ": " + old_value + " -> " + new_value;
  }
  return out;
}

}  // namespace gail_vr
