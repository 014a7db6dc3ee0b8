#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <functional>
#include <numeric>

#include "gail_vr/core/policy_io.h"
#include "gail_vr/core/trainer.h"
#include "point_mass_env.h"

using namespace gail_vr;
using gail_vr::testing::expertDemos;
using gail_vr::testing::PointMassEnv;

namespace {

// The scripted PD expert as DAgger's oracle.
class PdExpert : public ExpertPolicy {
public:
  void act(const Eigen::MatrixXd& raw_obs, Eigen::MatrixXd& actions) override {
    actions = PointMassEnv::expertAction(raw_obs);
    ++calls;
  }
  int calls = 0;
};

double meanReturn(Trainer& t, uint64_t seed, int episodes = 40) {
  PointMassEnv env(8, seed);
  Rng rng(seed);
  const std::vector<double> r = evaluatePolicy(t.policy(), t.obsNormalizer(), env, episodes, true, rng);
  double s = 0;
  for (double v : r) s += v;
  return s / double(r.size());
}

double randomReturn(uint64_t seed) {
  PointMassEnv env(8, seed);
  Rng rng(seed);
  Eigen::MatrixXd obs;
  env.reset(obs);
  StepResult step;
  double total = 0;
  int episodes = 0;
  Eigen::VectorXd running = Eigen::VectorXd::Zero(8);
  while (episodes < 80) {
    Eigen::MatrixXd act(1, 8);
    for (int e = 0; e < 8; ++e) act(0, e) = rng.uniform(-1, 1);
    env.step(act, step);
    running += step.reward;
    for (int e = 0; e < 8; ++e)
      if (step.terminated[e] || step.truncated[e]) {
        total += running[e];
        running[e] = 0;
        ++episodes;
      }
  }
  return total / episodes;
}

// The running statistics of the demonstrations' observations alone.
RunningNormalizer statisticsOf(const Demonstrations& demos, double clip) {
  RunningNormalizer n(demos.obsDim(), clip);
  n.update(demos.obs);
  return n;
}

TrainerConfig smallConfig(const std::string& algo, int64_t steps) {
  TrainerConfig c = defaultConfig(algo);
  c.total_env_steps = steps;
  c.num_steps = 128;
  c.policy_hidden = {32, 32};
  c.value_hidden = {32, 32};
  c.policy_optimizer.learning_rate = 1e-3;
  c.value_optimizer.learning_rate = 1e-3;
  c.ppo.epochs = 5;
  c.ppo.minibatches = 8;
  c.discriminator.hidden = {32, 32};
  c.discriminator.optimizer.learning_rate = 1e-3;
  c.disc_minibatches = 4;
  c.mgail.model_hidden = {32, 32};
  c.mgail.model_minibatches = 8;
  c.mgail.minibatches = 4;
  return c;
}

TEST(Trainer, PpoLearnsThePointMassTask) {
  PointMassEnv env(8, 1);
  Trainer t(smallConfig("ppo", 150000), env, nullptr, 1);
  t.train(nullptr);
  const double expert = expertDemos(40, 99).meanReturn();
  const double random = randomReturn(98);
  const double ppo = meanReturn(t, 97);
  std::printf("point mass: random %.2f, PD expert %.2f, PPO %.2f after %lld steps\n", random, expert, ppo,
              (long long)t.envSteps());
  EXPECT_GT(ppo, 40.0);  // the PD expert reaches about 47, a uniform random policy about 14
}

// Imitation of the PD expert on the point mass, never seeing the true reward: each algorithm
// reaches its normalized score (against 20 expert episodes and a uniform random policy) and the
// statistics that show how. GAIL-VR, MGAIL and AIRL (f - log pi, with f = g + gamma h' - h, and
// its state-only g) learn from 20 demonstration episodes in 150k steps; DAgger from 3 with the
// expert labelling the visited states, in 10 iterations.
struct ImitationCase {
  std::string name, algo;
  int demo_episodes;
  int64_t steps;
  double min_score;
  std::function<void(TrainerConfig&)> configure = [](TrainerConfig&) {};
  std::function<void(const IterationStats&)> check = [](const IterationStats&) {};
};

class Imitation : public ::testing::TestWithParam<ImitationCase> {};

TEST_P(Imitation, ReachesTheScriptedExpertsScore) {
  const ImitationCase& c = GetParam();
  const Demonstrations demos = expertDemos(c.demo_episodes, 5);
  const double expert = expertDemos(20, 5).meanReturn(), random = randomReturn(6);
  PdExpert pd;
  PointMassEnv env(8, 2);
  TrainerConfig config = smallConfig(c.algo, c.steps);
  c.configure(config);
  Trainer t(config, env, &demos, 2, &pd);
  IterationStats last;
  t.train([&](const IterationStats& s) { last = s; });
  const double score = (meanReturn(t, 7) - random) / (expert - random);
  std::printf(
      "%s point mass: normalized score %.3f after %lld steps (expert %.2f, random %.2f), d_loss %.3f, "
      "vr %.4f, model loss %.2e, %lld labelled pairs\n",
      c.name.c_str(), score, (long long)t.envSteps(), expert, random, last.d_loss, last.vr_term, last.model_loss,
      (long long)last.dataset_pairs);
  EXPECT_GT(score, c.min_score);
  c.check(last);
}

INSTANTIATE_TEST_SUITE_P(Trainer, Imitation,
                         ::testing::Values(ImitationCase{"gail_vr", "gail_vr", 20, 150000, 0.8, [](TrainerConfig&) {},
                                                         [](const IterationStats& s) {
                                                           EXPECT_TRUE(std::isfinite(s.d_loss));
                                                           EXPECT_GT(s.vr_term, 0.0);
                                                           EXPECT_GT(s.advantage_variance, 0.0);
                                                         }},
                                           ImitationCase{
                                               "mgail", "mgail", 20, 150000, 0.8, [](TrainerConfig&) {},
                                               [](const IterationStats& s) { EXPECT_LT(s.model_loss, 1e-2); }},
                                           ImitationCase{"dagger", "dagger", 3, 8 * 128 * 10, 0.9},
                                           ImitationCase{"airl", "airl", 20, 150000, 0.8},
                                           ImitationCase{"airl_state_only", "airl", 20, 150000, 0.8,
                                                         [](TrainerConfig& c) { c.airl_state_only = true; }}),
                         [](const ::testing::TestParamInfo<ImitationCase>& info) { return info.param.name; });

TEST(Trainer, SameSeedGivesBitwiseEqualParametersAndStatistics) {
  const Demonstrations demos = expertDemos(5, 5);
  for (const std::string algo : {"gail_vr", "gail_gp", "wgail", "ppo", "airl"}) {
    std::vector<Eigen::VectorXd> params;
    std::vector<double> losses;
    for (int run = 0; run < 2; ++run) {
      PointMassEnv env(4, 3);
      Trainer t(smallConfig(algo, 4 * 128 * 3), env, &demos, 42);
      double loss_sum = 0;
      t.train([&](const IterationStats& s) { loss_sum += s.d_loss + s.ppo.value_loss + s.advantage_variance; });
      Eigen::VectorXd p(t.policy().net().numParams() + t.value().numParams());
      p << t.policy().net().params(), t.value().params();
      params.push_back(p);
      losses.push_back(loss_sum);
    }
    EXPECT_EQ(std::memcmp(params[0].data(), params[1].data(), sizeof(double) * params[0].size()), 0) << algo;
    EXPECT_EQ(std::memcmp(&losses[0], &losses[1], sizeof(double)), 0) << algo;
  }
}

// Records the order of startStep / finishStep calls on a PointMassEnv.
class CallLog : public PointMassEnv {
public:
  using PointMassEnv::PointMassEnv;
  void startStep(int first, const Eigen::MatrixXd& a) override {
    calls.push_back("start " + std::to_string(first) + "+" + std::to_string(a.cols()));
    PointMassEnv::startStep(first, a);
  }
  void finishStep(int first, StepResult& out) override {
    calls.push_back("finish " + std::to_string(first));
    PointMassEnv::finishStep(first, out);
  }
  std::vector<std::string> calls;
};

// The rollout steps env_groups groups in turn: group g's next actions go out as soon as its
// step is back, while the other groups are still in flight; nothing is in flight between
// iterations. Up to num_envs groups (sizes N g / G).
TEST(Trainer, EnvGroupsArePipelined) {
  const Demonstrations demos = expertDemos(5, 5);
  TrainerConfig c = smallConfig("gail_vr", 7 * 4 * 2);
  c.num_steps = 4;
  c.ppo.minibatches = 2;
  c.disc_minibatches = 2;
  c.env_groups = 3;
  CallLog env(7, 3);
  Trainer t(c, env, &demos, 42);
  t.iterate();
  const std::vector<std::string> first_iteration(env.calls.begin(), env.calls.end());
  EXPECT_EQ(first_iteration,
            (std::vector<std::string>{"start 0+2", "start 2+2", "start 4+3",  // t = 0
                                      "finish 0",  "start 0+2", "finish 2",  "start 2+2", "finish 4", "start 4+3",  // 1
                                      "finish 0",  "start 0+2", "finish 2",  "start 2+2", "finish 4", "start 4+3",  // 2
                                      "finish 0",  "start 0+2", "finish 2",  "start 2+2", "finish 4", "start 4+3",  // 3
                                      "finish 0",  "finish 2",  "finish 4"}));
  env.calls.clear();
  t.iterate();
  EXPECT_EQ(env.calls, first_iteration);

  c.env_groups = 10;  // more groups than envs: one env each
  CallLog one_each(2, 3);
  Trainer t2(c, one_each, &demos, 42);
  t2.iterate();
  EXPECT_EQ(std::vector<std::string>(one_each.calls.begin(), one_each.calls.begin() + 4),
            (std::vector<std::string>{"start 0+1", "start 1+1", "finish 0", "start 0+1"}));
}

// Saving after iteration 2 and resuming in a fresh trainer gives the same iteration 3 as
// running straight through.
TEST(Trainer, ResumeFromCheckpointContinuesBitwise) {
  const Demonstrations demos = expertDemos(5, 5);
  PdExpert expert;
  for (const std::string algo : {"gail_vr", "airl", "dagger", "mgail"}) {
    TrainerConfig c = smallConfig(algo, 4 * 128 * 10);
    // airl with the regularizer: its every part is in the checkpoint
    c.vr_lambda = algo == "dagger" || algo == "mgail" ? 0.0 : kGailVrLambda;
    c.dagger.beta_decay = 0.5;
    PointMassEnv env_a(4, 3);
    Trainer straight(c, env_a, &demos, 9, &expert);
    straight.iterate();
    straight.iterate();
    Checkpoint ck;
    straight.save(ck);
    const std::string path = ::testing::TempDir() + "/gail_vr_resume_" + std::to_string(::getpid()) + ".ck";
    ck.write(path);
    const IterationStats s_straight = straight.iterate();

    // A fresh environment and trainer with other seeds: everything comes from the checkpoint.
    PointMassEnv env_b(4, 777);
    Trainer resumed(c, env_b, &demos, 1234, &expert);
    EXPECT_THROW(resumed.load(Checkpoint::read(path + ".missing")), CheckpointError);
    resumed.load(Checkpoint::read(path));
    EXPECT_EQ(resumed.iteration(), 2);
    const IterationStats s_resumed = resumed.iterate();
    const std::string name = algo;
    EXPECT_EQ(std::memcmp(&s_straight.bc.train_nll, &s_resumed.bc.train_nll, sizeof(double)), 0) << name;
    EXPECT_EQ(s_straight.dataset_pairs, s_resumed.dataset_pairs) << name;
    EXPECT_EQ(std::memcmp(&s_straight.model_loss, &s_resumed.model_loss, sizeof(double)), 0) << name;
    EXPECT_EQ(std::memcmp(&s_straight.d_loss, &s_resumed.d_loss, sizeof(double)), 0) << name;
    EXPECT_EQ(std::memcmp(&s_straight.advantage_variance, &s_resumed.advantage_variance, sizeof(double)), 0) << name;
    EXPECT_EQ(std::memcmp(straight.policy().net().params().data(), resumed.policy().net().params().data(),
                          sizeof(double) * size_t(straight.policy().net().numParams())),
              0)
        << name;
    std::remove(path.c_str());
  }
}

// A trainer checkpoint is also a policy checkpoint: the restored policy acts bitwise alike.
TEST(Trainer, PolicyCheckpointRestoresTheSameMeanActions) {
  PointMassEnv env(4, 3);
  Trainer t(smallConfig("ppo", 4 * 128), env, nullptr, 5);
  t.iterate();
  Checkpoint ck;
  t.save(ck);
  PolicySnapshot snap = readPolicy(ck);
  const Eigen::MatrixXd raw = (Eigen::MatrixXd(2, 3) << 0.5, -1.0, 2.0, 0.1, 0.0, -0.3).finished();
  const Eigen::MatrixXd expected = t.policy().mean(t.obsNormalizer().normalize(raw)).cwiseMax(-1.0).cwiseMin(1.0);
  const Eigen::MatrixXd got = snap.act(raw, env.actionLow(), env.actionHigh());
  EXPECT_EQ(std::memcmp(expected.data(), got.data(), sizeof(double) * 3), 0);
  EXPECT_EQ(snap.policy.net().sizes(), (std::vector<int>{2, 32, 32, 1}));
  Checkpoint broken;
  broken.put("policy.sizes", Eigen::VectorXd::Constant(1, 2.0));
  EXPECT_THROW(readPolicy(broken), CheckpointError);
}

// train_expert --init-from: a warm-started run acts exactly as the policy it starts from, and a
// policy of other layers is refused with both layouts named.
TEST(Trainer, WarmStartTakesThePolicyAndItsStatistics) {
  PointMassEnv env(4, 3);
  Trainer trained(smallConfig("ppo", 4 * 128), env, nullptr, 5);
  trained.iterate();
  PointMassEnv env_b(4, 3);
  Trainer warm(smallConfig("ppo", 4 * 128), env_b, nullptr, 6);
  warm.warmStart(trained.policy(), trained.obsNormalizer());
  EXPECT_EQ(warm.obsNormalizer().count(), trained.obsNormalizer().count());
  const Eigen::MatrixXd raw = (Eigen::MatrixXd(2, 3) << 0.5, -1.0, 2.0, 0.1, 0.0, -0.3).finished();
  const Eigen::MatrixXd expected = trained.policy().mean(trained.obsNormalizer().normalize(raw));
  const Eigen::MatrixXd got = warm.policy().mean(warm.obsNormalizer().normalize(raw));
  EXPECT_EQ(std::memcmp(expected.data(), got.data(), sizeof(double) * 3), 0);
  EXPECT_EQ(warm.iteration(), 0);

  TrainerConfig wide = smallConfig("ppo", 4 * 128);
  wide.policy_hidden = {16};
  PointMassEnv env_c(4, 3);
  Trainer other(wide, env_c, nullptr, 7);
  try {
    other.warmStart(trained.policy(), trained.obsNormalizer());
    FAIL() << "a policy of other layers was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "the initial policy has layers 2,32,32,1 tanh, this run 2,16,1 tanh");
  }
}

// Env e's episodes last e + 1 steps with reward 1 a step: a return is its episode's length.
class FixedLengthEnv : public VecEnv {
public:
  explicit FixedLengthEnv(int n) : steps_(size_t(n), 0) {}
  int numEnvs() const override { return int(steps_.size()); }
  int obsDim() const override { return 1; }
  int actDim() const override { return 1; }
  Eigen::VectorXd actionLow() const override { return Eigen::VectorXd::Constant(1, -1.0); }
  Eigen::VectorXd actionHigh() const override { return Eigen::VectorXd::Constant(1, 1.0); }
  void reset(Eigen::MatrixXd& obs) override {
    std::fill(steps_.begin(), steps_.end(), 0);
    obs = Eigen::MatrixXd::Zero(1, numEnvs());
  }
  void stepRange(int first, const Eigen::MatrixXd& actions, StepResult& out) override {
    const int n = int(actions.cols());
    out.obs = out.final_obs = Eigen::MatrixXd::Zero(1, n);
    out.reward = Eigen::VectorXd::Ones(n);
    out.terminated.assign(size_t(n), 0);
    out.truncated.assign(size_t(n), 0);
    for (int j = 0; j < n; ++j) {
      const int e = first + j;
      if (++steps_[size_t(e)] == e + 1) {
        out.terminated[size_t(j)] = 1;
        steps_[size_t(e)] = 0;
      }
    }
  }

private:
  std::vector<int> steps_;
};

// disc_obs_normalizer expert: the discriminator's inputs keep the demonstrations' statistics while
// the policy's normalizer follows the rollouts.
TEST(Trainer, ExpertDiscriminatorNormalizerStaysWithTheDemonstrations) {
  const Demonstrations demos = expertDemos(4, 5);
  TrainerConfig c = smallConfig("gail", 4 * 128 * 3);
  c.disc_obs_normalizer = DiscObsNormalizer::Expert;
  PointMassEnv env(4, 3);
  Trainer t(c, env, &demos, 7);
  const RunningNormalizer expected = statisticsOf(demos, c.obs_clip);
  t.train(nullptr);
  EXPECT_EQ(t.discObsNormalizer().count(), expected.count());
  EXPECT_EQ(std::memcmp(t.discObsNormalizer().mean().data(), expected.mean().data(), 2 * sizeof(double)), 0);
  EXPECT_GT(t.obsNormalizer().count(), expected.count() + 3 * 4 * 128 - 1);  // the policy's moved on
  c.disc_obs_normalizer = DiscObsNormalizer::Shared;
  PointMassEnv env_b(4, 3);
  Trainer shared(c, env_b, &demos, 7);
  EXPECT_EQ(&shared.discObsNormalizer(), &shared.obsNormalizer());
  EXPECT_THROW(parseDiscObsNormalizer("policy"), std::invalid_argument);
}

TEST(Trainer, RewardNormalizationNames) {
  EXPECT_EQ(parseRewardNormalization("none"), RewardNormalization::None);
  EXPECT_EQ(parseRewardNormalization("return_std"), RewardNormalization::ReturnStd);
  EXPECT_EQ(parseRewardNormalization("batch_return_std"), RewardNormalization::BatchReturnStd);
  try {
    parseRewardNormalization("batch_std");
    FAIL() << "batch_std was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'batch_std' (expected none, return_std or batch_return_std)"),
              std::string::npos)
        << e.what();
  }
}

