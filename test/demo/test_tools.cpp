// The built tools (inspect_demonstrations, record_demonstrations, evaluate_policy, train_expert,
// lqr_expert): exit codes and output.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <fstream>

#include <cstdio>
#include <string>

#include "demo_test_util.h"
#include "gail_vr/core/policy_io.h"

using namespace gail_vr;
using namespace gail_vr::demo_test;

namespace {

struct ToolRun {
  int exit_code = -1;
  std::string output;  // stdout and stderr
};

ToolRun run(const std::string& command) {
  ToolRun r;
  std::FILE* p = popen((command + " 2>&1").c_str(), "r");
  if (!p) return r;
  char buf[4096];
  size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) r.output.append(buf, n);
  const int status = pclose(p);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

const std::string kInspect = GAIL_VR_INSPECT_TOOL;
const std::string kRecord = GAIL_VR_RECORD_TOOL;
const std::string kEvaluate = GAIL_VR_EVALUATE_TOOL;
const std::string kTrainExpert = GAIL_VR_TRAIN_EXPERT_TOOL;
const std::string kLqr = GAIL_VR_LQR_TOOL;

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

// A random (untrained) hopper policy checkpoint.
std::string hopperPolicy() {
  const std::string path = tempPath("policy.ck");
  GaussianPolicy policy(11, 3, {16}, Activation::Tanh, -1.0);
  Rng rng(5);
  policy.init(rng);
  RunningNormalizer norm(11);
  Checkpoint ck;
  writePolicy(ck, policy, norm);
  ck.putBytes("task", "hopper");
  ck.write(path);
  return path;
}

}  // namespace

TEST(DemoTools, InspectGoodBag) {
  const std::string path = tempPath("good.bag");
  writeEpisodes(recordHopper({0.1, 1.0}, 30), path, {});
  for (const std::string& args : {path, "--bag " + path, "--format native " + path}) {
    const ToolRun r = run(kInspect + " " + args);
    EXPECT_EQ(r.exit_code, 0) << args << "\n" << r.output;
    EXPECT_TRUE(contains(r.output, "trajectories:  2 (1 terminated, 1 truncated)")) << r.output;
    EXPECT_TRUE(contains(r.output, "obs_dim:       11")) << r.output;
    EXPECT_TRUE(contains(r.output, "act_dim:       3")) << r.output;
    EXPECT_TRUE(contains(r.output, "task:          hopper")) << r.output;
    EXPECT_TRUE(contains(r.output, "sources:       " + path)) << r.output;
  }
}

TEST(DemoTools, InspectJointStateBag) {
  const std::string path = tempPath("js.bag");
  DemonstrationWriterOptions w;
  w.format = BagFormat::kJointState;
  writeEpisodes(recordHopper({0.1, 0.1, 0.1}, 20), path, w);
  const ToolRun r = run(kInspect + " --format joint_state " + path);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "trajectories:  3 (split on time gaps)")) << r.output;
  EXPECT_TRUE(contains(r.output, "pairs:         60")) << r.output;
  // Read as native, the same bag has no Transition topic.
  const ToolRun bad = run(kInspect + " " + path);
  EXPECT_EQ(bad.exit_code, 1) << bad.output;
  EXPECT_TRUE(contains(bad.output, path + ": topic /expert/transition: empty")) << bad.output;
}

TEST(DemoTools, InspectBadBag) {
  auto msgs = goodTransitions();
  msgs.erase(msgs.begin() + 2);
  const std::string path = tempPath("gap.bag");
  writeTransitions(path, msgs);
  const ToolRun r = run(kInspect + " " + path);
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_TRUE(contains(r.output, "inspect_demonstrations: " + path + ": topic /expert/transition, message 2:"))
      << r.output;
  EXPECT_TRUE(contains(r.output, "step numbering gap: expected step 2, got step 3")) << r.output;
  EXPECT_FALSE(contains(r.output, "trajectories:")) << "no summary after an error: " << r.output;

  const ToolRun missing = run(kInspect + " " + tempPath("missing.bag"));
  EXPECT_EQ(missing.exit_code, 1) << missing.output;
  EXPECT_TRUE(contains(missing.output, tempPath("missing.bag"))) << missing.output;
}

