// Checkpoint readers against valid and hostile files. The fuzz test mutates the structure of a
// real trainer checkpoint (entry counts, name lengths, kinds, lengths, payloads, cuts) and then
// recomputes the checksum, so that the parser and the loaders behind it, not the checksum, meet
// every mutation: each must end in a CheckpointError (or a load), never a signal or a huge
// allocation.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>

#include "gail_vr/core/policy_io.h"
#include "gail_vr/core/trainer.h"
#include "point_mass_env.h"

using namespace gail_vr;
using gail_vr::testing::PointMassEnv;

namespace {

std::string tempPath(const std::string& name) {
  return ::testing::TempDir() + "/gail_vr_fuzz_" + std::to_string(::getpid()) + "_" + name;
}

std::string readAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

void writeAll(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(bytes.data(), std::streamsize(bytes.size()));
}

// The file's bytes with a fresh checksum over everything before it.
std::string resealed(std::string bytes) {
  if (bytes.size() < 8) return bytes;
  const uint64_t h = fnv1a(bytes.data(), bytes.size() - 8);
  std::memcpy(&bytes[bytes.size() - 8], &h, 8);
  return bytes;
}

// Where each field of each entry sits in a well-formed file.
struct EntryLayout {
  size_t name_len, name, kind, length, payload, end;
};
std::vector<EntryLayout> layout(const std::string& b) {
  std::vector<EntryLayout> out;
  uint32_t count;
  std::memcpy(&count, b.data() + 12, 4);
  size_t p = 16;
  for (uint32_t k = 0; k < count; ++k) {
    EntryLayout e;
    uint32_t n;
    uint64_t len;
    e.name_len = p;
    std::memcpy(&n, b.data() + p, 4);
    e.name = p + 4;
    e.kind = e.name + n;
    e.length = e.kind + 1;
    std::memcpy(&len, b.data() + e.length, 8);
    e.payload = e.length + 8;
    e.end = e.payload + (b[e.kind] ? len : len * 8);
    out.push_back(e);
    p = e.end;
  }
  return out;
}

Demonstrations pointMassDemos() {
  Demonstrations demos;
  Eigen::MatrixXd obs(2, 30), actions(1, 30);
  for (int i = 0; i < 30; ++i) {
    obs.col(i) << 0.1 * (i - 15), 0.02 * i;
    actions(0, i) = -0.5 * obs(0, i);
  }
  demos.add(obs, actions, 10.0);
  return demos;
}

TrainerConfig smallGail() {
  TrainerConfig c;
  c.algorithm = "gail";
  c.num_steps = 16;
  c.total_env_steps = 1000;
  c.policy_hidden = c.value_hidden = {8};
  c.discriminator.hidden = {8};
  c.bc.epochs = 2;  // the behaviour-cloning state joins the checkpoint
  c.bc.batch_size = 8;
  c.ppo.minibatches = 4;
  return c;
}

// Loads the file into a fresh trainer of the same configuration and as a policy.
void loadEverything(const std::string& path, const Demonstrations& demos) {
  const Checkpoint ck = Checkpoint::read(path);
  readPolicy(ck);
  PointMassEnv env(2, 5, 200);
  Trainer trainer(smallGail(), env, &demos, 11);
  trainer.load(ck);
}

}  // namespace

// Every entry kind may be empty: they are written and read back as such.
TEST(CheckpointRead, EmptyEntriesRoundTrip) {
  Checkpoint ck;
  ck.put("none", Eigen::VectorXd());
  ck.putBytes("nothing", "");
  ck.putInt("one", 1);
  const std::string path = tempPath("empty.ck");
  ck.write(path);
  const Checkpoint back = Checkpoint::read(path);
  EXPECT_EQ(back.get("none", 0).size(), 0);
  EXPECT_EQ(back.getBytes("nothing"), "");
  EXPECT_EQ(back.getInt("one"), 1);
  std::remove(path.c_str());
}

// A session saved before any episode finished (finished_returns is empty) loads as a session and
// as a policy: this crashed every reader with SIGSEGV.
TEST(CheckpointRead, ASessionSavedBeforeAnyEpisodeEndedLoads) {
  const Demonstrations demos = pointMassDemos();
  PointMassEnv env(2, 5, 200);  // 200-step episodes: one 16-step iteration finishes none
  Trainer trainer(smallGail(), env, &demos, 11);
  const IterationStats stats = trainer.iterate();
  ASSERT_EQ(stats.episodes, 0);
  Checkpoint ck;
  trainer.save(ck);
  ASSERT_EQ(ck.get("finished_returns", -1).size(), 0);
  const std::string path = tempPath("early.ck");
  ck.write(path);
  const PolicySnapshot snap = readPolicy(Checkpoint::read(path));
  EXPECT_EQ(snap.policy.net().params(), trainer.policy().net().params());
  PointMassEnv env2(2, 5, 200);
  Trainer resumed(smallGail(), env2, &demos, 99);
  resumed.load(Checkpoint::read(path));
  EXPECT_EQ(resumed.envSteps(), trainer.envSteps());
  EXPECT_EQ(resumed.iterate().env_steps, trainer.iterate().env_steps);
  std::remove(path.c_str());
}