// A simulator node cannot save its state: a resumed run starts fresh episodes, and the running
// discounted return of return_std restarts with them instead of carrying the old episodes' sums.
class StatelessPointMass : public PointMassEnv {
public:
  using PointMassEnv::PointMassEnv;
  std::string saveState() const override { return {}; }
};

TEST(Trainer, ResumeWithoutEnvStateRestartsTheRunningReturn) {
  const TrainerConfig c = smallConfig("ppo", 4 * 128 * 4);
  ASSERT_EQ(c.reward_normalization, RewardNormalization::ReturnStd);
  StatelessPointMass env_a(4, 3);
  Trainer a(c, env_a, nullptr, 9);
  a.iterate();
  Checkpoint ck;
  a.save(ck);
  ASSERT_GT(ck.get("running_return", 4).cwiseAbs().maxCoeff(), 0.0);
  StatelessPointMass env_b(4, 3);
  Trainer b(c, env_b, nullptr, 9);
  b.load(ck);
  Checkpoint again;
  b.save(again);
  EXPECT_EQ(again.get("running_return", 4), Eigen::VectorXd::Zero(4));
  EXPECT_EQ(again.get("episode_return", 4), Eigen::VectorXd::Zero(4));
  EXPECT_EQ(again.get("return_norm.mean", 1), ck.get("return_norm.mean", 1));  // the statistics do carry over
}

