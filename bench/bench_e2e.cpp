// End-to-end throughput of a GAIL-VR training session (docs/ARCHITECTURE.md §7): env steps per second of full
// iterations (rollout + discriminator update + fake rewards + GAE + PPO) of gail_vr::Trainer with
// the default configuration of config/tasks/<task>.yaml + config/algorithms/gail_vr.yaml, on
// the expert demonstrations of data/demos/<task>.bag (readDemonstrations, 10 trajectories,
// subsample 20 as train.launch), in three set-ups with the same total env count:
//   in-process   MujocoVecEnv inside this process (~sim_mode in_process)
//   1 node       RosVecEnv over one sim_node with all envs
//   2 nodes      RosVecEnv over two sim_nodes with half the envs each (stepped concurrently)
// beside a bare env loop (MujocoVecEnv stepping uniform random actions, 1 thread, no learning).
// By default every env set steps on one thread (--threads) and the trainer pipelines its rollout
// in two env groups (--groups, ~env_groups), train_distributed.launch's defaults: so two nodes
// have two cores where one node has one, and the in-process trainer has what one node has.
//
// Needs a ROS master and the trainer parameters under --params (bench/run_e2e_bench.sh starts a
// private master and loads the two YAML files there). The sim_nodes are children of this process
// (posix_spawn of the binary named by GAIL_VR_SIM_NODE or --node). The set-ups run in rounds, one
// iteration each per round, in a rotating order, so that the machine's other load hits them
// alike; the figures are medians over the rounds, after one warm-up iteration each. Besides the
// wall clock it reports the CPU seconds per iteration (this process + its sim_nodes, from /proc)
// and the share of the wall time spent waiting for env steps.
//
//   bench_e2e [--rounds 5] [--envs 16] [--threads 1] [--groups 2] [--task hopper]
//             [--params /bench_e2e/trainer] [--demos PATH] [--node PATH] [--seed 0]
#include <ros/ros.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "../test/child_process.h"
#include "cpu_time.h"
#include "gail_vr/demo/bag_reader.h"
#include "gail_vr/ros/ros_vec_env.h"
#include "gail_vr/ros/trainer_ros.h"
#include "gail_vr/sim/mujoco_env.h"
#include "gail_vr/sim/mujoco_vec_env.h"

using namespace gail_vr;
using Clock = std::chrono::steady_clock;

namespace {

struct Options {
  int rounds = 5;
  int envs = 16;
  int threads = 1;  // stepping threads: in-process env and each sim_node
  std::string task = "hopper";
  std::string params = "/bench_e2e/trainer";
  std::string demos;  // default: <source>/data/demos/<task>.bag
  std::string node = GAIL_VR_SIM_NODE;
  uint64_t seed = 0;
  int groups = 2;  // the trainer's env_groups
};

[[noreturn]] void usage(const std::string& why) {
  std::fprintf(stderr,
               "bench_e2e: %s\nusage: bench_e2e [--rounds 5] [--envs 16] [--threads 1] [--groups 2] [--task hopper] "
               "[--params /bench_e2e/trainer] [--demos PATH] [--node PATH] [--seed 0]\n",
               why.c_str());
  std::exit(2);
}

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a.rfind("__", 0) == 0 || a.find(":=") != std::string::npos) continue;  // ROS remappings
    if (i + 1 >= argc) usage("missing value after " + a);
    const std::string v = argv[++i];
    if (a == "--rounds")
      o.rounds = std::atoi(v.c_str());
    else if (a == "--envs")
      o.envs = std::atoi(v.c_str());
    else if (a == "--threads")
      o.threads = std::atoi(v.c_str());
    else if (a == "--task")
      o.task = v;
    else if (a == "--params")
      o.params = v;
    else if (a == "--demos")
      o.demos = v;
    else if (a == "--node")
      o.node = v;
    else if (a == "--seed")
      o.seed = std::strtoull(v.c_str(), nullptr, 10);
    else if (a == "--groups")
      o.groups = std::atoi(v.c_str());
    else
      usage("unknown option " + a);
  }
  if (o.rounds < 1) usage("--rounds must be >= 1");
  if (o.envs < 2 || o.envs % 2) usage("--envs must be even and >= 2 (two nodes get half each)");
  if (o.threads < 1) usage("--threads must be >= 1");
  if (o.groups < 1) usage("--groups must be >= 1");
  if (o.demos.empty()) o.demos = std::string(GAIL_VR_SOURCE_DIR) + "/data/demos/" + o.task + ".bag";
  return o;
}

