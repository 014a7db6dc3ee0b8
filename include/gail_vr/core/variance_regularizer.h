#pragma once
// The GAIL-VR regularizer (docs/ARCHITECTURE.md §4.2): the discriminator minimizes BCE - lambda * term(f(w)),
// f the variance term of rollout.h, the critic held fixed. It owns lambda, gamma and the form,
// recomputes f and g_t from the current fake rewards once per discriminator epoch, and gives each
// minibatch column its weight in the unbiased minibatch estimate of the term's gradient.
#include <Eigen/Dense>
#include <string>

#include "gail_vr/core/rollout.h"

namespace gail_vr {

// How f enters the loss BCE - lambda * term(f):
//   paper:    term f, f in return units (the paper's loss; its lambda range 0.01 - 0.43 belongs
//             to this form).
//   per_step: term (1 - gamma)^2 f, f in per-step reward units, so that lambda means the same for
//             every horizon (at gamma 0.99 per_step's lambda is the paper's times 10^4).
//   log:      term log f. Both linear forms are unbounded below: the discriminator can raise f
//             without end by moving the fake rewards, and the runs do (docs/RESULTS.md, vr_probe).
//             Under the log the push, lambda * grad f / f, fades as f grows, so BCE's pull wins at a
//             finite f; no scale of f changes it, so lambda is the same for every horizon.
enum class VrScale { Paper, PerStep, Log };
VrScale parseVrScale(const std::string& name);  // paper | per_step | log
std::string vrScaleName(VrScale s);
double vrTerm(VrScale s, double gamma, double f);       // term(f)
double vrTermSlope(VrScale s, double gamma, double f);  // d term / d f

// GAIL-VR's term on an off-policy critic (dac; docs/OFF_POLICY_VR.md): f = (1 / 2B) sum_ij
// delta_ij^2 of the twin critics' TD errors delta (B x 2) on a replay batch, the critics held, in
// per-step reward units; the discriminator's loss less lambda * f has the reward gradient
// -sum_i weights_i grad r_w(s_i, a_i), weights_i = lambda g_i / B, g_i = sum_j delta_ij.
struct OffPolicyVrTerm {
  double f = 0;
  Eigen::VectorXd weights;  // MinibatchDiscriminator::step's vr_weights
};
OffPolicyVrTerm offPolicyVrTerm(const Eigen::MatrixXd& delta, double lambda);

class VarianceRegularizer {
public:
  // The regularizer of one rollout (its values, bootstrap values and episode ends; the critic is
  // held fixed), which must outlive it. centered: f is the variance of the deviations Rhat - V
  // rather than their mean square, so that the discriminator cannot grow f by moving every fake
  // reward up at once (rollout.h).
  VarianceRegularizer(const RolloutBuffer& rollout, double lambda, VrScale scale, double gamma, bool centered = false)
      : rollout_(rollout), lambda_(lambda), scale_(scale), gamma_(gamma), centered_(centered) {}

  // f and g_t of the rollout under these fake rewards (one per rollout column).
  void prepare(const Eigen::VectorXd& rewards) {
    term_ = varianceTerm(rollout_, rewards, gamma_, centered_);
    slope_ = vrTermSlope(scale_, gamma_, term_.f);
  }
  // The weight w_i of rollout column i in a minibatch of `minibatch` of the rollout's n columns:
  // the loss gains -sum_b w_b r_b, an unbiased estimate of -lambda * term(f)'s dependence on w.
  double weight(Eigen::Index i, Eigen::Index minibatch) const {
    return lambda_ * slope_ * double(term_.g.size()) / double(minibatch) * term_.g[i];
  }
  // term(f) of the rewards last prepared: what lambda multiplies in the loss.
  double scaledTerm() const { return vrTerm(scale_, gamma_, term_.f); }
  Eigen::Index size() const { return rollout_.size(); }  // the rollout's columns, the first of a discriminator's

private:
  const RolloutBuffer& rollout_;
  double lambda_;
  VrScale scale_;
  double gamma_;
  bool centered_;
  VarianceTerm term_;
  double slope_ = 0;
};

}  // namespace gail_vr
