// dac: Discriminator-Actor-Critic (Kostrikov et al. 2019) in the replay loop. A BCE discriminator
// with a gradient penalty judges expert pairs against the replay batch's pairs, one step per
// update; its reward (reward_form, DAC's logit log D - log(1 - D) by default) relabels that batch,
// and the learner under it (sac, or td3 as DAC published it) takes its update on it: the reward
// is always the current discriminator's, never a stored one. With absorbing (absorbing.h) the
// expert's terminated episodes add their absorbing pair. With vr_lambda > 0, GAIL-VR's term on
// the critics (docs/OFF_POLICY_VR.md): the discriminator's loss less vr_lambda * f, f the twin
// critics' squared Bellman error on the batch, the critics held, so each policy pair's reward is
// pushed by vr_lambda * g_i / B, g_i = sum_j delta_ij. With dac.disc_actions mean the
// discriminator learns the policy's side at the actor's mean actions (the absorbing state's loop
// keeps its zero action), while the reward still judges the stored pairs.
#include <cmath>
#include <limits>
#include <stdexcept>

#include "gail_vr/core/absorbing.h"
#include "gail_vr/core/algorithm.h"
#include "gail_vr/core/policy_io.h"
#include "gail_vr/core/training_loop.h"

namespace gail_vr {

namespace {
// The discriminator's observations: the replay loop's own raw observations (none, the default:
// an identity, frozen before any data), or the demonstrations' standardized units, clipped as the
// on-policy default obs_clip (expert).
constexpr double kDiscObsClip = 10.0;
RunningNormalizer discObsNormalizer(const LearnerParts& p) {
  if (p.config.disc_obs_normalizer == DiscObsNormalizer::Expert) return frozenStatistics(*p.demos, kDiscObsClip);
  RunningNormalizer identity(p.demos->obsDim(), std::numeric_limits<double>::infinity(), 0.0);
  identity.setFrozen(true);
  return identity;
}

class DacLearner : public OffPolicyLearner {
public:
  explicit DacLearner(const LearnerParts& p)
      : absorbing_(p.config.absorbing),
        judge_mean_actions_(p.config.dac.disc_actions == "mean"),
        vr_lambda_(p.config.vr_lambda),
        histogram_bins_(p.config.reward_histogram_bins),
        expert_(*p.demos, absorbing_),
        norm_(discObsNormalizer(p)),
        inner_(p.config.dac.learner == "td3" ? makeTd3Learner(p) : makeSacLearner(p)),
        disc_(p.obs_dim + int(p.low.size()), p.config.discriminator, p.rng) {
    expert_x_ = inputs(expert_.obs, expert_.actions);
  }

  void explore(const Eigen::MatrixXf& obs, Rng& rng, Eigen::MatrixXf& actions) override {
    inner_->explore(obs, rng, actions);
  }

  void update(const ReplayBatch& batch, Rng& rng, OffPolicyStats& sums) override {
    const Eigen::Index B = batch.rewards.size();
    policy_x_ = inputs(batch.obs.cast<double>(), batch.actions.cast<double>());
    if (judge_mean_actions_) {  // the same inputs but for the actions, their last rows
      judged_x_ = policy_x_;
      judged_x_.bottomRows(batch.actions.rows()) = judgedActions(batch).cast<double>();
    }
    const Eigen::MatrixXd& judged = judge_mean_actions_ ? judged_x_ : policy_x_;
    expert_.sampleColumns(expert_x_, int(B), rng, expert_batch_);
    relabeled_ = batch;
    const bool regularized = vr_lambda_ > 0;
    if (regularized) {  // the critics' errors about the current rewards, the critics held
      relabeled_.rewards = disc_.reward(policy_x_).cast<float>();
      OffPolicyVrTerm term = offPolicyVrTerm(inner_->tdErrors(relabeled_, rng).cast<double>(), vr_lambda_);
      vr_weights_ = std::move(term.weights);
      sum_vr_term_ += term.f;
    }
    const DiscriminatorStepStats s = disc_.step(expert_batch_, judged, regularized ? &vr_weights_ : nullptr, rng);
    relabeled_.rewards = disc_.reward(policy_x_).cast<float>();
    inner_->update(relabeled_, rng, sums);
    sum_ += s;
    ++updates_;
  }

  Eigen::MatrixXf tdErrors(const ReplayBatch& batch, Rng& rng) override { return inner_->tdErrors(batch, rng); }
  Eigen::MatrixXf meanActions(const Eigen::MatrixXf& obs) override { return inner_->meanActions(obs); }
  double advantageVariance(const ReplayBatch& batch) override { return inner_->advantageVariance(batch); }

