#include <gtest/gtest.h>

#include "gail_vr/core/ppo.h"
#include "gradient_check.h"

using namespace gail_vr;
using gail_vr::testing::numericalGradient;
using gail_vr::testing::randomMatrix;
using gail_vr::testing::relativeError;

namespace {

TEST(Surrogate, ClippingActiveAndInactiveCasesEqualHandValues) {
  // ratios 1.1 (inside), 1.5 with A>0 (clipped: constant), 0.5 with A<0 (clipped), 1.5 with A<0 (not clipped),
  // 0.5 with A>0 (not clipped).
  const Eigen::VectorXd ratio = (Eigen::VectorXd(5) << 1.1, 1.5, 0.5, 1.5, 0.5).finished();
  const Eigen::VectorXd adv = (Eigen::VectorXd(5) << 2.0, 1.0, -1.0, -3.0, 4.0).finished();
  const Eigen::VectorXd old_logp = Eigen::VectorXd::Constant(5, -1.0);
  const Eigen::VectorXd logp = old_logp.array() + ratio.array().log();
  Eigen::VectorXd dlogp;
  double clip_fraction = 0, kl = 0;
  const double loss = surrogateLoss(logp, old_logp, adv, 0.2, dlogp, &clip_fraction, &kl);
  const double expected = (-2.0 * 1.1 - 1.0 * 1.2 + 1.0 * 0.8 + 3.0 * 1.5 - 4.0 * 0.5) / 5.0;
  EXPECT_NEAR(loss, expected, 1e-12);
  EXPECT_NEAR(dlogp[0], -2.0 * 1.1 / 5, 1e-12);
  EXPECT_EQ(dlogp[1], 0.0);
  EXPECT_EQ(dlogp[2], 0.0);
  EXPECT_NEAR(dlogp[3], 3.0 * 1.5 / 5, 1e-12);
  EXPECT_NEAR(dlogp[4], -4.0 * 0.5 / 5, 1e-12);
  EXPECT_DOUBLE_EQ(clip_fraction, 4.0 / 5.0);
  double expected_kl = 0;
  for (int i = 0; i < 5; ++i) expected_kl += (ratio[i] - 1) - std::log(ratio[i]);
  EXPECT_NEAR(kl, expected_kl / 5, 1e-12);
}

TEST(Surrogate, GradientMatchesFiniteDifferencesAwayFromClipEdges) {
  Rng rng(1);
  const Eigen::VectorXd old_logp = randomMatrix(30, 1, rng);
  Eigen::VectorXd logp = old_logp + 0.4 * randomMatrix(30, 1, rng);
  const Eigen::VectorXd adv = randomMatrix(30, 1, rng);
  Eigen::VectorXd dlogp, scratch;
  surrogateLoss(logp, old_logp, adv, 0.2, dlogp);
  const Eigen::VectorXd numeric =
      numericalGradient(logp, [&] { return surrogateLoss(logp, old_logp, adv, 0.2, scratch); });
  EXPECT_LT(relativeError(dlogp, numeric), 1e-8);
}

TEST(ValueLoss, ClippedAndUnclippedGradientsMatchFiniteDifferences) {
  Rng rng(2);
  Eigen::VectorXd v = randomMatrix(40, 1, rng);
  const Eigen::VectorXd v_old = v + 0.3 * randomMatrix(40, 1, rng);
  const Eigen::VectorXd ret = randomMatrix(40, 1, rng);
  for (bool clip : {false, true}) {
    Eigen::VectorXd dv, scratch;
    const double loss = valueLoss(v, v_old, ret, 0.2, clip, dv);
    const Eigen::VectorXd numeric = numericalGradient(v, [&] { return valueLoss(v, v_old, ret, 0.2, clip, scratch); });
    EXPECT_LT(relativeError(dv, numeric), 1e-8) << clip;
    if (!clip) EXPECT_NEAR(loss, 0.5 * (v - ret).squaredNorm() / 40, 1e-12);
  }
  // Hand case: V moved 0.5 beyond V_old (clip 0.2), the clipped error is larger and wins.
  Eigen::VectorXd dv;
  const double loss = valueLoss(Eigen::VectorXd::Constant(1, 1.5), Eigen::VectorXd::Constant(1, 1.0),
                                Eigen::VectorXd::Constant(1, 2.0), 0.2, true, dv);
  EXPECT_NEAR(loss, 0.5 * 0.8 * 0.8, 1e-12);
  EXPECT_EQ(dv[0], 0.0);
}

// A policy and critic (3 observations, 2 actions) with a rollout of 4 envs x num_steps: the
// policy's own actions at random observations, the critic's values and random advantages.
struct RandomRollout {
  Rng rng;
  GaussianPolicy policy;
  Mlp value;
  RolloutBuffer buf;

