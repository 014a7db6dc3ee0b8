// rostest client of demo_node (test/demo_node/demo_node.test). The client writes its bags itself
// (a short real hopper recording through DemonstrationWriter, and hand-broken ones), then starts
// demo_node as a child process per case (`_param:=value` private parameters):
//   - file mode serves exactly selectTrajectories(readDemonstrations(bag)) of the same seed, bit for
//     bit, on ~get_demonstrations and the latched ~demonstrations, with a ~summary;
//   - while it loads, ~get_demonstrations says pending (a client must not take "loading" for an error);
//   - live mode (launch/replay.launch: demo_node ~live + a real `rosbag play`) is pending until
//     ~num_trajectories episodes arrived, then serves the file-mode dataset bit for bit;
//   - every kind of bad input: ok = false, an error naming the file / topic / message index,
//     "error: ..." on ~summary, nothing on ~demonstrations, and the node keeps running.
//
// Compile definitions: GAIL_VR_MODEL_DIR, GAIL_VR_SOURCE_DIR, GAIL_VR_DEMO_NODE.
#include "gail_vr/demo/demo_msgs.h"

#include <gail_vr/GetDemonstrations.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <std_msgs/String.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <limits>
#include <memory>
#include <mutex>
#include <thread>

#include "child_process.h"
#include "demo/demo_test_util.h"
#include "demo_node/dataset_compare.h"
#include "gail_vr/demo/conversions.h"
#include "gail_vr/ros/msgs.h"

#ifndef GAIL_VR_DEMO_NODE
#error "GAIL_VR_DEMO_NODE must name the demo_node binary"
#endif
#ifndef GAIL_VR_SOURCE_DIR
#error "GAIL_VR_SOURCE_DIR must name the package source"
#endif

using namespace gail_vr;
using gail_vr::test::ChildProcess;
using gail_vr::test::sameBits;
using gail_vr::test::sameDataset;
using gail_vr::test::sameSet;

namespace {

const std::string kTransition = "/expert/transition";

std::unique_ptr<test::ScratchDir> g_dir;
std::string g_good;  // 3 hopper episodes (60-step limit; some terminate), with the info message
std::vector<demo_test::RecordedEpisode> g_episodes;  // what was written to g_good
std::string g_other_sim = "/sim_other";

// File-mode parameters shared by the file and live cases.
constexpr int kNum = 3, kSubsample = 3, kSeed = 5;

double wallNow() { return ros::WallTime::now().toSec(); }
void sleepFor(double s) { std::this_thread::sleep_for(std::chrono::duration<double>(s)); }

// demo_node started by the test under its own name, with listeners on its latched topics.
class DemoNode {
public:
  // Listens on /<name>/...; starts demo_node as <name> with the parameters unless `spawn` is false
  // (the node comes from a launch file).
  DemoNode(const std::string& name, const std::vector<std::string>& params, bool spawn = true) : name_("/" + name) {
    ros::NodeHandle nh;
    set_sub_ =
        nh.subscribe<gail_vr::DemonstrationSet>(name_ + "/demonstrations", 4,
                                                boost::function<void(const gail_vr::DemonstrationSet::ConstPtr&)>(
                                                    [this](const gail_vr::DemonstrationSet::ConstPtr& m) {
                                                      std::lock_guard<std::mutex> lock(mutex_);
                                                      sets_.push_back(m);
                                                    }));
    summary_sub_ = nh.subscribe<std_msgs::String>(
        name_ + "/summary", 16,
        boost::function<void(const std_msgs::String::ConstPtr&)>([this](const std_msgs::String::ConstPtr& m) {
          std::lock_guard<std::mutex> lock(mutex_);
          summaries_.push_back(m->data);
        }));
    if (!spawn) return;
    std::vector<std::string> args{GAIL_VR_DEMO_NODE, "__name:=" + name};
    args.insert(args.end(), params.begin(), params.end());
    proc_ = std::make_unique<ChildProcess>(args, g_dir->file(name + ".log"));
  }

  const std::string& name() const { return name_; }
  std::string service() const { return name_ + "/get_demonstrations"; }
  ChildProcess& process() { return *proc_; }
  std::string describe() const { return proc_ ? proc_->describe() : name_ + " (started by a launch file)"; }

  bool waitService(double timeout) { return ros::service::waitForService(service(), ros::Duration(timeout)); }

