// SAC's tanh-squashed Gaussian head: the log-probability against an independent change-of-variables
// formula and against the empirical density of its own samples, and the reparameterized gradient
// against finite differences (in double; the float head is the same code).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "gail_vr/core/squashed_gaussian.h"
#include "gradient_check.h"

using namespace gail_vr;
using gail_vr::testing::numericalGradient;
using gail_vr::testing::randomMatrix;
using gail_vr::testing::relativeError;

namespace {
Eigen::VectorXd bounds(double a, double b) { return (Eigen::VectorXd(2) << a, b).finished(); }
}  // namespace

// log pi(a) = log N(u; mean, std) - log |d a / d u| with u = atanh((a - centre) / half_range),
// computed here from the network's raw outputs with std::atanh, apart from the head's code.
TEST(SquashedGaussian, LogProbabilityIsTheChangeOfVariablesOfTheGaussian) {
  Rng rng(4);
  const Eigen::VectorXd low = bounds(-1.0, -0.4), high = bounds(1.0, 2.0);
  SquashedGaussianT<double> head(3, {8}, Activation::Tanh, low, high);
  head.net().initOrthogonal(rng, std::sqrt(2.0), 1.0);
  const Eigen::MatrixXd obs = randomMatrix(3, 50, rng);
  Eigen::MatrixXd actions;
  Eigen::VectorXd log_probs;
  head.sample(obs, rng, actions, log_probs);
  const Eigen::MatrixXd out = head.net().forward(obs);
  for (Eigen::Index b = 0; b < obs.cols(); ++b) {
    double expected = 0;
    for (int i = 0; i < 2; ++i) {
      const double centre = (low[i] + high[i]) / 2, half = (high[i] - low[i]) / 2;
      const double squashed = (actions(i, b) - centre) / half, u = std::atanh(squashed);
      const double log_std = -5.0 + 3.5 * (std::tanh(out(2 + i, b)) + 1), std = std::exp(log_std);
      const double z = (u - out(i, b)) / std;
      expected += -0.5 * z * z - log_std - 0.5 * std::log(2 * M_PI) - std::log(half * (1 - squashed * squashed));
      EXPECT_GT(actions(i, b), low[i]);
      EXPECT_LT(actions(i, b), high[i]);
    }
    EXPECT_NEAR(log_probs[b], expected, 1e-6 * (1 + std::fabs(expected))) << "sample " << b;
  }
}

// exp(log pi) is the density the samples have: integrated (trapezoids over 400k sorted samples)
// from the smallest sample up to each decile's, it gives that decile's share of the samples.
TEST(SquashedGaussian, TheSamplesHaveTheDensityItReports) {
  Rng rng(8);
  SquashedGaussian head(1, {4}, Activation::Tanh, Eigen::VectorXd::Constant(1, -2.0),
                        Eigen::VectorXd::Constant(1, 3.0));
  head.net().params().setZero();
  head.net().params()[head.net().numParams() - 2] = 0.4f;  // output bias: mean 0.4
  head.net().params()[head.net().numParams() - 1] = 0.1f;  // raw log-std: log_std = -5 + 3.5 (tanh 0.1 + 1)
  const int n = 400000;
  Eigen::MatrixXf actions;
  Eigen::VectorXf log_probs;
  head.sample(Eigen::MatrixXf::Zero(1, n), rng, actions, log_probs);
  std::vector<std::pair<double, double>> points(static_cast<size_t>(n));  // (action, density)
  for (int k = 0; k < n; ++k) points[size_t(k)] = {double(actions(0, k)), std::exp(double(log_probs[k]))};
  std::sort(points.begin(), points.end());
  double mass = 0;
  for (int k = 1; k < n; ++k) {
    mass += 0.5 * (points[size_t(k)].second + points[size_t(k - 1)].second) *
            (points[size_t(k)].first - points[size_t(k - 1)].first);
    if (k % (n / 10) == 0) EXPECT_NEAR(mass, double(k) / n, 0.005) << "decile " << k / (n / 10);
  }
  EXPECT_NEAR(mass, 1.0, 0.005);
  EXPECT_GT(points.front().first, -2.0);
  EXPECT_LT(points.back().first, 3.0);
}

// L = sum(C .* actions) + sum(w .* log_probs) over a reparameterized sample (the same eps for
// every evaluation): the gradient backward() adds equals central finite differences.
TEST(SquashedGaussian, ReparameterizedGradientMatchesFiniteDifferences) {
  Rng rng(2);
  SquashedGaussianT<double> head(4, {6, 5}, Activation::Tanh, bounds(-1.0, -3.0), bounds(1.0, 0.5));
  head.net().initOrthogonal(rng, std::sqrt(2.0), 1.0);
  head.net().params() += 0.2 * randomMatrix(head.net().numParams(), 1, rng);
  const Eigen::MatrixXd obs = randomMatrix(4, 7, rng), C = randomMatrix(2, 7, rng);
  const Eigen::VectorXd w = randomMatrix(7, 1, rng);
  Eigen::MatrixXd actions;
  Eigen::VectorXd log_probs;
  auto loss = [&] {
    Rng same(99);
    head.sample(obs, same, actions, log_probs);
    return actions.cwiseProduct(C).sum() + log_probs.dot(w);
  };
  loss();
  head.net().zeroGrad();
  head.backward(C, w);
  const Eigen::VectorXd analytic = head.net().grad();
  const Eigen::VectorXd numeric = numericalGradient(head.net().params(), loss);
  EXPECT_LT(relativeError(analytic, numeric), 1e-7);
}

TEST(SquashedGaussian, BadBoundsAndGradientShapesAreRefused) {
  EXPECT_THROW(SquashedGaussian(2, {4}, Activation::Tanh, bounds(-1, 1), bounds(1, 1)), std::invalid_argument);
  EXPECT_THROW(SquashedGaussian(2, {4}, Activation::Tanh, bounds(-1, -INFINITY), bounds(1, 1)), std::invalid_argument);
  SquashedGaussian head(2, {4}, Activation::Tanh, bounds(-1, -1), bounds(1, 1));
  Rng rng(1);
  Eigen::MatrixXf a;
  Eigen::VectorXf lp;
  head.sample(Eigen::MatrixXf::Zero(2, 3), rng, a, lp);
  EXPECT_THROW(head.backward(Eigen::MatrixXf::Zero(2, 4), Eigen::VectorXf::Zero(4)), std::invalid_argument);
}
