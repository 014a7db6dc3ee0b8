#pragma once
// The off-policy actors' squashing to the env's bounds: env action = centre + half_range * s for
// s in [-1, 1] (s = tanh of a network output). SAC's and TD3's actors share it.
#include <Eigen/Dense>
#include <stdexcept>
#include <string>

namespace gail_vr {

template <typename Scalar>
class ActionScaleT {
public:
  using Matrix = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
  using Vector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;

  ActionScaleT() = default;
  // Throws std::invalid_argument ("<who> needs finite action bounds with low < high").
  ActionScaleT(const Eigen::VectorXd& low, const Eigen::VectorXd& high, const std::string& who) {
    if (low.size() != high.size() || low.size() == 0 || !low.allFinite() || !high.allFinite() ||
        !(low.array() < high.array()).all())
      throw std::invalid_argument(who + " needs finite action bounds with low < high");
    centre_ = ((low + high) / 2).cast<Scalar>();
    half_range_ = ((high - low) / 2).cast<Scalar>();
  }

  int dim() const { return int(centre_.size()); }
  const Vector& halfRange() const { return half_range_; }
  // Env actions of squashed values (dim x B).
  Matrix toEnv(const Matrix& squashed) const {
    return (squashed.array().colwise() * half_range_.array()).colwise() + centre_.array();
  }

private:
  Vector centre_, half_range_;
};

}  // namespace gail_vr
