#pragma once
// A generic task for any URDF robot: joint names and limits come from urdfdom, the model is
// compiled by MuJoCo with one torque motor per actuated joint limited to the URDF effort.
// It has no reward of its own (reward 0, never terminates): it exists for imitation from a
// real robot's recorded joint states.
//   observation: [0, nq) joint positions, [nq, nq + nv) joint velocities
//   action:      one torque per actuated joint, in URDF order, within +-effort [N m or N]
#include <string>
#include <vector>

#include "gail_vr/sim/mujoco_env.h"
#include "gail_vr/sim/task.h"

namespace gail_vr {

struct UrdfJoint {
  std::string name;
  bool limited = false;
  double lower = 0, upper = 0;  // [rad] or [m]
  double effort = 0;            // [N m] or [N]
  double velocity = 0;          // [rad/s] or [m/s]
};

struct UrdfRobot {
  std::string name;
  std::vector<UrdfJoint> joints;  // revolute, continuous and prismatic joints, in file order
};

// Throws std::runtime_error naming the file on a parse error, a joint without a positive
// effort limit, or a robot without movable joints.
UrdfRobot readUrdf(const std::string& path);
// Loads the URDF with MuJoCo and adds the motors.
ModelPtr compileUrdf(const std::string& path, const UrdfRobot& robot);

class UrdfTask : public Task {
public:
  UrdfTask(UrdfRobot robot, int frame_skip) : robot_(std::move(robot)), frame_skip_(frame_skip) {}
  std::string name() const override { return "urdf:" + robot_.name; }
  int frameSkip() const override { return frame_skip_; }
  int obsDim(const mjModel* m) const override { return m->nq + m->nv; }
  void resetNoise(const mjModel* m, mjData* d, Rng& rng) const override;
  void observe(const mjModel* m, const mjData* d, double* obs) const override;
  TaskStep step(const mjModel* m, mjData* d, const double* action) const override;
  const UrdfRobot& robot() const { return robot_; }

private:
  UrdfRobot robot_;
  int frame_skip_;
};

}  // namespace gail_vr
