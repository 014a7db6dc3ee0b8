#include <gtest/gtest.h>

#include "gail_vr/core/bc.h"
#include "gail_vr/core/gaussian_policy.h"
#include "gradient_check.h"

using namespace gail_vr;
using gail_vr::testing::numericalGradient;
using gail_vr::testing::randomMatrix;
using gail_vr::testing::relativeError;

namespace {

GaussianPolicy makePolicy(Rng& rng) {
  GaussianPolicy p(4, 3, {8, 8}, Activation::Tanh, -0.3);
  p.init(rng);
  p.net().params() += 0.2 * randomMatrix(p.net().numParams(), 1, rng);
  return p;
}

TEST(GaussianPolicy, LogProbMatchesClosedForm) {
  Rng rng(1);
  GaussianPolicy p = makePolicy(rng);
  const Eigen::MatrixXd obs = randomMatrix(4, 2, rng), act = randomMatrix(3, 2, rng);
  Eigen::VectorXd logp;
  p.logProb(obs, act, logp);
  const Eigen::MatrixXd mu = p.mean(obs);
  for (int b = 0; b < 2; ++b) {
    double expected = 0;
    for (int i = 0; i < 3; ++i) {
      const double s = std::exp(p.logStd()[i]);
      expected += -0.5 * std::pow((act(i, b) - mu(i, b)) / s, 2) - std::log(s) - 0.5 * std::log(2 * M_PI);
    }
    EXPECT_NEAR(logp[b], expected, 1e-12);
  }
  EXPECT_NEAR(p.entropy(), p.logStd().sum() + 1.5 * (1 + std::log(2 * M_PI)), 1e-12);
}

TEST(GaussianPolicy, LogProbAndEntropyGradientsMatchFiniteDifferences) {
  Rng rng(2);
  GaussianPolicy p = makePolicy(rng);
  const Eigen::MatrixXd obs = randomMatrix(4, 5, rng), act = randomMatrix(3, 5, rng);
  const Eigen::VectorXd w = randomMatrix(5, 1, rng);  // L = w . logp + 0.7 H
  auto loss = [&] {
    Eigen::VectorXd logp;
    p.logProb(obs, act, logp);
    return w.dot(logp) + 0.7 * p.entropy();
  };
  Eigen::VectorXd logp;
  p.logProb(obs, act, logp);
  p.net().zeroGrad();
  p.backward(act, w, 0.7);
  const Eigen::VectorXd analytic = p.net().grad();
  EXPECT_LT(relativeError(analytic, numericalGradient(p.net().params(), loss)), 1e-7);
}

TEST(GaussianPolicy, SamplesHaveThePolicyMeanAndStdAndTheirLogProb) {
  Rng rng(3);
  GaussianPolicy p = makePolicy(rng);
  const Eigen::MatrixXd obs = randomMatrix(4, 1, rng).replicate(1, 20000);
  Eigen::MatrixXd act;
  Eigen::VectorXd logp, check;
  p.sample(obs, rng, act, logp);
  const Eigen::VectorXd mu = p.mean(obs).col(0);
  const Eigen::VectorXd mean = act.rowwise().mean();
  const Eigen::VectorXd std = ((act.colwise() - mean).rowwise().squaredNorm() / 20000.0).cwiseSqrt();
  EXPECT_LT((mean - mu).cwiseAbs().maxCoeff(), 0.02);
  EXPECT_LT((std - p.logStd().array().exp().matrix()).cwiseAbs().maxCoeff(), 0.02);
  p.logProb(obs, act, check);
  EXPECT_LT((logp - check).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(BehaviorCloning, RecoversALinearExpertAndReportsValidationLoss) {
  Rng rng(4);
  GaussianPolicy p(2, 1, {16}, Activation::Tanh, 0.0);
  p.init(rng);
  const Eigen::MatrixXd obs = randomMatrix(2, 2000, rng, 0.5);
  const Eigen::MatrixXd act = 0.6 * obs.row(0) - 0.3 * obs.row(1);
  BcConfig cfg;
  cfg.batch_size = 64;
  cfg.optimizer.learning_rate = 5e-3;
  BehaviorCloning bc(cfg, obs, act, p.net().numParams(), rng);
  const double before = bc.nll(p, {0, 1, 2, 3});
  BcStats s;
  for (int e = 0; e < 40; ++e) s = bc.epoch(p, rng);
  EXPECT_EQ(s.epoch, 40);
  EXPECT_LT(s.validation_nll, before);
  EXPECT_LT(s.validation_nll, -1.0);  // std well below 0.15 on held-out pairs
  const Eigen::MatrixXd probe = (Eigen::MatrixXd(2, 1) << 0.4, -0.2).finished();
  EXPECT_NEAR(p.mean(probe)(0, 0), 0.6 * 0.4 + 0.3 * 0.2, 0.03);
}

}  // namespace
