// rostest client of trainer_node's resume and configuration handling (test/trainer/trainer_config.test):
//  - resume equivalence, in_process on hopper: a run interrupted after K iterations (~save_checkpoint,
//    then SIGINT: the trainer saves and exits) and resumed with resume:=true and the same
//    total_env_steps ends bitwise where an uninterrupted run ends (every progress.csv row, every
//    checkpoint entry). The same total matters: it sets the learning-rate annealing schedule.
//    With anneal_learning_rate false a run that finished at K iterations can also be continued to
//    2K with a larger total_env_steps, again bitwise;
//  - a bad parameter makes the trainer exit (code 2) within seconds with a message naming it;
//    a missing simulator or demonstration service, exit 1 within the connect timeout.
//
// Compile definitions: GAIL_VR_TRAINER_NODE (the binary).
#include "gail_vr/demo/demo_msgs.h"

#include <gtest/gtest.h>
#include <ros/ros.h>
#include <std_srvs/Trigger.h>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <limits>
#include <map>

#include <gail_vr/GetDemonstrations.h>
#include <gail_vr/TrainingStats.h>

#include "gail_vr/core/rng.h"
#include "gail_vr/ros/msgs.h"
#include "gail_vr/ros/simulator_ros.h"
#include "gail_vr/ros/trainer_ros.h"

#include "trainer_test_util.h"

#ifndef GAIL_VR_TRAINER_NODE
#error "GAIL_VR_TRAINER_NODE must name the trainer_node binary"
#endif

using namespace gail_vr;
using test::ChildProcess;
using test::TempDir;
using test::waitUntil;

namespace {

const int64_t kPerIteration = 2 * 64;  // resume_template: num_envs x num_steps

// Copies /resume_template to /<name> with the given overrides (the node's private parameters).
void templateParams(const std::string& name, const std::map<std::string, XmlRpc::XmlRpcValue>& overrides) {
  XmlRpc::XmlRpcValue params;
  ASSERT_NO_THROW(params = test::copyParams("/resume_template", "/" + name, overrides));
  ASSERT_EQ(int(params["num_envs"]) * int(params["num_steps"]), kPerIteration);
}

// Runs a trainer to its end; returns its exit code (-1 if it did not end within the timeout).
int runToEnd(const std::string& name, const TempDir& dir, const std::string& log_name, std::string* log = nullptr) {
  ChildProcess p({GAIL_VR_TRAINER_NODE, "__name:=" + name}, dir / log_name);
  const bool ended = p.wait(120);
  if (log) *log = p.log();
  return ended ? p.status() : -1;
}

void expectSameRuns(const std::string& a_dir, const std::string& b_dir, int64_t iterations) {
  const test::Csv a = test::readCsv(a_dir + "/progress.csv"), b = test::readCsv(b_dir + "/progress.csv");
  ASSERT_EQ(int64_t(a.rows.size()), iterations);
  ASSERT_EQ(int64_t(b.rows.size()), iterations) << "the resumed run's CSV has a row per iteration, no repeats";
  for (size_t k = 0; k < b.rows.size(); ++k) {
    EXPECT_EQ(b.value(k, "iteration"), double(k + 1));
    EXPECT_EQ(b.value(k, "env_steps"), double(int64_t(k + 1) * kPerIteration));
    EXPECT_EQ(test::compareRows(a, k, b, k), "") << "iteration " << k + 1;
  }
  EXPECT_EQ(test::compareRows(a, a.rows.size() - 1, b, b.rows.size() - 1), "") << "the last rows";
  const auto ca = test::checkpointEntries(a_dir + "/checkpoint.ck");
  const auto cb = test::checkpointEntries(b_dir + "/checkpoint.ck");
  ASSERT_TRUE(ca.count("policy") && cb.count("policy"));
  EXPECT_TRUE(ca.at("policy") == cb.at("policy")) << "the final policies differ";
  // Everything else too: critic, discriminator, optimizers, normalizers, RNG, simulator state.
  EXPECT_EQ(test::compareCheckpoints(ca, cb), "");
  EXPECT_EQ(Checkpoint::read(b_dir + "/checkpoint.ck").getInt("iteration"), iterations);
}

}  // namespace

