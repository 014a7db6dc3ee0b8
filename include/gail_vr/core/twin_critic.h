#pragma once
// The off-policy learners' twin Q critics (Fujimoto et al. 2018) with Polyak-averaged targets:
// Q_j(s, a) = MLP_j([s; a]), each trained on mean (Q_j - y)^2 against one TD target y, the target
// taking the smaller of the twin targets. SAC and TD3 share it. Templated on the scalar as MlpT.
#include <Eigen/Dense>
#include <string>
#include <vector>

#include "gail_vr/core/checkpoint.h"
#include "gail_vr/core/mlp.h"
#include "gail_vr/core/optimizer.h"
#include "gail_vr/core/rng.h"

namespace gail_vr {

template <typename Scalar>
class TwinCriticT {
public:
  using Matrix = typename MlpT<Scalar>::Matrix;
  using Vector = typename MlpT<Scalar>::Vector;

  TwinCriticT() = default;
  // Draws critic 1's weights, then critic 2's; the targets start as copies.
  TwinCriticT(int obs_dim, int act_dim, const std::vector<int>& hidden, Activation activation,
              const OptimizerConfig& optimizer, Rng& rng);

  // Q_j (j = 0, 1) or its target at (obs, actions), one value per column.
  Vector q(int j, const Matrix& obs, const Matrix& actions) { return forward(nets_[size_t(j)], obs, actions); }
  Vector targetMin(const Matrix& obs, const Matrix& actions);
  // Mean squared error of Q_j against y; leaves its gradient in net(j).grad() and Q_j in `values`.
  double lossAndGrad(int j, const Matrix& obs, const Matrix& actions, const Vector& y, Vector* values = nullptr);
  void step(int j) { opts_[size_t(j)].step(nets_[size_t(j)].params(), nets_[size_t(j)].grad()); }
  // One optimizer step of both twins against y; returns the sum of their losses and their mean Q.
  double train(const Matrix& obs, const Matrix& actions, const Vector& y, double& q1_mean, double& q2_mean);
  // d/d actions of sum_b w_j,b Q_j(s_b, a_b) over both twins (weights (2 x B)); adds nothing to
  // the critics' own parameter gradients that a later lossAndGrad would keep.
  Matrix actionGradient(const Matrix& obs, const Matrix& actions, const Matrix& weights);
  void polyak(double tau);  // targets <- (1 - tau) targets + tau critics

  MlpT<Scalar>& net(int j) { return nets_[size_t(j)]; }
  const MlpT<Scalar>& net(int j) const { return nets_[size_t(j)]; }
  MlpT<Scalar>& target(int j) { return targets_[size_t(j)]; }

  void save(Checkpoint& ck, const std::string& prefix) const;
  void load(const Checkpoint& ck, const std::string& prefix);  // throws CheckpointError

private:
  Vector forward(MlpT<Scalar>& net, const Matrix& obs, const Matrix& actions);
  std::vector<MlpT<Scalar>> nets_, targets_;
  std::vector<OptimizerT<Scalar>> opts_;
  Matrix x_;
};

extern template class TwinCriticT<double>;
extern template class TwinCriticT<float>;

// A vector or an optimizer's state in a checkpoint, widened to double (exact).
template <typename V>
void putScalars(Checkpoint& ck, const std::string& name, const V& v) {
  ck.put(name, v.template cast<double>());
}
template <typename V>
void getScalars(const Checkpoint& ck, const std::string& name, V& v) {
  v = ck.get(name, v.size()).template cast<typename V::Scalar>();
}
template <typename Scalar>
void putOptimizerT(Checkpoint& ck, const std::string& name, const OptimizerT<Scalar>& opt) {
  putScalars(ck, name + ".m", opt.firstMoment());
  putScalars(ck, name + ".v", opt.secondMoment());
  ck.putInt(name + ".steps", opt.steps());
  ck.putDouble(name + ".lr", opt.learningRate());
}
template <typename Scalar>
void getOptimizerT(const Checkpoint& ck, const std::string& name, OptimizerT<Scalar>& opt) {
  getScalars(ck, name + ".m", opt.firstMoment());
  getScalars(ck, name + ".v", opt.secondMoment());
  opt.setSteps(ck.getCount(name + ".steps"));
  opt.setLearningRate(ck.getDouble(name + ".lr"));
}

}  // namespace gail_vr
