#include "gail_vr/ros/trainer_ros.h"

#include "gail_vr/demo/demo_msgs.h"

#include <diagnostic_msgs/DiagnosticArray.h>
#include <ros/package.h>
#include <std_msgs/Float64.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>

#include <gail_vr/GetDemonstrations.h>
#include <gail_vr/RewardStats.h>
#include <gail_vr/TrainingStats.h>

#include "gail_vr/core/stats_log.h"
#include "gail_vr/demo/conversions.h"
#include "gail_vr/ros/call_deadline.h"
#include "gail_vr/ros/ros_expert.h"
#include "gail_vr/ros/ros_vec_env.h"
#include "gail_vr/ros/sim_params.h"
#include "gail_vr/sim/mujoco_vec_env.h"

namespace gail_vr {

namespace {

// What a checkpoint records of the demonstrations a session trained on.
std::string demonstrationsId(const Demonstrations& demos) {
  const uint64_t hash =
      fnv1a(reinterpret_cast<const char*>(demos.obs.data()), sizeof(double) * demos.obs.size()) ^
      fnv1a(reinterpret_cast<const char*>(demos.actions.data()), sizeof(double) * demos.actions.size());
  char id[96];
  std::snprintf(id, sizeof id, "%zu trajectories, %ld pairs, fnv1a %016llx", demos.trajectories.size(),
                long(demos.size()), (unsigned long long)hash);
  return id;
}

}  // namespace

TrainerRos::TrainerRos(ros::NodeHandle nh, ros::NodeHandle pnh)
    : nh_(nh), pnh_(pnh), config_(loadTrainerRosConfig(pnh)), learning_params_(config_.learning_params) {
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
  ROS_INFO("~save_checkpoint: %s", last_save_.c_str());
  return true;
}

std::unique_ptr<ExpertPolicy> TrainerRos::makeExpert(const VecEnv& env) {
  const TrainerNodeOptions& o = config_.node;
  if (o.expert_policy.empty()) {
    ROS_INFO("dagger: the expert is the service %s", o.expert_service.c_str());
    return std::make_unique<RosExpert>(nh_, o.expert_service, env.obsDim(), env.actDim(), o.connect_timeout,
                                       CallDeadline{"step_timeout", o.step_timeout});
  }
  PolicySnapshot snap;
  try {
    snap = readPolicy(Checkpoint::read(o.expert_policy));
  } catch (const std::exception& e) {
    throw ConfigError(paramLabel("expert_policy") + ": " + e.what());
  }
  if (!snap.task.empty() && snap.task != trainer_task_)
    throw ConfigError(paramLabel("expert_policy") + ": " + o.expert_policy + " was trained on '" + snap.task +
                      "', this session runs '" + trainer_task_ + "'");
  if (snap.policy.obsDim() != env.obsDim() || snap.policy.actDim() != env.actDim())
    throw ConfigError(paramLabel("expert_policy") + ": " + o.expert_policy + " has obs/act " +
                      std::to_string(snap.policy.obsDim()) + "/" + std::to_string(snap.policy.actDim()) +
                      ", the environment " + std::to_string(env.obsDim()) + "/" + std::to_string(env.actDim()));
  ROS_INFO("dagger: the expert is %s, run in the trainer", o.expert_policy.c_str());
  return std::make_unique<SnapshotExpert>(std::move(snap));
}

Demonstrations TrainerRos::fetchDemonstrations() {
  const std::string& srv_name = config_.node.demo_service;
  ROS_INFO("waiting for demonstrations from %s", srv_name.c_str());
  if (!ros::service::waitForService(srv_name, ros::Duration(config_.node.connect_timeout)))
    throw std::runtime_error("demonstration service " + srv_name + " did not appear within " +
                             std::to_string(config_.node.connect_timeout) + " s (is demo_node running?)");
  ros::ServiceClient client = nh_.serviceClient<gail_vr::GetDemonstrations>(srv_name);
  gail_vr::GetDemonstrations srv;
  // pending: the node is still loading its bags (live: waiting for episodes); ask again. Each
  // answer, pending or not, comes at once from a live node: a call is bounded like a connection.
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(config_.node.demo_timeout);
  for (;;) {
    if (!callWithDeadline<std::runtime_error>(client, srv, {"connect_timeout", config_.node.connect_timeout},
                                              "the demonstration node"))
      throw std::runtime_error("calling " + srv_name + " failed");
    if (srv.response.ok || !srv.response.pending) break;
    ROS_INFO_THROTTLE(5, "demonstrations from %s pending: %s", srv_name.c_str(), srv.response.error_message.c_str());
    if (!ros::ok()) throw std::runtime_error("shutdown while waiting for demonstrations from " + srv_name);
    if (ros::WallTime::now() > deadline)
      throw std::runtime_error("demonstrations from " + srv_name + " still pending after ~demo_timeout " +
                               std::to_string(config_.node.demo_timeout) + " s: " + srv.response.error_message);
    ros::WallDuration(0.1).sleep();
  }
  if (!srv.response.ok) throw std::runtime_error(srv_name + " refused: " + srv.response.error_message);
  // Equal shapes are no proof of the same task (walker2d and half_cheetah are both 17/6), and the
  // session scores itself against its own task's expert.
  const std::string& task = srv.response.dataset.task;
  if (task.empty() && !config_.node.demo_task_unchecked)
    throw ConfigError(srv_name +
                      " serves demonstrations that name no task (a bag without /expert/info, and the "
                      "demo_node without ~task): set the demo_node's ~task, or ~demo_task_unchecked: true here");
  if (!task.empty() && task != trainer_task_)
    throw ConfigError(srv_name + " serves demonstrations of task '" + task + "', this session runs '" + trainer_task_ +
                      "'");
  return demonstrationsFromMsg(srv.response.dataset, srv_name);
}

void TrainerRos::publish(const IterationStats& s) {
  const ros::Time now = ros::Time::now();
  gail_vr::TrainingStats m;
  m.header.stamp = now;
  m.algorithm = config_.trainer.algorithm;
#define GAIL_VR_FILL(name, value) m.name = value;
  GAIL_VR_ITERATION_SCALARS(GAIL_VR_FILL)
#undef GAIL_VR_FILL
  m.vr_scale = vrScaleName(config_.trainer.vr_scale);
  m.reward_histogram = s.reward_histogram;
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
  const bool finite = std::isfinite(s.d_loss) && std::isfinite(s.advantage_variance) &&
                      std::isfinite(s.ppo.value_loss) && std::isfinite(s.off.critic_loss);
  const bool saturated = findAlgorithm(config_.trainer.algorithm).adversarial && s.disc_expert_accuracy > 0.99 &&
                         s.disc_policy_accuracy > 0.99;
  st.level = !finite     ? diagnostic_msgs::DiagnosticStatus::ERROR
             : saturated ? diagnostic_msgs::DiagnosticStatus::WARN
                         : diagnostic_msgs::DiagnosticStatus::OK;
  st.message = !finite     ? "non-finite training statistics"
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
  ck.putInt("session.total_env_steps", config_.trainer.total_env_steps);
}

void TrainerRos::keepCheckpointBudget(const std::string& path) {
  if (!config_.node.resume_keeps_budget || !std::ifstream(path)) return;  // a missing file: the session says so
  const Checkpoint ck = Checkpoint::read(path);
  int64_t& budget = config_.trainer.total_env_steps;
  if (!ck.has("session.total_env_steps")) {
    ROS_WARN("resume: %s records no budget (written by an older build): the run goes to ~total_env_steps %lld",
             path.c_str(), (long long)budget);
    return;
  }
  const int64_t kept = ck.getCount("session.total_env_steps");
  if (kept != budget)
    ROS_INFO(
        "resume: the run keeps its budget of %lld env steps, the checkpoint's (not ~total_env_steps %lld; "
        "give total_env_steps:=N to change it)",
        (long long)kept, (long long)budget);
  budget = kept;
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

  SessionOptions so;
  so.output_dir = o.output_dir;
  so.seed = o.seed;
  so.checkpoint_every = o.checkpoint_every;
  so.resume = o.resume;
  so.overwrite = o.overwrite;
  so.eval_episodes = o.eval_episodes;
  if (o.plots) so.plot_script = ros::package::getPath("gail_vr") + "/scripts/plot_run.sh";
  // A simulator node (or dagger's expert node) can be lost mid-iteration.
  const AlgorithmRecipe& recipe = findAlgorithm(config_.trainer.algorithm);
  so.keep_completed = o.sim_mode == SimMode::Ros || (recipe.needs_expert && o.expert_policy.empty());
  so.name = ros::this_node::getName();
  SessionHooks hooks;
  hooks.running = [] { return ros::ok(); };
  hooks.iterated = [this](const IterationStats& s) { publish(s); };
  hooks.save_requested = [this] {
    std::lock_guard<std::mutex> lock(save_mutex_);
    return save_requested_;
  };
  hooks.saved = [this](const std::string& path, int64_t iteration) {
    std::lock_guard<std::mutex> lock(save_mutex_);
    save_requested_ = false;
    ++saves_done_;
    last_save_ = "wrote " + path + " at iteration " + std::to_string(iteration);
    save_cv_.notify_all();
  };
  hooks.stamp = [this](Checkpoint& ck) { stampSession(ck); };
  hooks.check_resume = [this](const Checkpoint& ck, const std::string& path) { checkResumable(ck, path); };
  hooks.info = [](const std::string& l) { ROS_INFO("%s", l.c_str()); };
  hooks.warn = [](const std::string& l) { ROS_WARN("%s", l.c_str()); };
  hooks.error = [](const std::string& l) { ROS_ERROR("%s", l.c_str()); };

  try {
    TrainingSession session(so, hooks);
    std::unique_ptr<VecEnv> env;
    if (o.sim_mode == SimMode::InProcess) {
      SimConfig sim = o.sim;
      if (sim.model_dir.empty()) sim.model_dir = ros::package::getPath("gail_vr") + "/models";
      checkSimModel(sim);
      env = std::make_unique<MujocoVecEnv>(sim);
      trainer_task_ = sim.task;
    } else {
      RosVecEnvConfig rc;
      rc.sim_namespaces = o.sim_namespaces;
      rc.connect_timeout = o.connect_timeout;
      rc.step_timeout = o.step_timeout;
      auto ros_env = std::make_unique<RosVecEnv>(nh_, rc);
      if (!o.sim.task.empty() && o.sim.task != ros_env->task())
        throw ConfigError(paramLabel("task") + " is '" + o.sim.task + "' but the simulators run '" + ros_env->task() +
                          "'");
      trainer_task_ = ros_env->task();
      env = std::move(ros_env);
    }
    ROS_INFO("task %s: %d envs (%s), obs %d, act %d", trainer_task_.c_str(), env->numEnvs(),
             o.sim_mode == SimMode::Ros ? "ros" : "in_process", env->obsDim(), env->actDim());

    Demonstrations demos;
    if (recipe.needs_demonstrations) {
      demos = fetchDemonstrations();
      ROS_INFO("demonstrations: %zu trajectories, %ld pairs, mean return %.2f", demos.trajectories.size(),
               long(demos.size()), demos.meanReturn());
      demonstrations_id_ = demonstrationsId(demos);
      const std::string few = demonstrationSizeWarning(config_.trainer, demos.size());
      if (!few.empty()) ROS_WARN("%s", few.c_str());
    }
    std::unique_ptr<ExpertPolicy> expert;
    if (recipe.needs_expert) expert = makeExpert(*env);
    if (o.resume) keepCheckpointBudget(o.output_dir + "/checkpoint.ck");
    const std::unique_ptr<TrainingLoop> trainer =
        makeTrainingLoop(config_.trainer, *env, recipe.needs_demonstrations ? &demos : nullptr, o.seed, expert.get());
    return session.run(*trainer, *env, demos, trainer_task_);
  } catch (const SessionError& e) {
    throw ConfigError(paramLabel(e.what()));
  } catch (const ConfigError&) {
    throw;
  } catch (const std::exception& e) {
    ROS_ERROR("%s: %s", ros::this_node::getName().c_str(), e.what());
    return 1;
  }
}

}  // namespace gail_vr
