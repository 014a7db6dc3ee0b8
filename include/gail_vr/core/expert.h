#pragma once
// An expert that labels states with actions: DAgger's oracle (trainer.h). In-process it is a
// policy checkpoint (SnapshotExpert); the trainer node can instead ask a policy_node serving one
// (ros/ros_expert.h), where a teleoperator's program could stand in.
#include <Eigen/Dense>

#include "gail_vr/core/policy_io.h"

namespace gail_vr {

class ExpertPolicy {
public:
  virtual ~ExpertPolicy() = default;
  // The expert's actions (act_dim x B) at raw observations (obs_dim x B). The trainer clips them
  // to the environment's bounds.
  virtual void act(const Eigen::MatrixXd& raw_obs, Eigen::MatrixXd& actions) = 0;
};

// A policy checkpoint's mean action.
class SnapshotExpert : public ExpertPolicy {
public:
  explicit SnapshotExpert(PolicySnapshot snapshot) : snapshot_(std::move(snapshot)) {}
  void act(const Eigen::MatrixXd& raw_obs, Eigen::MatrixXd& actions) override {
    actions = snapshot_.policy.mean(snapshot_.obs_norm.normalize(raw_obs));
  }

private:
  PolicySnapshot snapshot_;
};

}  // namespace gail_vr
