#pragma once
// A linear-quadratic regulator about a task's rest state (qpos0, zero velocity, zero action), for
// the balancing tasks, whose rest state is an unstable equilibrium: the inverted_double_pendulum
// expert (docs/EXPERTS.md), where no PPO policy we trained balanced every start.
#include <mujoco/mujoco.h>

#include <Eigen/Dense>

#include "gail_vr/core/policy_io.h"
#include "gail_vr/sim/task.h"

namespace gail_vr {

// One env step s' = A s + B a about rest, s = [qpos - qpos0; qvel], by central differences of the
// task's own step (frameSkip() physics steps, the action held).
struct Linearization {
  Eigen::MatrixXd A, B;  // (2 nv x 2 nv), (2 nv x nu)
  Eigen::MatrixXd C;     // d obs / d s at rest (obs x 2 nv)
  Eigen::VectorXd obs_at_rest;
};
Linearization linearizeAtRest(const mjModel* m, const Task& task);

// The regulator's feedback a = -K s with K from the discrete Riccati equation of the cost
// sum_t s_t' s_t + action_cost a_t' a_t, written on the observation: a = gain obs + offset with
// gain = -K C^+ and offset = -gain obs_at_rest. Throws std::runtime_error if the model has
// nq != nv, the Riccati iteration does not converge, the closed loop is not stable, or the
// observation does not determine the state to first order (gain C != -K).
struct ObservationFeedback {
  Eigen::MatrixXd gain;        // (nu x obs)
  Eigen::VectorXd offset;      // (nu)
  double spectral_radius = 0;  // of A - B K, < 1
};
ObservationFeedback lqrFeedback(const mjModel* m, const Task& task, double action_cost = 1.0);

// The feedback as a policy checkpoint's content (lqr_expert): a Gaussian policy without hidden
// layers, mean = gain obs + offset, and an observation normalizer without statistics (unit
// variance, so the policy sees the raw observation, scaled by (1 + 1e-8)^-1/2).
PolicySnapshot feedbackPolicy(const ObservationFeedback& fb, double log_std);

}  // namespace gail_vr
