// SAC's update: TD targets on hand-computed cases (terminated vs truncated), the critic's and the
// actor's gradients against finite differences (in double; the float learner is the same code),
// learning a one-step task, and a checkpoint that resumes bit for bit.
#include <gtest/gtest.h>

#include <cmath>

#include "gail_vr/core/sac.h"
#include "gradient_check.h"
#include "replay_batch_util.h"

using namespace gail_vr;
using gail_vr::testing::numericalGradient;
using gail_vr::testing::oneStepBatch;
using gail_vr::testing::randomBatch;
using gail_vr::testing::randomFloatBatch;
using gail_vr::testing::randomMatrix;
using gail_vr::testing::relativeError;

namespace {
const Eigen::VectorXd kLow = Eigen::VectorXd::Constant(1, -1.0), kHigh = Eigen::VectorXd::Constant(1, 1.0);

SacConfig smallConfig(double alpha, bool learn_alpha) {
  SacConfig c;
  c.hidden = {8, 8};
  c.activation = Activation::Tanh;
  c.init_alpha = alpha;
  c.learn_alpha = learn_alpha;
  return c;
}

// A network whose output is the constant c (weights 0, output bias c).
void makeConstant(MlpT<double>& net, double c) {
  net.params().setZero();
  net.params()[net.numParams() - 1] = c;
}
}  // namespace

// y = r + gamma (1 - terminated) (min(Qbar1, Qbar2) - alpha log pi(a'|s')): a terminated transition
// takes r alone, a truncated one bootstraps like any other.
TEST(Sac, TdTargetsOnHandComputedCases) {
  Rng rng(1);
  SacT<double> sac(2, kLow, kHigh, smallConfig(0.5, false), rng);
  makeConstant(sac.target(0), 2.0);
  makeConstant(sac.target(1), 3.0);
  ReplayBatchT<double> b = randomBatch(3, rng);
  b.rewards << 1.0, -1.0, 0.5;
  b.terminated << 1, 0, 0;
  b.truncated << 0, 1, 0;
  Rng r1(5), r2(5);
  const Eigen::VectorXd y = sac.tdTargets(b, r1);
  Eigen::MatrixXd a;
  Eigen::VectorXd log_pi;
  sac.actor().sample(b.next_obs, r2, a, log_pi);  // the a' the targets drew
  EXPECT_DOUBLE_EQ(y[0], 1.0);
  EXPECT_DOUBLE_EQ(y[1], -1.0 + 0.99 * (2.0 - 0.5 * log_pi[1]));
  EXPECT_DOUBLE_EQ(y[2], 0.5 + 0.99 * (2.0 - 0.5 * log_pi[2]));
}

TEST(Sac, CriticAndActorGradientsMatchFiniteDifferences) {
  Rng rng(2);
  SacT<double> sac(2, kLow, kHigh, smallConfig(0.3, true), rng);
  for (int j = 0; j < 2; ++j) sac.critic(j).params() += 0.3 * randomMatrix(sac.critic(j).numParams(), 1, rng);
  const ReplayBatchT<double> b = randomBatch(16, rng);
  const Eigen::VectorXd y = randomMatrix(16, 1, rng);
  for (int j = 0; j < 2; ++j) {
    sac.criticLossAndGrad(j, b, y);
    const Eigen::VectorXd analytic = sac.critic(j).grad();
    const Eigen::VectorXd numeric =
        numericalGradient(sac.critic(j).params(), [&] { return sac.criticLossAndGrad(j, b, y); });
    EXPECT_LT(relativeError(analytic, numeric), 1e-7) << "critic " << j;
  }
  Eigen::VectorXd log_pi;
  auto actorLoss = [&] {
    Rng same(11);  // the same reparameterization noise at every evaluation
    return sac.actorLossAndGrad(b, same, log_pi);
  };
  actorLoss();
  const Eigen::VectorXd analytic = sac.actor().net().grad();
  const Eigen::VectorXd numeric = numericalGradient(sac.actor().net().params(), actorLoss);
  EXPECT_LT(relativeError(analytic, numeric), 1e-6);
}