  bool call(gail_vr::GetDemonstrations::Response& res) {
    gail_vr::GetDemonstrations srv;
    if (!ros::service::call(service(), srv)) return false;
    res = srv.response;
    return true;
  }

  // Polls until the answer is final (ok, or not pending); every answer before it must be pending.
  gail_vr::GetDemonstrations::Response waitFinal(double timeout, int* pending_answers = nullptr) {
    gail_vr::GetDemonstrations::Response res;
    const double end = wallNow() + timeout;
    int pending = 0;
    while (wallNow() < end) {
      if (!call(res)) {
        ADD_FAILURE() << service() << " does not answer\n" << describe();
        return res;
      }
      if (res.ok || !res.pending) break;
      ++pending;
      sleepFor(0.05);
    }
    EXPECT_TRUE(res.ok || !res.pending) << service() << " still pending after " << timeout
                                        << " s: " << res.error_message;
    if (pending_answers) *pending_answers = pending;
    return res;
  }

  size_t numSets() {
    std::lock_guard<std::mutex> lock(mutex_);
    return sets_.size();
  }
  gail_vr::DemonstrationSet::ConstPtr lastSet() {
    std::lock_guard<std::mutex> lock(mutex_);
    return sets_.empty() ? nullptr : sets_.back();
  }
  bool waitSet(double timeout) {
    const double end = wallNow() + timeout;
    while (numSets() == 0 && wallNow() < end) sleepFor(0.02);
    return numSets() > 0;
  }
  std::string waitSummary(double timeout) {
    const double end = wallNow() + timeout;
    for (;;) {
      {
        std::lock_guard<std::mutex> lock(mutex_);
        if (!summaries_.empty()) return summaries_.back();
      }
      if (wallNow() > end) return "";
      sleepFor(0.02);
    }
  }
  int setPublishers() const { return int(set_sub_.getNumPublishers()); }

private:
  std::string name_;
  ros::Subscriber set_sub_, summary_sub_;
  std::unique_ptr<ChildProcess> proc_;
  std::mutex mutex_;
  std::vector<gail_vr::DemonstrationSet::ConstPtr> sets_;
  std::vector<std::string> summaries_;
};

std::string uniqueName(const std::string& tag) {
  static int counter = 0;
  return "demo_" + tag + "_" + std::to_string(counter++);
}

// The reference: the library's own reading and selection of the same bag.
Demonstrations reference(const std::string& bag, int num, int subsample, uint64_t seed) {
  BagReadOptions o;
  o.bags = {bag};
  const LoadedDemonstrations loaded = readDemonstrations(o);
  Rng rng(seed);
  return selectTrajectories(loaded, num > 0 ? num : int(loaded.set.trajectories.size()), subsample, rng);
}

// The file-mode dataset of (num, subsample, seed) = (kNum, kSubsample, kSeed), kept for the live case.
std::unique_ptr<gail_vr::DemonstrationSet> g_file_dataset;

// Bad input through the node: ok = false with every fragment in the error, "error: <error>" on
// ~summary, no message on the latched ~demonstrations within 1 s of a live connection, and the
// node still running and answering.
void expectRejected(const std::string& tag, const std::vector<std::string>& params,
                    const std::vector<std::string>& fragments) {
  DemoNode node(uniqueName(tag), params);
  ASSERT_TRUE(node.waitService(20)) << node.describe();
  const gail_vr::GetDemonstrations::Response r = node.waitFinal(20);
  EXPECT_FALSE(r.ok);
  EXPECT_FALSE(r.pending);
  EXPECT_TRUE(r.dataset.observations.empty() && r.dataset.trajectory_lengths.empty());
  for (const std::string& f : fragments)
    EXPECT_NE(r.error_message.find(f), std::string::npos) << "no '" << f << "' in: " << r.error_message;
  const std::string summary = node.waitSummary(5);
  EXPECT_EQ(summary, "error: " + r.error_message);
  // The publisher is connected (the summary came over the same kind of link): a latched message
  // would arrive now.
  const double end = wallNow() + 5;
  while (node.setPublishers() == 0 && wallNow() < end) sleepFor(0.02);
  EXPECT_GE(node.setPublishers(), 1) << node.name() << "/demonstrations never got a publisher";
  sleepFor(1.0);
  EXPECT_EQ(node.numSets(), 0u) << node.name() << "/demonstrations delivered a dataset despite: " << r.error_message;
  EXPECT_TRUE(node.process().running()) << node.name() << " died on bad input\n" << node.describe();
  gail_vr::GetDemonstrations::Response again;
  ASSERT_TRUE(node.call(again)) << node.name() << " stopped answering\n" << node.describe();
  EXPECT_FALSE(again.ok);
  EXPECT_EQ(again.error_message, r.error_message);
}

}  // namespace

