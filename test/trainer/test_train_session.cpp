// rostest client of a training session (test/trainer/train_session.test):
//  - the launched session (sim_node + demo_node + trainer_node, ros mode) publishes ~stats,
//    ~rewards, ~advantage_variance, ~d_loss and /diagnostics with finite, consistent values every
//    iteration and leaves checkpoint.ck, progress.csv (one row per iteration), result.txt and plots;
//  - an in-process twin of the same session (same seed and parameters, MuJoCo inside the trainer)
//    gives bitwise the same progress.csv rows and checkpoint;
//  - a trainer whose simulator node is killed (SIGKILL) or stalls (SIGSTOP) mid-training exits
//    within ~step_timeout + a margin with exit code 1, names the simulator's namespace and writes
//    a final checkpoint.
//
// Compile definitions: GAIL_VR_TRAINER_NODE, GAIL_VR_SIM_NODE (the binaries).
#include "gail_vr/demo/demo_msgs.h"

#include <diagnostic_msgs/DiagnosticArray.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <std_msgs/Float64.h>
#include <std_srvs/Trigger.h>

#include <atomic>
#include <cmath>
#include <mutex>
#include <thread>

#include <gail_vr/GetDemonstrations.h>
#include <gail_vr/RewardStats.h>
#include <gail_vr/TrainingStats.h>

#include "trainer_test_util.h"

#ifndef GAIL_VR_TRAINER_NODE
#error "GAIL_VR_TRAINER_NODE must name the trainer_node binary"
#endif
#ifndef GAIL_VR_SIM_NODE
#error "GAIL_VR_SIM_NODE must name the sim_node binary"
#endif

using namespace gail_vr;
using test::ChildProcess;
using test::TempDir;
using test::waitUntil;

