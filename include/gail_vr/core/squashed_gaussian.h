#pragma once
// SAC's policy head: a tanh-squashed diagonal Gaussian over an MLP that outputs, per action
// dimension, a mean and a raw log-std (rows [0, A) and [A, 2A) of its output). With
//   log_std = min + (max - min) (tanh(raw) + 1) / 2     (smooth in raw, within [min, max])
//   u = mean + exp(log_std) eps,  eps ~ N(0, I)          (reparameterized)
//   a = tanh(u),  env action = centre + half_range * a
// the density of the env action is the Gaussian's of u divided by |d env action / d u|:
//   log pi = sum_i [ -eps_i^2 / 2 - log_std_i - log(2 pi) / 2 - log(1 - a_i^2) - log half_range_i ]
// with log(1 - tanh(u)^2) computed as 2 (log 2 - u - softplus(-2u)), exact where 1 - a^2 rounds
// to 0. backward() takes dL/d(env action) and dL/d(log pi) per sample (an actor loss
// alpha log pi - Q(s, a) gives both) and adds the exact gradient to the network's.
// Templated on the scalar as MlpT: float for training, double for the finite-difference tests.
#include <Eigen/Dense>

#include "gail_vr/core/action_scale.h"
#include "gail_vr/core/mlp.h"
#include "gail_vr/core/rng.h"

namespace gail_vr {

template <typename Scalar>
class SquashedGaussianT {
public:
  using Matrix = typename MlpT<Scalar>::Matrix;
  using Vector = typename MlpT<Scalar>::Vector;
  static constexpr double kMinLogStd = -5.0, kMaxLogStd = 2.0;

  SquashedGaussianT() = default;
  // low/high: the env's action bounds (finite).
  SquashedGaussianT(int obs_dim, const std::vector<int>& hidden, Activation activation, const Eigen::VectorXd& low,
                    const Eigen::VectorXd& high);

  MlpT<Scalar>& net() { return net_; }
  const MlpT<Scalar>& net() const { return net_; }
  int actDim() const { return scale_.dim(); }

  // Samples env actions (act x B) and their log-probabilities (B) at normalized observations;
  // keeps what backward() needs.
  void sample(const Matrix& obs, Rng& rng, Matrix& actions, Vector& log_probs);
  // The deterministic action centre + half_range tanh(mean), for evaluation.
  Matrix mean(const Matrix& obs);
  // Given dL/d(actions) (act x B) and dL/d(log_probs) (B) of the last sample(), adds dL/dparams
  // to net().grad().
  void backward(const Matrix& d_actions, const Vector& d_log_probs);

private:
  ActionScaleT<Scalar> scale_;  // first: it checks the bounds before the network is built
  MlpT<Scalar> net_;
  Scalar log_half_range_sum_ = 0;
  Matrix eps_, squashed_, log_std_, raw_tanh_;  // of the last sample
};

extern template class SquashedGaussianT<double>;
extern template class SquashedGaussianT<float>;
using SquashedGaussian = SquashedGaussianT<float>;

}  // namespace gail_vr
