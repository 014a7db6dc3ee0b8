#pragma once
// Conversions between the lock-step messages and the core VecEnv types.
//
// Layout: every per-env array of a message is env-major ("num_envs x dim, row-major, env 0
// first"), which is exactly the memory of the core's column-major (dim x N) matrices, so the
// conversions are plain copies and the values are bitwise the same on both sides.
#include "gail_vr/ros/msgs.h"

#include <Eigen/Dense>
#include <string>

#include "gail_vr/core/vec_env.h"
#include "gail_vr/sim/mujoco_vec_env.h"

namespace gail_vr {

// Checks the ActionBatch's env range against a simulator of total_envs envs and its declared and
// actual shape against act_dim, and copies the actions into `actions` (act_dim x num_envs).
// Returns the problem (empty when the shape is right; finiteness is MujocoVecEnv::checkActions'
// business). `actions` is unchanged on a problem.
std::string actionsFromMsg(const gail_vr::ActionBatch& msg, int total_envs, int act_dim, Eigen::MatrixXd& actions);

// actions (act_dim x n) for envs [first_env, first_env + n) -> msg (reuses the message's capacity).
void actionsToMsg(const Eigen::MatrixXd& actions, uint64_t session, uint64_t seq, int first_env,
                  gail_vr::ActionBatch& msg);

// A stepped batch of envs from first_env -> msg with error = false (reuses the message's
// capacity; header untouched).
void stepBatchToMsg(const StepResult& batch, uint64_t session, uint64_t seq, int first_env, gail_vr::StepBatch& msg);

// The observations (obs_dim x n) of envs [0, n) just reset -> msg: seq 0, reward 0, no episode
// ended, final_obs = obs (reuses the message's capacity; header untouched).
void resetToMsg(const Eigen::MatrixXd& obs, uint64_t session, gail_vr::StepBatch& msg);

// A rejected batch: error = true, the seq, the reason, the range and dimensions, empty arrays.
void errorToMsg(uint64_t session, uint64_t seq, const std::string& reason, int first_env, int num_envs, int obs_dim,
                gail_vr::StepBatch& msg);

// msg -> batch, when it is the batch asked for: envs [first_env, first_env + num_envs) of obs_dim.
// Returns the problem (an error reply, another range or dimension, inconsistent array sizes) or
// empty; `batch` is unchanged on a problem, so no reply can write past the caller's buffers.
std::string stepBatchFromMsg(const gail_vr::StepBatch& msg, int first_env, int num_envs, int obs_dim,
                             StepResult& batch);

// The GetTaskInfo response of a simulator.
void taskInfoToMsg(const TaskInfo& info, gail_vr::GetTaskInfo::Response& res);

}  // namespace gail_vr