namespace {

const std::string kTrainer = "/trainer";  // the launched session's trainer
const std::string kDemoService = "/demo/get_demonstrations";

// Everything the launched trainer published, as received.
struct Received {
  std::mutex mu;
  std::vector<gail_vr::TrainingStats> stats;
  std::vector<gail_vr::RewardStats> rewards;
  std::vector<double> advantage_variance, d_loss;
  std::vector<diagnostic_msgs::DiagnosticStatus> diagnostics;  // the trainer's statuses only
  int gate_calls = 0;
  bool gate_saw_all_connections = false;
};
Received g_rx;
std::vector<ros::Subscriber> g_subs;
ros::Subscriber g_diag_sub;

int intParam(const std::string& name) {
  int v = -1;
  EXPECT_TRUE(ros::param::get(name, v)) << "no parameter " << name;
  return v;
}
std::string stringParam(const std::string& name) {
  std::string v;
  EXPECT_TRUE(ros::param::get(name, v)) << "no parameter " << name;
  return v;
}

// The nodes the master lists as publishers of topic.
std::vector<std::string> publishersOf(const std::string& topic) {
  XmlRpc::XmlRpcValue args, result, payload;
  args[0] = ros::this_node::getName();
  std::vector<std::string> out;
  if (!ros::master::execute("getSystemState", args, result, payload, true)) return out;
  XmlRpc::XmlRpcValue& pubs = payload[0];
  for (int i = 0; i < pubs.size(); ++i)
    if (std::string(pubs[i][0]) == topic)
      for (int j = 0; j < pubs[i][1].size(); ++j) out.push_back(std::string(pubs[i][1][j]));
  return out;
}

bool allConnected() {
  for (const ros::Subscriber& s : g_subs)
    if (s.getNumPublishers() == 0) return false;
  const std::vector<std::string> diag_pubs = publishersOf("/diagnostics");
  if (std::find(diag_pubs.begin(), diag_pubs.end(), kTrainer) == diag_pubs.end()) return false;
  return g_diag_sub.getNumPublishers() >= diag_pubs.size();
}

// The trainer's ~demo_service: forwards to /demo once every subscription of this client is
// connected to the trainer, so the session cannot publish anything before we listen.
bool onGate(gail_vr::GetDemonstrations::Request& req, gail_vr::GetDemonstrations::Response& res) {
  const bool connected = waitUntil(allConnected, 30);
  {
    std::lock_guard<std::mutex> l(g_rx.mu);
    if (++g_rx.gate_calls == 1) g_rx.gate_saw_all_connections = connected;
  }
  gail_vr::GetDemonstrations srv;
  srv.request = req;
  if (!ros::service::waitForService(kDemoService, ros::Duration(30)) || !ros::service::call(kDemoService, srv)) {
    res.ok = false;
    res.error_message = "test gate: calling " + kDemoService + " failed";
    return true;
  }
  res = srv.response;
  return true;
}

template <typename M>
ros::Subscriber subscribe(ros::NodeHandle& nh, const std::string& topic,
                          const boost::function<void(const typename M::ConstPtr&)>& callback) {
  return nh.subscribe<M>(topic, 1000, callback);
}

void subscribeSession(ros::NodeHandle& nh) {
  g_subs.push_back(
      subscribe<gail_vr::TrainingStats>(nh, kTrainer + "/stats", [](const gail_vr::TrainingStats::ConstPtr& m) {
        std::lock_guard<std::mutex> l(g_rx.mu);
        g_rx.stats.push_back(*m);
      }));
  g_subs.push_back(
      subscribe<gail_vr::RewardStats>(nh, kTrainer + "/rewards", [](const gail_vr::RewardStats::ConstPtr& m) {
        std::lock_guard<std::mutex> l(g_rx.mu);
        g_rx.rewards.push_back(*m);
      }));
  g_subs.push_back(
      subscribe<std_msgs::Float64>(nh, kTrainer + "/advantage_variance", [](const std_msgs::Float64::ConstPtr& m) {
        std::lock_guard<std::mutex> l(g_rx.mu);
        g_rx.advantage_variance.push_back(m->data);
      }));
  g_subs.push_back(subscribe<std_msgs::Float64>(nh, kTrainer + "/d_loss", [](const std_msgs::Float64::ConstPtr& m) {
    std::lock_guard<std::mutex> l(g_rx.mu);
    g_rx.d_loss.push_back(m->data);
  }));
  g_diag_sub = subscribe<diagnostic_msgs::DiagnosticArray>(nh, "/diagnostics",
                                                           [](const diagnostic_msgs::DiagnosticArray::ConstPtr& m) {
                                                             std::lock_guard<std::mutex> l(g_rx.mu);
                                                             for (const auto& s : m->status)
                                                               if (s.name.rfind(kTrainer + ":", 0) == 0)
                                                                 g_rx.diagnostics.push_back(s);
                                                           });
}

// The launched session's output_dir once the trainer has finished (result.txt is its last file).
std::string finishedSessionDir() {
  static std::string dir;
  static bool waited = false, finished = false;
  if (!waited) {
    waited = true;
    dir = stringParam(kTrainer + "/output_dir");
    finished = waitUntil([] { return test::fileExists(dir + "/result.txt"); }, 150);
  }
  return finished ? dir : std::string();
}

int64_t expectedIterations() {
  const int total = intParam(kTrainer + "/total_env_steps"), num_envs = intParam("/sim/num_envs"),
            num_steps = intParam(kTrainer + "/num_steps");
  EXPECT_EQ(total % (num_envs * num_steps), 0) << "the test wants whole iterations";
  return total / (num_envs * num_steps);
}

double diagValue(const diagnostic_msgs::DiagnosticStatus& s, const std::string& key) {
  for (const auto& kv : s.values)
    if (kv.key == key) return std::strtod(kv.value.c_str(), nullptr);
  return std::nan("");
}

}  // namespace

