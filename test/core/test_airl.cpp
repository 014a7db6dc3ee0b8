#include <gtest/gtest.h>

#include <cmath>

#include "gail_vr/core/airl.h"
#include "gradient_check.h"

using namespace gail_vr;
using gail_vr::testing::numericalGradient;
using gail_vr::testing::randomMatrix;
using gail_vr::testing::relativeError;

namespace {

DiscriminatorConfig netConfig(std::vector<int> hidden) {
  DiscriminatorConfig c;
  c.hidden = std::move(hidden);
  return c;
}

// Packed columns of random transitions, some terminal.
Eigen::MatrixXd randomTransitions(const AirlDiscriminator& d, int obs_dim, int act_dim, int n, Rng& rng) {
  Eigen::VectorXd continues(n), log_probs = randomMatrix(n, 1, rng);
  for (int i = 0; i < n; ++i) continues[i] = i % 3 == 0 ? 0.0 : 1.0;
  Eigen::MatrixXd x;
  d.pack(randomMatrix(obs_dim, n, rng), randomMatrix(act_dim, n, rng), randomMatrix(obs_dim, n, rng), continues,
         log_probs, x);
  return x;
}

// g(s, a) = 2 s + 3 a + 1 and h(s) = 4 s - 1 (linear nets, Mlp layout W then b), gamma 0.9:
// the transition s = 0.5, a = -1, s' = 2 with log pi = -0.7 has g = -1, h(s) = 1, h(s') = 7,
// f = -1 + 0.9 * 7 - 1 = 4.3 and reward f - log pi = 5.0; ended in a terminal state, f = -2.
TEST(Airl, HandComputedTransition) {
  Rng rng(1);
  AirlDiscriminator d(1, 1, netConfig({}), false, 0.9, rng);
  d.g().params() << 2, 3, 1;
  d.h().params() << 4, -1;
  Eigen::MatrixXd x;
  d.pack(Eigen::MatrixXd::Constant(1, 2, 0.5), Eigen::MatrixXd::Constant(1, 2, -1.0),
         Eigen::MatrixXd::Constant(1, 2, 2.0), Eigen::Vector2d(1.0, 0.0), Eigen::Vector2d(-0.7, -0.7), x);
  const Eigen::VectorXd f = d.f(x), r = d.reward(x);
  EXPECT_NEAR(f[0], 4.3, 1e-12);
  EXPECT_NEAR(r[0], 5.0, 1e-12);
  EXPECT_NEAR(f[1], -2.0, 1e-12);
  EXPECT_NEAR(r[1], -1.3, 1e-12);
  // The reward is log D - log(1 - D) of D = exp(f) / (exp(f) + pi(a|s)).
  const double D = std::exp(4.3) / (std::exp(4.3) + std::exp(-0.7));
  EXPECT_NEAR(r[0], std::log(D) - std::log(1 - D), 1e-9);
  // g alone, the transferable reward.
  EXPECT_NEAR(d.learnedReward(d.gInput(Eigen::MatrixXd::Constant(1, 1, 0.5), Eigen::MatrixXd::Constant(1, 1, -1.0)))[0],
              -1.0, 1e-12);
}

// The shaping telescopes: over one trajectory s_0 .. s_K, sum_t gamma^t (f_t - g_t) is
// gamma^K h(s_K) - h(s_0), or -h(s_0) when it ends in a terminal state, whatever g and h are.
TEST(Airl, ShapingTelescopesAlongATrajectory) {
  Rng rng(2);
  const int od = 3, ad = 2, K = 6;
  const double gamma = 0.95;
  for (bool state_only : {false, true})
    for (bool terminal : {false, true}) {
      AirlDiscriminator d(od, ad, netConfig({8, 8}), state_only, gamma, rng);
      const Eigen::MatrixXd states = randomMatrix(od, K + 1, rng), actions = randomMatrix(ad, K, rng);
      Eigen::VectorXd continues = Eigen::VectorXd::Ones(K);
      if (terminal) continues[K - 1] = 0;
      Eigen::MatrixXd x;
      d.pack(states.leftCols(K), actions, states.rightCols(K), continues, randomMatrix(K, 1, rng), x);
      const Eigen::VectorXd f = d.f(x), g = d.learnedReward(d.gInput(states.leftCols(K), actions));
      double shaped = 0;
      for (int t = 0; t < K; ++t) shaped += std::pow(gamma, t) * (f[t] - g[t]);
      const Eigen::VectorXd h = d.h().forward(states).row(0).transpose();
      const double expected = (terminal ? 0.0 : std::pow(gamma, K) * h[K]) - h[0];
      EXPECT_NEAR(shaped, expected, 1e-10) << "state_only " << state_only << " terminal " << terminal;
    }
}

class AirlGradient : public ::testing::TestWithParam<std::tuple<bool, bool>> {};

// The minibatch loss (BCE on f - log pi, plus the variance-weight term) against central
// differences in g's and h's weights.
TEST_P(AirlGradient, LossGradientMatchesFiniteDifferences) {
  const auto [state_only, weighted] = GetParam();
  Rng rng(3);
  const int od = 4, ad = 2;
  AirlDiscriminator d(od, ad, netConfig({10, 9}), state_only, 0.9, rng);
  const Eigen::MatrixXd expert = randomTransitions(d, od, ad, 7, rng), policy = randomTransitions(d, od, ad, 6, rng);
  const Eigen::VectorXd weights = 0.3 * randomMatrix(6, 1, rng);
  const Eigen::VectorXd* w = weighted ? &weights : nullptr;
  d.lossAndGradient(expert, policy, w);
  const Eigen::VectorXd g_analytic = d.g().grad(), h_analytic = d.h().grad();
  auto loss = [&] { return d.lossAndGradient(expert, policy, w); };
  EXPECT_LT(relativeError(g_analytic, numericalGradient(d.g().params(), loss)), 1e-6);
  EXPECT_LT(relativeError(h_analytic, numericalGradient(d.h().params(), loss)), 1e-6);
  EXPECT_GT(h_analytic.norm(), 0.0);
}

INSTANTIATE_TEST_SUITE_P(Forms, AirlGradient,
                         ::testing::Values(std::make_tuple(false, false), std::make_tuple(false, true),
                                           std::make_tuple(true, true)));

// On separable transitions (the expert's actions +1, the policy's -1) the shared minibatch loop
// trains it to tell them apart.
TEST(Airl, UpdateSeparatesExpertFromPolicy) {
  Rng rng(4);
  const int od = 2, ad = 1, n = 256;
  DiscriminatorConfig c = netConfig({16});
  c.optimizer.learning_rate = 3e-3;
  AirlDiscriminator d(od, ad, c, false, 0.9, rng);
  auto transitions = [&](double action) {
    Eigen::MatrixXd x;
    d.pack(randomMatrix(od, n, rng), Eigen::MatrixXd::Constant(ad, n, action), randomMatrix(od, n, rng),
           Eigen::VectorXd::Ones(n), Eigen::VectorXd::Constant(n, -1.0), x);
    return x;
  };
  const Eigen::MatrixXd expert = transitions(1.0), policy = transitions(-1.0);
  DiscriminatorStepStats s;
  for (int i = 0; i < 100; ++i) s = d.update(expert, policy, 1, 4, rng);
  EXPECT_GT(s.expert_accuracy, 0.95);
  EXPECT_GT(s.policy_accuracy, 0.95);
  EXPECT_LT(s.loss, 0.3);
  EXPECT_GT(d.reward(expert).mean(), d.reward(policy).mean());
}

TEST(Airl, PackRefusesInconsistentShapes) {
  Rng rng(5);
  AirlDiscriminator d(2, 1, netConfig({4}), false, 0.9, rng);
  Eigen::MatrixXd x;
  EXPECT_THROW(d.pack(Eigen::MatrixXd::Zero(2, 3), Eigen::MatrixXd::Zero(1, 3), Eigen::MatrixXd::Zero(2, 2),
                      Eigen::VectorXd::Ones(3), Eigen::VectorXd::Zero(3), x),
               std::invalid_argument);
  EXPECT_THROW(d.pack(Eigen::MatrixXd::Zero(3, 3), Eigen::MatrixXd::Zero(1, 3), Eigen::MatrixXd::Zero(3, 3),
                      Eigen::VectorXd::Ones(3), Eigen::VectorXd::Zero(3), x),
               std::invalid_argument);
}

}  // namespace
