#include "gail_vr/core/reward_model.h"

#include "gail_vr/core/policy_io.h"

namespace gail_vr {

RunningNormalizer frozenStatistics(const Demonstrations& demos, double clip) {
  RunningNormalizer n(demos.obsDim(), clip);
  n.update(demos.obs);
  n.setFrozen(true);
  return n;
}

namespace {

DiscriminatorConfig withLoss(DiscriminatorConfig d, DiscriminatorLoss loss) {
  d.loss = loss;
  return d;
}

}  // namespace

AdversarialReward::AdversarialReward(const TrainerConfig& config, const Demonstrations& demos,
                                     const RunningNormalizer& policy_norm, DiscriminatorLoss loss, Rng& rng)
    : config_(config),
      demos_(demos),
      policy_norm_(policy_norm),
      expert_pairs_(demos, config.absorbing),
      disc_(demos.obsDim() + (config.absorbing ? 1 : 0) + demos.actDim(), withLoss(config.discriminator, loss), rng) {
  if (config_.disc_obs_normalizer == DiscObsNormalizer::Expert) {
    expert_norm_ = frozenStatistics(demos, config_.obs_clip);
    stackRows(expert_norm_.normalize(demos.obs), demos.actions, expert_x_);  // fixed for the run
  }
}

Eigen::Index AdversarialReward::absorbingInputsOf(const RolloutBuffer& rollout, const RunningNormalizer& norm) {
  const Eigen::Index n = rollout.size();
  const int od = demos_.obsDim();
  Eigen::Index k = 0;
  for (uint8_t t : rollout.terminated) k += t;
  // At least one absorbing column: its reward prices every termination, when there is one.
  Eigen::MatrixXd obs = Eigen::MatrixXd::Zero(od + 1, n + std::max<Eigen::Index>(k, 1));
  Eigen::MatrixXd actions = Eigen::MatrixXd::Zero(rollout.env_actions.rows(), obs.cols());
  obs.topLeftCorner(od, n) = rollout.raw_obs;
  obs.row(od).tail(obs.cols() - n).setOnes();
  actions.leftCols(n) = rollout.env_actions;
  policy_x_ = absorbingInputs(obs, actions, norm);
  expert_x_ = absorbingInputs(expert_pairs_.obs, expert_pairs_.actions, norm);
  return k;
}

void AdversarialReward::label(RolloutBuffer& rollout, Rng& rng, IterationStats& stats) {
  const bool expert_norm = config_.disc_obs_normalizer == DiscObsNormalizer::Expert;
  const Eigen::Index n = rollout.size();
  // The columns the discriminator learns from: the rollout's, and one absorbing state per
  // terminated episode (none else: the column kept when there is none only prices terminations).
  Eigen::Index learn_cols = n;
  if (config_.absorbing) {
    learn_cols += absorbingInputsOf(rollout, expert_norm ? expert_norm_ : policy_norm_);
  } else if (expert_norm) {
    stackRows(expert_norm_.normalize(rollout.raw_obs), rollout.env_actions, policy_x_);
  } else {
    stackRows(policy_norm_.normalize(demos_.obs), demos_.actions, expert_x_);
    stackRows(rollout.obs, rollout.env_actions, policy_x_);
  }
  // f and g_t of the regularizer come from the critic's values of this rollout, held fixed.
  VarianceRegularizer regularizer(rollout, config_.vr_lambda, config_.vr_scale, config_.gamma, config_.vr_center);
  const bool regularized = config_.vr_lambda > 0;
  const DiscriminatorStepStats s =
      disc_.update(expert_x_, policy_x_.leftCols(learn_cols), config_.disc_epochs, config_.disc_minibatches, rng,
                   regularized ? &regularizer : nullptr, config_.absorbing ? &expert_pairs_ : nullptr);
  stats.d_loss = s.loss;
  stats.disc_gp = s.gp;
  stats.disc_expert_accuracy = s.expert_accuracy;
  stats.disc_policy_accuracy = s.policy_accuracy;
  const Eigen::VectorXd rewards = disc_.reward(policy_x_);
  rollout.rewards = rewards.head(n);
  if (config_.absorbing) {
    const double absorbing_value = config_.gamma * rewards[n] / (1.0 - config_.gamma);
    for (Eigen::Index i = 0; i < n; ++i)
      if (rollout.terminated[size_t(i)]) rollout.rewards[i] += absorbing_value;
  }
  // Reported for every adversarial algorithm, of the rewards the regularizer acts on.
  regularizer.prepare(disc_.config().loss == DiscriminatorLoss::Wasserstein
                          ? Eigen::VectorXd(disc_.regularizedReward(policy_x_).head(n))
                          : rollout.rewards);
  stats.vr_term = regularizer.scaledTerm();
}

AirlReward::AirlReward(const TrainerConfig& config, const Demonstrations& demos, const RunningNormalizer& policy_norm,
                       GaussianPolicy& policy, Rng& rng)
    : config_(config),
      policy_norm_(policy_norm),
      policy_(policy),
      disc_(demos.obsDim(), demos.actDim(), config.discriminator, config.airl_state_only, config.gamma, rng) {
  const Eigen::Index M = demos.numWithNext();
  if (M == 0 || Eigen::Index(demos.has_next.size()) != demos.size())
    throw std::invalid_argument(
        "airl needs demonstrations with next observations (every pair but an episode's last has one); this set has "
        "none");
  expert_obs_.resize(demos.obsDim(), M);
  expert_actions_.resize(demos.actDim(), M);
  expert_next_.resize(demos.obsDim(), M);
  for (Eigen::Index j = 0, k = 0; j < demos.size(); ++j)
    if (demos.has_next[size_t(j)]) {
      expert_obs_.col(k) = demos.obs.col(j);
      expert_actions_.col(k) = demos.actions.col(j);
      expert_next_.col(k++) = demos.next_obs.col(j);
    }
  if (config_.disc_obs_normalizer == DiscObsNormalizer::Expert)
    expert_norm_ = frozenStatistics(demos, config_.obs_clip);
}

void AirlReward::label(RolloutBuffer& rollout, Rng& rng, IterationStats& stats) {
  const RunningNormalizer& norm = *inputNormalizer();
  // The expert's log pi under the current policy (it moves every iteration), the rollout's from
  // its sampling (the policy has not moved since). The expert's states never end an episode.
  Eigen::VectorXd expert_log_probs;
  policy_.logProb(policy_norm_.normalize(expert_obs_), expert_actions_, expert_log_probs);
  disc_.pack(norm.normalize(expert_obs_), expert_actions_, norm.normalize(expert_next_),
             Eigen::VectorXd::Ones(expert_obs_.cols()), expert_log_probs, expert_x_);
  Eigen::VectorXd continues(rollout.size());
  for (Eigen::Index i = 0; i < rollout.size(); ++i) continues[i] = rollout.terminated[size_t(i)] ? 0.0 : 1.0;
  disc_.pack(norm.normalize(rollout.raw_obs), rollout.env_actions, norm.normalize(rollout.raw_next_obs), continues,
             rollout.log_probs, policy_x_);

  VarianceRegularizer regularizer(rollout, config_.vr_lambda, config_.vr_scale, config_.gamma, config_.vr_center);
  const DiscriminatorStepStats s = disc_.update(expert_x_, policy_x_, config_.disc_epochs, config_.disc_minibatches,
                                                rng, config_.vr_lambda > 0 ? &regularizer : nullptr);
  stats.d_loss = s.loss;
  stats.disc_expert_accuracy = s.expert_accuracy;
  stats.disc_policy_accuracy = s.policy_accuracy;
  rollout.rewards = config_.airl_entropy_bonus ? disc_.reward(policy_x_) : disc_.f(policy_x_);
  // Of the reward itself: log pi and the shift below have no gradient in g and h.
  regularizer.prepare(rollout.rewards);
  stats.vr_term = regularizer.scaledTerm();
  if (config_.airl_reward_floor) rollout.rewards = withLowestAtZero(rollout.rewards);
}

void AirlReward::save(Checkpoint& ck) const {
  const std::vector<int>& sizes = disc_.g().sizes();
  ck.put("airl_g.sizes", Eigen::Map<const Eigen::VectorXi>(sizes.data(), Eigen::Index(sizes.size())).cast<double>());
  ck.putBytes("airl_g.activation", activationName(disc_.g().activation()));
  ck.putInt("airl_state_only", disc_.stateOnly() ? 1 : 0);
  ck.putInt("airl_reward_floor", config_.airl_reward_floor ? 1 : 0);
  putNormalizer(ck, "airl_norm", *inputNormalizer());
  ck.put("airl_g", disc_.g().params());
  ck.put("airl_h", disc_.h().params());
  putOptimizer(ck, "airl_g_opt", disc_.gOptimizer());
  putOptimizer(ck, "airl_h_opt", disc_.hOptimizer());
}

void AirlReward::load(const Checkpoint& ck) {
  disc_.g().params() = ck.get("airl_g", disc_.g().numParams());
  disc_.h().params() = ck.get("airl_h", disc_.h().numParams());
  getOptimizer(ck, "airl_g_opt", disc_.gOptimizer());
  getOptimizer(ck, "airl_h_opt", disc_.hOptimizer());
}

LearnedReward::LearnedReward(const Checkpoint& ck, int obs_dim, int act_dim) {
  if (!ck.has("airl_g"))
    throw CheckpointError("the checkpoint holds no learned reward (airl_g): is it an airl session's?");
  state_only_ = ck.getInt("airl_state_only") != 0;
  floor_ = ck.getInt("airl_reward_floor") != 0;
  const std::vector<int> sizes = ck.getLayerSizes("airl_g.sizes", "airl_g", 0);
  const int in = obs_dim + (state_only_ ? 0 : act_dim);
  if (sizes.front() != in || sizes.back() != 1)
    throw CheckpointError("its learned reward takes " + std::to_string(sizes.front()) + " inputs, this task's " +
                          (state_only_ ? "observations" : "observations and actions") + " are " + std::to_string(in));
  try {
    g_ = Mlp(sizes, parseActivation(ck.getBytes("airl_g.activation")));
  } catch (const std::invalid_argument& e) {
    throw CheckpointError(std::string("bad learned reward description: ") + e.what());
  }
  g_.params() = ck.get("airl_g", g_.numParams());
  norm_ = readNormalizer(ck, "airl_norm", obs_dim);
  norm_.setFrozen(true);
}

void LearnedReward::label(RolloutBuffer& rollout, Rng&, IterationStats&) {
  if (state_only_)
    x_ = norm_.normalize(rollout.raw_obs);
  else
    stackRows(norm_.normalize(rollout.raw_obs), rollout.env_actions, x_);
  rollout.rewards = g_.forward(x_).row(0).transpose();
  if (floor_) rollout.rewards = withLowestAtZero(rollout.rewards);  // as the airl session used it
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
