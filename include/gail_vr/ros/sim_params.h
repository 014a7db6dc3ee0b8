#pragma once
// The simulator's model parameters, one table for the two places that build a MujocoVecEnv:
// sim_node and the trainer in_process. ~model (an MJCF or URDF file overriding the task's model;
// required with ~task urdf), ~frame_skip, ~default_effort and ~actuators (urdf only).
#include <ros/ros.h>

#include "gail_vr/ros/param_table.h"
#include "gail_vr/sim/mujoco_vec_env.h"

namespace gail_vr {

// Declares (and with pnh, reads) the model parameters into s; help_prefix begins their help
// ("in_process: " in the trainer's table).
void addSimModelParams(ParamTable& t, SimConfig& s, const ros::NodeHandle* pnh, const std::string& help_prefix = "");
// The rules over ~task, ~model and ~model_dir, then SimConfig's own; throws ConfigError naming
// the parameter and what was tried.
void checkSimModel(const SimConfig& s);

}  // namespace gail_vr