// A point mass whose env 1 reports its physics diverged at every step, and whose rewards turn
// NaN from env step `nan_after` on.
class FaultyPointMass : public gail_vr::testing::BadRewardPointMass {
public:
  FaultyPointMass(int n, uint64_t seed, int64_t nan_after) : BadRewardPointMass(n, seed, nan_after, std::nan("")) {}
  void stepRange(int first, const Eigen::MatrixXd& actions, StepResult& out) override {
    BadRewardPointMass::stepRange(first, actions, out);
    out.diverged.clear();
    for (int j = 0; j < int(actions.cols()); ++j)
      if (first + j == 1) out.diverged.push_back(j);
  }
};

// Diverged env steps are counted per iteration; weights made non-finite stop the training
// before they are used or saved, naming the iteration.
TEST(Trainer, DivergedEnvsAreCountedAndNonFiniteWeightsStopTheTraining) {
  const TrainerConfig c = smallConfig("ppo", 4 * 128 * 4);
  FaultyPointMass env(4, 3, 4 * 128);  // NaN rewards from the second iteration on
  Trainer t(c, env, nullptr, 9);
  const IterationStats first = t.iterate();
  EXPECT_EQ(first.diverged_envs, c.num_steps);  // env 1 at every one of its steps
  Checkpoint before;
  t.save(before);
  try {
    t.iterate();
    ADD_FAILURE() << "NaN rewards trained on";
  } catch (const TrainingDiverged& e) {
    EXPECT_NE(std::string(e.what()).find("iteration 2 made the policy's weights non-finite"), std::string::npos)
        << e.what();
  }
  EXPECT_TRUE(before.get("policy", t.policy().net().numParams()).allFinite());
}

