// Every kind of bad demonstration input gets a DemonstrationError whose message names the file,
// the topic and the message index where they apply, and the expected against the actual value.
#include <gtest/gtest.h>
#include <std_msgs/String.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>

#include "demo_test_util.h"
#include "gail_vr/core/rng.h"
#include "gail_vr/demo/conversions.h"
#include "gail_vr/demo/episode_assembler.h"
#include "gail_vr/demo/serialized_lengths.h"

using namespace gail_vr;
using namespace gail_vr::demo_test;

namespace {

const std::string kTransition = "/expert/transition";

// Reads and returns the error; fails the test if there is none or it is another exception.
DemonstrationError readError(const BagReadOptions& o) {
  try {
    readDemonstrations(o);
  } catch (const DemonstrationError& e) {
    return e;
  } catch (const std::exception& e) {
    ADD_FAILURE() << "expected a DemonstrationError, got: " << e.what();
    return DemonstrationError("", "", -1, "");
  }
  ADD_FAILURE() << "expected a DemonstrationError, the read succeeded";
  return DemonstrationError("", "", -1, "");
}

// The message contains every fragment (and the file name always).
void expectMentions(const DemonstrationError& e, const std::string& file, const std::vector<std::string>& fragments) {
  const std::string what = e.what();
  EXPECT_NE(what.find(file), std::string::npos) << "no file name in: " << what;
  for (const std::string& f : fragments) EXPECT_NE(what.find(f), std::string::npos) << "no '" << f << "' in: " << what;
}

DemonstrationError nativeError(const std::vector<gail_vr::Transition>& msgs, std::string& path) {
  path = tempPath("bad.bag");
  writeTransitions(path, msgs);
  return readError(nativeOptions(path));
}

}  // namespace

TEST(DemoBadInput, GoodTransitionsAreAccepted) {
  const std::string path = tempPath("good.bag");
  writeTransitions(path, goodTransitions());
  const LoadedDemonstrations d = readDemonstrations(nativeOptions(path));
  EXPECT_EQ(d.set.trajectories.size(), 2u);
  EXPECT_EQ(d.set.size(), 10);
  EXPECT_EQ(d.set.trajectories[0].true_return, 1.0 + 1.25 + 1.5 + 1.75 + 2.0);
}

TEST(DemoBadInput, InfoAtTheStartOrTheEndIsAccepted) {
  for (const bool at_start : {true, false}) {
    const std::string path = tempPath(at_start ? "start.bag" : "end.bag");
    const auto msgs = goodTransitions(2, 5);
    {
      rosbag::Bag bag(path, rosbag::bagmode::Write);
      gail_vr::DemonstrationInfo info;
      info.task = "point";
      info.obs_dim = 4;
      info.act_dim = 2;
      info.num_episodes = 2;
      info.episode_lengths = {5, 5};
      info.episode_returns = {7.5, 7.5};
      if (at_start) bag.write("/expert/info", msgs.front().header.stamp, info);
      for (const auto& m : msgs) bag.write(kTransition, m.header.stamp, m);
      if (!at_start) bag.write("/expert/info", msgs.back().header.stamp, info);
    }
    const LoadedDemonstrations d = readDemonstrations(nativeOptions(path));
    EXPECT_EQ(d.summary.task, "point");
    EXPECT_EQ(d.set.trajectories.size(), 2u);
  }
}

TEST(DemoBadInput, MissingFile) {
  const std::string path = tempPath("does_not_exist.bag");
  const DemonstrationError e = readError(nativeOptions(path));
  expectMentions(e, path, {"No such file"});
  EXPECT_EQ(e.file(), path);
}

// The serialized bytes of one Transition, and the offset of its observation's length prefix.
std::vector<uint8_t> serialize(const gail_vr::Transition& m, size_t& obs_length_at) {
  std::vector<uint8_t> raw(ros::serialization::serializationLength(m));
  ros::serialization::OStream out(raw.data(), uint32_t(raw.size()));
  ros::serialization::serialize(out, m);
  obs_length_at = 4 + 8 + 4 + m.header.frame_id.size() + 4 + 4;  // header (seq, stamp, frame_id), episode, step
  return raw;
}

