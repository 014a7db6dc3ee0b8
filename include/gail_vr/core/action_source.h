#pragma once
// Where the rollout's actions come from. PolicyActions samples the policy; an algorithm whose
// rollouts act otherwise wraps it (dagger's expert mixing, src/core/algorithms/dagger.cpp).
#include <Eigen/Dense>
#include <cstdint>

#include "gail_vr/core/gaussian_policy.h"
#include "gail_vr/core/rng.h"
#include "gail_vr/core/rollout.h"
#include "gail_vr/core/trainer_config.h"

namespace gail_vr {

class ActionSource {
public:
  virtual ~ActionSource() = default;
  // Before the rollout of iteration `iteration` (from 1).
  virtual void beginRollout(int64_t /*iteration*/, RolloutBuffer& /*rollout*/, IterationStats& /*stats*/) {}
  // The actions to take (act_dim x n, before clipping to the bounds) at n states, given raw and
  // normalized, which are the rollout's columns from c0. The policy's own sample of each and its
  // log-probability go into the rollout there (rollout.actions, rollout.log_probs), whatever is
  // taken; a source may record more of the states there.
  virtual void act(const Eigen::MatrixXd& raw_obs, const Eigen::MatrixXd& norm_obs, Rng& rng, RolloutBuffer& rollout,
                   Eigen::Index c0, Eigen::MatrixXd& actions) = 0;
};

class PolicyActions : public ActionSource {
public:
  explicit PolicyActions(GaussianPolicy& policy) : policy_(policy) {}  // policy must outlive this
  void act(const Eigen::MatrixXd&, const Eigen::MatrixXd& norm_obs, Rng& rng, RolloutBuffer& rollout, Eigen::Index c0,
           Eigen::MatrixXd& actions) override {
    policy_.sample(norm_obs, rng, actions, log_probs_);
    rollout.actions.middleCols(c0, actions.cols()) = actions;
    rollout.log_probs.segment(c0, actions.cols()) = log_probs_;
  }

private:
  GaussianPolicy& policy_;
  Eigen::VectorXd log_probs_;
};

}  // namespace gail_vr
