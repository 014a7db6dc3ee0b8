// The replay buffer: ring order, separate terminated/truncated flags, seeded sampling, chunks of
// one env's consecutive steps, memory refusal, and a checkpoint round trip that resumes bit for bit.
#include <gtest/gtest.h>

#include <functional>

#include "gail_vr/core/replay_buffer.h"

using namespace gail_vr;

namespace {
// n transitions numbered from `first`: obs (k, -k), action k/10, reward k, next obs (k+1, -k-1);
// every third terminated, every fifth (not terminated) truncated.
void addNumbered(ReplayBuffer& rb, int first, int n) {
  Eigen::MatrixXd obs(2, n), next(2, n), act(1, n);
  Eigen::VectorXd rew(n);
  std::vector<uint8_t> term(static_cast<size_t>(n), 0), trunc(static_cast<size_t>(n), 0);
  for (int j = 0; j < n; ++j) {
    const int k = first + j;
    obs.col(j) << k, -k;
    next.col(j) << k + 1, -k - 1;
    act(0, j) = k / 10.0;
    rew[j] = k;
    term[size_t(j)] = k % 3 == 0;
    trunc[size_t(j)] = k % 5 == 0;
  }
  rb.add(obs, act, rew, next, term, trunc);
}
}  // namespace

TEST(ReplayBuffer, KeepsTheLastCapacityTransitionsWithTheirFlags) {
  ReplayBuffer rb(10, 2, 1);
  addNumbered(rb, 0, 7);
  EXPECT_EQ(rb.size(), 7);
  addNumbered(rb, 7, 8);  // 15 added: 5..14 kept
  EXPECT_EQ(rb.size(), 10);
  EXPECT_EQ(rb.added(), 15);
  Rng rng(1);
  ReplayBatch b;
  rb.sample(2000, rng, b);
  std::vector<int> seen(15, 0);
  for (int i = 0; i < 2000; ++i) {
    const int k = int(b.rewards[i]);
    ASSERT_GE(k, 5) << "overwritten transitions are gone";
    ASSERT_LE(k, 14);
    ++seen[size_t(k)];
    EXPECT_EQ(b.obs(0, i), float(k));
    EXPECT_EQ(b.obs(1, i), float(-k));
    EXPECT_EQ(b.next_obs(0, i), float(k + 1));
    EXPECT_EQ(b.actions(0, i), float(k / 10.0));
    EXPECT_EQ(b.terminated[i], k % 3 == 0 ? 1.0f : 0.0f);
    EXPECT_EQ(b.truncated[i], k % 5 == 0 && k % 3 != 0 ? 1.0f : 0.0f) << "terminated wins over truncated";
  }
  for (int k = 5; k < 15; ++k) EXPECT_GT(seen[size_t(k)], 140) << "uniform: ~200 each";
}

// Two envs interleaved (stride 2): a chunk from transition k holds k, k + 2, k + 4, ... and ends
// after a terminated (k % 3 == 0) or truncated (k % 5 == 0) one and at the newest stored (14).
TEST(ReplayBuffer, ChunksFollowOneEnvAndEndWithItsEpisodeOrTheNewestTransition) {
  ReplayBuffer rb(10, 2, 1);
  addNumbered(rb, 0, 15);  // 5..14 kept, the ring wrapped
  Rng rng(3);
  std::vector<ReplayBatch> steps;
  std::vector<Eigen::VectorXf> valid;
  const int C = 500, H = 4;
  rb.sampleChunks(C, H, 2, rng, steps, valid);
  ASSERT_EQ(steps.size(), size_t(H));
  std::vector<int> lengths(H + 1, 0);
  for (int c = 0; c < C; ++c) {
    const int first = int(steps[0].rewards[c]);
    ASSERT_GE(first, 5);
    ASSERT_LE(first, 14);
    int expected = 1;  // the chunk's length, by the rule above
    for (int k = first; expected < H && k % 3 != 0 && k % 5 != 0 && k + 2 <= 14; k += 2) ++expected;
    for (int j = 0; j < H; ++j) {
      const bool in = j < expected;
      ASSERT_EQ(valid[size_t(j)][c], in ? 1.0f : 0.0f) << "chunk from " << first << ", step " << j;
      const int k = first + 2 * j;
      EXPECT_EQ(steps[size_t(j)].rewards[c], in ? float(k) : 0.0f);
      EXPECT_EQ(steps[size_t(j)].obs(1, c), in ? float(-k) : 0.0f);
      EXPECT_EQ(steps[size_t(j)].next_obs(0, c), in ? float(k + 1) : 0.0f);
      EXPECT_EQ(steps[size_t(j)].actions(0, c), in ? float(k / 10.0) : 0.0f);
    }
    ++lengths[size_t(expected)];
  }
  // Length 2: 7 -> 9 (terminated), 8 -> 10 across the ring's wrap (truncated), 11 -> 13 (the
  // newest is 14); the others are cut at once. No chunk from these flags is longer.
  EXPECT_GT(lengths[1], 0);
  EXPECT_GT(lengths[2], 0);
  EXPECT_EQ(lengths[1] + lengths[2], C);
  ReplayBuffer empty(4, 2, 1);
  EXPECT_THROW(empty.sampleChunks(1, 2, 1, rng, steps, valid), std::logic_error);
}

