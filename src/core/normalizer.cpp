#include "gail_vr/core/normalizer.h"

#include <stdexcept>
#include <string>

namespace gail_vr {

RunningNormalizer::RunningNormalizer(int dim, double clip, double eps)
    : mean_(Eigen::VectorXd::Zero(dim)), m2_(Eigen::VectorXd::Zero(dim)), clip_(clip), eps_(eps) {}

void RunningNormalizer::update(const Eigen::MatrixXd& X) {
  if (frozen_ || X.cols() == 0) return;
  if (X.rows() != dim())
    throw std::invalid_argument("RunningNormalizer::update: " + std::to_string(X.rows()) + " rows, expected " +
                                std::to_string(dim()));
  RunningNormalizer batch(dim(), clip_, eps_);
  batch.count_ = double(X.cols());
  batch.mean_ = X.rowwise().mean();
  batch.m2_ = (X.colwise() - batch.mean_).rowwise().squaredNorm();
  merge(batch);
}

void RunningNormalizer::merge(const RunningNormalizer& other) {
  if (other.dim() != dim()) throw std::invalid_argument("RunningNormalizer::merge: dimensions differ");
  if (other.count_ == 0) return;
  const double n = count_ + other.count_;
  const Eigen::VectorXd delta = other.mean_ - mean_;
  mean_ += delta * (other.count_ / n);
  m2_ += other.m2_ + delta.cwiseAbs2() * (count_ * other.count_ / n);
  count_ = n;
}

Eigen::VectorXd RunningNormalizer::variance() const {
  if (count_ == 0) return Eigen::VectorXd::Ones(dim());
  return m2_ / count_;
}

void RunningNormalizer::normalize(const Eigen::MatrixXd& X, Eigen::MatrixXd& out) const {
  if (X.rows() != dim())
    throw std::invalid_argument("RunningNormalizer::normalize: " + std::to_string(X.rows()) + " rows, expected " +
                                std::to_string(dim()));
  const Eigen::ArrayXd inv_std = invStd();
  out = ((X.colwise() - mean_).array().colwise() * inv_std).cwiseMax(-clip_).cwiseMin(clip_).matrix();
}

void RunningNormalizer::setState(double count, const Eigen::VectorXd& mean, const Eigen::VectorXd& m2) {
  if (mean.size() != dim() || m2.size() != dim())
    throw std::invalid_argument("RunningNormalizer::setState: dimensions differ");
  count_ = count;
  mean_ = mean;
  m2_ = m2;
}

}  // namespace gail_vr
