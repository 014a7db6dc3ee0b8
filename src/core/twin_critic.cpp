#include "gail_vr/core/twin_critic.h"

namespace gail_vr {

template <typename Scalar>
TwinCriticT<Scalar>::TwinCriticT(int obs_dim, int act_dim, const std::vector<int>& hidden, Activation activation,
                                 const OptimizerConfig& optimizer, Rng& rng) {
  for (int j = 0; j < 2; ++j) {
    nets_.emplace_back(layerSizes(obs_dim + act_dim, hidden, 1), activation);
    nets_.back().initOrthogonal(rng, std::sqrt(2.0), 1.0);
    opts_.emplace_back(optimizer, nets_.back().numParams());
  }
  targets_ = nets_;
}

template <typename Scalar>
typename TwinCriticT<Scalar>::Vector TwinCriticT<Scalar>::forward(MlpT<Scalar>& net, const Matrix& obs,
                                                                  const Matrix& actions) {
  x_.resize(obs.rows() + actions.rows(), obs.cols());
  x_.topRows(obs.rows()) = obs;
  x_.bottomRows(actions.rows()) = actions;
  return net.forward(x_).row(0).transpose();
}

template <typename Scalar>
typename TwinCriticT<Scalar>::Vector TwinCriticT<Scalar>::targetMin(const Matrix& obs, const Matrix& actions) {
  const Vector q1 = forward(targets_[0], obs, actions);
  return q1.cwiseMin(forward(targets_[1], obs, actions));
}

template <typename Scalar>
double TwinCriticT<Scalar>::lossAndGrad(int j, const Matrix& obs, const Matrix& actions, const Vector& y,
                                        Vector* values) {
  MlpT<Scalar>& net = nets_[size_t(j)];
  const Vector q = forward(net, obs, actions);
  const Vector err = q - y;
  const Scalar B = Scalar(err.size());
  net.zeroGrad();
  net.backward((Scalar(2) / B * err).transpose());
  if (values) *values = q;
  return double(err.squaredNorm() / B);
}

template <typename Scalar>
double TwinCriticT<Scalar>::train(const Matrix& obs, const Matrix& actions, const Vector& y, double& q1_mean,
                                  double& q2_mean) {
  double loss = 0;
  for (int j = 0; j < 2; ++j) {
    Vector q;
    loss += lossAndGrad(j, obs, actions, y, &q);
    (j == 0 ? q1_mean : q2_mean) = double(q.mean());
    step(j);
  }
  return loss;
}

template <typename Scalar>
typename TwinCriticT<Scalar>::Matrix TwinCriticT<Scalar>::actionGradient(const Matrix& obs, const Matrix& actions,
                                                                         const Matrix& weights) {
  Matrix total = Matrix::Zero(actions.rows(), actions.cols()), d_x;
  for (int j = 0; j < 2; ++j) {
    if (weights.row(j).isZero()) continue;
    forward(nets_[size_t(j)], obs, actions);
    nets_[size_t(j)].backward(weights.row(j), &d_x, false);  // the action's gradient alone
    total += d_x.bottomRows(actions.rows());
  }
  return total;
}

template <typename Scalar>
void TwinCriticT<Scalar>::polyak(double tau) {
  const Scalar t = Scalar(tau);
  for (int j = 0; j < 2; ++j)
    targets_[size_t(j)].params() = (Scalar(1) - t) * targets_[size_t(j)].params() + t * nets_[size_t(j)].params();
}

template <typename Scalar>
void TwinCriticT<Scalar>::save(Checkpoint& ck, const std::string& prefix) const {
  for (int j = 0; j < 2; ++j) {
    const std::string k = std::to_string(j + 1);
    putScalars(ck, prefix + ".critic" + k, nets_[size_t(j)].params());
    putScalars(ck, prefix + ".target" + k, targets_[size_t(j)].params());
    putOptimizerT(ck, prefix + ".critic" + k + "_opt", opts_[size_t(j)]);
  }
}

template <typename Scalar>
void TwinCriticT<Scalar>::load(const Checkpoint& ck, const std::string& prefix) {
  for (int j = 0; j < 2; ++j) {
    const std::string k = std::to_string(j + 1);
    getScalars(ck, prefix + ".critic" + k, nets_[size_t(j)].params());
    getScalars(ck, prefix + ".target" + k, targets_[size_t(j)].params());
    getOptimizerT(ck, prefix + ".critic" + k + "_opt", opts_[size_t(j)]);
  }
}

template class TwinCriticT<double>;
template class TwinCriticT<float>;

}  // namespace gail_vr
