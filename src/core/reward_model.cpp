#include "gail_vr/core/reward_model.h"

#include "gail_vr/core/policy_io.h"

namespace gail_vr {

namespace {

// [normalized obs; action] columns for the discriminator.
void stack(const Eigen::MatrixXd& obs, const Eigen::MatrixXd& actions, Eigen::MatrixXd& out) {
  out.resize(obs.rows() + actions.rows(), obs.cols());
  out.topRows(obs.rows()) = obs;
  out.bottomRows(actions.rows()) = actions;
}

DiscriminatorConfig discriminatorFor(const TrainerConfig& c) {
  DiscriminatorConfig d = c.discriminator;
  d.loss = c.algorithm == Algorithm::Wgail ? DiscriminatorLoss::Wasserstein : DiscriminatorLoss::Bce;
  return d;
}

}  // namespace

AdversarialReward::AdversarialReward(const TrainerConfig& config, const Demonstrations& demos,
                                     const RunningNormalizer& policy_norm, Rng& rng)
    : config_(config),
      demos_(demos),
      policy_norm_(policy_norm),
      disc_(demos.obsDim() + demos.actDim(), discriminatorFor(config), rng) {
  if (config_.disc_obs_normalizer == DiscObsNormalizer::Expert) {
    expert_norm_ = RunningNormalizer(demos.obsDim(), config_.obs_clip);
    expert_norm_.update(demos.obs);
    expert_norm_.setFrozen(true);
    stack(expert_norm_.normalize(demos.obs), demos.actions, expert_x_);  // fixed for the run
  }
}

void AdversarialReward::label(RolloutBuffer& rollout, const Eigen::MatrixXd& raw_obs, Rng& rng, IterationStats& stats) {
  if (config_.disc_obs_normalizer == DiscObsNormalizer::Expert) {
    stack(expert_norm_.normalize(raw_obs), rollout.env_actions, policy_x_);
  } else {
    stack(policy_norm_.normalize(demos_.obs), demos_.actions, expert_x_);
    stack(rollout.obs, rollout.env_actions, policy_x_);
  }
  // f and g_t of the regularizer come from the critic's values of this rollout, held fixed.
  VarianceRegularizer regularizer(rollout, config_.vr_lambda, config_.vr_scale, config_.gamma, config_.vr_center);
  const bool regularized = config_.vr_lambda > 0;
  const DiscriminatorStepStats s = disc_.update(expert_x_, policy_x_, config_.disc_epochs, config_.disc_minibatches,
                                                rng, regularized ? &regularizer : nullptr);
  stats.d_loss = s.loss;
  stats.disc_gp = s.gp;
  stats.disc_expert_accuracy = s.expert_accuracy;
  stats.disc_policy_accuracy = s.policy_accuracy;
  rollout.rewards = disc_.reward(policy_x_);
  // Reported for every adversarial algorithm, of the rewards the regularizer acts on.
  regularizer.prepare(disc_.config().loss == DiscriminatorLoss::Wasserstein ? disc_.regularizedReward(policy_x_)
                                                                            : rollout.rewards);
  stats.vr_term = regularizer.scaledTerm();
}

void AdversarialReward::save(Checkpoint& ck) const {
  ck.put("disc", disc_.net().params());
  putOptimizer(ck, "disc_opt", disc_.optimizer());
}

void AdversarialReward::load(const Checkpoint& ck) {
  disc_.net().params() = ck.get("disc", disc_.net().numParams());
  getOptimizer(ck, "disc_opt", disc_.optimizer());
}

}  // namespace gail_vr