// Forwards to another VecEnv and adds up the wall time spent in its step calls (the rollout's
// env share; with pipelining, the time the trainer waits for or hands off steps).
class TimedVecEnv : public VecEnv {
public:
  explicit TimedVecEnv(VecEnv& env) : env_(env) {}
  int numEnvs() const override { return env_.numEnvs(); }
  int obsDim() const override { return env_.obsDim(); }
  int actDim() const override { return env_.actDim(); }
  Eigen::VectorXd actionLow() const override { return env_.actionLow(); }
  Eigen::VectorXd actionHigh() const override { return env_.actionHigh(); }
  bool canTerminate() const override { return env_.canTerminate(); }
  void reset(Eigen::MatrixXd& obs) override { env_.reset(obs); }
  void stepRange(int first, const Eigen::MatrixXd& actions, StepResult& out) override {
    timed([&] { env_.stepRange(first, actions, out); });
  }
  void startStep(int first, const Eigen::MatrixXd& actions) override {
    timed([&] { env_.startStep(first, actions); });
  }
  void finishStep(int first, StepResult& out) override {
    timed([&] { env_.finishStep(first, out); });
  }
  double takeStepSeconds() {
    const double s = step_seconds_;
    step_seconds_ = 0;
    return s;
  }

private:
  template <class F>
  void timed(F f) {
    const auto t0 = Clock::now();
    f();
    step_seconds_ += std::chrono::duration<double>(Clock::now() - t0).count();
  }
  VecEnv& env_;
  double step_seconds_ = 0;
};

struct Samples {
  std::vector<double> rate, seconds, cpu, env_share;
  void add(double steps, double wall, double cpu_s, double env_s) {
    rate.push_back(steps / wall);
    seconds.push_back(wall);
    cpu.push_back(cpu_s);
    env_share.push_back(env_s / wall);
  }
};

