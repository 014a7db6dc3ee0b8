#include "gail_vr/ros/controller_ros.h"

#include <diagnostic_msgs/DiagnosticArray.h>
#include <ros/master.h>
#include <std_msgs/Float64MultiArray.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "gail_vr/ros/param_table.h"
#include "gail_vr/sim/urdf_task.h"
#include "gail_vr/tools/policy_task.h"

namespace gail_vr {

namespace {
constexpr ParamRole P = ParamRole::Plumbing;

CommandFormat parseCommandFormat(const std::string& s) {
  if (s == "float64_multi_array") return CommandFormat::Float64MultiArray;
  if (s == "joint_state") return CommandFormat::JointState;
  throw std::invalid_argument("unknown command format '" + s + "' (float64_multi_array | joint_state)");
}
std::string commandFormatName(CommandFormat f) {
  return f == CommandFormat::JointState ? "joint_state" : "float64_multi_array";
}
TimeoutAction parseTimeoutAction(const std::string& s) {
  if (s == "zero") return TimeoutAction::Zero;
  if (s == "hold") return TimeoutAction::Hold;
  throw std::invalid_argument("unknown timeout action '" + s + "' (zero | hold)");
}
std::string timeoutActionName(TimeoutAction a) { return a == TimeoutAction::Hold ? "hold" : "zero"; }

ControllerConfig readControllerTable(ParamTable& t) {
  ControllerConfig c;
  t.add("policy", c.policy, P, "the policy or trainer checkpoint, trained with task urdf (required)");
  t.add("model", c.model, P, "the robot's URDF, the one the policy was trained on (required)");
  t.add("default_effort", c.default_effort, 0, 1e9, P, "effort of URDF joints without a limit, as in training");
  t.addName("state_topic", c.state_topic, P, "the robot's sensor_msgs/JointState");
  t.addName("command_topic", c.command_topic, P, "where the effort commands go");
  t.addChoice("command_format", c.command_format, parseCommandFormat, commandFormatName,
              "float64_multi_array | joint_state", P, "the command's message type");
  t.add("rate", c.rate, 0, 1e5, P, "[Hz] commands per second (0: 1 / dt)");
  t.add("state_timeout", c.state_timeout, 0, 3600, P, "[s] watchdog: newest state older than this (0: 3 x dt)");
  t.addChoice("on_timeout", c.on_timeout, parseTimeoutAction, timeoutActionName, "zero | hold", P,
              "the command while the watchdog has fired");
  t.add("start_enabled", c.start_enabled, P, "run the policy from the start, without ~enable");
  t.add("max_stamp_lead", c.max_stamp_lead, 0, 3600, P, "[s] a state stamped later than now + this is refused");
  t.finish();
  return c;
}

std::string joinNames(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}
}  // namespace

std::string describeControllerParams() {
  ParamTable table(nullptr);
  readControllerTable(table);
  return table.describe();
}

ControllerConfig loadControllerConfig(const ros::NodeHandle& pnh) {
  ParamTable table(&pnh);
  ControllerConfig c = readControllerTable(table);
  if (c.policy.empty()) throw ConfigError(paramLabel("policy") + " is required (a policy or trainer checkpoint)");
  if (c.model.empty()) throw ConfigError(paramLabel("model") + " is required (the robot's URDF)");
  if (c.state_topic.empty()) throw ConfigError(paramLabel("state_topic") + " is empty");
  if (c.command_topic.empty()) throw ConfigError(paramLabel("command_topic") + " is empty");
  return c;
}

ControllerRos::ControllerRos(ros::NodeHandle nh, ros::NodeHandle pnh)
    : nh_(nh), pnh_(pnh), config_(loadControllerConfig(pnh)) {
  try {
    snap_ = readPolicy(Checkpoint::read(config_.policy));
  } catch (const std::exception& e) {
    throw ConfigError(paramLabel("policy") + ": " + e.what());
  }
  if (!snap_.task.empty() && snap_.task != "urdf")
    throw ConfigError(paramLabel("policy") + ": " + config_.policy + " was trained on task '" + snap_.task +
                      "', whose observation is not a robot's joint states: the controller runs policies of task urdf");
  TaskInfo info;
  try {
    SimConfig sim = toolSimConfig("urdf", config_.model, "", 0, config_.default_effort);
    info = makePolicyTask(snap_, config_.policy, sim).env->info();
  } catch (const std::exception& e) {
    throw ConfigError(paramLabel("model") + ": " + e.what());
  }
  low_ = info.action_low;
  high_ = info.action_high;
  dt_ = info.dt;
  actuated_ = info.actuator_names;
  joints_ = urdfObservationJoints(info.observation_names);
  if (config_.rate == 0) config_.rate = 1.0 / dt_;
  if (config_.state_timeout == 0) config_.state_timeout = 3 * dt_;
  enabled_ = config_.start_enabled;
  checkCommandTopic();

  if (config_.command_format == CommandFormat::JointState)
    command_pub_ = nh_.advertise<sensor_msgs::JointState>(config_.command_topic, 10);
  else
    command_pub_ = nh_.advertise<std_msgs::Float64MultiArray>(config_.command_topic, 10);
  diag_pub_ = nh_.advertise<diagnostic_msgs::DiagnosticArray>("/diagnostics", 10);
  state_sub_ =
      nh_.subscribe(config_.state_topic, 10, &ControllerRos::onState, this, ros::TransportHints().tcpNoDelay());
  enable_srv_ = pnh_.advertiseService("enable", &ControllerRos::onEnable, this);

  std::ostringstream range;
  for (size_t a = 0; a < actuated_.size(); ++a)
    range << (a ? ", " : "") << actuated_[a] << " [" << low_[Eigen::Index(a)] << ", " << high_[Eigen::Index(a)] << "]";
  ROS_INFO("%s: policy %s on %s: states %s (joints %s), commands %s (%s: %s) at %.1f Hz, watchdog %.3f s (%s), %s",
           ros::this_node::getName().c_str(), config_.policy.c_str(), config_.model.c_str(),
           config_.state_topic.c_str(), joinNames(joints_).c_str(), config_.command_topic.c_str(),
           commandFormatName(config_.command_format).c_str(), range.str().c_str(), config_.rate, config_.state_timeout,
           timeoutActionName(config_.on_timeout).c_str(),
           enabled_ ? "enabled" : "disabled: zero effort until ~enable is called with true");
}

void ControllerRos::checkCommandTopic() const {
  const std::string topic = ros::names::resolve(config_.command_topic);
  const std::string type =
      config_.command_format == CommandFormat::JointState ? "sensor_msgs/JointState" : "std_msgs/Float64MultiArray";
  ros::master::V_TopicInfo topics;
  if (!ros::master::getTopics(topics)) return;  // the master answers the subscription anyway
  for (const ros::master::TopicInfo& t : topics)
    if (t.name == topic && t.datatype != type)
      throw ConfigError(paramLabel("command_topic") + ": " + topic + " is already advertised as " + t.datatype +
                        ", the command is a " + type + " (" + paramLabel("command_format") + " " +
                        commandFormatName(config_.command_format) + ")");
}

std::string ControllerRos::readState(const sensor_msgs::JointState& msg, Eigen::VectorXd& obs) {
  const size_t n = msg.name.size();
  if (msg.position.size() != n || msg.velocity.size() != n)
    return std::to_string(n) + " names but " + std::to_string(msg.position.size()) + " positions and " +
           std::to_string(msg.velocity.size()) + " velocities (the policy needs a position and a velocity per joint)";
  // Each policy joint's place in the message: a linear search, a robot has a few dozen joints.
  const size_t nj = joints_.size();
  std::vector<std::string> missing;
  index_.resize(nj);
  for (size_t j = 0; j < nj; ++j) {
    index_[j] = size_t(std::find(msg.name.begin(), msg.name.end(), joints_[j]) - msg.name.begin());
    if (index_[j] == n) missing.push_back(joints_[j]);
  }
  // The message's other joints: named when a joint is missing, and once when the state is accepted.
  auto others = [&] {
    std::vector<std::string> extra;
    for (const std::string& name : msg.name)
      if (std::find(joints_.begin(), joints_.end(), name) == joints_.end()) extra.push_back(name);
    return extra;
  };
  if (!missing.empty()) {
    const std::vector<std::string> extra = others();
    return "joint" + std::string(missing.size() > 1 ? "s " : " ") + joinNames(missing) +
           " of the policy missing (the state has " +
           (extra.empty() ? "no other joints" : joinNames(extra) + " instead") + ": a policy of another robot?)";
  }
  obs.resize(Eigen::Index(2 * nj));
  for (size_t j = 0; j < nj; ++j) {
    const size_t i = index_[j];
    obs[Eigen::Index(j)] = msg.position[i];
    obs[Eigen::Index(nj + j)] = msg.velocity[i];
    if (!std::isfinite(msg.position[i]) || !std::isfinite(msg.velocity[i]))
      return "joint " + joints_[j] + " has " + (std::isfinite(msg.position[i]) ? "velocity " : "position ") +
             std::to_string(std::isfinite(msg.position[i]) ? msg.velocity[i] : msg.position[i]);
  }
  if (!extra_reported_) {
    const std::vector<std::string> extra = others();
    if (!extra.empty())
      ROS_INFO("%s: the states' joints %s are not the policy's: ignored", ros::this_node::getName().c_str(),
               joinNames(extra).c_str());
    extra_reported_ = true;
  }
  return "";
}

void ControllerRos::onState(const sensor_msgs::JointState::ConstPtr& msg) {
  const ros::Time now = ros::Time::now();
  std::lock_guard<std::mutex> lock(mutex_);
  Eigen::VectorXd obs;
  std::string why;
  if (msg->header.stamp.isZero())
    why = "no header stamp (the watchdog and the latency need the time the state was measured)";
  else if (msg->header.stamp > now + ros::Duration(config_.max_stamp_lead))
    why = "stamp " + std::to_string(msg->header.stamp.toSec()) + " is " +
          std::to_string((msg->header.stamp - now).toSec()) + " s in the future";
  else if (!last_stamp_.isZero() && msg->header.stamp <= last_stamp_)
    why = "stamp " + std::to_string(msg->header.stamp.toSec()) + " is not after the previous state's " +
          std::to_string(last_stamp_.toSec());
  else
    why = readState(*msg, obs);
  if (!why.empty()) {
    ++refused_;
    if (why != last_refusal_)  // each new reason once, a repeated one once a second
      ROS_WARN("%s: state %u on %s refused: %s", ros::this_node::getName().c_str(), msg->header.seq,
               config_.state_topic.c_str(), why.c_str());
    else
      ROS_WARN_THROTTLE(1, "%s: state %u on %s refused: %s", ros::this_node::getName().c_str(), msg->header.seq,
                        config_.state_topic.c_str(), why.c_str());
    last_refusal_ = why;
    return;
  }
  last_stamp_ = msg->header.stamp;
  newest_.obs = std::move(obs);
  newest_.stamp = msg->header.stamp;
  ++newest_.count;
}

bool ControllerRos::onEnable(std_srvs::SetBool::Request& req, std_srvs::SetBool::Response& res) {
  enabled_ = bool(req.data);
  res.success = true;
  res.message = req.data ? "enabled: policy commands" : "disabled: zero effort";
  ROS_INFO("%s: %s", ros::this_node::getName().c_str(), res.message.c_str());
  return true;
}

void ControllerRos::publish(const Eigen::VectorXd& effort, const ros::Time& stamp) {
  if (config_.command_format == CommandFormat::JointState) {
    sensor_msgs::JointState msg;
    msg.header.stamp = stamp;
    msg.name = actuated_;
    msg.effort.assign(effort.data(), effort.data() + effort.size());
    command_pub_.publish(msg);
  } else {
    std_msgs::Float64MultiArray msg;
    msg.layout.dim.resize(1);
    msg.layout.dim[0].label = "effort";
    msg.layout.dim[0].size = uint32_t(effort.size());
    msg.layout.dim[0].stride = uint32_t(effort.size());
    msg.data.assign(effort.data(), effort.data() + effort.size());
    command_pub_.publish(msg);
  }
  ++period_.commands;
}

void ControllerRos::publishDiagnostics(double seconds, const std::string& mode) {
  diagnostic_msgs::DiagnosticArray diag;
  diag.header.stamp = ros::Time::now();
  diagnostic_msgs::DiagnosticStatus st;
  st.name = "gail_vr controller " + ros::this_node::getName();
  st.hardware_id = config_.model;
  st.level = mode == "policy" || mode == "disabled" ? st.OK : st.WARN;  // the watchdog, or no state yet
  st.message = mode;
  auto kv = [&st](const std::string& k, const std::string& v) {
    diagnostic_msgs::KeyValue p;
    p.key = k;
    p.value = v;
    st.values.push_back(p);
  };
  int64_t refused;
  uint64_t received;
  std::string last_refusal;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    refused = refused_;
    received = newest_.count;
    last_refusal = last_refusal_;
  }
  kv("rate_hz", std::to_string(period_.commands / seconds));
  kv("latency_mean_ms", std::to_string(period_.latencies ? 1e3 * period_.latency_sum / period_.latencies : 0.0));
  kv("latency_max_ms", std::to_string(1e3 * period_.latency_max));
  kv("states_received", std::to_string(received));
  kv("states_refused", std::to_string(refused));
  kv("last_refusal", last_refusal);
  kv("watchdog_timeouts", std::to_string(timeouts_));
  kv("enabled", enabled_ ? "true" : "false");
  diag.status.push_back(st);
  diag_pub_.publish(diag);
  period_ = Period{};
}