// The first `episodes` episodes started are evaluated, in start order, whatever order they end
// in. With 4 envs of lengths 1..4 and 6 episodes: episodes 0-3 start at the reset, env 0 starts
// episodes 4 and 5 (its first two ends come first). Keeping the first 6 to finish instead gave
// [1, 1, 2, 3, 2, 4]: the long episodes lost to the short ones' repeats.
TEST(Evaluation, ReturnsTheFirstEpisodesStartedWhateverOrderTheyEndIn) {
  FixedLengthEnv env(4);
  Rng rng(1);
  EXPECT_EQ(evaluateRandom(env, 6, rng), (std::vector<double>{1, 2, 3, 4, 1, 1}));
  EXPECT_EQ(evaluateRandom(env, 3, rng), (std::vector<double>{1, 2, 3}));
  EXPECT_EQ(evaluateRandom(env, 9, rng), (std::vector<double>{1, 2, 3, 4, 1, 1, 2, 1, 3}));
}

// bc learns on demonstrations normalized once; the rollouts it runs for monitoring must not move
// the observation statistics it is saved with (they did, and the saved policy saw other inputs).
TEST(Trainer, BcKeepsTheDemonstrationsNormalizer) {
  const Demonstrations demos = expertDemos(4, 5);
  TrainerConfig c = smallConfig("bc", 4 * 128);
  c.bc.epochs = 3;
  PointMassEnv env(4, 3);
  Trainer t(c, env, &demos, 7);
  const RunningNormalizer expected = statisticsOf(demos, c.obs_clip);
  t.train(nullptr);
  EXPECT_EQ(t.iteration(), 3);
  EXPECT_EQ(t.obsNormalizer().count(), expected.count());
  EXPECT_EQ(std::memcmp(t.obsNormalizer().mean().data(), expected.mean().data(), 2 * sizeof(double)), 0);
  EXPECT_EQ(std::memcmp(t.obsNormalizer().m2().data(), expected.m2().data(), 2 * sizeof(double)), 0);
}

