#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "gail_vr/core/rollout.h"
#include "gradient_check.h"

using namespace gail_vr;
using gail_vr::testing::numericalGradient;
using gail_vr::testing::relativeError;

namespace {

// One env, 5 steps: a termination at t=1, a time-limit truncation at t=3 (final-obs value 4.0),
// and the rollout's end at t=4 (next-obs value 0.5).
RolloutBuffer handTrajectory() {
  RolloutBuffer b(1, 5, 1, 1);
  b.rewards << 1, 2, 3, 4, 5;
  b.values << 0.5, 1.0, 1.5, 2.0, 2.5;
  b.terminated = {0, 1, 0, 0, 0};
  b.truncated = {0, 0, 0, 1, 0};
  b.bootstrap_values << 0, 0, 0, 4.0, 0.5;
  return b;
}

TEST(Gae, EqualsHandComputedValuesWithTerminationAndTruncation) {
  RolloutBuffer b = handTrajectory();
  const double g = 0.9, l = 0.8;
  b.computeGae(g, l);
  // Segment [0,1] ends in a termination: delta1 = 2 - 1 = 1; delta0 = 1 + 0.9*1 - 0.5 = 1.4.
  const double a1 = 1.0, a0 = 1.4 + g * l * a1;
  // Segment [2,3] is truncated: delta3 = 4 + 0.9*4 - 2 = 5.6; delta2 = 3 + 0.9*2 - 1.5 = 3.3.
  const double a3 = 5.6, a2 = 3.3 + g * l * a3;
  // Segment [4] is cut by the rollout's end: delta4 = 5 + 0.9*0.5 - 2.5 = 2.95.
  const double a4 = 2.95;
  const double expected[5] = {a0, a1, a2, a3, a4};
  for (int i = 0; i < 5; ++i) {
    EXPECT_NEAR(b.advantages[i], expected[i], 1e-12) << i;
    EXPECT_NEAR(b.returns[i], expected[i] + b.values[i], 1e-12) << i;
  }
}

TEST(Gae, InterleavesEnvsTimeMajor) {
  // Two envs; env 1 terminates at t=0. With lambda = 1, gamma = 1 the advantage is the
  // undiscounted reward-to-go (plus bootstrap) minus the value.
  RolloutBuffer b(2, 2, 1, 1);
  b.rewards << 1, 10, 2, 20;  // (t0,e0) (t0,e1) (t1,e0) (t1,e1)
  b.values << 0, 0, 0, 0;
  b.terminated = {0, 1, 0, 0};
  b.truncated = {0, 0, 0, 0};
  b.bootstrap_values << 0, 0, 3, 7;
  b.computeGae(1.0, 1.0);
  EXPECT_DOUBLE_EQ(b.advantages[0], 1 + 2 + 3);
  EXPECT_DOUBLE_EQ(b.advantages[1], 10);
  EXPECT_DOUBLE_EQ(b.advantages[2], 2 + 3);
  EXPECT_DOUBLE_EQ(b.advantages[3], 20 + 7);
}

TEST(VarianceTerm, EqualsHandComputedValue) {
  const RolloutBuffer b = handTrajectory();
  const double g = 0.9;
  const VarianceTerm t = varianceTerm(b, b.rewards, g);
  // Rhat: [1 + 0.9*2, 2, 3 + 0.9*(4 + 0.9*4), 4 + 0.9*4, 5 + 0.9*0.5]
  const double rhat[5] = {2.8, 2.0, 3 + 0.9 * 7.6, 7.6, 5.45};
  double f = 0, dev[5];
  for (int i = 0; i < 5; ++i) {
    dev[i] = rhat[i] - b.values[i];
    f += dev[i] * dev[i] / 5.0;
  }
  EXPECT_NEAR(t.f, f, 1e-12);
  EXPECT_NEAR(t.g[0], 0.4 * dev[0], 1e-12);
  EXPECT_NEAR(t.g[1], 0.4 * (dev[1] + g * dev[0]), 1e-12);
  EXPECT_NEAR(t.g[2], 0.4 * dev[2], 1e-12);
  EXPECT_NEAR(t.g[3], 0.4 * (dev[3] + g * dev[2]), 1e-12);
  EXPECT_NEAR(t.g[4], 0.4 * dev[4], 1e-12);
}

// f(w) through r = softplus(logit(w)) for a random rollout of 3 envs x 40 steps with terminations
// and truncations: the gradient sum_t g_t dr_t/dr equals central differences of f in the rewards.
TEST(VarianceTerm, GradientMatchesFiniteDifferencesOnRandomRollout) {
  Rng rng(5);
  RolloutBuffer b(3, 40, 1, 1);
  for (Eigen::Index i = 0; i < b.size(); ++i) {
    b.rewards[i] = rng.normal();
    b.values[i] = rng.normal();
    b.bootstrap_values[i] = rng.normal();
    const double u = rng.uniform();
    b.terminated[i] = u < 0.05;
    b.truncated[i] = !b.terminated[i] && u < 0.1;
  }
  int ends = 0;
  for (Eigen::Index i = 0; i < b.size(); ++i) ends += b.terminated[i] + b.truncated[i];
  ASSERT_GT(ends, 4);
  const double gamma = 0.97;
  for (bool centered : {false, true}) {
    const VarianceTerm t = varianceTerm(b, b.rewards, gamma, centered);
    Eigen::VectorXd r = b.rewards;
    const Eigen::VectorXd numeric = numericalGradient(
        r, [&] { return varianceTerm(b, r, gamma, centered).f; }, 1e-5);
    EXPECT_LT(relativeError(t.g, numeric), 1e-9) << (centered ? "centered" : "plain");
  }
  // One more unit of reward on every step more than doubles the plain f (the mean square grows
  // with the deviations' common shift) on this rollout, and not the centered one (their variance).
  Eigen::VectorXd up = b.rewards.array() + 1.0;
  EXPECT_GT(varianceTerm(b, up, gamma).f, 2 * varianceTerm(b, b.rewards, gamma).f);
  EXPECT_LT(varianceTerm(b, up, gamma, true).f, 2 * varianceTerm(b, b.rewards, gamma, true).f);
}

// Two envs, 3 steps, gamma 0.5, env 0's return carried in from the rollout before (1) and env 1's
// episode ending at t=0. The discounted returns, time-major:
//   t0: 0.5*1 + 1 = 1.5, 2 (then restarts);  t1: 0.5*1.5 + 2 = 2.75, 4;  t2: 0.5*2.75 + 4 = 5.375, 0.5*4 + 0 = 2.
RolloutBuffer handReturnsRollout(Eigen::VectorXd& running) {
  RolloutBuffer b(2, 3, 1, 1);
  b.rewards << 1, 2, 2, 4, 4, 0;
  b.terminated = {0, 1, 0, 0, 0, 0};
  b.truncated = {0, 0, 0, 0, 0, 0};
  running = (Eigen::VectorXd(2) << 1, 0).finished();
  return b;
}

TEST(RewardScaling, BatchReturnStdDividesByThisRolloutsReturnStdAndClips) {
  Eigen::VectorXd running;
  RolloutBuffer b = handReturnsRollout(running);
  const Eigen::VectorXd raw = b.rewards;
  const Eigen::VectorXd returns = (Eigen::VectorXd(6) << 1.5, 2, 2.75, 4, 5.375, 2).finished();
  const double scale = 1.0 / std::sqrt(variance(returns) + 1e-8);  // variance 1.8216...: scale 0.741
  scaleRewardsByReturnStd(b, 0.5, 2.0, running, nullptr);
  for (int i = 0; i < 6; ++i) EXPECT_DOUBLE_EQ(b.rewards[i], std::min(raw[i] * scale, 2.0)) << i;
  EXPECT_DOUBLE_EQ(b.rewards[3], 2.0);  // 4 * 0.741 = 2.96, clipped
  EXPECT_DOUBLE_EQ(running[0], 5.375);  // carried into the next rollout
  EXPECT_DOUBLE_EQ(running[1], 2.0);
}

TEST(RewardScaling, ReturnStdDividesByTheStdOfEveryReturnSoFar) {
  Eigen::VectorXd running;
  RolloutBuffer b = handReturnsRollout(running);
  RunningNormalizer history(1);
  scaleRewardsByReturnStd(b, 0.5, 100.0, running, &history);
  // Step t is scaled by the std of the returns up to and including t's: population variances
  // 0.0625 ({1.5, 2}), 0.88671875 (and {2.75, 4}), then all six's.
  const Eigen::VectorXd all = (Eigen::VectorXd(6) << 1.5, 2, 2.75, 4, 5.375, 2).finished();
  const double var[3] = {0.0625, 0.88671875, variance(all)};
  const double raw[6] = {1, 2, 2, 4, 4, 0};
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(b.rewards[i], raw[i] / std::sqrt(var[i / 2] + 1e-8), 1e-12) << i;
  EXPECT_DOUBLE_EQ(history.count(), 6.0);
}

TEST(Rollout, ExplainedVarianceAndVariance) {
  const Eigen::VectorXd y = (Eigen::VectorXd(4) << 1, 2, 3, 4).finished();
  EXPECT_DOUBLE_EQ(variance(y), 1.25);
  EXPECT_DOUBLE_EQ(explainedVariance(y, y), 1.0);
  EXPECT_DOUBLE_EQ(explainedVariance(Eigen::VectorXd::Constant(4, 2.5), y), 0.0);
  EXPECT_TRUE(std::isnan(explainedVariance(y, Eigen::VectorXd::Ones(4))));
}

}  // namespace