TEST(TrainerResume, InterruptedAndResumedRunEqualsTheStraightRun) {
  // Interrupted a few iterations in: 400 short iterations (~3 s) leave ample room for the
  // SIGSTOP to land before the end on a fast, idle machine.
  const int64_t iterations = 400;
  const double total = double(iterations * kPerIteration);
  TempDir a("gail_vr_test_resume_a"), b("gail_vr_test_resume_b");

  ASSERT_NO_FATAL_FAILURE(templateParams("trainer_resume_a", {{"output_dir", a.path()}, {"total_env_steps", total}}));
  std::string log;
  ASSERT_EQ(runToEnd("trainer_resume_a", a, "trainer.log", &log), 0) << log;

  // B: interrupted. After a ~save_checkpoint request the stats callback freezes the trainer
  // (SIGSTOP) two iterations later, wherever the test's own thread is, so the interruption lands
  // well before the end however fast the iterations are; SIGINT then SIGCONT stop it for real.
  ASSERT_NO_FATAL_FAILURE(templateParams("trainer_resume_b", {{"output_dir", b.path()}, {"total_env_steps", total}}));
  ros::NodeHandle nh;
  std::atomic<int64_t> last_iteration{0}, stop_at{0};
  std::atomic<pid_t> pid{0};
  std::atomic<bool> frozen{false};
  ros::Subscriber sub = nh.subscribe<gail_vr::TrainingStats>(
      "/trainer_resume_b/stats", 100, [&](const gail_vr::TrainingStats::ConstPtr& m) {
        last_iteration = m->iteration;
        if (stop_at > 0 && m->iteration >= stop_at && !frozen && pid > 0) {
          ::kill(pid, SIGSTOP);
          frozen = true;
        }
      });
  int64_t saved_at = 0, stopped_at = 0;
  {
    ChildProcess p({GAIL_VR_TRAINER_NODE, "__name:=trainer_resume_b"}, b / "trainer_1.log");
    pid = p.pid();
    ASSERT_TRUE(waitUntil([&] { return last_iteration >= 3 || !p.running(); }, 90)) << p.log();
    ASSERT_FALSE(!p.running()) << "ended before the interruption:\n" << p.log();
    std_srvs::Trigger trigger;
    ASSERT_TRUE(ros::service::call("/trainer_resume_b/save_checkpoint", trigger)) << p.log();
    saved_at = Checkpoint::read(b / "checkpoint.ck").getInt("iteration");
    stop_at = saved_at + 2;
    EXPECT_TRUE(trigger.response.success) << trigger.response.message;
    EXPECT_EQ(trigger.response.message, "wrote " + b / "checkpoint.ck" + " at iteration " + std::to_string(saved_at));
    EXPECT_GE(saved_at, 3);
    const bool was_frozen = waitUntil([&] { return bool(frozen) || !p.running(); }, 60);
    p.signal(SIGINT);
    p.signal(SIGCONT);
    ASSERT_TRUE(was_frozen && frozen) << "not frozen:\n" << p.log();
    ASSERT_TRUE(p.wait(30)) << "no exit after SIGINT:\n" << p.log();
    EXPECT_EQ(p.status(), 0) << p.log();
    stopped_at = Checkpoint::read(b / "checkpoint.ck").getInt("iteration");
    EXPECT_NE(p.log().find("shutdown at iteration " + std::to_string(stopped_at) + ": wrote " + b / "checkpoint.ck"),
              std::string::npos)
        << p.log();
  }
  sub.shutdown();
  ASSERT_GE(stopped_at, saved_at);
  ASSERT_LT(stopped_at, iterations) << "the interruption came after the end: nothing was resumed";
  EXPECT_EQ(int64_t(test::readCsv(b / "progress.csv").rows.size()), stopped_at);
  EXPECT_FALSE(test::fileExists(b / "result.txt"));
  RecordProperty("interrupted_at", int(stopped_at));

  // B resumed, same total.
  ASSERT_NO_FATAL_FAILURE(
      templateParams("trainer_resume_b", {{"output_dir", b.path()}, {"total_env_steps", total}, {"resume", true}}));
  ASSERT_EQ(runToEnd("trainer_resume_b", b, "trainer_2.log", &log), 0) << log;
  EXPECT_NE(log.find("resumed from " + b / "checkpoint.ck" + " at iteration " + std::to_string(stopped_at)),
            std::string::npos)
      << log;
  ASSERT_NO_FATAL_FAILURE(expectSameRuns(a.path(), b.path(), iterations));
  if (HasFailure()) a.keep(), b.keep();
}

