#include "gail_vr/ros/simulator_ros.h"

#include <ros/package.h>
#include <rosgraph_msgs/Clock.h>

#include <algorithm>
#include <chrono>
#include <climits>
#include <cmath>
#include <fstream>
#include <sstream>

#include "gail_vr/ros/param_table.h"
#include "gail_vr/ros/sim_conversions.h"
#include "gail_vr/ros/sim_params.h"

namespace gail_vr {

namespace {

// Wakes run()'s loop for a request queued from another thread.
class WakeUp : public ros::CallbackInterface {
public:
  CallResult call() override { return Success; }
};

constexpr double kResetTimeout = 30;  // [s] a ~reset call fails if the loop does not answer within this
constexpr size_t kMaxSpare = 8;

}  // namespace

namespace {
constexpr ParamRole L = ParamRole::Learning, P = ParamRole::Plumbing;

// The sim node's table; with pnh null it only declares (--help).
SimulatorRosConfig readSimulatorTable(ParamTable& t, const ros::NodeHandle* pnh, const std::string& model_dir) {
  SimulatorRosConfig c;
  SimConfig& s = c.sim;
  s.model_dir = model_dir;
  t.add("task", s.task, L, "the task: one of the shipped models, or urdf (then ~model is the URDF)");
  t.add("model_dir", s.model_dir, P, "where the shipped models are");
  t.add("num_envs", s.num_envs, 1, 4096, P, "environments stepped in lock-step");
  t.add("seed", s.seed, L, "seed of the reset noise");
  t.add("max_episode_steps", s.max_episode_steps, 0, INT_MAX, L, "episode limit (0: the task's own)");
  t.add("num_threads", s.num_threads, 1, 256, P, "stepping threads");
  addSimModelParams(t, s, pnh);
  SimNodeOptions& n = c.node;
  t.add("visualize", n.visualize, P, "publish joint_states, tf and markers of env 0");
  t.add("visualize_every", n.visualize_every, 1, INT_MAX, P, "visualize every k env steps");
  t.add("publish_clock", n.publish_clock, P, "publish /clock (simulated time of env 0)");
  t.add("max_rate", n.max_rate, 0, 1e6, P, "[Hz] visualizations per second at most while stepping (0: no cap)");
  t.add("idle_rate", n.idle_rate, 0, 10, P, "[Hz] visualizations while idle");
  t.add("frame_prefix", n.frame_prefix, P, "prefix of the tf frames");
  t.addName("command_topic", n.command_topic, P,
            "robot mode: step one env in real time with the efforts on this topic (std_msgs/Float64MultiArray)");
  t.add("real_time_factor", n.real_time_factor, 1e-3, 1e3, P, "robot mode: simulated seconds per wall second");
  t.finish();
  return c;
}
}  // namespace

std::string describeSimulatorParams() {
  ParamTable table(nullptr);
  readSimulatorTable(table, nullptr, "");
  return table.describe();
}

SimulatorRosConfig loadSimulatorRosConfig(const ros::NodeHandle& pnh, const std::string& model_dir) {
  ParamTable table(&pnh);
  SimulatorRosConfig c = readSimulatorTable(table, &pnh, model_dir);
  checkSimModel(c.sim);
  return c;
}

std::string SimulatorRos::defaultModelDir() {
  const std::string p = ros::package::getPath("gail_vr");
  return p.empty() ? std::string() : p + "/models";
}

SimulatorRos::SimulatorRos(ros::NodeHandle nh, ros::NodeHandle pnh, const std::string& model_dir)
    : nh_(nh), pnh_(pnh), config_(loadSimulatorRosConfig(pnh, model_dir)) {
  try {
    env_ = std::make_unique<MujocoVecEnv>(config_.sim);
  } catch (const std::exception& e) {
    const std::string model = config_.sim.model.empty() ? "the task's own model" : "~model '" + config_.sim.model + "'";
    throw ConfigError("cannot build the simulator for ~task '" + config_.sim.task + "' from " + model + ": " +
                      e.what());
  }
  const TaskInfo& info = env_->info();
  for (const std::string& w : info.warnings) ROS_WARN("%s: %s", pnh_.getNamespace().c_str(), w.c_str());
  taskInfoToMsg(info, info_msg_);
  obs_.resize(info.obs_dim, info.num_envs);

  step_pub_ = pnh_.advertise<gail_vr::StepBatch>("step", 16);
  ros::SubscribeOptions so = ros::SubscribeOptions::create<gail_vr::ActionBatch>(
      "action", 64, [this](const gail_vr::ActionBatch::ConstPtr& m) { onAction(m); }, ros::VoidPtr(), &step_queue_);
  so.transport_hints = ros::TransportHints().tcpNoDelay();
  action_sub_ = pnh_.subscribe(so);
  reset_srv_ = pnh_.advertiseService("reset", &SimulatorRos::onReset, this);
  info_srv_ = pnh_.advertiseService("get_task_info", &SimulatorRos::onGetTaskInfo, this);
  if (config_.node.publish_clock) clock_pub_ = nh_.advertise<rosgraph_msgs::Clock>("/clock", 10);
  if (config_.node.visualize)
    viz_ = std::make_unique<SimVisualizer>(nh_, pnh_, env_->model(), config_.node.frame_prefix);

  ++ticks_;
  publishSideOutputs(true);  // the model pose before the first reset, and the first clock tick
  const std::string viz = config_.node.visualize
                              ? "every " + std::to_string(config_.node.visualize_every) + " steps (at most " +
                                    std::to_string(int(config_.node.max_rate)) + " Hz; at rest " +
                                    std::to_string(int(config_.node.idle_rate)) + " Hz)"
                              : "off";
  ROS_INFO(
      "%s: task %s, %d envs (obs %d, act %d, dt %g s, episodes of %d steps), seed %llu, %d threads, model %s; "
      "visualization %s, clock %s",
      pnh_.getNamespace().c_str(), info.task.c_str(), info.num_envs, info.obs_dim, info.act_dim, info.dt,
      info.max_episode_steps, static_cast<unsigned long long>(config_.sim.seed), config_.sim.num_threads,
      info.model_path.c_str(), viz.c_str(), config_.node.publish_clock ? "on" : "off");
  if (!info.observation_names.empty()) {
    std::string obs;
    for (const std::string& n : info.observation_names) obs += (obs.empty() ? "" : ", ") + n;
    std::ostringstream act;
    for (int a = 0; a < info.act_dim; ++a)
      act << (a ? ", " : "") << info.actuator_names[size_t(a)] << " [" << info.action_low[a] << ", "
          << info.action_high[a] << "]";
    ROS_INFO("%s: observation [%s]; action [%s]", pnh_.getNamespace().c_str(), obs.c_str(), act.str().c_str());
  }
}

SimulatorRos::~SimulatorRos() {
  failPendingResets("the simulator is shutting down");
  action_sub_.shutdown();
  reset_srv_.shutdown();
  info_srv_.shutdown();
}

void SimulatorRos::run() {
  ros::AsyncSpinner spinner(1);  // the services; ~action has its own queue, served below
  spinner.start();
  while (ros::ok()) {
    // Blocks on a condition variable until a callback is queued: no polling in the lock-step path.
    step_queue_.callAvailable(ros::WallDuration(0.1));
    processRequests();
    // The robot stays visible at rest (rviz, `rostopic echo /joint_states`), and the last state
    // of a burst of steps is shown once max_rate allows it. With publish_clock the stamp would
    // repeat while idle (tf refuses repeated data), so then only stepping posts.
    if (viz_) {
      const bool idle = config_.node.idle_rate > 0 && !config_.node.publish_clock &&
                        secondsSinceVisualization() * config_.node.idle_rate >= 1.0;
      if (idle || (viz_due_ && maxRateAllows())) postVisualization();
    }
  }
  failPendingResets("the simulator is shutting down");
  spinner.stop();
}

// Runs on the loop thread (step_queue_), so reading env_'s dimensions here is race-free.
void SimulatorRos::onAction(const gail_vr::ActionBatch::ConstPtr& msg) {
  Request r;
  r.kind = Request::kStep;
  r.session = msg->session;
  r.seq = msg->seq;
  r.first_env = int(std::min<uint32_t>(msg->first_env, INT_MAX));
  r.num_envs = int(std::min<uint32_t>(msg->num_envs, INT_MAX));
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!spare_.empty()) {
      r.actions = std::move(spare_.back());
      spare_.pop_back();
    }
  }
  r.problem = actionsFromMsg(*msg, env_->numEnvs(), env_->actDim(), r.actions);
  if (r.problem.empty()) r.problem = env_->checkActions(r.first_env, r.actions);
  std::lock_guard<std::mutex> lock(mutex_);
  requests_.push_back(std::move(r));
}

