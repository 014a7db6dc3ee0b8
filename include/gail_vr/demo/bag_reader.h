#pragma once
// Reads demonstration bags (layouts in gail_vr/demo/bag_format.h) into a validated
// DemonstrationSet. Everything is checked; the first problem throws a DemonstrationError that
// names the file, the topic, the message index (0-based, in bag-time order on that topic) and the
// expected against the actual value, and nothing partial is returned:
//   - the file is missing, not a bag, cut short or corrupt (rosbag's exceptions are rewrapped);
//   - a needed topic has no message, or a message type / md5 other than the expected one;
//   - dimensions differ from BagReadOptions::obs_dim/act_dim or from the topic's first message;
//   - a NaN or Inf observation, action or reward;
//   native: steps of an episode not 0, 1, 2, ...; header stamps going backwards within an episode;
//     a step after the episode's end; episode numbers with a hole; an episode without terminated or
//     truncated at its end ("truncated bag");
//   joint_state: a state or action without a partner within pair_tolerance; joint names or layout
//     changing; velocity in some messages only or not one per position; stamps going backwards;
//   an info message that disagrees with the data (dims, episode count, lengths, returns; zeros and
//     empty arrays count as "not stated"), more than one of them, or different tasks in different files.
// Each file is one recording: its episodes are read on their own and appended in file order.
#include <cstdint>
#include <string>
#include <vector>

#include "gail_vr/core/demonstrations.h"
#include "gail_vr/demo/bag_format.h"
#include "gail_vr/demo/demonstration_error.h"

namespace gail_vr {

struct BagReadOptions {
  std::vector<std::string> bags;  // one or more files
  BagFormat format = BagFormat::kNative;
  DemoTopics topics;
  double pair_tolerance = 1e-3;  // [s] joint_state: max |bag time(state) - bag time(action)|
  double episode_gap = 0.5;      // [s] joint_state: a larger time between consecutive pairs splits episodes
  int obs_dim = 0, act_dim = 0;  // expected dimensions; 0: take them from the first message
  void validate() const;         // throws std::invalid_argument naming the bad field
};

struct DemonstrationSummary {
  BagFormat format = BagFormat::kNative;
  std::vector<std::string> sources;  // the files, in reading order
  std::string task;                  // from the info message; empty when no file has one
  bool has_info = false;
  std::string policy;  // from the first info message
  bool deterministic = true;
  uint64_t seed = 0;
  int obs_dim = 0, act_dim = 0;
  int64_t num_trajectories = 0, num_pairs = 0, num_messages = 0;
  int64_t num_terminated = 0, num_truncated = 0;  // native only
  std::vector<double> returns;                    // per trajectory; NaN in joint_state (no reward)
  std::vector<int64_t> lengths;                   // per trajectory
};

struct LoadedDemonstrations {
  Demonstrations set;
  DemonstrationSummary summary;
};

LoadedDemonstrations readDemonstrations(const BagReadOptions& options);

// Demonstrations::select with the error style of this layer: asking for more trajectories than
// the bags hold throws a DemonstrationError naming the files and both numbers.
Demonstrations selectTrajectories(const LoadedDemonstrations& demos, int num_trajectories, int subsample, Rng& rng);

// "a.bag, b.bag"
std::string joinSources(const std::vector<std::string>& sources);

}  // namespace gail_vr
