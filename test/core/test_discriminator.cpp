#include <gtest/gtest.h>

#include "gail_vr/core/discriminator.h"
#include "gail_vr/core/rollout.h"
#include "gail_vr/core/variance_regularizer.h"
#include "gradient_check.h"

using namespace gail_vr;
using gail_vr::testing::numericalGradient;
using gail_vr::testing::randomMatrix;
using gail_vr::testing::relativeError;

namespace {

DiscriminatorConfig config(DiscriminatorLoss loss, double gp) {
  DiscriminatorConfig c;
  c.loss = loss;
  c.hidden = {12, 10};
  c.gp_coef = gp;
  return c;
}

TEST(Bce, ValuesAndGradientMatchClosedForm) {
  const Eigen::VectorXd z = (Eigen::VectorXd(3) << -2.0, 0.0, 40.0).finished();
  Eigen::VectorXd d;
  const double l1 = bceWithLogits(z, 1.0, d);
  EXPECT_NEAR(l1, (std::log1p(std::exp(2.0)) + std::log(2.0) + std::log1p(std::exp(-40.0))) / 3, 1e-12);
  EXPECT_NEAR(d[1], (0.5 - 1.0) / 3, 1e-15);
  Eigen::VectorXd zz = z, scratch;
  bceWithLogits(zz, 0.0, d);
  EXPECT_LT(relativeError(d, numericalGradient(zz, [&] { return bceWithLogits(zz, 0.0, scratch); })), 1e-8);
  EXPECT_NEAR(softplus(1000.0), 1000.0, 1e-12);  // no overflow
  EXPECT_NEAR(softplus(-1000.0), 0.0, 1e-300);
}

// Each reward form and its slope dr/dz: the closed forms at moderate and saturated logits, and
// the slope against central differences; where the slope vanishes on policy pairs (z -> -inf)
// and where it does not (docs/OFF_POLICY_VR.md).
TEST(RewardForms, ValuesAndSlopesMatchTheirDefinitions) {
  for (const double z : {-30.0, -3.0, -0.5, 0.0, 0.7, 4.0, 30.0}) {
    // -log(1 - D) = log(1 + e^z) and log D = -log(1 + e^-z), D = sigmoid(z).
    EXPECT_NEAR(rewardOfLogit(RewardForm::Gail, z), std::log1p(std::exp(z)), 1e-12 * (1 + std::abs(z))) << z;
    EXPECT_EQ(rewardOfLogit(RewardForm::AirlLogit, z), z);
    EXPECT_NEAR(rewardOfLogit(RewardForm::PositiveLog, z), -std::log1p(std::exp(-z)), 1e-12 * (1 + std::abs(z))) << z;
    for (const RewardForm form : {RewardForm::Gail, RewardForm::AirlLogit, RewardForm::PositiveLog}) {
      const double h = 1e-5;
      const double numeric = (rewardOfLogit(form, z + h) - rewardOfLogit(form, z - h)) / (2 * h);
      EXPECT_NEAR(rewardSlopeOfLogit(form, z), numeric, 1e-8) << rewardFormName(form) << " at " << z;
    }
  }
  EXPECT_LT(rewardSlopeOfLogit(RewardForm::Gail, -30.0), 1e-12);  // gail's push vanishes
  EXPECT_GT(rewardSlopeOfLogit(RewardForm::PositiveLog, -30.0), 1 - 1e-12);
  EXPECT_EQ(rewardSlopeOfLogit(RewardForm::AirlLogit, -30.0), 1.0);
  for (const RewardForm form : {RewardForm::Gail, RewardForm::AirlLogit, RewardForm::PositiveLog})
    EXPECT_EQ(parseRewardForm(rewardFormName(form)), form);
  EXPECT_THROW(parseRewardForm("logit"), std::invalid_argument);
}

class DiscriminatorGradient : public ::testing::TestWithParam<std::tuple<DiscriminatorLoss, double, RewardForm>> {};

// The full minibatch loss (BCE or Wasserstein, with or without the gradient penalty, plus a
// variance-weight term on each reward form) against central differences in the weights.
TEST_P(DiscriminatorGradient, LossGradientMatchesFiniteDifferences) {
  const auto [loss, gp, form] = GetParam();
  Rng rng(11);
  DiscriminatorConfig c = config(loss, gp);
  c.reward_form = form;
  Discriminator d(5, c, rng);
  const Eigen::MatrixXd expert = randomMatrix(5, 7, rng), policy = randomMatrix(5, 7, rng);
  const Eigen::VectorXd weights = 0.3 * randomMatrix(7, 1, rng);
  Eigen::VectorXd mix(7);
  for (int b = 0; b < 7; ++b) mix[b] = rng.uniform();
  d.lossAndGradient(expert, policy, &weights, mix);
  const Eigen::VectorXd analytic = d.net().grad();
  const Eigen::VectorXd numeric =
      numericalGradient(d.net().params(), [&] { return d.lossAndGradient(expert, policy, &weights, mix); });
  EXPECT_LT(relativeError(analytic, numeric), 1e-6);
}

INSTANTIATE_TEST_SUITE_P(Losses, DiscriminatorGradient,
                         ::testing::Values(std::make_tuple(DiscriminatorLoss::Bce, 0.0, RewardForm::Gail),
                                           std::make_tuple(DiscriminatorLoss::Bce, 10.0, RewardForm::Gail),
                                           std::make_tuple(DiscriminatorLoss::Wasserstein, 10.0, RewardForm::Gail),
                                           std::make_tuple(DiscriminatorLoss::Bce, 0.0, RewardForm::AirlLogit),
                                           std::make_tuple(DiscriminatorLoss::Bce, 10.0, RewardForm::PositiveLog)));

// The GAIL-VR term as a function of the discriminator weights: f(w) over a random rollout with
// terminations and truncations, r = softplus(logit_w). sum_t g_t dr_t/dw must equal d f / dw.
TEST(GailVr, VarianceTermWeightGradientMatchesFiniteDifferences) {
  Rng rng(12);
  Discriminator d(4, config(DiscriminatorLoss::Bce, 0.0), rng);
  RolloutBuffer b(2, 15, 4, 1);
  const Eigen::MatrixXd x = randomMatrix(4, b.size(), rng);
  for (Eigen::Index i = 0; i < b.size(); ++i) {
    b.values[i] = rng.normal();
    b.bootstrap_values[i] = rng.normal();
    b.terminated[i] = i == 5 || i == 20;
    b.truncated[i] = i == 9 || i == 16;
  }
  const double gamma = 0.95;
  auto f = [&] { return varianceTerm(b, d.reward(x), gamma).f; };
  const VarianceTerm t = varianceTerm(b, d.reward(x), gamma);
  // lossAndGradient adds -(sum_b w_b r_b): the difference with and without weights is -grad(sum g r).
  const Eigen::MatrixXd expert = randomMatrix(4, 3, rng);
  d.lossAndGradient(expert, x, &t.g, Eigen::VectorXd());
  const Eigen::VectorXd with = d.net().grad();
  d.lossAndGradient(expert, x, nullptr, Eigen::VectorXd());
  const Eigen::VectorXd analytic = d.net().grad() - with;
  EXPECT_LT(relativeError(analytic, numericalGradient(d.net().params(), f)), 1e-7);
}

// The regularized loss L(w) - lambda * term(f(w)) of every form, on every discriminator it can
// sit on (gail's BCE, gail_gp's BCE + gradient penalty, wgail's Wasserstein loss), through the
// regularizer's minibatch weights on the whole rollout (|B| = n): its gradient against central
// differences.
struct Regularized {
  VrScale scale;
  DiscriminatorLoss loss;
  double gp_coef;
};

class RegularizedLoss : public ::testing::TestWithParam<Regularized> {};

TEST_P(RegularizedLoss, GradientMatchesFiniteDifferences) {
  const Regularized p = GetParam();
  const double gamma = 0.9, lambda = 0.2;
  Rng rng(21);
  Discriminator d(4, config(p.loss, p.gp_coef), rng);
  RolloutBuffer b(2, 12, 4, 1);
  const Eigen::MatrixXd x = randomMatrix(4, b.size(), rng), expert = randomMatrix(4, b.size(), rng);
  for (Eigen::Index i = 0; i < b.size(); ++i) {
    b.values[i] = rng.normal();
    b.bootstrap_values[i] = rng.normal();
    b.terminated[i] = i == 7;
    b.truncated[i] = i == 13;
  }
  Eigen::VectorXd interpolation(b.size());  // the gradient penalty's mixing weights, fixed
  for (Eigen::Index i = 0; i < b.size(); ++i) interpolation[i] = rng.uniform(0, 1);
  VarianceRegularizer reg(b, lambda, p.scale, gamma);
  reg.prepare(d.regularizedReward(x));
  Eigen::VectorXd weights(b.size());
  for (Eigen::Index i = 0; i < b.size(); ++i) weights[i] = reg.weight(i, b.size());
  d.lossAndGradient(expert, x, &weights, interpolation);
  const Eigen::VectorXd analytic = d.net().grad();
  auto loss = [&] {
    return d.lossAndGradient(expert, x, nullptr, interpolation) -
           lambda * vrTerm(p.scale, gamma, varianceTerm(b, d.regularizedReward(x), gamma).f);
  };
  EXPECT_LT(relativeError(analytic, numericalGradient(d.net().params(), loss)), 1e-7);
  const double f = varianceTerm(b, d.regularizedReward(x), gamma).f;
  const double expected[] = {f, 0.01 * f, std::log(f + 1e-12)};  // paper, per_step (gamma 0.9), log
  EXPECT_NEAR(reg.scaledTerm(), expected[int(p.scale)], 1e-12 * std::abs(expected[int(p.scale)]));
  EXPECT_EQ(parseVrScale(vrScaleName(p.scale)), p.scale);
}

INSTANTIATE_TEST_SUITE_P(ScalesAndLosses, RegularizedLoss,
                         ::testing::Values(Regularized{VrScale::Paper, DiscriminatorLoss::Bce, 0},
                                           Regularized{VrScale::PerStep, DiscriminatorLoss::Bce, 0},
                                           Regularized{VrScale::Log, DiscriminatorLoss::Bce, 0},
                                           Regularized{VrScale::Paper, DiscriminatorLoss::Bce, 10},  // gail_gp
                                           Regularized{VrScale::PerStep, DiscriminatorLoss::Wasserstein, 10},  // wgail
                                           Regularized{VrScale::Log, DiscriminatorLoss::Wasserstein, 10}));

TEST(GailVr, UnknownScaleIsRefusedNamingIt) {
  try {
    parseVrScale("per-step");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'per-step'"), std::string::npos);
  }
}

TEST(Discriminator, LearnsToSeparateAndRewardsFollowTheLogit) {
  Rng rng(13);
  DiscriminatorConfig c = config(DiscriminatorLoss::Bce, 0.0);
  c.optimizer.learning_rate = 3e-3;
  Discriminator d(2, c, rng);
  Eigen::MatrixXd expert = randomMatrix(2, 256, rng, 0.3), policy = randomMatrix(2, 256, rng, 0.3);
  expert.row(0).array() += 1.0;
  policy.row(0).array() -= 1.0;
  DiscriminatorStepStats s;
  for (int k = 0; k < 200; ++k) s = d.step(expert, policy, nullptr, rng);
  EXPECT_GT(s.expert_accuracy, 0.99);
  EXPECT_GT(s.policy_accuracy, 0.99);
  EXPECT_LT(s.loss, 0.1);
  const Eigen::VectorXd z = d.logits(policy.leftCols(5));
  const Eigen::VectorXd r = d.reward(policy.leftCols(5));
  for (int b = 0; b < 5; ++b) EXPECT_NEAR(r[b], -std::log(1 - sigmoid(z[b])), 1e-9);
}

// wgail's reward is the critic less the batch's lowest value: shifting the critic by a constant
// (which the Wasserstein loss cannot see) changes no reward, and none is below 0.
TEST(Discriminator, WassersteinRewardIsTheCriticAboveTheBatchMinimum) {
  Rng rng(14);
  Discriminator d(3, config(DiscriminatorLoss::Wasserstein, 10.0), rng);
  const Eigen::MatrixXd x = randomMatrix(3, 9, rng);
  const Eigen::VectorXd z = d.logits(x), r = d.reward(x);
  EXPECT_EQ(r.minCoeff(), 0.0);
  for (int b = 0; b < 9; ++b) EXPECT_NEAR(r[b], z[b] - z.minCoeff(), 1e-12);
  d.net().params().tail(1).array() -= 5.0;  // the output bias: every critic value 5 lower
  EXPECT_NEAR(d.logits(x)[0], z[0] - 5.0, 1e-9);
  EXPECT_LT((d.reward(x) - r).cwiseAbs().maxCoeff(), 1e-9);
}

}  // namespace
