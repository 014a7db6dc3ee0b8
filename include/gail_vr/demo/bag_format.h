#pragma once
// The two layouts of a demonstration bag (docs/ARCHITECTURE.md §3, §5). Every time below is the recording's
// simulated clock in seconds: it starts at DemonstrationWriterOptions::start_time (1 s; a bag
// time of 0 is outside rosbag::View's default range), runs with the environment's sim time within
// an episode, and jumps by episode_gap (1 s) between the last step of one episode and the first
// step of the next, so the bag time never goes backwards.
//
// native (one topic carries everything; rewards and episode ends are exact):
//   /expert/transition  gail_vr/Transition, one per env step, in order; bag time = header.stamp
//                       = the time of the observation. episode 0, 1, ...; step 0, 1, ... within an
//                       episode; the last step of every episode has terminated or truncated set.
//   /expert/info        gail_vr/DemonstrationInfo, exactly one (at the start or the end: readers do
//                       not care); optional for readers, always written by DemonstrationWriter.
//
// joint_state (the shape of a real robot's recording; no reward, no episode flags):
//   /joint_states       sensor_msgs/JointState, either of two layouts (the same in every message):
//                         a robot's: name = its joints, position and velocity one per joint, the
//                         observation = position then velocity (a URDF task's layout);
//                         generic: name = the observation labels ("obs_0", ... unless given),
//                         position = the observation, velocity empty.
//                       effort, if any, is ignored (a measurement; the command is the action).
//                       header.stamp = bag time.
//   /expert/action      std_msgs/Float64MultiArray: data = the action (act_dim) sent from that
//                       observation, layout.dim = [{"action", act_dim, act_dim}], data_offset 0;
//                       bag time = that of its JointState.
//   /expert/info        as above (optional).
//   A state and its action are paired by bag time (|dt| <= pair_tolerance, one to one, in order);
//   episodes are split where the time between consecutive pairs exceeds episode_gap.
#include <string>

namespace gail_vr {

enum class BagFormat { kNative, kJointState };
enum class BagCompression { kNone, kLz4, kBz2 };

// Parse "native" | "joint_state" and "none" | "lz4" | "bz2"; throw std::invalid_argument naming
// the value and the choices.
BagFormat parseBagFormat(const std::string& name);
BagCompression parseBagCompression(const std::string& name);
std::string bagFormatName(BagFormat format);
std::string bagCompressionName(BagCompression compression);

struct DemoTopics {
  std::string transition = "/expert/transition";  // native
  std::string info = "/expert/info";              // both formats
  std::string joint_states = "/joint_states";     // joint_state
  std::string action = "/expert/action";          // joint_state
};

}  // namespace gail_vr
