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
    set.trajectories.push_back({start, len, ep.ret});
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