TEST(TrainerResume, FinishedRunContinuedWithALargerTotalEqualsTheStraightRun) {
  // Without annealing the schedule does not depend on total_env_steps.
  const int64_t k = 4;
  TempDir a("gail_vr_test_continue_a"), b("gail_vr_test_continue_b");
  std::string log;
  ASSERT_NO_FATAL_FAILURE(templateParams(
      "trainer_continue_a",
      {{"output_dir", a.path()}, {"total_env_steps", double(2 * k * kPerIteration)}, {"anneal_learning_rate", false}}));
  ASSERT_EQ(runToEnd("trainer_continue_a", a, "trainer.log", &log), 0) << log;

  ASSERT_NO_FATAL_FAILURE(templateParams(
      "trainer_continue_b",
      {{"output_dir", b.path()}, {"total_env_steps", double(k * kPerIteration)}, {"anneal_learning_rate", false}}));
  ASSERT_EQ(runToEnd("trainer_continue_b", b, "trainer_1.log", &log), 0) << log;
  EXPECT_EQ(Checkpoint::read(b / "checkpoint.ck").getInt("iteration"), k);
  EXPECT_NE(test::readText(b / "result.txt").find(std::to_string(k) + " iterations"), std::string::npos);

  // Rows past the checkpoint (a trainer killed between its CSV row and its checkpoint) are
  // dropped on resume: the resumed run writes those iterations again.
  {
    const std::string text = test::readText(b / "progress.csv");
    const std::string last = text.substr(text.rfind('\n', text.size() - 2) + 1);
    std::ofstream(b / "progress.csv", std::ios::app) << last << last;
    ASSERT_EQ(int64_t(test::readCsv(b / "progress.csv").rows.size()), k + 2);
  }
  ASSERT_NO_FATAL_FAILURE(templateParams("trainer_continue_b", {{"output_dir", b.path()},
                                                                {"total_env_steps", double(2 * k * kPerIteration)},
                                                                {"anneal_learning_rate", false},
                                                                {"resume", true}}));
  ASSERT_EQ(runToEnd("trainer_continue_b", b, "trainer_2.log", &log), 0) << log;
  ASSERT_NO_FATAL_FAILURE(expectSameRuns(a.path(), b.path(), 2 * k));
  const test::Csv csv = test::readCsv(b / "progress.csv");
  EXPECT_EQ(csv.value(0, "learning_rate"), csv.value(csv.rows.size() - 1, "learning_rate"));

  // Another task's session refuses the checkpoint by name and leaves it as it was (ppo: no
  // demonstrations of walker2d's shape are needed to get that far; no discriminator, so no
  // vr_lambda from gail_vr's file either).
  const std::string before = test::readText(b / "checkpoint.ck");
  ASSERT_NO_FATAL_FAILURE(templateParams("trainer_continue_b", {{"output_dir", b.path()},
                                                                {"task", std::string("walker2d")},
                                                                {"algorithm", std::string("ppo")},
                                                                {"vr_lambda", 0.0},
                                                                {"resume", true}}));
  EXPECT_EQ(runToEnd("trainer_continue_b", b, "trainer_3.log", &log), 2) << log;
  EXPECT_NE(log.find("~resume: " + b / "checkpoint.ck" +
                     " was written by a session on task 'hopper', this one runs 'walker2d'"),
            std::string::npos)
      << log;
  EXPECT_EQ(test::readText(b / "checkpoint.ck"), before);

  // Other learning parameters: refused, naming each change, unless ~resume_force.
  std::map<std::string, XmlRpc::XmlRpcValue> changed{{"output_dir", b.path()},
                                                     {"total_env_steps", double(3 * k * kPerIteration)},
                                                     {"anneal_learning_rate", false},
                                                     {"vr_lambda", 0.43},
                                                     {"resume", true}};
  ASSERT_NO_FATAL_FAILURE(templateParams("trainer_continue_b", changed));
  EXPECT_EQ(runToEnd("trainer_continue_b", b, "trainer_4.log", &log), 2) << log;
  EXPECT_NE(log.find("was written with other learning parameters (vr_lambda: 0.1 -> 0.43); set ~resume_force true"),
            std::string::npos)
      << log;
  EXPECT_EQ(test::readText(b / "checkpoint.ck"), before);
  changed["resume_force"] = true;
  ASSERT_NO_FATAL_FAILURE(templateParams("trainer_continue_b", changed));
  EXPECT_EQ(runToEnd("trainer_continue_b", b, "trainer_5.log", &log), 0) << log;
  EXPECT_NE(log.find("resuming despite other learning parameters (vr_lambda: 0.1 -> 0.43)"), std::string::npos) << log;
  EXPECT_EQ(Checkpoint::read(b / "checkpoint.ck").getInt("iteration"), 3 * k);

  // ~resume_keeps_budget (train.launch's resume without total_env_steps): the run keeps the
  // checkpoint's budget, says so, and, already there, trains nothing more.
  changed["total_env_steps"] = double(5 * k * kPerIteration);
  changed["resume_keeps_budget"] = true;
  ASSERT_NO_FATAL_FAILURE(templateParams("trainer_continue_b", changed));
  EXPECT_EQ(runToEnd("trainer_continue_b", b, "trainer_6.log", &log), 0) << log;
  EXPECT_NE(log.find("resume: the run keeps its budget of " + std::to_string(3 * k * kPerIteration) +
                     " env steps, the checkpoint's (not ~total_env_steps " + std::to_string(5 * k * kPerIteration)),
            std::string::npos)
      << log;
  EXPECT_EQ(Checkpoint::read(b / "checkpoint.ck").getInt("iteration"), 3 * k);
  EXPECT_EQ(int64_t(test::readCsv(b / "progress.csv").rows.size()), 3 * k);
  if (HasFailure()) a.keep(), b.keep();
}

// A second trainer on a session's output_dir is refused at start, naming the first one's pid;
// the first runs on and ends normally.
TEST(TrainerConfig, SecondTrainerOnOneOutputDirIsRefused) {
  TempDir dir("gail_vr_test_two_trainers");
  std::atomic<int64_t> last_iteration{0};
  ros::NodeHandle nh;
  ros::Subscriber sub = nh.subscribe<gail_vr::TrainingStats>(
      "/trainer_first/stats", 100, [&](const gail_vr::TrainingStats::ConstPtr& m) { last_iteration = m->iteration; });
  ASSERT_NO_FATAL_FAILURE(templateParams("trainer_first", {{"output_dir", dir.path()}, {"total_env_steps", 1.0e8}}));
  ChildProcess first({GAIL_VR_TRAINER_NODE, "__name:=trainer_first"}, dir / "first.log");
  ASSERT_TRUE(waitUntil([&] { return last_iteration >= 2 || !first.running(); }, 90)) << first.log();
  ASSERT_TRUE(first.running()) << first.log();
  ASSERT_NO_FATAL_FAILURE(templateParams("trainer_second", {{"output_dir", dir.path()}}));
  std::string log;
  EXPECT_EQ(runToEnd("trainer_second", dir, "second.log", &log), 2) << log;
  EXPECT_NE(
      log.find("~output_dir: " + dir.path() + " is in use by another trainer (pid " + std::to_string(first.pid())),
      std::string::npos)
      << log;
  const int64_t before = last_iteration;
  ASSERT_TRUE(waitUntil([&] { return last_iteration >= before + 2 || !first.running(); }, 60)) << first.log();
  first.signal(SIGINT);
  ASSERT_TRUE(first.wait(30)) << first.log();
  EXPECT_EQ(first.status(), 0) << first.log();
  const int64_t saved = Checkpoint::read(dir / "checkpoint.ck").getInt("iteration");
  EXPECT_GE(saved, before + 2);
  EXPECT_EQ(int64_t(test::readCsv(dir / "progress.csv").rows.size()), saved) << "the first trainer's CSV is whole";
  if (HasFailure()) dir.keep();
}