void ControllerRos::run(const std::function<bool()>& keep_going) {
  using Clock = std::chrono::steady_clock;
  const auto period = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / config_.rate));
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(low_.size()).cwiseMax(low_).cwiseMin(high_);
  Eigen::VectorXd policy_command = zero;  // the last one computed (hold)
  uint64_t computed_from = 0;             // newest_.count of policy_command
  ros::Time command_stamp;                // the stamp of its state
  bool timed_out = false;
  std::string mode;
  auto next = Clock::now();
  auto last_report = next;
  while (ros::ok() && keep_going()) {
    State state;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (newest_.count != computed_from) state = newest_;
    }
    const ros::Time now = ros::Time::now();
    if (state.count) {
      Eigen::VectorXd a = snap_.act(state.obs, low_, high_).col(0);
      policy_command = a.allFinite() ? a : zero;  // act() clips; a non-finite output is never sent
      if (!a.allFinite())
        ROS_ERROR_THROTTLE(1, "%s: the policy gave a non-finite action: zero effort",
                           ros::this_node::getName().c_str());
      computed_from = state.count;
      command_stamp = state.stamp;
    }
    const bool fresh = computed_from && (now - command_stamp).toSec() <= config_.state_timeout;
    if (computed_from && !fresh && !timed_out) {
      ++timeouts_;
      ROS_WARN("%s: the newest state on %s is %.3f s old (~state_timeout %.3f s): %s",
               ros::this_node::getName().c_str(), config_.state_topic.c_str(), (now - command_stamp).toSec(),
               config_.state_timeout,
               config_.on_timeout == TimeoutAction::Hold ? "holding the last command" : "zero effort");
    } else if (fresh && timed_out) {
      ROS_INFO("%s: states again on %s", ros::this_node::getName().c_str(), config_.state_topic.c_str());
    }
    timed_out = computed_from && !fresh;
    if (!enabled_) {
      mode = "disabled";
      publish(zero, now);
    } else if (!computed_from) {
      mode = "waiting for the first state";
      publish(zero, now);
    } else if (timed_out) {
      mode = "watchdog: no fresh state";
      publish(config_.on_timeout == TimeoutAction::Hold ? policy_command : zero, command_stamp);
    } else {
      mode = "policy";
      publish(policy_command, command_stamp);
      if (state.count) {  // the latency of a command from a new state
        const double latency = (ros::Time::now() - command_stamp).toSec();
        period_.latency_sum += latency;
        period_.latency_max = std::max(period_.latency_max, latency);
        ++period_.latencies;
      }
    }
    next += period;
    const auto wake = Clock::now();
    if (wake - last_report >= std::chrono::seconds(1)) {
      publishDiagnostics(std::chrono::duration<double>(wake - last_report).count(), mode);
      last_report = wake;
    }
    if (next < wake) next = wake;  // fell behind: the rate resumes from now, no burst
    std::this_thread::sleep_until(next);
  }
  publish(zero, ros::Time::now());  // a controller that stops leaves the robot without effort
}

}  // namespace gail_vr