double median(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// A set-up: its env, the Trainer on it, and the pids whose CPU time it uses besides this process.
struct Setup {
  std::string name;
  std::unique_ptr<VecEnv> env;
  std::unique_ptr<TimedVecEnv> timed;
  std::unique_ptr<Trainer> trainer;
  std::vector<pid_t> nodes;
  Samples samples;
};

double nodesCpu(const std::vector<pid_t>& pids) {
  double s = 0;
  for (pid_t p : pids) s += bench::childCpuSeconds(p);
  return s;
}

void runIteration(Setup& s, bool record) {
  const double cpu0 = bench::processCpuSeconds() + nodesCpu(s.nodes);
  s.timed->takeStepSeconds();
  const auto t0 = Clock::now();
  const IterationStats st = s.trainer->iterate();
  const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
  const double cpu = bench::processCpuSeconds() + nodesCpu(s.nodes) - cpu0;
  const double env_s = s.timed->takeStepSeconds();
  if (!std::isfinite(st.d_loss) || !std::isfinite(st.advantage_variance))
    std::fprintf(stderr, "bench_e2e: %s: non-finite statistics at iteration %lld\n", s.name.c_str(),
                 (long long)st.iteration);
  if (record) s.samples.add(double(s.trainer->buffer().size()), wall, cpu, env_s);
}

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "bench_e2e", ros::init_options::AnonymousName);
  const Options o = parse(argc, argv);
  installMujocoHandlers();
  if (!ros::master::check()) {
    std::fprintf(stderr, "bench_e2e: no ROS master at %s (use bench/run_e2e_bench.sh)\n",
                 ros::master::getURI().c_str());
    return 1;
  }
  ros::NodeHandle nh, pnh(o.params);
  if (!pnh.hasParam("num_steps")) {
    std::fprintf(stderr, "bench_e2e: no trainer parameters under %s (bench/run_e2e_bench.sh loads them)\n",
                 o.params.c_str());
    return 1;
  }
  TrainerConfig config;
  try {
    config = loadTrainerRosConfig(pnh).trainer;
    config.env_groups = o.groups;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_e2e: %s\n", e.what());
    return 1;
  }

  BagReadOptions read;
  read.bags = {o.demos};
  LoadedDemonstrations loaded = readDemonstrations(read);
  Rng demo_rng(o.seed);
  const int num_trajectories = int(std::min<int64_t>(10, loaded.summary.num_trajectories));
  const Demonstrations demos = selectTrajectories(loaded, num_trajectories, 20, demo_rng);

  // The simulator nodes, every parameter explicit (private parameters of earlier runs stay).
  auto startNode = [&](const std::string& name, int n, uint64_t seed) {
    return std::make_unique<test::ChildProcess>(
        std::vector<std::string>{o.node, "__name:=" + name, "_task:=" + o.task, "_num_envs:=" + std::to_string(n),
                                 "_seed:=" + std::to_string(seed), "_num_threads:=" + std::to_string(o.threads),
                                 "_max_episode_steps:=0", "_visualize:=false", "_publish_clock:=false", "_model:="});
  };
  const int half = o.envs / 2;
  std::vector<std::unique_ptr<test::ChildProcess>> nodes;
  nodes.push_back(startNode("bench_e2e_sim_all", o.envs, o.seed));
  nodes.push_back(startNode("bench_e2e_sim_half0", half, o.seed));
  nodes.push_back(startNode("bench_e2e_sim_half1", half, o.seed + 1000));

  SimConfig sim;
  sim.task = o.task;
  sim.model_dir = GAIL_VR_MODEL_DIR;
  sim.num_envs = o.envs;
  sim.seed = o.seed;
  sim.num_threads = o.threads;

  std::vector<Setup> setups(3);
  try {
    setups[0].name = "in-process";
    setups[0].env = std::make_unique<MujocoVecEnv>(sim);
    RosVecEnvConfig rc;
    rc.connect_timeout = 60;
    rc.step_timeout = 60;
    setups[1].name = "1 node x " + std::to_string(o.envs);
    rc.sim_namespaces = {"/bench_e2e_sim_all"};
    setups[1].env = std::make_unique<RosVecEnv>(nh, rc);
    setups[1].nodes = {nodes[0]->pid()};
    setups[2].name = "2 nodes x " + std::to_string(half);
    rc.sim_namespaces = {"/bench_e2e_sim_half0", "/bench_e2e_sim_half1"};
    setups[2].env = std::make_unique<RosVecEnv>(nh, rc);
    setups[2].nodes = {nodes[1]->pid(), nodes[2]->pid()};
    for (Setup& s : setups) {
      s.timed = std::make_unique<TimedVecEnv>(*s.env);
      s.trainer = std::make_unique<Trainer>(config, *s.timed, &demos, o.seed);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_e2e: %s\n", e.what());
    return 1;
  }

  // The bare loop: same env count, 1 thread, random actions, one "iteration" = num_steps batches.
  SimConfig bare_cfg = sim;
  bare_cfg.num_threads = 1;
  MujocoVecEnv bare(bare_cfg);
  Rng action_rng(o.seed + 7);
  Eigen::MatrixXd actions(bare.actDim(), o.envs), obs;
  StepResult step;
  bare.reset(obs);
  Samples bare_samples;
  auto bareChunk = [&](bool record) {
    const double cpu0 = bench::processCpuSeconds();
    const auto t0 = Clock::now();
    for (int t = 0; t < config.num_steps; ++t) {
      for (Eigen::Index i = 0; i < actions.size(); ++i) actions.data()[i] = action_rng.uniform(-1, 1);
      bare.step(actions, step);
    }
    const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
    if (record) bare_samples.add(double(o.envs) * config.num_steps, wall, bench::processCpuSeconds() - cpu0, wall);
  };

  std::printf(
      "end-to-end GAIL-VR on %s: %d envs x %d steps = %d samples per iteration; policy/value %s, "
      "discriminator %s, PPO %d epochs x %d minibatches; %d demo trajectories (%ld pairs); "
      "%d stepping thread(s) per env set; %d env groups; %d rounds after 1 warm-up\n",
      o.task.c_str(), o.envs, config.num_steps, o.envs * config.num_steps,
      [&] {
        std::string s;
        for (int h : config.policy_hidden) s += (s.empty() ? "" : "x") + std::to_string(h);
        return s;
      }()
          .c_str(),
      [&] {
        std::string s;
        for (int h : config.discriminator.hidden) s += (s.empty() ? "" : "x") + std::to_string(h);
        return s;
      }()
          .c_str(),
      config.ppo.epochs, config.ppo.minibatches, num_trajectories, long(demos.size()), o.threads, config.env_groups,
      o.rounds);
  std::fflush(stdout);

  bareChunk(false);
  for (Setup& s : setups) runIteration(s, false);
  for (int r = 0; r < o.rounds; ++r) {
    bareChunk(true);
    for (size_t k = 0; k < setups.size(); ++k) runIteration(setups[(k + size_t(r)) % setups.size()], true);
    std::fprintf(stderr, "bench_e2e: round %d/%d done\n", r + 1, o.rounds);
  }

  std::printf("\n%-18s %14s %10s %10s %12s %10s\n", "set-up", "env-steps/s", "min", "max", "s/iteration", "CPU-s/it");
  std::printf("%-18s %14s %10s %10s %12s %10s %s\n", "", "(median)", "", "", "(median)", "(median)",
              "env-step share of wall");
  auto row = [&](const std::string& name, const Samples& s) {
    std::printf("%-18s %14.0f %10.0f %10.0f %12.3f %10.3f %.2f\n", name.c_str(), median(s.rate),
                *std::min_element(s.rate.begin(), s.rate.end()), *std::max_element(s.rate.begin(), s.rate.end()),
                median(s.seconds), median(s.cpu), median(s.env_share));
  };
  row("bare env loop", bare_samples);
  for (const Setup& s : setups) row(s.name, s.samples);

  const double bare_rate = median(bare_samples.rate), in_rate = median(setups[0].samples.rate),
               one_rate = median(setups[1].samples.rate), two_rate = median(setups[2].samples.rate);
  std::printf("\nratios (medians):\n");
  std::printf("  in-process / bare env loop  %.3f   target >= 0.5: %s\n", in_rate / bare_rate,
              in_rate / bare_rate >= 0.5 ? "met" : "NOT met");
  std::printf("  1 node / in-process         %.3f   target >= 0.8: %s\n", one_rate / in_rate,
              one_rate / in_rate >= 0.8 ? "met" : "NOT met");
  std::printf("  2 nodes / 1 node            %.3f   (%s)\n", two_rate / one_rate,
              two_rate > one_rate ? "two nodes faster" : "two nodes not faster");
  std::printf("  CPU-s per iteration, 1 node / in-process %.3f\n",
              median(setups[1].samples.cpu) / median(setups[0].samples.cpu));
  std::fflush(stdout);
  setups.clear();  // RosVecEnvs before their nodes
  nodes.clear();
  return 0;
}
