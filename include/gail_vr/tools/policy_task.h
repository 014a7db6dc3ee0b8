#pragma once
// A policy checkpoint on its MuJoCo task, as the tools run it: the task is the checkpoint's
// unless given, and its dimensions must be the policy's.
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

// Throws std::invalid_argument naming the checkpoint when it names no task (and none is given)
// or when its obs/act dimensions differ from the task's.
inline PolicyTask makePolicyTask(const PolicySnapshot& snap, const std::string& path, const std::string& task,
                                 const std::string& model_dir, uint64_t seed, int num_envs, int max_episode_steps) {
  PolicyTask out;
  out.sim.task = task.empty() ? snap.task : task;
  if (out.sim.task.empty()) throw std::invalid_argument(path + " names no task: pass --task");
  out.sim.model_dir = model_dir;
  out.sim.seed = seed;
  out.sim.num_envs = num_envs;
  out.sim.max_episode_steps = max_episode_steps;
  out.env = std::make_unique<MujocoVecEnv>(out.sim);
  const MujocoVecEnv& env = *out.env;
  if (env.obsDim() != snap.policy.obsDim() || env.actDim() != snap.policy.actDim())
    throw std::invalid_argument(path + ": policy has obs/act " + std::to_string(snap.policy.obsDim()) + "/" +
                                std::to_string(snap.policy.actDim()) + ", task " + out.sim.task + " has " +
                                std::to_string(env.obsDim()) + "/" + std::to_string(env.actDim()));
  return out;
}

}  // namespace gail_vr
