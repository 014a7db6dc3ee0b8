// The ROS-free training session on the point mass: the files it leaves, its lock, a resume that
// trims progress.csv to the checkpoint and continues bit for bit.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <sstream>
#include <vector>

#include "gail_vr/core/algorithm.h"
#include "gail_vr/core/session.h"
#include "point_mass_env.h"

using namespace gail_vr;
using gail_vr::testing::expertDemos;
using gail_vr::testing::PointMassEnv;

namespace {

std::string tempDir() {
  char tmpl[] = "/tmp/gail_vr_session_XXXXXX";
  return mkdtemp(tmpl);
}

std::string read(const std::string& path) {
  std::stringstream s;
  s << std::ifstream(path).rdbuf();
  return s.str();
}

int lines(const std::string& text) { return int(std::count(text.begin(), text.end(), '\n')); }

TrainerConfig ppoConfig() {
  TrainerConfig c;
  c.algorithm = "ppo";
  c.total_env_steps = 4 * 64 * 6;  // 6 iterations
  c.num_steps = 64;
  c.policy_hidden = c.value_hidden = {16, 16};
  c.ppo.epochs = 2;
  c.ppo.minibatches = 4;
  return c;
}

SessionOptions options(const std::string& dir) {
  SessionOptions o;
  o.output_dir = dir;
  o.seed = 5;
  o.checkpoint_every = 2;
  o.eval_episodes = 4;
  return o;
}

// A quiet session whose hooks stop it after `stop_after` iterations (0: never).
SessionHooks hooks(int stop_after, int* iterations) {
  SessionHooks h;
  h.running = [=] { return stop_after == 0 || *iterations < stop_after; };
  h.iterated = [=](const IterationStats&) { ++*iterations; };
  h.info = h.warn = h.error = [](const std::string&) {};
  return h;
}

}  // namespace

TEST(Session, RunsToTheEndAndLeavesCsvCheckpointAndResult) {
  const std::string dir = tempDir() + "/a/b";  // created, parents too
  PointMassEnv env(4, 5);
  Trainer trainer(ppoConfig(), env, nullptr, 5);
  int iterations = 0;
  TrainingSession session(options(dir), hooks(0, &iterations));
  EXPECT_EQ(session.run(trainer, env, Demonstrations(), "point_mass"), 0);
  EXPECT_EQ(iterations, 6);
  EXPECT_EQ(lines(read(dir + "/progress.csv")), 1 + 6);
  EXPECT_EQ(Checkpoint::read(dir + "/checkpoint.ck").getInt("iteration"), 6);
  const std::string result = read(dir + "/result.txt");
  EXPECT_NE(result.find("task point_mass, algorithm ppo, seed 5, 1536 env steps, 6 iterations"), std::string::npos)
      << result;
  EXPECT_NE(result.find("over 4 episodes (mean actions)"), std::string::npos) << result;
  EXPECT_EQ(result.find("normalized score"), std::string::npos) << "no demonstrations, no score";
}

// A point mass that declares its episodes end only at the time limit, as half_cheetah's do.
class NeverTerminatingEnv : public PointMassEnv {
public:
  using PointMassEnv::PointMassEnv;
  bool canTerminate() const override { return false; }
};

// absorbing on a task that cannot terminate is said once, at the start, and the session runs.
TEST(Session, AbsorbingOnATaskThatNeverTerminatesIsSaidOnce) {
  const Demonstrations demos = expertDemos(4, 5);
  TrainerConfig c = defaultConfig("gail");
  c.absorbing = true;
  c.num_steps = 64;
  c.total_env_steps = 4 * 64 * 3;
  c.policy_hidden = c.value_hidden = c.discriminator.hidden = {16};
  const std::string said =
      "absorbing: the episodes of task point_mass never terminate (they end only at the time limit), so no absorbing "
      "state is ever entered: absorbing changes nothing here but the networks' input size";
  for (const bool can_terminate : {false, true}) {
    std::unique_ptr<PointMassEnv> env =
        can_terminate ? std::make_unique<PointMassEnv>(4, 5) : std::make_unique<NeverTerminatingEnv>(4, 5);
    Trainer trainer(c, *env, &demos, 5);
    std::vector<std::string> warnings;
    int iterations = 0;
    SessionHooks h = hooks(0, &iterations);
    h.warn = [&](const std::string& l) { warnings.push_back(l); };
    TrainingSession session(options(tempDir()), h);
    EXPECT_EQ(session.run(trainer, *env, demos, "point_mass"), 0);
    EXPECT_EQ(iterations, 3);
    EXPECT_EQ(std::count(warnings.begin(), warnings.end(), said), can_terminate ? 0 : 1) << can_terminate;
  }
}

