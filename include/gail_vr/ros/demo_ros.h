#pragma once
// DemoRos: the demonstration node (docs/ARCHITECTURE.md §5). Reads expert bags (gail_vr/demo, file mode) or
// listens to the same topics while `rosbag play` (or a robot) publishes them (~live; native:
// episodes by their step numbers and end flags; joint_state: states and commands paired by
// arrival time, episodes split on pauses of ~episode_gap), validates everything against the
// task, and serves the dataset:
//   ~demonstrations      gail_vr/DemonstrationSet (latched): the selected trajectories
//   ~summary             std_msgs/String (latched): the summary, or the error
//   ~get_demonstrations  gail_vr/GetDemonstrations: ok + dataset, or the error (pending in live
//                        mode until ~num_trajectories episodes have arrived)
// A bad bag is reported (file, topic, message index, expected vs. actual) and nothing is served;
// the node keeps running.
#include "gail_vr/demo/demo_msgs.h"

#include <ros/callback_queue.h>
#include <ros/ros.h>

#include <chrono>
#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <gail_vr/GetDemonstrations.h>

#include "gail_vr/demo/bag_reader.h"
#include "gail_vr/demo/episode_assembler.h"
#include "gail_vr/ros/params.h"

namespace gail_vr {

struct DemoNodeConfig {
  BagReadOptions read;
  std::string task;               // checked against the bag's info and the simulator (when given)
  std::string task_info_service;  // e.g. /sim/get_task_info: dimensions from the simulator
  int num_trajectories = 0;       // 0: all
  int subsample = 1;
  uint64_t seed = 0;
  bool live = false;
  double connect_timeout = 30;  // [s] for task_info_service to appear and to answer
};

// Reads every private parameter through the node's table (param_table.h); throws ConfigError
// naming a bad or unknown one, and ParamListing for ~describe.
DemoNodeConfig loadDemoNodeConfig(const ros::NodeHandle& pnh);
std::string describeDemoParams();  // the table's listing, without a master (--help)

class DemoRos {
public:
  DemoRos(ros::NodeHandle nh, ros::NodeHandle pnh);
  void run();  // until shutdown

private:
  bool onGet(gail_vr::GetDemonstrations::Request& req, gail_vr::GetDemonstrations::Response& res);
  void onTransition(const gail_vr::Transition::ConstPtr& msg);
  void onJointState(const sensor_msgs::JointState::ConstPtr& msg);
  void onAction(const std_msgs::Float64MultiArray::ConstPtr& msg);
  // Validates and selects; publishes and stores the result or the error.
  void serve(const LoadedDemonstrations& loaded, const std::string& source);
  void setPending(const std::string& message);
  void fail(const std::string& error);

  ros::NodeHandle nh_, pnh_;
  DemoNodeConfig config_;
  ros::Publisher set_pub_, summary_pub_;
  ros::ServiceServer get_srv_;
  std::vector<ros::Subscriber> subs_;  // live: the transition topic, or joint states and actions

  std::mutex mutex_;  // guards everything below
  std::condition_variable wake_;
  gail_vr::GetDemonstrations::Response response_;
  // Live: a transition with its arrival time (steady clock), which stands for the bag time in
  // messages; "time goes backwards" is checked on the header stamps.
  struct Arrival {
    gail_vr::Transition::ConstPtr msg;
    ros::Time time;
  };
  std::deque<Arrival> incoming_;  // live: from the callback to the loop
  // Live, loop only: the assembler of the episode being received, the whole episodes accepted,
  // and the counts for messages.
  std::unique_ptr<TransitionAssembler> assembler_;
  std::vector<AssembledEpisode> accepted_;
  uint32_t live_key_ = 0;   // the assembler's key of the episode being received
  bool receiving_ = false;  // an episode is open
  bool skipping_ = false;   // the rest of a rejected episode is arriving
  int live_started_ = 0;    // episodes started in all
  int live_steps_ = 0;      // steps of the open episode
  int64_t live_index_ = 0;  // messages received in all (their index on the topic)
  void receive(const Arrival& a);
  template <typename T>
  std::vector<T> drain(std::deque<T>& queue, std::chrono::milliseconds wait);
  void runLiveNative();
  void runLiveJointState();
  // Live, either format: an episode that passed (served once enough have) or failed the rules.
  void accept(AssembledEpisode episode, int obs_dim, int act_dim);
  void reject(const std::string& reason);

  // Live joint_state: states and commands with their arrival times (steady clock: the bag time
  // of a recording), the pause-delimited episode being received, and the dimensions of the first
  // accepted one.
  struct RobotArrival {
    sensor_msgs::JointState::ConstPtr state;  // or
    std_msgs::Float64MultiArray::ConstPtr action;
    ros::Time time;
  };
  std::deque<RobotArrival> robot_incoming_;
  std::vector<RobotArrival> robot_episode_;
  int robot_obs_dim_ = 0, robot_act_dim_ = 0;
  void endRobotEpisode();
};

}  // namespace gail_vr
