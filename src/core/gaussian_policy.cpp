#include "gail_vr/core/gaussian_policy.h"

#include <cmath>
#include <stdexcept>

namespace gail_vr {

namespace {
const double kHalfLog2Pi = 0.5 * std::log(2.0 * M_PI);
}

GaussianPolicy::GaussianPolicy(int obs_dim, int act_dim, const std::vector<int>& hidden, Activation activation,
                               double init_log_std) {
  net_ = Mlp(layerSizes(obs_dim, hidden, act_dim), activation, act_dim);
  net_.extra().setConstant(init_log_std);
}

void GaussianPolicy::init(Rng& rng) { net_.initOrthogonal(rng, std::sqrt(2.0), 0.01); }

void GaussianPolicy::squashTo(const Eigen::VectorXd& low, const Eigen::VectorXd& high) {
  if (low.size() != actDim()) throw std::invalid_argument("a squashed policy needs one bound per action");
  squash_ = ActionScaleT<double>(low, high, "a squashed policy");
  squash_low_ = low;
  squash_high_ = high;
}

void GaussianPolicy::requireUnsquashed(const char* what) const {
  if (squashed()) throw std::logic_error(std::string("GaussianPolicy::") + what + " of a squashed (exported) policy");
}

const Eigen::MatrixXd& GaussianPolicy::mean(const Eigen::MatrixXd& obs) {
  const Eigen::MatrixXd& mu = net_.forward(obs);
  if (!squashed()) return mu;
  squashed_mean_ = squash_.toEnv(mu.array().tanh().matrix());
  return squashed_mean_;
}

void GaussianPolicy::sample(const Eigen::MatrixXd& obs, Rng& rng, Eigen::MatrixXd& actions,
                            Eigen::VectorXd& log_probs) {
  const Eigen::MatrixXd& mu = net_.forward(obs);
  const Eigen::VectorXd log_std = net_.extra();
  actions.resize(mu.rows(), mu.cols());
  log_probs.resize(mu.cols());
  const double log_norm = log_std.sum() + actDim() * kHalfLog2Pi;
  for (Eigen::Index j = 0; j < mu.cols(); ++j) {
    double sq = 0.0;
    for (Eigen::Index i = 0; i < mu.rows(); ++i) {
      const double z = rng.normal();
      actions(i, j) = mu(i, j) + std::exp(log_std(i)) * z;
      sq += z * z;
    }
    log_probs(j) = -0.5 * sq - log_norm;
  }
  if (!squashed()) return;
  // a = centre + h tanh(u): log pi(a) = log N(u) - sum_i log(h_i (1 - tanh(u_i)^2)), with
  // log(1 - tanh(u)^2) = 2 (log 2 - u - softplus(-2u)), exact where 1 - tanh^2 rounds to 0.
  const Eigen::ArrayXXd u = actions.array(), x = -2.0 * u;
  const Eigen::ArrayXXd softplus = x.max(0.0) + (-x.abs()).exp().log1p();
  log_probs -= (2.0 * (std::log(2.0) - u - softplus)).matrix().colwise().sum().transpose();
  log_probs.array() -= squash_.halfRange().array().log().sum();
  actions = squash_.toEnv(u.tanh().matrix());
}

void GaussianPolicy::logProb(const Eigen::MatrixXd& obs, const Eigen::MatrixXd& actions, Eigen::VectorXd& log_probs) {
  requireUnsquashed("logProb");
  const Eigen::MatrixXd& mu = net_.forward(obs);
  const Eigen::ArrayXd inv_std = (-net_.extra().array()).exp();
  const double log_norm = net_.extra().sum() + actDim() * kHalfLog2Pi;
  log_probs = -0.5 * ((actions - mu).array().colwise() * inv_std).square().colwise().sum().matrix().transpose();
  log_probs.array() -= log_norm;
}

double GaussianPolicy::entropy() const { return logStd().sum() + actDim() * (0.5 + kHalfLog2Pi); }

void GaussianPolicy::backward(const Eigen::MatrixXd& actions, const Eigen::VectorXd& dlogp, double dentropy) {
  requireUnsquashed("backward");
  const Eigen::ArrayXd inv_var = (-2.0 * net_.extra().array()).exp();
  // dlogp/dmu = (a - mu) / sigma^2; dlogp/dlog_sigma = (a - mu)^2 / sigma^2 - 1.
  const Eigen::ArrayXXd diff = (actions - net_.output()).array();
  const Eigen::ArrayXXd dmu = (diff.colwise() * inv_var).rowwise() * dlogp.transpose().array();
  net_.extraGrad() +=
      ((diff.square().colwise() * inv_var - 1.0).rowwise() * dlogp.transpose().array()).rowwise().sum().matrix();
  net_.extraGrad().array() += dentropy;
  net_.backward(dmu.matrix());
}

}  // namespace gail_vr
