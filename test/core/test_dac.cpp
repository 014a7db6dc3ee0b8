// dac and absorbing states: the absorbing transitions sit exactly where episodes terminated
// (replayed against the environment) and never where they were truncated; the expert's absorbing
// pairs and their 1/subsample weight; the off-policy GAIL-VR term against finite differences,
// with the critics held; dac learns the point mass from the PD expert, bit for bit for a seed and
// across a resume; bad settings are refused by name.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>

#include "gail_vr/core/absorbing.h"
#include "gail_vr/core/algorithm.h"
#include "gail_vr/core/off_policy_trainer.h"
#include "gail_vr/core/reward_model.h"
#include "gail_vr/core/sac.h"
#include "gail_vr/core/td3.h"
#include "gail_vr/core/trainer.h"
#include "gail_vr/core/variance_regularizer.h"
#include "off_policy_test_util.h"
#include "point_mass_env.h"

using namespace gail_vr;
using gail_vr::testing::expectRefusal;
using gail_vr::testing::expertDemos;
using gail_vr::testing::offPolicyRefusal;
using gail_vr::testing::PointMassEnv;
using gail_vr::testing::smallReplayConfig;
using gail_vr::testing::trainedCheckpoint;
using gail_vr::testing::trainedPointMassReturn;

namespace {
TrainerConfig smallDac(int64_t steps) {
  TrainerConfig c = smallReplayConfig("dac", steps);
  c.discriminator.hidden = {32, 32};
  return c;
}

// Two trajectories of 3 pairs: the first terminated, the second truncated.
Demonstrations twoEndings(int subsample) {
  Demonstrations d;
  d.add(Eigen::MatrixXd::Constant(2, 3, 0.5), Eigen::MatrixXd::Constant(1, 3, 0.25), 1.0, EpisodeEnd::Terminated);
  d.add(Eigen::MatrixXd::Constant(2, 3, -0.5), Eigen::MatrixXd::Constant(1, 3, -0.25), 2.0, EpisodeEnd::Truncated);
  d.subsample = subsample;
  return d;
}

Eigen::MatrixXd entry(const Checkpoint& ck, const std::string& name, Eigen::Index rows, Eigen::Index cols) {
  const Eigen::VectorXd v = ck.get(name, rows * cols);
  return Eigen::Map<const Eigen::MatrixXd>(v.data(), rows, cols);
}
}  // namespace

