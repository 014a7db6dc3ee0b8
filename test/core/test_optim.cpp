#include <gtest/gtest.h>

#include "gail_vr/core/normalizer.h"
#include "gail_vr/core/optimizer.h"
#include "gradient_check.h"

using namespace gail_vr;

namespace {

// f(x) = sum_i c_i (x_i - t_i)^2, an ill-conditioned convex quadratic.
TEST(Optimizer, AdamConvergesOnConvexQuadratic) {
  const Eigen::VectorXd c = (Eigen::VectorXd(4) << 1, 10, 100, 0.1).finished();
  const Eigen::VectorXd target = (Eigen::VectorXd(4) << 1, -2, 3, 0.5).finished();
  Eigen::VectorXd x = Eigen::VectorXd::Zero(4);
  Optimizer adam({OptimizerType::Adam, 0.05, 0.9, 0.999, 0.99, 1e-8}, 4);
  for (int k = 0; k < 3000; ++k) {
    const Eigen::VectorXd grad = 2.0 * c.cwiseProduct(x - target);
    adam.setLearningRate(linearDecay(0.05, k / 3000.0));
    adam.step(x, grad);
  }
  EXPECT_EQ(adam.steps(), 3000);
  EXPECT_LT((x - target).cwiseAbs().maxCoeff(), 1e-3);
}

TEST(Optimizer, AdamFirstStepMovesEachCoordinateByTheLearningRate) {
  // Bias correction makes the first step lr * g / (|g| + eps) = lr * sign(g).
  Eigen::VectorXd x = Eigen::VectorXd::Zero(3);
  Optimizer adam({OptimizerType::Adam, 0.01, 0.9, 0.999, 0.99, 1e-8}, 3);
  adam.step(x, (Eigen::VectorXd(3) << 5, -0.2, 1e3).finished());
  EXPECT_NEAR(x[0], -0.01, 1e-10);
  EXPECT_NEAR(x[1], 0.01, 1e-9);
  EXPECT_NEAR(x[2], -0.01, 1e-10);
}

TEST(Optimizer, RmsPropStepMatchesHandComputedValue) {
  Eigen::VectorXd x = Eigen::VectorXd::Constant(1, 1.0);
  Optimizer rms({OptimizerType::RmsProp, 0.1, 0.9, 0.999, 0.99, 1e-5}, 1);
  rms.step(x, Eigen::VectorXd::Constant(1, 2.0));
  // v = 0.01 * 4 = 0.04; x = 1 - 0.1 * 2 / (0.2 + 1e-5).
  EXPECT_NEAR(x[0], 1.0 - 0.2 / (0.2 + 1e-5), 1e-15);
  rms.step(x, Eigen::VectorXd::Constant(1, 1.0));
  const double v = 0.99 * 0.04 + 0.01;
  EXPECT_NEAR(x[0], 1.0 - 0.2 / (0.2 + 1e-5) - 0.1 / (std::sqrt(v) + 1e-5), 1e-15);
  EXPECT_EQ(rms.steps(), 2);
}

// The float optimizer is the double one's code: the same steps to float precision.
TEST(Optimizer, FloatStepsMatchTheDoubleOnes) {
  for (OptimizerType type : {OptimizerType::Adam, OptimizerType::RmsProp}) {
    OptimizerConfig c;
    c.type = type;
    c.learning_rate = 1e-2;
    Optimizer opt(c, 4);
    OptimizerF opt_f(c, 4);
    Eigen::VectorXd p(4), g(4);
    p << 1.0, -2.0, 0.5, 3.0;
    Eigen::VectorXf p_f = p.cast<float>();
    for (int k = 0; k < 50; ++k) {
      g = 2.0 * p + Eigen::VectorXd::Constant(4, 0.1 * k);
      opt.step(p, g);
      opt_f.step(p_f, g.cast<float>());
    }
    EXPECT_LT((p_f.cast<double>() - p).cwiseAbs().maxCoeff(), 1e-5) << int(type);
    EXPECT_EQ(opt_f.steps(), 50);
  }
  Eigen::VectorXf g(2);
  g << 3.0f, 4.0f;
  EXPECT_FLOAT_EQ(float(clipGradNorm(g, 1.0)), 5.0f);
  EXPECT_NEAR(g.norm(), 1.0f, 1e-6f);
}

TEST(Optimizer, ClipGradNormScalesToTheBoundAndReportsTheNormBefore) {
  Eigen::VectorXd g = (Eigen::VectorXd(2) << 3, 4).finished();
  EXPECT_DOUBLE_EQ(clipGradNorm(g, 1.0), 5.0);
  EXPECT_NEAR(g.norm(), 1.0, 1e-6);
  Eigen::VectorXd small = (Eigen::VectorXd(2) << 0.3, 0.4).finished();
  EXPECT_DOUBLE_EQ(clipGradNorm(small, 1.0), 0.5);
  EXPECT_DOUBLE_EQ(small[0], 0.3);
  EXPECT_DOUBLE_EQ(linearDecay(1e-3, 0.25), 0.75e-3);
  EXPECT_THROW(parseOptimizerType("sgd"), std::invalid_argument);
}

TEST(RunningNormalizer, MatchesTwoPassStatisticsAndMergeEqualsOneStream) {
  Rng rng(7);
  const Eigen::MatrixXd X = gail_vr::testing::randomMatrix(3, 100, rng, 2.0).array() + 5.0;
  RunningNormalizer a(3), b(3), whole(3);
  a.update(X.leftCols(37));
  b.update(X.rightCols(63));
  for (int j = 0; j < 100; j += 10) whole.update(X.middleCols(j, 10));
  a.merge(b);
  const Eigen::VectorXd mean = X.rowwise().mean();
  const Eigen::VectorXd var = (X.colwise() - mean).rowwise().squaredNorm() / 100.0;
  EXPECT_DOUBLE_EQ(a.count(), 100);
  EXPECT_LT((a.mean() - mean).norm(), 1e-12);
  EXPECT_LT((a.variance() - var).norm(), 1e-12);
  EXPECT_LT((whole.variance() - var).norm(), 1e-12);
  const Eigen::MatrixXd Z = a.normalize(X);
  EXPECT_LT(Z.rowwise().mean().norm(), 1e-9);
  EXPECT_NEAR((Z.array().square().rowwise().sum() / 100.0).mean(), 1.0, 1e-6);
}

TEST(RunningNormalizer, ClipsAndFreezes) {
  RunningNormalizer n(1, 2.0);
  n.update((Eigen::MatrixXd(1, 4) << -1, 1, -1, 1).finished());  // mean 0, var 1
  EXPECT_NEAR(n.normalize(Eigen::MatrixXd::Constant(1, 1, 100.0))(0, 0), 2.0, 1e-12);
  EXPECT_NEAR(n.normalize(Eigen::MatrixXd::Constant(1, 1, 0.5))(0, 0), 0.5, 1e-7);
  n.setFrozen(true);
  n.update(Eigen::MatrixXd::Constant(1, 10, 50.0));
  EXPECT_DOUBLE_EQ(n.count(), 4);
  EXPECT_THROW(n.normalize(Eigen::MatrixXd::Zero(2, 1)), std::invalid_argument);
}

}  // namespace