// bc resumes exactly: its optimizer state, epoch count and the training split's order are in the
// checkpoint (they were not, and a resumed run took other steps).
TEST(Trainer, BcResumesBitwise) {
  const Demonstrations demos = expertDemos(4, 5);
  TrainerConfig c = smallConfig("bc", 4 * 128);
  c.bc.epochs = 4;
  PointMassEnv env_a(4, 3);
  Trainer straight(c, env_a, &demos, 7);
  straight.iterate();
  straight.iterate();
  Checkpoint ck;
  straight.save(ck);
  const IterationStats s_straight = straight.iterate();
  PointMassEnv env_b(4, 99);
  Trainer resumed(c, env_b, &demos, 8);
  resumed.load(ck);
  const IterationStats s_resumed = resumed.iterate();
  EXPECT_EQ(s_resumed.bc.epoch, 3);
  EXPECT_EQ(std::memcmp(&s_straight.bc.train_nll, &s_resumed.bc.train_nll, sizeof(double)), 0);
  EXPECT_EQ(std::memcmp(straight.policy().net().params().data(), resumed.policy().net().params().data(),
                        sizeof(double) * size_t(straight.policy().net().numParams())),
            0);
}

TEST(Trainer, BadConfigAndDemonstrationsAreRefusedWithTheirName) {
  PointMassEnv env(2, 1);
  TrainerConfig c = smallConfig("gail_vr", 1000);
  EXPECT_THROW(Trainer(c, env, nullptr, 1), std::invalid_argument);
  c.gamma = 1.5;
  try {
    Demonstrations demos = expertDemos(1, 1);
    Trainer t(c, env, &demos, 1);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("gamma"), std::string::npos);
  }
  Demonstrations wrong;
  wrong.add(Eigen::MatrixXd::Zero(3, 4), Eigen::MatrixXd::Zero(1, 4), 0.0);
  EXPECT_THROW(Trainer(smallConfig("gail", 1000), env, &wrong, 1), std::invalid_argument);
  EXPECT_THROW(findAlgorithm("gan"), std::invalid_argument);
  // A gradient penalty asked of gail is refused by name, not silently dropped.
  TrainerConfig penalized = smallConfig("gail", 1000);
  penalized.discriminator.gp_coef = 10;
  try {
    Trainer t(penalized, env, &wrong, 1);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("discriminator.gp_coef must be 0 for gail"), std::string::npos) << e.what();
  }
  // gail_vr without its regularizer would be gail under another name; ppo and bc have no
  // discriminator for it to act on.
  // validate()'s message for algo's small config changed by `edit` ("" when it is accepted).
  auto refusalOf = [&](const std::string& algo, const std::function<void(TrainerConfig&)>& edit) {
    TrainerConfig cfg = smallConfig(algo, 1000);
    edit(cfg);
    try {
      cfg.validate();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  auto refusal = [&](const std::string& algo, double lambda) {
    return refusalOf(algo, [lambda](TrainerConfig& c) { c.vr_lambda = lambda; });
  };
  EXPECT_NE(refusal("gail_vr", 0).find("vr_lambda must be > 0 for gail_vr"), std::string::npos);
  EXPECT_NE(refusal("ppo", 0.1).find("vr_lambda must be 0 for ppo"), std::string::npos);
  EXPECT_NE(refusal("bc", 0.1).find("vr_lambda must be 0 for bc"), std::string::npos);
  EXPECT_NE(refusal("mgail", 0.1).find("vr_lambda must be 0 for mgail"), std::string::npos);
  // A reward form maps a BCE discriminator's logit: wgail's critic and airl's and mgail's own
  // rewards have none to map.
  auto form_refusal = [&](const std::string& algo, RewardForm form) {
    return refusalOf(algo, [form](TrainerConfig& c) { c.discriminator.reward_form = form; });
  };
  for (const char* algo : {"gail", "gail_vr", "gail_gp"}) {
    EXPECT_EQ(form_refusal(algo, RewardForm::AirlLogit), "") << algo;
    EXPECT_EQ(form_refusal(algo, RewardForm::PositiveLog), "") << algo;
  }
  for (const char* algo : {"wgail", "airl", "mgail", "ppo"})
    EXPECT_NE(form_refusal(algo, RewardForm::AirlLogit).find(std::string("reward_form must be gail for ") + algo),
              std::string::npos)
        << algo;
  // airl learns from transitions: a set without successors is refused, not trained on nothing.
  Demonstrations no_successors = expertDemos(1, 1);
  no_successors.has_next.assign(size_t(no_successors.size()), 0);
  try {
    Trainer t(smallConfig("airl", 1000), env, &no_successors, 1);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("airl needs demonstrations with next observations"), std::string::npos)
        << e.what();
  }
  TrainerConfig state_only = smallConfig("gail", 1000);
  state_only.airl_state_only = true;
  EXPECT_THROW(state_only.validate(), std::invalid_argument);
  // dagger without an expert has nothing to label the states with.
  try {
    Demonstrations demos = expertDemos(1, 1);
    Trainer t(smallConfig("dagger", 1000), env, &demos, 1);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("dagger needs an expert policy"), std::string::npos) << e.what();
  }
  TrainerConfig warm = smallConfig("dagger", 1000);
  warm.bc.epochs = 3;
  EXPECT_THROW(warm.validate(), std::invalid_argument);
  TrainerConfig decay = smallConfig("dagger", 1000);
  decay.dagger.beta_decay = 1.5;
  EXPECT_THROW(decay.validate(), std::invalid_argument);
}

