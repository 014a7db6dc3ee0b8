#include "gail_vr/core/optimizer.h"

#include <cmath>
#include <stdexcept>

namespace gail_vr {

OptimizerType parseOptimizerType(const std::string& name) {
  if (name == "adam") return OptimizerType::Adam;
  if (name == "rmsprop") return OptimizerType::RmsProp;
  throw std::invalid_argument("unknown optimizer '" + name + "' (expected adam or rmsprop)");
}

Optimizer::Optimizer(const OptimizerConfig& config, Eigen::Index num_params)
    : config_(config),
      learning_rate_(config.learning_rate),
      m_(Eigen::VectorXd::Zero(num_params)),
      v_(Eigen::VectorXd::Zero(num_params)) {
  if (!(config.learning_rate > 0)) throw std::invalid_argument("optimizer learning_rate must be > 0");
  if (!(config.eps > 0)) throw std::invalid_argument("optimizer eps must be > 0");
}

void Optimizer::step(Eigen::VectorXd& params, const Eigen::VectorXd& grad) {
  if (params.size() != m_.size() || grad.size() != m_.size())
    throw std::invalid_argument("Optimizer::step: parameter count differs from the optimizer's");
  ++steps_;
  if (config_.type == OptimizerType::Adam) {
    m_ = config_.beta1 * m_ + (1.0 - config_.beta1) * grad;
    v_ = config_.beta2 * v_ + (1.0 - config_.beta2) * grad.cwiseAbs2();
    const double c1 = 1.0 - std::pow(config_.beta1, double(steps_));
    const double c2 = 1.0 - std::pow(config_.beta2, double(steps_));
    // PyTorch's form: lr * m_hat / (sqrt(v_hat) + eps).
    params.array() -= (learning_rate_ / c1) * m_.array() / ((v_.array() / c2).sqrt() + config_.eps);
  } else {
    v_ = config_.alpha * v_ + (1.0 - config_.alpha) * grad.cwiseAbs2();
    params.array() -= learning_rate_ * grad.array() / (v_.array().sqrt() + config_.eps);
  }
}

double clipGradNorm(Eigen::VectorXd& grad, double max_norm) {
  const double norm = grad.norm();
  if (max_norm > 0 && norm > max_norm) grad *= max_norm / (norm + 1e-6);
  return norm;
}

}  // namespace gail_vr
