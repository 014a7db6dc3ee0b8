#pragma once
// SimulatorRos: N MuJoCo environments (MujocoVecEnv) behind the lock-step ROS interface of
// docs/ARCHITECTURE.md §5. Names relative to the private handle pnh unless absolute:
//   ~action         sub  gail_vr/ActionBatch (tcpNoDelay)
//   ~step           pub  gail_vr/StepBatch, one per ActionBatch, same seq
//   ~reset          srv  gail_vr/Reset (observations, seq 0; optionally reseeds)
//   ~get_task_info  srv  gail_vr/GetTaskInfo
//   joint_states, /tf, ~markers   env 0 for rviz (~visualize), see SimVisualizer
//   /clock          rosgraph_msgs/Clock (~publish_clock)
//
// Lock-step protocol: the client calls ~reset, then sends ActionBatch seq 1, 2, ... Each batch
// steps envs [first_env, first_env + num_envs) (all of them, or one group of a pipelined
// trainer: several batches for disjoint ranges may be in flight, and they are stepped in seq
// order). A batch with the wrong shape or range, a non-finite action, or a
// seq other than previous + 1 (stale, duplicate, skipped) is not stepped: the node answers
// with a StepBatch error = true, the batch's seq and the reason, changes no state, and goes on.
// Before the first ~reset (and after a MuJoCo error) every batch is rejected: the state of the
// envs is defined by a reset only, so a node reset once with seed S is bitwise the same as
// an in-process MujocoVecEnv(S) reset once.
//
// Threads: the ~action callback runs on the loop thread's own callback queue (run()), so a
// batch goes from the socket to MujocoVecEnv::stepRange with a single thread hand-off; it only
// validates the batch and queues it. The services run on an AsyncSpinner thread; ~reset queues
// a request and waits for the loop to do it. The visualizer publishes on its own thread.
#include <ros/callback_queue.h>
#include <ros/ros.h>

#include <deque>
#include <future>
#include <memory>
#include <mutex>
#include <random>
#include <string>
#include <vector>

#include "gail_vr/ros/msgs.h"

#include "gail_vr/ros/params.h"
#include "gail_vr/ros/sim_visualizer.h"
#include "gail_vr/sim/mujoco_vec_env.h"

namespace gail_vr {

struct SimNodeOptions {
  bool visualize = true;       // joint_states, tf and markers of env 0
  int visualize_every = 1;     // publish the visualization every k env steps (and after a reset)
  double max_rate = 30;        // [Hz] while stepping, at most this many visualizations per second (0: no cap)
  double idle_rate = 10;       // [Hz, <= 10] env 0's state again while no client steps (0: off; not with publish_clock)
  bool publish_clock = false;  // /clock from the simulated time; stamps then use it too
  std::string frame_prefix;    // prepended to every tf frame (several simulator nodes in one rviz)
  std::string command_topic;   // robot mode (SimRobotRos) when set: efforts in, real-time steps
  double real_time_factor = 1;  // robot mode: simulated seconds per wall second
};

struct SimulatorRosConfig {
  SimConfig sim;
  SimNodeOptions node;
};

// Reads the private parameters (see docs/ARCHITECTURE.md §5; defaults in SimConfig and SimNodeOptions) and
// validates them. model_dir is where the task models live unless ~model_dir says otherwise.
// Throws ConfigError naming the parameter and the bad value.
// Reads every private parameter through the node's table (param_table.h); throws ConfigError
// naming a bad or unknown one, and ParamListing for ~describe.
SimulatorRosConfig loadSimulatorRosConfig(const ros::NodeHandle& pnh, const std::string& model_dir);
std::string describeSimulatorParams();  // the table's listing, without a master (--help)

class SimulatorRos {
public:
  // Builds the simulator from the private parameters; throws ConfigError for a bad parameter
  // or a model that does not load.
  SimulatorRos(ros::NodeHandle nh, ros::NodeHandle pnh, const std::string& model_dir = defaultModelDir());
  ~SimulatorRos();
  SimulatorRos(const SimulatorRos&) = delete;
  SimulatorRos& operator=(const SimulatorRos&) = delete;

  // Serves until ros::ok() turns false.
  void run();

  // <path of package gail_vr>/models, or empty if rospack does not know the package.
  static std::string defaultModelDir();

  const SimulatorRosConfig& config() const { return config_; }
  const TaskInfo& info() const { return env_->info(); }

private:
  struct Request {
    enum Kind { kStep, kReset } kind = kStep;
    uint64_t session = 0, seq = 0;
    int first_env = 0, num_envs = 0;  // kStep: the envs the batch steps, as sent
    Eigen::MatrixXd actions;          // (act_dim x num_envs), kStep with an empty problem
    std::string problem;              // kStep: why the batch is malformed
    bool reseed = false;              // kReset
    uint64_t seed = 0;
    std::shared_ptr<std::promise<gail_vr::StepBatch>> reply;  // kReset
  };

  void onAction(const gail_vr::ActionBatch::ConstPtr& msg);
  bool onReset(gail_vr::Reset::Request& req, gail_vr::Reset::Response& res);
  bool onGetTaskInfo(gail_vr::GetTaskInfo::Request& req, gail_vr::GetTaskInfo::Response& res);

  void processRequests();
  void doStep(Request& r);
  void doReset(Request& r);
  void reject(const Request& r, const std::string& reason);
  // /clock and the visualization, after the StepBatch or reset reply is out.
  void publishSideOutputs(bool force_visualization);
  ros::Time stamp() const;
  void failPendingResets(const std::string& why);

  ros::NodeHandle nh_, pnh_;
  SimulatorRosConfig config_;
  std::unique_ptr<MujocoVecEnv> env_;
  gail_vr::GetTaskInfo::Response info_msg_;  // immutable after construction

  ros::CallbackQueue step_queue_;  // ~action, served by run()'s loop
  ros::Subscriber action_sub_;
  ros::Publisher step_pub_, clock_pub_;
  ros::ServiceServer reset_srv_, info_srv_;
  std::unique_ptr<SimVisualizer> viz_;

  std::mutex mutex_;  // guards requests_, spare_ and stopping_
  std::deque<Request> requests_;
  bool stopping_ = false;
  std::vector<Eigen::MatrixXd> spare_;  // recycled action matrices: no allocation per step

  // Loop thread only.
  bool ready_ = false;         // reset since start (or since a simulation failure)
  uint64_t expected_seq_ = 1;  // previous accepted seq + 1
  uint64_t session_ = 0;       // drawn at every reset; 0: none yet
  std::random_device session_rng_;
  int64_t ticks_ = 0;  // clock: env-0 steps and resets since start, x dt
  int viz_countdown_ = 0;
  ros::WallTime last_viz_;  // of the last visualization posted
  bool viz_due_ = false;    // a step's visualization was held back by max_rate: post it when allowed
  void postVisualization();
  double secondsSinceVisualization() const;
  bool maxRateAllows() const;  // a visualization now keeps within max_rate
  int64_t rejected_ = 0;
  StepResult batch_;
  Eigen::MatrixXd obs_;
  gail_vr::StepBatch msg_;
};

}  // namespace gail_vr
