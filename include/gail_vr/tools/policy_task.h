#pragma once
// A policy checkpoint on its MuJoCo task, as the tools run it: the task is the checkpoint's
// unless given, and its dimensions must be the policy's.
#include <ros/package.h>

#include <memory>
#include <stdexcept>
#include <string>

#include "gail_vr/core/policy_io.h"
#include "gail_vr/sim/mujoco_vec_env.h"

namespace gail_vr {

struct PolicyTask {
  SimConfig sim;
  std::unique_ptr<MujocoVecEnv> env;
};

// The tools' simulator: `task` (empty: the checkpoint's), `model` (the URDF of task urdf, whose
// package:// meshes are resolved through the ROS package path), one env.
inline SimConfig toolSimConfig(const std::string& task, const std::string& model, const std::string& model_dir,
                               uint64_t seed, double default_effort) {
  SimConfig c;
  c.task = task;
  c.model = model;
  c.model_dir = model_dir;
  c.seed = seed;
  c.urdf.default_effort = default_effort;
  c.urdf.package_path = [](const std::string& package) { return ros::package::getPath(package); };
  return c;
}

// `sim` with an empty task takes the checkpoint's. Throws std::invalid_argument naming the
// checkpoint when it names no task (and none is given) or when its obs/act dimensions differ
// from the task's.
inline PolicyTask makePolicyTask(const PolicySnapshot& snap, const std::string& path, SimConfig sim) {
  PolicyTask out;
  out.sim = std::move(sim);
  if (out.sim.task.empty()) out.sim.task = snap.task;
  if (out.sim.task.empty()) throw std::invalid_argument(path + " names no task: pass --task");
  // Same shapes are no proof of the same task (walker2d and half_cheetah are both 17/6), as policy_node checks.
  if (!snap.task.empty() && snap.task != out.sim.task)
    throw std::invalid_argument(path + " was trained on '" + snap.task + "', --task is '" + out.sim.task + "'");
  out.env = std::make_unique<MujocoVecEnv>(out.sim);
  const MujocoVecEnv& env = *out.env;
  if (env.obsDim() != snap.policy.obsDim() || env.actDim() != snap.policy.actDim())
    throw std::invalid_argument(path + ": policy has obs/act " + std::to_string(snap.policy.obsDim()) + "/" +
                                std::to_string(snap.policy.actDim()) + ", task " + out.sim.task + " has " +
                                std::to_string(env.obsDim()) + "/" + std::to_string(env.actDim()));
  return out;
}

}  // namespace gail_vr
