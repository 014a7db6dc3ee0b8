#include "gail_vr/core/stats_log.h"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace gail_vr {

namespace {
// name, value pairs in column order; one list so header and rows cannot drift apart.
template <typename F>
void forEachScalar(const IterationStats& s, F&& f) {
  f("iteration", double(s.iteration));
  f("env_steps", double(s.env_steps));
  f("env_steps_per_sec", s.env_steps_per_sec);
  f("learning_rate", s.learning_rate);
  f("episodes", double(s.episodes));
  f("diverged_envs", double(s.diverged_envs));
  f("true_return", s.true_return);
  f("d_loss", s.d_loss);
  f("disc_gp", s.disc_gp);
  f("vr_term", s.vr_term);
  f("disc_expert_accuracy", s.disc_expert_accuracy);
  f("disc_policy_accuracy", s.disc_policy_accuracy);
  f("reward_mean", s.reward_mean);
  f("reward_std", s.reward_std);
  f("reward_median", s.reward_median);
  f("reward_min", s.reward_min);
  f("reward_max", s.reward_max);
  f("advantage_variance", s.advantage_variance);
  f("value_loss", s.ppo.value_loss);
  f("policy_loss", s.ppo.policy_loss);
  f("policy_grad_norm", s.ppo.policy_grad_norm);
  f("entropy", s.ppo.entropy);
  f("approx_kl", s.ppo.approx_kl);
  f("clip_fraction", s.ppo.clip_fraction);
  f("explained_variance", s.ppo.explained_variance);
  f("bc_train_nll", s.bc.train_nll);
  f("bc_validation_nll", s.bc.validation_nll);
}

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

std::string duration(double seconds) {
  if (!std::isfinite(seconds)) return "?";
  const long s = std::lround(seconds);
  char buf[32];
  if (s >= 3600)
    std::snprintf(buf, sizeof buf, "%ldh%02ldm", s / 3600, (s % 3600) / 60);
  else
    std::snprintf(buf, sizeof buf, "%ldm%02lds", s / 60, s % 60);
  return buf;
}
}  // namespace

std::string csvHeader(int histogram_bins) {
  std::ostringstream out;
  bool first = true;
  forEachScalar(IterationStats{}, [&](const char* name, double) {
    out << (first ? "" : ",") << name;
    first = false;
  });
  for (int b = 0; b < histogram_bins; ++b) out << ",hist_" << b;
  return out.str();
}

std::string csvRow(const IterationStats& s) {
  std::ostringstream out;
  bool first = true;
  forEachScalar(s, [&](const char*, double v) {
    out << (first ? "" : ",") << number(v);
    first = false;
  });
  for (double c : s.reward_histogram) out << ',' << number(c);
  return out.str();
}

std::string progressLine(const IterationStats& s, int64_t total_env_steps, double average_steps_per_sec) {
  char buf[256];
  const double pct = 100.0 * double(s.env_steps) / double(total_env_steps);
  const double eta = double(total_env_steps - s.env_steps) / average_steps_per_sec;
  std::snprintf(buf, sizeof buf,
                "iter %4lld | %9lld/%lld steps (%5.1f%%) | %6.0f steps/s | ETA %7s | return %9.2f | d_loss %7.4f | "
                "adv var %9.4g",
                (long long)s.iteration, (long long)s.env_steps, (long long)total_env_steps, pct, average_steps_per_sec,
                duration(eta).c_str(), s.true_return, s.d_loss, s.advantage_variance);
  return buf;
}

}  // namespace gail_vr
