#include "gail_vr/core/variance_regularizer.h"

#include <cmath>
#include <stdexcept>

namespace gail_vr {

VrScale parseVrScale(const std::string& name) {
  if (name == "paper") return VrScale::Paper;
  if (name == "per_step") return VrScale::PerStep;
  if (name == "log") return VrScale::Log;
  throw std::invalid_argument("unknown vr_scale '" + name + "' (expected paper, per_step or log)");
}

std::string vrScaleName(VrScale s) {
  switch (s) {
    case VrScale::Paper:
      return "paper";
    case VrScale::PerStep:
      return "per_step";
    case VrScale::Log:
      return "log";
  }
  return "?";
}

// f is a mean square, > 0 unless every deviation is exactly 0; the floor keeps log f finite then.
constexpr double kLogFloor = 1e-12;

double vrTerm(VrScale s, double gamma, double f) {
  if (s == VrScale::Log) return std::log(f + kLogFloor);
  return vrTermSlope(s, gamma, f) * f;
}

double vrTermSlope(VrScale s, double gamma, double f) {
  switch (s) {
    case VrScale::Paper:
      return 1.0;
    case VrScale::PerStep:
      return (1.0 - gamma) * (1.0 - gamma);
    case VrScale::Log:
      return 1.0 / (f + kLogFloor);
  }
  return 0.0;
}

OffPolicyVrTerm offPolicyVrTerm(const Eigen::MatrixXd& delta, double lambda) {
  const double B = double(delta.rows());
  return {delta.squaredNorm() / (2.0 * B), lambda / B * delta.rowwise().sum()};
}

}  // namespace gail_vr
