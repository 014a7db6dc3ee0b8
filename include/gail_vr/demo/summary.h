#pragma once
// A human-readable summary of loaded demonstrations, one "field: value" line per field, shared by
// inspect_demonstrations and demo_node:
//   sources:       expert.bag
//   format:        native
//   task:          hopper
//   policy:        data/experts/hopper.ck (mean actions, seed 1000)
//   trajectories:  10 (2 terminated, 8 truncated)
//   pairs:         9472
//   obs_dim:       11
//   act_dim:       3
//   length:        mean 947.2 min 812 max 1000
//   return:        mean 3120.5 std 210.3 min 2711.2 max 3301.9
#include <string>

#include "gail_vr/demo/bag_reader.h"

namespace gail_vr {

// Lines end with '\n'. Returns are "n/a" when the format has none (joint_state).
std::string formatSummary(const DemonstrationSummary& summary);

}  // namespace gail_vr