// --- file mode ----------------------------------------------------------------------------------

TEST(DemoNodeFile, ServesTheSelectionBitForBit) {
  DemoNode node(uniqueName("file"),
                {"_bags:=" + g_good, "_num_trajectories:=" + std::to_string(kNum),
                 "_subsample:=" + std::to_string(kSubsample), "_seed:=" + std::to_string(kSeed), "_task:=hopper"});
  ASSERT_TRUE(node.waitService(20)) << node.describe();
  const gail_vr::GetDemonstrations::Response r = node.waitFinal(20);
  ASSERT_TRUE(r.ok) << r.error_message << "\n" << node.describe();
  EXPECT_FALSE(r.pending);
  const gail_vr::DemonstrationSet& d = r.dataset;
  EXPECT_EQ(d.task, "hopper");
  EXPECT_EQ(d.obs_dim, 11u);
  EXPECT_EQ(d.act_dim, 3u);
  EXPECT_NE(d.source.find(g_good), std::string::npos) << d.source;

  const Demonstrations ref = reference(g_good, kNum, kSubsample, kSeed);
  const Demonstrations got = demonstrationsFromMsg(d, node.service());
  EXPECT_TRUE(sameSet(got, ref));
  ASSERT_EQ(got.trajectories.size(), size_t(kNum));
  EXPECT_EQ(d.trajectory_lengths.size(), size_t(kNum));
  EXPECT_EQ(d.observations.size(), size_t(ref.size()) * 11);

  // Against what the writer wrote: trajectory k is episode k from an offset in [0, subsample),
  // every subsample-th pair, with the whole episode's return.
  for (int k = 0; k < kNum; ++k) {
    const demo_test::RecordedEpisode& ep = g_episodes[size_t(k)];
    const Trajectory& t = got.trajectories[size_t(k)];
    int offset = -1;
    for (int o = 0; o < kSubsample && offset < 0; ++o)
      if (sameBits(Eigen::MatrixXd(got.obs.col(t.start)), Eigen::MatrixXd(ep.obs.col(o)))) offset = o;
    ASSERT_GE(offset, 0) << "trajectory " << k << " does not start within the first " << kSubsample
                         << " pairs of episode " << k;
    EXPECT_EQ(t.length, (ep.obs.cols() - offset + kSubsample - 1) / kSubsample) << k;
    for (Eigen::Index j = 0; j < t.length; ++j) {
      EXPECT_TRUE(
          sameBits(Eigen::MatrixXd(got.obs.col(t.start + j)), Eigen::MatrixXd(ep.obs.col(offset + j * kSubsample))))
          << "trajectory " << k << " pair " << j;
      EXPECT_TRUE(sameBits(Eigen::MatrixXd(got.actions.col(t.start + j)),
                           Eigen::MatrixXd(ep.actions.col(offset + j * kSubsample))))
          << "trajectory " << k << " pair " << j;
    }
    EXPECT_TRUE(sameBits(t.true_return, ep.sum())) << k;
  }

  // The latched topic carries the same dataset; the summary describes it.
  ASSERT_TRUE(node.waitSet(5)) << "nothing on " << node.name() << "/demonstrations";
  EXPECT_TRUE(sameDataset(*node.lastSet(), d));
  const std::string summary = node.waitSummary(5);
  EXPECT_NE(summary.find("sources:       " + g_good), std::string::npos) << summary;
  int terminated = 0;
  for (const auto& ep : g_episodes) terminated += ep.terminated ? 1 : 0;
  EXPECT_NE(summary.find("trajectories:  3 (" + std::to_string(terminated) + " terminated, " +
                         std::to_string(3 - terminated) + " truncated)"),
            std::string::npos)
      << summary;
  EXPECT_NE(summary.find("selected:      3 trajectories, " + std::to_string(ref.size()) + " pairs (every 3)"),
            std::string::npos)
      << summary;
  g_file_dataset = std::make_unique<gail_vr::DemonstrationSet>(d);
}