// A disk that fills up, as a 64 kB file-size limit (prlimit): the CSV row that does not fit stops
// the session with a clear error, and the checkpoint written before it is whole and loads.
TEST(TrainerConfig, FullDiskStopsWithAClearErrorAndKeepsTheCheckpoint) {
  TempDir dir("gail_vr_test_full_disk");
  ASSERT_NO_FATAL_FAILURE(templateParams(
      "trainer_full", {{"output_dir", dir.path()}, {"total_env_steps", 1.0e7}, {"checkpoint_every", 1}}));
  ChildProcess p({"/usr/bin/prlimit", "--fsize=65536", GAIL_VR_TRAINER_NODE, "__name:=trainer_full"},
                 dir / "trainer.log");
  ASSERT_TRUE(p.wait(120)) << p.log();
  const std::string log = p.log();
  EXPECT_EQ(p.status(), 1) << log;
  EXPECT_NE(log.find("progress.csv (disk full?); the last checkpoint in " + dir.path() + " is kept"), std::string::npos)
      << log;
  Checkpoint ck;
  ASSERT_NO_THROW(ck = Checkpoint::read(dir / "checkpoint.ck")) << log;
  const int64_t rows = int64_t(test::readCsv(dir / "progress.csv").rows.size());
  EXPECT_GE(ck.getInt("iteration"), rows - 1) << "the checkpoint is at the last whole row or the one before";
  EXPECT_GT(rows, 10);
  if (HasFailure()) dir.keep();
}

// kill -9 of a trainer that writes a checkpoint every iteration, at 8 seeded random moments, each
// run resuming the one before: every time the checkpoint on disk loads and the resumed run goes on
// from it (its CSV then has exactly its iterations).
TEST(TrainerResume, KilledAtRandomMomentsTheCheckpointAlwaysLoadsAndResumes) {
  TempDir dir("gail_vr_test_kill9");
  Rng rng(99);
  int64_t last = 0;
  for (int round = 0; round < 8; ++round) {
    SCOPED_TRACE("round " + std::to_string(round));
    ASSERT_NO_FATAL_FAILURE(templateParams(
        "trainer_kill9",
        {{"output_dir", dir.path()}, {"total_env_steps", 1.0e8}, {"checkpoint_every", 1}, {"resume", round > 0}}));
    ChildProcess p({GAIL_VR_TRAINER_NODE, "__name:=trainer_kill9"},
                   dir / ("trainer_" + std::to_string(round) + ".log"));
    ASSERT_TRUE(waitUntil([&] { return test::fileExists(dir / "progress.csv") || !p.running(); }, 60)) << p.log();
    std::this_thread::sleep_for(std::chrono::milliseconds(500 + rng.below(2000)));
    ASSERT_TRUE(p.running()) << p.log();
    p.signal(SIGKILL);
    ASSERT_TRUE(p.wait(10));
    if (round > 0) EXPECT_NE(p.log().find("resumed from"), std::string::npos) << p.log();
    Checkpoint ck;
    ASSERT_NO_THROW(ck = Checkpoint::read(dir / "checkpoint.ck")) << p.log();
    EXPECT_GE(ck.getInt("iteration"), last) << "a checkpoint older than the one resumed from";
    last = ck.getInt("iteration");
  }
  EXPECT_GT(last, 0);
  if (HasFailure()) dir.keep();
}