// One env, random actions throughout (learning_starts beyond the run): the buffer, in insertion
// order, is replayed (its actions) against a fresh env of the same seed. Every transition the env terminates
// leads into the absorbing state, with terminated 0, and is followed by the absorbing state's own
// loop; a truncated one keeps its real final observation and its truncated flag.
TEST(Absorbing, TransitionsEnterItExactlyWhereEpisodesTerminate) {
  TrainerConfig c = smallDac(6000);
  c.replay.learning_starts = 100000;
  const int max_steps = 150;  // random walks leave |x| <= 3 within it often, and some do not
  PointMassEnv env(1, 11, max_steps);
  const Demonstrations demos = expertDemos(2, 3);
  OffPolicyTrainer t(c, env, &demos, 5);
  t.train(nullptr);
  Checkpoint ck;
  t.save(ck);
  const Eigen::Index n = ck.getInt("replay.size");
  const Eigen::MatrixXd obs = entry(ck, "replay.obs", 3, n), next = entry(ck, "replay.next_obs", 3, n),
                        act = entry(ck, "replay.actions", 1, n);
  const Eigen::VectorXd rew = ck.get("replay.rewards", n), term = ck.get("replay.terminated", n),
                        trunc = ck.get("replay.truncated", n);
  const Eigen::Vector3d absorbing(0, 0, 1);
  // The buffer holds float32, and the replayed env steps with the float actions: states agree to
  // float precision, not bit for bit.
  auto near = [](const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) { return (a - b).cwiseAbs().maxCoeff() < 1e-5; };

  PointMassEnv replayed(1, 11, max_steps);
  Eigen::MatrixXd o;
  replayed.reset(o);
  StepResult step;
  int terminations = 0, truncations = 0;
  Eigen::Index j = 0;
  for (; j < n; ++j) {
    ASSERT_EQ(obs(2, j), 0.0) << "transition " << j << " starts from a real state";
    EXPECT_TRUE(near(obs.col(j).head(2), o.col(0))) << j;
    EXPECT_EQ(term[j], 0.0) << j;  // with absorbing states no transition is terminal
    replayed.step(act.col(j), step);
    EXPECT_NEAR(rew[j], step.reward[0], 1e-5) << j;
    if (step.terminated[0]) {
      ++terminations;
      EXPECT_EQ(next.col(j), absorbing) << j;
      EXPECT_EQ(trunc[j], 0.0) << j;
      ASSERT_LT(j + 1, n);
      ++j;  // the absorbing state's loop: zero action and reward, into itself
      EXPECT_EQ(obs.col(j), absorbing) << j;
      EXPECT_EQ(next.col(j), absorbing) << j;
      EXPECT_EQ(act(0, j), 0.0) << j;
      EXPECT_EQ(rew[j], 0.0) << j;
      EXPECT_EQ(term[j] + trunc[j], 0.0) << j;
    } else {
      EXPECT_EQ(next(2, j), 0.0) << j;
      EXPECT_TRUE(near(next.col(j).head(2), step.final_obs.col(0))) << j;
      EXPECT_EQ(trunc[j], double(step.truncated[0])) << j;
      truncations += step.truncated[0];
    }
    o = step.obs;
  }
  const Eigen::Index loops = (obs.row(2).array() == 1.0).count();
  std::printf("absorbing: %lld transitions, %d terminated, %d truncated episodes\n", (long long)n, terminations,
              truncations);
  EXPECT_GT(terminations, 5);
  EXPECT_GT(truncations, 5);
  EXPECT_EQ(loops, terminations);
  EXPECT_EQ(n, 6000 + terminations);
}

// Without absorbing states the same loop stores a terminated transition as terminal, with its
// real final observation, and no loop.
TEST(Absorbing, OffStoresTerminalTransitionsAsTheEnvEndsThem) {
  TrainerConfig c = smallDac(3000);
  c.replay.learning_starts = 100000;
  c.absorbing = false;
  PointMassEnv env(1, 11, 150);
  const Demonstrations demos = expertDemos(2, 3);
  OffPolicyTrainer t(c, env, &demos, 5);
  t.train(nullptr);
  Checkpoint ck;
  t.save(ck);
  EXPECT_EQ(ck.getInt("replay.size"), 3000);
  EXPECT_GT(ck.get("replay.terminated", 3000).sum(), 5.0);
}

// The expert's side: one absorbing pair per terminated trajectory, after the real pairs, with
// zero action and weight 1/subsample; none for the truncated one; sampled in proportion.
TEST(Absorbing, ExpertPairsAddOneWeightedAbsorbingPairPerTerminatedTrajectory) {
  const Demonstrations d = twoEndings(20);
  const ExpertPairs plain(d, false);
  EXPECT_EQ(plain.obs.rows(), 2);
  EXPECT_EQ(plain.obs.cols(), 6);
  EXPECT_EQ(plain.absorbing_pairs, 0);
  EXPECT_EQ(plain.weights, Eigen::VectorXd::Ones(6));

  const ExpertPairs pairs(d, true);
  ASSERT_EQ(pairs.obs.rows(), 3);
  ASSERT_EQ(pairs.obs.cols(), 7);
  EXPECT_EQ(pairs.absorbing_pairs, 1);
  EXPECT_EQ(pairs.obs.topLeftCorner(2, 6), d.obs);
  EXPECT_EQ(pairs.obs.row(2).head(6), Eigen::RowVectorXd::Zero(6));
  EXPECT_EQ(pairs.obs.col(6), Eigen::Vector3d(0, 0, 1));
  EXPECT_EQ(pairs.actions.col(6), Eigen::VectorXd::Zero(1));
  EXPECT_EQ(pairs.weights.head(6), Eigen::VectorXd::Ones(6));
  EXPECT_DOUBLE_EQ(pairs.weights[6], 1.0 / 20.0);

  Rng rng(3);
  const int draws = 400000;
  int hits = 0;
  for (Eigen::Index i : pairs.sample(draws, rng)) hits += i == 6;
  const double p = (1.0 / 20.0) / (6.0 + 1.0 / 20.0);
  EXPECT_NEAR(double(hits) / draws, p, 4.0 * std::sqrt(p * (1 - p) / draws));

  Demonstrations unknown = twoEndings(20);
  unknown.trajectories[1].end = EpisodeEnd::Unknown;
  try {
    ExpertPairs(unknown, true);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("trajectory 1 does not say whether it terminated"), std::string::npos)
        << e.what();
  }
  EXPECT_NO_THROW(ExpertPairs(unknown, false));
}

