#pragma once
// Discriminators of the adversarial family over inputs x = [normalized obs; action] (columns).
//   gail / gail_vr: D = sigmoid(logit), expert label 1, BCE with logits, reward softplus(logit) = -log(1 - D)
//                   (or another RewardForm of the logit).
//   gail_gp: BCE + kappa * E[(|grad_x logit(x_hat)| - 1)^2] on uniform interpolates x_hat.
//   wgail:   critic c = logit (linear), L = E_policy[c] - E_expert[c] + kappa * GP, reward c - min_batch c.
// gail_vr adds -lambda * f(w), f the variance term of rollout.h (see docs/ARCHITECTURE.md §4.2).
#include <Eigen/Dense>
#include <string>
#include <vector>

#include "gail_vr/core/absorbing.h"
#include "gail_vr/core/mlp.h"
#include "gail_vr/core/optimizer.h"
#include "gail_vr/core/variance_regularizer.h"

namespace gail_vr {

enum class DiscriminatorLoss { Bce, Wasserstein };

// The reward a BCE discriminator hands out, as a function of its logit z = log D - log(1 - D):
//   gail          -log(1 - D) = softplus(z), always > 0: it pays for surviving;
//   airl_logit    log D - log(1 - D) = z, DAC's and AIRL's;
//   positive_log  log D = -softplus(-z), always < 0: it pays for ending an episode.
// Their slopes dr/dz decide where GAIL-VR's push vanishes (docs/OFF_POLICY_VR.md).
enum class RewardForm { Gail, AirlLogit, PositiveLog };
RewardForm parseRewardForm(const std::string& name);  // throws std::invalid_argument naming the choices
std::string rewardFormName(RewardForm form);
double rewardOfLogit(RewardForm form, double z);
double rewardSlopeOfLogit(RewardForm form, double z);  // dr/dz

struct DiscriminatorConfig {
  DiscriminatorLoss loss = DiscriminatorLoss::Bce;
  std::vector<int> hidden{100, 100};
  Activation activation = Activation::Tanh;
  OptimizerConfig optimizer{OptimizerType::Adam, 3e-4, 0.9, 0.999, 0.99, 1e-8};
  double gp_coef = 0.0;  // kappa; 0 disables the gradient penalty
  double max_grad_norm = 0.0;
  RewardForm reward_form = RewardForm::Gail;  // BCE only: the Wasserstein critic's reward is its output
};

// Statistics of one discriminator step (on its minibatch).
struct DiscriminatorStepStats {
  double loss = 0;                                  // BCE (or Wasserstein) part
  double gp = 0;                                    // gradient penalty, before kappa
  double expert_accuracy = 0, policy_accuracy = 0;  // logit > 0 on expert, < 0 on policy
  DiscriminatorStepStats& operator+=(const DiscriminatorStepStats& o) {
    loss += o.loss, gp += o.gp, expert_accuracy += o.expert_accuracy, policy_accuracy += o.policy_accuracy;
    return *this;
  }
};

// A scalar-output network of config's hidden layers and activation over input_dim inputs, with
// the discriminators' initialization (orthogonal, gain sqrt(2), output gain 1).
Mlp scalarNet(int input_dim, const DiscriminatorConfig& config, Rng& rng);

// r less its lowest value: the reward floor of wgail and of airl's reward_floor, so that every
// reward is >= 0 and staying alive is never a cost (docs/ARCHITECTURE.md §4.2).
Eigen::VectorXd withLowestAtZero(const Eigen::VectorXd& r);

double softplus(double x);
double sigmoid(double x);
// Mean BCE-with-logits of logits against one label (1 or 0), and its gradient dL/dlogit.
double bceWithLogits(const Eigen::VectorXd& logits, double label, Eigen::VectorXd& dlogits);

// The minibatch loop every discriminator shares (the GAIL family's below, AIRL's in airl.h): it
// scores columns of its inputs and steps on minibatches of expert and policy columns.
class MinibatchDiscriminator {
public:
  virtual ~MinibatchDiscriminator() = default;
  // The rewards the variance regularizer acts on, one per input column.
  virtual Eigen::VectorXd regularizedReward(const Eigen::MatrixXd& x) = 0;
  // One optimizer step on a minibatch. With vr_weights (B, one per policy column), the term
  // -(sum_b vr_weights_b * r(policy_b)) is added to the loss (the caller folds -lambda and n/|B| in).
  virtual DiscriminatorStepStats step(const Eigen::MatrixXd& expert, const Eigen::MatrixXd& policy,
                                      const Eigen::VectorXd* vr_weights, Rng& rng) = 0;

