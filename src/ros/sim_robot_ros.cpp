#include "gail_vr/ros/sim_robot_ros.h"

#include <chrono>
#include <cmath>
#include <thread>

#include "gail_vr/ros/sim_conversions.h"
#include "gail_vr/sim/urdf_task.h"

namespace gail_vr {

namespace {
constexpr double kResetTimeout = 30;  // [s] for the loop to answer a ~reset
}

SimRobotRos::SimRobotRos(ros::NodeHandle nh, ros::NodeHandle pnh, const SimulatorRosConfig& config)
    : nh_(nh), pnh_(pnh), config_(config) {
  if (config_.sim.num_envs != 1)
    throw ConfigError(paramLabel("num_envs") + " is " + std::to_string(config_.sim.num_envs) + ": " +
                      paramLabel("command_topic") + " (robot mode) runs one env");
  try {
    env_ = std::make_unique<MujocoVecEnv>(config_.sim);
  } catch (const std::exception& e) {
    throw ConfigError("cannot build the simulator for ~task '" + config_.sim.task + "': " + e.what());
  }
  const TaskInfo& info = env_->info();
  for (const std::string& w : info.warnings) ROS_WARN("%s: %s", pnh_.getNamespace().c_str(), w.c_str());
  taskInfoToMsg(info, info_msg_);
  command_ = Eigen::VectorXd::Zero(info.act_dim).cwiseMax(info.action_low).cwiseMin(info.action_high);
  if (info.observation_names.empty())
    throw ConfigError(paramLabel("command_topic") + " (robot mode) needs a robot whose observation is its joints' " +
                      "positions and velocities (task urdf); task " + info.task + "'s is not");
  state_msg_.name = urdfObservationJoints(info.observation_names);
  state_pub_ = nh_.advertise<sensor_msgs::JointState>("joint_states", 100);
  command_sub_ =
      nh_.subscribe(config_.node.command_topic, 10, &SimRobotRos::onCommand, this, ros::TransportHints().tcpNoDelay());
  reset_srv_ = pnh_.advertiseService("reset", &SimRobotRos::onReset, this);
  info_srv_ = pnh_.advertiseService("get_task_info", &SimRobotRos::onGetTaskInfo, this);
  ROS_INFO("%s: robot mode: task %s, a step every %g s (dt %g s, real-time factor %g), efforts from %s, states on %s",
           pnh_.getNamespace().c_str(), info.task.c_str(), info.dt / config_.node.real_time_factor, info.dt,
           config_.node.real_time_factor, command_sub_.getTopic().c_str(), state_pub_.getTopic().c_str());
}

void SimRobotRos::onCommand(const std_msgs::Float64MultiArray::ConstPtr& msg) {
  const TaskInfo& info = env_->info();
  std::string why;
  if (msg->data.size() != size_t(info.act_dim))
    why = std::to_string(msg->data.size()) + " efforts, the robot has " + std::to_string(info.act_dim) + " actuators";
  for (size_t a = 0; why.empty() && a < msg->data.size(); ++a)
    if (!std::isfinite(msg->data[a]))
      why = "effort of " + info.actuator_names[a] + " is " + std::to_string(msg->data[a]);
  std::lock_guard<std::mutex> lock(mutex_);
  if (!why.empty()) {
    ++refused_;
    ROS_WARN_THROTTLE(1, "%s: command on %s refused (%lld so far): %s; the previous command stays",
                      pnh_.getNamespace().c_str(), command_sub_.getTopic().c_str(), (long long)refused_, why.c_str());
    return;
  }
  command_ = Eigen::Map<const Eigen::VectorXd>(msg->data.data(), info.act_dim)
                 .cwiseMax(info.action_low)
                 .cwiseMin(info.action_high);
}

bool SimRobotRos::onReset(gail_vr::Reset::Request& req, gail_vr::Reset::Response& res) {
  std::future<Eigen::VectorXd> reply;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (reset_) {
      ROS_WARN("%s: ~reset refused: another reset is pending", pnh_.getNamespace().c_str());
      return false;
    }
    reset_.emplace();
    reset_->reseed = req.reseed;
    reset_->seed = req.seed;
    reply = reset_->reply.get_future();
  }
  if (reply.wait_for(std::chrono::duration<double>(kResetTimeout)) != std::future_status::ready) return false;
  resetToMsg(reply.get(), 0, res.batch);
  res.batch.header.stamp = ros::Time::now();
  return true;
}

bool SimRobotRos::onGetTaskInfo(gail_vr::GetTaskInfo::Request&, gail_vr::GetTaskInfo::Response& res) {
  res = info_msg_;
  return true;
}

void SimRobotRos::publishState(const Eigen::VectorXd& obs) {
  const size_t n = state_msg_.name.size();
  state_msg_.position.assign(obs.data(), obs.data() + n);
  state_msg_.velocity.assign(obs.data() + n, obs.data() + 2 * n);
  state_msg_.header.stamp = ros::Time::now();
  state_pub_.publish(state_msg_);
}

void SimRobotRos::run() {
  ros::AsyncSpinner spinner(1);
  spinner.start();
  using Clock = std::chrono::steady_clock;
  const auto period = std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>(env_->info().dt / config_.node.real_time_factor));
  Eigen::MatrixXd obs, action(env_->actDim(), 1);
  StepResult step;
  env_->reset(obs);
  publishState(obs.col(0));
  auto next = Clock::now() + period;
  while (ros::ok()) {
    std::this_thread::sleep_until(next);
    next += period;
    std::optional<ResetRequest> reset;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      action.col(0) = command_;
      reset.swap(reset_);
    }
    if (reset) {
      if (reset->reseed) env_->env(0).rng() = Rng(envSeed(reset->seed, 0));
      env_->reset(obs);
      publishState(obs.col(0));
      reset->reply.set_value(obs.col(0));
      continue;
    }
    env_->step(action, step);
    if (!step.diverged.empty()) ROS_WARN("%s: the simulation diverged and was reset", pnh_.getNamespace().c_str());
    publishState(step.obs.col(0));
    if (Clock::now() > next) next = Clock::now();  // fell behind: no burst of catch-up steps
  }
  spinner.stop();
}

}  // namespace gail_vr
