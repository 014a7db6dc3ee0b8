#pragma once
// PolicyRos: the policy node. With ~serve true it answers ~get_actions (gail_vr/GetActions): the
// policy's actions for the observations asked, DAgger's expert for a trainer (a teleoperation
// program could answer the same service); no simulator is used, and it runs until shutdown. A
// refused request (wrong obs_dim, a non-finite value) is logged with its reason and answered
// false; the node keeps serving. Otherwise it runs a policy checkpoint on a simulator node
// (sim_node) in lock-step and publishes what it does as a demonstration stream, so that
//   rosbag record -O expert.bag /expert/transition /expert/info
// of it is a native demonstration bag (gail_vr/demo/bag_format.h) that the bag reader accepts.
// Names relative to the private handle unless absolute:
//   ~policy            param  policy or trainer checkpoint (required)
//   ~serve             param  serve ~get_actions instead of driving a simulator (default false)
//   ~sim_namespace     param  the simulator node to drive (default /sim); its ~reset,
//                             ~get_task_info, ~action and ~step are used through RosVecEnv
//   ~task              param  optional: must equal the simulator's task (and the checkpoint's, if it names one)
//   ~episodes          param  whole episodes of env 0 to run (default 1; 0: until shutdown)
//   ~stochastic        param  sample actions instead of the mean (default false)
//   ~seed              param  seed of the action sampling; goes into the info message (default 0).
//                             The reset noise is the simulator's (its own ~seed).
//   ~transition_topic  param  default /expert/transition: gail_vr/Transition, one per step of env 0
//   ~info_topic        param  default /expert/info: gail_vr/DemonstrationInfo (latched), at the end
//   ~wait_for_subscribers  param  do not start before the transition topic has this many
//                             subscribers (e.g. 1 for `rosbag record`; default 0)
//   ~start_delay       param  [s] wall time to wait after those subscribers are connected (default 0):
//                             `rosbag record` connects before its spinner runs
//   ~max_rate          param  [Hz] at most this many env steps per wall second (default 0: no limit).
//                             `rosbag record` subscribes with a queue of 100 messages and drops the
//                             oldest when its spinner falls behind: a burst of thousands of steps per
//                             second on a loaded machine loses some (the reader then reports a step
//                             gap). record_demos.launch paces at 500 Hz.
//   ~connect_timeout   param  [s] for the simulator to appear and answer get_task_info, and for
//                             the subscribers (default 30)
//   ~step_timeout      param  [s] for one lock-step or reset reply (default 10)
//   ~linger            param  [s] wall time to stay up after the info message, so that the
//                             last messages reach the subscribers before the node exits (default 1)
//
// Every env of the simulator gets the policy's action; only env 0 is published. Transition
// header.stamp follows the recording clock of bag_format.h (the DemonstrationWriter's): the first
// observation at 1.0 s, + dt per step, and the first step of the next episode 1.0 s after the
// last step of the previous one. Message seq / episode / step count from 0. `rosbag record`
// stamps messages with their receive time instead; the reader orders by bag time and checks the
// header stamps, so such a bag validates as long as the messages arrive in order (one publisher,
// one TCP connection: they do).
//
// With ~episodes > 0 the node publishes the info message after the last episode, lingers, and
// run() returns; with ~episodes 0 it publishes the info of the completed episodes on shutdown
// (a recording then ends with an unfinished episode, which the reader reports as a truncated bag).
#include <gail_vr/GetActions.h>
#include "gail_vr/demo/demo_msgs.h"
#include "gail_vr/ros/msgs.h"

#include <ros/ros.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "gail_vr/core/policy_io.h"
#include "gail_vr/ros/params.h"
#include "gail_vr/ros/ros_vec_env.h"

namespace gail_vr {

struct PolicyNodeConfig {
  std::string policy;
  bool serve = false;
  std::string sim_namespace = "/sim";
  std::string task;  // empty: whatever the simulator runs
  int episodes = 1;  // 0: until shutdown
  bool stochastic = false;
  uint64_t seed = 0;
  std::string transition_topic = "/expert/transition";
  std::string info_topic = "/expert/info";
  int wait_for_subscribers = 0;
  double start_delay = 0;       // [s]
  double max_rate = 0;          // [Hz] 0: no limit
  double connect_timeout = 30;  // [s]
  double step_timeout = 10;     // [s]
  double linger = 1;            // [s]
  double start_time = 1.0;      // [s] stamp of the first observation (bag_format.h)
  double episode_gap = 1.0;     // [s] between the last step of an episode and the first of the next
};

// Reads every private parameter through the node's table (param_table.h); throws ConfigError
// naming a bad or unknown one, and ParamListing for ~describe.
PolicyNodeConfig loadPolicyNodeConfig(const ros::NodeHandle& pnh);
std::string describePolicyParams();  // the table's listing, without a master (--help)

class PolicyRos {
public:
  // Loads the checkpoint and connects to the simulator (bounded by ~connect_timeout); throws
  // ConfigError for a bad parameter, an unreadable checkpoint, or a simulator whose task or
  // dimensions do not fit the policy, and SimulatorLost if the simulator does not appear.
  PolicyRos(ros::NodeHandle nh, ros::NodeHandle pnh);

  // Resets the simulator and runs the episodes until they are done, ros::ok() turns false or
  // keep_going() returns false (a signal: the info of the completed episodes is still published).
  // Throws SimulatorLost if the simulator stops answering, std::runtime_error if
  // ~wait_for_subscribers times out or env 0's simulation diverges (a recording must not contain an episode
  // MuJoCo reset halfway).
  void run(const std::function<bool()>& keep_going = [] { return true; });

  const PolicyNodeConfig& config() const { return config_; }
  const std::vector<double>& episodeReturns() const { return returns_; }

  int64_t requestsServed() const { return served_; }

private:
  void publishInfo();
  bool onGetActions(gail_vr::GetActions::Request& req, gail_vr::GetActions::Response& res);

  ros::NodeHandle nh_, pnh_;
  PolicyNodeConfig config_;
  PolicySnapshot snap_;
  std::unique_ptr<RosVecEnv> env_;
  ros::Publisher transition_pub_, info_pub_;
  std::vector<double> returns_;
  std::vector<uint32_t> lengths_;
  bool info_published_ = false;
  ros::ServiceServer actions_srv_;  // ~serve
  Rng serve_rng_{0};
  int64_t served_ = 0;
};

}  // namespace gail_vr
