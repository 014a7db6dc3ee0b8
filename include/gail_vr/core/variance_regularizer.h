#pragma once
// The GAIL-VR regularizer (DESIGN 4.2): the discriminator minimizes BCE - lambda * scale * f(w),
// f the variance term of rollout.h, the critic held fixed. It owns lambda, gamma and the scale,
// recomputes f and g_t from the current fake rewards once per discriminator epoch, and gives each
// minibatch column its weight in the unbiased minibatch estimate of the term's gradient.
#include <Eigen/Dense>
#include <string>

#include "gail_vr/core/rollout.h"

namespace gail_vr {

// paper: scale 1, f in return units (the paper's loss; its lambda range 0.01 - 0.43 belongs to
// this form). per_step: scale (1 - gamma)^2, f in per-step reward units, so that lambda means the
// same for every horizon (f grows with the squared effective horizon; at gamma 0.99 per_step's
// lambda is the paper's times 10^4).
enum class VrScale { Paper, PerStep };
VrScale parseVrScale(const std::string& name);  // paper | per_step
std::string vrScaleName(VrScale s);
double vrScale(VrScale s, double gamma);

class VarianceRegularizer {
public:
  // centered: f is the variance of the deviations Rhat - V rather than their mean square, so that
  // the discriminator cannot grow f by moving every fake reward up at once (rollout.h).
  VarianceRegularizer(double lambda, VrScale scale, double gamma, bool centered = false)
      : lambda_(lambda), scale_(vrScale(scale, gamma)), gamma_(gamma), centered_(centered) {}

  // f and g_t of the rollout under these fake rewards (one per rollout column).
  void prepare(const RolloutBuffer& rollout, const Eigen::VectorXd& rewards) {
    term_ = varianceTerm(rollout, rewards, gamma_, centered_);
  }
  // The weight w_i of rollout column i in a minibatch of `minibatch` of the rollout's n columns:
  // the loss gains -sum_b w_b r_b, an unbiased estimate of -lambda * scale * f's dependence on w.
  double weight(Eigen::Index i, Eigen::Index minibatch) const {
    return lambda_ * scale_ * double(term_.g.size()) / double(minibatch) * term_.g[i];
  }
  // scale * f of the rewards last prepared: f in the units the loss uses.
  double scaledTerm() const { return scale_ * term_.f; }

private:
  double lambda_, scale_, gamma_;
  bool centered_;
  VarianceTerm term_;
};

}  // namespace gail_vr