  RandomRollout(uint64_t seed, const std::vector<int>& hidden, int num_steps)
      : rng(seed),
        policy(3, 2, hidden, Activation::Tanh),
        value(layerSizes(3, hidden, 1), Activation::Tanh),
        buf(4, num_steps, 3, 2) {
    policy.init(rng);
    value.initOrthogonal(rng, std::sqrt(2.0), 1.0);
    buf.obs = randomMatrix(3, 4 * num_steps, rng);
    policy.sample(buf.obs, rng, buf.actions, buf.log_probs);
    buf.values = value.forward(buf.obs).row(0).transpose();
    buf.advantages = randomMatrix(4 * num_steps, 1, rng);
    buf.returns = buf.advantages + buf.values;
  }
};

// The PPO update with a tiny learning rate changes the surrogate by about -lr |grad| and
// leaves the ratio near 1; its statistics are finite and within their ranges.
TEST(Ppo, UpdateLowersTheSurrogateAndReportsStatistics) {
  RandomRollout r(3, {16, 16}, 64);
  GaussianPolicy& policy = r.policy;
  const RolloutBuffer& buf = r.buf;
  PpoConfig cfg;
  cfg.epochs = 4;
  cfg.minibatches = 4;
  OptimizerConfig oc;
  oc.learning_rate = 1e-3;
  Optimizer popt(oc, policy.net().numParams()), vopt(oc, r.value.numParams());
  Ppo ppo(cfg);
  const double value_loss_before = 0.5 * buf.advantages.squaredNorm() / 256;
  const PpoStats s = ppo.update(policy, r.value, popt, vopt, buf, r.rng);
  EXPECT_EQ(s.epochs_run, 4);
  EXPECT_EQ(popt.steps(), 16);
  EXPECT_LT(s.policy_loss, 0.0);  // the surrogate of normalized advantages starts at 0 and falls
  EXPECT_GT(s.policy_grad_norm, 0.0);
  EXPECT_GE(s.clip_fraction, 0.0);
  EXPECT_LE(s.clip_fraction, 1.0);
  EXPECT_GE(s.approx_kl, 0.0);
  EXPECT_LT(s.value_loss, value_loss_before * 1.01);
  EXPECT_NEAR(s.entropy, policy.entropy(), 1e-12);
}

// ppo.min_log_std / max_log_std: an entropy penalty drives the log-std down, a bonus up; with the
// floor (ceiling) every component ends exactly on it, without it beyond it.
TEST(Ppo, LogStdFloorAndCeilingHoldAgainstTheEntropyTerm) {
  const auto finalLogStd = [](double entropy_coef, double floor, double ceiling) {
    RandomRollout r(4, {8}, 16);
    PpoConfig cfg;
    cfg.epochs = 4;
    cfg.minibatches = 2;
    cfg.entropy_coef = entropy_coef;  // < 0: minimizing surrogate - coef H lowers the entropy
    cfg.min_log_std = floor;
    cfg.max_log_std = ceiling;
    OptimizerConfig oc;
    oc.learning_rate = 0.05;
    Optimizer popt(oc, r.policy.net().numParams()), vopt(oc, r.value.numParams());
    Ppo(cfg).update(r.policy, r.value, popt, vopt, r.buf, r.rng);
    return Eigen::VectorXd(r.policy.logStd());
  };
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_LT(finalLogStd(-1.0, -inf, inf).maxCoeff(), -0.2);
  const Eigen::VectorXd floored = finalLogStd(-1.0, -0.1, inf);
  EXPECT_EQ(floored[0], -0.1);
  EXPECT_EQ(floored[1], -0.1);
  EXPECT_GT(finalLogStd(1.0, -inf, inf).minCoeff(), 0.2);
  const Eigen::VectorXd capped = finalLogStd(1.0, -inf, 0.1);
  EXPECT_EQ(capped[0], 0.1);
  EXPECT_EQ(capped[1], 0.1);
}

}  // namespace