TEST(TrainerConfig, BadParameterIsRefusedNamingIt) {
  TempDir dir("gail_vr_test_bad_config");
  struct Case {
    std::vector<std::string> args;
    std::string expect;
  };
  const std::vector<Case> cases = {
      {{"_algorithm:=gan"}, "~algorithm: unknown algorithm 'gan'"},
      {{"_ppo/epochs:=0"}, "~ppo/epochs must be in [1, 1000], got 0"},
      {{"_ppo/min_log_std:=9"}, "~ppo/min_log_std must be a number in [-20, 5], got 9"},
      {{"_sim_mode:=bogus"}, "~sim_mode must be 'ros' or 'in_process', got 'bogus'"},
      {{"_vr_lambda:=-1"}, "~vr_lambda must be a number in [0, 1e+06], got -1"},
      {{"_num_steps:=0"}, "~num_steps must be in [1, "},
      {{"_gamma:=1.5"}, "~gamma must be a number in"},
      {{"_policy_hidden:=wide"}, "~policy_hidden must be a non-empty list of integers"},
      {{"_discriminator/optimizer:=sgd"}, "~discriminator/optimizer"},
      {{"_seed:=-1"}, "~seed must be a non-negative integer"},
      {{"_total_env_steps:=0"}, "~total_env_steps must be a number in [1, "},
      {{"_step_timeout:=0"}, "~step_timeout must be a number in"},
      {{"_sim_mode:=in_process"}, "~task is required with ~sim_mode in_process"},
      {{"_demo_service:=bad name"}, "~demo_service: 'bad name' is not a valid ROS name"},
      {{"_algorithm:=dagger", "_dagger/beta_decay:=2"}, "~dagger/beta_decay must be a number in [0, 1], got 2"},
      {{"_algorithm:=dagger", "_bc/epochs:=3"}, "bc.epochs must be 0 for dagger"},
      {{"_algorithm:=gail", "_airl/state_only:=true"}, "~airl/state_only is airl's, and this session runs gail"},
      {{"_algorithm:=bc", "_dagger/updates:=5"}, "~dagger/updates is dagger's, and this session runs bc"},
      // dac reads sac/ and td3/ for the learner under it; its own dac/ is refused elsewhere.
      {{"_algorithm:=sac", "_dac/learner:=td3"}, "~dac/learner is dac's, and this session runs sac"},
      {{"_algorithm:=gail", "_sac/tau:=0.01"}, "~sac/tau is sac's, and this session runs gail"},
      {{"_algorithm:=dac", "_dac/learner:=ddpg"}, "dac.learner must be sac or td3 (it is 'ddpg')"},
      {{"_algorithm:=dac", "_dac/disc_actions:=noisy"}, "dac.disc_actions must be sampled or mean (it is 'noisy')"},
      {{"_algorithm:=dac", "_sac/absorbing_entropy:=half"}, "absorbing_entropy must be zero or target (it is 'half')"},
      {{"_algorithm:=sac", "_sac/absorbing_entropy:=target"}, "sac.absorbing_entropy target is dac's with absorbing"},
      {{"_algorithm:=sac", "_absorbing:=true"}, "absorbing must be false for sac"},
      {{"_algorithm:=dac", "_sac/max_alpha:=0.2"}, "max_alpha must be >= init_alpha"},
      // Unknown keys at any depth, before anything is trained or written.
      {{"_ppo/epochz:=3"}, "unknown parameter ~ppo/epochz (a typo?"},
      {{"_discriminator/hiden:=[8]"}, "unknown parameter ~discriminator/hiden"},
      {{"_total_env_steps:=1000.5"}, "~total_env_steps must be an integer, got 1000.5"},
      // ~allow_unknown makes it a warning: the session goes on to its next check.
      {{"_allow_unknown:=true", "_ppo/epochz:=3", "_ppo/min_log_std:=-1", "_ppo/max_log_std:=-2"},
       "unknown parameter ~ppo/epochz (a typo? `_describe:=true` lists every parameter); ignored (~allow_unknown)"},
      {{"_ppo/min_log_std:=-1", "_ppo/max_log_std:=-2"}, "ppo.max_log_std must be >= ppo.min_log_std"},
      // Found only once the environment and the demonstrations are there.
      {{"_algorithm:=dagger", "_sim_mode:=in_process", "_task:=hopper", "_num_envs:=1",
        "_expert_policy:=/no/such/expert.ck", "_output_dir:=" + dir.path() + "/dagger"},
       "~expert_policy: "},
      {{"_sim_mode:=in_process", "_task:=hopper", "_num_envs:=1", "_resume:=true", "_output_dir:=" + dir.path()},
       "~resume is true but " + dir.path() + "/checkpoint.ck does not exist"},
  };
  int k = 0;
  for (const Case& c : cases) {
    const std::string name = "bad_trainer_" + std::to_string(k++);
    std::vector<std::string> args{GAIL_VR_TRAINER_NODE, "__name:=" + name};
    args.insert(args.end(), c.args.begin(), c.args.end());
    ChildProcess p(args, dir / (name + ".log"));
    const bool exited = p.wait(30);
    const std::string log = p.log();
    ASSERT_TRUE(exited) << c.args[0] << ": still running after 30 s:\n" << log;
    EXPECT_EQ(p.status(), 2) << c.args[0] << "\n" << log;
    EXPECT_LT(p.secondsToExit(), 10.0) << c.args[0];
    EXPECT_NE(log.find(c.expect), std::string::npos) << c.args[0] << ": output lacks '" << c.expect << "':\n" << log;
    EXPECT_EQ(log.find("iter 1 "), std::string::npos) << c.args[0] << ": it trained";
  }
  if (HasFailure()) dir.keep();
}

// The table lists every parameter with its type, default (the algorithm's), range and help, with
// ~describe (under a master) and --help (without one), and the node exits 0 having trained nothing.
TEST(TrainerConfig, DescribeListsEveryParameterWithTheAlgorithmsDefaults) {
  TempDir dir("gail_vr_test_describe");
  ChildProcess described({GAIL_VR_TRAINER_NODE, "__name:=described", "_describe:=true", "_algorithm:=wgail",
                          "_output_dir:=" + dir.path() + "/run"},
                         dir / "describe.log");
  ASSERT_TRUE(described.wait(30));
  EXPECT_EQ(described.status(), 0) << described.log();
  // The line that declares `name`, its help on the next one.
  auto entry = [](const std::string& listing, const std::string& name) {
    const size_t at = listing.find("~" + name + " ");
    if (at == std::string::npos) return std::string("(not listed)");
    const size_t end = listing.find('\n', listing.find('\n', at) + 1);
    return listing.substr(at, end - at);
  };
  const std::string listing = described.log();
  EXPECT_NE(entry(listing, "discriminator/gp_coef").find("double, default 10, [0, 1e+06], learning"), std::string::npos)
      << listing;
  EXPECT_NE(entry(listing, "ppo/epochs").find("int, default 10, [1, 1000], learning\n      PPO epochs per iteration"),
            std::string::npos);
  EXPECT_NE(entry(listing, "output_dir").find("string, default 'gail_vr_run', plumbing"), std::string::npos);
  for (const char* name : {"allow_unknown", "dagger/updates", "mgail/horizon", "mgail/chunks", "airl/state_only",
                           "bc/learning_rate", "replay/updates_per_step", "sac/tau", "td3/policy_delay"})
    EXPECT_NE(entry(listing, name), "(not listed)") << name;
  EXPECT_FALSE(std::ifstream(dir.path() + "/run/progress.csv").good()) << "it trained";
  ChildProcess help({GAIL_VR_TRAINER_NODE, "--help"}, dir / "help.log");
  ASSERT_TRUE(help.wait(30));
  EXPECT_EQ(help.status(), 0);
  EXPECT_NE(entry(help.log(), "vr_lambda").find("double, default 0.1, [0, 1e+06], learning"), std::string::npos)
      << help.log();
  EXPECT_NE(
      help.log().find(
          "the algorithm: ppo, gail_vr, gail, gail_gp, wgail, bc, airl, dagger, mgail, sac, td3, dac or mgail_replay"),
      std::string::npos);
}

