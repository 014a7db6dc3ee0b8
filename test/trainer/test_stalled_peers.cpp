// rostest client of the trainer's deadlines (test/trainer/stalled_peers.test): a peer that has
// accepted the connection but never answers (SIGSTOP) must not hang the trainer. Each peer in
// turn, stopped before or during a session:
//  - a sim_node before the trainer asks its get_task_info (~connect_timeout), before its reset
//    (stopped while the trainer gets its demonstrations; ~step_timeout) and after an iteration
//    (a step; ~step_timeout);
//  - a demo_node before the trainer asks it for the demonstrations (~connect_timeout);
//  - dagger's expert, a policy_node serving get_actions, after an iteration (~step_timeout).
// The trainer exits 1 within the deadline + kMargin, its log names the call, the peer and the
// parameter with its value, and where training had started checkpoint.ck loads and holds the
// last completed iteration (progress.csv's last row).
//
// Compile definitions: GAIL_VR_TRAINER_NODE, GAIL_VR_SIM_NODE, GAIL_VR_DEMO_NODE,
// GAIL_VR_POLICY_NODE (the binaries), GAIL_VR_SOURCE_DIR.
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <atomic>
#include <map>

#include <gail_vr/GetDemonstrations.h>

#include "trainer_test_util.h"

using namespace gail_vr;
using test::ChildProcess;
using test::TempDir;

namespace {

const double kConnectTimeout = 2, kStepTimeout = 3;  // stalled_peers.test
// After the deadline: the failure checkpoint and the exit; when the clock starts before the
// trainer does, its start-up too.
const double kMargin = 5;
const std::string kSource = GAIL_VR_SOURCE_DIR;

// A test's directory, kept for inspection when the test has failed, however it ends.
struct TestDir : TempDir {
  using TempDir::TempDir;
  ~TestDir() {
    if (::testing::Test::HasFailure()) keep();
  }
};

// SIGSTOPs a peer on stop(), and SIGCONTs it however the test ends, so that its ChildProcess
// can end it (a stopped process does not act on SIGINT).
class Stall {
public:
  explicit Stall(ChildProcess& peer) : peer_(peer) {}
  ~Stall() { peer_.signal(SIGCONT); }
  void stop() {
    since_ = test::SteadyClock::now();
    peer_.signal(SIGSTOP);
  }
  test::SteadyClock::time_point since() const { return since_; }

private:
  ChildProcess& peer_;
  test::SteadyClock::time_point since_;
};

ChildProcess startSim(const std::string& name, const TempDir& dir) {
  return ChildProcess(
      {GAIL_VR_SIM_NODE, "__name:=" + name, "_task:=hopper", "_num_envs:=2", "_seed:=1", "_visualize:=false"},
      dir / "sim.log");
}

bool servicesUp(const std::vector<std::string>& services) {
  for (const std::string& s : services)
    if (!ros::service::waitForService(s, ros::Duration(30))) return false;
  return true;
}

XmlRpc::XmlRpcValue simNamespaces(const std::string& ns) {
  XmlRpc::XmlRpcValue list;
  list[0] = ns;
  return list;
}

// A trainer `name` with the parameters under `template_ns`, the overrides, and dir as output_dir.
ChildProcess startTrainer(const std::string& name, const std::string& template_ns, const TempDir& dir,
                          std::map<std::string, XmlRpc::XmlRpcValue> overrides) {
  overrides["output_dir"] = dir.path();
  test::copyParams(template_ns, "/" + name, overrides);
  return ChildProcess({GAIL_VR_TRAINER_NODE, "__name:=" + name}, dir / "trainer.log");
}

// Until the trainer has written its first progress.csv row; false if it ended before.
bool firstIteration(ChildProcess& trainer, const TempDir& dir) {
  const auto iterated = [&] { return !test::readCsv(dir / "progress.csv").rows.empty(); };
  return test::waitUntil([&] { return iterated() || !trainer.running(); }, 60) && trainer.running();
}

// The trainer, its peer stalled since `since`: exit 1 within deadline + kMargin, not before the
// deadline, with each of `expect` in its log.
void expectStopped(ChildProcess& trainer, test::SteadyClock::time_point since, double deadline,
                   const std::vector<std::string>& expect) {
  const bool exited = trainer.wait(deadline + kMargin + 10);
  ASSERT_TRUE(exited) << "the trainer hangs:\n" << trainer.describe();
  const double seconds = std::chrono::duration<double>(trainer.exitTime() - since).count();
  ::testing::Test::RecordProperty("seconds_to_exit", std::to_string(seconds));
  const std::string log = trainer.log();
  EXPECT_EQ(trainer.status(), 1) << log;
  EXPECT_LE(seconds, deadline + kMargin) << log;
  // (A call in flight when the peer stopped started a little before.)
  EXPECT_GE(seconds, deadline - 0.5) << "it stopped before the deadline:\n" << log;
  for (const std::string& e : expect) EXPECT_NE(log.find(e), std::string::npos) << "no '" << e << "' in:\n" << log;
}

// Training had started: the failure path wrote the last completed iteration, and it loads.
void expectFailureCheckpoint(const TempDir& dir, const std::string& log) {
  Checkpoint ck;
  ASSERT_NO_THROW(ck = Checkpoint::read(dir / "checkpoint.ck")) << log;
  EXPECT_GE(ck.getInt("iteration"), 1);
  EXPECT_EQ(ck.getInt("iteration"), int64_t(test::readCsv(dir / "progress.csv").rows.size()));
  EXPECT_NE(log.find("training stopped: wrote " + dir / "checkpoint.ck"), std::string::npos) << log;
  EXPECT_FALSE(test::fileExists(dir / "result.txt")) << "a failed session has no result";
}

// The demonstration service of the reset case: stops the simulator (once), then forwards to /demo.
std::atomic<Stall*> g_stall_on_demonstrations{nullptr};
bool onGate(gail_vr::GetDemonstrations::Request& req, gail_vr::GetDemonstrations::Response& res) {
  if (Stall* s = g_stall_on_demonstrations.load()) {
    s->stop();
    g_stall_on_demonstrations = nullptr;  // after stop(): the test then reads since()
  }
  gail_vr::GetDemonstrations srv;
  srv.request = req;
  if (!ros::service::call("/demo/get_demonstrations", srv)) return false;
  res = srv.response;
  return true;
}

}  // namespace

