#pragma once
// What the replay loop refuses a config with, for the off-policy algorithms' bad-settings tests.
#include <stdexcept>
#include <string>

#include "gail_vr/core/off_policy_trainer.h"
#include "point_mass_env.h"

namespace gail_vr::testing {

// The message of the std::invalid_argument OffPolicyTrainer's constructor throws on one point
// mass, or "no error".
inline std::string offPolicyRefusal(const TrainerConfig& c, const Demonstrations* demos) {
  PointMassEnv env(1, 1);
  try {
    OffPolicyTrainer t(c, env, demos, 1);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace gail_vr::testing