TEST(DemoTools, InspectUsageErrors) {
  EXPECT_EQ(run(kInspect).exit_code, 2);                                  // no bag
  EXPECT_EQ(run(kInspect + " x.bag --format csv").exit_code, 2);          // bad format
  EXPECT_EQ(run(kInspect + " x.bag --pair-tolerance abc").exit_code, 2);  // not a number
  EXPECT_EQ(run(kInspect + " x.bag --no-such-option 1").exit_code, 2);    // unknown option
  EXPECT_EQ(run(kInspect + " --help").exit_code, 0);
}

// Every tool's options go through one reader that names the option and its range on a bad value
// (type, range, finiteness, overflow) and exits 2 before doing anything; a tool with a required
// option, run without arguments, prints its usage instead of starting with guesses.
TEST(DemoTools, OptionsAreCheckedNamingTheOption) {
  const std::string policy = hopperPolicy();
  struct Case {
    std::string command, expect;
  };
  const std::vector<Case> cases = {
      {kEvaluate + " --policy " + policy + " --episodes 2147483648",
       "option --episodes needs an integer in [1, 100000], got '2147483648'"},
      {kEvaluate + " --policy " + policy + " --episodes 4294967297",
       "option --episodes needs an integer in [1, 100000]"},
      {kEvaluate + " --policy " + policy + " --episodes 0",
       "option --episodes needs an integer in [1, 100000], got '0'"},
      {kEvaluate + " --policy " + policy + " --episodes 99999999999999999999", "option --episodes needs an integer"},
      {kEvaluate + " --policy " + policy + " --stochastic 2", "option --stochastic needs an integer in [0, 1]"},
      {kEvaluate + " --episodes 3", "option --policy is required"},
      {kTrainExpert + " --task hopper --batch 0", "option --batch needs an integer in [1, 67108864], got '0'"},
      {kTrainExpert + " --task hopper --init-log-std nan",
       "option --init-log-std needs a number in [-10, 5], got 'nan'"},
      {kTrainExpert + " --task hopper --entropy-coef nan", "option --entropy-coef needs a number in [-1, 1]"},
      {kTrainExpert + " --task hopper --gamma inf", "option --gamma needs a number in [1e-06, 1], got 'inf'"},
      {kTrainExpert + " --task hopper --epochs 2.5", "option --epochs needs an integer in [1, 1000], got '2.5'"},
      {kLqr + " --log-std nan", "option --log-std needs a number in [-20, 5], got 'nan'"},
      {kRecord + " --policy " + policy + " --output " + tempPath("x.bag") + " --kp nan",
       "option --kp needs a number in [0, 1e+09], got 'nan'"},
      {kRecord + " --policy " + policy + " --output " + tempPath("x.bag") + " --episodes 0",
       "option --episodes needs an integer in [1, 1048576], got '0'"},
      {kRecord + " --policy " + policy, "option --output is required"},
  };
  for (const Case& c : cases) {
    const ToolRun r = run(c.command);
    EXPECT_EQ(r.exit_code, 2) << c.command << "\n" << r.output;
    EXPECT_TRUE(contains(r.output, c.expect)) << c.command << ": lacks '" << c.expect << "':\n" << r.output;
  }
  // Without arguments: the usage, exit 2, nothing trained or written.
  for (const std::string& tool : {kTrainExpert, kEvaluate, kRecord}) {
    const ToolRun r = run(tool);
    EXPECT_EQ(r.exit_code, 2) << tool << "\n" << r.output;
    EXPECT_TRUE(contains(r.output, "usage: ")) << r.output;
    EXPECT_FALSE(contains(r.output, "iter ")) << r.output;
  }
  // An infinite bound admits its infinity: train_expert's floor defaults to -inf (none).
  EXPECT_TRUE(contains(run(kTrainExpert + " --help").output, "--min-log-std")) << "listed";
  // Defaults found at run time are named, not printed as the build machine's paths.
  for (const std::string& tool : {kEvaluate, kRecord, kTrainExpert}) {
    const ToolRun help = run(tool + " --help");
    EXPECT_TRUE(contains(help.output, "directory of the task models (default: the package's models/)")) << help.output;
    EXPECT_FALSE(contains(help.output, GAIL_VR_SOURCE_DIR)) << help.output;
  }
}