TEST(DemoNodeFile, FewerTrajectoriesAllPairs) {
  DemoNode node(uniqueName("file2"), {"_bags:=" + g_good, "_num_trajectories:=2"});
  ASSERT_TRUE(node.waitService(20)) << node.describe();
  const gail_vr::GetDemonstrations::Response r = node.waitFinal(20);
  ASSERT_TRUE(r.ok) << r.error_message;
  const Demonstrations got = demonstrationsFromMsg(r.dataset, node.service());
  ASSERT_EQ(got.trajectories.size(), 2u);
  EXPECT_EQ(r.dataset.task, "hopper");  // from the bag's info message (no ~task)
  Eigen::Index start = 0;
  for (size_t k = 0; k < 2; ++k) {
    const Trajectory& t = got.trajectories[k];
    EXPECT_EQ(t.start, start);
    ASSERT_EQ(t.length, g_episodes[k].obs.cols());
    EXPECT_TRUE(sameBits(Eigen::MatrixXd(got.obs.middleCols(t.start, t.length)), g_episodes[k].obs)) << k;
    EXPECT_TRUE(sameBits(Eigen::MatrixXd(got.actions.middleCols(t.start, t.length)), g_episodes[k].actions)) << k;
    EXPECT_TRUE(sameBits(t.true_return, g_episodes[k].sum())) << k;
    start += t.length;
  }
  EXPECT_TRUE(sameSet(got, reference(g_good, 2, 1, 0)));
}

// While a file is read, a client asking is told to ask again (pending), not given an error.
TEST(DemoNodeFile, PendingWhileLoading) {
  const std::string big = g_dir->file("big.bag");
  demo_test::writeTransitions(big, demo_test::goodTransitions(60, 1000, 11, 3));
  DemoNode node(uniqueName("big"), {"_bags:=" + big, "_subsample:=20"});
  const double end = wallNow() + 20;
  while (!ros::service::exists(node.service(), false) && wallNow() < end) std::this_thread::yield();
  int pending = 0;
  const gail_vr::GetDemonstrations::Response r = node.waitFinal(30, &pending);
  EXPECT_TRUE(r.ok) << "pending=" << int(r.pending) << " after " << pending << " pending answers: " << r.error_message;
  EXPECT_EQ(r.dataset.trajectory_lengths.size(), 60u);
}

// --- live mode (launch/replay.launch) -------------------------------------------------------------

TEST(DemoNodeLive, ReplayLaunchServesTheFileModeDataset) {
  if (!g_file_dataset) GTEST_SKIP() << "needs DemoNodeFile.ServesTheSelectionBitForBit";
  const std::string name = uniqueName("live");
  DemoNode listener(name, {}, false);
  // The launch file starts demo_node (~live) as <demo_name> and `rosbag play` of the bag.
  ChildProcess launch(
      {"/usr/bin/python3", "/usr/bin/roslaunch", std::string(GAIL_VR_SOURCE_DIR) + "/launch/replay.launch",
       "bag:=" + g_good, "task:=hopper", "num_trajectories:=" + std::to_string(kNum),
       "subsample:=" + std::to_string(kSubsample), "seed:=" + std::to_string(kSeed), "delay:=1", "demo_name:=" + name},
      g_dir->file(name + "_launch.log"), 15);
  ASSERT_TRUE(listener.waitService(30)) << launch.describe();
  gail_vr::GetDemonstrations::Response first;
  ASSERT_TRUE(listener.call(first));
  EXPECT_FALSE(first.ok);
  EXPECT_TRUE(first.pending) << first.error_message;
  int pending = 0;
  const gail_vr::GetDemonstrations::Response r = listener.waitFinal(60, &pending);
  ASSERT_TRUE(r.ok) << r.error_message << "\n" << launch.describe();
  EXPECT_GT(pending, 0);
  EXPECT_TRUE(sameDataset(r.dataset, *g_file_dataset));
  EXPECT_NE(r.dataset.source.find("live"), std::string::npos) << r.dataset.source;
  ASSERT_TRUE(listener.waitSet(5)) << "nothing on " << name << "/demonstrations";
  EXPECT_TRUE(sameDataset(*listener.lastSet(), *g_file_dataset));
  EXPECT_NE(listener.waitSummary(5).find("selected:      3 trajectories"), std::string::npos);
  EXPECT_TRUE(launch.running()) << launch.describe();
}

