#pragma once
// An off-policy algorithm's learner, as the OffPolicyTrainer (off_policy_trainer.h) drives it:
// it chooses the exploring actions and takes one update per replay batch. sac and td3 adapt
// SacT and Td3T to it (src/core/algorithms/sac.cpp, td3.cpp); dac wraps either with a
// discriminator that relabels every batch (dac.cpp). Float32 throughout: the update's matrix
// products are the run's wall time.
#include <Eigen/Dense>

#include "gail_vr/core/checkpoint.h"
#include "gail_vr/core/discriminator.h"
#include "gail_vr/core/gaussian_policy.h"
#include "gail_vr/core/mlp.h"
#include "gail_vr/core/replay_buffer.h"
#include "gail_vr/core/rng.h"
#include "gail_vr/core/trainer_config.h"
#include "gail_vr/core/twin_critic.h"
#include "gail_vr/core/vec_env.h"

namespace gail_vr {

struct Demonstrations;
struct IterationStats;

// What a learner is made from.
struct LearnerParts {
  const TrainerConfig& config;
  int obs_dim;                  // the learner's observations: the env's, plus the indicator with absorbing states
  int policy_obs_dim;           // the env's: the exported policy's inputs (the indicator, always 0 there, dropped)
  Eigen::VectorXd low, high;    // the env's action bounds
  const Demonstrations* demos;  // set when the recipe needs demonstrations
  Rng& rng;                     // initial weights are drawn from it
};

class OffPolicyLearner {
public:
  virtual ~OffPolicyLearner() = default;
  // Env actions (act x N), within the bounds, to explore with at observations (obs x N).
  virtual void explore(const Eigen::MatrixXf& obs, Rng& rng, Eigen::MatrixXf& actions) = 0;
  // One update on the batch; adds its figures to `sums` (the loop divides by the update count).
  virtual void update(const ReplayBatch& batch, Rng& rng, OffPolicyStats& sums) = 0;
  // delta_ij = y_i - Q_j(s_i, a_i): the twin critics' errors against their TD targets on the
  // batch (B x 2), the critics held; GAIL-VR's term off policy (docs/OFF_POLICY_VR.md).
  virtual Eigen::MatrixXf tdErrors(const ReplayBatch& batch, Rng& rng) = 0;
  // The variance over the batch of Q_1(s, a) - V(s), V(s) = min_j Q_j(s, mu(s)) at the actor's
  // deterministic action: the off-policy counterpart of the advantage variance.
  virtual double advantageVariance(const ReplayBatch& batch) = 0;
  // Adds the figures the learner keeps itself (dac: its discriminator's means over the
  // iteration's updates) to the iteration's stats, and starts the next iteration's sums.
  virtual void report(IterationStats&) {}
  // The loop's replay buffer, whose N envs' transitions are interleaved `stride` (N) columns apart,
  // for a learner that samples more than the loop's single-step batches (mgail_replay's chunks).
  virtual void attach(const ReplayBuffer&, int /*stride*/) {}
  // The deterministic actor's env actions (act x N) at observations (obs x N).
  virtual Eigen::MatrixXf meanActions(const Eigen::MatrixXf& obs) = 0;
  // The deterministic actor as a squashed policy (policy_io.h's file format).
  virtual GaussianPolicy exportPolicy() const = 0;
  virtual bool finite() const = 0;               // every weight is finite
  virtual double actorLearningRate() const = 0;  // for the statistics' learning_rate
  virtual void save(Checkpoint& ck) const = 0;
  virtual void load(const Checkpoint& ck) = 0;  // throws CheckpointError
};

// An actor network's first act_dim outputs (its mean) as a squashed GaussianPolicy within
// [low, high], in double, with log-std `log_std` for sampled actions, over the first obs_dim of
// its inputs (the others are dropped: the absorbing indicator is 0 at every state it acts in).
GaussianPolicy squashedPolicy(const MlpF& actor, int obs_dim, int act_dim, const Eigen::VectorXd& low,
                              const Eigen::VectorXd& high, double log_std);

// A discriminator's means over `updates` steps (d_loss, disc_gp, the accuracies) into stats.
void reportDiscriminatorMeans(const DiscriminatorStepStats& sum, int64_t updates, IterationStats& stats);

// Q_1 - min_j Q_j at (obs, mu(obs)) of twin critics, its variance over the batch.
double advantageVariance(TwinCriticT<float>& critics, const ReplayBatch& batch, const Eigen::MatrixXf& mean_actions);
// y - Q_j (B x 2) of twin critics against targets y.
Eigen::MatrixXf tdErrors(TwinCriticT<float>& critics, const ReplayBatch& batch, const Eigen::VectorXf& y);

}  // namespace gail_vr