// The rollout of one airl iteration (seed 3, 4 point-mass envs) with the config's airl settings
// changed by set: runs that differ in a reward setting alone, for comparing their rewards.
RolloutBuffer firstAirlRollout(const std::function<void(TrainerConfig&)>& set) {
  const Demonstrations demos = expertDemos(5, 5);
  PointMassEnv env(4, 3);
  TrainerConfig c = smallConfig("airl", 4 * 128);
  set(c);
  Trainer t(c, env, &demos, 3);
  t.iterate();
  return t.buffer();
}

// airl's reward_floor: the rollout's lowest reward is 0, the others keep their differences.
TEST(Trainer, AirlRewardFloorShiftsTheRolloutsRewards) {
  auto rewards = [](bool floor) {
    return firstAirlRollout([floor](TrainerConfig& c) { c.airl_reward_floor = floor; }).rewards;
  };
  const Eigen::VectorXd plain = rewards(false), floored = rewards(true);
  EXPECT_EQ(floored.minCoeff(), 0.0);
  EXPECT_LT((floored - (plain.array() - plain.minCoeff()).matrix()).cwiseAbs().maxCoeff(), 1e-12);
}

// airl's entropy_bonus: false trains the policy on f alone, D's logit f - log pi plus log pi,
// with the same discriminator (seeded alike, the same rollout): the two rewards differ by exactly
// the rollout's log pi.
TEST(Trainer, AirlWithoutEntropyBonusRewardsFAlone) {
  auto run = [](bool bonus) { return firstAirlRollout([bonus](TrainerConfig& c) { c.airl_entropy_bonus = bonus; }); };
  const RolloutBuffer logit = run(true), f = run(false);
  ASSERT_EQ(logit.raw_obs, f.raw_obs);
  EXPECT_GT(logit.log_probs.cwiseAbs().minCoeff(), 1e-3);
  EXPECT_LT((f.rewards - logit.rewards - logit.log_probs).cwiseAbs().maxCoeff(), 1e-12);
}

