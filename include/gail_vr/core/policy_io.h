#pragma once
// A policy checkpoint: the Gaussian policy (layer sizes, activation, parameters, and for an
// off-policy actor its squashing bounds) and the observation normalizer it was trained with. Trainer checkpoints
// contain the same entries, so every trainer checkpoint is also a policy checkpoint.
#include <string>

#include "gail_vr/core/checkpoint.h"
#include "gail_vr/core/gaussian_policy.h"
#include "gail_vr/core/normalizer.h"
#include "gail_vr/core/optimizer.h"

namespace gail_vr {

struct PolicySnapshot {
  GaussianPolicy policy;
  RunningNormalizer obs_norm;
  std::string task;  // empty if the checkpoint does not say

  // Mean (deterministic) actions of raw observations (obs x B), clipped to [low, high].
  Eigen::MatrixXd act(const Eigen::MatrixXd& raw_obs, const Eigen::VectorXd& low, const Eigen::VectorXd& high);
};

void writePolicy(Checkpoint& ck, const GaussianPolicy& policy, const RunningNormalizer& obs_norm);
PolicySnapshot readPolicy(const Checkpoint& ck);  // throws CheckpointError

void putNormalizer(Checkpoint& ck, const std::string& name, const RunningNormalizer& n);
// Refuses a negative count or sum of squares (and readNormalizer a clip <= 0), naming the entry.
void getNormalizer(const Checkpoint& ck, const std::string& name, RunningNormalizer& n);
RunningNormalizer readNormalizer(const Checkpoint& ck, const std::string& name, int dim);
void putOptimizer(Checkpoint& ck, const std::string& name, const Optimizer& opt);
void getOptimizer(const Checkpoint& ck, const std::string& name, Optimizer& opt);

}  // namespace gail_vr
