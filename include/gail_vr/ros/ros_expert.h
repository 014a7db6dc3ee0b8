#pragma once
// DAgger's expert behind a ROS service (gail_vr/GetActions): a policy_node with ~serve true, or
// any program answering the same request (a teleoperator's). One call per rollout step, for the
// step's whole batch of envs.
#include <ros/ros.h>

#include <string>

#include "gail_vr/core/expert.h"
#include "gail_vr/ros/call_deadline.h"

namespace gail_vr {

class RosExpert : public ExpertPolicy {
public:
  // Waits up to connect_timeout [s] for the service; throws SimulatorLost if it does not appear.
  // Each call may take call_deadline (the trainer's ~step_timeout).
  RosExpert(ros::NodeHandle& nh, const std::string& service, int obs_dim, int act_dim, double connect_timeout,
            CallDeadline call_deadline);
  // Throws SimulatorLost (training must stop, the last completed iteration is kept) when the call
  // fails or takes longer than the deadline, or the answer has the wrong size or a non-finite action.
  void act(const Eigen::MatrixXd& raw_obs, Eigen::MatrixXd& actions) override;

private:
  ros::NodeHandle nh_;
  std::string service_;
  int obs_dim_, act_dim_;
  CallDeadline call_deadline_;
  ros::ServiceClient client_;
};

}  // namespace gail_vr
