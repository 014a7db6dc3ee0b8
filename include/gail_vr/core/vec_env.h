#pragma once
// The environment interface the learning loop runs against: N environments stepped as one batch,
// with auto-reset. Implemented by the MuJoCo tasks (gail_vr_sim), by the ROS client of simulator
// nodes (gail_vr_ros) and by the small test environments (test/).
#include <Eigen/Dense>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace gail_vr {

// What one batched step returns (the core side of the StepBatch message).
struct StepResult {
  Eigen::MatrixXd obs;              // (obs_dim x N) observation after the step (after auto-reset)
  Eigen::VectorXd reward;           // (N) true reward of the step
  std::vector<uint8_t> terminated;  // (N) the episode reached a terminal state
  std::vector<uint8_t> truncated;   // (N) the episode hit its time limit
  Eigen::MatrixXd final_obs;        // (obs_dim x N) true last observation where an episode ended
  std::vector<int> diverged;        // envs whose simulation diverged this step (reset, reported truncated)
};

class VecEnv {
public:
  virtual ~VecEnv() = default;
  virtual int numEnvs() const = 0;
  virtual int obsDim() const = 0;
  virtual int actDim() const = 0;
  virtual Eigen::VectorXd actionLow() const = 0;
  virtual Eigen::VectorXd actionHigh() const = 0;
  // False when no episode can ever terminate (they end only at the time limit).
  virtual bool canTerminate() const { return true; }
  // Resets every env; obs: (obs_dim x N).
  virtual void reset(Eigen::MatrixXd& obs) = 0;
  // Steps envs [first, first + n) with actions (act_dim x n); the others keep their state. out
  // gets one column per stepped env. Ended episodes are reset; their last observation is in
  // final_obs. Throws std::invalid_argument (nothing stepped) for a bad range or action.
  virtual void stepRange(int first, const Eigen::MatrixXd& actions, StepResult& out) = 0;
  // All envs: actions (act_dim x N); throws std::invalid_argument for another column count.
  void step(const Eigen::MatrixXd& actions, StepResult& out);

  // Pipelined stepping: startStep sends a range off and finishStep(first, out) collects it, so
  // a remote simulator steps one range while the caller computes the next range's actions.
  // Ranges in flight must not overlap. This default steps in startStep.
  virtual void startStep(int first, const Eigen::MatrixXd& actions);
  virtual void finishStep(int first, StepResult& out);

  // Full environment state (physics, RNG, step counters) for checkpoints; empty if unsupported.
  virtual std::string saveState() const { return {}; }
  virtual void loadState(const std::string& /*state*/) {}

private:
  struct Started {
    int first = 0;
    bool busy = false;
    StepResult result;
  };
  std::vector<Started> started_;  // the default's results, reused from step to step
};

// Throws std::invalid_argument unless [first, first + count) is a non-empty range of num_envs envs.
void checkEnvRange(int first, int count, int num_envs);

// The simulator behind an environment did not answer in time or answered with an error (a
// simulator node): training must stop (never train on stale data). The message names the
// simulator and the step.
class SimulatorLost : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

// The process was asked to stop (Ctrl-C) while a step was in flight: a stop, not a failure.
class SessionInterrupted : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

}  // namespace gail_vr
