#include "gail_vr/demo/episode_assembler.h"

#include <cstring>

#include "reader_checks.h"

namespace gail_vr {

TransitionAssembler::TransitionAssembler(std::string source, std::string topic, DemoDim obs_dim, DemoDim act_dim)
    : source_(std::move(source)),
      topic_(std::move(topic)),
      obs_dim_(std::move(obs_dim)),
      act_dim_(std::move(act_dim)) {}

bool TransitionAssembler::add(uint32_t key, const gail_vr::Transition& m, const ros::Time& t, int64_t index) {
  auto fail = [&](const std::string& detail) {
    throw DemonstrationError(source_, topic_, index,
                             "episode " + std::to_string(m.episode) + " step " + std::to_string(m.step) +
                                 " (t = " + seconds(t) + "): " + detail);
  };
  DemoDim obs_dim = obs_dim_, act_dim = act_dim_;  // committed with the message
  checkDim(obs_dim, m.observation.size(), "observation", index, fail);
  checkDim(act_dim, m.action.size(), "action", index, fail);
  checkFinite(m.observation, "observation", fail);
  checkFinite(m.action, "action", fail);
  if (!std::isfinite(m.reward)) fail("reward is " + demoNumber(m.reward) + ", expected a finite value");
  const auto found = episodes_.find(key);
  if (found == episodes_.end()) {
    if (m.step != 0) fail("the episode's first message has step " + std::to_string(m.step) + ", expected step 0");
  } else {
    const AssembledEpisode& ep = found->second;
    if (ep.ended)
      fail("the episode already ended at step " + std::to_string(ep.last_step) + " (message " +
           std::to_string(ep.last_index) + ", " + (ep.terminated ? "terminated" : "truncated") +
           "), expected no further step");
    if (m.step != ep.last_step + 1)
      fail("step numbering gap: expected step " + std::to_string(ep.last_step + 1) + ", got step " +
           std::to_string(m.step) + " (previous message " + std::to_string(ep.last_index) + ")");
    if (m.header.stamp < ep.last_stamp)
      fail("time goes backwards: header.stamp is " + seconds(m.header.stamp) +
           ", expected >= " + seconds(ep.last_stamp) + " (step " + std::to_string(ep.last_step) + ", message " +
           std::to_string(ep.last_index) + ")");
  }
  obs_dim_ = obs_dim;
  act_dim_ = act_dim;
  AssembledEpisode& ep = episodes_[key];
  ep.obs.insert(ep.obs.end(), m.observation.begin(), m.observation.end());
  ep.act.insert(ep.act.end(), m.action.begin(), m.action.end());
  ep.ret += m.reward;
  ep.ended = m.terminated || m.truncated;
  ep.terminated = m.terminated;
  ep.last_step = m.step;
  ep.last_stamp = m.header.stamp;
  ep.last_index = index;
  ep.last_time = t;
  return ep.ended;
}

void TransitionAssembler::drop(uint32_t key) { episodes_.erase(key); }

AssembledEpisode TransitionAssembler::take(uint32_t key) {
  AssembledEpisode ep = std::move(episodes_.at(key));
  episodes_.erase(key);
  return ep;
}

std::vector<AssembledEpisode> TransitionAssembler::wholeEpisodes() const {
  for (const auto& [number, ep] : episodes_)
    if (!ep.ended)
      throw DemonstrationError(source_, topic_, ep.last_index,
                               "truncated bag: episode " + std::to_string(number) + " stops at step " +
                                   std::to_string(ep.last_step) + " (t = " + seconds(ep.last_time) +
                                   ") with neither terminated nor truncated set, expected its last step to end it");
  std::vector<AssembledEpisode> out;
  uint32_t expected = 0;
  for (const auto& [number, ep] : episodes_) {
    if (number != expected)
      throw DemonstrationError(source_, topic_, -1,
                               "episode numbers have a hole: the next episode after " +
                                   (expected == 0 ? std::string("the start") : std::to_string(expected - 1)) + " is " +
                                   std::to_string(number) + ", expected " + std::to_string(expected) +
                                   " (no message of episode " + std::to_string(expected) + ")");
    out.push_back(ep);
    ++expected;
  }
  return out;
}

JointStateAssembler::JointStateAssembler(std::string source, std::string state_topic, std::string action_topic,
                                         DemoDim obs_dim, DemoDim act_dim, double pair_tolerance, double episode_gap)
    : source_(std::move(source)),
      state_topic_(std::move(state_topic)),
      action_topic_(std::move(action_topic)),
      obs_dim_(std::move(obs_dim)),
      act_dim_(std::move(act_dim)),
      pair_tolerance_(pair_tolerance),
      episode_gap_(episode_gap) {}

void JointStateAssembler::addState(const sensor_msgs::JointState& m, const ros::Time& t, int64_t index) {
  auto fail = [&](const std::string& detail) {
    throw DemonstrationError(source_, state_topic_, index, "at t = " + seconds(t) + ": " + detail);
  };
  const bool first = states_.empty();
  const std::vector<std::string>& names = first ? m.name : names_;
  const bool with_velocity = first ? !m.velocity.empty() : with_velocity_;
  if (m.name != names) {
    size_t i = 0;
    while (i < m.name.size() && i < names.size() && m.name[i] == names[i]) ++i;
    fail("joint names differ from message " + std::to_string(states_.front().index) + ": name has " +
         std::to_string(m.name.size()) + " entries" +
         (i < m.name.size() && i < names.size()
              ? ", name[" + std::to_string(i) + "] is '" + m.name[i] + "', expected '" + names[i] + "'"
              : ", expected " + std::to_string(names.size())));
  }
  if (!m.name.empty() && m.name.size() != m.position.size())
    fail("position has " + std::to_string(m.position.size()) + " values, expected one per name (" +
         std::to_string(m.name.size()) + ")");
  if (with_velocity && m.velocity.size() != m.position.size())
    fail("velocity has " + std::to_string(m.velocity.size()) + " values, expected one per position (" +
         std::to_string(m.position.size()) + ")");
  if (!with_velocity && !m.velocity.empty())
    fail("velocity has " + std::to_string(m.velocity.size()) + " values, expected none (message " +
         std::to_string(states_.front().index) + " has none)");
  // effort (a measurement) is not part of the observation: the command is the action topic.
  DemoDim obs_dim = obs_dim_;  // committed with the message
  checkDim(obs_dim, m.position.size() + m.velocity.size(), with_velocity ? "position + velocity" : "position", index,
           fail);
  checkFinite(m.position, "position", fail);
  checkFinite(m.velocity, "velocity", fail);
  if (first) {
    names_ = m.name;
    with_velocity_ = with_velocity;
  }
  obs_dim_ = obs_dim;
  states_.push_back({t, m.header.stamp, index});
  positions_.insert(positions_.end(), m.position.begin(), m.position.end());
  positions_.insert(positions_.end(), m.velocity.begin(), m.velocity.end());
}

void JointStateAssembler::addAction(const std_msgs::Float64MultiArray& m, const ros::Time& t, int64_t index) {
  auto fail = [&](const std::string& detail) {
    throw DemonstrationError(source_, action_topic_, index, "at t = " + seconds(t) + ": " + detail);
  };
  if (m.layout.data_offset != 0) fail("layout.data_offset is " + std::to_string(m.layout.data_offset) + ", expected 0");
  if (!m.layout.dim.empty()) {
    size_t product = 1;
    for (const auto& d : m.layout.dim) product *= d.size;
    if (product != m.data.size())
      fail("layout.dim describes " + std::to_string(product) + " values, data has " + std::to_string(m.data.size()));
  }
  DemoDim act_dim = act_dim_;
  checkDim(act_dim, m.data.size(), "data", index, fail);
  checkFinite(m.data, "data", fail);
  act_dim_ = act_dim;
  actions_.push_back({t, ros::Time(), index});
  action_values_.insert(action_values_.end(), m.data.begin(), m.data.end());
}

std::vector<AssembledEpisode> JointStateAssembler::episodes() const {
  // One-to-one pairing in time order.
  struct Pair {
    size_t state, action;
  };
  std::vector<Pair> pairs;
  auto unpaired = [&](const std::string& topic, const Stamped& m, const std::string& other_topic,
                      const std::vector<Stamped>& others, size_t next_other) {
    std::string nearest = "none is left unpaired";
    if (next_other < others.size())
      nearest = "the next unpaired one is message " + std::to_string(others[next_other].index) +
                " at t = " + seconds(others[next_other].time);
    throw DemonstrationError(source_, topic, m.index,
                             "unpaired message at t = " + seconds(m.time) + ": expected a " + other_topic +
                                 " message within pair_tolerance = " + demoNumber(pair_tolerance_) + " s, " + nearest);
  };
  size_t i = 0, j = 0;
  while (i < states_.size() && j < actions_.size()) {
    const double dt = (states_[i].time - actions_[j].time).toSec();
    if (std::abs(dt) <= pair_tolerance_)
      pairs.push_back({i++, j++});
    else if (dt < 0)
      unpaired(state_topic_, states_[i], action_topic_, actions_, j);
    else
      unpaired(action_topic_, actions_[j], state_topic_, states_, i);
  }
  if (i < states_.size()) unpaired(state_topic_, states_[i], action_topic_, actions_, j);
  if (j < actions_.size()) unpaired(action_topic_, actions_[j], state_topic_, states_, i);

  std::vector<AssembledEpisode> out;
  const size_t od = size_t(obs_dim_.value), ad = size_t(act_dim_.value);
  for (size_t p = 0; p < pairs.size(); ++p) {
    const Stamped& s = states_[pairs[p].state];
    if (p == 0 || (s.time - states_[pairs[p - 1].state].time).toSec() > episode_gap_) {
      out.emplace_back();
    } else if (s.stamp < states_[pairs[p - 1].state].stamp) {
      const Stamped& prev = states_[pairs[p - 1].state];
      throw DemonstrationError(source_, state_topic_, s.index,
                               "at t = " + seconds(s.time) + ": time goes backwards: header.stamp is " +
                                   seconds(s.stamp) + ", expected >= " + seconds(prev.stamp) + " (message " +
                                   std::to_string(prev.index) + " of the same episode)");
    }
    AssembledEpisode& ep = out.back();
    ep.obs.insert(ep.obs.end(), positions_.begin() + long(pairs[p].state * od),
                  positions_.begin() + long((pairs[p].state + 1) * od));
    ep.act.insert(ep.act.end(), action_values_.begin() + long(pairs[p].action * ad),
                  action_values_.begin() + long((pairs[p].action + 1) * ad));
    ep.ret = std::nan("");
    ep.ended = true;
    ep.last_index = s.index;
    ep.last_time = s.time;
  }
  return out;
}

LoadedDemonstrations toDemonstrations(const std::vector<AssembledEpisode>& episodes, int obs_dim, int act_dim,
                                      DemonstrationSummary summary) {
  const Eigen::Index od = obs_dim, ad = act_dim;
  Eigen::Index total = 0;
  for (const AssembledEpisode& ep : episodes) total += Eigen::Index(ep.obs.size()) / od;
  LoadedDemonstrations out;
  Demonstrations& set = out.set;
  set.obs.resize(od, total);
  set.actions.resize(ad, total);
  Eigen::Index start = 0;
  for (const AssembledEpisode& ep : episodes) {
    const Eigen::Index len = Eigen::Index(ep.obs.size()) / od;
    // Column-major (dim x M) storage is pair after pair, as the episode's flat vectors.
    std::memcpy(set.obs.data() + start * od, ep.obs.data(), sizeof(double) * ep.obs.size());
    std::memcpy(set.actions.data() + start * ad, ep.act.data(), sizeof(double) * ep.act.size());
    const EpisodeEnd end = summary.format != BagFormat::kNative ? EpisodeEnd::Unknown
                           : ep.terminated                      ? EpisodeEnd::Terminated
                                                                : EpisodeEnd::Truncated;
    set.trajectories.push_back({start, len, ep.ret, end});
    summary.returns.push_back(ep.ret);
    summary.lengths.push_back(int64_t(len));
    if (summary.format == BagFormat::kNative) ++(ep.terminated ? summary.num_terminated : summary.num_truncated);
    start += len;
  }
  set.deriveSuccessors();
  summary.obs_dim = obs_dim;
  summary.act_dim = act_dim;
  summary.num_trajectories = int64_t(set.trajectories.size());
  summary.num_pairs = int64_t(total);
  out.summary = std::move(summary);
  return out;
}

}  // namespace gail_vr
