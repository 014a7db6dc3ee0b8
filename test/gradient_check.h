#pragma once
// Central finite differences against an analytic gradient: relative error |a - n| / |a + n|.
#include <Eigen/Dense>
#include <functional>

#include "gail_vr/core/rng.h"

namespace gail_vr::testing {

// f(x) -> scalar. Perturbs every coordinate of x (restored afterwards) and returns the
// numerical gradient.
inline Eigen::VectorXd numericalGradient(Eigen::VectorXd& x, const std::function<double()>& f, double h = 1e-6) {
  Eigen::VectorXd g(x.size());
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    const double saved = x[i];
    x[i] = saved + h;
    const double fp = f();
    x[i] = saved - h;
    const double fm = f();
    x[i] = saved;
    g[i] = (fp - fm) / (2 * h);
  }
  return g;
}

inline double relativeError(const Eigen::VectorXd& analytic, const Eigen::VectorXd& numeric) {
  const double denom = (analytic + numeric).norm();
  return denom == 0 ? 0.0 : (analytic - numeric).norm() / denom;
}

inline Eigen::MatrixXd randomMatrix(Eigen::Index rows, Eigen::Index cols, Rng& rng, double scale = 1.0) {
  Eigen::MatrixXd m(rows, cols);
  for (Eigen::Index j = 0; j < cols; ++j)
    for (Eigen::Index i = 0; i < rows; ++i) m(i, j) = scale * rng.normal();
  return m;
}

}  // namespace gail_vr::testing