// select keeps each trajectory's end and multiplies the subsample.
TEST(Absorbing, SelectKeepsEpisodeEndsAndTheSubsample) {
  Rng rng(1);
  const Demonstrations s = twoEndings(1).select(2, 2, rng);
  EXPECT_EQ(s.subsample, 2);
  EXPECT_EQ(s.trajectories[0].end, EpisodeEnd::Terminated);
  EXPECT_EQ(s.trajectories[1].end, EpisodeEnd::Truncated);
  EXPECT_EQ(s.select(1, 3, rng).subsample, 6);
}

// On policy (gail and its kin): a terminated step's reward is the discriminator's plus the
// absorbing state's discounted value gamma r_abs / (1 - gamma); every other step's is the
// discriminator's alone, with the indicator 0 in its input. With vr_lambda the absorbing columns
// weigh nothing in the regularizer, and the rewards keep the same form.
TEST(Absorbing, OnPolicyATerminatedStepGainsTheAbsorbingStatesValue) {
  for (const double vr_lambda : {0.0, 0.1}) {
    TrainerConfig c = defaultConfig("gail");
    c.absorbing = true;
    c.disc_obs_normalizer = DiscObsNormalizer::Expert;  // fixed statistics: the test recomputes the inputs
    c.discriminator.hidden = {8};
    c.disc_minibatches = 2;
    c.vr_lambda = vr_lambda;
    const Demonstrations demos = twoEndings(20);
    RunningNormalizer shared(2);
    Rng rng(3);
    AdversarialReward reward(c, demos, shared, DiscriminatorLoss::Bce, rng);
    RolloutBuffer rollout(1, 8, 2, 1);
    for (Eigen::Index i = 0; i < 8; ++i) {
      rollout.raw_obs.col(i) << 0.1 * double(i), -0.2 * double(i);
      rollout.env_actions(0, i) = 0.05 * double(i);
    }
    rollout.terminated[3] = 1;
    rollout.truncated[7] = 1;
    IterationStats stats;
    reward.label(rollout, rng, stats);
    const RunningNormalizer norm = frozenStatistics(demos, c.obs_clip);
    Eigen::MatrixXd x(4, 9);
    x.setZero();
    x.topLeftCorner(2, 8) = norm.normalize(rollout.raw_obs);
    x.topRightCorner(2, 1) = norm.normalize(Eigen::Vector2d::Zero());
    x(2, 8) = 1;
    x.block(3, 0, 1, 8) = rollout.env_actions;
    const Eigen::VectorXd r = reward.discriminator().reward(x);
    for (Eigen::Index i = 0; i < 8; ++i) {
      const double expected = r[i] + (i == 3 ? c.gamma * r[8] / (1 - c.gamma) : 0.0);
      EXPECT_NEAR(rollout.rewards[i], expected, 1e-12 * std::max(1.0, std::abs(expected))) << i;
    }
    EXPECT_GT(r[8], 0.0);  // gail's reward -log(1 - D) is positive: ending pays, unless D learns it is not expert
    EXPECT_TRUE(std::isfinite(stats.d_loss) && stats.d_loss > 0);
  }
}