TEST(TrainSession, PublishesFiniteStatisticsAndWritesOutputs) {
  const std::string dir = finishedSessionDir();
  ASSERT_FALSE(dir.empty()) << "the session did not write result.txt";
  const int64_t iterations = expectedIterations();
  const int num_envs = intParam("/sim/num_envs"), num_steps = intParam(kTrainer + "/num_steps");
  const int64_t per_iteration = int64_t(num_envs) * num_steps;
  const int bins = 20;  // the trainer's default reward_histogram_bins
  EXPECT_EQ(iterations, 16);
  // The last messages were published before result.txt; let them arrive.
  waitUntil(
      [&] {
        std::lock_guard<std::mutex> l(g_rx.mu);
        return int64_t(g_rx.stats.size()) >= iterations && int64_t(g_rx.rewards.size()) >= iterations &&
               int64_t(g_rx.d_loss.size()) >= iterations && int64_t(g_rx.advantage_variance.size()) >= iterations;
      },
      10);

  std::lock_guard<std::mutex> l(g_rx.mu);
  // One call, or more when /demo answered "pending" (still reading its bag) and the trainer asked
  // again; the first already saw every connection.
  EXPECT_GE(g_rx.gate_calls, 1);
  EXPECT_TRUE(g_rx.gate_saw_all_connections);
  RecordProperty("stats_messages", int(g_rx.stats.size()));

  // Counts: at least 2 of each; with the gate, exactly one per iteration.
  ASSERT_GE(g_rx.stats.size(), 2u);
  ASSERT_GE(g_rx.rewards.size(), 2u);
  ASSERT_GE(g_rx.d_loss.size(), 2u);
  ASSERT_GE(g_rx.advantage_variance.size(), 2u);
  ASSERT_GE(g_rx.diagnostics.size(), 2u);
  EXPECT_EQ(int64_t(g_rx.stats.size()), iterations);
  EXPECT_EQ(int64_t(g_rx.rewards.size()), iterations);
  EXPECT_EQ(int64_t(g_rx.d_loss.size()), iterations);
  EXPECT_EQ(int64_t(g_rx.advantage_variance.size()), iterations);
  EXPECT_EQ(int64_t(g_rx.diagnostics.size()), iterations);

  int episodes = 0;
  for (size_t k = 0; k < g_rx.stats.size(); ++k) {
    const gail_vr::TrainingStats& s = g_rx.stats[k];
    SCOPED_TRACE("stats message " + std::to_string(k));
    EXPECT_EQ(s.iteration, int64_t(k) + 1);
    EXPECT_EQ(s.env_steps, s.iteration * per_iteration);
    EXPECT_EQ(s.algorithm, "gail_vr");
    for (double v :
         {s.learning_rate, s.d_loss, s.vr_term, s.disc_expert_accuracy, s.disc_policy_accuracy, s.reward_mean,
          s.reward_std, s.reward_median, s.reward_min, s.reward_max, s.advantage_variance, s.value_loss, s.policy_loss,
          s.policy_grad_norm, s.entropy, s.approx_kl, s.clip_fraction, s.explained_variance, s.env_steps_per_sec})
      EXPECT_TRUE(std::isfinite(v)) << v;
    episodes += s.episodes;
    if (episodes > 0) {
      EXPECT_TRUE(std::isfinite(s.true_return)) << "after " << episodes << " episodes";
    }
    EXPECT_GT(s.learning_rate, 0);
    EXPECT_GT(s.d_loss, 0);  // a BCE
    EXPECT_GE(s.vr_term, 0);
    EXPECT_GE(s.disc_expert_accuracy, 0);
    EXPECT_LE(s.disc_expert_accuracy, 1);
    EXPECT_GE(s.disc_policy_accuracy, 0);
    EXPECT_LE(s.disc_policy_accuracy, 1);
    EXPECT_GT(s.advantage_variance, 0);
    EXPECT_GE(s.value_loss, 0);
    EXPECT_GE(s.policy_grad_norm, 0);
    EXPECT_GE(s.clip_fraction, 0);
    EXPECT_LE(s.clip_fraction, 1);
    EXPECT_GT(s.env_steps_per_sec, 0);
    EXPECT_GE(s.reward_min, 0);  // -log(1 - D) > 0
    EXPECT_LE(s.reward_min, s.reward_median);
    EXPECT_LE(s.reward_median, s.reward_max);
    EXPECT_EQ(int(s.reward_histogram.size()), bins);
    // The same iteration on the other topics.
    ASSERT_LT(k, g_rx.rewards.size());
    const gail_vr::RewardStats& r = g_rx.rewards[k];
    EXPECT_EQ(r.iteration, s.iteration);
    EXPECT_EQ(r.mean, s.reward_mean);
    EXPECT_EQ(r.std, s.reward_std);
    EXPECT_EQ(r.median, s.reward_median);
    EXPECT_EQ(r.min, s.reward_min);
    EXPECT_EQ(r.max, s.reward_max);
    EXPECT_EQ(r.histogram, s.reward_histogram);
    double count = 0;
    for (double c : r.histogram) {
      EXPECT_GE(c, 0);
      count += c;
    }
    EXPECT_EQ(count, double(per_iteration)) << "every rollout sample falls in one bin";
    EXPECT_EQ(g_rx.d_loss[k], s.d_loss);
    EXPECT_EQ(g_rx.advantage_variance[k], s.advantage_variance);
  }
  EXPECT_GT(episodes, 0) << "hopper episodes end within a few hundred random steps";

  for (const auto& d : g_rx.diagnostics) {
    EXPECT_EQ(d.hardware_id, "gail_vr");
    EXPECT_NE(d.level, diagnostic_msgs::DiagnosticStatus::ERROR) << d.message;
    EXPECT_TRUE(std::isfinite(diagValue(d, "d_loss")));
    EXPECT_TRUE(std::isfinite(diagValue(d, "advantage_variance")));
  }
  EXPECT_EQ(diagValue(g_rx.diagnostics.back(), "iteration"), double(iterations));
  EXPECT_EQ(diagValue(g_rx.diagnostics.back(), "env_steps"), double(iterations * per_iteration));

  // checkpoint.ck: readable, at the end of training.
  Checkpoint ck;
  ASSERT_NO_THROW(ck = Checkpoint::read(dir + "/checkpoint.ck"));
  EXPECT_EQ(ck.getInt("iteration"), iterations);
  EXPECT_EQ(ck.getInt("env_steps"), iterations * per_iteration);
  EXPECT_EQ(ck.getInt("num_envs"), num_envs);
  EXPECT_EQ(ck.getInt("obs_dim"), 11);
  EXPECT_EQ(ck.getInt("act_dim"), 3);
  EXPECT_EQ(ck.getBytes("algorithm"), "gail_vr");
  EXPECT_EQ(ck.getBytes("task"), "hopper");
  const Eigen::VectorXd policy = ck.get("policy", -1);
  EXPECT_GT(policy.size(), (11 * 16 + 16 * 16 + 16 * 3));  // [16, 16] hidden (tiny.yaml), + biases, log-std
  EXPECT_TRUE(policy.allFinite());

  // progress.csv: one row per iteration, matching the published statistics.
  const test::Csv csv = test::readCsv(dir + "/progress.csv");
  ASSERT_EQ(int64_t(csv.rows.size()), iterations);
  ASSERT_GE(csv.column("hist_19"), 0);
  EXPECT_EQ(csv.column("hist_20"), -1);
  for (size_t k = 0; k < csv.rows.size(); ++k) {
    EXPECT_EQ(csv.rows[k].size(), csv.columns.size()) << "row " << k;
    EXPECT_EQ(csv.value(k, "iteration"), double(k + 1));
    EXPECT_EQ(csv.value(k, "env_steps"), double((k + 1) * per_iteration));
    if (k < g_rx.stats.size()) {
      EXPECT_NEAR(csv.value(k, "d_loss"), g_rx.stats[k].d_loss, 1e-8 * std::fabs(g_rx.stats[k].d_loss));
      EXPECT_NEAR(csv.value(k, "advantage_variance"), g_rx.stats[k].advantage_variance,
                  1e-8 * std::fabs(g_rx.stats[k].advantage_variance));
    }
  }

  const std::string result = test::readText(dir + "/result.txt");
  EXPECT_NE(result.find("task hopper, algorithm gail_vr, seed 3, " + std::to_string(iterations * per_iteration) +
                        " env steps, " + std::to_string(iterations) + " iterations"),
            std::string::npos)
      << result;
  EXPECT_NE(result.find("policy return"), std::string::npos) << result;
  if (std::system("command -v gnuplot > /dev/null 2>&1") == 0) {
    EXPECT_NE(result.find("plots: "), std::string::npos) << result;
    for (const char* png : {"d_loss.png", "advantage_variance.png", "return.png"})
      EXPECT_TRUE(test::fileExists(dir + "/" + png)) << png;
  }
  // output_dir ends in "/run 1'; touch <its parent>/injected; echo '": no shell ever read it.
  const size_t cut = dir.find("/run 1'");
  ASSERT_NE(cut, std::string::npos) << dir;
  EXPECT_FALSE(test::fileExists(dir.substr(0, cut) + "/injected"));
}

