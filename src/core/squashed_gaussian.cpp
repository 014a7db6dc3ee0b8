#include "gail_vr/core/squashed_gaussian.h"

#include <cmath>
#include <stdexcept>

namespace gail_vr {

namespace {
template <typename A>
auto softplus(const A& x) {  // log(1 + e^x) without overflow
  return x.cwiseMax(0) + (-x.abs()).exp().log1p();
}
}  // namespace

template <typename Scalar>
SquashedGaussianT<Scalar>::SquashedGaussianT(int obs_dim, const std::vector<int>& hidden, Activation activation,
                                             const Eigen::VectorXd& low, const Eigen::VectorXd& high)
    : scale_(low, high, "SquashedGaussian"), net_(layerSizes(obs_dim, hidden, 2 * int(low.size())), activation) {
  log_half_range_sum_ = Scalar(((high - low) / 2).array().log().sum());
}

template <typename Scalar>
void SquashedGaussianT<Scalar>::sample(const Matrix& obs, Rng& rng, Matrix& actions, Vector& log_probs) {
  const int A = actDim();
  const Matrix& out = net_.forward(obs);
  const Eigen::Index B = out.cols();
  raw_tanh_ = out.bottomRows(A).array().tanh().matrix();
  log_std_ = (Scalar(kMinLogStd) + Scalar((kMaxLogStd - kMinLogStd) / 2) * (raw_tanh_.array() + Scalar(1))).matrix();
  eps_.resize(A, B);
  for (Eigen::Index j = 0; j < B; ++j)
    for (int i = 0; i < A; ++i) eps_(i, j) = Scalar(rng.normal());
  const auto u = (out.topRows(A).array() + log_std_.array().exp() * eps_.array()).eval();
  squashed_ = u.tanh().matrix();
  actions = scale_.toEnv(squashed_);
  // log(1 - tanh(u)^2) = 2 (log 2 - u - softplus(-2u))
  const auto log_jacobian = (Scalar(2) * (Scalar(std::log(2.0)) - u - softplus((Scalar(-2) * u).eval()))).eval();
  log_probs = (Scalar(-0.5) * eps_.array().square() - log_std_.array() - log_jacobian).colwise().sum().transpose();
  log_probs.array() -= Scalar(A * 0.5 * std::log(2 * M_PI)) + log_half_range_sum_;
}

template <typename Scalar>
typename SquashedGaussianT<Scalar>::Matrix SquashedGaussianT<Scalar>::mean(const Matrix& obs) {
  return scale_.toEnv(net_.forward(obs).topRows(actDim()).array().tanh().matrix());
}

template <typename Scalar>
void SquashedGaussianT<Scalar>::backward(const Matrix& d_actions, const Vector& d_log_probs) {
  const int A = actDim();
  const Eigen::Index B = squashed_.cols();
  if (d_actions.rows() != A || d_actions.cols() != B || d_log_probs.size() != B)
    throw std::invalid_argument("SquashedGaussian::backward: gradients of another batch than the last sample's");
  const auto a = squashed_.array();
  const auto dlp = d_log_probs.transpose().array().replicate(A, 1);
  // dL/du through the action (a = tanh u, scaled) and through -log(1 - a^2) in log pi (d/du = 2a).
  const auto du =
      ((d_actions.array().colwise() * scale_.halfRange().array()) * (Scalar(1) - a.square()) + dlp * Scalar(2) * a)
          .eval();
  // u = mean + exp(log_std) eps; log pi also holds -log_std.
  const auto dlog_std = (du * log_std_.array().exp() * eps_.array() - dlp).eval();
  Matrix d_out(2 * A, B);
  d_out.topRows(A) = du.matrix();
  d_out.bottomRows(A) =
      (dlog_std * Scalar((kMaxLogStd - kMinLogStd) / 2) * (Scalar(1) - raw_tanh_.array().square())).matrix();
  net_.backward(d_out);
}

template class SquashedGaussianT<double>;
template class SquashedGaussianT<float>;

}  // namespace gail_vr
