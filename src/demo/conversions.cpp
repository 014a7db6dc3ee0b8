#include "gail_vr/demo/conversions.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace gail_vr {

void demonstrationsToMsg(const Demonstrations& set, const std::string& task, const std::string& source,
                         gail_vr::DemonstrationSet& msg) {
  Eigen::Index next = 0;
  for (size_t k = 0; k < set.trajectories.size(); ++k) {
    const Trajectory& t = set.trajectories[k];
    if (t.start != next || t.length <= 0)
      throw DemonstrationError(source, "", -1,
                               "trajectory " + std::to_string(k) + " starts at pair " + std::to_string(t.start) +
                                   " with length " + std::to_string(t.length) + ", expected start " +
                                   std::to_string(next) + " and length > 0 (contiguous trajectories)");
    next += t.length;
  }
  if (next != set.size() || set.actions.cols() != set.size())
    throw DemonstrationError(source, "", -1,
                             "the trajectories cover " + std::to_string(next) + " pairs, expected all " +
                                 std::to_string(set.size()) + " observations and " +
                                 std::to_string(set.actions.cols()) + " actions");
  msg.task = task;
  msg.source = source;
  msg.obs_dim = uint32_t(set.obsDim());
  msg.act_dim = uint32_t(set.actDim());
  // The column-major (dim x M) storage is the row-major (M x dim) layout of the message.
  msg.observations.assign(set.obs.data(), set.obs.data() + set.obs.size());
  msg.actions.assign(set.actions.data(), set.actions.data() + set.actions.size());
  if (Eigen::Index(set.has_next.size()) == set.size() && set.next_obs.cols() == set.size()) {
    msg.next_observations.assign(set.next_obs.data(), set.next_obs.data() + set.next_obs.size());
    msg.has_next = set.has_next;
  } else {
    msg.next_observations.clear();
    msg.has_next.clear();
  }
  msg.trajectory_starts.clear();
  msg.trajectory_lengths.clear();
  msg.trajectory_returns.clear();
  msg.trajectory_ends.clear();
  for (const Trajectory& t : set.trajectories) {
    msg.trajectory_starts.push_back(uint32_t(t.start));
    msg.trajectory_lengths.push_back(uint32_t(t.length));
    msg.trajectory_returns.push_back(t.true_return);
    msg.trajectory_ends.push_back(uint8_t(t.end));
  }
  msg.subsample = uint32_t(set.subsample);
}

