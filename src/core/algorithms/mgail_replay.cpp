// mgail_replay: MGAIL (Baram et al. 2017) as published, in the replay loop. Every env step's
// transition joins the replay buffer; each update then takes, from the buffer,
//   - one step of the forward model s' = f(s, a) (core/mgail.h) on a uniform batch,
//   - one step of the BCE discriminator on that batch's pairs against the expert's,
//   - one step of the policy by mgailPolicyLoss on `mgail.chunks` runs of `mgail.horizon` real
//     consecutive states: the policy's reparameterized action at each (fresh noise), judged by
//     log D, the gradient carried back through the model from step to step.
// Two departures from the paper (study mgail_replay, inverted_pendulum):
// - Raw observations for the model, the discriminator and the policy. In a development probe
//   with them standardized by the demonstrations' narrow statistics, the visited states lay far
//   out and the model's loss was 8-63 (2e-5 raw).
// - A gradient penalty on the discriminator (gp_coef 10). Without it the discriminator saturates
//   (D-loss 0.007, policy accuracy 0.998) and the policy stays at 45-60 steps; with it the
//   discriminator stays near chance on the policy's pairs and the policy gets further (122-482
//   steps at 21k-43k) before the chain through the model explodes. Neither learns the task.
// There is no critic in the paper: a chunk's end is not bootstrapped. mgail.critic (off by
// default) goes beyond it: twin critics of the discriminator's reward -log(1 - D), trained from
// the buffer as SAC's are (without the entropy), value each chunk's last step (mgailPolicyLoss).
// The policy's loss and entropy go to the replay loop's actor_loss and sac_entropy columns, the
// model's loss to model_loss, the critics' to q1, q2 and critic_loss.
#include <cmath>
#include <memory>
#include <stdexcept>

#include "gail_vr/core/absorbing.h"
#include "gail_vr/core/algorithm.h"
#include "gail_vr/core/mgail.h"
#include "gail_vr/core/policy_io.h"
#include "gail_vr/core/training_loop.h"

namespace gail_vr {

namespace {
class MgailReplayLearner : public OffPolicyLearner {
public:
  explicit MgailReplayLearner(const LearnerParts& p)
      : config_(p.config),
        low_(p.low),
        high_(p.high),
        expert_(*p.demos, false),
        policy_(p.obs_dim, int(p.low.size()), p.config.policy_hidden, p.config.activation, p.config.init_log_std) {
    policy_.init(p.rng);
    policy_opt_ = Optimizer(config_.policy_optimizer, policy_.net().numParams());
    model_ = ForwardModel(p.obs_dim, int(p.low.size()), config_.mgail.model_hidden, config_.activation,
                          config_.mgail.model_optimizer, p.rng);
    disc_ = Discriminator(p.obs_dim + int(p.low.size()), config_.discriminator, p.rng);
    stackRows(expert_.obs, expert_.actions, expert_x_);
    if (config_.mgail.critic)  // drawn last: without it every other draw is as before
      critic_ = std::make_unique<TwinCriticT<double>>(p.obs_dim, int(p.low.size()), config_.sac.hidden,
                                                      config_.sac.activation, config_.sac.critic_optimizer, p.rng);
  }

  void explore(const Eigen::MatrixXf& obs, Rng& rng, Eigen::MatrixXf& actions) override {
    policy_.sample(obs.cast<double>(), rng, sampled_, log_probs_);
    actions = sampled_.cast<float>();
  }