// AIRL's state-only reward g, saved with its checkpoint, is served by LearnedReward (ppo's
// reward_checkpoint) as the AIRL session's g, bit for bit. (Whether that g is the task's reward is
// a measurement, not a property of the code: on this point mass it is not; docs/RESULTS.md.)
TEST(Trainer, AirlLearnedRewardIsServedToPpo) {
  const Demonstrations demos = expertDemos(20, 5);
  PointMassEnv env(8, 2);
  TrainerConfig c = smallConfig("airl", 4 * 128 * 3);
  c.airl_state_only = true;
  Trainer airl(c, env, &demos, 2);
  airl.train(nullptr);
  Checkpoint ck;
  airl.save(ck);
  const std::string path = ::testing::TempDir() + "/gail_vr_airl_reward_" + std::to_string(::getpid()) + ".ck";
  ck.write(path);

  LearnedReward served(Checkpoint::read(path), 2, 1);
  EXPECT_TRUE(served.stateOnly());
  RolloutBuffer probe = airl.buffer();
  Rng rng(1);
  IterationStats unused;
  served.label(probe, rng, unused);
  auto& disc = dynamic_cast<AirlReward&>(airl.rewardModel()).discriminator();
  const Eigen::VectorXd g = disc.learnedReward(airl.discObsNormalizer().normalize(probe.raw_obs));
  EXPECT_EQ(probe.rewards, g);
  // A ppo trainer serves it; not an airl checkpoint, or another task's: refused.
  PointMassEnv env2(4, 3);
  TrainerConfig p = smallConfig("ppo", 4 * 128);
  p.reward_checkpoint = path;
  p.reward_normalization = RewardNormalization::None;
  Trainer ppo(p, env2, nullptr, 3);
  ppo.iterate();
  RolloutBuffer trained_on = ppo.buffer();
  served.label(trained_on, rng, unused);
  EXPECT_EQ(ppo.buffer().rewards, trained_on.rewards);
  EXPECT_NE(ppo.buffer().rewards, ppo.buffer().true_rewards);
  Checkpoint ppo_ck;
  ppo.save(ppo_ck);
  EXPECT_THROW(LearnedReward(ppo_ck, 2, 1), CheckpointError);
  EXPECT_THROW(LearnedReward(Checkpoint::read(path), 3, 1), CheckpointError);
  TrainerConfig gail = smallConfig("gail", 1000);
  gail.reward_checkpoint = path;
  EXPECT_THROW(gail.validate(), std::invalid_argument);
  std::remove(path.c_str());
}