TEST(StalledPeers, SimulatorStoppedBeforeTheSession) {
  TestDir dir("gail_vr_test_stall_sim_info");
  ChildProcess sim = startSim("stall_sim_info", dir);
  ASSERT_TRUE(servicesUp({"/stall_sim_info/reset", "/stall_sim_info/get_task_info"})) << sim.describe();
  Stall stall(sim);
  stall.stop();
  ChildProcess trainer = startTrainer("stall_trainer_info", "/stall_template", dir,
                                      {{"sim_namespaces", simNamespaces("/stall_sim_info")}});
  ASSERT_NO_FATAL_FAILURE(expectStopped(
      trainer, stall.since(), kConnectTimeout,
      {"simulator /stall_sim_info: /stall_sim_info/get_task_info did not answer within ~connect_timeout 2 s"}));
  EXPECT_FALSE(test::fileExists(dir / "checkpoint.ck")) << "nothing was trained";
}

TEST(StalledPeers, SimulatorStoppedBeforeItsReset) {
  TestDir dir("gail_vr_test_stall_sim_reset");
  ChildProcess sim = startSim("stall_sim_reset", dir);
  ASSERT_TRUE(servicesUp({"/stall_sim_reset/reset", "/stall_sim_reset/get_task_info"})) << sim.describe();
  Stall stall(sim);
  g_stall_on_demonstrations = &stall;  // the trainer has its task info and topics then
  ChildProcess trainer = startTrainer("stall_trainer_reset", "/stall_template", dir,
                                      {{"sim_namespaces", simNamespaces("/stall_sim_reset")},
                                       {"demo_service", std::string("/stall_gate/get_demonstrations")}});
  const bool asked = test::waitUntil([&] { return !g_stall_on_demonstrations || !trainer.running(); }, 60);
  g_stall_on_demonstrations = nullptr;
  ASSERT_TRUE(asked && trainer.running()) << "no demonstrations asked for:\n" << trainer.describe();
  ASSERT_NO_FATAL_FAILURE(
      expectStopped(trainer, stall.since(), kStepTimeout,
                    {"simulator /stall_sim_reset: /stall_sim_reset/reset did not answer within ~step_timeout 3 s"}));
  EXPECT_FALSE(test::fileExists(dir / "checkpoint.ck")) << "nothing was trained";
}