TEST(TrainSession, InProcessTwinGivesBitwiseTheSameRun) {
  const std::string session = finishedSessionDir();
  ASSERT_FALSE(session.empty()) << "the session did not write result.txt";
  TempDir dir("gail_vr_test_inprocess");
  // Every parameter of the launched trainer, with the simulator inside the trainer: same task,
  // seed (the sim node's seed is the trainer's, train_session.test), num_envs; another thread count.
  XmlRpc::XmlRpcValue params;
  ASSERT_TRUE(ros::param::get(kTrainer, params));
  ASSERT_EQ(intParam("/sim/seed"), int(params["seed"]));
  params["sim_mode"] = "in_process";
  params["num_envs"] = intParam("/sim/num_envs");
  params["num_threads"] = 1;
  params["demo_service"] = kDemoService;
  params["output_dir"] = dir.path();
  params["plots"] = false;
  params["eval_episodes"] = 0;
  ros::param::set("/trainer_inprocess", params);
  ChildProcess trainer({GAIL_VR_TRAINER_NODE, "__name:=trainer_inprocess"}, dir / "trainer.log");
  ASSERT_TRUE(trainer.wait(120)) << "in-process trainer still running:\n" << trainer.log();
  ASSERT_EQ(trainer.status(), 0) << trainer.log();
  RecordProperty("in_process_seconds", std::to_string(trainer.secondsToExit()));

  const test::Csv ros_csv = test::readCsv(session + "/progress.csv"), local_csv = test::readCsv(dir / "progress.csv");
  ASSERT_EQ(ros_csv.rows.size(), local_csv.rows.size());
  ASSERT_EQ(ros_csv.columns, local_csv.columns);
  for (size_t k = 0; k < ros_csv.rows.size(); ++k)
    EXPECT_EQ(test::compareRows(ros_csv, k, local_csv, k), "") << "iteration " << k + 1;

  // Checkpoints entry by entry, bit for bit; env_state is the in-process simulator's own state
  // (a RosVecEnv has none to save).
  const auto a = test::checkpointEntries(session + "/checkpoint.ck");
  const auto b = test::checkpointEntries(dir / "checkpoint.ck");
  ASSERT_TRUE(a.count("policy") && b.count("policy"));
  EXPECT_TRUE(a.at("policy") == b.at("policy")) << "policy parameters differ";
  EXPECT_EQ(test::compareCheckpoints(a, b, {"env_state"}), "");
  if (HasFailure()) dir.keep();
}

