#pragma once
// A task: observation, reward, termination and reset noise on top of a MuJoCo model
// (for the eight benchmark tasks, the published semantics of their Gymnasium v4 environments).
#include <mujoco/mujoco.h>

#include <memory>
#include <string>
#include <vector>

#include "gail_vr/core/rng.h"

namespace gail_vr {

struct TaskStep {
  double reward = 0;
  bool terminated = false;
};

class Task {
public:
  virtual ~Task() = default;
  virtual std::string name() const = 0;
  virtual int frameSkip() const = 0;
  virtual int defaultMaxEpisodeSteps() const { return 1000; }
  // Whether step() can ever report terminated (else episodes end only at the time limit).
  virtual bool canTerminate() const { return false; }
  // Observation size; also checks that the model fits the task (sizes, named bodies/sites) and
  // throws std::invalid_argument if not.
  virtual int obsDim(const mjModel* m) const = 0;
  // After mj_resetData: perturb qpos/qvel (and anything else, e.g. reacher's target); the env then
  // calls mj_forward. scale multiplies the state's noise (1: the task's own), not the target's.
  virtual void resetNoise(const mjModel* m, mjData* d, Rng& rng, double scale) const = 0;
  virtual void observe(const mjModel* m, const mjData* d, double* obs) const = 0;
  // Applies the action, advances frameSkip() steps through simulate(), and scores the step.
  virtual TaskStep step(const mjModel* m, mjData* d, const double* action) const = 0;

protected:
  // ctrl = action (raw; MuJoCo clamps to ctrlrange internally), frame_skip x mj_step, then
  // mj_rnePostConstraint so that cfrc_ext is filled.
  void simulate(const mjModel* m, mjData* d, const double* action) const;
};

// The eight benchmark tasks by name (half_cheetah, hopper, walker2d, ant, swimmer, reacher,
// inverted_pendulum, inverted_double_pendulum); throws std::invalid_argument otherwise.
std::shared_ptr<const Task> makeTask(const std::string& name);
std::vector<std::string> taskNames();
// models/<name>.xml inside the given model directory.
std::string defaultModelPath(const std::string& model_dir, const std::string& task);

// sum_i a_i^2 of the raw action.
double controlCost(const double* action, int n);

}  // namespace gail_vr