Demonstrations demonstrationsFromMsg(const gail_vr::DemonstrationSet& msg, const std::string& topic) {
  const std::string& src = msg.source;
  auto fail = [&](const std::string& detail) {
    throw DemonstrationError(src, topic, -1, "DemonstrationSet: " + detail);
  };
  if (msg.obs_dim == 0 || msg.act_dim == 0)
    fail("obs_dim " + std::to_string(msg.obs_dim) + " and act_dim " + std::to_string(msg.act_dim) +
         ", expected both > 0");
  const size_t od = msg.obs_dim, ad = msg.act_dim;
  if (msg.observations.size() % od != 0)
    fail("observations has " + std::to_string(msg.observations.size()) + " values, expected a multiple of obs_dim " +
         std::to_string(od));
  const size_t pairs = msg.observations.size() / od;
  if (msg.actions.size() != pairs * ad)
    fail("actions has " + std::to_string(msg.actions.size()) + " values, expected pairs x act_dim = " +
         std::to_string(pairs) + " x " + std::to_string(ad) + " = " + std::to_string(pairs * ad));
  const bool successors = !msg.has_next.empty();
  if (successors && (msg.has_next.size() != pairs || msg.next_observations.size() != pairs * od))
    fail("has_next has " + std::to_string(msg.has_next.size()) + " flags and next_observations " +
         std::to_string(msg.next_observations.size()) + " values, expected one flag and obs_dim values per pair (" +
         std::to_string(pairs) + " pairs), or both empty");
  if (!successors && !msg.next_observations.empty())
    fail("next_observations has " + std::to_string(msg.next_observations.size()) +
         " values but has_next is empty, expected both or neither");
  const size_t k = msg.trajectory_starts.size();
  if (msg.trajectory_lengths.size() != k || msg.trajectory_returns.size() != k)
    fail("trajectory_starts, trajectory_lengths and trajectory_returns have " + std::to_string(k) + ", " +
         std::to_string(msg.trajectory_lengths.size()) + " and " + std::to_string(msg.trajectory_returns.size()) +
         " entries, expected the same number");
  if (!msg.trajectory_ends.empty() && msg.trajectory_ends.size() != k)
    fail("trajectory_ends has " + std::to_string(msg.trajectory_ends.size()) +
         " entries, expected one per trajectory (" + std::to_string(k) + ") or none");
  if (msg.subsample > uint32_t(1) << 20)
    fail("subsample is " + std::to_string(msg.subsample) + ", expected 0 (not stated) to 2^20");
  size_t next = 0;
  for (size_t i = 0; i < k; ++i) {
    const std::string t = "trajectory " + std::to_string(i) + ": ";
    if (msg.trajectory_starts[i] != next)
      fail(t + "starts at pair " + std::to_string(msg.trajectory_starts[i]) + ", expected " + std::to_string(next) +
           " (contiguous trajectories)");
    if (msg.trajectory_lengths[i] == 0) fail(t + "length 0, expected > 0");
    if (!msg.trajectory_ends.empty() && msg.trajectory_ends[i] > 2)
      fail(t + "end is " + std::to_string(msg.trajectory_ends[i]) +
           ", expected 0 (unknown), 1 (terminated) or 2 (truncated)");
    if (std::isinf(msg.trajectory_returns[i]))
      fail(t + "return is " + demoNumber(msg.trajectory_returns[i]) + ", expected a finite value or NaN (no reward)");
    next += msg.trajectory_lengths[i];
  }
  if (next != pairs)
    fail("the trajectories cover " + std::to_string(next) + " pairs, expected " + std::to_string(pairs) +
         " (observations / obs_dim)");
  for (size_t i = 0; i < msg.observations.size(); ++i)
    if (!std::isfinite(msg.observations[i]))
      fail("observations[" + std::to_string(i) + "] (pair " + std::to_string(i / od) + ", component " +
           std::to_string(i % od) + ") is " + demoNumber(msg.observations[i]) + ", expected a finite value");
  for (size_t i = 0; i < msg.has_next.size(); ++i) {
    if (msg.has_next[i] > 1)
      fail("has_next[" + std::to_string(i) + "] is " + std::to_string(msg.has_next[i]) + ", expected 0 or 1");
    for (size_t c = 0; msg.has_next[i] && c < od; ++c)
      if (!std::isfinite(msg.next_observations[i * od + c]))
        fail("next_observations[" + std::to_string(i * od + c) + "] (pair " + std::to_string(i) + ", component " +
             std::to_string(c) + ") is " + demoNumber(msg.next_observations[i * od + c]) + ", expected a finite value");
  }
  for (size_t i = 0; i < msg.actions.size(); ++i)
    if (!std::isfinite(msg.actions[i]))
      fail("actions[" + std::to_string(i) + "] (pair " + std::to_string(i / ad) + ", component " +
           std::to_string(i % ad) + ") is " + demoNumber(msg.actions[i]) + ", expected a finite value");
  Demonstrations set;
  set.obs.resize(Eigen::Index(od), Eigen::Index(pairs));
  set.actions.resize(Eigen::Index(ad), Eigen::Index(pairs));
  if (pairs > 0) {
    std::memcpy(set.obs.data(), msg.observations.data(), sizeof(double) * msg.observations.size());
    std::memcpy(set.actions.data(), msg.actions.data(), sizeof(double) * msg.actions.size());
  }
  if (successors) {
    set.next_obs.resize(Eigen::Index(od), Eigen::Index(pairs));
    if (pairs > 0) std::memcpy(set.next_obs.data(), msg.next_observations.data(), sizeof(double) * pairs * od);
    set.has_next = msg.has_next;
  }
  for (size_t i = 0; i < k; ++i)
    set.trajectories.push_back(
        {Eigen::Index(msg.trajectory_starts[i]), Eigen::Index(msg.trajectory_lengths[i]), msg.trajectory_returns[i],
         msg.trajectory_ends.empty() ? EpisodeEnd::Unknown : EpisodeEnd(msg.trajectory_ends[i])});
  set.subsample = std::max<int>(1, int(msg.subsample));
  return set;
}

}  // namespace gail_vr
