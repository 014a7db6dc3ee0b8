// Lock-step throughput through sim_node vs. the in-process MujocoVecEnv (docs/ARCHITECTURE.md §7).
//
// Needs a running ROS master (bench/run_sim_bench.sh starts one if there is none). For every
// env count the benchmark starts its own sim_node (posix_spawn of the binary named by the
// compile definition GAIL_VR_SIM_NODE, or --node PATH) as /bench_sim_<N> with every parameter
// given explicitly (visualize off unless --visualize 1), connects, and then alternates short
// timed chunks: in-process (MujocoVecEnv, one thread) and through the node (ActionBatch out,
// StepBatch back, from this process), so that other load on the machine hits both alike. Both
// step the task with the same seed and the same pool of random actions in [-1, 1], i.e. the
// same trajectories. Reports env-steps/s of both, the ratio node / in-process and the time per
// batch (for the node: the full lock-step round trip), and the CPU time per batch (in-process:
// this process; node: this process + the node, from /proc) with its ratio. On a loaded machine
// the wall-clock ratio is skewed (the scheduler favours the node/client pair, which sleep in
// turn, over the in-process loop, which never sleeps): read the CPU ratio there.
//
//   bench_sim_node [--envs 1,16,64] [--seconds 6] [--chunk 0.25] [--task hopper]
//                  [--visualize 0|1] [--node PATH]
#include <ros/ros.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "../test/child_process.h"
#include "../test/ros/sim_client.h"
#include "cpu_time.h"
#include "gail_vr/ros/sim_conversions.h"
#include "gail_vr/sim/mujoco_vec_env.h"

using namespace gail_vr;
using Clock = std::chrono::steady_clock;

namespace {

struct Options {
  std::vector<int> envs = {1, 16, 64};
  double seconds = 6.0;  // per side and env count
  double chunk = 0.25;   // [s] alternation period
  std::string task = "hopper";
  bool visualize = false;
  std::string node = GAIL_VR_SIM_NODE;
};

[[noreturn]] void usage(const char* why) {
  std::fprintf(stderr,
               "bench_sim_node: %s\nusage: bench_sim_node [--envs 1,16,64] [--seconds 6] [--chunk 0.25] "
               "[--task hopper] [--visualize 0|1] [--node PATH]\n",
               why);
  std::exit(2);
}

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (i + 1 >= argc) usage(("missing value after " + a).c_str());
    const std::string v = argv[++i];
    if (a == "--envs") {
      o.envs.clear();
      std::stringstream s(v);
      std::string item;
      while (std::getline(s, item, ',')) o.envs.push_back(std::atoi(item.c_str()));
      if (o.envs.empty() || *std::min_element(o.envs.begin(), o.envs.end()) < 1) usage("--envs needs positive counts");
    } else if (a == "--seconds") {
      o.seconds = std::atof(v.c_str());
      if (!(o.seconds > 0)) usage("--seconds must be > 0");
    } else if (a == "--chunk") {
      o.chunk = std::atof(v.c_str());
      if (!(o.chunk > 0)) usage("--chunk must be > 0");
    } else if (a == "--task") {
      o.task = v;
    } else if (a == "--visualize") {
      o.visualize = v == "1" || v == "true";
    } else if (a == "--node") {
      o.node = v;
    } else {
      usage(("unknown option " + a).c_str());
    }
  }
  return o;
}

// Timed lock-step batches of one side; chunks of both sides alternate, so a change of the
// machine's load (other processes) hits both alike.
struct Side {
  int64_t batches = 0;
  double seconds = 0;      // wall clock
  double cpu_seconds = 0;  // CPU of this process, plus the node's for the node side
  double stepsPerSec(int n) const { return double(batches) * n / seconds; }
  double usPerBatch() const { return 1e6 * seconds / double(batches); }
  double cpuUsPerBatch() const { return 1e6 * cpu_seconds / double(batches); }
};

// Steps in chunks of 8 batches for at least `seconds`; adds batches, wall and CPU time to side.
template <class Step, class Cpu>
void timedRun(double seconds, Side& side, Step step, Cpu cpu) {
  const double cpu0 = cpu();
  const auto start = Clock::now();
  double elapsed = 0;
  int64_t b = 0;
  while (elapsed < seconds) {
    for (int k = 0; k < 8; ++k, ++b) step();
    elapsed = std::chrono::duration<double>(Clock::now() - start).count();
  }
  side.batches += b;
  side.seconds += elapsed;
  side.cpu_seconds += cpu() - cpu0;
}

class InProcess {
public:
  InProcess(MujocoVecEnv& env, const std::vector<Eigen::MatrixXd>& pool) : env_(env), pool_(pool) {
    Eigen::MatrixXd obs;
    env_.reset(obs);
    for (int k = 0; k < 20; ++k) step();  // warm-up
  }
  void run(double seconds, Side& side) {
    timedRun(
        seconds, side, [this] { step(); }, [] { return bench::processCpuSeconds(); });
  }

private:
  void step() { env_.step(pool_[size_t(k_++) % pool_.size()], out_); }
  MujocoVecEnv& env_;
  const std::vector<Eigen::MatrixXd>& pool_;
  StepResult out_;
  int64_t k_ = 0;
};

