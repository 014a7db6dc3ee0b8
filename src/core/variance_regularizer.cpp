#include "gail_vr/core/variance_regularizer.h"

#include <stdexcept>

namespace gail_vr {

VrScale parseVrScale(const std::string& name) {
  if (name == "paper") return VrScale::Paper;
  if (name == "per_step") return VrScale::PerStep;
  throw std::invalid_argument("unknown vr_scale '" + name + "' (expected paper or per_step)");
}

std::string vrScaleName(VrScale s) { return s == VrScale::Paper ? "paper" : "per_step"; }

double vrScale(VrScale s, double gamma) { return s == VrScale::Paper ? 1.0 : (1.0 - gamma) * (1.0 - gamma); }

}  // namespace gail_vr