TEST(ReplayBuffer, SamplingIsSeededAndACheckpointResumesBitForBit) {
  ReplayBuffer rb(8, 2, 1);
  addNumbered(rb, 0, 11);  // wrapped
  Checkpoint ck;
  rb.save(ck);
  ReplayBuffer back(8, 2, 1);
  back.load(ck);
  EXPECT_EQ(back.size(), 8);
  EXPECT_EQ(back.added(), 11);
  addNumbered(rb, 11, 3);
  addNumbered(back, 11, 3);
  Rng r1(9), r2(9);
  ReplayBatch a, b;
  rb.sample(64, r1, a);
  back.sample(64, r2, b);
  EXPECT_EQ(a.obs, b.obs);
  EXPECT_EQ(a.next_obs, b.next_obs);
  EXPECT_EQ(a.actions, b.actions);
  EXPECT_EQ(a.rewards, b.rewards);
  EXPECT_EQ(a.terminated, b.terminated);
  EXPECT_EQ(a.truncated, b.truncated);
}

TEST(ReplayBuffer, BadSizesAndCheckpointsAreRefusedNamingThem) {
  try {
    ReplayBuffer huge(int64_t(1) << 40, 100, 20);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("a replay buffer of 1099511627776 transitions (obs 100, act 20) needs "
                                         "913408.00 GiB, more than this machine's"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(ReplayBuffer(0, 2, 1), std::invalid_argument);
  ReplayBuffer empty(4, 2, 1);
  Rng rng(1);
  ReplayBatch b;
  EXPECT_THROW(empty.sample(2, rng, b), std::logic_error);
  ReplayBuffer wider(4, 3, 1);
  EXPECT_THROW(addNumbered(wider, 0, 2), std::invalid_argument);  // observations of 2, a buffer of 3

  ReplayBuffer rb(8, 2, 1);
  addNumbered(rb, 0, 5);
  Checkpoint ck;
  rb.save(ck);
  auto refusal = [&](const std::function<void(Checkpoint&)>& spoil) {
    Checkpoint c = ck;
    spoil(c);
    ReplayBuffer other(8, 2, 1);
    try {
      other.load(c);
    } catch (const CheckpointError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(refusal([](Checkpoint& c) {
              c.put("replay.obs", Eigen::VectorXd::Zero(9));
            }).find("entry 'replay.obs' has 9 values, expected 10"),
            std::string::npos);
  EXPECT_NE(refusal([](Checkpoint& c) { c.putInt("replay.capacity", 16); }).find("this run's buffer holds 8"),
            std::string::npos);
  EXPECT_NE(refusal([](Checkpoint& c) { c.putInt("replay.size", 9); }).find("do not describe a buffer"),
            std::string::npos);
  EXPECT_NE(refusal([](Checkpoint& c) {
              c.put("replay.terminated", Eigen::VectorXd::Constant(5, 0.5));
            }).find("'replay.terminated' holds a flag other than 0 or 1"),
            std::string::npos);
}