namespace {
// A value of another type or an extreme, for the parameter fuzz below.
XmlRpc::XmlRpcValue oddValue(Rng& rng) {
  XmlRpc::XmlRpcValue v;
  switch (rng.below(11)) {
    case 0:
      return XmlRpc::XmlRpcValue(std::string("x"));
    case 1:
      return XmlRpc::XmlRpcValue(true);
    case 2:
      return XmlRpc::XmlRpcValue(-1);
    case 3:
      return XmlRpc::XmlRpcValue(0);
    case 4:
      return XmlRpc::XmlRpcValue(1e300);
    case 5:
      return XmlRpc::XmlRpcValue(std::nan(""));
    case 6:
      return XmlRpc::XmlRpcValue(-std::numeric_limits<double>::infinity());
    case 7:
      return XmlRpc::XmlRpcValue(std::string(""));
    case 8:
      v[0] = 1;
      v[1] = std::string("a");
      return v;  // a list
    case 9:
      v["a"] = 1;
      return v;  // a dictionary
    default:
      return XmlRpc::XmlRpcValue(2147483647);
  }
}

// 1 to 3 changes to a parameter dictionary: a value (at the top or one level down) replaced, a
// key dropped, an unknown key added.
void mutateParams(XmlRpc::XmlRpcValue& params, Rng& rng) {
  for (uint64_t k = 0, n = 1 + rng.below(3); k < n; ++k) {
    std::vector<std::string> keys;
    for (auto& kv : params) keys.push_back(kv.first);
    std::string key = keys[rng.below(keys.size())];
    XmlRpc::XmlRpcValue* node = &params;
    if ((*node)[key].getType() == XmlRpc::XmlRpcValue::TypeStruct && rng.below(2)) {
      node = &(*node)[key];
      keys.clear();
      for (auto& kv : *node) keys.push_back(kv.first);
      key = keys[rng.below(keys.size())];
    }
    switch (rng.below(4)) {
      case 0: {  // XmlRpcValue cannot erase a member: copy the others
        XmlRpc::XmlRpcValue rest;
        for (auto& kv : *node)
          if (kv.first != key) rest[kv.first] = kv.second;
        *node = rest;
        break;
      }
      case 1:
        (*node)[key + "z"] = oddValue(rng);
        break;
      default:
        (*node)[key] = oddValue(rng);
        break;
    }
  }
}

// Loads `params` into a namespace of its own and reads it through `load`: 1 it loaded, 0 it was
// refused with a ConfigError. Anything else (another exception, a crash) fails the test.
int loadFuzzed(const XmlRpc::XmlRpcValue& params, const std::string& ns,
               const std::function<void(const ros::NodeHandle&)>& load) {
  ros::param::del(ns);
  ros::param::set(ns, params);
  int loaded = -1;
  try {
    load(ros::NodeHandle(ns));
    loaded = 1;
  } catch (const ConfigError&) {
    loaded = 0;
  } catch (const std::exception& e) {
    ADD_FAILURE() << ns << ": " << e.what();
  }
  ros::param::del(ns);
  return loaded;
}
}  // namespace

// The parameter files of the trainer (the task's, the algorithm's, a params file) and of a URDF
// robot's simulator, mutated 150 times each: every one reads or is refused with a ConfigError.
TEST(TrainerConfig, FuzzedParameterFilesLoadOrAreRefused) {
  XmlRpc::XmlRpcValue trainer;
  ASSERT_TRUE(ros::param::get("/resume_template", trainer));
  XmlRpc::XmlRpcValue sim;
  sim["task"] = std::string("urdf");
  sim["model"] = std::string(GAIL_VR_SOURCE_DIR "/test/urdf/gripper_arm.urdf");
  sim["default_effort"] = 4.0;
  sim["actuators"]["finger_left"]["gear"] = 2.0;
  sim["actuators"]["finger_left"]["ctrl_range"][0] = -1.0;
  sim["actuators"]["finger_left"]["ctrl_range"][1] = 1.0;
  sim["num_envs"] = 2;
  sim["frame_skip"] = 5;
  sim["max_episode_steps"] = 100;
  const std::string model_dir = GAIL_VR_SOURCE_DIR "/models";
  ASSERT_EQ(loadFuzzed(trainer, "/fuzz_trainer", [](const ros::NodeHandle& h) { loadTrainerRosConfig(h); }), 1);
  ASSERT_EQ(loadFuzzed(sim, "/fuzz_sim", [&](const ros::NodeHandle& h) { loadSimulatorRosConfig(h, model_dir); }), 1);
  Rng rng(17);
  int counts[2][2] = {{0, 0}, {0, 0}};  // [trainer, sim][refused, loaded]
  for (int trial = 0; trial < 150; ++trial) {
    XmlRpc::XmlRpcValue t = trainer, s = sim;
    mutateParams(t, rng);
    mutateParams(s, rng);
    const int a = loadFuzzed(t, "/fuzz_trainer", [](const ros::NodeHandle& h) { loadTrainerRosConfig(h); });
    const int b = loadFuzzed(s, "/fuzz_sim", [&](const ros::NodeHandle& h) { loadSimulatorRosConfig(h, model_dir); });
    if (a >= 0) ++counts[0][a];
    if (b >= 0) ++counts[1][b];
  }
  EXPECT_EQ(counts[0][0] + counts[0][1], 150);
  EXPECT_EQ(counts[1][0] + counts[1][1], 150);
  for (int node = 0; node < 2; ++node) {
    EXPECT_GT(counts[node][0], 60) << "refused";
    EXPECT_GT(counts[node][1], 5) << "loaded";
  }
  std::printf("fuzzed parameters: trainer %d refused / %d loaded, sim %d refused / %d loaded\n", counts[0][0],
              counts[0][1], counts[1][0], counts[1][1]);
}

