#include "gail_vr/core/airl.h"

#include <cmath>
#include <stdexcept>

namespace gail_vr {

AirlDiscriminator::AirlDiscriminator(int obs_dim, int act_dim, const DiscriminatorConfig& config, bool state_only,
                                     double gamma, Rng& rng)
    : obs_dim_(obs_dim),
      act_dim_(act_dim),
      state_only_(state_only),
      gamma_(gamma),
      max_grad_norm_(config.max_grad_norm) {
  g_ = scalarNet(gInputDim(), config, rng);
  h_ = scalarNet(obs_dim, config, rng);
  g_opt_ = Optimizer(config.optimizer, g_.numParams());
  h_opt_ = Optimizer(config.optimizer, h_.numParams());
}

Eigen::MatrixXd AirlDiscriminator::gInput(const Eigen::MatrixXd& obs, const Eigen::MatrixXd& actions) const {
  if (state_only_) return obs;
  Eigen::MatrixXd x;
  stackRows(obs, actions, x);
  return x;
}

void AirlDiscriminator::pack(const Eigen::MatrixXd& obs, const Eigen::MatrixXd& actions,
                             const Eigen::MatrixXd& next_obs, const Eigen::VectorXd& continues,
                             const Eigen::VectorXd& log_probs, Eigen::MatrixXd& out) const {
  const Eigen::Index n = obs.cols();
  if (obs.rows() != obs_dim_ || next_obs.rows() != obs_dim_ || actions.rows() != act_dim_ || actions.cols() != n ||
      next_obs.cols() != n || continues.size() != n || log_probs.size() != n)
    throw std::invalid_argument("AirlDiscriminator::pack: inputs of inconsistent shapes");
  out.resize(inputRows(), n);
  out.topRows(gInputDim()) = gInput(obs, actions);
  out.middleRows(gInputDim(), obs_dim_) = obs;
  out.middleRows(gInputDim() + obs_dim_, obs_dim_) = next_obs;
  out.row(inputRows() - 2) = continues.transpose();
  out.row(inputRows() - 1) = log_probs.transpose();
}

Eigen::VectorXd AirlDiscriminator::f(const Eigen::MatrixXd& x) {
  const Eigen::Index B = x.cols();
  h_in_.resize(obs_dim_, 2 * B);
  h_in_.leftCols(B) = x.middleRows(gInputDim(), obs_dim_);
  h_in_.rightCols(B) = x.middleRows(gInputDim() + obs_dim_, obs_dim_);
  const Eigen::VectorXd hv = h_.forward(h_in_).row(0).transpose();
  const Eigen::VectorXd gv = g_.forward(x.topRows(gInputDim())).row(0).transpose();
  return gv + gamma_ * x.row(inputRows() - 2).transpose().cwiseProduct(hv.tail(B)) - hv.head(B);
}

Eigen::VectorXd AirlDiscriminator::logits(const Eigen::MatrixXd& x) {
  return f(x) - x.row(inputRows() - 1).transpose();
}

double AirlDiscriminator::lossAndGradient(const Eigen::MatrixXd& expert, const Eigen::MatrixXd& policy,
                                          const Eigen::VectorXd* vr_weights, DiscriminatorStepStats* stats) {
  const Eigen::Index BE = expert.cols(), BP = policy.cols(), B = BE + BP;
  if (vr_weights && vr_weights->size() != BP)
    throw std::invalid_argument("AirlDiscriminator: one variance weight per policy sample expected");
  both_.resize(inputRows(), B);
  both_.leftCols(BE) = expert;
  both_.rightCols(BP) = policy;
  g_.zeroGrad();
  h_.zeroGrad();
  // f leaves g's forward of g(x) and h's of [h(s) | h(s')] cached for the backward passes.
  const Eigen::VectorXd z = f(both_) - both_.row(inputRows() - 1).transpose();
  Eigen::VectorXd de, dp, dz(B);
  const double loss = bceWithLogits(z.head(BE), 1.0, de) + bceWithLogits(z.tail(BP), 0.0, dp);
  dz << de, dp;
  double total = loss;
  if (vr_weights) {  // r = z, so dr/dz = 1
    total -= vr_weights->dot(z.tail(BP));
    dz.tail(BP) -= *vr_weights;
  }
  g_.backward(dz.transpose());
  Eigen::MatrixXd dh(1, 2 * B);
  dh.leftCols(B) = -dz.transpose();
  dh.rightCols(B) = gamma_ * both_.row(inputRows() - 2).cwiseProduct(dz.transpose());
  h_.backward(dh);
  if (stats) {
    stats->loss = loss;
    stats->expert_accuracy = (z.head(BE).array() > 0).cast<double>().mean();
    stats->policy_accuracy = (z.tail(BP).array() < 0).cast<double>().mean();
  }
  return total;
}

DiscriminatorStepStats AirlDiscriminator::step(const Eigen::MatrixXd& expert, const Eigen::MatrixXd& policy,
                                               const Eigen::VectorXd* vr_weights, Rng&) {
  DiscriminatorStepStats stats;
  lossAndGradient(expert, policy, vr_weights, &stats);
  // One clip over both networks' gradients, as over one parameter vector.
  const double norm = std::sqrt(g_.grad().squaredNorm() + h_.grad().squaredNorm());
  if (max_grad_norm_ > 0 && norm > max_grad_norm_) {
    const double scale = max_grad_norm_ / (norm + 1e-6);
    g_.grad() *= scale;
    h_.grad() *= scale;
  }
  g_opt_.step(g_.params(), g_.grad());
  h_opt_.step(h_.params(), h_.grad());
  return stats;
}

}  // namespace gail_vr