// Hostile values under a valid checksum are refused on load, naming the file and the entry.
TEST(CheckpointRead, HostileValuesAreRefusedNamingTheEntry) {
  const Demonstrations demos = pointMassDemos();
  PointMassEnv env(2, 5, 200);
  Trainer trainer(smallGail(), env, &demos, 11);
  Checkpoint good;
  trainer.save(good);
  const std::string path = tempPath("hostile.ck");
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  auto expectRefused = [&](const std::function<void(Checkpoint&)>& spoil, const std::string& message) {
    Checkpoint ck = good;
    spoil(ck);
    ck.write(path);
    try {
      loadEverything(path, demos);
      ADD_FAILURE() << "loaded, expected: " << message;
    } catch (const CheckpointError& e) {
      EXPECT_NE(std::string(e.what()).find(path + ": entry '"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    }
  };
  Eigen::VectorXd weights = good.get("policy", -1);
  weights[7] = nan;
  expectRefused([&](Checkpoint& ck) { ck.put("policy", weights); },
                "'policy' holds a non-finite value (nan at index 7)");
  expectRefused([&](Checkpoint& ck) { ck.putDouble("obs_norm.clip", nan); }, "'obs_norm.clip' holds a non-finite");
  expectRefused([&](Checkpoint& ck) { ck.putDouble("obs_norm.clip", 0); }, "'obs_norm.clip' is 0.000000, expected > 0");
  expectRefused([&](Checkpoint& ck) { ck.putDouble("obs_norm.count", -3); },
                "'obs_norm.count' is -3.000000, expected >= 0");
  expectRefused([&](Checkpoint& ck) { ck.put("obs_norm.m2", -good.get("obs_norm.m2", 2) - Eigen::VectorXd::Ones(2)); },
                "'obs_norm.m2' holds a negative sum of squares");
  expectRefused([&](Checkpoint& ck) { ck.putDouble("disc_opt.lr", inf); },
                "'disc_opt.lr' holds a non-finite value (inf");
  expectRefused([&](Checkpoint& ck) { ck.putInt("iteration", -1); }, "'iteration' is -1, expected a count >= 0");
  Eigen::VectorXd huge(4);
  huge << 2, 65536, 65536, 1;
  expectRefused([&](Checkpoint& ck) { ck.put("policy.sizes", huge); },
                "'policy' has 34 values, its layer sizes (policy.sizes) need");
  huge[1] = 1e300;
  expectRefused([&](Checkpoint& ck) { ck.put("policy.sizes", huge); }, "'policy.sizes' size 1 is");
  Eigen::VectorXd order = good.get("bc.train_order", -1);
  order[0] = 1e300;
  expectRefused([&](Checkpoint& ck) { ck.put("bc.train_order", order); }, "not a column of this run's 30");
  std::remove(path.c_str());
}

// Structure-aware fuzzing of a real trainer checkpoint: 3000 mutations, each resealed with a valid
// checksum. Every one must load or end in a CheckpointError; a crash or another exception fails.
TEST(CheckpointRead, FuzzedStructureEndsInATypedError) {
  const Demonstrations demos = pointMassDemos();
  PointMassEnv env(2, 5, 200);
  Trainer trainer(smallGail(), env, &demos, 11);
  trainer.iterate();
  Checkpoint ck;
  trainer.save(ck);
  const std::string path = tempPath("fuzz.ck");
  ck.write(path);
  const std::string original = readAll(path);
  const std::vector<EntryLayout> entries = layout(original);
  ASSERT_GT(entries.size(), 20u);
  ASSERT_EQ(entries.back().end, original.size() - 8);

  Rng rng(2024);
  auto pick = [&](uint64_t n) { return uint64_t(rng.uniform() * double(n)) % n; };
  auto put = [](std::string& b, size_t at, auto value) {
    if (at + sizeof value <= b.size()) std::memcpy(&b[at], &value, sizeof value);
  };
  const uint64_t lengths[] = {0, 1, 7, 8, 1u << 20, uint64_t(1) << 61, ~uint64_t(0), ~uint64_t(0) / 8 + 1};
  const double values[] = {std::numeric_limits<double>::quiet_NaN(),
                           std::numeric_limits<double>::infinity(),
                           -1.0,
                           0.0,
                           1e300,
                           -1e300,
                           65537.0,
                           0.5};
  int loaded = 0, refused = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    std::string b = original;
    const EntryLayout& e = entries[pick(entries.size())];
    switch (pick(9)) {
      case 0:
        put(b, 12, uint32_t(pick(2 * entries.size() + 2)));
        break;  // entry count
      case 1:
        put(b, e.name_len, uint32_t(pick(4) == 0 ? ~0u : pick(64)));
        break;  // name length
      case 2:
        b[e.kind] = char(pick(256));
        break;  // kind
      case 3:
        put(b, e.length, lengths[pick(8)]);
        break;  // length
      case 4:
        put(b, e.length, uint64_t(int64_t((e.end - e.payload)) + int64_t(pick(5)) - 2));
        break;
      case 5:  // a payload value
        if (e.end - e.payload >= 8) put(b, e.payload + 8 * pick((e.end - e.payload) / 8), values[pick(8)]);
        break;
      case 6:
        b.erase(e.payload + pick(e.end - e.payload + 1), pick(16) + 1);
        break;  // cut bytes
      case 7:
        b.erase(e.name_len, e.end - e.name_len);
        break;  // drop an entry
      case 8:
        b.insert(e.end, original, e.name_len, e.end - e.name_len);
        break;  // repeat an entry
    }
    writeAll(path, resealed(b));
    try {
      loadEverything(path, demos);
      ++loaded;
    } catch (const CheckpointError&) {
      ++refused;
    }
  }
  // Most mutations break the file; a few leave it loadable (a changed payload value, say).
  std::printf("fuzzed checkpoints: %d refused, %d loaded\n", refused, loaded);
  EXPECT_EQ(loaded + refused, 3000);
  EXPECT_GT(refused, 2000);
  EXPECT_GT(loaded, 10);
  std::remove(path.c_str());
}