// Same shapes are no proof of the same task: a walker2d policy on half_cheetah (both 17/6) is
// refused, as policy_node refuses it. A directory given as the bag to write is refused before
// anything is recorded, and leaves no DIR.partial behind.
TEST(DemoTools, AnotherTasksPolicyAndADirectoryAsOutputAreRefused) {
  GaussianPolicy policy(17, 6, {8}, Activation::Tanh, -1.0);
  Rng rng(5);
  policy.init(rng);
  Checkpoint ck;
  writePolicy(ck, policy, RunningNormalizer(17));
  ck.putBytes("task", "walker2d");
  const std::string walker = tempPath("walker.ck");
  ck.write(walker);
  const ToolRun other = run(kEvaluate + " --policy " + walker + " --task half_cheetah --episodes 1 --baselines 0");
  EXPECT_EQ(other.exit_code, 1) << other.output;
  EXPECT_TRUE(contains(other.output, walker + " was trained on 'walker2d', --task is 'half_cheetah'")) << other.output;
  EXPECT_EQ(run(kEvaluate + " --policy " + walker + " --episodes 1 --baselines 0").exit_code, 0);

  const std::string dir = tempPath("out_dir");
  ASSERT_EQ(::mkdir(dir.c_str(), 0755), 0);
  const ToolRun into_dir = run(kRecord + " --policy " + hopperPolicy() + " --episodes 1 --output " + dir);
  EXPECT_EQ(into_dir.exit_code, 1) << into_dir.output;
  EXPECT_TRUE(contains(into_dir.output, dir + ": is a directory: name the bag file to write")) << into_dir.output;
  EXPECT_FALSE(std::ifstream(dir + ".partial").good());
  ::rmdir(dir.c_str());
}

TEST(DemoTools, RecordThenRead) {
  const std::string policy = hopperPolicy();
  const std::string out = tempPath("recorded.bag");
  const ToolRun r = run(kRecord + " --policy " + policy + " --episodes 3 --max-episode-steps 25 --seed 4 --output " +
                        out + " --model-dir " + GAIL_VR_MODEL_DIR);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "episode   2  return")) << r.output;
  EXPECT_TRUE(contains(r.output, "mean return")) << r.output;
  const LoadedDemonstrations d = readDemonstrations(nativeOptions(out));  // also checks the info against the data
  EXPECT_EQ(d.set.trajectories.size(), 3u);
  EXPECT_EQ(d.summary.task, "hopper");
  EXPECT_EQ(d.summary.policy, policy);
  EXPECT_TRUE(d.summary.deterministic);
  EXPECT_EQ(d.summary.seed, 4u);
  EXPECT_LE(d.set.actions.maxCoeff(), 1.0);  // clipped to hopper's ctrlrange
  EXPECT_GE(d.set.actions.minCoeff(), -1.0);
  for (const Trajectory& t : d.set.trajectories) EXPECT_LE(t.length, 25);
  // The same run again is bit for bit the same data.
  const std::string again = tempPath("again.bag");
  ASSERT_EQ(run(kRecord + " --policy " + policy + " --episodes 3 --max-episode-steps 25 --seed 4 --output " + again +
                " --model-dir " + GAIL_VR_MODEL_DIR)
                .exit_code,
            0);
  const LoadedDemonstrations d2 = readDemonstrations(nativeOptions(again));
  EXPECT_TRUE(bitwiseEqual(d.set.obs, d2.set.obs));
  EXPECT_TRUE(bitwiseEqual(d.set.actions, d2.set.actions));

  // Sampled actions in the joint_state format with bz2.
  const std::string js = tempPath("recorded_js.bag");
  const ToolRun s = run(kRecord + " --policy " + policy +
                        " --episodes 2 --max-episode-steps 25 --stochastic 1 --format "
                        "joint_state --compression bz2 --output " +
                        js + " --model-dir " + GAIL_VR_MODEL_DIR);
  ASSERT_EQ(s.exit_code, 0) << s.output;
  const LoadedDemonstrations j = readDemonstrations(jointStateOptions(js));
  EXPECT_EQ(j.set.trajectories.size(), 2u);
  EXPECT_FALSE(j.summary.deterministic);
}

