#include "gail_vr/core/mlp.h"

#include <stdexcept>

#include "gail_vr/core/fast_tanh.h"

namespace gail_vr {

Activation parseActivation(const std::string& name) {
  if (name == "tanh") return Activation::Tanh;
  if (name == "relu") return Activation::Relu;
  throw std::invalid_argument("unknown activation '" + name + "' (expected tanh or relu)");
}

std::string activationName(Activation a) { return a == Activation::Tanh ? "tanh" : "relu"; }

std::vector<int> layerSizes(int in, const std::vector<int>& hidden, int out) {
  std::vector<int> sizes{in};
  sizes.insert(sizes.end(), hidden.begin(), hidden.end());
  sizes.push_back(out);
  return sizes;
}

void stackRows(const Eigen::MatrixXd& top, const Eigen::MatrixXd& bottom, Eigen::MatrixXd& out) {
  out.resize(top.rows() + bottom.rows(), top.cols());
  out.topRows(top.rows()) = top;
  out.bottomRows(bottom.rows()) = bottom;
}

void gatherColumns(const Eigen::MatrixXd& src, const Eigen::Index* cols, size_t count, Eigen::MatrixXd& out) {
  out.resize(src.rows(), Eigen::Index(count));
  for (size_t k = 0; k < count; ++k) out.col(Eigen::Index(k)) = src.col(cols[k]);
}

template <typename Scalar>
MlpT<Scalar>::MlpT(std::vector<int> sizes, Activation activation, int extra)
    : sizes_(std::move(sizes)), activation_(activation) {
  if (sizes_.size() < 2) throw std::invalid_argument("Mlp needs at least an input and an output size");
  for (int s : sizes_)
    if (s <= 0) throw std::invalid_argument("Mlp layer sizes must be positive");
  if (extra < 0) throw std::invalid_argument("Mlp extra parameter count must be >= 0");
  Eigen::Index offset = 0;
  for (int l = 0; l < numLayers(); ++l) {
    w_offset_.push_back(offset);
    offset += Eigen::Index(sizes_[l + 1]) * sizes_[l];
    b_offset_.push_back(offset);
    offset += sizes_[l + 1];
  }
  extra_offset_ = offset;
  params_ = Vector::Zero(offset + extra);
  grad_ = Vector::Zero(offset + extra);
  const int L = numLayers();
  h_.resize(L + 1);
  delta_.resize(L);
  a_.resize(L);
  d_.resize(L);
}

template <typename Scalar>
void MlpT<Scalar>::initOrthogonal(Rng& rng, double hidden_gain, double output_gain) {
  for (int l = 0; l < numLayers(); ++l) {
    const int rows = sizes_[l + 1], cols = sizes_[l];
    const int tall = std::max(rows, cols), wide = std::min(rows, cols);
    Eigen::MatrixXd A(tall, wide);
    for (Eigen::Index j = 0; j < A.cols(); ++j)
      for (Eigen::Index i = 0; i < A.rows(); ++i) A(i, j) = rng.normal();
    Eigen::HouseholderQR<Eigen::MatrixXd> qr(A);
    Eigen::MatrixXd Q = qr.householderQ() * Eigen::MatrixXd::Identity(tall, wide);
    // Fix the signs so that Q is uniformly distributed over orthogonal matrices.
    const Eigen::MatrixXd R = qr.matrixQR().topRows(wide).triangularView<Eigen::Upper>();
    for (int j = 0; j < wide; ++j)
      if (R(j, j) < 0) Q.col(j) *= -1.0;
    const double gain = (l + 1 == numLayers()) ? output_gain : hidden_gain;
    if (rows >= cols)
      W(params_, l) = (gain * Q).template cast<Scalar>();
    else
      W(params_, l) = (gain * Q.transpose()).template cast<Scalar>();
    b(params_, l).setZero();
  }
}

namespace {
// Eigen has a vectorized tanh for float but none for double (fast_tanh.h).
inline void tanhInPlace(double* x, Eigen::Index n) { fastTanhInPlace(x, n); }
inline void tanhInPlace(float* x, Eigen::Index n) {
  Eigen::Map<Eigen::ArrayXf> a(x, n);
  a = a.tanh();
}
}  // namespace

template <typename Scalar>
void MlpT<Scalar>::activate(Matrix& z) const {
  if (activation_ == Activation::Tanh)
    tanhInPlace(z.data(), z.size());
  else
    z = z.cwiseMax(Scalar(0));
}

template <typename Scalar>
typename MlpT<Scalar>::Array MlpT<Scalar>::slope(const Matrix& h) const {
  if (activation_ == Activation::Tanh) return Scalar(1) - h.array().square();
  return (h.array() > Scalar(0)).template cast<Scalar>();
}

template <typename Scalar>
typename MlpT<Scalar>::Array MlpT<Scalar>::curvature(const Matrix& h) const {
  if (activation_ == Activation::Tanh) return Scalar(-2) * h.array() * (Scalar(1) - h.array().square());
  return Array::Zero(h.rows(), h.cols());
}

template <typename Scalar>
const typename MlpT<Scalar>::Matrix& MlpT<Scalar>::forward(const Matrix& X) {
  if (X.rows() != inputDim())
    throw std::invalid_argument("Mlp::forward: input has " + std::to_string(X.rows()) + " rows, expected " +
                                std::to_string(inputDim()));
  h_[0] = X;
  const int L = numLayers();
  for (int l = 0; l < L; ++l) {
    h_[l + 1].noalias() = W(params_, l) * h_[l];
    h_[l + 1].colwise() += b(params_, l);
    if (l + 1 < L) activate(h_[l + 1]);
  }
  return h_[L];
}

template <typename Scalar>
void MlpT<Scalar>::backward(const Matrix& dOut, Matrix* dX, bool param_grads) {
  const int L = numLayers();
  Matrix* d = &d_[L - 1];
  *d = dOut;
  for (int l = L - 1; l >= 0; --l) {
    if (param_grads) {
      W(grad_, l).noalias() += *d * h_[l].transpose();
      b(grad_, l) += d->rowwise().sum();
    }
    if (l > 0) {
      d_[l - 1].noalias() = W(params_, l).transpose() * *d;
      d_[l - 1].array() *= slope(h_[l]);
      d = &d_[l - 1];
    } else if (dX) {
      dX->noalias() = W(params_, 0).transpose() * *d;
    }
  }
}

template <typename Scalar>
const typename MlpT<Scalar>::Matrix& MlpT<Scalar>::inputGradient() {
  if (outputDim() != 1) throw std::logic_error("Mlp::inputGradient needs a scalar output");
  const int L = numLayers();
  const Eigen::Index B = h_[0].cols();
  delta_[L - 1].setOnes(1, B);
  for (int l = L - 1; l >= 0; --l) {
    a_[l].noalias() = W(params_, l).transpose() * delta_[l];
    if (l > 0) delta_[l - 1] = (a_[l].array() * slope(h_[l])).matrix();
  }
  return a_[0];
}

template <typename Scalar>
void MlpT<Scalar>::inputGradientBackward(const Matrix& dG) {
  const int L = numLayers();
  // Adjoint of the input-gradient pass, from the input side up. d_[l] holds the adjoint of the
  // pre-activation of layer l through sigma'(z_l); abar is the running adjoint of a_l.
  Matrix abar = dG;
  for (int l = 0; l < L; ++l) {
    W(grad_, l).noalias() += delta_[l] * abar.transpose();
    Matrix dbar = W(params_, l) * abar;  // adjoint of delta_l
    if (l + 1 < L) {
      d_[l] = (dbar.array() * a_[l + 1].array() * curvature(h_[l + 1])).matrix();  // zbar_l
      abar = (dbar.array() * slope(h_[l + 1])).matrix();
    }
  }
  // The pre-activations also feed the forward pass: propagate their adjoints down through it.
  if (L < 2) return;
  Matrix dz = d_[L - 2];
  for (int l = L - 2; l >= 0; --l) {
    W(grad_, l).noalias() += dz * h_[l].transpose();
    b(grad_, l) += dz.rowwise().sum();
    if (l > 0) {
      Matrix up = W(params_, l).transpose() * dz;
      dz = d_[l - 1] + (up.array() * slope(h_[l])).matrix();
    }
  }
}

template class MlpT<double>;
template class MlpT<float>;

}  // namespace gail_vr
