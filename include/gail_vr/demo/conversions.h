#pragma once
// Demonstrations <-> gail_vr/DemonstrationSet message. The message is row-major: observations
// holds pair 0's obs_dim values, then pair 1's, ... (the column-major storage of the core's
// obs_dim x M matrix), likewise actions; trajectories are contiguous and in order.
#include <string>

#include "gail_vr/core/demonstrations.h"
#include "gail_vr/demo/demo_msgs.h"
#include "gail_vr/demo/demonstration_error.h"

namespace gail_vr {

// Fills every field but the header. Throws DemonstrationError if the set's trajectories are not
// contiguous and in order (the message cannot represent anything else).
void demonstrationsToMsg(const Demonstrations& set, const std::string& task, const std::string& source,
                         gail_vr::DemonstrationSet& msg);

// Validates sizes (observations = pairs x obs_dim, actions = pairs x act_dim, one start, length and
// return per trajectory, trajectories contiguous from 0 and covering every pair, no empty
// trajectory), finite observations and actions, and returns that are finite or NaN (no reward).
// Throws DemonstrationError naming msg.source, `topic` (where the message came from; may be empty)
// and the offending trajectory or value.
Demonstrations demonstrationsFromMsg(const gail_vr::DemonstrationSet& msg, const std::string& topic);

}  // namespace gail_vr
