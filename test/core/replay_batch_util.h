#pragma once
// Replay batches for the off-policy learners' tests: 2-D observations, 1-D actions.
#include "gail_vr/core/replay_buffer.h"
#include "gradient_check.h"

namespace gail_vr::testing {

inline ReplayBatchT<double> randomBatch(int n, Rng& rng) {
  ReplayBatchT<double> b;
  b.obs = randomMatrix(2, n, rng);
  b.next_obs = randomMatrix(2, n, rng);
  b.actions = randomMatrix(1, n, rng, 0.5).array().tanh().matrix();
  b.rewards = randomMatrix(n, 1, rng);
  b.terminated = Eigen::VectorXd::Zero(n);
  b.truncated = Eigen::VectorXd::Zero(n);
  return b;
}

// A float batch of a one-step task at one state (2-D zeros): every transition terminates; the
// test sets actions and rewards.
inline ReplayBatch oneStepBatch(int n) {
  ReplayBatch b;
  b.obs = Eigen::MatrixXf::Zero(2, n);
  b.next_obs = b.obs;
  b.terminated = Eigen::VectorXf::Ones(n);
  b.truncated = Eigen::VectorXf::Zero(n);
  return b;
}

// A float batch of Eigen's random values (actions scaled by action_scale), no terminations.
inline ReplayBatch randomFloatBatch(int n, float action_scale) {
  ReplayBatch b;
  b.obs = Eigen::MatrixXf::Random(2, n);
  b.next_obs = Eigen::MatrixXf::Random(2, n);
  b.actions = Eigen::MatrixXf::Random(1, n) * action_scale;
  b.rewards = Eigen::VectorXf::Random(n);
  b.terminated = Eigen::VectorXf::Zero(n);
  b.truncated = Eigen::VectorXf::Zero(n);
  return b;
}

}  // namespace gail_vr::testing