// A directory holds one run: a new session (no resume) refuses an earlier run's directory before
// touching anything, or with overwrite moves the earlier files aside and says where.
TEST(Session, AnEarlierRunsDirectoryIsRefusedOrSetAside) {
  const std::string dir = tempDir();
  {
    PointMassEnv env(4, 5);
    Trainer trainer(ppoConfig(), env, nullptr, 5);
    int iterations = 0;
    TrainingSession first(options(dir), hooks(0, &iterations));
    ASSERT_EQ(first.run(trainer, env, Demonstrations(), "point_mass"), 0);
  }
  const std::string csv = read(dir + "/progress.csv"), result = read(dir + "/result.txt");
  try {
    TrainingSession again(options(dir), hooks(0, nullptr));
    ADD_FAILURE() << "a second session took the finished run's directory";
  } catch (const SessionError& e) {
    EXPECT_EQ(std::string(e.what()), "output_dir: " + dir +
                                         " holds another run (checkpoint.ck, progress.csv, result.txt): resume it "
                                         "(resume: true), choose another output_dir, or set overwrite: true to move "
                                         "its files aside");
  }
  EXPECT_EQ(read(dir + "/progress.csv"), csv) << "untouched";
  EXPECT_EQ(read(dir + "/result.txt"), result);

  SessionOptions o = options(dir);
  o.overwrite = true;
  std::vector<std::string> warnings;
  SessionHooks h = hooks(0, nullptr);
  h.warn = [&](const std::string& l) { warnings.push_back(l); };
  TrainingSession replacing(o, h);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0],
            "overwrite: the earlier run's checkpoint.ck, progress.csv, result.txt moved to " + dir + "/replaced_1");
  EXPECT_EQ(read(dir + "/replaced_1/result.txt"), result);
  EXPECT_EQ(read(dir + "/replaced_1/progress.csv"), csv);
  EXPECT_FALSE(std::ifstream(dir + "/result.txt").good());
  EXPECT_FALSE(std::ifstream(dir + "/checkpoint.ck").good());
}

TEST(Session, AnOutputDirectoryInUseIsRefusedNamingItsOwner) {
  const std::string dir = tempDir();
  int n = 0;
  TrainingSession first(options(dir), hooks(0, &n));
  try {
    TrainingSession second(options(dir), hooks(0, &n));
    FAIL() << "two sessions on one directory";
  } catch (const SessionError& e) {
    EXPECT_NE(std::string(e.what()).find("output_dir: " + dir + " is in use by another trainer (pid " +
                                         std::to_string(::getpid())),
              std::string::npos)
        << e.what();
  }
  SessionOptions resume = options(tempDir());
  resume.resume = true;
  TrainingSession third(resume, hooks(0, &n));
  PointMassEnv env(4, 5);
  Trainer trainer(ppoConfig(), env, nullptr, 5);
  try {
    third.run(trainer, env, Demonstrations(), "point_mass");
    FAIL() << "a resume without a checkpoint";
  } catch (const SessionError& e) {
    EXPECT_NE(std::string(e.what()).find("resume is true but " + resume.output_dir + "/checkpoint.ck does not exist"),
              std::string::npos);
  }
}

// Stopped after 3 iterations (the checkpoint of iteration 2 is the last one due, the stop writes
// iteration 3's), resumed from the iteration-2 checkpoint: the CSV keeps rows 1-2 and the run
// ends with the same rows as an uninterrupted one.
TEST(Session, ResumeTrimsTheCsvToTheCheckpointAndContinuesBitwise) {
  const std::string whole = tempDir(), cut = tempDir();
  {
    PointMassEnv env(4, 5);
    Trainer trainer(ppoConfig(), env, nullptr, 5);
    int n = 0;
    TrainingSession(options(whole), hooks(0, &n)).run(trainer, env, Demonstrations(), "point_mass");
  }
  {
    PointMassEnv env(4, 5);
    Trainer trainer(ppoConfig(), env, nullptr, 5);
    int n = 0;
    EXPECT_EQ(TrainingSession(options(cut), hooks(3, &n)).run(trainer, env, Demonstrations(), "point_mass"), 0);
    EXPECT_EQ(lines(read(cut + "/progress.csv")), 1 + 3);
    // Back to the checkpoint of iteration 2: as if the process had died after iteration 3's row.
    Checkpoint ck;
    PointMassEnv env2(4, 5);
    Trainer at2(ppoConfig(), env2, nullptr, 5);
    for (int k = 0; k < 2; ++k) at2.iterate();
    at2.save(ck);
    ck.write(cut + "/checkpoint.ck");
  }
  PointMassEnv env(4, 5);
  Trainer trainer(ppoConfig(), env, nullptr, 5);
  SessionOptions resume = options(cut);
  resume.resume = true;
  int n = 0;
  std::string info;
  SessionHooks h = hooks(0, &n);
  h.info = [&](const std::string& l) { info += l + "\n"; };
  EXPECT_EQ(TrainingSession(resume, h).run(trainer, env, Demonstrations(), "point_mass"), 0);
  EXPECT_NE(info.find("rows after iteration 2 dropped (they are run again)"), std::string::npos) << info;
  EXPECT_EQ(n, 4);
  // Every column but the wall-clock rate.
  auto withoutRate = [](const std::string& csv) {
    std::stringstream in(csv), out;
    for (std::string line; std::getline(in, line);) {
      const size_t a = line.find(',', line.find(',') + 1), b = line.find(',', a + 1);
      out << line.substr(0, a) << line.substr(b) << '\n';
    }
    return out.str();
  };
  EXPECT_EQ(withoutRate(read(cut + "/progress.csv")), withoutRate(read(whole + "/progress.csv")));
}