// A gail session with absorbing states on the point mass (whose random episodes terminate)
// trains, and a resumed one continues it bit for bit.
TEST(Absorbing, AnOnPolicySessionResumesBitForBit) {
  const Demonstrations demos = expertDemos(4, 5);
  TrainerConfig c = defaultConfig("gail_gp");
  c.absorbing = true;
  c.num_steps = 64;
  c.total_env_steps = 1024;
  c.policy_hidden = c.value_hidden = {16};
  c.discriminator.hidden = {16};
  PointMassEnv env_a(4, 3);
  Trainer straight(c, env_a, &demos, 9);
  straight.iterate();
  straight.iterate();
  Checkpoint half;
  straight.save(half);
  const IterationStats s_straight = straight.iterate();
  Checkpoint at_end;
  straight.save(at_end);
  PointMassEnv env_b(4, 77);
  Trainer resumed(c, env_b, &demos, 1234);
  resumed.load(half);
  const IterationStats s_resumed = resumed.iterate();
  Checkpoint resumed_end;
  resumed.save(resumed_end);
  EXPECT_GT(s_straight.episodes, 0);
  EXPECT_EQ(s_straight.d_loss, s_resumed.d_loss);
  EXPECT_EQ(at_end.get("disc", -1).size(), (2 + 1 + 1) * 16 + 16 + 16 + 1);  // the indicator is an input
  for (const std::string name : {"disc", "policy", "value"})
    EXPECT_EQ(at_end.get(name, -1), resumed_end.get(name, -1)) << name;
}

