// TD3's update: TD targets on hand-computed cases, the actor's gradient against finite
// differences (in double), the delayed actor and target updates, learning a one-step task, and a
// checkpoint that resumes bit for bit.
#include <gtest/gtest.h>

#include "gail_vr/core/td3.h"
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
const Eigen::VectorXd kLow = Eigen::VectorXd::Constant(1, -2.0), kHigh = Eigen::VectorXd::Constant(1, 1.0);

Td3Config smallConfig() {
  Td3Config c;
  c.hidden = {8, 8};
  c.activation = Activation::Tanh;
  return c;
}
}  // namespace

// Without smoothing noise y = r + gamma (1 - terminated) min(Qbar1, Qbar2) exactly; with it, the
// noise only moves a', never y past the bounds' targets.
TEST(Td3, TdTargetsOnHandComputedCases) {
  Rng rng(1);
  Td3Config c = smallConfig();
  c.policy_noise = 0;
  Td3T<double> td3(2, kLow, kHigh, c, rng);
  for (int j = 0; j < 2; ++j) {
    td3.critics().target(j).params().setZero();
    td3.critics().target(j).params()[td3.critics().target(j).numParams() - 1] = j == 0 ? 4.0 : -1.5;
  }
  ReplayBatchT<double> b = randomBatch(3, rng);
  b.rewards << 1.0, 2.0, -3.0;
  b.terminated << 0, 1, 0;
  b.truncated << 1, 0, 0;
  const Eigen::VectorXd y = td3.tdTargets(b, rng);
  EXPECT_DOUBLE_EQ(y[0], 1.0 + 0.99 * -1.5);  // truncated: bootstraps
  EXPECT_DOUBLE_EQ(y[1], 2.0);                // terminated: r alone
  EXPECT_DOUBLE_EQ(y[2], -3.0 + 0.99 * -1.5);
}

TEST(Td3, ActorGradientMatchesFiniteDifferences) {
  Rng rng(2);
  Td3T<double> td3(2, kLow, kHigh, smallConfig(), rng);
  td3.actor().params() += 0.3 * randomMatrix(td3.actor().numParams(), 1, rng);
  const ReplayBatchT<double> b = randomBatch(16, rng);
  td3.actorLossAndGrad(b);
  const Eigen::VectorXd analytic = td3.actor().grad();
  const Eigen::VectorXd numeric = numericalGradient(td3.actor().params(), [&] { return td3.actorLossAndGrad(b); });
  EXPECT_LT(relativeError(analytic, numeric), 1e-7);
}

// The actor and the targets move on every policy_delay-th update only; the critics on every one.
TEST(Td3, ActorAndTargetsUpdateEveryPolicyDelayth) {
  Rng rng(3);
  Td3T<double> td3(2, kLow, kHigh, smallConfig(), rng);
  const ReplayBatchT<double> b = randomBatch(8, rng);
  const Eigen::VectorXd actor0 = td3.actor().params(), target0 = td3.critics().target(0).params();
  const Eigen::VectorXd critic0 = td3.critics().net(0).params();
  EXPECT_FALSE(td3.update(b, rng).actor_updated);
  EXPECT_EQ(td3.actor().params(), actor0);
  EXPECT_EQ(td3.critics().target(0).params(), target0);
  EXPECT_NE(td3.critics().net(0).params(), critic0);
  EXPECT_TRUE(td3.update(b, rng).actor_updated);
  EXPECT_NE(td3.actor().params(), actor0);
  EXPECT_NE(td3.critics().target(0).params(), target0);
}

// A one-step task with reward -(a - 0.5)^2 on actions in [-2, 1]: the float actor goes to 0.5
// (it swings past it, 0.38 / 0.71 / 0.62 / 0.46 at updates 1000-4000, and settles).
TEST(Td3, LearnsAOneStepTask) {
  Rng rng(4);
  Td3Config c = smallConfig();
  c.hidden = {32, 32};
  // A critic faster than the actor: a deterministic actor that outruns a flat early critic goes
  // to the bound, where tanh's slope leaves it no gradient to come back.
  c.critic_optimizer.learning_rate = 1e-3;
  c.actor_optimizer.learning_rate = 1e-4;
  Td3 td3(2, kLow, kHigh, c, rng);
  ReplayBatch b = oneStepBatch(64);
  for (int step = 0; step < 6000; ++step) {
    b.actions = Eigen::MatrixXf::NullaryExpr(1, 64, [&] { return float(rng.uniform(-2, 1)); });
    b.rewards = -(b.actions.array() - 0.5f).square().matrix().transpose();
    td3.update(b, rng);
  }
  EXPECT_NEAR(td3.act(Eigen::MatrixXf::Zero(2, 1))(0, 0), 0.5f, 0.1f);
}

TEST(Td3, ACheckpointResumesBitForBit) {
  Rng rng(5);
  Td3 a(2, kLow, kHigh, smallConfig(), rng);
  const ReplayBatch b = randomFloatBatch(32, 1.0f);
  for (int k = 0; k < 5; ++k) a.update(b, rng);
  Checkpoint ck;
  a.save(ck, "td3");
  Rng other(99);
  Td3 back(2, kLow, kHigh, smallConfig(), other);
  back.load(ck, "td3");
  EXPECT_EQ(back.updates(), 5);
  Rng r1(7), r2(7);
  const Td3Stats sa = a.update(b, r1), sb = back.update(b, r2);
  EXPECT_TRUE(sa.actor_updated && sb.actor_updated);
  EXPECT_EQ(sa.critic_loss, sb.critic_loss);
  EXPECT_EQ(a.actor().params(), back.actor().params());
  EXPECT_EQ(a.actorTarget().params(), back.actorTarget().params());
  EXPECT_EQ(a.critics().target(1).params(), back.critics().target(1).params());
  Td3Config bad = smallConfig();
  bad.policy_delay = 0;
  EXPECT_THROW(Td3(2, kLow, kHigh, bad, rng), std::invalid_argument);
}