bool SimulatorRos::onReset(gail_vr::Reset::Request& req, gail_vr::Reset::Response& res) {
  auto reply = std::make_shared<std::promise<gail_vr::StepBatch>>();
  std::future<gail_vr::StepBatch> done = reply->get_future();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (stopping_) return false;
    Request r;
    r.kind = Request::kReset;
    r.reseed = req.reseed;
    r.seed = req.seed;
    r.reply = reply;
    requests_.push_back(std::move(r));
  }
  step_queue_.addCallback(boost::make_shared<WakeUp>());
  if (done.wait_for(std::chrono::duration<double>(kResetTimeout)) != std::future_status::ready) {
    ROS_ERROR("%s: ~reset: the simulation loop did not answer within %g s", pnh_.getNamespace().c_str(), kResetTimeout);
    return false;
  }
  try {
    res.batch = done.get();
  } catch (const std::exception& e) {
    ROS_ERROR("%s: ~reset failed: %s", pnh_.getNamespace().c_str(), e.what());
    return false;
  }
  return true;
}

bool SimulatorRos::onGetTaskInfo(gail_vr::GetTaskInfo::Request&, gail_vr::GetTaskInfo::Response& res) {
  res = info_msg_;
  return true;
}

void SimulatorRos::processRequests() {
  for (;;) {
    Request r;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (requests_.empty()) return;
      r = std::move(requests_.front());
      requests_.pop_front();
    }
    if (r.kind == Request::kStep)
      doStep(r);
    else
      doReset(r);
    if (r.actions.size() > 0) {
      std::lock_guard<std::mutex> lock(mutex_);
      if (spare_.size() < kMaxSpare) spare_.push_back(std::move(r.actions));
    }
  }
}

