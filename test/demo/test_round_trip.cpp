// Writing and reading demonstration bags: a real hopper recording survives both formats and every
// compression bit for bit; the bag layout is the documented one; DemonstrationSet messages too.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "demo_test_util.h"
#include "gail_vr/demo/conversions.h"
#include "gail_vr/demo/episode_assembler.h"
#include "gail_vr/demo/summary.h"

using namespace gail_vr;
using namespace gail_vr::demo_test;

namespace {

// Small actions keep the hopper up until the 40-step limit; amplitude 1 makes it fall.
const std::vector<double> kAmplitudes = {0.1, 1.0, 0.1};

const std::vector<RecordedEpisode>& hopperEpisodes() {
  static const std::vector<RecordedEpisode> episodes = recordHopper(kAmplitudes, 40);
  return episodes;
}

void expectSameData(const std::vector<RecordedEpisode>& episodes, const LoadedDemonstrations& d, bool with_returns) {
  ASSERT_EQ(d.set.trajectories.size(), episodes.size());
  ASSERT_EQ(d.set.obsDim(), 11);
  ASSERT_EQ(d.set.actDim(), 3);
  Eigen::Index total = 0;
  for (size_t k = 0; k < episodes.size(); ++k) {
    const Trajectory& t = d.set.trajectories[k];
    const RecordedEpisode& ep = episodes[k];
    EXPECT_EQ(t.start, total) << k;
    ASSERT_EQ(t.length, ep.obs.cols()) << k;
    EXPECT_TRUE(bitwiseEqual(d.set.obs.middleCols(t.start, t.length), ep.obs)) << "observations of episode " << k;
    EXPECT_TRUE(bitwiseEqual(d.set.actions.middleCols(t.start, t.length), ep.actions)) << "actions of episode " << k;
    if (with_returns) {
      const double sum = ep.sum();
      EXPECT_EQ(std::memcmp(&t.true_return, &sum, sizeof(double)), 0) << t.true_return << " vs " << sum;
      EXPECT_EQ(d.summary.returns[k], sum);
    } else {
      EXPECT_TRUE(std::isnan(t.true_return)) << k;
    }
    EXPECT_EQ(d.summary.lengths[k], ep.obs.cols());
    total += t.length;
  }
  EXPECT_EQ(d.set.size(), total);
  EXPECT_EQ(d.summary.num_pairs, total);
  EXPECT_EQ(d.summary.num_trajectories, int64_t(episodes.size()));
  EXPECT_EQ(d.summary.obs_dim, 11);
  EXPECT_EQ(d.summary.act_dim, 3);
}

}  // namespace

TEST(DemoRoundTrip, TheFixtureHasTruncatedAndTerminatedEpisodes) {
  const auto& eps = hopperEpisodes();
  ASSERT_EQ(eps.size(), 3u);
  EXPECT_TRUE(eps[0].truncated && !eps[0].terminated);
  EXPECT_EQ(eps[0].obs.cols(), 40);
  EXPECT_TRUE(eps[1].terminated) << "amplitude 1 should make the hopper fall within 40 steps";
  EXPECT_LT(eps[1].obs.cols(), 40);
  EXPECT_TRUE(eps[2].truncated && !eps[2].terminated);
  EXPECT_EQ(eps[2].obs.cols(), 40);
}