// Live, fed by a publisher of the test: an episode with a NaN and one whose stamps go backwards
// are rejected with their reasons and leave the others be; a second "playback" (episode numbers
// from 0 again) brings new episodes. 2 are asked for: the good one and its replay.
TEST(DemoNodeLive, BadEpisodesAreDroppedAndASecondPlaybackCounts) {
  const std::string name = uniqueName("live_pub"), topic = "/" + name + "_transition";
  ros::NodeHandle nh;
  ros::Publisher pub = nh.advertise<gail_vr::Transition>(topic, 100);
  DemoNode node(name, {"_live:=true", "_num_trajectories:=2", "_transition_topic:=" + topic});
  ASSERT_TRUE(node.waitService(20)) << node.describe();
  const double end = wallNow() + 20;
  while (pub.getNumSubscribers() == 0 && wallNow() < end) sleepFor(0.02);
  ASSERT_GT(pub.getNumSubscribers(), 0u) << node.describe();
  auto episode = [&](uint32_t number, double nan_at, bool backwards) {
    for (uint32_t t = 0; t < 3; ++t) {
      gail_vr::Transition m;
      m.header.stamp = ros::Time(10.0 + (backwards && t == 2 ? 0.0 : 0.1 * t));
      m.episode = number;
      m.step = t;
      m.observation = {0.1 * t, 1.0, t == nan_at ? std::nan("") : 2.0};
      m.action = {0.5};
      m.reward = 1.0;
      m.truncated = t == 2;
      pub.publish(m);
      sleepFor(0.01);
    }
  };
  episode(0, 1, false);   // NaN observation at step 1: rejected
  episode(1, -1, false);  // good
  episode(2, -1, true);   // step 2 stamped before step 1: rejected
  episode(0, -1, false);  // the good one again, as a second rosbag play would send it
  const gail_vr::GetDemonstrations::Response r = node.waitFinal(20);
  ASSERT_TRUE(r.ok) << r.error_message << "\n" << node.describe();
  EXPECT_EQ(r.dataset.trajectory_lengths, (std::vector<uint32_t>{3, 3}));
  const std::string log = node.describe();
  EXPECT_NE(log.find("live: episode 0 (received 1) rejected"), std::string::npos) << log;
  EXPECT_NE(log.find("observation"), std::string::npos) << log;
  EXPECT_NE(log.find("live: episode 1 (received 3) rejected"), std::string::npos) << log;
  EXPECT_NE(log.find("time goes backwards"), std::string::npos) << log;
}

// --- bad input: one case per kind -----------------------------------------------------------------

// A parameter that no request can fix: the node exits at start (2) naming it.
TEST(DemoNodeBadInput, MalformedTopicNameExitsNamingIt) {
  DemoNode node(uniqueName("bad_topic"), {"_live:=true", "_num_trajectories:=1", "_transition_topic:=bad name"});
  ASSERT_TRUE(node.process().wait(20)) << node.describe();
  EXPECT_EQ(node.process().status(), 2) << node.describe();
  EXPECT_NE(node.describe().find("~transition_topic: 'bad name' is not a valid ROS name"), std::string::npos)
      << node.describe();
}

// The node's table refuses a key it does not declare, at any depth, before reading any bag.
TEST(DemoNodeBadInput, UnknownParameterExitsNamingIt) {
  DemoNode node(uniqueName("typo"), {"_live:=true", "_num_trajectories:=1", "_subsampel:=5"});
  ASSERT_TRUE(node.process().wait(20)) << node.describe();
  EXPECT_EQ(node.process().status(), 2) << node.describe();
  EXPECT_NE(node.describe().find("unknown parameter ~subsampel (a typo?"), std::string::npos) << node.describe();
}

TEST(DemoNodeBadInput, MissingFile) {
  const std::string path = g_dir->file("no_such.bag");
  expectRejected("missing", {"_bags:=" + path}, {path, "cannot open the bag"});
}

