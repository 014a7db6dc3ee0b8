#pragma once
// SimRobotRos: sim_node's robot mode (~command_topic set): one MuJoCo env stepped in real time as
// a robot is, for a controller (controller_node) to close the loop on before the real robot.
// Names relative to the private handle unless absolute:
//   ~command_topic     sub  std_msgs/Float64MultiArray, one effort per actuator (the order of
//                           ~get_task_info's actuator_names), as ros_control's
//                           JointGroupEffortController takes it. The newest command is applied
//                           at every step until another arrives (zero before the first), clipped
//                           to the control range; one of the wrong size or non-finite is refused
//                           with a warning naming it and the previous command stays.
//   ~real_time_factor  param  simulated seconds per wall second (default 1): a step every dt / factor
//   joint_states       pub  sensor_msgs/JointState of every joint after every step (and after a
//                           reset): names, positions and velocities in the observation's order,
//                           stamped with the wall time of the publication
//   ~reset             srv  gail_vr/Reset: a new episode from the reset distribution (optionally
//                           reseeded); the reply holds its first observation, also published
//   ~get_task_info     srv  gail_vr/GetTaskInfo, as in lock-step mode
// An episode that ends (the time limit ~max_episode_steps, or a termination) starts the next at
// once, as MujocoVecEnv does. The tf frames and markers of lock-step mode are not published:
// robot_state_publisher gives tf from joint_states and the URDF.
//
// Threads: the command callback and the services (an AsyncSpinner thread) validate and hand over;
// run()'s loop steps, resets and publishes.
#include <ros/ros.h>
#include <sensor_msgs/JointState.h>
#include <std_msgs/Float64MultiArray.h>

#include <Eigen/Core>

#include <future>
#include <memory>
#include <mutex>
#include <optional>

#include "gail_vr/ros/msgs.h"
#include "gail_vr/ros/simulator_ros.h"

namespace gail_vr {

class SimRobotRos {
public:
  // Throws ConfigError for more than one env or a model that does not load.
  SimRobotRos(ros::NodeHandle nh, ros::NodeHandle pnh, const SimulatorRosConfig& config);

  // Steps in real time until ros::ok() turns false.
  void run();

private:
  struct ResetRequest {
    bool reseed = false;
    uint64_t seed = 0;
    std::promise<Eigen::VectorXd> reply;
  };

  void onCommand(const std_msgs::Float64MultiArray::ConstPtr& msg);
  bool onReset(gail_vr::Reset::Request& req, gail_vr::Reset::Response& res);
  bool onGetTaskInfo(gail_vr::GetTaskInfo::Request& req, gail_vr::GetTaskInfo::Response& res);
  void publishState(const Eigen::VectorXd& obs);

  ros::NodeHandle nh_, pnh_;
  SimulatorRosConfig config_;
  std::unique_ptr<MujocoVecEnv> env_;
  gail_vr::GetTaskInfo::Response info_msg_;
  ros::Subscriber command_sub_;
  ros::Publisher state_pub_;
  ros::ServiceServer reset_srv_, info_srv_;
  sensor_msgs::JointState state_msg_;

  std::mutex mutex_;  // guards command_ and reset_
  Eigen::VectorXd command_;
  std::optional<ResetRequest> reset_;
  int64_t refused_ = 0;
};

}  // namespace gail_vr