  void update(const ReplayBatch& batch, Rng& rng, OffPolicyStats& sums) override {
    const Eigen::Index B = batch.rewards.size();
    const Eigen::MatrixXd obs = batch.obs.cast<double>(), next = batch.next_obs.cast<double>();
    const Eigen::MatrixXd actions = batch.actions.cast<double>();
    model_loss_ += model_.lossAndGradient(obs, actions, next);
    model_.optimizer().step(model_.net().params(), model_.net().grad());

    stackRows(obs, actions, policy_x_);
    expert_.sampleColumns(expert_x_, int(B), rng, expert_batch_);
    disc_sum_ += disc_.step(expert_batch_, policy_x_, nullptr, rng);
    if (critic_) trainCritic(batch, obs, actions, next, rng, sums);

    sampleChunks(rng);
    sums.actor_loss += mgailPolicyLoss(policy_, disc_, model_, chunks_, config_.gamma, low_, high_,
                                       config_.mgail.straight_through, critic_.get());
    grad_norm_ += clipGradNorm(policy_.net().grad(), config_.ppo.max_grad_norm);
    policy_opt_.step(policy_.net().params(), policy_.net().grad());
    policy_.net().extra() = policy_.net().extra().cwiseMax(config_.mgail.min_log_std);  // -inf: none
    sums.entropy += policy_.entropy();
    ++updates_;
  }

  // No critic: no TD errors (vr_lambda is refused) and no advantages (their variance is reported as 0).
  Eigen::MatrixXf tdErrors(const ReplayBatch& batch, Rng&) override {
    return Eigen::MatrixXf::Zero(batch.rewards.size(), 2);
  }
  double advantageVariance(const ReplayBatch&) override { return 0.0; }
  Eigen::MatrixXf meanActions(const Eigen::MatrixXf& obs) override {
    return policy_.mean(obs.cast<double>()).cast<float>();
  }

  void report(IterationStats& stats) override {
    if (updates_ == 0) return;
    reportDiscriminatorMeans(disc_sum_, updates_, stats);
    const double n = double(updates_);
    stats.model_loss = model_loss_ / n;
    stats.ppo.policy_grad_norm = grad_norm_ / n;
    disc_sum_ = {};
    model_loss_ = grad_norm_ = 0;
    updates_ = 0;
  }

  GaussianPolicy exportPolicy() const override { return policy_; }
  bool finite() const override {
    return policy_.net().params().allFinite() && model_.net().params().allFinite() &&
           disc_.net().params().allFinite() &&
           (!critic_ || (critic_->net(0).params().allFinite() && critic_->net(1).params().allFinite()));
  }
  double actorLearningRate() const override { return config_.policy_optimizer.learning_rate; }
  void save(Checkpoint& ck) const override {
    ck.put("mgail.policy", policy_.net().params());
    putOptimizer(ck, "mgail.policy_opt", policy_opt_);
    ck.put("mgail.model", model_.net().params());
    putOptimizer(ck, "mgail.model_opt", model_.optimizer());
    ck.put("disc", disc_.net().params());
    putOptimizer(ck, "disc_opt", disc_.optimizer());
    if (critic_) critic_->save(ck, "mgail.critic");
  }
  void load(const Checkpoint& ck) override {
    policy_.net().params() = ck.get("mgail.policy", policy_.net().numParams());
    getOptimizer(ck, "mgail.policy_opt", policy_opt_);
    model_.net().params() = ck.get("mgail.model", model_.net().numParams());
    getOptimizer(ck, "mgail.model_opt", model_.optimizer());
    disc_.net().params() = ck.get("disc", disc_.net().numParams());
    getOptimizer(ck, "disc_opt", disc_.optimizer());
    if (critic_) critic_->load(ck, "mgail.critic");
  }

  void attach(const ReplayBuffer& replay, int stride) override {
    replay_ = &replay;
    stride_ = stride;
  }

private:
  // One step of the twin critics on the batch: y = r(s, a) + gamma (1 - terminated)
  // min_j Qbar_j(s', a'), a' the policy's clipped sample at s', r the current discriminator's
  // reward -log(1 - D) >= 0, not the chain's score log D <= 0: a termination's value is 0, so a
  // reward below 0 would pay for ending episodes (the point mass's return fell to -87 with it).
  void trainCritic(const ReplayBatch& batch, const Eigen::MatrixXd& obs, const Eigen::MatrixXd& actions,
                   const Eigen::MatrixXd& next, Rng& rng, OffPolicyStats& sums) {
    const Eigen::VectorXd r = disc_.reward(policy_x_);
    policy_.sample(next, rng, sampled_, log_probs_);
    sampled_ = sampled_.cwiseMax(low_.replicate(1, next.cols())).cwiseMin(high_.replicate(1, next.cols()));
    const Eigen::VectorXd bootstrap = critic_->targetMin(next, sampled_);
    Eigen::VectorXd y(r.size());
    for (Eigen::Index b = 0; b < y.size(); ++b)
      y[b] = r[b] + config_.gamma * (1.0 - double(batch.terminated[b])) * bootstrap[b];
    double q1 = 0, q2 = 0;
    sums.critic_loss += critic_->train(obs, actions, y, q1, q2);
    sums.q1 += q1;
    sums.q2 += q2;
    critic_->polyak(config_.sac.tau);
  }

