#include "gail_vr/core/stats_log.h"

#include "gail_vr/core/algorithm.h"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace gail_vr {

namespace {
// name, value pairs in column order.
template <typename F>
void forEachScalar(const IterationStats& s, F&& f) {
#define GAIL_VR_VISIT(name, value) f(#name, double(value));
  GAIL_VR_ITERATION_SCALARS(GAIL_VR_VISIT)
#undef GAIL_VR_VISIT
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

std::vector<std::string> iterationScalarNames() {
  std::vector<std::string> names;
  forEachScalar(IterationStats{}, [&](const char* name, double) { names.push_back(name); });
  return names;
}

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

std::string progressLine(const IterationStats& s, int64_t total_env_steps, double average_steps_per_sec,
                         const std::string& algorithm) {
  char buf[256];
  const double pct = 100.0 * double(s.env_steps) / double(total_env_steps);
  const double eta = double(total_env_steps - s.env_steps) / average_steps_per_sec;
  const int n = std::snprintf(buf, sizeof buf,
                              "iter %4lld | %9lld/%lld steps (%5.1f%%) | %6.0f steps/s | ETA %7s | return %9.2f | ",
                              (long long)s.iteration, (long long)s.env_steps, (long long)total_env_steps, pct,
                              average_steps_per_sec, duration(eta).c_str(), s.true_return);
  char* rest = buf + n;
  const size_t room = sizeof buf - size_t(n);
  const AlgorithmRecipe& recipe = findAlgorithm(algorithm);
  if (recipe.offPolicy() && recipe.adversarial && !recipe.learns_from_rewards)  // mgail_replay: no critic
    std::snprintf(rest, room, "d_loss %7.4f | model loss %8.4g", s.d_loss, s.model_loss);
  else if (recipe.offPolicy() && recipe.adversarial)
    std::snprintf(rest, room, "q %8.2f | d_loss %7.4f | adv var %9.4g", 0.5 * (s.off.q1 + s.off.q2), s.d_loss,
                  s.advantage_variance);
  else if (recipe.offPolicy())
    std::snprintf(rest, room, "q %8.2f | critic loss %8.4g", 0.5 * (s.off.q1 + s.off.q2), s.off.critic_loss);
  else if (recipe.adversarial)
    std::snprintf(rest, room, "d_loss %7.4f | adv var %9.4g", s.d_loss, s.advantage_variance);
  else if (!recipe.learns_from_rewards)  // bc, dagger: they clone actions
    std::snprintf(rest, room, "bc nll %8.4f", s.bc.train_nll);
  else
    std::snprintf(rest, room, "value loss %8.4g | adv var %9.4g", s.ppo.value_loss, s.advantage_variance);
  return buf;
}

}  // namespace gail_vr