namespace {
// A trainer (parameters /trainer_lost from train_session.test) on a simulator node of its own;
// after two iterations the node gets `sig` (SIGKILL: dies, SIGSTOP: stalls). With `interrupt`
// the trainer gets SIGINT while it waits for the stalled node: a clean stop, not a failure.
void simulatorLoss(const std::string& sim_name, int sig, bool interrupt = false) {
  TempDir dir("gail_vr_test_" + sim_name);
  const std::string ns = "/" + sim_name;
  double step_timeout = 0;
  ASSERT_TRUE(ros::param::get("/trainer_lost/step_timeout", step_timeout));
  ChildProcess sim(
      {GAIL_VR_SIM_NODE, "__name:=" + sim_name, "_task:=hopper", "_num_envs:=2", "_seed:=1", "_visualize:=false"},
      dir / "sim.log");
  ros::NodeHandle nh;
  std::atomic<int> stats{0};
  ros::Subscriber sub = nh.subscribe<gail_vr::TrainingStats>("/trainer_lost/stats", 100,
                                                             [&](const gail_vr::TrainingStats::ConstPtr&) { ++stats; });
  ChildProcess trainer(
      {GAIL_VR_TRAINER_NODE, "__name:=trainer_lost", "_sim_namespaces:=" + ns, "_output_dir:=" + dir.path()},
      dir / "trainer.log");
  const std::string ck_path = dir / "checkpoint.ck";
  ASSERT_TRUE(waitUntil([&] { return stats >= 2 || !trainer.running(); }, 90)) << trainer.log();
  ASSERT_FALSE(!trainer.running()) << "the trainer stopped by itself:\n" << trainer.log();
  EXPECT_FALSE(test::fileExists(ck_path)) << "checkpoint_every is 0: no checkpoint before the end";

  const auto lost = test::SteadyClock::now();
  sim.signal(sig);
  std::thread save_call;  // with interrupt: a ~save_checkpoint call waiting when SIGINT comes
  std_srvs::Trigger trigger;
  if (interrupt) {
    save_call = std::thread([&] { ros::service::call("/trainer_lost/save_checkpoint", trigger); });
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    trainer.signal(SIGINT);
  }
  const bool exited = trainer.wait(step_timeout + 60);
  if (save_call.joinable()) save_call.join();
  if (sig == SIGSTOP) sim.signal(SIGKILL);
  ASSERT_TRUE(exited) << "the trainer hangs after its simulator " << ns << " got signal " << sig;
  const double seconds = std::chrono::duration<double>(trainer.exitTime() - lost).count();
  ::testing::Test::RecordProperty("seconds_to_exit", std::to_string(seconds));
  const std::string log = trainer.log();
  EXPECT_LE(seconds, step_timeout + 4.0) << log;  // the wait, one iteration's learning, the checkpoint
  Checkpoint ck;
  ASSERT_NO_THROW(ck = Checkpoint::read(ck_path)) << log;
  if (interrupt) {
    EXPECT_EQ(trainer.status(), 0) << log;
    EXPECT_NE(log.find("shutdown at iteration " + std::to_string(ck.getInt("iteration")) + ": wrote " + ck_path),
              std::string::npos)
        << log;
    EXPECT_EQ(log.find("did not answer"), std::string::npos) << log;
    EXPECT_FALSE(trigger.response.success) << trigger.response.message;
  } else {
    EXPECT_EQ(trainer.status(), 1) << log;
    EXPECT_NE(log.find("simulator " + ns + " did not answer step"), std::string::npos) << log;
    EXPECT_NE(log.find("training stopped: wrote " + ck_path), std::string::npos) << log;
  }

  // The final checkpoint: at the last iteration that completed (= the CSV's last row).
  const test::Csv csv = test::readCsv(dir / "progress.csv");
  EXPECT_GE(ck.getInt("iteration"), 2);
  EXPECT_EQ(ck.getInt("iteration"), int64_t(csv.rows.size()));
  EXPECT_EQ(ck.getInt("env_steps"), ck.getInt("iteration") * 2 * intParam("/trainer_lost/num_steps"));
  EXPECT_FALSE(test::fileExists(dir / "result.txt")) << "a failed session has no result";
  if (::testing::Test::HasFailure()) dir.keep();
}
}  // namespace