TEST(TrainerConfig, MissingPeerFailsWithinTheConnectTimeout) {
  TempDir dir("gail_vr_test_missing_peer");
  struct Case {
    std::vector<std::string> args;
    std::string expect;
  };
  const double timeout = 1.0;
  const std::vector<Case> cases = {
      {{"_task:=hopper", "_sim_namespaces:=/no_such_sim"},
       "simulator /no_such_sim: service /no_such_sim/reset did not appear within 1"},
      {{"_sim_mode:=in_process", "_task:=hopper", "_num_envs:=1", "_demo_service:=/no_such_demo/get"},
       "demonstration service /no_such_demo/get did not appear within 1"},
      {{"_algorithm:=dagger", "_sim_mode:=in_process", "_task:=hopper", "_num_envs:=1",
        "_expert_service:=/no_such_expert/get_actions"},
       "the expert service /no_such_expert/get_actions did not appear within 1"},
  };
  int k = 0;
  for (const Case& c : cases) {
    const std::string name = "lonely_trainer_" + std::to_string(k++);
    std::vector<std::string> args{GAIL_VR_TRAINER_NODE, "__name:=" + name,
                                  "_connect_timeout:=" + std::to_string(timeout), "_output_dir:=" + dir / name};
    args.insert(args.end(), c.args.begin(), c.args.end());
    ChildProcess p(args, dir / (name + ".log"));
    const bool exited = p.wait(30);
    const std::string log = p.log();
    ASSERT_TRUE(exited) << c.args.back() << ": still running after 30 s:\n" << log;
    EXPECT_EQ(p.status(), 1) << log;
    EXPECT_LT(p.secondsToExit(), timeout + 8.0) << log;
    EXPECT_NE(log.find(c.expect), std::string::npos) << "output lacks '" << c.expect << "':\n" << log;
  }
  if (HasFailure()) dir.keep();
}

namespace {
// A demonstration service that answers "pending" (still loading) to the first g_pending_answers
// calls, then forwards to /demo; or refuses outright when g_refuse is set.
std::atomic<int> g_demo_calls{0}, g_pending_answers{0};
std::atomic<bool> g_refuse{false};
const std::string* g_served_task = nullptr;  // when set, the task the forwarded dataset claims
bool onSlowDemo(gail_vr::GetDemonstrations::Request& req, gail_vr::GetDemonstrations::Response& res) {
  const int call = ++g_demo_calls;
  if (g_refuse) {
    res.ok = false;
    res.pending = false;
    res.error_message = "test: no such bag";
    return true;
  }
  if (call <= g_pending_answers) {
    res.ok = false;
    res.pending = true;
    res.error_message = "loading";
    return true;
  }
  gail_vr::GetDemonstrations srv;
  srv.request = req;
  if (!ros::service::call("/demo/get_demonstrations", srv)) return false;
  res = srv.response;
  if (g_served_task) res.dataset.task = *g_served_task;
  return true;
}
}  // namespace

// The demonstrations' task must be the session's: equal shapes (walker2d and half_cheetah are both
// 17/6) are no proof, and the session scores itself against its own task's expert. A dataset that
// names no task is refused too, unless ~demo_task_unchecked.
TEST(TrainerConfig, DemonstrationsOfAnotherTaskAreRefused) {
  TempDir dir("gail_vr_test_demo_task");
  ros::NodeHandle nh;
  ros::ServiceServer srv = nh.advertiseService("/slow_demo/get_demonstrations", onSlowDemo);
  g_pending_answers = 0;
  struct Case {
    std::string served, name;
    bool unchecked;
    int status;
    std::string expect;
  };
  const std::vector<Case> cases = {
      {"half_cheetah", "other_task", false, 2,
       "/slow_demo/get_demonstrations serves demonstrations of task 'half_cheetah', this session runs 'hopper'"},
      {"", "no_task", false, 2, "serves demonstrations that name no task"},
      {"", "no_task_unchecked", true, 0, ""},
  };
  for (const Case& c : cases) {
    g_served_task = &c.served;
    ASSERT_NO_FATAL_FAILURE(templateParams("trainer_" + c.name, {{"output_dir", dir / c.name},
                                                                 {"total_env_steps", double(kPerIteration)},
                                                                 {"demo_task_unchecked", c.unchecked},
                                                                 {"demo_service", "/slow_demo/get_demonstrations"}}));
    std::string log;
    EXPECT_EQ(runToEnd("trainer_" + c.name, dir, c.name + ".log", &log), c.status) << c.name << "\n" << log;
    EXPECT_NE(log.find(c.expect), std::string::npos) << c.name << ": lacks '" << c.expect << "':\n" << log;
    EXPECT_EQ(std::ifstream(dir / (c.name + "/progress.csv")).good(), c.status == 0) << c.name;
  }
  g_served_task = nullptr;
}