TEST(DemoRoundTrip, NativeIsBitExactForEveryCompression) {
  for (BagCompression c : {BagCompression::kLz4, BagCompression::kBz2, BagCompression::kNone}) {
    SCOPED_TRACE(bagCompressionName(c));
    const std::string path = tempPath(bagCompressionName(c) + ".bag");
    DemonstrationWriterOptions w;
    w.compression = c;
    writeEpisodes(hopperEpisodes(), path, w);
    const LoadedDemonstrations d = readDemonstrations(nativeOptions(path));
    expectSameData(hopperEpisodes(), d, true);
    EXPECT_EQ(d.summary.num_terminated, 1);
    EXPECT_EQ(d.summary.num_truncated, 2);
    ASSERT_EQ(d.set.trajectories.size(), 3u);  // each episode's end, for absorbing states
    EXPECT_EQ(d.set.trajectories[0].end, EpisodeEnd::Truncated);
    EXPECT_EQ(d.set.trajectories[1].end, EpisodeEnd::Terminated);
    EXPECT_EQ(d.set.trajectories[2].end, EpisodeEnd::Truncated);
    EXPECT_TRUE(d.summary.has_info);
    EXPECT_EQ(d.summary.task, "hopper");
    EXPECT_EQ(d.summary.policy, "scripted");
    EXPECT_EQ(d.summary.seed, 7u);
    // transitions + the info message
    EXPECT_EQ(d.summary.num_messages, d.summary.num_pairs + 1);
  }
}

TEST(DemoRoundTrip, JointStateIsBitExactAndHasNoReturns) {
  for (BagCompression c : {BagCompression::kLz4, BagCompression::kBz2}) {
    SCOPED_TRACE(bagCompressionName(c));
    const std::string path = tempPath(bagCompressionName(c) + ".bag");
    DemonstrationWriterOptions w;
    w.format = BagFormat::kJointState;
    w.compression = c;
    writeEpisodes(hopperEpisodes(), path, w);
    const LoadedDemonstrations d = readDemonstrations(jointStateOptions(path));
    expectSameData(hopperEpisodes(), d, false);
    EXPECT_EQ(d.summary.task, "hopper");  // from the info message
    EXPECT_EQ(d.summary.num_messages, 2 * d.summary.num_pairs + 1);
    EXPECT_NE(formatSummary(d.summary).find("n/a (the joint_state format has no reward)"), std::string::npos);
    for (const Trajectory& t : d.set.trajectories) EXPECT_EQ(t.end, EpisodeEnd::Unknown);  // no episode ends
  }
}

