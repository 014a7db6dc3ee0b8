#pragma once
// A VecEnv whose environments live in one or more simulator nodes (sim_node), stepped in
// lock-step: an ActionBatch to every node a range of envs touches, then wait for each node's
// StepBatch with the same sequence number. All nodes step concurrently, and with startStep /
// finishStep several ranges can be in flight (the trainer's pipelined groups): a node steps one
// while the trainer computes the next. The replies are served on the caller's thread from a
// private callback queue, so the round trip has no spinner hand-off.
#include <ros/callback_queue.h>
#include <ros/ros.h>

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "gail_vr/core/vec_env.h"
#include "gail_vr/ros/msgs.h"

namespace gail_vr {

// The timeouts are the ~connect_timeout and ~step_timeout of the nodes that use a RosVecEnv
// (trainer_node, policy_node), and its errors name them so.
struct RosVecEnvConfig {
  std::vector<std::string> sim_namespaces{"/sim"};
  double connect_timeout = 30.0;  // [s] wall time to wait for the nodes at start, and for a get_task_info answer
  double step_timeout = 10.0;     // [s] wall time to wait for one lock-step or reset reply
};

class RosVecEnv : public VecEnv {
public:
  // Waits (bounded) for every node's services, get_task_info answers and topics; throws
  // SimulatorLost if one does not come, std::invalid_argument if their tasks disagree in
  // dimensions or bounds.
  RosVecEnv(ros::NodeHandle nh, const RosVecEnvConfig& config);

  int numEnvs() const override { return num_envs_; }
  int obsDim() const override { return obs_dim_; }
  int actDim() const override { return act_dim_; }
  Eigen::VectorXd actionLow() const override { return low_; }
  Eigen::VectorXd actionHigh() const override { return high_; }
  // Throws SimulatorLost for a node whose reset does not answer within step_timeout, fails or
  // is malformed.
  void reset(Eigen::MatrixXd& obs) override;
  void stepRange(int first, const Eigen::MatrixXd& actions, StepResult& out) override;
  // Throws std::invalid_argument for a bad range or shape, std::logic_error for a range that
  // overlaps one in flight (or finishes none), SimulatorLost for a node that does not answer
  // within step_timeout or refuses the batch.
  void startStep(int first, const Eigen::MatrixXd& actions) override;
  void finishStep(int first, StepResult& out) override;

  const std::string& task() const { return task_; }
  double dt() const { return dt_; }
  bool canTerminate() const override { return can_terminate_; }

private:
  struct InFlight {  // one ActionBatch sent to a node
    uint64_t seq;
    int first_env, num_envs;             // global env indices
    gail_vr::StepBatch::ConstPtr reply;  // set by the callback when it arrives
  };
  struct Node {
    std::string ns;
    int first_env = 0, num_envs = 0;
    ros::Publisher action_pub;
    ros::Subscriber step_sub;
    ros::ServiceClient reset_srv, info_srv;
    uint64_t session = 0;  // of the node's last reset reply; replies of another session are not ours
    uint64_t seq = 0;      // of the last ActionBatch sent; the node expects +1 per batch after a reset
    std::vector<InFlight> in_flight;
    gail_vr::ActionBatch action_msg;
  };
  struct Range {
    int first, count;
  };
  void onStep(size_t node, const gail_vr::StepBatch::ConstPtr& msg);

  RosVecEnvConfig config_;
  ros::NodeHandle nh_;
  ros::CallbackQueue queue_;
  std::vector<std::unique_ptr<Node>> nodes_;
  std::vector<Range> started_;  // ranges between startStep and finishStep
  int num_envs_ = 0, obs_dim_ = 0, act_dim_ = 0;
  double dt_ = 0;
  bool can_terminate_ = false;  // any simulator's task can
  std::string task_;
  Eigen::VectorXd low_, high_;
  StepResult part_;
};

}  // namespace gail_vr
