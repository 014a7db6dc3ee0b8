#pragma once
// First-order optimizers over one flat parameter vector. Hyperparameters (OptimizerConfig) are
// kept apart from the per-run state (moments and the single step counter).
#include <Eigen/Dense>
#include <cstdint>
#include <string>

namespace gail_vr {

enum class OptimizerType { Adam, RmsProp };
OptimizerType parseOptimizerType(const std::string& name);  // "adam" | "rmsprop"

struct OptimizerConfig {
  OptimizerType type = OptimizerType::Adam;
  double learning_rate = 3e-4;
  double beta1 = 0.9;    // Adam
  double beta2 = 0.999;  // Adam
  double alpha = 0.99;   // RMSprop smoothing
  double eps = 1e-5;
};

// Scalar: the parameters' type (double, or float for MlpF); hyperparameters stay double.
template <typename Scalar>
class OptimizerT {
public:
  using Vector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;

  OptimizerT() = default;
  OptimizerT(const OptimizerConfig& config, Eigen::Index num_params);

  // One descent step: params -= update(grad). Advances the step counter once.
  void step(Vector& params, const Vector& grad);

  void setLearningRate(double lr) { learning_rate_ = lr; }
  double learningRate() const { return learning_rate_; }
  int64_t steps() const { return steps_; }
  const OptimizerConfig& config() const { return config_; }

  // Per-run state, for checkpoints: [m, v] and the step counter.
  Vector& firstMoment() { return m_; }
  Vector& secondMoment() { return v_; }
  const Vector& firstMoment() const { return m_; }
  const Vector& secondMoment() const { return v_; }
  void setSteps(int64_t steps) { steps_ = steps; }

private:
  OptimizerConfig config_;
  double learning_rate_ = 0.0;
  int64_t steps_ = 0;
  Vector m_, v_;
};

extern template class OptimizerT<double>;
extern template class OptimizerT<float>;
using Optimizer = OptimizerT<double>;
using OptimizerF = OptimizerT<float>;

// Scales grad so that its Euclidean norm is at most max_norm (no-op when max_norm <= 0).
// Returns the norm before clipping.
template <typename Vector>
double clipGradNorm(Vector& grad, double max_norm) {
  using Scalar = typename Vector::Scalar;
  const double norm = double(grad.norm());
  if (max_norm > 0 && norm > max_norm) grad *= Scalar(max_norm / (norm + 1e-6));
  return norm;
}

// Linear decay from lr0 at progress 0 to 0 at progress 1.
inline double linearDecay(double lr0, double progress) { return lr0 * std::max(0.0, 1.0 - progress); }

}  // namespace gail_vr
