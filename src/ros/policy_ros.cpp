#include "gail_vr/ros/policy_ros.h"

#include "gail_vr/ros/param_table.h"

#include <ros/callback_queue.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <thread>

namespace gail_vr {

namespace {
constexpr ParamRole P = ParamRole::Plumbing;

// The policy node's table; with pnh null it only declares (--help).
PolicyNodeConfig readPolicyTable(ParamTable& t) {
  PolicyNodeConfig c;
  t.add("policy", c.policy, P, "the policy or trainer checkpoint (required)");
  t.add("serve", c.serve, P, "answer ~get_actions (an expert for dagger) instead of stepping a simulator");
  t.addName("sim_namespace", c.sim_namespace, P, "the simulator node to step");
  t.add("task", c.task, P, "expected task (checked against the policy's and the simulator's)");
  t.add("episodes", c.episodes, 0, 1 << 30, P, "episodes to run (0: until stopped)");
  t.add("stochastic", c.stochastic, P, "sample actions instead of the mean");
  t.add("seed", c.seed, P, "seed of the sampled actions");
  t.addName("transition_topic", c.transition_topic, P, "where env 0's transitions are published");
  t.addName("info_topic", c.info_topic, P, "where the episodes' info is published (latched)");
  t.add("wait_for_subscribers", c.wait_for_subscribers, 0, 1000, P, "subscribers to wait for before stepping");
  t.add("start_delay", c.start_delay, 0, 3600, P, "[s] before the first step");
  t.add("max_rate", c.max_rate, 0, 1e9, P, "[Hz] steps per second at most (0: no cap)");
  t.add("connect_timeout", c.connect_timeout, 0.1, 86400, P,
        "[s] to find the simulator and for its get_task_info answer");
  t.add("step_timeout", c.step_timeout, 0.01, 86400, P, "[s] for a simulator's step or reset reply");
  t.add("linger", c.linger, 0, 3600, P, "[s] to stay up after the last episode (for late subscribers)");
  t.finish();
  return c;
}
}  // namespace

std::string describePolicyParams() {
  ParamTable table(nullptr);
  readPolicyTable(table);
  return table.describe();
}

PolicyNodeConfig loadPolicyNodeConfig(const ros::NodeHandle& pnh) {
  ParamTable table(&pnh);
  PolicyNodeConfig c = readPolicyTable(table);
  if (c.policy.empty()) throw ConfigError(paramLabel("policy") + " is required (a policy or trainer checkpoint)");
  if (c.sim_namespace.empty()) throw ConfigError(paramLabel("sim_namespace") + " is empty");
  if (c.transition_topic.empty()) throw ConfigError(paramLabel("transition_topic") + " is empty");
  if (c.info_topic.empty()) throw ConfigError(paramLabel("info_topic") + " is empty");
  if (c.transition_topic == c.info_topic)
    throw ConfigError(paramLabel("info_topic") + " and " + paramLabel("transition_topic") + " are both " +
                      c.info_topic);
  return c;
}

PolicyRos::PolicyRos(ros::NodeHandle nh, ros::NodeHandle pnh) : nh_(nh), pnh_(pnh), config_(loadPolicyNodeConfig(pnh)) {
  try {
    snap_ = readPolicy(Checkpoint::read(config_.policy));
  } catch (const std::exception& e) {
    throw ConfigError(paramLabel("policy") + ": " + e.what());
  }
  if (config_.serve) {
    serve_rng_ = Rng(config_.seed);
    actions_srv_ = pnh_.advertiseService("get_actions", &PolicyRos::onGetActions, this);
    return;
  }
  // Advertised before waiting for the simulator, so that a recorder can connect meanwhile.
  // Queue size 0 (unbounded): a slow subscriber delays delivery but never loses a step.
  transition_pub_ = nh_.advertise<gail_vr::Transition>(config_.transition_topic, 0);
  info_pub_ = nh_.advertise<gail_vr::DemonstrationInfo>(config_.info_topic, 1, true);

  RosVecEnvConfig ec;
  ec.sim_namespaces = {config_.sim_namespace};
  ec.connect_timeout = config_.connect_timeout;
  ec.step_timeout = config_.step_timeout;
  env_ = std::make_unique<RosVecEnv>(nh_, ec);
  const std::string sim = "simulator " + config_.sim_namespace;
  if (!config_.task.empty() && env_->task() != config_.task)
    throw ConfigError(paramLabel("task") + " is '" + config_.task + "' but " + sim + " runs '" + env_->task() + "'");
  if (!snap_.task.empty() && snap_.task != env_->task())
    throw ConfigError(paramLabel("policy") + ": " + config_.policy + " was trained on '" + snap_.task + "' but " + sim +
                      " runs '" + env_->task() + "'");
  if (snap_.policy.obsDim() != env_->obsDim() || snap_.policy.actDim() != env_->actDim())
    throw ConfigError(paramLabel("policy") + ": " + config_.policy + " has obs/act " +
                      std::to_string(snap_.policy.obsDim()) + "/" + std::to_string(snap_.policy.actDim()) + ", " + sim +
                      " (task " + env_->task() + ") has " + std::to_string(env_->obsDim()) + "/" +
                      std::to_string(env_->actDim()));
  if (!(env_->dt() > 0) || !std::isfinite(env_->dt()))
    throw ConfigError(sim + " reports dt = " + std::to_string(env_->dt()) + " s, expected > 0");
}

void PolicyRos::publishInfo() {
  if (info_published_) return;
  gail_vr::DemonstrationInfo info;
  info.task = env_->task();
  info.obs_dim = uint32_t(env_->obsDim());
  info.act_dim = uint32_t(env_->actDim());
  info.num_episodes = uint32_t(returns_.size());
  info.episode_returns = returns_;
  info.episode_lengths = lengths_;
  info.policy = config_.policy;
  info.deterministic = !config_.stochastic;
  info.seed = config_.seed;
  info_pub_.publish(info);
  info_published_ = true;
}

bool PolicyRos::onGetActions(gail_vr::GetActions::Request& req, gail_vr::GetActions::Response& res) {
  const size_t od = size_t(snap_.policy.obsDim()), ad = size_t(snap_.policy.actDim());
  auto refuse = [&](const std::string& why) {
    ROS_WARN("%s: ~get_actions request refused: %s", ros::this_node::getName().c_str(), why.c_str());
    return false;
  };
  if (req.obs_dim != od)
    return refuse("obs_dim " + std::to_string(req.obs_dim) + ", expected " + std::to_string(od) + " (the policy's)");
  if (req.observations.empty() || req.observations.size() % od != 0)
    return refuse("observations has " + std::to_string(req.observations.size()) +
                  " values, expected a positive multiple of obs_dim " + std::to_string(od));
  for (size_t i = 0; i < req.observations.size(); ++i)
    if (!std::isfinite(req.observations[i]))
      return refuse("observations[" + std::to_string(i) + "] (row " + std::to_string(i / od) + ", component " +
                    std::to_string(i % od) + ") is " + std::to_string(req.observations[i]) +
                    ", expected a finite value");
  const Eigen::Index B = Eigen::Index(req.observations.size() / od);
  const Eigen::Map<const Eigen::MatrixXd> obs(req.observations.data(), Eigen::Index(od), B);
  const Eigen::MatrixXd norm = snap_.obs_norm.normalize(obs);
  Eigen::MatrixXd actions;
  Eigen::VectorXd log_probs;
  if (config_.stochastic)
    snap_.policy.sample(norm, serve_rng_, actions, log_probs);
  else
    actions = snap_.policy.mean(norm);
  res.act_dim = uint32_t(ad);
  res.actions.assign(actions.data(), actions.data() + actions.size());
  ++served_;
  return true;
}

void PolicyRos::run(const std::function<bool()>& keep_going) {
  const std::string& name = ros::this_node::getName();
  if (config_.serve) {
    ROS_INFO("%s: serving the actions of %s on %s", name.c_str(), config_.policy.c_str(),
             actions_srv_.getService().c_str());
    while (ros::ok() && keep_going()) {
      ros::getGlobalCallbackQueue()->callAvailable(ros::WallDuration(0.05));
    }
    ROS_INFO("%s: answered %ld requests", name.c_str(), long(served_));
    return;
  }
  if (config_.wait_for_subscribers > 0) {
    const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(config_.connect_timeout);
    while (int(transition_pub_.getNumSubscribers()) < config_.wait_for_subscribers) {
      if (!ros::ok() || !keep_going()) return;
      if (ros::WallTime::now() > deadline)
        throw std::runtime_error(config_.transition_topic + " has " +
                                 std::to_string(transition_pub_.getNumSubscribers()) + " subscribers after " +
                                 std::to_string(config_.connect_timeout) + " s, expected " +
                                 std::to_string(config_.wait_for_subscribers) + " (~wait_for_subscribers)");
      ros::WallDuration(0.01).sleep();  // start-up only
    }
  }
  if (config_.start_delay > 0) {
    const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(config_.start_delay);
    while (ros::WallTime::now() < end) {
      if (!ros::ok() || !keep_going()) return;
      ros::WallDuration(0.01).sleep();
    }
  }

  const Eigen::VectorXd low = env_->actionLow(), high = env_->actionHigh();
  const double dt = env_->dt();
  const int N = env_->numEnvs();
  Rng rng(config_.seed);
  Eigen::MatrixXd obs, actions;
  Eigen::VectorXd log_probs;
  StepResult step;
  env_->reset(obs);
  const std::string how_long = config_.episodes == 0 ? "ever" : std::to_string(config_.episodes) + " episodes";
  ROS_INFO("%s: running %s on %s (task %s, %d env%s, dt %g s) for %s", name.c_str(), config_.policy.c_str(),
           config_.sim_namespace.c_str(), env_->task().c_str(), N, N == 1 ? "" : "s", dt, how_long.c_str());

  // Pacing on the steady wall clock (not ros::Rate: with /use_sim_time it would follow /clock).
  using Clock = std::chrono::steady_clock;
  const Clock::time_point t0 = Clock::now();
  gail_vr::Transition msg;
  uint32_t seq = 0, episode = 0, step_index = 0;
  double episode_base = config_.start_time, running_return = 0;
  while (ros::ok() && keep_going() && (config_.episodes == 0 || int(returns_.size()) < config_.episodes)) {
    if (config_.max_rate > 0)
      std::this_thread::sleep_until(t0 + std::chrono::duration_cast<Clock::duration>(
                                             std::chrono::duration<double>(double(seq) / config_.max_rate)));
    if (config_.stochastic) {
      snap_.policy.sample(snap_.obs_norm.normalize(obs), rng, actions, log_probs);
      actions = actions.cwiseMax(low.replicate(1, N)).cwiseMin(high.replicate(1, N));
    } else {
      actions = snap_.act(obs, low, high);
    }
    env_->step(actions, step);
    if (std::find(step.diverged.begin(), step.diverged.end(), 0) != step.diverged.end())
      throw std::runtime_error(config_.sim_namespace + ": env 0 diverged in episode " + std::to_string(episode) +
                               " step " + std::to_string(step_index) +
                               " (MuJoCo reset it); not publishing a broken episode");
    const double stamp = episode_base + double(step_index) * dt;
    msg.header.seq = seq++;
    msg.header.stamp = ros::Time(stamp);
    msg.episode = episode;
    msg.step = step_index;
    msg.observation.assign(obs.col(0).data(), obs.col(0).data() + obs.rows());
    msg.action.assign(actions.col(0).data(), actions.col(0).data() + actions.rows());
    msg.reward = step.reward[0];
    msg.terminated = step.terminated[0] != 0;
    msg.truncated = step.truncated[0] != 0;
    transition_pub_.publish(msg);
    running_return += step.reward[0];  // in step order, as the bag reader sums
    ++step_index;
    if (msg.terminated || msg.truncated) {
      returns_.push_back(running_return);
      lengths_.push_back(step_index);
      ROS_INFO("%s: episode %u return %.2f length %u %s", name.c_str(), episode, running_return, step_index,
               msg.terminated ? "terminated" : "truncated");
      episode_base = stamp + config_.episode_gap;
      ++episode;
      step_index = 0;
      running_return = 0;
    }
    obs = step.obs;
  }
  if (!ros::ok()) return;  // the node was shut down (rosnode kill): publishers are gone
  publishInfo();
  double mean = 0;
  for (double r : returns_) mean += r / double(returns_.size());
  ROS_INFO("%s: %zu episodes, mean return %.2f; info on %s", name.c_str(), returns_.size(),
           returns_.empty() ? 0.0 : mean, config_.info_topic.c_str());
  // Publishing is asynchronous: give the subscribers time to receive the tail of the stream.
  const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(config_.linger);
  while (ros::ok() && ros::WallTime::now() < end) ros::WallDuration(0.01).sleep();
}

}  // namespace gail_vr
