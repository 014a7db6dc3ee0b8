#pragma once
// The environment interface the learning loop runs against: N environments stepped as one batch,
// with auto-reset. Implemented by the MuJoCo tasks (gail_vr_sim), by the ROS client of simulator
// nodes (gail_vr_ros) and by the small test environments (test/).
#include <Eigen/Dense>
#include <cstdint>
#include <string>
#include <vector>

namespace gail_vr {

// What one batched step returns (the core side of the StepBatch message).
struct StepResult {
  Eigen::MatrixXd obs;                 // (obs_dim x N) observation after the step (after auto-reset)
  Eigen::VectorXd reward;              // (N) true reward of the step
  std::vector<uint8_t> terminated;     // (N) the episode reached a terminal state
  std::vector<uint8_t> truncated;      // (N) the episode hit its time limit
  Eigen::MatrixXd final_obs;           // (obs_dim x N) true last observation where an episode ended
  std::vector<int> diverged;           // envs whose simulation diverged this step (reset, reported truncated)
};

class VecEnv {
public:
  virtual ~VecEnv() = default;
  virtual int numEnvs() const = 0;
  virtual int obsDim() const = 0;
  virtual int actDim() const = 0;
  virtual Eigen::VectorXd actionLow() const = 0;
  virtual Eigen::VectorXd actionHigh() const = 0;
  // Resets every env; obs: (obs_dim x N).
  virtual void reset(Eigen::MatrixXd& obs) = 0;
  // actions: (act_dim x N). Ended episodes are reset; their last observation is in final_obs.
  virtual void step(const Eigen::MatrixXd& actions, StepResult& out) = 0;
  // Full environment state (physics, RNG, step counters) for checkpoints; empty if unsupported.
  virtual std::string saveState() const { return {}; }
  virtual void loadState(const std::string& /*state*/) {}
};

}  // namespace gail_vr
