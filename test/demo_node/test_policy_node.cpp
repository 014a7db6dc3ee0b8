// rostest client of policy_node and launch/record_demos.launch (test/demo_node/policy_node.test):
//   - the shipped hopper expert reaches its documented return (in-process, the evaluate_policy
//     code path: evaluatePolicy, Rng and sim seed 1000, num_envs = min(episodes, 8));
//   - policy_node driving a sim_node (2 envs) publishes env 0's steps bit for bit as the
//     in-process MujocoVecEnv gives them, with the recording clock of bag_format.h, then the info;
//   - SIGINT in ~episodes 0 mode still publishes the info of the completed episodes, exit 0;
//   - bad parameters make it exit at start (2: configuration, 1: no simulator);
//   - record_demos.launch end to end: the bag `rosbag record` wrote (bag time = receive time,
//     not header.stamp) passes readDemonstrations with 2 episodes whose returns equal the info
//     message's, and equals the in-process record_demonstrations tool's bag bit for bit.
//
// Compile definitions: GAIL_VR_SOURCE_DIR, GAIL_VR_MODEL_DIR, GAIL_VR_POLICY_NODE,
// GAIL_VR_RECORD_TOOL.
#include "gail_vr/demo/demo_msgs.h"
#include "gail_vr/ros/msgs.h"

#include <gtest/gtest.h>
#include <ros/ros.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <signal.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <mutex>
#include <regex>
#include <sstream>
#include <thread>

#include "child_process.h"
#include "demo_node/dataset_compare.h"
#include "gail_vr/core/policy_io.h"
#include "gail_vr/core/trainer.h"
#include "gail_vr/demo/bag_reader.h"
#include "gail_vr/sim/mujoco_vec_env.h"
#include "ros/sim_client.h"

#ifndef GAIL_VR_POLICY_NODE
#error "GAIL_VR_POLICY_NODE must name the policy_node binary"
#endif

using namespace gail_vr;
using gail_vr::test::ChildProcess;
using gail_vr::test::sameBits;
using gail_vr::test::sameSet;

