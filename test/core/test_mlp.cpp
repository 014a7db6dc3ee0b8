#include <gtest/gtest.h>

#include "gail_vr/core/fast_tanh.h"
#include "gail_vr/core/mlp.h"
#include "gradient_check.h"

using namespace gail_vr;
using gail_vr::testing::numericalGradient;
using gail_vr::testing::randomMatrix;
using gail_vr::testing::relativeError;

namespace {

class MlpGradient : public ::testing::TestWithParam<Activation> {};

TEST_P(MlpGradient, ParameterAndInputGradientsMatchFiniteDifferences) {
  Rng rng(1);
  Mlp net({5, 8, 7, 3}, GetParam());
  net.initOrthogonal(rng, std::sqrt(2.0), 1.0);
  net.params() += 0.1 * randomMatrix(net.numParams(), 1, rng);  // nonzero biases
  Eigen::MatrixXd X = randomMatrix(5, 6, rng);
  const Eigen::MatrixXd C = randomMatrix(3, 6, rng);  // L = sum(C .* out)
  auto loss = [&] { return net.forward(X).cwiseProduct(C).sum(); };

  net.forward(X);
  net.zeroGrad();
  Eigen::MatrixXd dX;
  net.backward(C, &dX);
  const Eigen::VectorXd analytic = net.grad();
  const Eigen::VectorXd numeric = numericalGradient(net.params(), loss);
  EXPECT_LT(relativeError(analytic, numeric), 1e-7);

  Eigen::VectorXd x = Eigen::Map<Eigen::VectorXd>(X.data(), X.size());
  const Eigen::VectorXd numeric_x = numericalGradient(x, [&] {
    X = Eigen::Map<Eigen::MatrixXd>(x.data(), 5, 6);
    return loss();
  });
  EXPECT_LT(relativeError(Eigen::Map<Eigen::VectorXd>(dX.data(), dX.size()), numeric_x), 1e-7);
}

// P = mean_b (|d out_b / d x_b| - 1)^2, the GP penalty; its weight gradient needs double backprop.
TEST_P(MlpGradient, DoubleBackpropOfInputGradientPenaltyMatchesFiniteDifferences) {
  Rng rng(2);
  Mlp net({4, 9, 6, 1}, GetParam());
  net.initOrthogonal(rng, std::sqrt(2.0), 1.0);
  net.params() += 0.1 * randomMatrix(net.numParams(), 1, rng);
  const Eigen::MatrixXd X = randomMatrix(4, 5, rng);
  auto penalty = [&] {
    net.forward(X);
    const Eigen::ArrayXd norms = net.inputGradient().colwise().norm().transpose().array();
    return (norms - 1.0).square().mean();
  };

  net.forward(X);
  const Eigen::MatrixXd G = net.inputGradient();
  const Eigen::ArrayXd norms = G.colwise().norm().transpose().array();
  const Eigen::ArrayXd scale = 2.0 / 5.0 * (norms - 1.0) / norms;
  net.zeroGrad();
  net.inputGradientBackward((G.array().rowwise() * scale.transpose()).matrix());
  const Eigen::VectorXd analytic = net.grad();
  const Eigen::VectorXd numeric = numericalGradient(net.params(), penalty);
  EXPECT_GT(analytic.norm(), 1e-3);
  EXPECT_LT(relativeError(analytic, numeric), 1e-6);
}

INSTANTIATE_TEST_SUITE_P(Activations, MlpGradient, ::testing::Values(Activation::Tanh, Activation::Relu));

// The float network is the double one's code: with the same (rounded) weights it gives the same
// outputs, gradients, input gradients and double-backprop gradients to float precision, so the
// double path's finite-difference checks above cover it. Its initialization draws the same numbers.
TEST_P(MlpGradient, FloatNetworkMatchesTheDoubleOneToFloatPrecision) {
  Rng rng(3), rng_f(3);
  Mlp net({5, 16, 16, 1}, GetParam());
  MlpF net_f({5, 16, 16, 1}, GetParam());
  net.initOrthogonal(rng, std::sqrt(2.0), 1.0);
  net_f.initOrthogonal(rng_f, std::sqrt(2.0), 1.0);
  EXPECT_LT((net_f.params().cast<double>() - net.params()).cwiseAbs().maxCoeff(), 1e-7);
  EXPECT_EQ(rng.next(), rng_f.next()) << "the same draws";
  net.params() = net_f.params().cast<double>();  // the same weights exactly
  const Eigen::MatrixXf X = randomMatrix(5, 32, rng).cast<float>();
  auto close = [](const auto& f, const Eigen::MatrixXd& d) {
    return (f.template cast<double>() - d).cwiseAbs().maxCoeff() / (1e-3 + d.cwiseAbs().maxCoeff());
  };
  EXPECT_LT(close(net_f.forward(X), net.forward(X.cast<double>())), 1e-5);
  const Eigen::MatrixXd C = randomMatrix(1, 32, rng);
  Eigen::MatrixXf dX_f;
  Eigen::MatrixXd dX;
  net.zeroGrad();
  net_f.zeroGrad();
  net.backward(C, &dX);
  net_f.backward(C.cast<float>(), &dX_f);
  EXPECT_LT(close(net_f.grad(), net.grad()), 1e-5);
  EXPECT_LT(close(dX_f, dX), 1e-5);
  EXPECT_LT(close(net_f.inputGradient(), net.inputGradient()), 1e-5);
  net.zeroGrad();
  net_f.zeroGrad();
  const Eigen::MatrixXd dG = randomMatrix(5, 32, rng);
  net.inputGradientBackward(dG);
  net_f.inputGradientBackward(dG.cast<float>());
  EXPECT_LT(close(net_f.grad(), net.grad()), 1e-4);
}

TEST(Mlp, InputGradientMatchesFiniteDifferences) {
  Rng rng(3);
  Mlp net({3, 10, 1}, Activation::Tanh);
  net.initOrthogonal(rng, 1.0, 1.0);
  Eigen::MatrixXd X = randomMatrix(3, 4, rng);
  net.forward(X);
  const Eigen::MatrixXd G = net.inputGradient();
  for (int b = 0; b < 4; ++b) {
    Eigen::VectorXd x = X.col(b);
    Eigen::MatrixXd single(3, 1);
    const Eigen::VectorXd numeric = numericalGradient(x, [&] {
      single.col(0) = x;
      return net.forward(single)(0, 0);
    });
    EXPECT_LT(relativeError(G.col(b), numeric), 1e-8);
  }
}

TEST(Mlp, OrthogonalInitHasOrthonormalRowsOrColumnsScaledByGain) {
  Rng rng(4);
  Mlp net({6, 4, 9, 2}, Activation::Tanh);
  net.initOrthogonal(rng, 2.0, 0.5);
  // Layer 0 is 4x6 (wide: rows orthonormal), layer 1 9x4 (tall: columns), layer 2 2x9 with gain 0.5.
  const double* p = net.params().data();
  Eigen::Map<const Eigen::MatrixXd> W0(p, 4, 6), W1(p + 24 + 4, 9, 4), W2(p + 24 + 4 + 36 + 9, 2, 9);
  EXPECT_LT((W0 * W0.transpose() - 4.0 * Eigen::MatrixXd::Identity(4, 4)).norm(), 1e-12);
  EXPECT_LT((W1.transpose() * W1 - 4.0 * Eigen::MatrixXd::Identity(4, 4)).norm(), 1e-12);
  EXPECT_LT((W2 * W2.transpose() - 0.25 * Eigen::MatrixXd::Identity(2, 2)).norm(), 1e-12);
  EXPECT_EQ(net.numParams(), 24 + 4 + 36 + 9 + 18 + 2);
}

TEST(FastTanh, WithinFourUlpOfStdTanhEverywhere) {
  double worst = 0;
  for (double x = -25.0; x <= 25.0; x += 1.37e-4) {
    const double ref = std::tanh(x), got = fastTanh(x);
    const double ulp = std::nextafter(std::abs(ref), INFINITY) - std::abs(ref);
    worst = std::max(worst, std::abs(got - ref) / ulp);
  }
  EXPECT_LE(worst, 4.0);
  EXPECT_EQ(fastTanh(0.0), 0.0);
  EXPECT_EQ(fastTanh(1e300), 1.0);
  EXPECT_EQ(fastTanh(-1e300), -1.0);
  EXPECT_EQ(fastTanh(1e-300), 1e-300);
  EXPECT_TRUE(std::isnan(fastTanh(std::nan(""))));
}

TEST(Mlp, ShapesAndBadInput) {
  Mlp net({3, 5, 2}, Activation::Relu, 2);
  EXPECT_EQ(net.numParams(), 15 + 5 + 10 + 2 + 2);
  EXPECT_EQ(net.extra().size(), 2);
  EXPECT_EQ(net.forward(Eigen::MatrixXd::Zero(3, 7)).cols(), 7);
  EXPECT_THROW(net.forward(Eigen::MatrixXd::Zero(4, 7)), std::invalid_argument);
  EXPECT_THROW(Mlp({3}, Activation::Tanh), std::invalid_argument);
  EXPECT_THROW(parseActivation("sigmoid"), std::invalid_argument);
}

}  // namespace