TEST(DemoNodeBadInput, TruncatedFile) {
  const std::string path = g_dir->file("cut.bag");
  {
    std::ifstream in(g_good, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    ASSERT_GT(bytes.size(), 1000u);
    std::ofstream(path, std::ios::binary).write(bytes.data(), std::streamsize(bytes.size() / 2));
  }
  expectRejected("truncated", {"_bags:=" + path}, {path, "truncated"});
}

TEST(DemoNodeBadInput, EmptyBag) {
  const std::string path = g_dir->file("empty.bag");
  { rosbag::Bag bag(path, rosbag::bagmode::Write); }
  expectRejected("empty", {"_bags:=" + path}, {path, kTransition, "empty"});
}

TEST(DemoNodeBadInput, WrongMessageType) {
  const std::string path = g_dir->file("wrong_type.bag");
  {
    rosbag::Bag bag(path, rosbag::bagmode::Write);
    std_msgs::String s;
    s.data = "not a transition";
    for (int i = 0; i < 3; ++i) bag.write(kTransition, ros::Time(1.0 + 0.01 * i), s);
  }
  expectRejected("wrong_type", {"_bags:=" + path}, {path, kTransition, "std_msgs/String", "gail_vr/Transition"});
}

TEST(DemoNodeBadInput, WrongObsDimParameter) {
  expectRejected("obs_dim", {"_bags:=" + g_good, "_obs_dim:=7"},
                 {g_good, kTransition, "message 0", "observation has 11 values, expected 7"});
}

TEST(DemoNodeBadInput, WrongDimensionsFromSimulator) {
  // The simulator runs another task: its dimensions are what the bag must have.
  gail_vr::GetTaskInfo info;
  ASSERT_TRUE(ros::service::waitForService(g_other_sim + "/get_task_info", ros::Duration(30)));
  ASSERT_TRUE(ros::service::call(g_other_sim + "/get_task_info", info));
  ASSERT_NE(info.response.obs_dim, 11u);
  expectRejected("task_info", {"_bags:=" + g_good, "_task_info_service:=" + g_other_sim + "/get_task_info"},
                 {g_good, kTransition, "message 0",
                  "observation has 11 values, expected " + std::to_string(info.response.obs_dim)});
}

TEST(DemoNodeBadInput, NaN) {
  const std::string path = g_dir->file("nan.bag");
  std::vector<gail_vr::Transition> msgs = demo_test::goodTransitions(2, 5, 4, 2);
  msgs[7].observation[2] = std::numeric_limits<double>::quiet_NaN();
  demo_test::writeTransitions(path, msgs);
  expectRejected("nan", {"_bags:=" + path}, {path, kTransition, "message 7", "observation[2] is nan"});
}

TEST(DemoNodeBadInput, TimeBackwards) {
  const std::string path = g_dir->file("backwards.bag");
  std::vector<gail_vr::Transition> msgs = demo_test::goodTransitions(2, 5, 4, 2);
  msgs[3].header.stamp = msgs[1].header.stamp;  // bag order stays as written, the stamp goes back
  {
    rosbag::Bag bag(path, rosbag::bagmode::Write);
    for (size_t i = 0; i < msgs.size(); ++i) bag.write(kTransition, ros::Time(10.0 + 0.01 * double(i)), msgs[i]);
  }
  expectRejected("backwards", {"_bags:=" + path}, {path, kTransition, "message 3", "time goes backwards"});
}

TEST(DemoNodeBadInput, FewerTrajectoriesThanAsked) {
  expectRejected("fewer", {"_bags:=" + g_good, "_num_trajectories:=5"},
                 {g_good, "asked for 5 trajectories", "at most 3"});
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_demo_node");
  ros::NodeHandle nh, pnh("~");
  pnh.param<std::string>("other_sim", g_other_sim, g_other_sim);
  ros::AsyncSpinner spinner(2);
  spinner.start();
  g_dir = std::make_unique<test::ScratchDir>("gail_vr_demo_node");
  // Episodes of different lengths and ends (amplitude 1 makes the hopper fall early).
  g_episodes = demo_test::recordHopper({0.1, 1.0, 0.1}, 60);
  g_good = g_dir->file("good.bag");
  demo_test::writeEpisodes(g_episodes, g_good, {});
  const int result = RUN_ALL_TESTS();
  if (result != 0) {
    g_dir->keep();
    std::fprintf(stderr, "test_demo_node: bags and node logs kept in %s\n", g_dir->path().c_str());
  }
  g_dir.reset();
  return result;
}
