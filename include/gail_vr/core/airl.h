#pragma once
// AIRL (Fu et al. 2018): the discriminator D = exp(f) / (exp(f) + pi(a|s)) with
//   f(s, a, s') = g(s, a) + gamma * (1 - terminal) * h(s') - h(s),
// g the reward approximator (g(s) with state_only: the form whose reward transfers to changed
// dynamics) and h a shaping potential. D's logit is f - log pi(a|s), and the policy's reward
// log D - log(1 - D) is that logit (or f alone: TrainerConfig::airl_entropy_bonus). Expert label
// 1, BCE with logits, like gail's.
//
// Its inputs are packed columns, so that the minibatch loop of discriminator.h can sample them:
//   [g input (obs; action, or obs alone); obs; next obs; 1 - terminal; log pi(a|s)]
// with every observation normalized.
#include <Eigen/Dense>

#include "gail_vr/core/discriminator.h"
#include "gail_vr/core/mlp.h"
#include "gail_vr/core/optimizer.h"

namespace gail_vr {

class AirlDiscriminator : public MinibatchDiscriminator {
public:
  AirlDiscriminator() = default;
  // g and h are MLPs with config's hidden layers and activation (config.loss and gp_coef unused),
  // each with its own optimizer of config's settings; config.max_grad_norm clips their joint norm.
  AirlDiscriminator(int obs_dim, int act_dim, const DiscriminatorConfig& config, bool state_only, double gamma,
                    Rng& rng);

  int inputRows() const { return gInputDim() + 2 * obs_dim_ + 2; }
  int gInputDim() const { return obs_dim_ + (state_only_ ? 0 : act_dim_); }
  bool stateOnly() const { return state_only_; }
  // Packs columns (obs and next_obs normalized; continues 1 - terminal; log_probs log pi(a|s)).
  void pack(const Eigen::MatrixXd& obs, const Eigen::MatrixXd& actions, const Eigen::MatrixXd& next_obs,
            const Eigen::VectorXd& continues, const Eigen::VectorXd& log_probs, Eigen::MatrixXd& out) const;
  // The g input of obs and actions (actions ignored when state_only).
  Eigen::MatrixXd gInput(const Eigen::MatrixXd& obs, const Eigen::MatrixXd& actions) const;

  Eigen::VectorXd f(const Eigen::MatrixXd& x);       // per packed column
  Eigen::VectorXd logits(const Eigen::MatrixXd& x);  // f - log pi
  Eigen::VectorXd reward(const Eigen::MatrixXd& x) { return logits(x); }
  Eigen::VectorXd regularizedReward(const Eigen::MatrixXd& x) override { return reward(x); }
  // The learned reward g alone, of g inputs (gInput): what a transferred reward serves.
  Eigen::VectorXd learnedReward(const Eigen::MatrixXd& g_input) { return g_.forward(g_input).row(0).transpose(); }

  DiscriminatorStepStats step(const Eigen::MatrixXd& expert, const Eigen::MatrixXd& policy,
                              const Eigen::VectorXd* vr_weights, Rng& rng) override;
  // The minibatch loss (BCE, less sum_b vr_weights_b * r_b when given) and its gradient in
  // g().grad() and h().grad(), without stepping.
  double lossAndGradient(const Eigen::MatrixXd& expert, const Eigen::MatrixXd& policy,
                         const Eigen::VectorXd* vr_weights, DiscriminatorStepStats* stats = nullptr);

  Mlp& g() { return g_; }
  Mlp& h() { return h_; }
  const Mlp& g() const { return g_; }
  const Mlp& h() const { return h_; }
  Optimizer& gOptimizer() { return g_opt_; }
  Optimizer& hOptimizer() { return h_opt_; }
  const Optimizer& gOptimizer() const { return g_opt_; }
  const Optimizer& hOptimizer() const { return h_opt_; }

private:
  int obs_dim_ = 0, act_dim_ = 0;
  bool state_only_ = false;
  double gamma_ = 0.99, max_grad_norm_ = 0;
  Mlp g_, h_;
  Optimizer g_opt_, h_opt_;
  Eigen::MatrixXd both_, h_in_;
};

}  // namespace gail_vr