void SimulatorRos::doStep(Request& r) {
  if (!ready_)
    return reject(r, "no episode is running: call ~reset first (after the node starts or a simulation failure)");
  if (!r.problem.empty()) return reject(r, r.problem);
  if (r.session != session_)
    return reject(r, "session " + std::to_string(r.session) + " is not the simulator's current one: another client " +
                         "has reset it since (or the batch is not from a client of this node); call ~reset");
  if (r.seq != expected_seq_)
    return reject(r, "seq " + std::to_string(r.seq) +
                         (r.seq < expected_seq_ ? " is stale or a duplicate" : " skips ahead") + ": expected " +
                         std::to_string(expected_seq_) + " (the previous seq + 1)");
  try {
    env_->stepRange(r.first_env, r.actions, batch_);
  } catch (const std::exception& e) {
    ready_ = false;  // the envs may be half-stepped: only a reset defines their state again
    ROS_ERROR("%s: simulation failed at ActionBatch seq %llu: %s", pnh_.getNamespace().c_str(),
              static_cast<unsigned long long>(r.seq), e.what());
    return reject(r, std::string("simulation failed, call ~reset: ") + e.what());
  }
  expected_seq_ = r.seq + 1;
  ++ticks_;
  stepBatchToMsg(batch_, session_, r.seq, r.first_env, msg_);
  msg_.header.stamp = stamp();
  step_pub_.publish(msg_);
  if (!batch_.diverged.empty())
    ROS_WARN_THROTTLE(5.0, "%s: %zu env(s) diverged at seq %llu (first: env %d) and were reset; %lld in total",
                      pnh_.getNamespace().c_str(), batch_.diverged.size(), static_cast<unsigned long long>(r.seq),
                      r.first_env + batch_.diverged.front(), static_cast<long long>(env_->divergedCount()));
  publishSideOutputs(false);
}