class ThroughNode {
public:
  ThroughNode(test::SimClient& sim, std::vector<gail_vr::ActionBatch>& pool, pid_t node)
      : sim_(sim), pool_(pool), node_(node) {
    gail_vr::StepBatch r0;
    if (!sim_.reset(r0)) {
      std::fprintf(stderr, "bench_sim_node: ~reset failed\n");
      std::exit(1);
    }
    for (int k = 0; k < 20; ++k) step();  // warm-up
  }
  void run(double seconds, Side& side) {
    timedRun(
        seconds, side, [this] { step(); },
        [this] { return bench::processCpuSeconds() + bench::childCpuSeconds(node_); });
  }

private:
  void step() {
    gail_vr::ActionBatch& m = pool_[size_t(seq_) % pool_.size()];
    m.seq = ++seq_;
    gail_vr::StepBatch::ConstPtr r = sim_.exchange(m, 10.0);
    if (!r || r->error) {
      std::fprintf(stderr, "bench_sim_node: seq %llu: %s\n", static_cast<unsigned long long>(seq_),
                   r ? r->error_message.c_str() : "no reply within 10 s");
      std::exit(1);
    }
  }
  test::SimClient& sim_;
  std::vector<gail_vr::ActionBatch>& pool_;
  pid_t node_;
  uint64_t seq_ = 0;
};

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "bench_sim_node", ros::init_options::AnonymousName | ros::init_options::NoSigintHandler);
  const Options o = parse(argc, argv);
  if (!ros::master::check()) {
    std::fprintf(stderr, "bench_sim_node: no ROS master at %s (start roscore, or use bench/run_sim_bench.sh)\n",
                 ros::master::getURI().c_str());
    return 1;
  }
  ros::NodeHandle nh;
  std::printf(
      "lock-step %s through sim_node vs. in-process MujocoVecEnv (1 thread), visualize %s, "
      "%.1f s per side in alternating chunks of %.2f s\n",
      o.task.c_str(), o.visualize ? "on" : "off", o.seconds, o.chunk);
  std::printf("%5s %14s %14s %7s | %10s %10s | %12s %12s %9s\n", "envs", "in-process", "node", "ratio", "in-proc",
              "node", "in-proc CPU", "node+client", "CPU ratio");
  std::printf("%5s %14s %14s %7s | %10s %10s | %12s %12s %9s\n", "", "[steps/s]", "[steps/s]", "", "[us/batch]",
              "[us/batch]", "[us/batch]", "CPU [us/b]", "");
  std::fflush(stdout);
  double ratio16 = -1;
  for (const int n : o.envs) {
    SimConfig c;
    c.task = o.task;
    c.model_dir = GAIL_VR_MODEL_DIR;
    c.num_envs = n;
    c.seed = 0;
    c.num_threads = 1;
    MujocoVecEnv local(c);
    Rng rng(1234);
    std::vector<Eigen::MatrixXd> pool(64);
    std::vector<gail_vr::ActionBatch> msgs(pool.size());
    for (size_t k = 0; k < pool.size(); ++k) {
      pool[k].resize(local.actDim(), n);
      for (Eigen::Index i = 0; i < pool[k].size(); ++i) pool[k].data()[i] = rng.uniform(-1, 1);
      actionsToMsg(pool[k], 0, 0, 0, msgs[k]);  // session: SimClient::exchange fills it in
    }

    const std::string name = "bench_sim_" + std::to_string(n);
    // Every parameter explicitly: private parameters of an earlier run stay on the server.
    test::ChildProcess node({o.node, "__name:=" + name, "_task:=" + o.task, "_num_envs:=" + std::to_string(n),
                             "_seed:=0", "_num_threads:=1", "_max_episode_steps:=0",
                             std::string("_visualize:=") + (o.visualize ? "true" : "false"), "_visualize_every:=1",
                             "_publish_clock:=false", "_model:="});
    test::SimClient sim(nh, "/" + name);
    const std::string problem = sim.waitReady(30);
    if (!problem.empty() || !node.running()) {
      std::fprintf(stderr, "bench_sim_node: %s\n", problem.empty() ? "sim_node exited" : problem.c_str());
      return 1;
    }
    // Both sides simulate the same trajectories (same seed, same actions, one reset each).
    InProcess a(local, pool);
    ThroughNode b(sim, msgs, node.pid());
    Side in_process, through_node;
    const int chunks = std::max(1, int(std::lround(o.seconds / o.chunk)));
    for (int k = 0; k < chunks; ++k) {
      a.run(o.chunk, in_process);
      b.run(o.chunk, through_node);
    }
    const double ratio = through_node.stepsPerSec(n) / in_process.stepsPerSec(n);
    if (n == 16) ratio16 = ratio;
    std::printf("%5d %14.0f %14.0f %7.3f | %10.1f %10.1f | %12.1f %12.1f %9.3f\n", n, in_process.stepsPerSec(n),
                through_node.stepsPerSec(n), ratio, in_process.usPerBatch(), through_node.usPerBatch(),
                in_process.cpuUsPerBatch(), through_node.cpuUsPerBatch(),
                in_process.cpuUsPerBatch() / through_node.cpuUsPerBatch());
    std::fflush(stdout);
  }
  if (ratio16 >= 0)
    std::printf("target node/in-process >= 0.8 at 16 envs: %s (%.3f)\n", ratio16 >= 0.8 ? "met" : "NOT met", ratio16);
  return 0;
}