TEST(DemoRoundTrip, BagLayoutIsTheDocumentedOne) {
  const std::string path = tempPath("native.bag");
  writeEpisodes(hopperEpisodes(), path, {});
  rosbag::Bag bag(path, rosbag::bagmode::Read);
  rosbag::View view(bag, rosbag::TopicQuery("/expert/transition"));
  std::vector<gail_vr::Transition> msgs;
  for (const rosbag::MessageInstance& m : view) {
    auto t = m.instantiate<gail_vr::Transition>();
    ASSERT_TRUE(t);
    EXPECT_EQ(t->header.stamp, m.getTime());  // bag time = header.stamp
    msgs.push_back(*t);
  }
  const auto& eps = hopperEpisodes();
  ASSERT_EQ(msgs.size(), size_t(eps[0].obs.cols() + eps[1].obs.cols() + eps[2].obs.cols()));
  EXPECT_EQ(msgs[0].header.stamp, ros::Time(1.0));  // start_time
  const double dt = 0.008;                          // hopper: 4 x 0.002 s
  EXPECT_NEAR((msgs[1].header.stamp - msgs[0].header.stamp).toSec(), dt, 1e-9);
  const size_t first_of_1 = size_t(eps[0].obs.cols());
  EXPECT_EQ(msgs[first_of_1].episode, 1u);
  EXPECT_EQ(msgs[first_of_1].step, 0u);
  EXPECT_TRUE(msgs[first_of_1 - 1].truncated);
  EXPECT_NEAR((msgs[first_of_1].header.stamp - msgs[first_of_1 - 1].header.stamp).toSec(), 1.0, 1e-9);  // the gap
  rosbag::View info_view(bag, rosbag::TopicQuery("/expert/info"));
  ASSERT_EQ(info_view.size(), 1u);
  auto info = info_view.begin()->instantiate<gail_vr::DemonstrationInfo>();
  ASSERT_TRUE(info);
  EXPECT_EQ(info->num_episodes, 3u);
  EXPECT_EQ(info->obs_dim, 11u);
  EXPECT_EQ(info->act_dim, 3u);
  ASSERT_EQ(info->episode_lengths.size(), 3u);
  EXPECT_EQ(info->episode_lengths[1], uint32_t(eps[1].obs.cols()));
  EXPECT_EQ(info->episode_returns[1], eps[1].sum());
  const auto& header = *info_view.begin()->getConnectionHeader();
  EXPECT_EQ(header.at("latching"), "1");

  const std::string js_path = tempPath("joint_state.bag");
  DemonstrationWriterOptions w;
  w.format = BagFormat::kJointState;
  writeEpisodes(hopperEpisodes(), js_path, w);
  rosbag::Bag js_bag(js_path, rosbag::bagmode::Read);
  rosbag::View states(js_bag, rosbag::TopicQuery("/joint_states"));
  ASSERT_EQ(states.size(), msgs.size());
  auto first = states.begin()->instantiate<sensor_msgs::JointState>();
  ASSERT_TRUE(first);
  ASSERT_EQ(first->name.size(), 11u);
  EXPECT_EQ(first->name[0], "obs_0");
  EXPECT_EQ(first->name[10], "obs_10");
  EXPECT_TRUE(first->velocity.empty());
  EXPECT_TRUE(first->effort.empty());
  EXPECT_EQ(first->header.stamp, ros::Time(1.0));
  rosbag::View actions(js_bag, rosbag::TopicQuery("/expert/action"));
  ASSERT_EQ(actions.size(), msgs.size());
  auto a0 = actions.begin()->instantiate<std_msgs::Float64MultiArray>();
  ASSERT_TRUE(a0);
  EXPECT_EQ(actions.begin()->getTime(), ros::Time(1.0));
  ASSERT_EQ(a0->data.size(), 3u);
  ASSERT_EQ(a0->layout.dim.size(), 1u);
  EXPECT_EQ(a0->layout.dim[0].size, 3u);
}

TEST(DemoRoundTrip, RobotJointStatesCarryPositionThenVelocityBitExact) {
  // A robot's layout: name = its joints, the observation = position then velocity (here the
  // hopper's first 10 observation entries stand for 5 joints).
  std::vector<RecordedEpisode> episodes = hopperEpisodes();
  for (RecordedEpisode& ep : episodes) ep.obs = Eigen::MatrixXd(ep.obs.topRows(10));
  const std::vector<std::string> joints = {"j0", "j1", "j2", "j3", "j4"};
  const std::string path = tempPath("robot.bag");
  DemonstrationWriterOptions w;
  w.format = BagFormat::kJointState;
  w.joint_names = joints;
  writeEpisodes(episodes, path, w);

  rosbag::Bag bag(path, rosbag::bagmode::Read);
  rosbag::View states(bag, rosbag::TopicQuery("/joint_states"));
  auto first = states.begin()->instantiate<sensor_msgs::JointState>();
  ASSERT_TRUE(first);
  EXPECT_EQ(first->name, joints);
  ASSERT_EQ(first->position.size(), 5u);
  ASSERT_EQ(first->velocity.size(), 5u);
  EXPECT_EQ(first->position[4], episodes[0].obs(4, 0));
  EXPECT_EQ(first->velocity[0], episodes[0].obs(5, 0));

  BagReadOptions r = jointStateOptions(path);
  const LoadedDemonstrations d = readDemonstrations(r);
  ASSERT_EQ(d.set.obsDim(), 10);
  ASSERT_EQ(d.set.trajectories.size(), episodes.size());
  for (size_t k = 0; k < episodes.size(); ++k) {
    const Trajectory& t = d.set.trajectories[k];
    EXPECT_TRUE(bitwiseEqual(d.set.obs.middleCols(t.start, t.length), episodes[k].obs)) << k;
    EXPECT_TRUE(bitwiseEqual(d.set.actions.middleCols(t.start, t.length), episodes[k].actions)) << k;
  }

  DemonstrationWriterOptions odd = w;  // 11 values are no position + velocity pair
  EXPECT_THROW(DemonstrationWriter(tempPath("odd.bag"), 11, 3, odd), DemonstrationError);
}

