#pragma once
// A 1-D point mass for learning tests: state (x, v), force a in [-1, 1],
//   v' = v + a dt, x' = x + v' dt, dt = 0.1; reward -(x'^2 + 0.1 v'^2 + 0.01 a^2) + 1
// (alive bonus). It terminates when |x| > 3, truncates after max_steps. Start x ~ U(-1, 1), v ~ U(-0.2, 0.2).
// Observation layout: [0] x, [1] v.
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>

#include <vector>

#include "gail_vr/core/demonstrations.h"
#include "gail_vr/core/rng.h"
#include "gail_vr/core/vec_env.h"

namespace gail_vr::testing {

class PointMassEnv : public VecEnv {
public:
  PointMassEnv(int num_envs, uint64_t seed, int max_steps = 50)
      : n_(num_envs), max_steps_(max_steps), rng_(seed), state_(2, num_envs), steps_(num_envs, 0) {}

  int numEnvs() const override { return n_; }
  int obsDim() const override { return 2; }
  int actDim() const override { return 1; }
  Eigen::VectorXd actionLow() const override { return Eigen::VectorXd::Constant(1, -1.0); }
  Eigen::VectorXd actionHigh() const override { return Eigen::VectorXd::Constant(1, 1.0); }

  void reset(Eigen::MatrixXd& obs) override {
    for (int e = 0; e < n_; ++e) resetEnv(e);
    obs = state_;
  }

  void stepRange(int first, const Eigen::MatrixXd& actions, StepResult& out) override {
    const int n = int(actions.cols());
    checkEnvRange(first, n, n_);
    out.obs.resize(2, n);
    out.final_obs.resize(2, n);
    out.reward.resize(n);
    out.terminated.assign(n, 0);
    out.truncated.assign(n, 0);
    out.diverged.clear();
    for (int j = 0; j < n; ++j) {
      const int e = first + j;
      const double a = std::max(-1.0, std::min(1.0, actions(0, j)));
      double& x = state_(0, e);
      double& v = state_(1, e);
      v += a * kDt;
      x += v * kDt;
      out.reward[j] = 1.0 - (x * x + 0.1 * v * v + 0.01 * a * a);
      ++steps_[e];
      out.terminated[j] = std::abs(x) > 3.0;
      out.truncated[j] = !out.terminated[j] && steps_[e] >= max_steps_;
      out.final_obs.col(j) = state_.col(e);
      if (out.terminated[j] || out.truncated[j]) resetEnv(e);
    }
    out.obs = state_.middleCols(first, n);
  }

  std::string saveState() const override {
    std::ostringstream out;
    out << rng_.state() << '\n';
    for (int e = 0; e < n_; ++e)
      out << hexfloat(state_(0, e)) << ' ' << hexfloat(state_(1, e)) << ' ' << steps_[e] << ' ';
    return out.str();
  }
  void loadState(const std::string& s) override {
    std::istringstream in(s);
    std::string rng_state;
    std::getline(in, rng_state);
    rng_.setState(rng_state);
    for (int e = 0; e < n_; ++e) {
      std::string x, v;
      in >> x >> v >> steps_[e];
      state_(0, e) = std::strtod(x.c_str(), nullptr);
      state_(1, e) = std::strtod(v.c_str(), nullptr);
    }
  }

  // The scripted expert: a PD controller.
  static Eigen::MatrixXd expertAction(const Eigen::MatrixXd& obs) {
    return (-1.5 * obs.row(0) - 1.8 * obs.row(1)).cwiseMax(-1.0).cwiseMin(1.0);
  }

private:
  static constexpr double kDt = 0.1;
  static std::string hexfloat(double v) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%a", v);
    return buf;
  }
  void resetEnv(int e) {
    state_(0, e) = rng_.uniform(-1.0, 1.0);
    state_(1, e) = rng_.uniform(-0.2, 0.2);
    steps_[e] = 0;
  }
  int n_, max_steps_;
  Rng rng_;
  Eigen::MatrixXd state_;
  std::vector<int> steps_;
};

// Demonstrations of the scripted PD expert: whole episodes, with their true returns and ends.
// A point mass whose rewards become `bad` (NaN, or a huge value) from env step `bad_after` on,
// counted over all its envs: a learner trained on them diverges.
class BadRewardPointMass : public PointMassEnv {
public:
  BadRewardPointMass(int num_envs, uint64_t seed, int64_t bad_after, double bad)
      : PointMassEnv(num_envs, seed), bad_after_(bad_after), bad_(bad) {}
  void stepRange(int first, const Eigen::MatrixXd& actions, StepResult& out) override {
    PointMassEnv::stepRange(first, actions, out);
    steps_ += actions.cols();
    if (steps_ > bad_after_) out.reward.setConstant(bad_);
  }

private:
  int64_t bad_after_, steps_ = 0;
  double bad_;
};

inline Demonstrations expertDemos(int episodes, uint64_t seed, int max_steps = 50) {
  PointMassEnv env(1, seed, max_steps);
  Demonstrations demos;
  Eigen::MatrixXd obs;
  env.reset(obs);
  StepResult step;
  std::vector<Eigen::VectorXd> o, a;
  double ret = 0;
  while (int(demos.trajectories.size()) < episodes) {
    const Eigen::MatrixXd act = PointMassEnv::expertAction(obs);
    o.push_back(obs.col(0));
    a.push_back(act.col(0));
    env.step(act, step);
    ret += step.reward[0];
    if (step.terminated[0] || step.truncated[0]) {
      Eigen::MatrixXd O(2, Eigen::Index(o.size())), A(1, Eigen::Index(a.size()));
      for (size_t k = 0; k < o.size(); ++k) {
        O.col(Eigen::Index(k)) = o[k];
        A.col(Eigen::Index(k)) = a[k];
      }
      demos.add(O, A, ret, step.terminated[0] ? EpisodeEnd::Terminated : EpisodeEnd::Truncated);
      o.clear();
      a.clear();
      ret = 0;
    }
    obs = step.obs;
  }
  return demos;
}

}  // namespace gail_vr::testing
