#pragma once
// ControllerRos: the controller node. It runs a policy trained on a URDF robot (task urdf) on
// that robot: it reads the robot's sensor_msgs/JointState, and at a fixed rate publishes the
// policy's mean action, clipped to the trained control range, as the effort command of
// ros_control's effort_controllers/JointGroupEffortController (std_msgs/Float64MultiArray on
// /<controller>/command) or as sensor_msgs/JointState efforts. Names relative to the private
// handle unless absolute:
//   ~policy          param  the policy or trainer checkpoint (required; trained with task urdf)
//   ~model           param  the robot's URDF, the one the policy was trained on (required): the
//                           observation layout (every joint's position, then its velocity), the
//                           actuated joints and their control range, and the control period dt
//   ~default_effort  param  effort of URDF joints without a limit, as in training (default 0: none)
//   ~state_topic     param  the robot's joint states (default /joint_states); joints are matched
//                           by name, in any order; joints the policy does not use are ignored
//   ~command_topic   param  default /joint_group_effort_controller/command
//   ~command_format  param  float64_multi_array (one effort per actuated joint, in the order the
//                           node prints at start) or joint_state (names and efforts; the header
//                           stamp is the stamp of the state the command was computed from)
//   ~rate            param  [Hz] commands per second (default 0: 1 / dt, the rate it was trained at)
//   ~state_timeout   param  [s] the watchdog: when the newest state is older than this, the node
//                           warns and publishes ~on_timeout (default 0: 3 x dt)
//   ~on_timeout      param  zero (zero effort, default) or hold (the last policy command)
//   ~start_enabled   param  publish policy commands from the start (default false: zero effort
//                           until ~enable is called with true)
//   ~max_stamp_lead  param  [s] a state stamped later than now + this is refused (default 0.01)
//   ~enable          srv    std_srvs/SetBool: true runs the policy, false publishes zero effort
//   /diagnostics     pub    diagnostic_msgs/DiagnosticArray once a second: the command rate,
//                           latency (state stamp -> command publish, mean and max), states
//                           received and refused, watchdog timeouts
//
// Threads: the state callback (an AsyncSpinner thread) only validates a state and keeps it as
// the newest; run()'s loop computes and publishes every command. A refused state (a joint
// missing, NaN, a zero stamp, a stamp in the future or not after the previous one, arrays of the
// wrong length) is logged with its reason and dropped: the watchdog then sees the newest accepted
// state grow old. Every command published is finite and within the control range.
#include <ros/ros.h>
#include <sensor_msgs/JointState.h>
#include <std_srvs/SetBool.h>

#include <Eigen/Core>

#include <atomic>
#include <cstdint>
#include <functional>
#include <mutex>
#include <string>
#include <vector>

#include "gail_vr/core/policy_io.h"
#include "gail_vr/ros/params.h"

namespace gail_vr {

enum class CommandFormat { Float64MultiArray, JointState };
enum class TimeoutAction { Zero, Hold };

struct ControllerConfig {
  std::string policy, model;
  double default_effort = 0;
  std::string state_topic = "/joint_states";
  std::string command_topic = "/joint_group_effort_controller/command";
  CommandFormat command_format = CommandFormat::Float64MultiArray;
  double rate = 0;           // [Hz] 0: 1 / dt
  double state_timeout = 0;  // [s] 0: 3 x dt
  TimeoutAction on_timeout = TimeoutAction::Zero;
  bool start_enabled = false;
  double max_stamp_lead = 0.01;  // [s]
};

// Reads every private parameter through the node's table (param_table.h); throws ConfigError
// naming a bad or unknown one, and ParamListing for ~describe.
ControllerConfig loadControllerConfig(const ros::NodeHandle& pnh);
std::string describeControllerParams();  // the table's listing, without a master (--help)

class ControllerRos {
public:
  // Loads the checkpoint and the robot; throws ConfigError for a bad parameter, a checkpoint
  // that is not a URDF robot's policy or does not fit the robot's layout, or a command topic
  // already advertised with another type.
  ControllerRos(ros::NodeHandle nh, ros::NodeHandle pnh);

  // Publishes commands at ~rate until keep_going() returns false or ros::ok() turns false, then
  // one zero command.
  void run(const std::function<bool()>& keep_going);

  const ControllerConfig& config() const { return config_; }

private:
  struct State {
    Eigen::VectorXd obs;
    ros::Time stamp;
    uint64_t count = 0;  // accepted states so far: a new one when it changes
  };
  struct Period {  // diagnostics since the last report
    int64_t commands = 0;
    double latency_sum = 0, latency_max = 0;
    int64_t latencies = 0;
  };

  void onState(const sensor_msgs::JointState::ConstPtr& msg);
  // Empty if the state is accepted (obs filled), else why not.
  std::string readState(const sensor_msgs::JointState& msg, Eigen::VectorXd& obs);
  bool onEnable(std_srvs::SetBool::Request& req, std_srvs::SetBool::Response& res);
  void publish(const Eigen::VectorXd& effort, const ros::Time& stamp);
  void publishDiagnostics(double seconds, const std::string& mode);
  void checkCommandTopic() const;

  ros::NodeHandle nh_, pnh_;
  ControllerConfig config_;
  PolicySnapshot snap_;
  Eigen::VectorXd low_, high_;
  double dt_ = 0;
  std::vector<std::string> joints_;  // the observation's joints, in MuJoCo's order
  std::vector<std::string> actuated_;
  ros::Publisher command_pub_, diag_pub_;
  ros::Subscriber state_sub_;
  ros::ServiceServer enable_srv_;

  std::mutex mutex_;  // guards newest_, last_stamp_ and the refusal record
  State newest_;
  ros::Time last_stamp_;
  int64_t refused_ = 0;
  std::string last_refusal_;
  std::vector<size_t> index_;  // readState's: each policy joint's place in the message
  bool extra_reported_ = false;
  std::atomic<bool> enabled_{false};

  Period period_;
  int64_t timeouts_ = 0;
};

}  // namespace gail_vr
