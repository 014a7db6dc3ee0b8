#include "gail_vr/core/optimizer.h"

#include <cmath>
#include <stdexcept>

namespace gail_vr {

OptimizerType parseOptimizerType(const std::string& name) {
  if (name == "adam") return OptimizerType::Adam;
  if (name == "rmsprop") return OptimizerType::RmsProp;
  throw std::invalid_argument("unknown optimizer '" + name + "' (expected adam or rmsprop)");
}

template <typename Scalar>
OptimizerT<Scalar>::OptimizerT(const OptimizerConfig& config, Eigen::Index num_params)
    : config_(config),
      learning_rate_(config.learning_rate),
      m_(Vector::Zero(num_params)),
      v_(Vector::Zero(num_params)) {
  if (!(config.learning_rate > 0)) throw std::invalid_argument("optimizer learning_rate must be > 0");
  if (!(config.eps > 0)) throw std::invalid_argument("optimizer eps must be > 0");
}

template <typename Scalar>
void OptimizerT<Scalar>::step(Vector& params, const Vector& grad) {
  if (params.size() != m_.size() || grad.size() != m_.size())
    throw std::invalid_argument("Optimizer::step: parameter count differs from the optimizer's");
  ++steps_;
  const Scalar eps = Scalar(config_.eps);
  if (config_.type == OptimizerType::Adam) {
    m_ = Scalar(config_.beta1) * m_ + Scalar(1.0 - config_.beta1) * grad;
    v_ = Scalar(config_.beta2) * v_ + Scalar(1.0 - config_.beta2) * grad.cwiseAbs2();
    const double c1 = 1.0 - std::pow(config_.beta1, double(steps_));
    const double c2 = 1.0 - std::pow(config_.beta2, double(steps_));
    // PyTorch's form: lr * m_hat / (sqrt(v_hat) + eps).
    params.array() -= Scalar(learning_rate_ / c1) * m_.array() / ((v_.array() / Scalar(c2)).sqrt() + eps);
  } else {
    v_ = Scalar(config_.alpha) * v_ + Scalar(1.0 - config_.alpha) * grad.cwiseAbs2();
    params.array() -= Scalar(learning_rate_) * grad.array() / (v_.array().sqrt() + eps);
  }
}

template class OptimizerT<double>;
template class OptimizerT<float>;

}  // namespace gail_vr
