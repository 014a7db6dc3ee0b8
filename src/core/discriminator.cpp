#include "gail_vr/core/discriminator.h"

#include <cmath>
#include <numeric>
#include <stdexcept>

namespace gail_vr {

double softplus(double x) { return x > 0 ? x + std::log1p(std::exp(-x)) : std::log1p(std::exp(x)); }
double sigmoid(double x) {
  if (x >= 0) return 1.0 / (1.0 + std::exp(-x));
  const double e = std::exp(x);
  return e / (1.0 + e);
}

double bceWithLogits(const Eigen::VectorXd& logits, double label, Eigen::VectorXd& dlogits) {
  const Eigen::Index B = logits.size();
  dlogits.resize(B);
  double loss = 0;
  for (Eigen::Index b = 0; b < B; ++b) {
    // label 1: softplus(-z), d = sigmoid(z) - 1; label 0: softplus(z), d = sigmoid(z).
    const double z = logits[b];
    loss += label * softplus(-z) + (1.0 - label) * softplus(z);
    dlogits[b] = (sigmoid(z) - label) / double(B);
  }
  return loss / double(B);
}

RewardForm parseRewardForm(const std::string& name) {
  if (name == "gail") return RewardForm::Gail;
  if (name == "airl_logit") return RewardForm::AirlLogit;
  if (name == "positive_log") return RewardForm::PositiveLog;
  throw std::invalid_argument("unknown reward_form '" + name + "' (expected gail, airl_logit or positive_log)");
}

std::string rewardFormName(RewardForm form) {
  return form == RewardForm::Gail ? "gail" : form == RewardForm::AirlLogit ? "airl_logit" : "positive_log";
}

double rewardOfLogit(RewardForm form, double z) {
  switch (form) {
    case RewardForm::Gail:
      return softplus(z);
    case RewardForm::AirlLogit:
      return z;
    case RewardForm::PositiveLog:
      return -softplus(-z);
  }
  return 0;
}

double rewardSlopeOfLogit(RewardForm form, double z) {
  switch (form) {
    case RewardForm::Gail:
      return sigmoid(z);
    case RewardForm::AirlLogit:
      return 1.0;
    case RewardForm::PositiveLog:
      return sigmoid(-z);
  }
  return 0;
}

Eigen::VectorXd withLowestAtZero(const Eigen::VectorXd& r) { return (r.array() - r.minCoeff()).matrix(); }

Mlp scalarNet(int input_dim, const DiscriminatorConfig& config, Rng& rng) {
  Mlp net(layerSizes(input_dim, config.hidden, 1), config.activation);
  net.initOrthogonal(rng, std::sqrt(2.0), 1.0);
  return net;
}

Discriminator::Discriminator(int input_dim, const DiscriminatorConfig& config, Rng& rng)
    : config_(config), net_(scalarNet(input_dim, config, rng)) {
  gp_net_ = net_;
  optimizer_ = Optimizer(config.optimizer, net_.numParams());
}

Eigen::VectorXd Discriminator::rewardSlope(const Eigen::VectorXd& logits) const {
  if (config_.loss == DiscriminatorLoss::Wasserstein) return Eigen::VectorXd::Ones(logits.size());
  const RewardForm form = config_.reward_form;
  return logits.unaryExpr([form](double z) { return rewardSlopeOfLogit(form, z); });
}

Eigen::VectorXd Discriminator::reward(const Eigen::MatrixXd& x) {
  const Eigen::VectorXd z = logits(x);
  // The Wasserstein loss fixes the critic only up to a constant, and with the raw critic as reward
  // that constant is a per-step bonus (or cost) of staying alive: once it drifts below zero a
  // policy on a terminating task learns to fall at once. The batch's lowest critic value is the
  // reward's zero, so every reward is >= 0 like GAIL's -log(1 - D).
  return config_.loss == DiscriminatorLoss::Wasserstein ? withLowestAtZero(z) : regularizedRewardOfLogits(z);
}

Eigen::VectorXd Discriminator::regularizedReward(const Eigen::MatrixXd& x) {
  return regularizedRewardOfLogits(logits(x));
}

Eigen::VectorXd Discriminator::regularizedRewardOfLogits(const Eigen::VectorXd& logits) const {
  if (config_.loss == DiscriminatorLoss::Wasserstein) return logits;
  const RewardForm form = config_.reward_form;
  return logits.unaryExpr([form](double z) { return rewardOfLogit(form, z); });
}

double Discriminator::lossAndGradient(const Eigen::MatrixXd& expert, const Eigen::MatrixXd& policy,
                                      const Eigen::VectorXd* vr_weights, const Eigen::VectorXd& interpolation,
                                      DiscriminatorStepStats* stats) {
  const Eigen::Index BE = expert.cols(), BP = policy.cols();
  if (vr_weights && vr_weights->size() != BP)
    throw std::invalid_argument("Discriminator: one variance weight per policy sample expected");
  net_.zeroGrad();
  // One forward over [expert | policy].
  both_.resize(expert.rows(), BE + BP);
  both_.leftCols(BE) = expert;
  both_.rightCols(BP) = policy;
  const Eigen::VectorXd z = net_.forward(both_).row(0).transpose();
  Eigen::VectorXd dz(BE + BP);
  double loss;
  if (config_.loss == DiscriminatorLoss::Bce) {
    Eigen::VectorXd de, dp;
    loss = bceWithLogits(z.head(BE), 1.0, de) + bceWithLogits(z.tail(BP), 0.0, dp);
    dz << de, dp;
  } else {
    loss = z.tail(BP).mean() - z.head(BE).mean();
    dz.head(BE).setConstant(-1.0 / double(BE));
    dz.tail(BP).setConstant(1.0 / double(BP));
  }
  double total = loss;
  if (vr_weights) {
    const Eigen::VectorXd slope = rewardSlope(z.tail(BP));
    const Eigen::VectorXd r = regularizedRewardOfLogits(z.tail(BP));
    total -= vr_weights->dot(r);
    dz.tail(BP) -= vr_weights->cwiseProduct(slope);
  }
  net_.backward(dz.transpose());
  if (stats) {
    stats->loss = loss;
    stats->expert_accuracy = (z.head(BE).array() > 0).cast<double>().mean();
    stats->policy_accuracy = (z.tail(BP).array() < 0).cast<double>().mean();
  }
  if (config_.gp_coef > 0) {
    const Eigen::Index B = std::min(BE, BP);
    if (interpolation.size() != B) throw std::invalid_argument("Discriminator: one interpolation weight per pair");
    Eigen::MatrixXd mixed = policy.leftCols(B);
    for (Eigen::Index b = 0; b < B; ++b) mixed.col(b) += interpolation[b] * (expert.col(b) - policy.col(b));
    gp_net_.params() = net_.params();
    gp_net_.zeroGrad();
    gp_net_.forward(mixed);
    const Eigen::MatrixXd& G = gp_net_.inputGradient();
    const Eigen::ArrayXd norms = G.colwise().norm().transpose().array();
    const double gp = (norms - 1.0).square().mean();
    // d/dG of kappa * mean (|G_b| - 1)^2 = kappa * 2/B (|G_b| - 1) G_b / |G_b|.
    const Eigen::ArrayXd scale = config_.gp_coef * 2.0 / double(B) * (norms - 1.0) / norms.max(1e-12);
    gp_net_.inputGradientBackward((G.array().rowwise() * scale.transpose()).matrix());
    net_.grad() += gp_net_.grad();
    total += config_.gp_coef * gp;
    if (stats) stats->gp = gp;
  }
  return total;
}

DiscriminatorStepStats MinibatchDiscriminator::update(const Eigen::MatrixXd& expert, const Eigen::MatrixXd& policy,
                                                      int epochs, int minibatches, Rng& rng,
                                                      VarianceRegularizer* regularizer,
                                                      const ExpertPairs* expert_pairs) {
  const Eigen::Index n = policy.cols(), M = expert.cols();
  const Eigen::Index mb = n / minibatches;
  if (mb < 1) throw std::invalid_argument("disc_minibatches exceeds the rollout size");
  std::vector<Eigen::Index> order(static_cast<size_t>(n));
  std::iota(order.begin(), order.end(), 0);
  Eigen::MatrixXd mb_policy(policy.rows(), mb), mb_expert(expert.rows(), mb);
  Eigen::VectorXd weights(mb);
  DiscriminatorStepStats mean;
  for (int epoch = 0; epoch < epochs; ++epoch) {
    if (regularizer) regularizer->prepare(regularizedReward(policy).head(regularizer->size()));
    rng.shuffle(order);
    mean = DiscriminatorStepStats();
    for (int m = 0; m < minibatches; ++m) {
      for (Eigen::Index k = 0; k < mb; ++k) {
        const Eigen::Index i = order[size_t(m * mb + k)];
        mb_policy.col(k) = policy.col(i);
        mb_expert.col(k) =
            expert.col(expert_pairs ? expert_pairs->sampleOne(rng) : Eigen::Index(rng.below(uint64_t(M))));
        if (regularizer) weights[k] = i < regularizer->size() ? regularizer->weight(i, mb) : 0.0;
      }
      const DiscriminatorStepStats s = step(mb_expert, mb_policy, regularizer ? &weights : nullptr, rng);
      mean.loss += s.loss;
      mean.gp += s.gp;
      mean.expert_accuracy += s.expert_accuracy;
      mean.policy_accuracy += s.policy_accuracy;
    }
    mean.loss /= minibatches;
    mean.gp /= minibatches;
    mean.expert_accuracy /= minibatches;
    mean.policy_accuracy /= minibatches;
  }
  return mean;
}

DiscriminatorStepStats Discriminator::step(const Eigen::MatrixXd& expert, const Eigen::MatrixXd& policy,
                                           const Eigen::VectorXd* vr_weights, Rng& rng) {
  Eigen::VectorXd interpolation;
  if (config_.gp_coef > 0) {
    interpolation.resize(std::min(expert.cols(), policy.cols()));
    for (Eigen::Index b = 0; b < interpolation.size(); ++b) interpolation[b] = rng.uniform();
  }
  DiscriminatorStepStats stats;
  lossAndGradient(expert, policy, vr_weights, interpolation, &stats);
  clipGradNorm(net_.grad(), config_.max_grad_norm);
  optimizer_.step(net_.params(), net_.grad());
  return stats;
}

}  // namespace gail_vr