// DAgger's beta schedule and dataset, counted: iteration i takes the expert's action with
// probability beta_decay^(i-1), the expert labels every visited state, and every keep_every-th
// step of each env joins the dataset (T = 128, keep_every 16: 8 per env whatever the offset).
TEST(Trainer, DaggerScheduleAndDatasetGrowth) {
  const Demonstrations demos = expertDemos(3, 5);
  PdExpert expert;
  for (double decay : {0.5, 0.0, 1.0}) {
    TrainerConfig c = smallConfig("dagger", 4 * 128 * 4);
    c.dagger.beta_decay = decay;
    c.dagger.keep_every = 16;
    c.dagger.updates = 10;
    PointMassEnv env(4, 3);
    Trainer t(c, env, &demos, 1, &expert);
    for (int i = 1; i <= 4; ++i) {
      const IterationStats s = t.iterate();
      EXPECT_EQ(s.expert_share, std::pow(decay, i - 1)) << "decay " << decay << " iteration " << i;
      EXPECT_EQ(s.dataset_pairs, demos.size() + i * 4 * 8);
      EXPECT_TRUE(std::isfinite(s.bc.train_nll) && std::isfinite(s.bc.validation_nll));
      const RolloutBuffer& b = t.buffer();
      // The labels are the expert's actions at the rollout's states, within the bounds.
      const Eigen::MatrixXd labels = PointMassEnv::expertAction(b.raw_obs).cwiseMax(-1.0).cwiseMin(1.0);
      EXPECT_EQ(b.expert_actions, labels);
      // Where the expert and the learner's own (clipped) sample differ, a share beta of the steps
      // executed the expert's action, the rest the learner's.
      const Eigen::MatrixXd own = b.actions.cwiseMax(-1.0).cwiseMin(1.0);
      int differ = 0, took_expert = 0, took_own = 0;
      for (Eigen::Index j = 0; j < b.size(); ++j) {
        if (b.expert_actions.col(j) == own.col(j)) continue;
        ++differ;
        took_expert += b.env_actions.col(j) == b.expert_actions.col(j);
        took_own += b.env_actions.col(j) == own.col(j);
      }
      EXPECT_EQ(took_expert + took_own, differ);
      ASSERT_GT(differ, 100);
      const bool pure = s.expert_share == 0.0 || s.expert_share == 1.0;
      EXPECT_NEAR(double(took_expert) / differ, s.expert_share, pure ? 0.0 : 0.08);
    }
  }
  EXPECT_EQ(expert.calls, 3 * 4 * 128);  // one call per step, for all envs at once
}

// vr_lambda on every adversarial algorithm: the regularizer changes what gail_gp's and wgail's
// discriminators learn (and gail's: gail with it is gail_vr, bit for bit), and vr_term reports
// the same term in both cases.
TEST(Trainer, TheRegularizerActsOnEveryAdversarialAlgorithm) {
  const Demonstrations demos = expertDemos(5, 5);
  auto run = [&](const std::string& algo, double lambda) {
    PointMassEnv env(4, 3);
    TrainerConfig c = smallConfig(algo, 4 * 128 * 2);
    if (algo == "gail_gp" || algo == "wgail") c.discriminator.gp_coef = 10;
    c.vr_lambda = lambda;
    Trainer t(c, env, &demos, 3);
    IterationStats s;
    while (!t.done()) s = t.iterate();
    return std::make_pair(Eigen::VectorXd(t.discriminator()->net().params()), s.vr_term);
  };
  for (const std::string algo : {"gail_gp", "wgail"}) {
    const auto plain = run(algo, 0), regularized = run(algo, 0.1);
    EXPECT_NE(plain.first, regularized.first) << algo;
    EXPECT_TRUE(std::isfinite(plain.second) && std::isfinite(regularized.second)) << algo;
  }
  const auto gail = run("gail", kGailVrLambda), gail_vr = run("gail_vr", kGailVrLambda);
  EXPECT_EQ(gail.first, gail_vr.first);
  EXPECT_EQ(gail.second, gail_vr.second);
}

}  // namespace

// A one-pair bag is warned of: it trains against a one-step "expert".
TEST(Trainer, TooFewDemonstrationsAreWarnedOf) {
  EXPECT_EQ(demonstrationSizeWarning(defaultConfig("gail_vr"), 1),
            "the demonstrations hold only 1 pairs: fewer than 2 per discriminator minibatch (disc_minibatches 4); the "
            "expert the policy imitates is that small");
  EXPECT_EQ(demonstrationSizeWarning(defaultConfig("gail_vr"), 8), "");
  EXPECT_NE(demonstrationSizeWarning(defaultConfig("bc"), 63).find("bc.batch_size 64"), std::string::npos);
  EXPECT_NE(demonstrationSizeWarning(defaultConfig("dagger"), 10).find("bc.batch_size 64"), std::string::npos);
  EXPECT_EQ(demonstrationSizeWarning(defaultConfig("bc"), 444), "");
  EXPECT_EQ(demonstrationSizeWarning(defaultConfig("gail"), 444), "");
}

// ppo/minibatches is checked against the rollout (num_envs x num_steps) when the run is built,
// naming it, not after the first rollout.
TEST(Trainer, PpoMinibatchesAreCheckedAgainstTheRolloutAtStart) {
  PointMassEnv env(2, 1);
  TrainerConfig c = smallConfig("ppo", 1000);
  c.num_steps = 8;
  c.ppo.minibatches = 9;  // 16 samples: fewer than 2 per minibatch
  try {
    Trainer t(c, env, nullptr, 1);
    FAIL() << "built";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()),
              "ppo/minibatches 9 leaves fewer than 2 samples per minibatch of the 16-sample rollout (num_envs 2 x "
              "num_steps 8)");
  }
  c.ppo.minibatches = 8;
  Trainer ok(c, env, nullptr, 1);
  EXPECT_EQ(ok.iterate().env_steps, 16);
}