TEST(DemoRoundTrip, SeveralFilesAreAppendedInOrder) {
  const std::string a = tempPath("a.bag"), b = tempPath("b.bag");
  writeEpisodes(hopperEpisodes(), a, {});
  const std::vector<RecordedEpisode> other = recordHopper({0.05, 0.05}, 25, 11);
  writeEpisodes(other, b, {});
  BagReadOptions o = nativeOptions(a);
  o.bags.push_back(b);
  const LoadedDemonstrations d = readDemonstrations(o);
  ASSERT_EQ(d.set.trajectories.size(), 5u);
  ASSERT_EQ(d.summary.sources, (std::vector<std::string>{a, b}));
  const Trajectory& t3 = d.set.trajectories[3];
  EXPECT_EQ(t3.length, 25);
  EXPECT_TRUE(bitwiseEqual(d.set.obs.middleCols(t3.start, t3.length), other[0].obs));
  EXPECT_EQ(t3.true_return, other[0].sum());
}

TEST(DemoRoundTrip, JointStatePairsWithinToleranceAndSplitsOnGaps) {
  JointStateStream s = goodJointStates(3, 4);
  // Jitter of the action times within the default 1 ms tolerance.
  for (size_t i = 0; i < s.action_times.size(); ++i) s.action_times[i] += ros::Duration(0, (i % 2 ? 900000 : -700000));
  const std::string path = tempPath("jitter.bag");
  writeJointStates(path, s);
  const LoadedDemonstrations d = readDemonstrations(jointStateOptions(path));
  ASSERT_EQ(d.set.trajectories.size(), 3u);
  EXPECT_EQ(d.set.size(), 12);
  EXPECT_EQ(d.set.obs(2, 5), s.states[5].position[2]);
  EXPECT_EQ(d.set.actions(1, 11), s.actions[11].data[1]);
  EXPECT_FALSE(d.summary.has_info);
  EXPECT_EQ(d.summary.task, "");
  // A gap threshold above the 1 s gaps makes it one episode.
  BagReadOptions o = jointStateOptions(path);
  o.episode_gap = 2.0;
  EXPECT_EQ(readDemonstrations(o).set.trajectories.size(), 1u);
}

// Live joint_state input: the messages in arrival order (each state, then its action) make the
// episodes the file reader makes of the same stream written to a bag, bit for bit; a bad message
// is refused naming the source, and the ones before it are kept.
TEST(DemoRoundTrip, JointStateAssemblerInArrivalOrderEqualsTheBag) {
  JointStateStream s = goodJointStates(3, 4);
  const std::string path = tempPath("arrival.bag");
  writeJointStates(path, s);
  const LoadedDemonstrations from_bag = readDemonstrations(jointStateOptions(path));
  const BagReadOptions o = jointStateOptions(path);
  JointStateAssembler live("live", o.topics.joint_states, o.topics.action, DemoDim{}, DemoDim{}, o.pair_tolerance,
                           o.episode_gap);
  for (size_t i = 0; i < s.states.size(); ++i) {
    live.addState(s.states[i], s.state_times[i], int64_t(i));
    live.addAction(s.actions[i], s.action_times[i], int64_t(i));
  }
  const std::vector<AssembledEpisode> episodes = live.episodes();
  ASSERT_EQ(episodes.size(), from_bag.set.trajectories.size());
  const LoadedDemonstrations d = toDemonstrations(episodes, live.obsDim().value, live.actDim().value, {});
  EXPECT_TRUE(d.set.obs == from_bag.set.obs);
  EXPECT_TRUE(d.set.actions == from_bag.set.actions);

  sensor_msgs::JointState bad = s.states[0];
  bad.name[1] = "elbow";
  try {
    live.addState(bad, s.state_times[0], 12);
    FAIL() << "a renamed joint was accepted";
  } catch (const DemonstrationError& e) {
    EXPECT_NE(std::string(e.what()).find("live: topic /joint_states, message 12: at t = 1.000000000 s"),
              std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("name[1] is 'elbow', expected 'obs_1'"), std::string::npos) << e.what();
  }
  EXPECT_EQ(live.episodes().size(), episodes.size());  // nothing of the refused message was kept
}

