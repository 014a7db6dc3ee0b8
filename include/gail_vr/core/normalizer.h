#pragma once
// Running mean and variance of vectors (Chan et al.'s parallel form of Welford's update), used
// to normalize observations (shared by policy, critic and discriminator) and reward scales.
#include <Eigen/Dense>

namespace gail_vr {

class RunningNormalizer {
public:
  RunningNormalizer() = default;
  explicit RunningNormalizer(int dim, double clip = 10.0, double eps = 1e-8);

  // Adds the columns of X (dim x B) to the statistics; ignored while frozen.
  void update(const Eigen::MatrixXd& X);
  // Combines the statistics of another normalizer of the same dimension.
  void merge(const RunningNormalizer& other);

  // out = clip((X - mean) / sqrt(var + eps), -clip, clip), column by column.
  void normalize(const Eigen::MatrixXd& X, Eigen::MatrixXd& out) const;
  Eigen::MatrixXd normalize(const Eigen::MatrixXd& X) const {
    Eigen::MatrixXd out;
    normalize(X, out);
    return out;
  }

  void setFrozen(bool frozen) { frozen_ = frozen; }
  bool frozen() const { return frozen_; }
  int dim() const { return static_cast<int>(mean_.size()); }
  double count() const { return count_; }
  const Eigen::VectorXd& mean() const { return mean_; }
  // Population variance; 1 before any data, so normalize() starts as the identity.
  Eigen::VectorXd variance() const;
  // 1 / sqrt(var + eps): what normalize() multiplies by.
  Eigen::VectorXd invStd() const { return (variance().array() + eps_).rsqrt(); }
  double clip() const { return clip_; }

  // Raw state for checkpoints.
  void setState(double count, const Eigen::VectorXd& mean, const Eigen::VectorXd& m2);
  const Eigen::VectorXd& m2() const { return m2_; }

private:
  double count_ = 0.0;
  Eigen::VectorXd mean_, m2_;  // m2_: sum of squared deviations from the mean
  double clip_ = 10.0, eps_ = 1e-8;
  bool frozen_ = false;
};

}  // namespace gail_vr
