#pragma once
// TrainerRos: a training session as a ROS node (docs/ARCHITECTURE.md §5). Gets the demonstrations from
// demo_node, steps simulator nodes (RosVecEnv) or in-process MuJoCo envs, runs the Trainer in a
// TrainingSession (gail_vr/core/session.h: output_dir, CSV, resume, checkpoints, the result) and
// publishes every iteration:
//   ~stats               gail_vr/TrainingStats   everything of docs/ARCHITECTURE.md §4.4
//   ~rewards             gail_vr/RewardStats     fake-reward mean, std, median, min, max, histogram
//   ~advantage_variance  std_msgs/Float64        (live_plot draws it; rqt_plot, if you have rqt)
//   ~d_loss              std_msgs/Float64
//   /diagnostics         diagnostic_msgs/DiagnosticArray
//   ~save_checkpoint     std_srvs/Trigger: writes <output_dir>/checkpoint.ck after the current iteration
// and writes <output_dir>/progress.csv, checkpoints, and at the end PNG plots and result.txt.
#include <ros/ros.h>

#include <atomic>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "gail_vr/ros/msgs.h"

#include <std_srvs/Trigger.h>
#include "gail_vr/core/session.h"
#include "gail_vr/core/trainer.h"
#include "gail_vr/ros/params.h"
#include "gail_vr/sim/mujoco_vec_env.h"

namespace gail_vr {

enum class SimMode { Ros, InProcess };  // the simulators behind ROS topics, or MuJoCo in the trainer

struct TrainerNodeOptions {
  SimMode sim_mode = SimMode::Ros;
  std::vector<std::string> sim_namespaces{"/sim"};  // ros mode
  // in_process: the simulator, seed = the trainer's (parameter defaults: 8 envs, 2 threads);
  // ros: sim.task, when set, is checked against the simulators'.
  SimConfig sim;
  uint64_t seed = 0;  // trainer and (in_process) simulator seed
  std::string demo_service = "/demo/get_demonstrations";
  bool demo_task_unchecked = false;  // demonstrations that name no task are refused unless this is set
  // dagger's expert: a policy checkpoint run in the trainer, or (when empty) the GetActions
  // service of a policy_node with ~serve true (or of any program answering it).
  std::string expert_policy;
  std::string expert_service = "/expert/get_actions";
  std::string output_dir = "gail_vr_run";
  int checkpoint_every = 10;  // iterations; 0: only at the end
  bool resume = false;        // continue from <output_dir>/checkpoint.ck
  bool overwrite = false;     // set an earlier run in output_dir aside (SessionOptions)
  bool resume_force = false;  // resume despite other learning parameters or demonstrations
  // A resume runs to the checkpoint's budget (session.total_env_steps), not ~total_env_steps:
  // train.launch sets it when its total_env_steps is not given (~total_env_steps is then the task file's).
  bool resume_keeps_budget = false;
  // [s] every call to a peer has a deadline: connect_timeout for finding the simulators and
  // services and for get_task_info and get_demonstrations, step_timeout for a step, a reset and
  // the expert's get_actions.
  double connect_timeout = 30, step_timeout = 10;
  double demo_timeout = 3600;  // [s] the demonstration service may answer "pending" this long (live: a rosbag play)
  int eval_episodes = 10;      // final evaluation (mean actions) and random baseline
  bool plots = true;           // PNG plots at the end (gnuplot)
};

struct TrainerRosConfig {
  TrainerConfig trainer;
  TrainerNodeOptions node;
  // The private parameters that shape what is learned, one "name: value" line each in name order,
  // as given (the parameter table's learning role): a checkpoint keeps it, and a resume compares it
  // (learningParamChanges). The session's plumbing (where it writes, how long it runs, where its
  // simulators and demonstrations come from, threads and timeouts) is left out.
  std::string learning_params;
};

// Reads and validates every private parameter through the node's table (param_table.h); throws
// ConfigError naming the bad one, an unknown key or a key of another algorithm's section, and
// ParamListing for ~describe.
TrainerRosConfig loadTrainerRosConfig(const ros::NodeHandle& pnh);
// The table's listing with the default algorithm's defaults, without a master (--help).
std::string describeTrainerParams();

// "name: old -> new" for every line that differs ("(unset)" for a missing one), "; "-separated.
std::string learningParamChanges(const std::string& before, const std::string& now);

class TrainerRos {
public:
  TrainerRos(ros::NodeHandle nh, ros::NodeHandle pnh);
  // Trains until total_env_steps or shutdown; returns the process exit code (0 done, 1 failed).
  int run();

private:
  bool onSaveCheckpoint(std_srvs::Trigger::Request& req, std_srvs::Trigger::Response& res);
  Demonstrations fetchDemonstrations();
  // dagger's expert (throws ConfigError for a checkpoint that does not fit the environment).
  std::unique_ptr<ExpertPolicy> makeExpert(const VecEnv& env);
  void publish(const IterationStats& s);

  ros::NodeHandle nh_, pnh_;
  TrainerRosConfig config_;
  ros::Publisher stats_pub_, rewards_pub_, adv_var_pub_, d_loss_pub_, diag_pub_;
  ros::ServiceServer save_srv_;
  std::string trainer_task_;
  // What a checkpoint of this session records of it, and a resume checks (session.* entries).
  std::string learning_params_, demonstrations_id_;
  void stampSession(Checkpoint& ck) const;
  // Throws ConfigError when the checkpoint at `path` belongs to another task, or (unless
  // ~resume_force) to other learning parameters or demonstrations, naming each difference.
  void checkResumable(const Checkpoint& ck, const std::string& path) const;
  // With ~resume_keeps_budget, sets the trainer's total_env_steps to the one the checkpoint at
  // `path` records, and says so when it differs from ~total_env_steps.
  void keepCheckpointBudget(const std::string& path);

  std::mutex save_mutex_;
  std::condition_variable save_cv_;
  bool save_requested_ = false;
  long saves_done_ = 0;
  bool loop_over_ = false;  // no further checkpoint will be written for a request
  std::string last_save_;
};

}  // namespace gail_vr
