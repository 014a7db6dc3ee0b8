// The regulator of sim/lqr.h on real MuJoCo physics: its linearization agrees with a stepped
// state to second order, its policy balances inverted_double_pendulum from every start tried and
// survives a checkpoint, and a task it cannot hold is refused by name.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "gail_vr/sim/lqr.h"
#include "gail_vr/sim/mujoco_vec_env.h"

using namespace gail_vr;

namespace {

MujocoVecEnv makeEnv(const std::string& task, int num_envs = 1, uint64_t seed = 0) {
  SimConfig sim;
  sim.task = task;
  sim.model_dir = GAIL_VR_MODEL_DIR;
  sim.num_envs = num_envs;
  sim.seed = seed;
  return MujocoVecEnv(sim);
}

// The state [qpos - qpos0; qvel] one env step after starting at rest + ds with action a.
Eigen::VectorXd stepFromRest(MujocoEnv& env, const Eigen::VectorXd& ds, const Eigen::VectorXd& a) {
  const mjModel* m = env.model();
  mjData* d = env.data();
  mj_resetData(m, d);
  for (int i = 0; i < m->nq; ++i) d->qpos[i] = m->qpos0[i] + ds[i];
  for (int i = 0; i < m->nv; ++i) d->qvel[i] = ds[m->nq + i];
  mj_forward(m, d);
  env.task().step(m, d, a.data());
  Eigen::VectorXd s(m->nq + m->nv);
  for (int i = 0; i < m->nq; ++i) s[i] = d->qpos[i] - m->qpos0[i];
  for (int i = 0; i < m->nv; ++i) s[m->nq + i] = d->qvel[i];
  return s;
}

}  // namespace

TEST(Lqr, LinearizationPredictsTheStepToSecondOrder) {
  MujocoVecEnv vec = makeEnv("inverted_double_pendulum");
  MujocoEnv& env = vec.env(0);
  const Linearization lin = linearizeAtRest(env.model(), env.task());
  ASSERT_EQ(lin.A.rows(), 6);
  ASSERT_EQ(lin.B.cols(), 1);
  ASSERT_EQ(lin.C.rows(), 11);
  Eigen::VectorXd ds(6), a(1);
  ds << 0.3, -0.5, 0.8, 0.2, -0.6, 0.4;
  a << 0.7;
  const Eigen::VectorXd rest = stepFromRest(env, Eigen::VectorXd::Zero(6), Eigen::VectorXd::Zero(1));
  EXPECT_LT(rest.norm(), 1e-6);  // an equilibrium (gravity's 1e-5 x component aside)
  double previous = 0;
  for (double scale : {1e-2, 1e-3}) {
    const Eigen::VectorXd exact = stepFromRest(env, scale * ds, scale * a) - rest;
    const double error = (exact - (lin.A * ds + lin.B * a) * scale).norm();
    EXPECT_LT(error, 0.05 * exact.norm()) << scale;  // a few % of the step itself
    if (previous > 0) {
      EXPECT_LT(error, previous / 50) << "the error must fall as the square of the step";
    }
    previous = error;
  }
}

TEST(Lqr, InvertedDoublePendulumPolicyBalancesEveryStart) {
  MujocoVecEnv vec = makeEnv("inverted_double_pendulum", 20, 1000);
  const ObservationFeedback fb = lqrFeedback(vec.env(0).model(), vec.env(0).task());
  EXPECT_LT(fb.spectral_radius, 1.0);
  const PolicySnapshot policy = feedbackPolicy(fb, -3.0);

  // The checkpoint's policy acts as gain obs + offset, and a written and read copy bit for bit alike.
  Checkpoint ck;
  writePolicy(ck, policy.policy, policy.obs_norm);
  PolicySnapshot written = policy, read = readPolicy(ck);
  Eigen::MatrixXd obs;
  vec.reset(obs);
  const Eigen::VectorXd low = vec.actionLow(), high = vec.actionHigh();
  const Eigen::MatrixXd linear = ((fb.gain * obs).colwise() + fb.offset).cwiseMax(-1.0).cwiseMin(1.0);
  EXPECT_LT((written.act(obs, low, high) - linear).cwiseAbs().maxCoeff(), 1e-7);
  EXPECT_EQ(read.act(obs, low, high), written.act(obs, low, high));
  EXPECT_EQ(read.policy.logStd()[0], -3.0);

  // 20 starts of the task's reset noise, 1000 steps each: every one stays up (reward 9.36 upright).
  Eigen::VectorXd returns = Eigen::VectorXd::Zero(20);
  StepResult step;
  for (int t = 0; t < 1000; ++t) {
    vec.step(read.act(obs, low, high), step);
    returns += step.reward;
    ASSERT_TRUE(step.diverged.empty());
    for (int e = 0; e < 20; ++e) {
      ASSERT_FALSE(step.terminated[e]) << "start " << e << " falls at step " << t;
      ASSERT_EQ(bool(step.truncated[e]), t == 999) << e;
    }
    obs = step.obs;
  }
  EXPECT_GT(returns.minCoeff(), 9300.0);
}

TEST(Lqr, RefusesATaskItCannotHold) {
  MujocoVecEnv ant = makeEnv("ant");  // a free joint: nq 15, nv 14
  try {
    lqrFeedback(ant.env(0).model(), ant.env(0).task());
    FAIL() << "ant accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("ant has nq 15 != nv 14"), std::string::npos) << e.what();
  }
  MujocoVecEnv hopper = makeEnv("hopper");  // its observation leaves out the x position
  EXPECT_THROW(lqrFeedback(hopper.env(0).model(), hopper.env(0).task()), std::runtime_error);
  MujocoVecEnv idp = makeEnv("inverted_double_pendulum");
  EXPECT_THROW(lqrFeedback(idp.env(0).model(), idp.env(0).task(), 0.0), std::invalid_argument);
}