namespace {

const std::string kSource = GAIL_VR_SOURCE_DIR;
const std::string kHopper = kSource + "/data/experts/hopper.ck";
constexpr uint64_t kEvalSeed = 1000;  // evaluate_policy's default
constexpr double kPpoBar = 2400;      // the issue's bar for a PPO hopper expert

std::unique_ptr<test::ScratchDir> g_dir;
std::string g_sim_ns = "/sim_policy";
double g_first_return = std::nan("");  // hopper expert, episode 0 of evaluate_policy --seed 1000

double wallNow() { return ros::WallTime::now().toSec(); }
void sleepFor(double s) { std::this_thread::sleep_for(std::chrono::duration<double>(s)); }

// Collects everything on a transition topic and its info topic.
class StreamListener {
public:
  StreamListener(const std::string& transition_topic, const std::string& info_topic) {
    ros::NodeHandle nh;
    transition_sub_ = nh.subscribe<gail_vr::Transition>(
        transition_topic, 100000,
        boost::function<void(const gail_vr::Transition::ConstPtr&)>([this](const gail_vr::Transition::ConstPtr& m) {
          std::lock_guard<std::mutex> lock(mutex_);
          transitions_.push_back(m);
        }),
        ros::VoidPtr(), ros::TransportHints().tcpNoDelay());
    info_sub_ =
        nh.subscribe<gail_vr::DemonstrationInfo>(info_topic, 4,
                                                 boost::function<void(const gail_vr::DemonstrationInfo::ConstPtr&)>(
                                                     [this](const gail_vr::DemonstrationInfo::ConstPtr& m) {
                                                       std::lock_guard<std::mutex> lock(mutex_);
                                                       infos_.push_back(m);
                                                     }));
  }
  std::vector<gail_vr::Transition::ConstPtr> transitions() {
    std::lock_guard<std::mutex> lock(mutex_);
    return transitions_;
  }
  std::vector<gail_vr::DemonstrationInfo::ConstPtr> infos() {
    std::lock_guard<std::mutex> lock(mutex_);
    return infos_;
  }
  size_t numTransitions() {
    std::lock_guard<std::mutex> lock(mutex_);
    return transitions_.size();
  }
  uint32_t lastEpisode() {
    std::lock_guard<std::mutex> lock(mutex_);
    return transitions_.empty() ? 0 : transitions_.back()->episode;
  }
  bool waitInfo(double timeout) {
    const double end = wallNow() + timeout;
    while (infos().empty() && wallNow() < end) sleepFor(0.02);
    return !infos().empty();
  }

private:
  ros::Subscriber transition_sub_, info_sub_;
  std::mutex mutex_;
  std::vector<gail_vr::Transition::ConstPtr> transitions_;
  std::vector<gail_vr::DemonstrationInfo::ConstPtr> infos_;
};

std::unique_ptr<ChildProcess> startPolicyNode(const std::string& name, const std::vector<std::string>& params) {
  std::vector<std::string> args{GAIL_VR_POLICY_NODE, "__name:=" + name};
  args.insert(args.end(), params.begin(), params.end());
  return std::make_unique<ChildProcess>(args, g_dir->file(name + ".log"));
}

struct RefStep {
  Eigen::VectorXd obs, action;
  double reward;
  bool terminated, truncated;
};

// env 0 of an in-process MujocoVecEnv under the mean policy, reset once, for `episodes` episodes.
std::vector<RefStep> referenceSteps(const SimConfig& sim, int episodes) {
  PolicySnapshot snap = readPolicy(Checkpoint::read(kHopper));
  MujocoVecEnv env(sim);
  const Eigen::VectorXd low = env.actionLow(), high = env.actionHigh();
  Eigen::MatrixXd obs, actions;
  StepResult step;
  env.reset(obs);
  std::vector<RefStep> out;
  int done = 0;
  while (done < episodes) {
    actions = snap.act(obs, low, high);
    env.step(actions, step);
    out.push_back({obs.col(0), actions.col(0), step.reward[0], step.terminated[0] != 0, step.truncated[0] != 0});
    if (step.terminated[0] || step.truncated[0]) ++done;
    obs = step.obs;
  }
  return out;
}

std::string readFile(const std::string& path) {
  std::ifstream f(path);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

std::string fixed2(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

// The build tunes for the CPU (-march=native), and another CPU rounds differently: a 1000-step
// episode's return then moves in its last digits (3296.09 on one machine, 3296.10 on another).
// So a documented return agrees within 0.1%, which still catches a stale or wrong figure.
bool documents(const std::string& line, double value) {
  static const std::regex number(R"([0-9]+\.[0-9]{2})");
  for (std::sregex_iterator it(line.begin(), line.end(), number), end; it != end; ++it)
    if (std::abs(std::stod(it->str()) - value) <= 0.001 * std::abs(value)) return true;
  return false;
}

}  // namespace

// --- (d) the shipped expert --------------------------------------------------------------------------

TEST(ExpertReplay, HopperReachesItsDocumentedReturn) {
  PolicySnapshot snap = readPolicy(Checkpoint::read(kHopper));
  ASSERT_EQ(snap.task, "hopper");
  auto evaluate = [&](int episodes) {
    SimConfig sim;  // as evaluate_policy builds it
    sim.task = snap.task;
    sim.model_dir = GAIL_VR_MODEL_DIR;
    sim.seed = kEvalSeed;
    sim.num_envs = std::min(episodes, 8);
    MujocoVecEnv env(sim);
    Rng rng{kEvalSeed};
    return evaluatePolicy(snap.policy, snap.obs_norm, env, episodes, true, rng);
  };
  const std::vector<double> one = evaluate(1);
  ASSERT_EQ(one.size(), 1u);
  g_first_return = one[0];
  EXPECT_GE(g_first_return, kPpoBar) << "episode 0 of evaluate_policy --policy " << kHopper << " --seed 1000";
  const std::vector<double> ten = evaluate(10);
  double mean = 0;
  for (double r : ten) mean += r / double(ten.size());
  EXPECT_GE(mean, kPpoBar);
  std::printf("hopper expert: episode 0 return %.2f, mean of 10 episodes %.2f (seed 1000)\n", g_first_return, mean);

  const std::string doc_path = kSource + "/docs/EXPERTS.md";
  if (!std::ifstream(doc_path).good()) return;  // not written yet: the bar is the check
  const std::string doc = readFile(doc_path);
  std::istringstream lines(doc);
  std::string line, hopper_lines;
  bool documented = false;
  while (std::getline(lines, line)) {
    std::string lower = line;
    std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
    if (lower.find("hopper") == std::string::npos) continue;
    hopper_lines += line + "\n";
    documented |= documents(line, g_first_return) || documents(line, mean);
  }
  if (hopper_lines.empty()) {
    std::printf("note: %s does not mention hopper\n", doc_path.c_str());
    return;
  }
  EXPECT_TRUE(documented) << doc_path << " gives for hopper:\n"
                          << hopper_lines << "but evaluate_policy --seed 1000 gives episode 0 "
                          << fixed2(g_first_return) << ", mean of 10 " << fixed2(mean);
}

// --- policy_node against a sim_node ------------------------------------------------------------------

TEST(PolicyNode, PublishesEnvZeroBitForBitWithTheBagClock) {
  const SimConfig sim = test::nodeSimConfig(g_sim_ns, GAIL_VR_MODEL_DIR);
  ASSERT_GE(sim.num_envs, 2) << "the case wants other envs beside env 0";
  gail_vr::GetTaskInfo info_srv;
  ASSERT_TRUE(ros::service::call(g_sim_ns + "/get_task_info", info_srv));
  const double dt = info_srv.response.dt;
  ASSERT_GT(dt, 0);

  StreamListener listener("/direct/transition", "/direct/info");
  auto node = startPolicyNode("policy_direct", {"_policy:=" + kHopper, "_sim_namespace:=" + g_sim_ns, "_episodes:=2",
                                                "_seed:=1000", "_transition_topic:=/direct/transition",
                                                "_info_topic:=/direct/info", "_wait_for_subscribers:=1"});
  ASSERT_TRUE(node->wait(60)) << node->describe();
  EXPECT_EQ(node->status(), 0) << node->describe();
  ASSERT_TRUE(listener.waitInfo(5)) << "no info message\n" << node->describe();

  const std::vector<RefStep> ref = referenceSteps(sim, 2);
  const auto got = listener.transitions();
  ASSERT_EQ(got.size(), ref.size()) << node->describe();
  uint32_t episode = 0, step = 0;
  double base = 1.0;  // bag_format.h: the first observation at 1 s
  std::vector<double> returns{0.0};
  std::vector<uint32_t> lengths;
  for (size_t i = 0; i < got.size(); ++i) {
    const gail_vr::Transition& m = *got[i];
    SCOPED_TRACE("message " + std::to_string(i));
    EXPECT_EQ(m.header.seq, uint32_t(i));
    EXPECT_EQ(m.episode, episode);
    EXPECT_EQ(m.step, step);
    const double stamp = base + double(step) * dt;
    EXPECT_EQ(m.header.stamp, ros::Time(stamp)) << m.header.stamp << " vs " << ros::Time(stamp);
    EXPECT_TRUE(sameBits(m.observation, std::vector<double>(ref[i].obs.data(), ref[i].obs.data() + ref[i].obs.size())));
    EXPECT_TRUE(
        sameBits(m.action, std::vector<double>(ref[i].action.data(), ref[i].action.data() + ref[i].action.size())));
    EXPECT_TRUE(sameBits(m.reward, ref[i].reward));
    EXPECT_EQ(m.terminated, ref[i].terminated);
    EXPECT_EQ(m.truncated, ref[i].truncated);
    returns.back() += m.reward;
    ++step;
    if (m.terminated || m.truncated) {
      lengths.push_back(step);
      returns.push_back(0.0);
      base = stamp + 1.0;  // the episode gap
      ++episode;
      step = 0;
    }
  }
  returns.pop_back();
  EXPECT_EQ(episode, 2u);
  const auto infos = listener.infos();
  ASSERT_EQ(infos.size(), 1u);
  const gail_vr::DemonstrationInfo& info = *infos[0];
  EXPECT_EQ(info.task, "hopper");
  EXPECT_EQ(info.obs_dim, 11u);
  EXPECT_EQ(info.act_dim, 3u);
  EXPECT_EQ(info.num_episodes, 2u);
  EXPECT_TRUE(sameBits(info.episode_returns, returns));
  EXPECT_EQ(info.episode_lengths, lengths);
  EXPECT_EQ(info.policy, kHopper);
  EXPECT_TRUE(info.deterministic);
  EXPECT_EQ(info.seed, 1000u);
}

TEST(PolicyNode, SigintInEndlessModeStillPublishesTheInfo) {
  StreamListener listener("/endless/transition", "/endless/info");
  auto node =
      startPolicyNode("policy_endless", {"_policy:=" + kHopper, "_sim_namespace:=" + g_sim_ns, "_episodes:=0",
                                         "_stochastic:=true", "_seed:=3", "_transition_topic:=/endless/transition",
                                         "_info_topic:=/endless/info", "_wait_for_subscribers:=1", "_linger:=0.5"});
  const double end = wallNow() + 60;
  while (listener.lastEpisode() < 2 && wallNow() < end && node->running()) sleepFor(0.02);
  ASSERT_GE(listener.lastEpisode(), 2u) << node->describe();
  node->signal(SIGINT);
  ASSERT_TRUE(node->wait(20)) << node->describe();
  EXPECT_EQ(node->status(), 0) << node->describe();
  ASSERT_TRUE(listener.waitInfo(5)) << node->describe();
  const gail_vr::DemonstrationInfo info = *listener.infos()[0];
  EXPECT_FALSE(info.deterministic);
  EXPECT_EQ(info.seed, 3u);
  ASSERT_GE(info.num_episodes, 2u);
  // The info describes the completed episodes of the stream exactly.
  const auto got = listener.transitions();
  std::vector<double> returns(info.num_episodes, 0.0);
  std::vector<uint32_t> lengths(info.num_episodes, 0);
  for (const auto& m : got)
    if (m->episode < info.num_episodes) {
      returns[m->episode] += m->reward;
      ++lengths[m->episode];
    }
  EXPECT_TRUE(sameBits(info.episode_returns, returns));
  EXPECT_EQ(info.episode_lengths, lengths);
}

TEST(PolicyNode, BadParametersExitAtStart) {
  struct Case {
    std::string name;
    std::vector<std::string> params;
    int status;
    std::string fragment;  // in the node's log
  };
  const std::vector<Case> cases = {
      {"policy_no_policy", {"_sim_namespace:=" + g_sim_ns}, 2, "~policy is required"},
      {"policy_missing_ck", {"_policy:=" + g_dir->file("none.ck"), "_sim_namespace:=" + g_sim_ns}, 2, "none.ck"},
      {"policy_wrong_task", {"_policy:=" + kHopper, "_sim_namespace:=" + g_sim_ns, "_task:=walker2d"}, 2, "walker2d"},
      {"policy_no_sim",
       {"_policy:=" + kHopper, "_sim_namespace:=/no_such_sim", "_connect_timeout:=0.5"},
       1,
       "/no_such_sim"},
      {"policy_typo",
       {"_policy:=" + kHopper, "_sim_namespace:=" + g_sim_ns, "_episode:=3"},
       2,
       "unknown parameter ~episode (a typo?"},
  };
  std::vector<std::unique_ptr<ChildProcess>> nodes;
  for (const Case& c : cases) nodes.push_back(startPolicyNode(c.name, c.params));
  for (size_t k = 0; k < cases.size(); ++k) {
    SCOPED_TRACE(cases[k].name);
    ASSERT_TRUE(nodes[k]->wait(30)) << nodes[k]->describe();
    EXPECT_EQ(nodes[k]->status(), cases[k].status) << nodes[k]->describe();
    EXPECT_NE(nodes[k]->describe().find(cases[k].fragment), std::string::npos) << nodes[k]->describe();
  }
}

// --- (e) record_demos.launch end to end ------------------------------------------------------------------

TEST(RecordDemosLaunch, RecordedBagValidatesAndEqualsTheInProcessRecording) {
  const std::string bag = g_dir->file("recorded.bag");
  ChildProcess launch({"/usr/bin/python3", "/usr/bin/roslaunch", kSource + "/launch/record_demos.launch",
                       "task:=hopper", "episodes:=2", "seed:=1000", "output:=" + bag, "sim_name:=record_sim_test"},
                      g_dir->file("record_demos_launch.log"), 30);
  ASSERT_TRUE(launch.wait(90)) << launch.describe();
  EXPECT_EQ(launch.status(), 0) << launch.describe();
  ASSERT_TRUE(std::ifstream(bag).good()) << bag << " was not written\n" << launch.describe();

  BagReadOptions o;
  o.bags = {bag};
  LoadedDemonstrations got;
  try {
    got = readDemonstrations(o);
  } catch (const std::exception& e) {
    FAIL() << "the recorded bag does not validate: " << e.what();
  }
  ASSERT_EQ(got.set.trajectories.size(), 2u);
  EXPECT_EQ(got.summary.task, "hopper");
  EXPECT_TRUE(got.summary.has_info);

  // rosbag record stamps with the receive time: bag time != header.stamp, and the reader accepts it.
  gail_vr::DemonstrationInfo info;
  {
    rosbag::Bag b(bag, rosbag::bagmode::Read);
    rosbag::View transitions(b, rosbag::TopicQuery("/expert/transition"));
    const rosbag::View::iterator first = transitions.begin();  // the iterator owns the instance
    ASSERT_TRUE(first != transitions.end());
    const auto m = first->instantiate<gail_vr::Transition>();
    ASSERT_TRUE(m);
    EXPECT_EQ(m->header.stamp, ros::Time(1.0));
    EXPECT_NE(first->getTime(), m->header.stamp);
    rosbag::View infos(b, rosbag::TopicQuery("/expert/info"));
    ASSERT_EQ(infos.size(), 1u);
    const rosbag::View::iterator it = infos.begin();
    const auto i = it->instantiate<gail_vr::DemonstrationInfo>();
    ASSERT_TRUE(i);
    info = *i;
  }
  EXPECT_EQ(info.num_episodes, 2u);
  EXPECT_TRUE(sameBits(info.episode_returns, got.summary.returns));
  ASSERT_EQ(info.episode_lengths.size(), 2u);
  for (size_t k = 0; k < 2; ++k) EXPECT_EQ(int64_t(info.episode_lengths[k]), got.summary.lengths[k]) << k;

  // The in-process recording of the same policy and seed, bit for bit.
  const std::string ref_bag = g_dir->file("reference.bag");
  ChildProcess tool({GAIL_VR_RECORD_TOOL, "--policy", kHopper, "--episodes", "2", "--seed", "1000", "--output", ref_bag,
                     "--model-dir", GAIL_VR_MODEL_DIR},
                    g_dir->file("record_tool.log"));
  ASSERT_TRUE(tool.wait(60)) << tool.describe();
  ASSERT_EQ(tool.status(), 0) << tool.describe();
  BagReadOptions ro;
  ro.bags = {ref_bag};
  const LoadedDemonstrations ref = readDemonstrations(ro);
  EXPECT_TRUE(sameSet(got.set, ref.set));
  if (!std::isnan(g_first_return)) {
    EXPECT_TRUE(sameBits(got.set.trajectories[0].true_return, g_first_return))
        << got.set.trajectories[0].true_return << " vs evaluate_policy's episode 0 " << g_first_return;
  }
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_policy_node");
  ros::NodeHandle nh, pnh("~");
  pnh.param<std::string>("sim_ns", g_sim_ns, g_sim_ns);
  ros::AsyncSpinner spinner(2);
  spinner.start();
  g_dir = std::make_unique<test::ScratchDir>("gail_vr_policy_node");
  if (!ros::service::waitForService(g_sim_ns + "/reset", ros::Duration(30))) {
    std::fprintf(stderr, "test_policy_node: %s/reset did not appear\n", g_sim_ns.c_str());
    return 1;
  }
  const int result = RUN_ALL_TESTS();
  if (result != 0) {
    g_dir->keep();
    std::fprintf(stderr, "test_policy_node: logs and bags kept in %s\n", g_dir->path().c_str());
  }
  g_dir.reset();
  return result;
}