  // One update on a rollout's columns: `epochs` passes over `policy` (input x n) in `minibatches`
  // shuffled minibatches of n / minibatches columns, each paired with as many `expert` columns
  // drawn uniformly with replacement (with expert_pairs, by its weights: absorbing states), one
  // step each. With a regularizer, its f and g_t are recomputed from the current rewards of the
  // rollout's columns (the first regularizer->size() of policy; any after them, absorbing
  // states', weigh 0) at every epoch's start and weight the policy columns. Returns the last
  // epoch's means over its minibatches; throws std::invalid_argument when a minibatch would be
  // empty.
  DiscriminatorStepStats update(const Eigen::MatrixXd& expert, const Eigen::MatrixXd& policy, int epochs,
                                int minibatches, Rng& rng, VarianceRegularizer* regularizer = nullptr,
                                const ExpertPairs* expert_pairs = nullptr);
};

class Discriminator : public MinibatchDiscriminator {
public:
  Discriminator() = default;
  Discriminator(int input_dim, const DiscriminatorConfig& config, Rng& rng);

  // Fake rewards of inputs (input x B); wgail's are shifted so that the batch's lowest is 0.
  Eigen::VectorXd reward(const Eigen::MatrixXd& x);
  // The rewards the variance regularizer acts on: reward(x) for BCE; for the Wasserstein loss
  // the critic's output itself (reward(x) before the batch's shift, which the loss cannot
  // differentiate through).
  Eigen::VectorXd regularizedReward(const Eigen::MatrixXd& x) override;
  // regularizedReward and its slope dr/dlogit, of given logits.
  Eigen::VectorXd regularizedRewardOfLogits(const Eigen::VectorXd& logits) const;
  Eigen::VectorXd rewardSlope(const Eigen::VectorXd& logits) const;
  Eigen::VectorXd logits(const Eigen::MatrixXd& x) { return net_.forward(x).row(0).transpose(); }

  DiscriminatorStepStats step(const Eigen::MatrixXd& expert, const Eigen::MatrixXd& policy,
                              const Eigen::VectorXd* vr_weights, Rng& rng) override;

  // The full minibatch loss and its gradient in net().grad(), without stepping (used by step and
  // by the gradient tests). `interpolation` (B) fixes the GP's mixing weights.
  double lossAndGradient(const Eigen::MatrixXd& expert, const Eigen::MatrixXd& policy,
                         const Eigen::VectorXd* vr_weights, const Eigen::VectorXd& interpolation,
                         DiscriminatorStepStats* stats = nullptr);

  Mlp& net() { return net_; }
  const Mlp& net() const { return net_; }
  Optimizer& optimizer() { return optimizer_; }
  const Optimizer& optimizer() const { return optimizer_; }
  const DiscriminatorConfig& config() const { return config_; }

private:
  DiscriminatorConfig config_;
  Mlp net_;
  // The gradient penalty runs on a copy of the network: its batch differs from the main
  // forward's, and sharing one workspace reallocated every cached matrix twice per step.
  Mlp gp_net_;
  Optimizer optimizer_;
  Eigen::MatrixXd both_;
};

}  // namespace gail_vr
