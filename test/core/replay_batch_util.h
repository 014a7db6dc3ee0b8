#pragma once
// A random replay batch in double, for the off-policy learners' tests (2-D observations, 1-D
// actions in (-1, 1), no terminations).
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

}  // namespace gail_vr::testing