TEST(TrainSession, KilledSimulatorStopsTheTrainerWithACheckpoint) { simulatorLoss("sim_killed", SIGKILL); }

TEST(TrainSession, StalledSimulatorStopsTheTrainerWithACheckpoint) { simulatorLoss("sim_stalled", SIGSTOP); }

TEST(TrainSession, CtrlCWhileWaitingForTheSimulatorIsACleanStop) { simulatorLoss("sim_paused", SIGSTOP, true); }

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_train_session");
  ros::NodeHandle nh;
  ros::AsyncSpinner spinner(3);  // subscriptions and the gate (which blocks while it waits)
  spinner.start();
  subscribeSession(nh);
  ros::ServiceServer gate = nh.advertiseService("/session_gate/get_demonstrations", onGate);
  const int result = RUN_ALL_TESTS();
  if (result == 0) {  // on a failure the session's files stay for inspection
    std::error_code ec;
    const std::string dir = finishedSessionDir();
    // The whole /tmp/<anon> directory: output_dir's slashes (in its shell-looking tail) made
    // directories below it too.
    const size_t cut = dir.find("/run 1'");
    if (cut != std::string::npos) std::filesystem::remove_all(dir.substr(0, cut), ec);
  }
  g_subs.clear();
  g_diag_sub.shutdown();
  return result;
}