TEST(DemoRoundTrip, SelectTrajectories) {
  const std::string path = tempPath("select.bag");
  writeEpisodes(hopperEpisodes(), path, {});
  const LoadedDemonstrations d = readDemonstrations(nativeOptions(path));
  Rng rng(1);
  const Demonstrations two = selectTrajectories(d, 2, 4, rng);
  ASSERT_EQ(two.trajectories.size(), 2u);
  EXPECT_EQ(two.trajectories[0].length, 10);  // 40 pairs, every 4th
  EXPECT_EQ(two.trajectories[1].true_return, d.set.trajectories[1].true_return);
  // Every pair of a read episode but its last has its successor, the next recorded observation;
  // a subsampled pair keeps its own successor (not the next kept pair).
  ASSERT_EQ(d.set.next_obs.cols(), d.set.size());
  ASSERT_EQ(d.set.has_next.size(), size_t(d.set.size()));
  EXPECT_EQ(d.set.numWithNext(), d.set.size() - 3);  // 3 episodes
  EXPECT_EQ(d.set.has_next[39], 0);
  EXPECT_TRUE(bitwiseEqual(d.set.next_obs.col(5), d.set.obs.col(6)));
  ASSERT_EQ(two.has_next.size(), size_t(two.size()));
  for (Eigen::Index j = 0; j < two.size(); ++j) {
    const Eigen::Index k = d.set.size();  // the source column of pair j: the one with the same obs
    Eigen::Index src = -1;
    for (Eigen::Index c = 0; c < k && src < 0; ++c)
      if (bitwiseEqual(d.set.obs.col(c), two.obs.col(j))) src = c;
    ASSERT_GE(src, 0);
    EXPECT_EQ(two.has_next[size_t(j)], d.set.has_next[size_t(src)]);
    if (two.has_next[size_t(j)]) EXPECT_TRUE(bitwiseEqual(two.next_obs.col(j), d.set.obs.col(src + 1)));
  }
}