  // The discriminator's means over the iteration's updates; the training rewards' statistics are
  // those of the last batch as relabeled (the environment's rewards are only monitored).
  void report(IterationStats& stats) override {
    if (updates_ == 0) return;
    reportDiscriminatorMeans(sum_, updates_, stats);
    stats.vr_term = sum_vr_term_ / double(updates_);
    fillRewardStats(relabeled_.rewards.cast<double>(), histogram_bins_, stats);
    sum_ = {};
    sum_vr_term_ = 0;
    updates_ = 0;
  }

  GaussianPolicy exportPolicy() const override { return inner_->exportPolicy(); }
  bool finite() const override { return inner_->finite() && disc_.net().params().allFinite(); }
  double actorLearningRate() const override { return inner_->actorLearningRate(); }
  void save(Checkpoint& ck) const override {
    inner_->save(ck);
    ck.put("disc", disc_.net().params());
    putOptimizer(ck, "disc_opt", disc_.optimizer());
  }
  void load(const Checkpoint& ck) override {
    inner_->load(ck);
    disc_.net().params() = ck.get("disc", disc_.net().numParams());
    getOptimizer(ck, "disc_opt", disc_.optimizer());
  }

private:
  // [standardized obs; indicator; action] per column (absorbing.h).
  Eigen::MatrixXd inputs(const Eigen::MatrixXd& obs, const Eigen::MatrixXd& actions) const {
    if (absorbing_) return absorbingInputs(obs, actions, norm_);
    Eigen::MatrixXd x;
    stackRows(norm_.normalize(obs), actions, x);
    return x;
  }

  // The actor's mean actions at the batch's states; the stored zero action in the absorbing state,
  // where no policy acts (the indicator is the last observation row).
  Eigen::MatrixXf judgedActions(const ReplayBatch& batch) {
    Eigen::MatrixXf actions = inner_->meanActions(batch.obs);
    if (!absorbing_) return actions;
    const Eigen::VectorXf real = realStates(batch.obs, int(batch.obs.rows()) - 1);
    for (Eigen::Index j = 0; j < actions.cols(); ++j)
      if (real[j] == 0) actions.col(j) = batch.actions.col(j);
    return actions;
  }

  bool absorbing_;
  bool judge_mean_actions_;
  double vr_lambda_;
  int histogram_bins_;
  ExpertPairs expert_;
  RunningNormalizer norm_;
  std::unique_ptr<OffPolicyLearner> inner_;  // drawn before the discriminator
  Discriminator disc_;
  Eigen::MatrixXd expert_x_, expert_batch_, policy_x_, judged_x_;
  Eigen::VectorXd vr_weights_;
  ReplayBatch relabeled_;
  DiscriminatorStepStats sum_;
  double sum_vr_term_ = 0;
  int64_t updates_ = 0;
};
}  // namespace

AlgorithmRecipe dacRecipe() {
  AlgorithmRecipe r =
      offPolicyRecipe("dac", "DAC: a discriminator's reward on every replay batch, SAC or TD3 under it (replay loop)");
  r.needs_demonstrations = true;
  r.adversarial = true;
  r.bce_reward = true;
  r.absorbing_states = true;
  r.borrowed_sections = {"sac", "td3"};
  r.defaults = [replay_loop = r.defaults](TrainerConfig& c) {
    replay_loop(c);
    c.discriminator.gp_coef = 10.0;
    c.discriminator.reward_form = RewardForm::AirlLogit;
    c.disc_obs_normalizer = DiscObsNormalizer::None;  // measured: docs/results/dac_small, raw_obs
    c.absorbing = true;
  };
  r.validate = [](const TrainerConfig& c) {
    validateReplayLoop(c);
    auto require = [](bool ok, const std::string& what) {
      if (!ok) throw std::invalid_argument("invalid trainer config: " + what + " for dac");
    };
    require(c.dac.learner == "sac" || c.dac.learner == "td3",
            "dac.learner must be sac or td3 (it is '" + c.dac.learner + "')");
    require(c.dac.disc_actions == "sampled" || c.dac.disc_actions == "mean",
            "dac.disc_actions must be sampled or mean (it is '" + c.dac.disc_actions + "')");
    require(c.discriminator.loss == DiscriminatorLoss::Bce, "discriminator.loss must be bce");
    require(c.vr_scale == VrScale::PerStep && !c.vr_center,
            "vr_scale must be per_step and vr_center false (the off-policy term is the critics' one-step error, in "
            "per-step units: docs/OFF_POLICY_VR.md)");
    require(c.disc_obs_normalizer != DiscObsNormalizer::Shared,
            "disc_obs_normalizer must be expert or none (the replay loop keeps no running statistics: the "
            "discriminator standardizes with the demonstrations' or takes the raw observations)");
    if (c.dac.learner == "td3")
      c.td3.validate();
    else
      c.sac.validate();
  };
  r.learner = [](const LearnerParts& p) { return std::make_unique<DacLearner>(p); };
  return r;
}

}  // namespace gail_vr
