#include "gail_vr/demo/summary.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace gail_vr {

namespace {

std::string line(const char* field, const std::string& value) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%-15s", (std::string(field) + ":").c_str());
  return buf + value + "\n";
}

std::string fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

}  // namespace

std::string formatSummary(const DemonstrationSummary& s) {
  std::string out;
  out += line("sources", s.sources.empty() ? "(none)" : joinSources(s.sources));
  out += line("format", bagFormatName(s.format));
  out += line("task", s.task.empty() ? "(not recorded)" : s.task);
  if (s.has_info)
    out +=
        line("policy", (s.policy.empty() ? std::string("(not recorded)") : s.policy) + " (" +
                           (s.deterministic ? "mean" : "sampled") + " actions, seed " + std::to_string(s.seed) + ")");
  else
    out += line("policy", "(no info message)");
  std::string traj = std::to_string(s.num_trajectories);
  if (s.format == BagFormat::kNative)
    traj += " (" + std::to_string(s.num_terminated) + " terminated, " + std::to_string(s.num_truncated) + " truncated)";
  else
    traj += " (split on time gaps)";
  out += line("trajectories", traj);
  out += line("pairs", std::to_string(s.num_pairs));
  out += line("obs_dim", std::to_string(s.obs_dim));
  out += line("act_dim", std::to_string(s.act_dim));
  if (s.lengths.empty()) {
    out += line("length", "n/a");
  } else {
    double mean = 0;
    for (int64_t l : s.lengths) mean += double(l) / double(s.lengths.size());
    out += line("length", "mean " + fixed(mean, 1) + " min " +
                              std::to_string(*std::min_element(s.lengths.begin(), s.lengths.end())) + " max " +
                              std::to_string(*std::max_element(s.lengths.begin(), s.lengths.end())));
  }
  const bool any_reward = std::any_of(s.returns.begin(), s.returns.end(), [](double r) { return !std::isnan(r); });
  if (!any_reward) {
    out += line("return", s.format == BagFormat::kJointState ? "n/a (the joint_state format has no reward)" : "n/a");
  } else {
    double mean = 0, var = 0, lo = s.returns[0], hi = s.returns[0];
    for (double r : s.returns) mean += r / double(s.returns.size());
    for (double r : s.returns) {
      var += (r - mean) * (r - mean) / double(s.returns.size());
      lo = std::min(lo, r);
      hi = std::max(hi, r);
    }
    out += line("return", "mean " + fixed(mean, 2) + " std " + fixed(std::sqrt(var), 2) + " min " + fixed(lo, 2) +
                              " max " + fixed(hi, 2));
  }
  return out;
}

}  // namespace gail_vr