  // mgailPolicyLoss's chunks from the buffer: real states, fresh noise; a chunk goes on from step
  // k to k + 1 where its episode does.
  void sampleChunks(Rng& rng) {
    const int H = config_.mgail.horizon, C = config_.mgail.chunks;
    replay_->sampleChunks(C, H, stride_, rng, steps_, valid_);
    chunks_.obs.resize(size_t(H));
    chunks_.noise.resize(size_t(H));
    chunks_.valid.resize(size_t(H));
    chunks_.cont.resize(size_t(H));
    for (int k = 0; k < H; ++k) {
      const ReplayBatch& b = steps_[size_t(k)];
      chunks_.obs[size_t(k)] = b.obs.cast<double>();
      Eigen::MatrixXd& noise = chunks_.noise[size_t(k)];
      noise.resize(low_.size(), C);
      for (Eigen::Index j = 0; j < noise.size(); ++j) noise.data()[j] = rng.normal();
      chunks_.valid[size_t(k)] = valid_[size_t(k)].cast<double>();
      chunks_.cont[size_t(k)] =
          (valid_[size_t(k)].array() * (1.0f - b.terminated.array()) * (1.0f - b.truncated.array())).cast<double>();
    }
  }

  const TrainerConfig& config_;
  const ReplayBuffer* replay_ = nullptr;
  int stride_ = 1;
  Eigen::VectorXd low_, high_;
  ExpertPairs expert_;
  GaussianPolicy policy_;
  Optimizer policy_opt_;
  ForwardModel model_;
  Discriminator disc_;
  std::unique_ptr<TwinCriticT<double>> critic_;  // mgail.critic
  Eigen::MatrixXd expert_x_, expert_batch_, policy_x_, sampled_;
  Eigen::VectorXd log_probs_;
  std::vector<ReplayBatch> steps_;
  std::vector<Eigen::VectorXf> valid_;
  MgailChunks chunks_;
  DiscriminatorStepStats disc_sum_;
  double model_loss_ = 0, grad_norm_ = 0;
  int64_t updates_ = 0;
};
}  // namespace

AlgorithmRecipe mgailReplayRecipe() {
  AlgorithmRecipe r = offPolicyRecipe(
      "mgail_replay", "MGAIL as published: model, discriminator and policy from a replay buffer (replay loop)");
  r.needs_demonstrations = true;
  r.adversarial = true;
  r.learns_from_rewards = false;  // the policy follows the discriminator's gradient
  r.section = "";
  r.borrowed_sections = {"mgail", "sac"};  // sac: the sizes of mgail.critic
  r.defaults = [replay_loop = r.defaults](TrainerConfig& c) {
    replay_loop(c);
    c.discriminator.gp_coef = 10.0;  // not the paper's: without it the pathwise gradient explodes (mgail_replay.yaml)
  };
  r.validate = [](const TrainerConfig& c) {
    validateReplayLoop(c);
    auto require = [](bool ok, const std::string& what) {
      if (!ok) throw std::invalid_argument("invalid trainer config: " + what + " for mgail_replay");
    };
    require(c.discriminator.loss == DiscriminatorLoss::Bce, "discriminator.loss must be bce");
    require(c.vr_lambda == 0, "vr_lambda must be 0 (the regularizer acts on a critic's errors; mgail has no critic)");
    if (c.mgail.critic) c.sac.validate();
  };
  r.learner = [](const LearnerParts& p) { return std::make_unique<MgailReplayLearner>(p); };
  return r;
}

}  // namespace gail_vr
