#pragma once
// Multilayer perceptron over column batches (each column is one sample), with all parameters in
// one flat vector so that one optimizer, one gradient clip and one checkpoint entry cover it.
#include <Eigen/Dense>
#include <string>
#include <vector>

#include "gail_vr/core/rng.h"

namespace gail_vr {

enum class Activation { Tanh, Relu };
Activation parseActivation(const std::string& name);  // "tanh" | "relu", throws otherwise
std::string activationName(Activation a);

// The layer sizes {in, hidden..., out} of an MLP.
std::vector<int> layerSizes(int in, const std::vector<int>& hidden, int out);
// The network inputs [top; bottom] of two blocks with the same columns (obs and actions, say).
void stackRows(const Eigen::MatrixXd& top, const Eigen::MatrixXd& bottom, Eigen::MatrixXd& out);
// The columns cols[0 .. count) of src, in that order.
void gatherColumns(const Eigen::MatrixXd& src, const Eigen::Index* cols, size_t count, Eigen::MatrixXd& out);

// Scalar: double (the on-policy learners) or float (the off-policy learners, where an update's
// matrix products are the run's wall time). One code path for both: Mlp and MlpF below.
template <typename Scalar>
class MlpT {
public:
  using Matrix = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
  using Vector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;

  MlpT() = default;
  // sizes: {input, hidden..., output}. `extra` free parameters are appended after the layers
  // (a Gaussian policy keeps its state-independent log-std there).
  MlpT(std::vector<int> sizes, Activation activation, int extra = 0);

  // Orthogonal weights scaled by `hidden_gain` (hidden layers) and `output_gain` (last layer),
  // zero biases; the extra parameters are left as they are. Drawn and orthogonalized in double
  // whatever Scalar is, so that both draw the same numbers from rng.
  void initOrthogonal(Rng& rng, double hidden_gain, double output_gain);

  int inputDim() const { return sizes_.front(); }
  int outputDim() const { return sizes_.back(); }
  int numLayers() const { return static_cast<int>(sizes_.size()) - 1; }
  const std::vector<int>& sizes() const { return sizes_; }
  Activation activation() const { return activation_; }
  Eigen::Index numParams() const { return params_.size(); }

  Vector& params() { return params_; }
  const Vector& params() const { return params_; }
  Vector& grad() { return grad_; }
  const Vector& grad() const { return grad_; }
  void zeroGrad() { grad_.setZero(); }
  // Layer l's weights (out x in) and biases, views into params().
  Eigen::Map<const Matrix> weights(int l) const { return {params_.data() + w_offset_[l], sizes_[l + 1], sizes_[l]}; }
  Eigen::Map<const Vector> biases(int l) const { return {params_.data() + b_offset_[l], sizes_[l + 1]}; }
  Eigen::Map<Vector> extra() { return {params_.data() + extra_offset_, numParams() - extra_offset_}; }
  Eigen::Map<const Vector> extra() const { return {params_.data() + extra_offset_, numParams() - extra_offset_}; }
  Eigen::Map<Vector> extraGrad() { return {grad_.data() + extra_offset_, numParams() - extra_offset_}; }

  // X: (input x B) -> (output x B). Caches the activations for the backward passes below.
  const Matrix& forward(const Matrix& X);
  const Matrix& output() const { return h_.back(); }  // of the last forward

  // Given dL/dOut (output x B) of the last forward, adds dL/dparams to grad(). With dX, also
  // writes dL/dX (input x B); without param_grads only that (a critic's gradient for an actor).
  void backward(const Matrix& dOut, Matrix* dX = nullptr, bool param_grads = true);

  // Scalar-output nets only: the input gradient d out_b / d x_b of every sample of the last
  // forward, (input x B).
  const Matrix& inputGradient();

  // Double backpropagation: given dP/dG for a penalty P of the input gradient G returned by the
  // last inputGradient(), adds the exact dP/dparams to grad().
  void inputGradientBackward(const Matrix& dG);

private:
  using Array = Eigen::Array<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
  using MatMap = Eigen::Map<Matrix>;
  using VecMap = Eigen::Map<Vector>;
  MatMap W(Vector& v, int l) { return {v.data() + w_offset_[l], sizes_[l + 1], sizes_[l]}; }
  VecMap b(Vector& v, int l) { return {v.data() + b_offset_[l], sizes_[l + 1]}; }
  // Derivatives of the activation expressed through its output h.
  void activate(Matrix& z) const;
  Array slope(const Matrix& h) const;      // sigma'(z)
  Array curvature(const Matrix& h) const;  // sigma''(z)

  std::vector<int> sizes_;
  Activation activation_ = Activation::Tanh;
  std::vector<Eigen::Index> w_offset_, b_offset_;
  Eigen::Index extra_offset_ = 0;
  Vector params_, grad_;

  // Workspace of the last forward / input-gradient pass; resized only when the batch changes.
  std::vector<Matrix> h_;      // h_[0] = X, h_[l] = hidden output l, h_[L] = output
  std::vector<Matrix> delta_;  // delta_[l] = d out / d z_l (layer l = 1..L), index l-1
  std::vector<Matrix> a_;      // a_[l] = d out / d h_l, index l
  std::vector<Matrix> d_;      // backward deltas / adjoints of pre-activations
};

extern template class MlpT<double>;
extern template class MlpT<float>;
using Mlp = MlpT<double>;
using MlpF = MlpT<float>;

}  // namespace gail_vr