TEST(StalledPeers, SimulatorStoppedDuringTheSession) {
  TestDir dir("gail_vr_test_stall_sim_step");
  ChildProcess sim = startSim("stall_sim_step", dir);
  ASSERT_TRUE(servicesUp({"/stall_sim_step/reset", "/stall_sim_step/get_task_info"})) << sim.describe();
  Stall stall(sim);
  ChildProcess trainer = startTrainer("stall_trainer_step", "/stall_template", dir,
                                      {{"sim_namespaces", simNamespaces("/stall_sim_step")}});
  ASSERT_TRUE(firstIteration(trainer, dir)) << trainer.describe();
  stall.stop();
  ASSERT_NO_FATAL_FAILURE(expectStopped(
      trainer, stall.since(), kStepTimeout,
      {"simulator /stall_sim_step did not answer step ", " within ~step_timeout 3 s (is the node alive?"}));
  expectFailureCheckpoint(dir, trainer.log());
}

TEST(StalledPeers, DemoNodeStoppedWhenAsked) {
  TestDir dir("gail_vr_test_stall_demo");
  ChildProcess demo({GAIL_VR_DEMO_NODE, "__name:=stall_demo", "_bags:=" + kSource + "/data/demos/hopper.bag",
                     "_task:=hopper", "_num_trajectories:=4", "_subsample:=20"},
                    dir / "demo.log");
  ASSERT_TRUE(servicesUp({"/stall_demo/get_demonstrations"})) << demo.describe();
  Stall stall(demo);
  stall.stop();
  ChildProcess trainer = startTrainer("stall_trainer_demo", "/stall_template", dir,
                                      {{"sim_mode", std::string("in_process")},
                                       {"num_envs", 2},
                                       {"num_threads", 1},
                                       {"demo_service", std::string("/stall_demo/get_demonstrations")}});
  ASSERT_NO_FATAL_FAILURE(expectStopped(
      trainer, stall.since(), kConnectTimeout,
      {"the demonstration node: /stall_demo/get_demonstrations did not answer within ~connect_timeout 2 s"}));
  EXPECT_FALSE(test::fileExists(dir / "checkpoint.ck")) << "nothing was trained";
}

TEST(StalledPeers, DaggerExpertStoppedAfterAnIteration) {
  TestDir dir("gail_vr_test_stall_expert");
  ChildProcess expert(
      {GAIL_VR_POLICY_NODE, "__name:=stall_expert", "_policy:=" + kSource + "/data/experts/hopper.ck", "_serve:=true"},
      dir / "expert.log");
  ASSERT_TRUE(servicesUp({"/stall_expert/get_actions"})) << expert.describe();
  Stall stall(expert);
  ChildProcess trainer = startTrainer("stall_trainer_expert", "/stall_dagger_template", dir,
                                      {{"expert_service", std::string("/stall_expert/get_actions")}});
  ASSERT_TRUE(firstIteration(trainer, dir)) << trainer.describe();
  stall.stop();
  ASSERT_NO_FATAL_FAILURE(
      expectStopped(trainer, stall.since(), kStepTimeout,
                    {"dagger's expert: /stall_expert/get_actions did not answer within ~step_timeout 3 s"}));
  expectFailureCheckpoint(dir, trainer.log());
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_stalled_peers");
  ros::NodeHandle nh;
  ros::AsyncSpinner spinner(2);
  spinner.start();
  ros::ServiceServer gate = nh.advertiseService("/stall_gate/get_demonstrations", onGate);
  if (!ros::service::waitForService("/demo/get_demonstrations", ros::Duration(60))) {
    ADD_FAILURE() << "no /demo/get_demonstrations";
    return 1;
  }
  return RUN_ALL_TESTS();
}