// A one-step task (every transition terminates) with reward -(a - 0.5)^2: the float learner's mean
// action goes to 0.5, and the learned alpha keeps the entropy near its target.
TEST(Sac, LearnsAOneStepTask) {
  Rng rng(3);
  SacConfig c = smallConfig(0.1, true);
  c.hidden = {32, 32};
  Sac sac(2, kLow, kHigh, c, rng);
  ReplayBatch b = oneStepBatch(64);
  for (int step = 0; step < 3000; ++step) {
    b.actions = Eigen::MatrixXf::NullaryExpr(1, 64, [&] { return float(rng.uniform(-1, 1)); });
    b.rewards = -(b.actions.array() - 0.5f).square().matrix().transpose();
    sac.update(b, rng);
  }
  EXPECT_NEAR(sac.actor().mean(Eigen::MatrixXf::Zero(2, 1))(0, 0), 0.5f, 0.1f);
  EXPECT_LT(sac.alpha(), 0.1) << "alpha falls while the entropy is above its target (-1)";
}

TEST(Sac, ACheckpointResumesBitForBit) {
  Rng rng(4);
  Sac a(2, kLow, kHigh, smallConfig(0.2, true), rng);
  const ReplayBatch b = randomFloatBatch(32, 0.9f);
  for (int k = 0; k < 5; ++k) a.update(b, rng);
  Checkpoint ck;
  a.save(ck, "sac");
  Rng other(99);
  Sac back(2, kLow, kHigh, smallConfig(0.2, true), other);
  back.load(ck, "sac");
  Rng r1(7), r2(7);
  const SacStats sa = a.update(b, r1), sb = back.update(b, r2);
  EXPECT_EQ(sa.critic_loss, sb.critic_loss);
  EXPECT_EQ(a.actor().net().params(), back.actor().net().params());
  EXPECT_EQ(a.critic(1).params(), back.critic(1).params());
  EXPECT_EQ(a.target(0).params(), back.target(0).params());
  EXPECT_EQ(a.alpha(), back.alpha());
}

// max_alpha: where the target entropy is out of reach (a squashed Gaussian on [-1, 1] has at most
// log 2), alpha climbs every update; the ceiling holds it there, and the same learner without one
// passes it. Below the ceiling nothing changes, bit for bit.
TEST(Sac, MaxAlphaHoldsTheClimbingTemperatureAndChangesNothingBelowIt) {
  SacConfig c = smallConfig(0.25, true);
  c.target_entropy = 5.0;
  SacConfig capped = c;
  capped.max_alpha = 0.3;
  Rng init1(6), init2(6);
  Sac uncapped(2, kLow, kHigh, c, init1), held(2, kLow, kHigh, capped, init2);
  const ReplayBatch b = randomFloatBatch(32, 0.9f);
  Rng r1(8), r2(8);
  uncapped.update(b, r1);
  held.update(b, r2);
  EXPECT_GT(uncapped.alpha(), 0.25);
  EXPECT_EQ(uncapped.alpha(), held.alpha()) << "below the ceiling the update is the uncapped one";
  EXPECT_EQ(uncapped.actor().net().params(), held.actor().net().params());
  for (int k = 0; k < 400; ++k) {
    uncapped.update(b, r1);
    held.update(b, r2);
  }
  EXPECT_GT(uncapped.alpha(), 0.35);
  EXPECT_EQ(held.alpha(), std::exp(double(float(std::log(0.3)))));
}

TEST(Sac, AMaxAlphaBelowTheInitialOneIsRefused) {
  SacConfig c = smallConfig(1.0, true);
  c.max_alpha = 0.2;
  try {
    c.validate();
    FAIL() << "max_alpha 0.2 below init_alpha 1.0 was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "invalid sac config: max_alpha must be >= init_alpha");
  }
}