void SimulatorRos::doReset(Request& r) {
  try {
    if (r.reseed)  // env e's stream restarts from (seed, e), as in a node started with that seed
      for (int e = 0; e < env_->numEnvs(); ++e) env_->env(e).rng() = Rng(envSeed(r.seed, e));
    env_->reset(obs_);
  } catch (const std::exception& e) {
    ready_ = false;
    r.reply->set_exception(std::make_exception_ptr(std::runtime_error(std::string("reset failed: ") + e.what())));
    return;
  }
  ready_ = true;
  expected_seq_ = 1;
  // A nonce, never 0 (no session) and never the previous one: a client whose session another
  // client's reset replaced is refused instead of stepping envs it no longer owns.
  const uint64_t previous = session_;
  do session_ = (uint64_t(session_rng_()) << 32) ^ session_rng_();
  while (session_ == 0 || session_ == previous);
  ++ticks_;
  resetToMsg(obs_, session_, msg_);
  msg_.header.stamp = stamp();
  r.reply->set_value(msg_);
  publishSideOutputs(true);
}

void SimulatorRos::reject(const Request& r, const std::string& reason) {
  const uint64_t seq = r.seq;
  ++rejected_;
  // Every one of the first rejections is logged; a client stuck sending bad batches is throttled.
  if (rejected_ <= 20)
    ROS_WARN("%s: rejected ActionBatch seq %llu: %s", pnh_.getNamespace().c_str(), static_cast<unsigned long long>(seq),
             reason.c_str());
  else
    ROS_WARN_THROTTLE(5.0, "%s: rejected ActionBatch seq %llu: %s (%lld rejected since start)",
                      pnh_.getNamespace().c_str(), static_cast<unsigned long long>(seq), reason.c_str(),
                      static_cast<long long>(rejected_));
  errorToMsg(r.session, seq, reason, r.first_env, r.num_envs, env_->obsDim(), msg_);
  msg_.header.stamp = stamp();
  step_pub_.publish(msg_);
}

void SimulatorRos::publishSideOutputs(bool force_visualization) {
  if (config_.node.publish_clock) {
    rosgraph_msgs::Clock c;
    c.clock = stamp();
    clock_pub_.publish(c);
  }
  if (viz_ && (force_visualization || --viz_countdown_ <= 0)) {
    if (force_visualization || maxRateAllows())
      postVisualization();
    else
      viz_due_ = true;  // the loop posts the then latest state
  }
}

double SimulatorRos::secondsSinceVisualization() const { return (ros::WallTime::now() - last_viz_).toSec(); }

bool SimulatorRos::maxRateAllows() const {
  return config_.node.max_rate <= 0 || secondsSinceVisualization() * config_.node.max_rate >= 1.0;
}

void SimulatorRos::postVisualization() {
  viz_countdown_ = config_.node.visualize_every;
  viz_due_ = false;
  last_viz_ = ros::WallTime::now();
  viz_->post(env_->env(0).data(), stamp());
}

ros::Time SimulatorRos::stamp() const {
  // The clock advances by dt per env-0 step and per reset, so it never goes back (rviz clears
  // its tf buffer when time jumps backwards) and never repeats a stamp.
  return config_.node.publish_clock ? ros::Time(double(ticks_) * env_->info().dt) : ros::Time::now();
}

void SimulatorRos::failPendingResets(const std::string& why) {
  std::lock_guard<std::mutex> lock(mutex_);
  stopping_ = true;
  for (Request& r : requests_)
    if (r.kind == Request::kReset) r.reply->set_exception(std::make_exception_ptr(std::runtime_error(why)));
  requests_.clear();
}

}  // namespace gail_vr