TEST(TrainerConfig, PendingDemonstrationsAreAwaitedAndARefusalStops) {
  TempDir dir("gail_vr_test_pending_demo");
  ros::NodeHandle nh;
  ros::ServiceServer srv = nh.advertiseService("/slow_demo/get_demonstrations", onSlowDemo);
  g_pending_answers = 3;
  ASSERT_NO_FATAL_FAILURE(templateParams("trainer_pending", {{"output_dir", dir / "pending"},
                                                             {"total_env_steps", double(kPerIteration)},
                                                             {"demo_service", "/slow_demo/get_demonstrations"}}));
  std::string log;
  EXPECT_EQ(runToEnd("trainer_pending", dir, "pending.log", &log), 0) << log;
  EXPECT_EQ(g_demo_calls, 4) << "three pending answers, then the dataset";
  EXPECT_EQ(test::readCsv(dir / "pending/progress.csv").rows.size(), 1u);

  g_demo_calls = 0;
  g_refuse = true;
  ASSERT_NO_FATAL_FAILURE(templateParams("trainer_refused", {{"output_dir", dir / "refused"},
                                                             {"total_env_steps", double(kPerIteration)},
                                                             {"demo_service", "/slow_demo/get_demonstrations"}}));
  EXPECT_EQ(runToEnd("trainer_refused", dir, "refused.log", &log), 1) << log;
  EXPECT_EQ(g_demo_calls, 1);
  EXPECT_NE(log.find("/slow_demo/get_demonstrations refused: test: no such bag"), std::string::npos) << log;
  g_refuse = false;

  // Pending for longer than ~demo_timeout: the trainer stops, saying what it waited for.
  g_demo_calls = 0;
  g_pending_answers = 1 << 30;
  ASSERT_NO_FATAL_FAILURE(templateParams(
      "trainer_starved",
      {{"output_dir", dir / "starved"}, {"demo_timeout", 1.0}, {"demo_service", "/slow_demo/get_demonstrations"}}));
  EXPECT_EQ(runToEnd("trainer_starved", dir, "starved.log", &log), 1) << log;
  EXPECT_GE(g_demo_calls, 2);
  EXPECT_NE(log.find("demonstrations from /slow_demo/get_demonstrations still pending after ~demo_timeout 1"),
            std::string::npos)
      << log;
  EXPECT_NE(log.find(": loading"), std::string::npos) << log;
  g_pending_answers = 0;
  if (HasFailure()) dir.keep();
}

namespace {
// A hostile "simulator": right task info and reset and a right answer to step 1; to step 2 first
// a replay of that answer (an old seq, to be ignored), a well-formed reply of another session (to
// be ignored), then one of the right session with a wrong obs_dim (to be refused before anything
// is copied).
constexpr uint64_t kFakeSession = 0x5eed;
gail_vr::StepBatch fakeBatch(uint64_t session, uint64_t seq, uint32_t num_envs, uint32_t obs_dim) {
  gail_vr::StepBatch b;
  b.session = session;
  b.seq = seq;
  b.num_envs = num_envs;
  b.obs_dim = obs_dim;
  b.obs.assign(num_envs * obs_dim, 0.0);
  b.final_obs = b.obs;
  b.reward.assign(num_envs, 0.0);
  b.terminated.assign(num_envs, false);
  b.truncated.assign(num_envs, false);
  return b;
}
}  // namespace

TEST(TrainerConfig, HostileSimulatorRepliesAreIgnoredOrRefused) {
  TempDir dir("gail_vr_test_hostile_sim");
  ros::NodeHandle nh;
  ros::Publisher step_pub = nh.advertise<gail_vr::StepBatch>("/fake_sim/step", 10);
  std::atomic<int> actions{0};
  ros::Subscriber action_sub =
      nh.subscribe<gail_vr::ActionBatch>("/fake_sim/action", 10, [&](const gail_vr::ActionBatch::ConstPtr& a) {
        ++actions;
        if (a->seq == 1) return step_pub.publish(fakeBatch(a->session, 1, a->num_envs, 11));
        step_pub.publish(fakeBatch(a->session, 1, a->num_envs, 11));
        step_pub.publish(fakeBatch(a->session + 1, a->seq, a->num_envs, 11));
        step_pub.publish(fakeBatch(a->session, a->seq, a->num_envs, 5));
      });
  using InfoCallback = boost::function<bool(gail_vr::GetTaskInfo::Request&, gail_vr::GetTaskInfo::Response&)>;
  using ResetCallback = boost::function<bool(gail_vr::Reset::Request&, gail_vr::Reset::Response&)>;
  const InfoCallback on_info = [](gail_vr::GetTaskInfo::Request&, gail_vr::GetTaskInfo::Response& res) {
    res.task = "hopper";
    res.num_envs = 2;
    res.obs_dim = 11;
    res.act_dim = 3;
    res.max_episode_steps = 1000;
    res.dt = 0.008;
    res.action_low.assign(3, -1.0);
    res.action_high.assign(3, 1.0);
    return true;
  };
  const ResetCallback on_reset = [](gail_vr::Reset::Request&, gail_vr::Reset::Response& res) {
    res.batch = fakeBatch(kFakeSession, 0, 2, 11);
    return true;
  };
  ros::ServiceServer info = nh.advertiseService("/fake_sim/get_task_info", on_info);
  ros::ServiceServer reset = nh.advertiseService("/fake_sim/reset", on_reset);
  XmlRpc::XmlRpcValue sims;
  sims[0] = std::string("/fake_sim");
  ASSERT_NO_FATAL_FAILURE(templateParams(
      "trainer_hostile",
      {{"output_dir", dir.path()}, {"sim_mode", std::string("ros")}, {"sim_namespaces", sims}, {"step_timeout", 5.0}}));
  std::string log;
  EXPECT_EQ(runToEnd("trainer_hostile", dir, "trainer.log", &log), 1) << log;
  EXPECT_EQ(actions, 2) << "the trainer stopped at its second step";
  EXPECT_NE(log.find("simulator /fake_sim: bad reply to step 2: StepResult seq 2 is for envs from 0 (2 envs, obs_dim "
                     "5), expected envs from 0 (2 envs, obs_dim 11)"),
            std::string::npos)
      << log;
  if (HasFailure()) dir.keep();
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_trainer_config");
  ros::NodeHandle nh;
  ros::AsyncSpinner spinner(1);
  spinner.start();
  if (!ros::service::waitForService("/demo/get_demonstrations", ros::Duration(60))) {
    ADD_FAILURE() << "no /demo/get_demonstrations";
    return 1;
  }
  return RUN_ALL_TESTS();
}
