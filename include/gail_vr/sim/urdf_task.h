#pragma once
// A generic task for any URDF robot: joint names and limits come from urdfdom, the model is
// compiled by MuJoCo with one torque motor per actuated joint (every revolute, continuous and
// prismatic joint that does not mimic another). It has no reward of its own (reward 0, never
// terminates): it exists for imitation from a real robot's recorded joint states.
//   observation: [0, nq) joint positions, [nq, nq + nv) joint velocities, MuJoCo joint order
//                (the URDF tree depth first; mimic joints included, fixed joints merged away)
//   action:      one torque (force) per actuated joint in that order, times the motor's gear,
//                within its control range (default +-effort) [N m or N]
// What a real description needs from the loader:
//   - mesh URIs: package://NAME/... (resolved through UrdfOptions::package_path), file://...,
//     absolute, or relative to the URDF's directory. MuJoCo reads STL, OBJ and MSH collision
//     meshes; a COLLADA (.dae) collision mesh is refused naming the file (convert it to STL).
//     Visual meshes are not read (MuJoCo discards visual geometry of a URDF).
//   - fixed joints: MuJoCo merges their child into the parent body.
//   - mimic joints: an equality constraint q = offset + multiplier * q_master, no motor.
//   - a joint without a positive effort limit (a continuous joint without <limit>, effort="0")
//     gets UrdfOptions::default_effort and a warning naming it; with default_effort 0 it is an error.
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "gail_vr/sim/mujoco_env.h"
#include "gail_vr/sim/task.h"

namespace gail_vr {

// The directory of ROS package NAME, or "" when it is not on the package path.
using PackagePathFn = std::function<std::string(const std::string& package)>;

struct UrdfActuator {
  double gear = 1;
  double low = 0, high = 0;  // the control range when low < high; else +-effort
};

struct UrdfOptions {
  PackagePathFn package_path;                     // empty: package:// URIs are refused
  double default_effort = 0;                      // for joints without a positive effort limit; 0: refuse them
  std::map<std::string, UrdfActuator> actuators;  // by joint name; every name must be an actuated joint
};

struct UrdfJoint {
  std::string name;
  bool limited = false;
  double lower = 0, upper = 0;  // [rad] or [m]
  double effort = 0;            // [N m] or [N]; default_effort when the URDF has none; 0 for a mimic joint
  double velocity = 0;          // [rad/s] or [m/s]
  std::string mimic;            // the joint this one follows; empty: actuated
  double multiplier = 1, offset = 0;
};

struct UrdfRobot {
  std::string name;
  std::vector<UrdfJoint> joints;              // revolute, continuous and prismatic joints, MuJoCo order
  std::vector<std::string> warnings;          // what the loader chose for the file (default efforts)
  std::map<std::string, std::string> meshes;  // collision mesh URI in the file -> the path MuJoCo reads
};

// Throws std::runtime_error naming the file (and the joint, link or mesh) on a parse error, a
// joint without a positive effort limit and no default_effort, an unresolvable or unreadable
// collision mesh, a mesh format MuJoCo cannot read, an actuator option naming no actuated
// joint, or a robot without movable joints.
UrdfRobot readUrdf(const std::string& path, const UrdfOptions& options = {});
// Loads the URDF with MuJoCo (meshes at their resolved paths), adds the motors and the mimic
// constraints, and puts robot.joints in MuJoCo's joint order (the order of the motors).
ModelPtr compileUrdf(const std::string& path, UrdfRobot& robot, const UrdfOptions& options = {});

class UrdfTask : public Task {
public:
  UrdfTask(UrdfRobot robot, int frame_skip) : robot_(std::move(robot)), frame_skip_(frame_skip) {}
  std::string name() const override { return "urdf:" + robot_.name; }
  int frameSkip() const override { return frame_skip_; }
  int obsDim(const mjModel* m) const override { return m->nq + m->nv; }
  void resetNoise(const mjModel* m, mjData* d, Rng& rng, double scale) const override;
  void observe(const mjModel* m, const mjData* d, double* obs) const override;
  TaskStep step(const mjModel* m, mjData* d, const double* action) const override;
  const UrdfRobot& robot() const { return robot_; }

private:
  UrdfRobot robot_;
  int frame_skip_;
};

// "<joint>/position" for qpos, then "<joint>/velocity" for qvel (hinge and slide joints only,
// which is all a URDF yields).
std::vector<std::string> urdfObservationNames(const mjModel* m);
// The joints of that observation, in its order: the joint of each "<joint>/position" name.
std::vector<std::string> urdfObservationJoints(const std::vector<std::string>& observation_names);

}  // namespace gail_vr