TEST(DemoBadInput, LengthsAreCheckedAgainstTheMessageSize) {
  const gail_vr::Transition m = goodTransitions().front();
  size_t at;
  std::vector<uint8_t> raw = serialize(m, at);
  const SerializedLengthCheck check(ros::message_traits::definition<gail_vr::Transition>());
  EXPECT_EQ(check.check(raw.data(), raw.size()), "");
  uint32_t claimed;
  std::memcpy(&claimed, raw.data() + at, 4);
  ASSERT_EQ(claimed, m.observation.size());
  const uint32_t huge = 0xffffffffu;
  std::memcpy(raw.data() + at, &huge, 4);
  const size_t remain = raw.size() - at - 4;
  EXPECT_EQ(check.check(raw.data(), raw.size()),
            "field observation claims 4294967295 float64 values (34359738360 "
            "bytes), " +
                std::to_string(remain) + " bytes remain");
  std::memcpy(raw.data() + at, &claimed, 4);
  raw.push_back(0);
  EXPECT_EQ(check.check(raw.data(), raw.size()), "field message 1 bytes after the last field");
  EXPECT_EQ(check.check(raw.data(), 10), "field stamp claims 1 time values (8 bytes), 6 bytes remain");
}

// In a bag: the claim is refused as a DemonstrationError at its message, before roscpp's
// deserializer would allocate 32 GB for it.
TEST(DemoBadInput, HugeLengthInABagIsRefusedNamingTheMessage) {
  const std::vector<gail_vr::Transition> msgs = goodTransitions();
  const std::string path = tempPath("huge.bag");
  writeTransitions(path, msgs);
  std::ifstream in(path, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  size_t at;
  const std::vector<uint8_t> raw = serialize(msgs[3], at);
  const size_t where = bytes.find(std::string(raw.begin(), raw.end()));
  ASSERT_NE(where, std::string::npos) << "message 3 not found in the (uncompressed) bag";
  bytes.replace(where + at, 4, std::string(4, '\xff'));
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
  expectMentions(readError(nativeOptions(path)), path,
                 {"/expert/transition", "message 3", "corrupt message: field observation claims 4294967295"});
}

// 2000 seeded single-byte flips of a small bag: every read ends in a DemonstrationError
// or succeeds with the same episodes and pairs (rosbag keeps no checksum: a flipped value byte
// reads as another value), never another exception, a crash or a large allocation.
TEST(DemoBadInput, ByteFlipFuzzEndsInDemonstrationErrorsOnly) {
  const std::string good = tempPath("fuzz_good.bag"), path = tempPath("fuzz.bag");
  writeTransitions(good, goodTransitions());
  std::ifstream in(good, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const LoadedDemonstrations reference = readDemonstrations(nativeOptions(good));
  Rng rng(2026);
  int refused = 0, read = 0;
  for (int k = 0; k < 2000; ++k) {
    std::string bad = bytes;
    bad[rng.below(bad.size())] ^= char(1 + rng.below(255));
    std::ofstream(path, std::ios::binary | std::ios::trunc) << bad;
    try {
      const LoadedDemonstrations d = readDemonstrations(nativeOptions(path));
      ++read;
      EXPECT_EQ(d.set.trajectories.size(), reference.set.trajectories.size()) << "mutation " << k;
      EXPECT_EQ(d.set.size(), reference.set.size()) << "mutation " << k;
    } catch (const DemonstrationError&) {
      ++refused;
    } catch (const std::exception& e) {
      ADD_FAILURE() << "mutation " << k << ": " << e.what();
    }
  }
  struct rusage usage;
  ::getrusage(RUSAGE_SELF, &usage);
  EXPECT_LT(usage.ru_maxrss, 1 << 20) << "peak resident set above 1 GB (kB: " << usage.ru_maxrss << ")";
  EXPECT_GT(refused, 100);
  RecordProperty("refused", refused);
  RecordProperty("read", read);
}

TEST(DemoBadInput, NotABag) {
  const std::string path = tempPath("text.bag");
  std::ofstream(path) << "this is not a bag\n";
  expectMentions(readError(nativeOptions(path)), path, {"not a readable bag"});
}

TEST(DemoBadInput, FileCutInHalf) {
  const std::string good = tempPath("whole.bag");
  writeEpisodes(recordHopper({0.1, 0.1, 0.1}, 40), good, {});
  std::ifstream in(good, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_GT(bytes.size(), 1000u);
  const std::string path = tempPath("half.bag");
  std::ofstream(path, std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  const DemonstrationError e = readError(nativeOptions(path));
  expectMentions(e, path, {});
  const std::string what = e.what();
  EXPECT_TRUE(what.find("truncated") != std::string::npos || what.find("corrupt") != std::string::npos) << what;
}

TEST(DemoBadInput, UnclosedBagOfACrashedRecorder) {
  const std::string path = tempPath("crashed.bag");
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {  // the recorder: writes a few chunks' worth and dies before closing the bag
    rosbag::Bag bag(path, rosbag::bagmode::Write);
    bag.setChunkThreshold(4096);
    for (const auto& m : goodTransitions(20, 50)) bag.write(kTransition, m.header.stamp, m);
    std::_Exit(0);
  }
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_GT(fileSize(path), 4096u);
  expectMentions(readError(nativeOptions(path)), path, {"truncated or unclosed bag", "rosbag reindex"});
}

TEST(DemoBadInput, EmptyBag) {
  const std::string path = tempPath("empty.bag");
  {
    rosbag::Bag bag(path, rosbag::bagmode::Write);
    std_msgs::String s;
    s.data = "hello";
    bag.write("/chatter", ros::Time(1.0), s);
  }
  const DemonstrationError e = readError(nativeOptions(path));
  expectMentions(e, path, {kTransition, "no message", "/chatter [std_msgs/String]"});
  EXPECT_EQ(e.topic(), kTransition);
  // Also a bag without any message.
  const std::string none = tempPath("nothing.bag");
  { rosbag::Bag bag(none, rosbag::bagmode::Write); }
  expectMentions(readError(nativeOptions(none)), none, {kTransition, "no message", "no messages at all"});
}

TEST(DemoBadInput, WrongMessageTypeOnTheTopic) {
  const std::string path = tempPath("wrong_type.bag");
  {
    rosbag::Bag bag(path, rosbag::bagmode::Write);
    std_msgs::String s;
    bag.write(kTransition, ros::Time(1.0), s);
  }
  expectMentions(readError(nativeOptions(path)), path,
                 {kTransition, "message type is std_msgs/String, expected gail_vr/Transition"});
  // joint_state: a Transition where the actions should be.
  const std::string js = tempPath("wrong_action_type.bag");
  {
    JointStateStream s = goodJointStates(1, 2);
    rosbag::Bag bag(js, rosbag::bagmode::Write);
    for (size_t i = 0; i < s.states.size(); ++i) bag.write("/joint_states", s.state_times[i], s.states[i]);
    bag.write("/expert/action", ros::Time(1.0), goodTransitions(1, 1)[0]);
  }
  expectMentions(readError(jointStateOptions(js)), js,
                 {"/expert/action", "message type is gail_vr/Transition, expected std_msgs/Float64MultiArray"});
}

TEST(DemoBadInput, WrongObservationDimension) {
  auto msgs = goodTransitions();
  msgs[6].observation.pop_back();
  std::string path;
  const DemonstrationError e = nativeError(msgs, path);
  expectMentions(e, path, {kTransition, "message 6", "observation has 3 values, expected 4 (as in message 0)"});
  EXPECT_EQ(e.index(), 6);
}

TEST(DemoBadInput, WrongActionDimensionAgainstTheExpectedOne) {
  const std::string path = tempPath("dims.bag");
  writeTransitions(path, goodTransitions());
  BagReadOptions o = nativeOptions(path);
  o.act_dim = 3;
  expectMentions(readError(o), path,
                 {kTransition, "message 0", "action has 2 values, expected 3 (BagReadOptions::act_dim)"});
}

TEST(DemoBadInput, DimensionsDifferBetweenFiles) {
  const std::string a = tempPath("a.bag"), b = tempPath("b.bag");
  writeTransitions(a, goodTransitions(1, 3, 4, 2));
  writeTransitions(b, goodTransitions(1, 3, 5, 2));
  BagReadOptions o = nativeOptions(a);
  o.bags.push_back(b);
  const DemonstrationError e = readError(o);
  expectMentions(e, b, {kTransition, "message 0", "observation has 5 values, expected 4 (as in " + a + ")"});
  EXPECT_EQ(e.file(), b);
}

TEST(DemoBadInput, NaNObservation) {
  auto msgs = goodTransitions();
  msgs[3].observation[2] = std::nan("");
  std::string path;
  expectMentions(nativeError(msgs, path), path,
                 {kTransition, "message 3", "episode 0 step 3", "observation[2] is nan, expected a finite value"});
}

TEST(DemoBadInput, InfAction) {
  auto msgs = goodTransitions();
  msgs[7].action[1] = -std::numeric_limits<double>::infinity();
  std::string path;
  expectMentions(nativeError(msgs, path), path, {kTransition, "message 7", "action[1] is -inf"});
}

TEST(DemoBadInput, NaNReward) {
  auto msgs = goodTransitions();
  msgs[2].reward = std::nan("");
  std::string path;
  expectMentions(nativeError(msgs, path), path, {kTransition, "message 2", "reward is nan"});
}

TEST(DemoBadInput, TimeGoesBackwardsWithinAnEpisode) {
  auto msgs = goodTransitions();
  // The header stamp of step 3 lies before step 2's; the bag time stays in order.
  const ros::Time bag_time = msgs[3].header.stamp;
  msgs[3].header.stamp = msgs[2].header.stamp - ros::Duration(0.004);
  const std::string path = tempPath("backwards.bag");
  {
    rosbag::Bag bag(path, rosbag::bagmode::Write);
    for (size_t i = 0; i < msgs.size(); ++i) bag.write(kTransition, i == 3 ? bag_time : msgs[i].header.stamp, msgs[i]);
  }
  expectMentions(readError(nativeOptions(path)), path,
                 {kTransition, "message 3", "time goes backwards", "expected >= 1.016000000 s"});
}

TEST(DemoBadInput, StepNumberingGap) {
  auto msgs = goodTransitions();
  msgs.erase(msgs.begin() + 2);  // episode 0: steps 0, 1, 3, 4
  std::string path;
  const DemonstrationError e = nativeError(msgs, path);
  expectMentions(e, path, {kTransition, "message 2", "step numbering gap: expected step 2, got step 3"});
  EXPECT_EQ(e.index(), 2);
}

TEST(DemoBadInput, EpisodeNotStartingAtStepZero) {
  auto msgs = goodTransitions();
  msgs.erase(msgs.begin() + 5);  // episode 1 starts at step 1
  std::string path;
  expectMentions(nativeError(msgs, path), path, {kTransition, "message 5", "has step 1, expected step 0"});
}

TEST(DemoBadInput, StepAfterTheEpisodeEnded) {
  auto msgs = goodTransitions(1, 5);
  msgs[2].terminated = true;
  std::string path;
  expectMentions(nativeError(msgs, path), path,
                 {kTransition, "message 3", "already ended at step 2 (message 2, terminated)"});
}

TEST(DemoBadInput, MissingEpisode) {
  auto msgs = goodTransitions(3, 4);
  msgs.erase(msgs.begin() + 4, msgs.begin() + 8);  // episode 1
  std::string path;
  expectMentions(nativeError(msgs, path), path, {kTransition, "is 2, expected 1 (no message of episode 1)"});
}

TEST(DemoBadInput, BagEndingMidEpisodeIsATruncatedBag) {
  auto msgs = goodTransitions(2, 5);
  msgs.pop_back();  // episode 1 stops at step 3 without an end flag
  std::string path;
  const DemonstrationError e = nativeError(msgs, path);
  expectMentions(e, path, {kTransition, "message 8", "truncated bag: episode 1 stops at step 3"});
}

TEST(DemoBadInput, InfoDisagreesWithTheData) {
  const std::string path = tempPath("info.bag");
  {
    rosbag::Bag bag(path, rosbag::bagmode::Write);
    for (const auto& m : goodTransitions(2, 5)) bag.write(kTransition, m.header.stamp, m);
    gail_vr::DemonstrationInfo info;
    info.obs_dim = 4;
    info.act_dim = 2;
    info.num_episodes = 3;
    bag.write("/expert/info", ros::Time(1.0), info);
  }
  expectMentions(readError(nativeOptions(path)), path, {"/expert/info", "message 0", "num_episodes is 3, expected 2"});
}

TEST(DemoBadInput, UnpairedJointState) {
  JointStateStream s = goodJointStates(2, 5);
  s.actions.erase(s.actions.begin() + 3);
  s.action_times.erase(s.action_times.begin() + 3);
  const std::string path = tempPath("unpaired_state.bag");
  writeJointStates(path, s);
  const DemonstrationError e = readError(jointStateOptions(path));
  expectMentions(e, path,
                 {"/joint_states", "message 3", "unpaired message at t = 1.030000000 s",
                  "expected a /expert/action message within pair_tolerance = 0.001 s"});
  EXPECT_EQ(e.topic(), "/joint_states");
  EXPECT_EQ(e.index(), 3);
}

TEST(DemoBadInput, UnpairedAction) {
  JointStateStream s = goodJointStates(2, 5);
  s.action_times[6] += ros::Duration(0.002);  // 2 ms late: outside the 1 ms tolerance
  const std::string path = tempPath("unpaired_action.bag");
  writeJointStates(path, s);
  // The state at 2.060 s finds no partner first (the late action comes after it).
  expectMentions(readError(jointStateOptions(path)), path, {"/joint_states", "message 6", "unpaired"});
  // A wider tolerance accepts it.
  BagReadOptions o = jointStateOptions(path);
  o.pair_tolerance = 0.003;
  EXPECT_EQ(readDemonstrations(o).set.size(), 10);
  // An extra action at the end has no state.
  s = goodJointStates(1, 3);
  s.actions.push_back(s.actions.back());
  s.action_times.push_back(s.action_times.back() + ros::Duration(0.5));
  const std::string extra = tempPath("extra_action.bag");
  writeJointStates(extra, s);
  const DemonstrationError e = readError(jointStateOptions(extra));
  expectMentions(e, extra, {"/expert/action", "message 3", "expected a /joint_states message"});
  EXPECT_EQ(e.index(), 3);
}

TEST(DemoBadInput, JointStateWrongDimensionNamesAndFields) {
  {
    JointStateStream s = goodJointStates();
    s.states[4].position.push_back(0.0);
    s.states[4].name.push_back("obs_3");
    const std::string path = tempPath("names.bag");
    writeJointStates(path, s);
    expectMentions(readError(jointStateOptions(path)), path,
                   {"/joint_states", "message 4", "joint names differ from message 0"});
  }
  {
    JointStateStream s = goodJointStates();
    for (auto& js : s.states) js.name.clear();
    s.states[7].position.pop_back();
    const std::string path = tempPath("position.bag");
    writeJointStates(path, s);
    expectMentions(readError(jointStateOptions(path)), path,
                   {"/joint_states", "message 7", "position has 2 values, expected 3 (as in message 0)"});
  }
  {
    JointStateStream s = goodJointStates();
    s.states[1].velocity = {0, 0, 0};
    const std::string path = tempPath("velocity.bag");
    writeJointStates(path, s);
    expectMentions(readError(jointStateOptions(path)), path,
                   {"/joint_states", "message 1", "velocity has 3 values, expected none (message 0 has none)"});
  }
  {
    JointStateStream s = goodJointStates();
    for (auto& js : s.states) js.velocity = {0, 0, 0};
    s.states[6].velocity.pop_back();
    const std::string path = tempPath("velocity_size.bag");
    writeJointStates(path, s);
    expectMentions(readError(jointStateOptions(path)), path,
                   {"/joint_states", "message 6", "velocity has 2 values, expected one per position (3)"});
  }
  {
    JointStateStream s = goodJointStates();
    for (auto& js : s.states) js.velocity = {0, 0, 0};
    s.states[3].velocity[1] = std::nan("");
    const std::string path = tempPath("velocity_nan.bag");
    writeJointStates(path, s);
    expectMentions(readError(jointStateOptions(path)), path, {"/joint_states", "message 3", "velocity[1]"});
  }
  {
    JointStateStream s = goodJointStates();
    s.actions[2].data.push_back(1.0);
    const std::string path = tempPath("action_dim.bag");
    writeJointStates(path, s);
    expectMentions(readError(jointStateOptions(path)), path,
                   {"/expert/action", "message 2", "data has 3 values, expected 2 (as in message 0)"});
  }
  {
    JointStateStream s = goodJointStates();
    s.actions[8].data[0] = std::nan("");
    const std::string path = tempPath("action_nan.bag");
    writeJointStates(path, s);
    expectMentions(readError(jointStateOptions(path)), path, {"/expert/action", "message 8", "data[0] is nan"});
  }
}

TEST(DemoBadInput, JointStateTimeGoesBackwards) {
  JointStateStream s = goodJointStates(1, 5);
  s.states[3].header.stamp = s.states[2].header.stamp - ros::Duration(0.001);
  const std::string path = tempPath("js_backwards.bag");
  writeJointStates(path, s);
  expectMentions(readError(jointStateOptions(path)), path, {"/joint_states", "message 3", "time goes backwards"});
}

TEST(DemoBadInput, FewerTrajectoriesThanAsked) {
  const std::string path = tempPath("few.bag");
  writeTransitions(path, goodTransitions(2, 5));
  const LoadedDemonstrations d = readDemonstrations(nativeOptions(path));
  Rng rng(0);
  try {
    selectTrajectories(d, 5, 1, rng);
    FAIL() << "expected a DemonstrationError";
  } catch (const DemonstrationError& e) {
    expectMentions(e, path, {"asked for 5 trajectories, expected at most 2"});
  }
}

TEST(DemoBadInput, BadOptions) {
  BagReadOptions o;
  EXPECT_THROW(o.validate(), std::invalid_argument);  // no bag
  o.bags = {"x.bag"};
  o.episode_gap = 0;
  EXPECT_THROW(o.validate(), std::invalid_argument);
  EXPECT_THROW(parseBagFormat("csv"), std::invalid_argument);
  EXPECT_THROW(parseBagCompression("zstd"), std::invalid_argument);
}

TEST(DemoBadInput, WriterRefusesBadSteps) {
  const std::string path = tempPath("writer.bag");
  DemonstrationWriter w(path, 2, 1);
  const Eigen::VectorXd a = Eigen::VectorXd::Constant(1, 0.1);
  try {
    w.write(Eigen::Vector2d(0, std::nan("")), a, 0, false, false, 0);
    FAIL() << "expected a DemonstrationError";
  } catch (const DemonstrationError& e) {
    expectMentions(e, path, {kTransition, "message 0", "observation[1] is nan"});
  }
  EXPECT_THROW(w.write(Eigen::Vector3d(0, 0, 0), a, 0, false, false, 0), DemonstrationError);
  w.write(Eigen::Vector2d(0, 0), a, 0, false, false, 0.5);
  EXPECT_THROW(w.write(Eigen::Vector2d(0, 0), a, 0, false, false, 0.4), DemonstrationError);  // backwards
  EXPECT_EQ(w.numSteps(), 1);
}

TEST(DemoBadInput, DemonstrationSetMessage) {
  const std::string path = tempPath("msg.bag");
  writeTransitions(path, goodTransitions(2, 5));
  const LoadedDemonstrations d = readDemonstrations(nativeOptions(path));
  gail_vr::DemonstrationSet good;
  demonstrationsToMsg(d.set, "", path, good);
  auto expectError = [&](const gail_vr::DemonstrationSet& m, const std::string& fragment) {
    try {
      demonstrationsFromMsg(m, "/demo_node/dataset");
      ADD_FAILURE() << "expected a DemonstrationError for " << fragment;
    } catch (const DemonstrationError& e) {
      expectMentions(e, path, {"/demo_node/dataset", fragment});
    }
  };
  auto m = good;
  m.actions.pop_back();
  expectError(m, "actions has 19 values, expected pairs x act_dim = 10 x 2 = 20");
  m = good;
  m.observations.pop_back();
  expectError(m, "observations has 39 values, expected a multiple of obs_dim 4");
  m = good;
  m.trajectory_starts[1] = 4;
  expectError(m, "trajectory 1: starts at pair 4, expected 5");
  m = good;
  m.trajectory_lengths[1] = 4;
  expectError(m, "the trajectories cover 9 pairs, expected 10");
  m = good;
  m.trajectory_returns.pop_back();
  expectError(m, "have 2, 2 and 1 entries");
  m = good;
  m.observations[13] = std::numeric_limits<double>::infinity();
  expectError(m, "observations[13] (pair 3, component 1) is inf");
  m = good;
  m.obs_dim = 0;
  expectError(m, "expected both > 0");
  m = good;
  m.has_next.pop_back();
  expectError(m, "has_next has 9 flags and next_observations 40 values, expected one flag and obs_dim values per pair");
  m = good;
  m.has_next.clear();
  expectError(m, "next_observations has 40 values but has_next is empty");
  m = good;
  m.has_next[2] = 7;
  expectError(m, "has_next[2] is 7, expected 0 or 1");
  m = good;
  m.next_observations[9] = std::nan("");
  expectError(m, "next_observations[9] (pair 2, component 1) is nan");
  m = good;
  m.trajectory_ends.pop_back();
  expectError(m, "trajectory_ends has 1 entries, expected one per trajectory (2) or none");
  m = good;
  m.trajectory_ends[1] = 5;
  expectError(m, "trajectory 1: end is 5, expected 0 (unknown), 1 (terminated) or 2 (truncated)");
  // Without successors at all (both empty) the set is valid: airl refuses it, the others use it.
  m = good;
  m.has_next.clear();
  m.next_observations.clear();
  EXPECT_EQ(demonstrationsFromMsg(m, "").numWithNext(), 0);
}

// The assembler the file reader and live mode share, fed directly: a refused message leaves its
// episode as it was (the right message can follow), and dimensions fixed by a dropped episode
// still hold for the next ones.
TEST(DemoAssembler, RefusedMessagesAreNotKeptAndEpisodesAreTakenWhole) {
  TransitionAssembler a("live", "/expert/transition", DemoDim{}, DemoDim{});
  auto msg = [](uint32_t step, std::vector<double> obs, bool end) {
    gail_vr::Transition m;
    m.step = step;
    m.header.stamp = ros::Time(1.0 + step);
    m.observation = std::move(obs);
    m.action = {0.5};
    m.reward = 2.0;
    m.truncated = end;
    return m;
  };
  EXPECT_FALSE(a.add(7, msg(0, {1, 2}, false), ros::Time(1), 0));
  try {
    a.add(7, msg(1, {1, std::nan("")}, false), ros::Time(2), 1);
    FAIL() << "a NaN was kept";
  } catch (const DemonstrationError& e) {
    EXPECT_NE(std::string(e.what()).find("live: topic /expert/transition, message 1: episode 0 step 1"),
              std::string::npos)
        << e.what();
  }
  EXPECT_TRUE(a.add(7, msg(1, {3, 4}, true), ros::Time(3), 2));  // step 1 again: the refused one left no trace
  const AssembledEpisode ep = a.take(7);
  EXPECT_EQ(ep.obs, (std::vector<double>{1, 2, 3, 4}));
  EXPECT_EQ(ep.ret, 4.0);
  EXPECT_TRUE(ep.ended);
  EXPECT_TRUE(a.wholeEpisodes().empty());
  EXPECT_EQ(a.obsDim().value, 2);
  EXPECT_THROW(a.add(8, msg(0, {1, 2, 3}, false), ros::Time(4), 3), DemonstrationError);  // 3 values, 2 fixed
  EXPECT_THROW(a.add(9, msg(1, {1, 2}, false), ros::Time(4), 4), DemonstrationError);     // no step 0
}
