#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>

#include "gail_vr/core/checkpoint.h"
#include "gail_vr/core/rng.h"

using namespace gail_vr;

namespace {

std::string tempPath(const std::string& name) {
  return ::testing::TempDir() + "/gail_vr_" + std::to_string(::getpid()) + "_" + name;
}

std::string readAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

TEST(Checkpoint, RoundTripIsBitwise) {
  Rng rng(1);
  Eigen::VectorXd v(1000);
  for (Eigen::Index i = 0; i < v.size(); ++i) v[i] = rng.normal() * 1e-300 + rng.normal();
  v[3] = -0.0;
  Checkpoint ck;
  ck.put("weights", v);
  ck.putBytes("rng", rng.state());
  ck.putInt("steps", -123456789012345);
  const std::string path = tempPath("roundtrip.ck");
  ck.write(path);
  const Checkpoint back = Checkpoint::read(path);
  const Eigen::VectorXd w = back.get("weights", 1000);
  EXPECT_EQ(std::memcmp(w.data(), v.data(), sizeof(double) * 1000), 0);
  EXPECT_EQ(back.getInt("steps"), -123456789012345);
  Rng restored(0);
  restored.setState(back.getBytes("rng"));
  EXPECT_EQ(restored.next(), rng.next());
  // Writing the read checkpoint again gives the same bytes.
  back.write(path + "2");
  EXPECT_EQ(readAll(path), readAll(path + "2"));
  std::remove(path.c_str());
  std::remove((path + "2").c_str());
}

// Temporary files are created exclusively: a symlink planted at any name the writer might use
// is never followed, the file it points to is untouched, and the old checkpoint stays.
TEST(Checkpoint, PlantedTemporaryLinksAreNotFollowed) {
  const std::string path = tempPath("planted.ck"), victim = tempPath("victim.txt");
  std::ofstream(victim) << "precious";
  Checkpoint old_ck, new_ck;
  old_ck.putInt("iteration", 1);
  new_ck.putInt("iteration", 2);
  old_ck.write(path);
  const std::string own_tmp = path + ".tmp." + std::to_string(::getpid());
  ASSERT_EQ(::symlink(victim.c_str(), (path + ".tmp").c_str()), 0);
  ASSERT_EQ(::symlink(victim.c_str(), own_tmp.c_str()), 0);
  try {
    new_ck.write(path);
    ADD_FAILURE() << "wrote through " << own_tmp;
  } catch (const CheckpointError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot create " + own_tmp + ": File exists"), std::string::npos) << e.what();
  }
  EXPECT_EQ(readAll(victim), "precious");
  EXPECT_EQ(Checkpoint::read(path).getInt("iteration"), 1);
  std::remove(own_tmp.c_str());
  new_ck.write(path);  // with the link gone the write goes through; the other planted name is ignored
  EXPECT_EQ(Checkpoint::read(path).getInt("iteration"), 2);
  EXPECT_EQ(readAll(victim), "precious");
  for (const std::string& f : {path, path + ".tmp", victim}) std::remove(f.c_str());
}

// A writer killed (SIGKILL) at random points while it rewrites one checkpoint over and over:
// every time, the file there loads, and it is one of the versions written, never a mix.
TEST(Checkpoint, KilledWriterLeavesTheOldOrTheNewCheckpoint) {
  const std::string path = tempPath("killed.ck");
  Checkpoint first;
  first.putInt("version", 0);
  first.put("weights", Eigen::VectorXd::Zero(20000));
  first.write(path);
  Rng rng(5);
  int64_t newest_seen = 0;
  for (int round = 0; round < 40; ++round) {
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {  // rewrites version k with weights all k, k = 1, 2, ... until killed
      for (int64_t k = 1;; ++k) {
        Checkpoint ck;
        ck.putInt("version", k);
        ck.put("weights", Eigen::VectorXd::Constant(20000, double(k)));
        ck.write(path);
      }
    }
    ::usleep(useconds_t(1000 + rng.below(30000)));  // 1 - 31 ms: a write with its fsyncs takes a few
    ::kill(child, SIGKILL);
    int status;
    ::waitpid(child, &status, 0);
    Checkpoint back;
    ASSERT_NO_THROW(back = Checkpoint::read(path)) << "round " << round;
    const int64_t v = back.getInt("version");
    EXPECT_TRUE((back.get("weights", 20000).array() == double(v)).all()) << "round " << round << ": a mixed file";
    newest_seen = std::max(newest_seen, v);
    ::unlink((path + ".tmp." + std::to_string(child)).c_str());  // the killed writer's unfinished temporary
  }
  EXPECT_GT(newest_seen, 0) << "no write ever completed: the kills came too early to test anything";
  std::remove(path.c_str());
}

TEST(Checkpoint, EveryFlippedByteIsRejected) {
  Checkpoint ck;
  ck.put("a", Eigen::VectorXd::LinSpaced(5, 0, 1));
  ck.putBytes("b", "hello");
  const std::string path = tempPath("flip.ck");
  ck.write(path);
  const std::string good = readAll(path);
  for (size_t i = 0; i < good.size(); ++i) {
    std::string bad = good;
    bad[i] ^= 0x10;
    std::ofstream(path, std::ios::binary | std::ios::trunc) << bad;
    EXPECT_THROW(Checkpoint::read(path), CheckpointError) << "byte " << i;
  }
  std::ofstream(path, std::ios::binary | std::ios::trunc) << good.substr(0, good.size() / 2);
  EXPECT_THROW(Checkpoint::read(path), CheckpointError);
  std::remove(path.c_str());
}

TEST(Checkpoint, MismatchesNameTheEntryAndSizes) {
  Checkpoint ck;
  ck.put("policy", Eigen::VectorXd::Zero(10));
  try {
    ck.get("policy", 12);
    FAIL() << "size mismatch not detected";
  } catch (const CheckpointError& e) {
    EXPECT_NE(std::string(e.what()).find("'policy' has 10 values, expected 12"), std::string::npos) << e.what();
  }
  EXPECT_THROW(ck.get("value", 10), CheckpointError);
  EXPECT_THROW(ck.getBytes("policy"), CheckpointError);
  EXPECT_THROW(Checkpoint::read(tempPath("does_not_exist.ck")), CheckpointError);
}

}  // namespace
