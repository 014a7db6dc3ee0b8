#include "gail_vr/core/vec_env.h"

#include <stdexcept>

namespace gail_vr {

void checkEnvRange(int first, int count, int num_envs) {
  if (first < 0 || count < 1 || first > num_envs - count)
    throw std::invalid_argument("envs [" + std::to_string(first) + ", " + std::to_string(first + count) +
                                ") are not a non-empty range of the " + std::to_string(num_envs) + " envs");
}

void VecEnv::step(const Eigen::MatrixXd& actions, StepResult& out) {
  if (actions.cols() != numEnvs())
    throw std::invalid_argument(
        "step: actions are " + std::to_string(actions.rows()) + " x " + std::to_string(actions.cols()) +
        ", expected act_dim x num_envs = " + std::to_string(actDim()) + " x " + std::to_string(numEnvs()));
  stepRange(0, actions, out);
}

void VecEnv::startStep(int first, const Eigen::MatrixXd& actions) {
  Started* slot = nullptr;
  for (Started& s : started_) {
    if (s.busy && s.first == first)
      throw std::logic_error("startStep: envs from " + std::to_string(first) + " are already started");
    if (!s.busy) slot = &s;
  }
  if (!slot) slot = &started_.emplace_back();
  stepRange(first, actions, slot->result);  // throws before the slot is taken
  slot->first = first;
  slot->busy = true;
}

void VecEnv::finishStep(int first, StepResult& out) {
  for (Started& s : started_)
    if (s.busy && s.first == first) {
      std::swap(out, s.result);  // the slot keeps out's old buffers for the next start: no allocation
      s.busy = false;
      return;
    }
  throw std::logic_error("finishStep: no step of envs from " + std::to_string(first) + " was started");
}

}  // namespace gail_vr
