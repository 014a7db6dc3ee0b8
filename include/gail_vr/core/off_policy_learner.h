#pragma once
// An off-policy algorithm's learner, as the OffPolicyTrainer (off_policy_trainer.h) drives it:
// it chooses the exploring actions and takes one update per replay batch. sac and td3 adapt
// SacT and Td3T to it (src/core/algorithms/sac.cpp, td3.cpp). Float32 throughout: the update's
// matrix products are the run's wall time.
#include <Eigen/Dense>

#include "gail_vr/core/checkpoint.h"
#include "gail_vr/core/gaussian_policy.h"
#include "gail_vr/core/mlp.h"
#include "gail_vr/core/replay_buffer.h"
#include "gail_vr/core/rng.h"
#include "gail_vr/core/trainer_config.h"
#include "gail_vr/core/vec_env.h"

namespace gail_vr {

class OffPolicyLearner {
public:
  virtual ~OffPolicyLearner() = default;
  // Env actions (act x N), within the bounds, to explore with at observations (obs x N).
  virtual void explore(const Eigen::MatrixXf& obs, Rng& rng, Eigen::MatrixXf& actions) = 0;
  // One update on the batch; adds its figures to `sums` (the loop divides by the update count).
  virtual void update(const ReplayBatch& batch, Rng& rng, OffPolicyStats& sums) = 0;
  // The deterministic actor as a squashed policy (policy_io.h's file format).
  virtual GaussianPolicy exportPolicy() const = 0;
  virtual bool finite() const = 0;               // every weight is finite
  virtual double actorLearningRate() const = 0;  // for the statistics' learning_rate
  virtual void save(Checkpoint& ck) const = 0;
  virtual void load(const Checkpoint& ck) = 0;  // throws CheckpointError
};

// An actor network's first act_dim outputs (its mean) as a squashed GaussianPolicy within
// [low, high], in double, with log-std `log_std` for sampled actions.
GaussianPolicy squashedPolicy(const MlpF& actor, int act_dim, const Eigen::VectorXd& low, const Eigen::VectorXd& high,
                              double log_std);

}  // namespace gail_vr