// At the absorbing state the only action is zero and nothing is decided: SAC's and TD3's targets
// into it bootstrap from min_j Qbar_j(s_abs, 0), with no entropy and no smoothing noise (SAC's
// absorbing_entropy target: alpha * target_entropy, and the live columns' targets unchanged),
// and their actors learn nothing there (an absorbing column added to the batch leaves the actor's
// gradient as it was).
TEST(Absorbing, LearnersBootstrapTheAbsorbingStateAtItsZeroActionAndDoNotActThere) {
  const Eigen::VectorXd low = Eigen::VectorXd::Constant(1, -2), high = Eigen::VectorXd::Constant(1, 2);
  ReplayBatchT<double> b;
  const int B = 6;
  Rng data(5);
  b.obs = Eigen::MatrixXd::Zero(3, B);
  b.next_obs = Eigen::MatrixXd::Zero(3, B);
  b.actions.resize(1, B);
  b.rewards.resize(B);
  for (int j = 0; j < B; ++j) {
    b.obs(0, j) = data.normal(), b.obs(1, j) = data.normal();
    b.next_obs(0, j) = data.normal(), b.next_obs(1, j) = data.normal();
    b.actions(0, j) = data.uniform(-2, 2), b.rewards[j] = data.normal();
  }
  b.terminated = b.truncated = Eigen::VectorXd::Zero(B);
  b.next_obs.col(2) = absorbingState(2);                 // a terminated transition, into the absorbing state
  b.obs.col(5) = b.next_obs.col(5) = absorbingState(2);  // the absorbing state's loop
  b.actions(0, 5) = 0;
  const Eigen::MatrixXd zero = Eigen::MatrixXd::Zero(1, 1);
  auto expectAbsorbingTargets = [&](auto& learner, TwinCriticT<double>& critics, double gamma, const char* name,
                                    double entropy = 0) {
    Rng rng(3);
    const Eigen::VectorXd y = learner.tdTargets(b, rng);
    for (const int j : {2, 5}) {
      const double q = critics.targetMin(Eigen::MatrixXd(b.next_obs.col(j)), zero)[0];
      EXPECT_NEAR(y[j], b.rewards[j] + gamma * (q + entropy), 1e-12) << name << " column " << j;
    }
    return y;
  };
  SacConfig sc;
  sc.hidden = {8};
  sc.absorbing_row = 2;
  sc.init_alpha = 0.7;
  Rng init(1);
  SacT<double> sac(3, low, high, sc, init);
  const Eigen::VectorXd y_zero = expectAbsorbingTargets(sac, sac.critics(), sc.gamma, "sac");
  sc.absorbing_entropy = "target";
  Rng same_init(1);
  SacT<double> sac_target(3, low, high, sc, same_init);
  const Eigen::VectorXd y_target =
      expectAbsorbingTargets(sac_target, sac_target.critics(), sc.gamma, "sac target", 0.7 * -1.0);
  for (const int j : {0, 1, 3, 4}) EXPECT_EQ(y_target[j], y_zero[j]) << "live column " << j;
  Td3Config tc;
  tc.hidden = {8};
  tc.absorbing_row = 2;
  Td3T<double> td3(3, low, high, tc, init);
  expectAbsorbingTargets(td3, td3.critics(), tc.gamma, "td3");

  // The actors: the batch without its absorbing column (the last) gives the same gradient.
  ReplayBatchT<double> real = b;
  real.obs = b.obs.leftCols(5);
  real.actions = b.actions.leftCols(5);
  Eigen::VectorXd log_probs;
  Rng r1(8), r2(8);
  sac.actorLossAndGrad(b, r1, log_probs);
  const Eigen::VectorXd with = sac.actor().net().grad();
  sac.actorLossAndGrad(real, r2, log_probs);
  EXPECT_LT((with - sac.actor().net().grad()).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_GT(with.cwiseAbs().maxCoeff(), 1e-6);
  td3.actorLossAndGrad(b);
  const Eigen::VectorXd with_td3 = td3.actor().grad();
  td3.actorLossAndGrad(real);
  EXPECT_LT((with_td3 - td3.actor().grad()).cwiseAbs().maxCoeff(), 1e-12);
}

// f(w) = (1/2B) sum_ij (r_w(x_i) + b_i - Q_ij)^2 with the bootstrap b and the critics' Q held:
// the discriminator's step weights give -lambda * grad_w f, checked by central differences of f
// through the discriminator's weights, at moderate and saturated logits.
TEST(OffPolicyVr, TheTermsGradientMatchesFiniteDifferencesOfTheBellmanError) {
  for (const RewardForm form : {RewardForm::Gail, RewardForm::AirlLogit, RewardForm::PositiveLog})
    for (const double logit_scale : {1.0, 8.0}) {
      Rng rng(7);
      DiscriminatorConfig dc;
      dc.hidden = {6};
      dc.reward_form = form;
      Discriminator disc(3, dc, rng);
      disc.net().params() *= logit_scale;
      const int B = 5;
      Eigen::MatrixXd policy(3, B), expert(3, B), q(B, 2);
      Eigen::VectorXd boot(B);
      for (int i = 0; i < B; ++i) {
        for (int r = 0; r < 3; ++r) policy(r, i) = rng.normal(), expert(r, i) = rng.normal();
        boot[i] = rng.normal();
        q(i, 0) = rng.normal(), q(i, 1) = rng.normal();
      }
      auto deltas = [&](Discriminator& d) {
        const Eigen::VectorXd r = d.reward(policy) + boot;
        Eigen::MatrixXd delta(B, 2);
        for (int j = 0; j < 2; ++j) delta.col(j) = r - q.col(j);
        return delta;
      };
      const double lambda = 0.7;
      const OffPolicyVrTerm term = offPolicyVrTerm(deltas(disc), lambda);
      EXPECT_NEAR(term.f, deltas(disc).squaredNorm() / (2.0 * B), 1e-15);
      const Eigen::VectorXd none;
      disc.lossAndGradient(expert, policy, nullptr, none);
      const Eigen::VectorXd plain = disc.net().grad();
      disc.lossAndGradient(expert, policy, &term.weights, none);
      const Eigen::VectorXd push = disc.net().grad() - plain;  // -lambda * grad f
      Discriminator probe = disc;
      const double h = 1e-6;
      double worst = 0, scale = 0;
      for (Eigen::Index k = 0; k < disc.net().numParams(); ++k) {
        probe.net().params() = disc.net().params();
        probe.net().params()[k] += h;
        const double up = offPolicyVrTerm(deltas(probe), lambda).f;
        probe.net().params()[k] -= 2 * h;
        const double down = offPolicyVrTerm(deltas(probe), lambda).f;
        const double fd = -lambda * (up - down) / (2 * h);
        worst = std::max(worst, std::abs(fd - push[k]));
        scale = std::max(scale, std::abs(fd));
      }
      EXPECT_GT(scale, 1e-6) << rewardFormName(form);
      EXPECT_LT(worst, 1e-6 * std::max(1.0, scale)) << rewardFormName(form) << " x" << logit_scale;
    }
}

// The held critics: the learners' TD errors move with the batch's rewards one for one, whatever
// the rewards (the dropped sum of docs/OFF_POLICY_VR.md is zero by construction).
TEST(OffPolicyVr, TdErrorsDependOnTheRewardsOnlyOneForOne) {
  for (const std::string learner : {"sac", "td3"}) {
    TrainerConfig c = smallDac(1000);
    Rng init(2);
    const LearnerParts parts{c, 3, 2, Eigen::VectorXd::Constant(1, -1), Eigen::VectorXd::Constant(1, 1), nullptr, init};
    std::unique_ptr<OffPolicyLearner> l = learner == "sac" ? makeSacLearner(parts) : makeTd3Learner(parts);
    ReplayBatch b;
    Rng data(4);
    const int B = 16;
    b.obs = Eigen::MatrixXf::Random(3, B);
    b.next_obs = Eigen::MatrixXf::Random(3, B);
    b.actions = Eigen::MatrixXf::Random(1, B);
    b.rewards = Eigen::VectorXf::Random(B);
    b.terminated = Eigen::VectorXf::Zero(B);
    b.truncated = Eigen::VectorXf::Zero(B);
    b.terminated[3] = 1;
    Rng r1(9), r2(9);
    const Eigen::MatrixXf d1 = l->tdErrors(b, r1);
    ReplayBatch shifted = b;
    shifted.rewards = Eigen::VectorXf::Random(B) * 5.0f;
    const Eigen::MatrixXf d2 = l->tdErrors(shifted, r2);
    for (int j = 0; j < 2; ++j)
      EXPECT_LT(((d2.col(j) - d1.col(j)) - (shifted.rewards - b.rewards)).cwiseAbs().maxCoeff(), 1e-5) << learner;
  }
}

// DAC learns the point mass from 10 PD-expert episodes (expert about 47, random about 14), with
// sac and with td3 under it, with and without GAIL-VR's term, under the demonstrations' statistics,
// and judging the actor's mean actions.
TEST(Dac, LearnsThePointMassFromTheExpert) {
  const Demonstrations demos = expertDemos(10, 5);
  struct Case {
    std::string learner;
    double vr_lambda;
    DiscObsNormalizer obs = DiscObsNormalizer::None;
    std::string disc_actions = "sampled";
  };
  for (const Case& k :
       {Case{"sac", 0.0}, Case{"td3", 0.0}, Case{"sac", 0.1}, Case{"sac", 0.0, DiscObsNormalizer::Expert},
        Case{"sac", 0.0, DiscObsNormalizer::None, "mean"}}) {
    TrainerConfig c = smallDac(10000);
    c.dac.learner = k.learner;
    c.vr_lambda = k.vr_lambda;
    c.disc_obs_normalizer = k.obs;
    c.dac.disc_actions = k.disc_actions;
    IterationStats last;
    const double ret = trainedPointMassReturn(c, demos, last);
    std::printf(
        "dac/%s vr %.1f obs %s disc_actions %s point mass: return %.2f (expert %.2f), d_loss %.3f, "
        "accuracies %.2f %.2f, vr_term %.4f, adv var %.4f\n",
        k.learner.c_str(), k.vr_lambda, discObsNormalizerName(k.obs).c_str(), k.disc_actions.c_str(), ret,
        demos.meanReturn(), last.d_loss, last.disc_expert_accuracy, last.disc_policy_accuracy, last.vr_term,
        last.advantage_variance);
    EXPECT_GT(ret, 40.0) << k.learner;
    EXPECT_GT(last.d_loss, 0.0);
    EXPECT_TRUE(std::isfinite(last.advantage_variance) && last.advantage_variance > 0);
    EXPECT_EQ(last.vr_term > 0, k.vr_lambda > 0);
  }
}

// The same seed gives the same checkpoint bytes; a resumed run continues them bit for bit
// (the discriminator and its optimizer are in the checkpoint).
TEST(Dac, ResumeContinuesBitForBit) {
  const Demonstrations demos = expertDemos(4, 5);
  TrainerConfig c = smallDac(3000);
  c.vr_lambda = 0.1;
  const Checkpoint at_end = trainedCheckpoint(c, demos, 3000, 3, 9, nullptr);
  const Checkpoint half = trainedCheckpoint(c, demos, 2000, 3, 9, nullptr);
  const Checkpoint resumed_end =
      trainedCheckpoint(c, demos, 3000, 77, 1234, &half);  // env and seeds from the checkpoint
  for (const std::string name : {"disc", "disc_opt.m", "sac.actor", "sac.critic1", "replay.obs", "replay.rewards"}) {
    ASSERT_TRUE(at_end.has(name)) << name;
    EXPECT_EQ(at_end.get(name, -1), resumed_end.get(name, -1)) << name;
  }
}

// With dac.disc_actions mean the discriminator's step takes the actor's mean actions where the
// batch holds other ones, and keeps the absorbing state's loop at its zero action: after one
// update its weights are those of a sampled-actions learner handed that batch, and not those of
// one handed the stored batch. The reward still judges the stored pairs.
TEST(Dac, MeanDiscActionsJudgeTheActorsMeanActionsAndRewardTheStoredPairs) {
  const Demonstrations demos = expertDemos(2, 5);
  const int od = int(demos.obsDim()), ad = int(demos.actDim()), B = 8;
  const Eigen::VectorXd low = Eigen::VectorXd::Constant(ad, -1), high = Eigen::VectorXd::Constant(ad, 1);
  ReplayBatch b;
  b.obs = b.next_obs = Eigen::MatrixXf::Zero(od + 1, B);
  b.actions = Eigen::MatrixXf::Zero(ad, B);
  b.rewards = b.terminated = b.truncated = Eigen::VectorXf::Zero(B);
  Rng data(5);
  for (int j = 0; j < B - 1; ++j) {
    for (int i = 0; i < od; ++i) b.obs(i, j) = float(data.normal()), b.next_obs(i, j) = float(data.normal());
    for (int i = 0; i < ad; ++i) b.actions(i, j) = float(data.uniform(-1, 1));
  }
  b.obs.col(B - 1) = b.next_obs.col(B - 1) = absorbingState(od).cast<float>();  // its loop, action 0
  auto learner = [&](const std::string& disc_actions) {
    TrainerConfig c = smallDac(1000);
    c.dac.disc_actions = disc_actions;
    Rng init(7);
    return findAlgorithm("dac").learner({c, od + 1, od, low, high, &demos, init});
  };
  auto disc = [](OffPolicyLearner& l) {
    Checkpoint ck;
    l.save(ck);
    return ck.get("disc", -1);
  };
  auto updated = [&](OffPolicyLearner& l, const ReplayBatch& batch) {
    Rng rng(9);
    OffPolicyStats sums;
    l.update(batch, rng, sums);
    IterationStats stats;
    l.report(stats);
    return stats;
  };
  auto mean = learner("mean"), given = learner("sampled"), stored = learner("sampled");
  ReplayBatch at_means = b;
  at_means.actions = mean->meanActions(b.obs);
  EXPECT_GT(at_means.actions.col(B - 1).cwiseAbs().maxCoeff(), 1e-4);  // the actor would act there
  EXPECT_GT((at_means.actions - b.actions).leftCols(B - 1).cwiseAbs().minCoeff(), 1e-4);
  at_means.actions.col(B - 1).setZero();
  const IterationStats mean_stats = updated(*mean, b);
  updated(*given, at_means);
  updated(*stored, b);
  EXPECT_EQ(disc(*mean), disc(*given));
  EXPECT_NE(disc(*mean), disc(*stored));

  TrainerConfig c = smallDac(1000);
  Rng init(1);
  Discriminator judge(od + 1 + ad, c.discriminator, init);
  judge.net().params() = disc(*mean);
  RunningNormalizer raw(od, std::numeric_limits<double>::infinity(), 0.0);
  raw.setFrozen(true);
  const Eigen::VectorXd rewards = judge.reward(absorbingInputs(b.obs.cast<double>(), b.actions.cast<double>(), raw));
  EXPECT_NEAR(mean_stats.reward_mean, rewards.mean(), 1e-5);
  EXPECT_GT(std::abs(mean_stats.reward_mean -
                     judge.reward(absorbingInputs(b.obs.cast<double>(), at_means.actions.cast<double>(), raw)).mean()),
            1e-4);
}

// dac's defaults are the ones docs/results/dac_small measured: absorbing states, DAC's logit reward,
// a gradient penalty of 10 and the discriminator on raw observations.
TEST(Dac, DefaultsAreTheMeasuredOnes) {
  const TrainerConfig c = defaultConfig("dac");
  EXPECT_TRUE(c.absorbing);
  EXPECT_EQ(c.discriminator.reward_form, RewardForm::AirlLogit);
  EXPECT_EQ(c.discriminator.gp_coef, 10.0);
  EXPECT_EQ(c.disc_obs_normalizer, DiscObsNormalizer::None);
}

TEST(Dac, BadSettingsAreRefusedByName) {
  const Demonstrations demos = expertDemos(2, 5);
  expectRefusal(smallDac(1000), nullptr, "dac needs demonstrations");
  TrainerConfig c = smallDac(1000);
  c.dac.learner = "ddpg";
  expectRefusal(c, &demos, "dac.learner must be sac or td3 (it is 'ddpg')");
  c = smallDac(1000);
  c.dac.disc_actions = "noisy";
  expectRefusal(c, &demos, "dac.disc_actions must be sampled or mean (it is 'noisy')");
  TrainerConfig sac = defaultConfig("sac");
  sac.dac.disc_actions = "mean";
  expectRefusal(sac, nullptr, "dac.learner and dac.disc_actions are dac's");
  c = smallDac(1000);
  c.absorbing = true;
  c.sac.absorbing_entropy = "half";
  expectRefusal(c, &demos, "absorbing_entropy must be zero or target (it is 'half')");
  for (const bool td3 : {false, true}) {
    TrainerConfig other = td3 ? smallDac(1000) : defaultConfig("sac");
    if (td3) other.dac.learner = "td3", other.absorbing = true;
    other.sac.absorbing_entropy = "target";
    expectRefusal(other, td3 ? &demos : nullptr, "sac.absorbing_entropy target is dac's with absorbing");
  }
  c = smallDac(1000);
  c.vr_lambda = -0.1;
  expectRefusal(c, &demos, "vr_lambda must be >= 0");
  c = smallDac(1000);
  c.disc_obs_normalizer = DiscObsNormalizer::Shared;
  expectRefusal(c, &demos, "disc_obs_normalizer must be expert or none");
  TrainerConfig gail = defaultConfig("gail");
  gail.disc_obs_normalizer = DiscObsNormalizer::None;
  expectRefusal(gail, &demos, "disc_obs_normalizer none is dac's");
  EXPECT_EQ(parseDiscObsNormalizer("none"), DiscObsNormalizer::None);
  EXPECT_EQ(discObsNormalizerName(DiscObsNormalizer::None), "none");
  c = smallDac(1000);
  c.vr_scale = VrScale::Log;
  expectRefusal(c, &demos, "vr_scale must be per_step");
  sac = defaultConfig("sac");
  sac.absorbing = true;
  expectRefusal(sac, nullptr, "absorbing must be false for sac");
  for (const std::string algo : {"airl", "mgail", "ppo", "bc"}) {
    TrainerConfig other = defaultConfig(algo);
    other.absorbing = true;
    EXPECT_THROW(other.validate(), std::invalid_argument) << algo;
  }
  c = smallDac(1000);
  c.gamma = 1.0;
  expectRefusal(c, &demos, "gamma must be < 1 with absorbing");
  Demonstrations unknown = expertDemos(2, 5);
  unknown.trajectories[0].end = EpisodeEnd::Unknown;
  expectRefusal(smallDac(1000), &unknown, "trajectory 0 does not say whether it terminated");
  c = smallDac(1000);
  c.absorbing = false;
  EXPECT_EQ(offPolicyRefusal(c, &unknown), "no error");
}