TEST(DemoTools, RecordErrors) {
  const ToolRun no_policy = run(kRecord + " --output " + tempPath("x.bag"));
  EXPECT_EQ(no_policy.exit_code, 1);
  EXPECT_TRUE(contains(no_policy.output, "give one of --policy and --pd-target")) << no_policy.output;
  const ToolRun bad_ck = run(kRecord + " --policy " + tempPath("none.ck") + " --output " + tempPath("x.bag"));
  EXPECT_EQ(bad_ck.exit_code, 1) << bad_ck.output;
  const ToolRun bad_format =
      run(kRecord + " --policy " + hopperPolicy() + " --format csv --output " + tempPath("x.bag"));
  EXPECT_EQ(bad_format.exit_code, 1);
  EXPECT_TRUE(contains(bad_format.output, "unknown bag format 'csv'")) << bad_format.output;
}

// A scripted PD controller on the URDF test robot (package:// meshes, resolved through the
// package path given here), recorded in a robot's layout: joint names, position, velocity.
TEST(DemoTools, RecordsAScriptedUrdfRobotAsJointStates) {
  const std::string env = std::string("ROS_PACKAGE_PATH=") + GAIL_VR_SOURCE_DIR + " ";
  const std::string arm = std::string(GAIL_VR_SOURCE_DIR) + "/test/urdf/gripper_arm.urdf";
  const std::string bag = tempPath("arm.bag");
  const std::string args = " --task urdf --model " + arm + " --format joint_state --episodes 2 --max-episode-steps 50";
  const ToolRun ok = run(env + kRecord + args + " --default-effort 4 --pd-target 1.0,-1.2,0.03 --output " + bag);
  ASSERT_EQ(ok.exit_code, 0) << ok.output;
  EXPECT_TRUE(contains(ok.output, "joint 'elbow' has no effort limit: using the default effort 4")) << ok.output;
  const LoadedDemonstrations d = readDemonstrations(jointStateOptions(bag));
  ASSERT_EQ(d.set.trajectories.size(), 2u);
  EXPECT_EQ(d.set.size(), 100);
  ASSERT_EQ(d.set.obsDim(), 8);                           // 4 joints (the mimic finger included): position, velocity
  ASSERT_EQ(d.set.actDim(), 3);                           // 3 motors (the mimic finger has none)
  EXPECT_NEAR(d.set.obs(0, 49), 1.0, 0.3);                // the shoulder went towards its target
  EXPECT_NEAR(d.set.obs(3, 49), d.set.obs(2, 49), 1e-3);  // the fingers move together
  EXPECT_EQ(d.summary.policy, "pd-target 1.0,-1.2,0.03");
  rosbag::Bag b(bag, rosbag::bagmode::Read);
  rosbag::View states(b, rosbag::TopicQuery("/joint_states"));
  EXPECT_EQ(states.begin()->instantiate<sensor_msgs::JointState>()->name,
            (std::vector<std::string>{"shoulder", "elbow", "finger_left", "finger_right"}));

  const ToolRun no_effort = run(env + kRecord + args + " --pd-target 1,1,0 --output " + tempPath("y.bag"));
  EXPECT_EQ(no_effort.exit_code, 1);
  EXPECT_TRUE(contains(no_effort.output, "joint 'elbow' has no positive effort limit")) << no_effort.output;
  const ToolRun count = run(env + kRecord + args + " --default-effort 4 --pd-target 1,1 --output " + tempPath("y.bag"));
  EXPECT_EQ(count.exit_code, 1);
  EXPECT_TRUE(contains(count.output, "--pd-target has 2 values, the robot has 3 actuated joints")) << count.output;
  const ToolRun no_path = run("ROS_PACKAGE_PATH=/nonexistent " + kRecord + args +
                              " --default-effort 4 --pd-target 1,1,0 --output " + tempPath("y.bag"));
  EXPECT_EQ(no_path.exit_code, 1);
  EXPECT_TRUE(contains(no_path.output, "names package 'gail_vr', which is not on the ROS package path"))
      << no_path.output;
}