TEST(DemoRoundTrip, DemonstrationSetMessageIsBitExact) {
  const std::string path = tempPath("msg.bag");
  writeEpisodes(hopperEpisodes(), path, {});
  const LoadedDemonstrations d = readDemonstrations(nativeOptions(path));
  gail_vr::DemonstrationSet msg;
  demonstrationsToMsg(d.set, "hopper", path, msg);
  EXPECT_EQ(msg.obs_dim, 11u);
  EXPECT_EQ(msg.observations.size(), size_t(11 * d.set.size()));
  // Row-major: pair 1's first value follows pair 0's obs_dim values.
  EXPECT_EQ(msg.observations[11], d.set.obs(0, 1));
  EXPECT_EQ(msg.actions[3 * 5 + 2], d.set.actions(2, 5));
  EXPECT_EQ(msg.trajectory_starts, (std::vector<uint32_t>{0, 40, uint32_t(40 + hopperEpisodes()[1].obs.cols())}));
  EXPECT_EQ(msg.next_observations.size(), msg.observations.size());
  EXPECT_EQ(msg.next_observations[0], d.set.obs(0, 1));
  EXPECT_EQ(msg.has_next[39], 0);
  const Demonstrations back = demonstrationsFromMsg(msg, "/demo_node/dataset");
  EXPECT_TRUE(bitwiseEqual(back.obs, d.set.obs));
  EXPECT_TRUE(bitwiseEqual(back.actions, d.set.actions));
  EXPECT_TRUE(bitwiseEqual(back.next_obs, d.set.next_obs));
  EXPECT_EQ(back.has_next, d.set.has_next);
  ASSERT_EQ(back.trajectories.size(), 3u);
  for (size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(back.trajectories[k].start, d.set.trajectories[k].start);
    EXPECT_EQ(back.trajectories[k].length, d.set.trajectories[k].length);
    EXPECT_EQ(back.trajectories[k].true_return, d.set.trajectories[k].true_return);
    EXPECT_EQ(back.trajectories[k].end, d.set.trajectories[k].end);
  }
  EXPECT_EQ(msg.trajectory_ends, (std::vector<uint8_t>{2, 1, 2}));  // truncated, terminated, truncated
  // A selection's subsample travels with it; a message that states none (0) means whole episodes.
  Rng rng(1);
  gail_vr::DemonstrationSet selected;
  demonstrationsToMsg(d.set.select(2, 20, rng), "hopper", path, selected);
  EXPECT_EQ(selected.subsample, 20u);
  EXPECT_EQ(demonstrationsFromMsg(selected, "").subsample, 20);
  selected.subsample = 0;
  EXPECT_EQ(demonstrationsFromMsg(selected, "").subsample, 1);
  // A source that cannot tell the ends (no trajectory_ends) gives unknown ends.
  msg.trajectory_ends.clear();
  EXPECT_EQ(demonstrationsFromMsg(msg, "").trajectories[1].end, EpisodeEnd::Unknown);
  // NaN returns (joint_state data) pass through.
  msg.trajectory_returns[1] = std::nan("");
  EXPECT_TRUE(std::isnan(demonstrationsFromMsg(msg, "").trajectories[1].true_return));
}

TEST(DemoRoundTrip, SummaryHasOneLinePerField) {
  const std::string path = tempPath("summary.bag");
  writeEpisodes(hopperEpisodes(), path, {});
  const std::string s = formatSummary(readDemonstrations(nativeOptions(path)).summary);
  EXPECT_EQ(std::count(s.begin(), s.end(), '\n'), 10) << s;
  EXPECT_NE(s.find("sources:       " + path + "\n"), std::string::npos) << s;
  EXPECT_NE(s.find("trajectories:  3 (1 terminated, 2 truncated)\n"), std::string::npos) << s;
  EXPECT_NE(s.find("obs_dim:       11\n"), std::string::npos) << s;
  EXPECT_NE(s.find("act_dim:       3\n"), std::string::npos) << s;
  EXPECT_NE(s.find("task:          hopper\n"), std::string::npos) << s;
  EXPECT_NE(s.find("return:        mean "), std::string::npos) << s;
}

TEST(DemoRoundTrip, WriterRenamesOnCloseAndLeavesPartialOtherwise) {
  const std::string path = tempPath("partial.bag");
  std::remove(path.c_str());
  std::remove((path + ".partial").c_str());
  {
    DemonstrationWriter w(path, 2, 1);
    w.write(Eigen::Vector2d(1, 2), Eigen::VectorXd::Constant(1, 0.5), 1.0, false, true, 0.0);
    w.write(Eigen::Vector2d(1, 2), Eigen::VectorXd::Constant(1, 0.5), 1.0, false, false, 0.0);
    EXPECT_EQ(fileSize(path), 0u);
  }  // destroyed without close(): an unfinished episode in <path>.partial
  EXPECT_EQ(fileSize(path), 0u);
  EXPECT_GT(fileSize(path + ".partial"), 0u);
  try {
    readDemonstrations(nativeOptions(path + ".partial"));
    FAIL() << "expected a truncated bag";
  } catch (const DemonstrationError& e) {
    EXPECT_NE(std::string(e.what()).find("truncated bag"), std::string::npos) << e.what();
  }
}
