#pragma once
// N MujocoEnvs of one task stepped as a batch on a thread pool, with auto-reset. Env e has its
// own Rng seeded from (seed, e), so results do not depend on the thread count.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "gail_vr/core/vec_env.h"
#include "gail_vr/sim/mujoco_env.h"
#include "gail_vr/sim/thread_pool.h"
#include "gail_vr/sim/urdf_task.h"

namespace gail_vr {

struct SimConfig {
  std::string task = "hopper";  // a benchmark task, or "urdf" (then model is required)
  std::string model;            // MJCF or URDF path; empty: <model_dir>/<task>.xml
  std::string model_dir;        // where the shipped models live
  int num_envs = 1;
  uint64_t seed = 0;
  int max_episode_steps = 0;  // 0: the task's own limit
  int num_threads = 1;
  int frame_skip = 5;            // urdf task only
  double reset_noise_scale = 1;  // multiplies the task's reset noise of the state (0: no noise)
  UrdfOptions urdf;              // urdf task only: package path, default effort, actuator gains and ranges
  void validate() const;         // throws std::invalid_argument naming the bad field
};

struct TaskInfo {
  std::string task, model_path;
  int obs_dim = 0, act_dim = 0, num_envs = 0, max_episode_steps = 0;
  double dt = 0;               // seconds per env step
  bool can_terminate = false;  // Task::canTerminate
  Eigen::VectorXd action_low, action_high;
  std::vector<std::string> joint_names, body_names, actuator_names;
  std::vector<std::string> observation_names;  // urdf task: urdfObservationNames; else empty
  std::vector<std::string> warnings;           // what the model loader chose (urdf: default efforts)
};

class MujocoVecEnv : public VecEnv {
public:
  explicit MujocoVecEnv(const SimConfig& config);

  int numEnvs() const override { return int(envs_.size()); }
  int obsDim() const override { return info_.obs_dim; }
  int actDim() const override { return info_.act_dim; }
  Eigen::VectorXd actionLow() const override { return info_.action_low; }
  Eigen::VectorXd actionHigh() const override { return info_.action_high; }
  bool canTerminate() const override { return info_.can_terminate; }
  void reset(Eigen::MatrixXd& obs) override;
  // Throws std::invalid_argument (nothing stepped) for a wrong shape or range or a non-finite
  // value, naming the env and component. out.diverged holds indices within the range.
  void stepRange(int first, const Eigen::MatrixXd& actions, StepResult& out) override;
  std::string saveState() const override;
  void loadState(const std::string& state) override;

  const TaskInfo& info() const { return info_; }
  const MujocoEnv& env(int e) const { return *envs_[size_t(e)]; }
  MujocoEnv& env(int e) { return *envs_[size_t(e)]; }
  ModelPtr model() const { return model_; }
  int64_t divergedCount() const { return diverged_count_; }

  // Checks actions for envs [first, first + actions.cols()) without stepping; returns an empty
  // string when they are valid.
  std::string checkActions(int first, const Eigen::MatrixXd& actions) const;

private:
  SimConfig config_;
  ModelPtr model_;
  std::vector<std::unique_ptr<MujocoEnv>> envs_;
  std::unique_ptr<ThreadPool> pool_;
  TaskInfo info_;
  int64_t diverged_count_ = 0;
  Eigen::MatrixXd obs_;
  std::vector<MujocoEnv::Result> results_;
};

// Seed of env e from the base seed (splitmix64), so nearby seeds give unrelated streams.
uint64_t envSeed(uint64_t seed, int e);

}  // namespace gail_vr
