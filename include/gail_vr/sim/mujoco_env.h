#pragma once
// One MuJoCo environment: a task on a shared, read-only model with its own mjData and Rng.
// RAII owners for mjModel/mjData; MuJoCo's error/warning handlers are installed on first use
// (its default error handler waits for Enter on stdin and exits the process).
#include <mujoco/mujoco.h>

#include <Eigen/Dense>
#include <memory>
#include <string>

#include "gail_vr/core/rng.h"
#include "gail_vr/sim/task.h"

namespace gail_vr {

struct MjModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct MjDataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using ModelPtr = std::shared_ptr<const mjModel>;
using DataPtr = std::unique_ptr<mjData, MjDataDeleter>;

// Error handler throws std::runtime_error; warnings are printed once per kind and counted in mjData.
void installMujocoHandlers();
// Loads an MJCF or URDF file; throws std::runtime_error with MuJoCo's message on failure.
ModelPtr loadModel(const std::string& path);

class MujocoEnv {
public:
  // reset_noise_scale multiplies the task's reset noise (Task::resetNoise).
  MujocoEnv(ModelPtr model, std::shared_ptr<const Task> task, uint64_t seed, int max_episode_steps,
            double reset_noise_scale = 1.0);

  // Resets with the task's noise; writes the observation.
  void reset(Eigen::Ref<Eigen::VectorXd> obs);
  // Steps with a validated action (act_dim, finite). Auto-reset is the VecEnv's business:
  // the caller calls reset() when the result says the episode ended.
  struct Result {
    double reward = 0;
    bool terminated = false, truncated = false;
    bool diverged = false;  // MuJoCo flagged bad qpos/qvel/qacc or the state became non-finite
  };
  Result step(const Eigen::Ref<const Eigen::VectorXd>& action, Eigen::Ref<Eigen::VectorXd> obs);

  const mjModel* model() const { return model_.get(); }
  mjData* data() { return data_.get(); }
  const mjData* data() const { return data_.get(); }
  const Task& task() const { return *task_; }
  int obsDim() const { return obs_dim_; }
  int actDim() const { return model_->nu; }
  int episodeStep() const { return episode_step_; }
  Rng& rng() { return rng_; }

  // Exact state (qpos, qvel, act, time, ctrl, step counter, Rng) for checkpoints and tests.
  std::string saveState() const;
  void loadState(const std::string& state);

private:
  int badWarnings() const;
  ModelPtr model_;
  std::shared_ptr<const Task> task_;
  DataPtr data_;
  Rng rng_;
  int max_episode_steps_, obs_dim_;
  double reset_noise_scale_;
  int episode_step_ = 0;
};

}  // namespace gail_vr
