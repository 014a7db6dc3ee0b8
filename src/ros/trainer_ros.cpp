#include "gail_vr/ros/trainer_ros.h"

#include "gail_vr/demo/demo_msgs.h"

#include <diagnostic_msgs/DiagnosticArray.h>
#include <ros/package.h>
#include <std_msgs/Float64.h>
#include <fcntl.h>
#include <spawn.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <numeric>

#include <gail_vr/GetDemonstrations.h>
#include <gail_vr/RewardStats.h>
#include <gail_vr/TrainingStats.h>

#include "gail_vr/core/stats_log.h"
#include "gail_vr/demo/conversions.h"
#include "gail_vr/ros/ros_vec_env.h"
#include "gail_vr/sim/mujoco_vec_env.h"

namespace gail_vr {

namespace {
void makeDirs(const std::string& path) {
  std::string partial;
  for (size_t i = 0; i <= path.size(); ++i) {
    if (i == path.size() || path[i] == '/') {
      if (!partial.empty() && ::mkdir(partial.c_str(), 0755) != 0 && errno != EEXIST)
        throw std::runtime_error("cannot create directory " + partial + ": " + std::strerror(errno));
    }
    if (i < path.size()) partial += path[i];
  }
}

// Runs argv (argv[0] looked up in PATH) without a shell, so that no character of an argument
// (a quote in output_dir) can become a command; its stdout goes to /dev/null. Returns the exit
// status, -1 when it could not be started or did not exit normally.
int runWithoutShell(const std::vector<std::string>& argv) {
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  pid_t pid;
  const int err = posix_spawnp(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (err != 0) return -1;
  int status;
  while (::waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// An exclusive lock on dir/.lock (released by the kernel however the process ends), holding the
// owner's pid: a second session on the directory would truncate the first one's CSV.
int lockOutputDir(const std::string& dir) {
  const std::string path = dir + "/.lock";
  const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW, 0644);
  if (fd < 0) throw ConfigError(paramLabel("output_dir") + ": cannot open " + path + ": " + std::strerror(errno));
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    char owner[32] = {0};
    const ssize_t n = ::pread(fd, owner, sizeof owner - 1, 0);
    ::close(fd);
    throw ConfigError(paramLabel("output_dir") + ": " + dir + " is in use by another trainer (pid " +
                      (n > 0 ? std::string(owner, size_t(n)) : std::string("?")) + ", " + path + ")");
  }
  const std::string pid = std::to_string(::getpid());
  if (::ftruncate(fd, 0) != 0 || ::pwrite(fd, pid.data(), pid.size(), 0) != ssize_t(pid.size()))
    ROS_WARN("%s: cannot write the pid into the lock", path.c_str());
  return fd;
}

// What a checkpoint records of the demonstrations a session trained on.
std::string demonstrationsId(const Demonstrations& demos) {
  const uint64_t hash = fnv1a(reinterpret_cast<const char*>(demos.obs.data()), sizeof(double) * demos.obs.size()) ^
                        fnv1a(reinterpret_cast<const char*>(demos.actions.data()), sizeof(double) * demos.actions.size());
  char id[96];
  std::snprintf(id, sizeof id, "%zu trajectories, %ld pairs, fnv1a %016llx", demos.trajectories.size(),
                long(demos.size()), (unsigned long long)hash);
  return id;
}

bool fileExists(const std::string& path) {
  struct stat st;
  return ::stat(path.c_str(), &st) == 0;
}

// Keeps the header and the first `rows` rows of a progress.csv (one row per iteration, in order):
// rows written after the checkpoint a run resumes from belong to iterations it runs again.
void keepCsvRows(const std::string& path, int64_t rows) {
  std::ifstream in(path);
  std::string kept, line;
  int64_t n = -1;  // the header is row -1
  while (n < rows && std::getline(in, line)) {
    kept += line + '\n';
    ++n;
  }
  if (n < rows)
    ROS_WARN("%s has %lld rows, the checkpoint is at iteration %lld: the missing rows stay missing", path.c_str(),
             (long long)std::max<int64_t>(n, 0), (long long)rows);
  if (!std::getline(in, line)) return;  // nothing past the checkpoint
  in.close();
  const std::string tmp = path + ".tmp";
  std::ofstream out(tmp, std::ios::trunc);
  out << kept;
  out.close();
  if (!out || std::rename(tmp.c_str(), path.c_str()) != 0)
    throw std::runtime_error("cannot rewrite " + path + " to the checkpoint's " + std::to_string(rows) + " rows");
  ROS_INFO("%s: rows after iteration %lld dropped (they are run again)", path.c_str(), (long long)rows);
}

double mean(const std::vector<double>& v) { return std::accumulate(v.begin(), v.end(), 0.0) / double(v.size()); }
double stddev(const std::vector<double>& v) {
  const double m = mean(v);
  double s = 0;
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / double(v.size()));
}

}  // namespace

TrainerRos::~TrainerRos() {
  if (output_lock_ >= 0) ::close(output_lock_);
}

TrainerRos::TrainerRos(ros::NodeHandle nh, ros::NodeHandle pnh)
    : nh_(nh), pnh_(pnh), config_(loadTrainerRosConfig(pnh)), learning_params_(learningParams(pnh)) {
  stats_pub_ = pnh_.advertise<gail_vr::TrainingStats>("stats", 10);
  rewards_pub_ = pnh_.advertise<gail_vr::RewardStats>("rewards", 10);
  adv_var_pub_ = pnh_.advertise<std_msgs::Float64>("advantage_variance", 10);
  d_loss_pub_ = pnh_.advertise<std_msgs::Float64>("d_loss", 10);
  diag_pub_ = nh_.advertise<diagnostic_msgs::DiagnosticArray>("/diagnostics", 10);
  save_srv_ = pnh_.advertiseService("save_checkpoint", &TrainerRos::onSaveCheckpoint, this);
}

bool TrainerRos::onSaveCheckpoint(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
  // The loop writes it after the current iteration; wait for that (bounded) and report. A call
  // that arrives after the loop or is pending when it ends is answered at once: a waiting
  // callback would hold the process's exit (the spinner joins it).
  std::unique_lock<std::mutex> lock(save_mutex_);
  const long before = saves_done_;
  save_requested_ = true;
  if (!save_cv_.wait_for(lock, std::chrono::minutes(10), [&] { return saves_done_ > before || loop_over_; })) {
    res.success = false;
    res.message = "no checkpoint within 10 minutes (is training stalled?)";
    return true;
  }
  if (saves_done_ == before) {
    res.success = false;
    res.message = "the training loop has ended; " + (last_save_.empty() ? "no checkpoint was written" : last_save_);
    return true;
  }
  res.success = true;
  res.message = last_save_;
  return true;
}

Demonstrations TrainerRos::fetchDemonstrations() {
  const std::string& srv_name = config_.node.demo_service;
  ROS_INFO("waiting for demonstrations from %s", srv_name.c_str());
  if (!ros::service::waitForService(srv_name, ros::Duration(config_.node.connect_timeout)))
    throw std::runtime_error("demonstration service " + srv_name + " did not appear within " +
                             std::to_string(config_.node.connect_timeout) + " s (is demo_node running?)");
  gail_vr::GetDemonstrations srv;
  // pending: the node is still loading its bags (live: waiting for episodes); ask again.
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(config_.node.demo_timeout);
  for (;;) {
    if (!ros::service::call(srv_name, srv)) throw std::runtime_error("calling " + srv_name + " failed");
    if (srv.response.ok || !srv.response.pending) break;
    ROS_INFO_THROTTLE(5, "demonstrations from %s pending: %s", srv_name.c_str(), srv.response.error_message.c_str());
    if (!ros::ok()) throw std::runtime_error("shutdown while waiting for demonstrations from " + srv_name);
    if (ros::WallTime::now() > deadline)
      throw std::runtime_error("demonstrations from " + srv_name + " still pending after ~demo_timeout " +
                               std::to_string(config_.node.demo_timeout) + " s: " + srv.response.error_message);
    ros::WallDuration(0.1).sleep();
  }
  if (!srv.response.ok) throw std::runtime_error(srv_name + " refused: " + srv.response.error_message);
  return demonstrationsFromMsg(srv.response.dataset, srv_name);
}

void TrainerRos::publish(const IterationStats& s) {
  const ros::Time now = ros::Time::now();
  gail_vr::TrainingStats m;
  m.header.stamp = now;
  m.algorithm = algorithmName(config_.trainer.algorithm);
  m.iteration = s.iteration;
  m.env_steps = s.env_steps;
  m.env_steps_per_sec = s.env_steps_per_sec;
  m.learning_rate = s.learning_rate;
  m.episodes = s.episodes;
  m.diverged_envs = s.diverged_envs;
  m.true_return = s.true_return;
  m.d_loss = s.d_loss;
  m.disc_gp = s.disc_gp;
  m.vr_term = s.vr_term;
  m.vr_scale = vrScaleName(config_.trainer.vr_scale);
  m.disc_expert_accuracy = s.disc_expert_accuracy;
  m.disc_policy_accuracy = s.disc_policy_accuracy;
  m.reward_mean = s.reward_mean;
  m.reward_std = s.reward_std;
  m.reward_median = s.reward_median;
  m.reward_min = s.reward_min;
  m.reward_max = s.reward_max;
  m.reward_histogram = s.reward_histogram;
  m.advantage_variance = s.advantage_variance;
  m.value_loss = s.ppo.value_loss;
  m.policy_loss = s.ppo.policy_loss;
  m.policy_grad_norm = s.ppo.policy_grad_norm;
  m.entropy = s.ppo.entropy;
  m.approx_kl = s.ppo.approx_kl;
  m.clip_fraction = s.ppo.clip_fraction;
  m.explained_variance = s.ppo.explained_variance;
  m.bc_train_nll = s.bc.train_nll;
  m.bc_validation_nll = s.bc.validation_nll;
  stats_pub_.publish(m);

  gail_vr::RewardStats r;
  r.header.stamp = now;
  r.iteration = s.iteration;
  r.mean = s.reward_mean;
  r.std = s.reward_std;
  r.median = s.reward_median;
  r.min = s.reward_min;
  r.max = s.reward_max;
  r.histogram = s.reward_histogram;
  rewards_pub_.publish(r);

  std_msgs::Float64 f;
  f.data = s.advantage_variance;
  adv_var_pub_.publish(f);
  f.data = s.d_loss;
  d_loss_pub_.publish(f);

  diagnostic_msgs::DiagnosticArray diag;
  diag.header.stamp = now;
  diagnostic_msgs::DiagnosticStatus st;
  st.name = ros::this_node::getName() + ": training";
  st.hardware_id = "gail_vr";
  const bool finite = std::isfinite(s.d_loss) && std::isfinite(s.advantage_variance) && std::isfinite(s.ppo.value_loss);
  const bool saturated = isAdversarial(config_.trainer.algorithm) && s.disc_expert_accuracy > 0.99 &&
                         s.disc_policy_accuracy > 0.99;
  st.level = !finite ? diagnostic_msgs::DiagnosticStatus::ERROR
                     : saturated ? diagnostic_msgs::DiagnosticStatus::WARN : diagnostic_msgs::DiagnosticStatus::OK;
  st.message = !finite ? "non-finite training statistics"
                       : saturated ? "discriminator separates perfectly: the fake rewards carry little signal"
                                   : "training";
  auto kv = [&st](const std::string& k, double v) {
    diagnostic_msgs::KeyValue p;
    p.key = k;
    p.value = std::to_string(v);
    st.values.push_back(p);
  };
  kv("iteration", double(s.iteration));
  kv("env_steps", double(s.env_steps));
  kv("env_steps_per_sec", s.env_steps_per_sec);
  kv("true_return", s.true_return);
  kv("d_loss", s.d_loss);
  kv("advantage_variance", s.advantage_variance);
  diag.status.push_back(st);
  diag_pub_.publish(diag);
}

void TrainerRos::stampSession(Checkpoint& ck) const {
  ck.putBytes("task", trainer_task_);
  ck.putBytes("session.learning_params", learning_params_);
  ck.putBytes("session.demonstrations", demonstrations_id_);
}

void TrainerRos::checkResumable(const Checkpoint& ck, const std::string& path) const {
  // Tasks of one shape (walker2d and half_cheetah are both 17 / 6) would load and then restore
  // one model's simulator state into another's.
  if (ck.has("task") && ck.getBytes("task") != trainer_task_)
    throw ConfigError(paramLabel("resume") + ": " + path + " was written by a session on task '" + ck.getBytes("task") +
                      "', this one runs '" + trainer_task_ + "'");
  std::string changes;
  if (ck.has("session.learning_params")) {
    const std::string params = learningParamChanges(ck.getBytes("session.learning_params"), learning_params_);
    if (!params.empty()) changes = "other learning parameters (" + params + ")";
  }
  if (ck.has("session.demonstrations") && ck.getBytes("session.demonstrations") != demonstrations_id_)
    changes += std::string(changes.empty() ? "" : " and ") + "other demonstrations (" +
               ck.getBytes("session.demonstrations") + " -> " + demonstrations_id_ + ")";
  if (changes.empty()) return;
  if (!config_.node.resume_force)
    throw ConfigError(paramLabel("resume") + ": " + path + " was written with " + changes +
                      "; set ~resume_force true to resume anyway");
  ROS_WARN("resuming despite %s (~resume_force)", changes.c_str());
}

void TrainerRos::saveCheckpoint(Trainer& trainer) {
  Checkpoint ck;
  trainer.save(ck);
  stampSession(ck);
  const std::string path = config_.node.output_dir + "/checkpoint.ck";
  ck.write(path);
  std::lock_guard<std::mutex> lock(save_mutex_);
  save_requested_ = false;
  ++saves_done_;
  last_save_ = "wrote " + path + " at iteration " + std::to_string(trainer.iteration());
  save_cv_.notify_all();
}

int TrainerRos::run() {
  const TrainerNodeOptions& o = config_.node;
  // ~save_checkpoint, two threads so that calls do not queue behind each other; the lock-step
  // replies have their own queue.
  ros::AsyncSpinner spinner(2);
  spinner.start();
  struct LoopOver {  // however run() leaves, waiting ~save_checkpoint calls are answered
    TrainerRos& t;
    ~LoopOver() {
      std::lock_guard<std::mutex> lock(t.save_mutex_);
      t.loop_over_ = true;
      t.save_cv_.notify_all();
    }
  } loop_over{*this};

  std::unique_ptr<VecEnv> env;
  try {
    makeDirs(o.output_dir);
    output_lock_ = lockOutputDir(o.output_dir);
    if (o.sim_mode == SimMode::InProcess) {
      SimConfig sim = o.sim;
      if (sim.model_dir.empty()) sim.model_dir = ros::package::getPath("gail_vr") + "/models";
      env = std::make_unique<MujocoVecEnv>(sim);
      trainer_task_ = sim.task;
    } else {
      RosVecEnvConfig rc;
      rc.sim_namespaces = o.sim_namespaces;
      rc.connect_timeout = o.connect_timeout;
      rc.step_timeout = o.step_timeout;
      auto ros_env = std::make_unique<RosVecEnv>(nh_, rc);
      if (!o.sim.task.empty() && o.sim.task != ros_env->task())
        throw ConfigError(paramLabel("task") + " is '" + o.sim.task + "' but the simulators run '" + ros_env->task() + "'");
      trainer_task_ = ros_env->task();
      env = std::move(ros_env);
    }
    ROS_INFO("task %s: %d envs (%s), obs %d, act %d", trainer_task_.c_str(), env->numEnvs(),
             o.sim_mode == SimMode::Ros ? "ros" : "in_process",
             env->obsDim(), env->actDim());

    Demonstrations demos;
    if (config_.trainer.algorithm != Algorithm::Ppo) {
      demos = fetchDemonstrations();
      ROS_INFO("demonstrations: %zu trajectories, %ld pairs, mean return %.2f", demos.trajectories.size(),
               long(demos.size()), demos.meanReturn());
      demonstrations_id_ = demonstrationsId(demos);
    }
    Trainer trainer(config_.trainer, *env, config_.trainer.algorithm == Algorithm::Ppo ? nullptr : &demos, o.seed);
    const std::string ck_path = o.output_dir + "/checkpoint.ck";
    if (o.resume) {
      if (!fileExists(ck_path)) throw ConfigError(paramLabel("resume") + " is true but " + ck_path + " does not exist");
      const Checkpoint ck = Checkpoint::read(ck_path);
      checkResumable(ck, ck_path);
      trainer.load(ck);
      ROS_INFO("resumed from %s at iteration %lld (%lld env steps)", ck_path.c_str(), (long long)trainer.iteration(),
               (long long)trainer.envSteps());
    }
    const std::string csv_path = o.output_dir + "/progress.csv";
    const bool append = o.resume && fileExists(csv_path);
    if (append) keepCsvRows(csv_path, trainer.iteration());
    csv_.open(csv_path, append ? std::ios::app : std::ios::trunc);
    if (!csv_) throw std::runtime_error("cannot write " + csv_path);
    if (!append) csv_ << csvHeader(config_.trainer.reward_histogram_bins) << '\n';

    const auto start = std::chrono::steady_clock::now();
    const int64_t start_steps = trainer.envSteps();
    // A simulator lost mid-iteration leaves the trainer half-way through a rollout (iteration
    // counter, RNG, observations advanced): the failure path saves the state after the last
    // completed iteration instead, which is also what progress.csv ends with.
    const bool ros_mode = o.sim_mode == SimMode::Ros;
    Checkpoint completed;
    if (ros_mode) trainer.save(completed);
    auto saveCompleted = [&] {
      stampSession(completed);
      completed.write(ck_path);
    };
    auto warnShutdown = [&](int64_t iteration) {
      // Not ROS_WARN: after SIGINT roscpp has shut rosconsole down and that output would be lost.
      std::fprintf(stderr, "[ WARN] %s: shutdown at iteration %lld: wrote %s (resume with resume:=true)\n",
                   ros::this_node::getName().c_str(), (long long)iteration, ck_path.c_str());
    };
    try {
      while (!trainer.done() && ros::ok()) {
        const IterationStats s = trainer.iterate();
        if (ros_mode) trainer.save(completed);
        const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        const double rate = double(s.env_steps - start_steps) / std::max(secs, 1e-9);
        std::printf("%s\n", progressLine(s, config_.trainer.total_env_steps, rate).c_str());
        std::fflush(stdout);
        csv_ << csvRow(s) << '\n';
        csv_.flush();
        if (!csv_)
          throw std::runtime_error("cannot write iteration " + std::to_string(s.iteration) + " to " + csv_path +
                                   " (disk full?); the last checkpoint in " + o.output_dir + " is kept");
        publish(s);
        bool requested;
        {
          std::lock_guard<std::mutex> lock(save_mutex_);
          requested = save_requested_;
        }
        if (requested || (o.checkpoint_every > 0 && s.iteration % o.checkpoint_every == 0)) saveCheckpoint(trainer);
      }
    } catch (const SimulatorLost& e) {
      ROS_ERROR("%s", e.what());
      saveCompleted();
      ROS_ERROR("training stopped: wrote %s at iteration %lld; fix the simulator and restart with resume:=true",
                ck_path.c_str(), (long long)completed.getInt("iteration"));
      return 1;
    } catch (const SessionInterrupted&) {
      // Ctrl-C mid-rollout: the state after the last completed iteration is the one to resume.
      saveCompleted();
      warnShutdown(completed.getInt("iteration"));
      return 0;
    } catch (const TrainingDiverged& e) {
      // Nothing of the diverged iteration is saved: what is on disk is the last finite state.
      const std::string kept = fileExists(ck_path) ? ck_path + " (iteration " +
                                                         std::to_string(Checkpoint::read(ck_path).getInt("iteration")) +
                                                         ") is the last finite state"
                                                   : "no checkpoint had been written";
      ROS_ERROR("%s: %s; %s", ros::this_node::getName().c_str(), e.what(), kept.c_str());
      return 1;
    }
    saveCheckpoint(trainer);
    if (!trainer.done()) {
      warnShutdown(trainer.iteration());
      return 0;
    }
    finish(trainer, *env, demos);
  } catch (const ConfigError&) {
    throw;
  } catch (const std::exception& e) {
    ROS_ERROR("%s: %s", ros::this_node::getName().c_str(), e.what());
    return 1;
  }
  return 0;
}

void TrainerRos::finish(Trainer& trainer, VecEnv& env, const Demonstrations& demos) {
  const TrainerNodeOptions& o = config_.node;
  std::string result;
  char line[512];
  std::snprintf(line, sizeof line, "task %s, algorithm %s, seed %llu, %lld env steps, %lld iterations\n",
                trainer_task_.c_str(), algorithmName(config_.trainer.algorithm).c_str(),
                (unsigned long long)o.seed, (long long)trainer.envSteps(), (long long)trainer.iteration());
  result += line;
  if (o.eval_episodes > 0) {
    Rng rng(o.seed + 1);
    const std::vector<double> ret = evaluatePolicy(trainer.policy(), trainer.obsNormalizer(), env, o.eval_episodes, true, rng);
    const std::vector<double> rnd = evaluateRandom(env, o.eval_episodes, rng);
    std::snprintf(line, sizeof line, "policy return %.2f +- %.2f over %d episodes (mean actions)\n", mean(ret),
                  stddev(ret), o.eval_episodes);
    result += line;
    std::snprintf(line, sizeof line, "random policy return %.2f +- %.2f\n", mean(rnd), stddev(rnd));
    result += line;
    const double expert = demos.size() > 0 ? demos.meanReturn() : std::nan("");
    if (std::isfinite(expert) && expert != mean(rnd)) {
      std::snprintf(line, sizeof line, "expert (demonstrations) return %.2f\nnormalized score %.3f\n", expert,
                    (mean(ret) - mean(rnd)) / (expert - mean(rnd)));
      result += line;
    }
  }
  if (o.plots) {
    const std::string script = ros::package::getPath("gail_vr") + "/scripts/plot_run.sh";
    if (runWithoutShell({"bash", script, o.output_dir}) == 0)
      result += "plots: " + o.output_dir + "/*.png\n";
    else
      ROS_WARN("plotting failed: bash %s %s", script.c_str(), o.output_dir.c_str());
  }
  result += "checkpoint: " + o.output_dir + "/checkpoint.ck\ncsv: " + o.output_dir + "/progress.csv\n";
  // Written whole, then renamed: result.txt is the session's last file, and whoever waits for it
  // (a test, the study runner) must never read it half-written.
  const std::string path = o.output_dir + "/result.txt", tmp = path + ".tmp." + std::to_string(::getpid());
  std::ofstream out(tmp);
  out << result;
  out.close();
  if (!out || std::rename(tmp.c_str(), path.c_str()) != 0)
    throw std::runtime_error("cannot write " + path + " (disk full?)");
  std::printf("\n=== result ===\n%s", result.c_str());
  std::fflush(stdout);
}

}  // namespace gail_vr
