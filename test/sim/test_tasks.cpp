// Checks of the eight benchmark tasks (src/sim/tasks.cpp) against the Gymnasium v4 semantics:
// observation layouts on hand-set states, rewards on hand-set steps, the healthy bounds from just
// inside and just outside, reset noise statistics, and the registry.
//
// Bound tests use a "frozen" copy of the model (gravity, passive forces and all constraints
// disabled): with zero velocity and zero action nothing moves, so the state the task judges after
// its step is bitwise the state that was set, and a bound can be probed to 1e-9. The same states
// are also stepped with the real model, where the result must agree with the rule evaluated on the
// stepped state.
//
// The model directory is given by the compile definition GAIL_VR_MODEL_DIR (a string literal).
// No main(): the build links gtest_main.

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "gail_vr/core/rng.h"
#include "gail_vr/sim/task.h"

#ifndef GAIL_VR_MODEL_DIR
#error "GAIL_VR_MODEL_DIR must be defined, e.g. -DGAIL_VR_MODEL_DIR='\"/path/to/models\"'"
#endif

using namespace gail_vr;

namespace {

// ---------------------------------------------------------------- MuJoCo plumbing

void throwingErrorHandler(const char* msg) { throw std::runtime_error(std::string("MuJoCo error: ") + msg); }
void ignoringWarningHandler(const char*) {}  // warnings stay counted in mjData::warning

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

// A task with its model and one mjData, reset to qpos0 / zero velocity.
struct Sim {
  std::shared_ptr<const Task> task;
  ModelPtr m;
  DataPtr d;

  explicit Sim(const std::string& name, bool frozen = false) : task(makeTask(name)) {
    mju_user_error = throwingErrorHandler;
    mju_user_warning = ignoringWarningHandler;
    char err[1000] = "";
    m.reset(mj_loadXML(defaultModelPath(GAIL_VR_MODEL_DIR, name).c_str(), nullptr, err, sizeof err));
    if (!m) throw std::runtime_error("cannot load " + name + ": " + err);
    if (frozen) m->opt.disableflags |= mjDSBL_GRAVITY | mjDSBL_PASSIVE | mjDSBL_CONSTRAINT;
    d.reset(mj_makeData(m.get()));
    mj_resetData(m.get(), d.get());
    mj_forward(m.get(), d.get());
  }

  double dt() const { return m->opt.timestep * task->frameSkip(); }
  int nq() const { return m->nq; }
  int nv() const { return m->nv; }
  int nu() const { return m->nu; }

  // Sets the given qpos/qvel entries on top of qpos0 / zero velocity, then mj_forward.
  void set(const std::vector<std::pair<int, double>>& qpos, const std::vector<std::pair<int, double>>& qvel = {}) {
    mj_resetData(m.get(), d.get());
    for (const auto& p : qpos) d->qpos[p.first] = p.second;
    for (const auto& v : qvel) d->qvel[v.first] = v.second;
    mj_forward(m.get(), d.get());
  }

  // Observation; a sentinel after the last entry must stay untouched.
  std::vector<double> observe() const {
    const int n = task->obsDim(m.get());
    std::vector<double> obs(n + 1, -12345.0);
    task->observe(m.get(), d.get(), obs.data());
    EXPECT_EQ(obs[n], -12345.0) << task->name() << ": observe() wrote past obsDim";
    obs.pop_back();
    return obs;
  }

  TaskStep step(const std::vector<double>& action) { return task->step(m.get(), d.get(), action.data()); }
  TaskStep stepZero() { return step(std::vector<double>(nu(), 0.0)); }

  void reset(Rng& rng) {
    mj_resetData(m.get(), d.get());
    task->resetNoise(m.get(), d.get(), rng, 1.0);
    mj_forward(m.get(), d.get());
  }
};

double sq(double x) { return x * x; }
double clip10(double v) { return std::min(std::max(v, -10.0), 10.0); }

// A recognizable state: distinct qpos entries, and qvel with entries beyond both clip bounds.
double qposValue(int i) { return (i % 2 ? -1.0 : 1.0) * 0.05 * (i + 1); }
double qvelValue(int i) {
  switch (i % 3) {
    case 0:
      return 15.0 + i;
    case 1:
      return -12.5 - i;
    default:
      return 0.3 * (i + 1);
  }
}
void setRecognizableState(Sim& s) {
  mj_resetData(s.m.get(), s.d.get());
  for (int i = 0; i < s.nq(); ++i) s.d->qpos[i] = s.m->qpos0[i] + qposValue(i);
  for (int i = 0; i < s.nv(); ++i) s.d->qvel[i] = qvelValue(i);
  mj_forward(s.m.get(), s.d.get());
}

// ---------------------------------------------------------------- the rules, written independently

bool hopperHealthy(const mjData* d) {
  if (!(d->qpos[1] > 0.7 && std::fabs(d->qpos[2]) < 0.2)) return false;
  for (int i = 2; i < 6; ++i)
    if (!(std::fabs(d->qpos[i]) < 100)) return false;
  for (int i = 0; i < 6; ++i)
    if (!(std::fabs(d->qvel[i]) < 100)) return false;
  return true;
}
bool walkerHealthy(const mjData* d) { return d->qpos[1] > 0.8 && d->qpos[1] < 2.0 && std::fabs(d->qpos[2]) < 1.0; }
bool antHealthy(const mjData* d) { return d->qpos[2] >= 0.2 && d->qpos[2] <= 1.0; }
bool pendulumTerminated(const mjData* d) { return std::fabs(d->qpos[1]) > 0.2; }
double tipZ(const Sim& s) { return s.d->site_xpos[3 * mj_name2id(s.m.get(), mjOBJ_SITE, "tip") + 2]; }

// Probes one state with the frozen model (expected outcome given) and with the real model
// (outcome must agree with the rule on the stepped state).
template <typename Rule>
void probe(const std::string& task, const std::vector<std::pair<int, double>>& qpos,
           const std::vector<std::pair<int, double>>& qvel, bool expect_terminated, Rule terminated_rule) {
  std::string what = task;
  for (const auto& p : qpos) what += " qpos[" + std::to_string(p.first) + "]=" + std::to_string(p.second);
  for (const auto& v : qvel) what += " qvel[" + std::to_string(v.first) + "]=" + std::to_string(v.second);
  SCOPED_TRACE(what);
  {
    Sim s(task, /*frozen=*/true);
    s.set(qpos, qvel);
    const TaskStep r = s.stepZero();
    EXPECT_EQ(r.terminated, expect_terminated) << task << " frozen";
    // The probed value is what the task judged (a qvel probe moves other qpos entries, not itself).
    for (const auto& p : qpos) EXPECT_EQ(s.d->qpos[p.first], p.second) << task << " qpos[" << p.first << "] moved";
    for (const auto& v : qvel) EXPECT_EQ(s.d->qvel[v.first], v.second) << task << " qvel[" << v.first << "] moved";
  }
  {
    Sim s(task);
    s.set(qpos, qvel);
    const TaskStep r = s.stepZero();
    EXPECT_EQ(r.terminated, terminated_rule(s)) << task << " real physics";
  }
}

const std::vector<std::string> kAll = {"half_cheetah", "hopper",  "walker2d",          "ant",
                                       "swimmer",      "reacher", "inverted_pendulum", "inverted_double_pendulum"};

// ---------------------------------------------------------------- registry and dimensions

TEST(TaskRegistry, NamesDimensionsFrameSkipsAndEpisodeLengths) {
  EXPECT_EQ(taskNames(), kAll);
  struct Row {
    const char* name;
    int obs_dim, frame_skip, max_steps;
    double dt;
    bool can_terminate;
  };
  const Row rows[] = {
      {"half_cheetah", 17, 5, 1000, 0.05, false},    {"hopper", 11, 4, 1000, 0.008, true},
      {"walker2d", 17, 4, 1000, 0.008, true},        {"ant", 27, 5, 1000, 0.05, true},
      {"swimmer", 8, 4, 1000, 0.04, false},          {"reacher", 11, 2, 50, 0.02, false},
      {"inverted_pendulum", 4, 2, 1000, 0.04, true}, {"inverted_double_pendulum", 11, 5, 1000, 0.05, true}};
  for (const Row& r : rows) {
    Sim s(r.name);
    EXPECT_EQ(s.task->name(), r.name);
    EXPECT_EQ(s.task->obsDim(s.m.get()), r.obs_dim) << r.name;
    EXPECT_EQ(s.task->frameSkip(), r.frame_skip) << r.name;
    EXPECT_EQ(s.task->defaultMaxEpisodeSteps(), r.max_steps) << r.name;
    EXPECT_NEAR(s.dt(), r.dt, 1e-15) << r.name;
    EXPECT_EQ(s.task->canTerminate(), r.can_terminate) << r.name;
  }
}

// A task that says it cannot terminate does not, under 2000 steps of full-range random actions
// (which end hopper's, walker2d's and both pendulums' episodes within tens of steps).
TEST(TaskRegistry, TasksThatCannotTerminateDoNotUnderRandomActions) {
  Rng rng(3);
  for (const std::string& name : kAll) {
    Sim s(name);
    if (s.task->canTerminate()) continue;
    s.reset(rng);
    std::vector<double> a(size_t(s.nu()));
    for (int t = 0; t < 2000; ++t) {
      for (double& x : a) x = rng.uniform(-1.0, 1.0);
      ASSERT_FALSE(s.step(a).terminated) << name << " step " << t;
    }
  }
}

TEST(TaskRegistry, UnknownNameThrowsListingValidNames) {
  try {
    makeTask("humanoid");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("humanoid"), std::string::npos) << msg;
    for (const std::string& n : kAll) EXPECT_NE(msg.find(n), std::string::npos) << n << " missing in: " << msg;
  }
  EXPECT_THROW(makeTask(""), std::invalid_argument);
  EXPECT_THROW(makeTask("Hopper"), std::invalid_argument);
}

TEST(TaskRegistry, DefaultModelPath) {
  EXPECT_EQ(defaultModelPath("/a/models", "hopper"), "/a/models/hopper.xml");
  EXPECT_EQ(defaultModelPath("m", "inverted_double_pendulum"), "m/inverted_double_pendulum.xml");
}

TEST(TaskRegistry, ObsDimRejectsAModelOfAnotherTask) {
  Sim cheetah("half_cheetah");
  EXPECT_THROW(makeTask("hopper")->obsDim(cheetah.m.get()), std::invalid_argument);
  EXPECT_THROW(makeTask("ant")->obsDim(cheetah.m.get()), std::invalid_argument);
  // walker2d has the same sizes as half_cheetah (9/9/6) and is accepted: only sizes and the
  // names a task reads are checked.
  EXPECT_EQ(makeTask("walker2d")->obsDim(cheetah.m.get()), 17);
  Sim hopper("hopper");
  EXPECT_THROW(makeTask("reacher")->obsDim(hopper.m.get()), std::invalid_argument);
}

TEST(ControlCost, SumOfSquaresOfTheRawAction) {
  const double a[4] = {0.5, -2.0, 3.0, 0.0};
  EXPECT_DOUBLE_EQ(controlCost(a, 4), 0.25 + 4.0 + 9.0);
  EXPECT_EQ(controlCost(a, 0), 0.0);
}

// ---------------------------------------------------------------- simulate()

TEST(Simulate, RawCtrlFrameSkipStepsAndPostConstraintForces) {
  Sim s("hopper");
  Sim ref("hopper");
  const std::vector<double> a = {2.0, -0.5, 7.0};  // beyond ±1: ctrl keeps the raw value
  bool saw_contact = false;
  for (int k = 0; k < 60; ++k) {
    s.step(a);
    std::copy(a.begin(), a.end(), ref.d->ctrl);
    for (int i = 0; i < 4; ++i) mj_step(ref.m.get(), ref.d.get());
    mj_rnePostConstraint(ref.m.get(), ref.d.get());
    for (int i = 0; i < s.nu(); ++i) ASSERT_EQ(s.d->ctrl[i], a[i]);
    ASSERT_NEAR(s.d->time, (k + 1) * s.dt(), 1e-12);
    for (int i = 0; i < s.nq(); ++i) ASSERT_EQ(s.d->qpos[i], ref.d->qpos[i]) << k;
    for (int i = 0; i < s.nv(); ++i) ASSERT_EQ(s.d->qvel[i], ref.d->qvel[i]) << k;
    for (int i = 0; i < 6 * s.m->nbody; ++i) ASSERT_EQ(s.d->cfrc_ext[i], ref.d->cfrc_ext[i]) << k;
    if (s.d->ncon > 0) {
      double ext = 0;
      for (int i = 6; i < 6 * s.m->nbody; ++i) ext += std::fabs(s.d->cfrc_ext[i]);
      EXPECT_GT(ext, 0.0) << "cfrc_ext left zero with " << s.d->ncon << " contacts";
      saw_contact = true;
    }
  }
  EXPECT_TRUE(saw_contact);
}

TEST(Simulate, ActionBeyondCtrlrangeActsLikeTheBoundButCostsTheRawValue) {
  Sim a("half_cheetah"), b("half_cheetah");
  const TaskStep ra = a.step(std::vector<double>(6, 2.0));
  const TaskStep rb = b.step(std::vector<double>(6, 1.0));
  for (int i = 0; i < a.nq(); ++i) EXPECT_EQ(a.d->qpos[i], b.d->qpos[i]) << i;  // MuJoCo clamps
  EXPECT_NEAR(rb.reward - ra.reward, 0.1 * 6 * (4.0 - 1.0), 1e-12);
}

// ---------------------------------------------------------------- observation layouts

TEST(Observe, HalfCheetahQpos1PlusQvel) {
  Sim s("half_cheetah");
  setRecognizableState(s);
  const std::vector<double> o = s.observe();
  ASSERT_EQ(o.size(), 17u);
  for (int i = 0; i < 8; ++i) EXPECT_EQ(o[i], s.d->qpos[i + 1]) << i;
  for (int i = 0; i < 9; ++i) EXPECT_EQ(o[8 + i], qvelValue(i)) << i;  // unclipped: 15, -13.5, ...
  EXPECT_EQ(o[8], 15.0);
}

void checkClippedPlanarWalker(const std::string& name, int nq) {
  Sim s(name);
  setRecognizableState(s);
  const std::vector<double> o = s.observe();
  ASSERT_EQ(static_cast<int>(o.size()), 2 * nq - 1);
  for (int i = 0; i < nq - 1; ++i) EXPECT_EQ(o[i], s.m->qpos0[i + 1] + qposValue(i + 1)) << name << " " << i;
  EXPECT_EQ(o[0], 1.25 - 0.1) << name << ": obs[0] is the torso height";
  for (int i = 0; i < nq; ++i) EXPECT_EQ(o[nq - 1 + i], clip10(qvelValue(i))) << name << " " << i;
  EXPECT_EQ(o[nq - 1], 10.0) << name;     // qvel[0] = 15 clipped
  EXPECT_EQ(o[nq], -10.0) << name;        // qvel[1] = -13.5 clipped
  EXPECT_EQ(o[nq + 1], 0.3 * 3) << name;  // qvel[2] = 0.9 unclipped
}
TEST(Observe, HopperQpos1PlusClippedQvel) { checkClippedPlanarWalker("hopper", 6); }
TEST(Observe, Walker2dQpos1PlusClippedQvel) { checkClippedPlanarWalker("walker2d", 9); }

TEST(Observe, AntQpos2PlusQvelUnclipped) {
  Sim s("ant");
  setRecognizableState(s);
  const std::vector<double> o = s.observe();
  ASSERT_EQ(o.size(), 27u);
  // qpos as stored; note that mj_forward normalizes the free joint's quaternion in place (as in
  // the reference env, whose reset also ends with mj_forward).
  for (int i = 0; i < 13; ++i) EXPECT_EQ(o[i], s.d->qpos[i + 2]) << i;
  EXPECT_DOUBLE_EQ(o[0], 0.75 + 0.15);  // torso z
  double qn = 0;
  for (int i = 3; i < 7; ++i) qn += sq(s.m->qpos0[i] + qposValue(i));
  EXPECT_NEAR(o[1], (1.0 - 0.2) / std::sqrt(qn), 1e-15);                // quaternion w
  for (int i = 5; i < 13; ++i) EXPECT_EQ(o[i], qposValue(i + 2)) << i;  // hinge angles
  for (int i = 0; i < 14; ++i) EXPECT_EQ(o[13 + i], qvelValue(i)) << i;
}

TEST(Observe, SwimmerQpos2PlusQvel) {
  Sim s("swimmer");
  setRecognizableState(s);
  const std::vector<double> o = s.observe();
  ASSERT_EQ(o.size(), 8u);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(o[i], qposValue(i + 2)) << i;
  for (int i = 0; i < 5; ++i) EXPECT_EQ(o[3 + i], qvelValue(i)) << i;
}

TEST(Observe, ReacherCosSinTargetVelocitiesAndFingertipMinusTarget) {
  Sim s("reacher");
  const double q0 = 0.7, q1 = -1.3, tx = 0.05, ty = 0.12;
  s.set({{0, q0}, {1, q1}, {2, tx}, {3, ty}}, {{0, 2.5}, {1, -14.0}, {2, 0.0}, {3, 0.0}});
  const std::vector<double> o = s.observe();
  ASSERT_EQ(o.size(), 11u);
  EXPECT_EQ(o[0], std::cos(q0));
  EXPECT_EQ(o[1], std::cos(q1));
  EXPECT_EQ(o[2], std::sin(q0));
  EXPECT_EQ(o[3], std::sin(q1));
  EXPECT_EQ(o[4], tx);
  EXPECT_EQ(o[5], ty);
  EXPECT_EQ(o[6], 2.5);
  EXPECT_EQ(o[7], -14.0);  // not clipped
  // Planar arm: links 0.1 and 0.11 from the origin; both at z 0.01, so the z difference is 0.
  EXPECT_NEAR(o[8], 0.1 * std::cos(q0) + 0.11 * std::cos(q0 + q1) - tx, 1e-12);
  EXPECT_NEAR(o[9], 0.1 * std::sin(q0) + 0.11 * std::sin(q0 + q1) - ty, 1e-12);
  EXPECT_NEAR(o[10], 0.0, 1e-12);
}

TEST(Observe, InvertedPendulumQposPlusQvel) {
  Sim s("inverted_pendulum");
  s.set({{0, 0.3}, {1, -0.15}}, {{0, 12.0}, {1, -0.4}});
  const std::vector<double> o = s.observe();
  ASSERT_EQ(o.size(), 4u);
  EXPECT_EQ(o[0], 0.3);
  EXPECT_EQ(o[1], -0.15);
  EXPECT_EQ(o[2], 12.0);  // not clipped
  EXPECT_EQ(o[3], -0.4);
}

TEST(Observe, InvertedDoublePendulumSinCosClippedQvelAndConstraintForce) {
  Sim s("inverted_double_pendulum");
  // The slider is pushed past its upper limit (1, margin 0.01): a large constraint force.
  s.set({{0, 1.02}, {1, 0.4}, {2, -0.9}}, {{0, 3.0}, {1, -20.0}, {2, 11.0}});
  const std::vector<double> o = s.observe();
  ASSERT_EQ(o.size(), 11u);
  EXPECT_EQ(o[0], 1.02);
  EXPECT_EQ(o[1], std::sin(0.4));
  EXPECT_EQ(o[2], std::sin(-0.9));
  EXPECT_EQ(o[3], std::cos(0.4));
  EXPECT_EQ(o[4], std::cos(-0.9));
  EXPECT_EQ(o[5], 3.0);
  EXPECT_EQ(o[6], -10.0);
  EXPECT_EQ(o[7], 10.0);
  ASSERT_GT(std::fabs(s.d->qfrc_constraint[0]), 10.0) << "state does not exercise the clip";
  for (int i = 0; i < 3; ++i) EXPECT_EQ(o[8 + i], clip10(s.d->qfrc_constraint[i])) << i;
  EXPECT_EQ(std::fabs(o[8]), 10.0);
}

// ---------------------------------------------------------------- rewards

// vx from qpos[0]; reward = (vx + healthy) - weight * ctrl2.
void checkQposVelocityReward(const std::string& name, double healthy, double weight) {
  Sim s(name);
  s.set({}, {{0, 0.8}});
  for (const double amp : {0.0, 0.5, 2.0}) {  // 2.0: raw action beyond ±1, cost 4 per component
    std::vector<double> a(s.nu());
    for (int i = 0; i < s.nu(); ++i) a[i] = (i % 2 ? -amp : amp);
    const double x_before = s.d->qpos[0];
    const TaskStep r = s.step(a);
    const double vx = (s.d->qpos[0] - x_before) / s.dt();
    EXPECT_NE(vx, 0.0) << name;
    EXPECT_DOUBLE_EQ(r.reward, (vx + healthy) - weight * amp * amp * s.nu()) << name << " amp " << amp;
  }
}
TEST(Reward, HalfCheetahVelocityMinusTenthCtrl2) { checkQposVelocityReward("half_cheetah", 0.0, 0.1); }
TEST(Reward, HopperVelocityPlusOneMinus1e3Ctrl2) { checkQposVelocityReward("hopper", 1.0, 1e-3); }
TEST(Reward, Walker2dVelocityPlusOneMinus1e3Ctrl2) { checkQposVelocityReward("walker2d", 1.0, 1e-3); }
TEST(Reward, SwimmerVelocityMinus1e4Ctrl2) { checkQposVelocityReward("swimmer", 0.0, 1e-4); }

TEST(Reward, HalfCheetahZeroActionIsExactlyTheVelocity) {
  Sim s("half_cheetah");
  s.set({{2, 0.1}}, {{0, 1.5}});
  const double x_before = s.d->qpos[0];
  const TaskStep r = s.stepZero();
  EXPECT_EQ(r.reward, (s.d->qpos[0] - x_before) / 0.05);
  EXPECT_FALSE(r.terminated);
}

TEST(Reward, AntUsesTorsoBodyPositionReadRightAfterStepping) {
  Sim s("ant");
  s.set({}, {{0, 1.0}});
  const int torso = mj_name2id(s.m.get(), mjOBJ_BODY, "torso");
  const std::vector<double> a = {0.3, -0.3, 0.6, 1.5, 0, 0, -1, 0.2};
  for (int k = 0; k < 3; ++k) {
    const double x_before = s.d->xpos[3 * torso];
    const TaskStep r = s.step(a);
    const double vx = (s.d->xpos[3 * torso] - x_before) / s.dt();
    EXPECT_DOUBLE_EQ(r.reward, (vx + 1.0) - 0.5 * controlCost(a.data(), 8)) << k;
    // The body position lags qpos by one substep: it is not qpos[0].
    EXPECT_NE(s.d->xpos[3 * torso], s.d->qpos[0]) << k;
  }
}

TEST(Reward, ReacherIsComputedBeforeStepping) {
  Sim s("reacher");
  s.set({{0, 0.4}, {1, 0.9}, {2, -0.1}, {3, 0.15}}, {{0, 3.0}, {1, -2.0}});
  const int tip = mj_name2id(s.m.get(), mjOBJ_BODY, "fingertip");
  const int tgt = mj_name2id(s.m.get(), mjOBJ_BODY, "target");
  auto distance = [&] {
    double d2 = 0;
    for (int k = 0; k < 3; ++k) d2 += sq(s.d->xpos[3 * tip + k] - s.d->xpos[3 * tgt + k]);
    return std::sqrt(d2);
  };
  const std::vector<double> a = {0.5, -1.5};  // ctrl2 = 2.5
  for (int k = 0; k < 3; ++k) {
    const double before = distance();
    const TaskStep r = s.step(a);
    const double after = distance();
    EXPECT_DOUBLE_EQ(r.reward, -before - 2.5) << k;
    EXPECT_GT(std::fabs(after - before), 1e-4) << k << ": the arm should have moved";
    EXPECT_FALSE(r.terminated);
  }
}

TEST(Reward, InvertedPendulumPaysOnePerStep) {
  Sim s("inverted_pendulum");
  s.set({{1, 0.05}});
  const TaskStep r = s.step({2.5});
  EXPECT_EQ(r.reward, 1.0);
  EXPECT_FALSE(r.terminated);
}

TEST(Reward, InvertedDoublePendulumFromTipSiteAndVelocitiesAfterTheStep) {
  Sim s("inverted_double_pendulum");
  s.set({{0, 0.2}, {1, 0.1}, {2, -0.2}}, {{0, 0.5}, {1, 1.0}, {2, -2.0}});
  for (int k = 0; k < 3; ++k) {
    const TaskStep r = s.step({0.7});
    const double* tip = s.d->site_xpos + 3 * mj_name2id(s.m.get(), mjOBJ_SITE, "tip");
    const double expected =
        10.0 - (0.01 * sq(tip[0]) + sq(tip[2] - 2)) - (1e-3 * sq(s.d->qvel[1]) + 5e-3 * sq(s.d->qvel[2]));
    EXPECT_DOUBLE_EQ(r.reward, expected) << k;
    EXPECT_FALSE(r.terminated) << k;
    EXPECT_GT(tip[2], 1.0);
  }
  // Upright and at rest the tip is at (0, 0, 1.2): reward 10 - (1.2 - 2)^2 = 9.36.
  Sim u("inverted_double_pendulum", /*frozen=*/true);
  EXPECT_NEAR(u.stepZero().reward, 10.0 - sq(1.2 - 2.0), 1e-12);
}

// ---------------------------------------------------------------- healthy reward on the terminating step

TEST(Reward, HealthyRewardIsPaidOnTheTerminatingStep) {
  struct Case {
    const char* task;
    int z_index;
    double z, healthy, weight;
  };
  for (const Case& c :
       {Case{"hopper", 1, 0.5, 1.0, 1e-3}, Case{"walker2d", 1, 0.5, 1.0, 1e-3}, Case{"ant", 2, 0.1, 1.0, 0.5}}) {
    Sim s(c.task, /*frozen=*/true);
    s.set({{c.z_index, c.z}}, {{0, 0.6}});
    std::vector<double> a(s.nu(), 0.8);
    const double x_before = c.z_index == 2 ? s.d->xpos[3] : s.d->qpos[0];
    const TaskStep r = s.step(a);
    const double x_after = c.z_index == 2 ? s.d->xpos[3] : s.d->qpos[0];
    EXPECT_TRUE(r.terminated) << c.task;
    EXPECT_DOUBLE_EQ(r.reward, ((x_after - x_before) / s.dt() + c.healthy) - c.weight * 0.64 * s.nu()) << c.task;
  }
  Sim p("inverted_pendulum", true);
  p.set({{1, 0.5}});
  const TaskStep rp = p.stepZero();
  EXPECT_TRUE(rp.terminated);
  EXPECT_EQ(rp.reward, 1.0);
}

// ---------------------------------------------------------------- termination bounds

TEST(Termination, HopperBounds) {
  auto rule = [](const Sim& s) { return !hopperHealthy(s.d.get()); };
  const double e = 1e-9;
  probe("hopper", {{1, 0.7 + e}}, {}, false, rule);
  probe("hopper", {{1, 0.7}}, {}, true, rule);  // strict
  probe("hopper", {{1, 0.7 - e}}, {}, true, rule);
  probe("hopper", {{1, 50.0}}, {}, false, rule);  // no upper bound on z
  probe("hopper", {{2, 0.2 - e}}, {}, false, rule);
  probe("hopper", {{2, 0.2}}, {}, true, rule);
  probe("hopper", {{2, -0.2 - e}}, {}, true, rule);
  probe("hopper", {{2, -0.2 + e}}, {}, false, rule);
  probe("hopper", {{3, 100 - 1e-6}}, {}, false, rule);  // qpos[2:] within ±100
  probe("hopper", {{3, 100 + 1e-6}}, {}, true, rule);
  probe("hopper", {{5, -100 - 1e-6}}, {}, true, rule);
  probe("hopper", {}, {{0, 100 - 1e-6}}, false, rule);  // unclipped qvel within ±100 (qvel[0] too)
  probe("hopper", {}, {{0, 100}}, true, rule);
  probe("hopper", {}, {{0, -100 - 1e-6}}, true, rule);
  probe("hopper", {}, {{0, -100 + 1e-6}}, false, rule);
  // Any velocity entry counts: rootz at 150 lifts the torso (z stays > 0.7) but is out of range.
  probe("hopper", {}, {{1, 150.0}}, true, rule);
}

TEST(Termination, Walker2dBounds) {
  auto rule = [](const Sim& s) { return !walkerHealthy(s.d.get()); };
  const double e = 1e-9;
  probe("walker2d", {{1, 0.8 + e}}, {}, false, rule);
  probe("walker2d", {{1, 0.8}}, {}, true, rule);
  probe("walker2d", {{1, 0.8 - e}}, {}, true, rule);
  probe("walker2d", {{1, 2.0 - e}}, {}, false, rule);
  probe("walker2d", {{1, 2.0}}, {}, true, rule);
  probe("walker2d", {{1, 2.0 + e}}, {}, true, rule);
  probe("walker2d", {{2, 1.0 - e}}, {}, false, rule);
  probe("walker2d", {{2, 1.0 + e}}, {}, true, rule);
  probe("walker2d", {{2, -1.0 + e}}, {}, false, rule);
  probe("walker2d", {{2, -1.0}}, {}, true, rule);
  probe("walker2d", {}, {{0, 500.0}}, false, rule);  // no state-range bound for walker2d
}

TEST(Termination, AntBounds) {
  auto rule = [](const Sim& s) { return !antHealthy(s.d.get()); };
  const double e = 1e-9;
  probe("ant", {{2, 0.2}}, {}, false, rule);  // inclusive
  probe("ant", {{2, 0.2 - e}}, {}, true, rule);
  probe("ant", {{2, 1.0}}, {}, false, rule);
  probe("ant", {{2, 1.0 + e}}, {}, true, rule);
  probe("ant", {{2, 0.5}}, {}, false, rule);
}

TEST(Termination, InvertedPendulumBounds) {
  auto rule = [](const Sim& s) { return pendulumTerminated(s.d.get()); };
  const double e = 1e-9;
  probe("inverted_pendulum", {{1, 0.2}}, {}, false, rule);  // strict >
  probe("inverted_pendulum", {{1, 0.2 + e}}, {}, true, rule);
  probe("inverted_pendulum", {{1, -0.2 - e}}, {}, true, rule);
  probe("inverted_pendulum", {{1, -0.2 + e}}, {}, false, rule);
}

TEST(Termination, InvertedDoublePendulumTipHeight) {
  // Tip z = 0.6 cos(q1) + 0.6 cos(q1 + q2); with q2 = 0 it is 1.2 cos(q1).
  auto rule = [](const Sim& s) { return tipZ(s) <= 1.0; };
  for (const double delta : {1e-6, -1e-6}) {
    const double q1 = std::acos((1.0 + delta) / 1.2);
    Sim f("inverted_double_pendulum", true);
    f.set({{1, q1}});
    EXPECT_NEAR(tipZ(f), 1.0 + delta, 1e-12);
    probe("inverted_double_pendulum", {{1, q1}}, {}, delta < 0, rule);
  }
  // Exactly on the bound (terminated: <=). With q1 = 0 the tip height is 0.6 + 0.6 cos(q2); search
  // the doubles next to acos(2/3) for a q2 whose computed tip height is exactly 1.
  Sim f("inverted_double_pendulum", true);
  double q2 = std::acos(2.0 / 3.0);
  for (int k = 0; k < 64; ++k) q2 = std::nextafter(q2, 0.0);
  bool found = false;
  for (int k = 0; k < 128 && !found; ++k) {
    f.set({{2, q2}});
    if (tipZ(f) == 1.0)
      found = true;
    else
      q2 = std::nextafter(q2, 10.0);
  }
  ASSERT_TRUE(found) << "no q2 with tip z exactly 1";
  probe("inverted_double_pendulum", {{2, q2}}, {}, true, rule);
  probe("inverted_double_pendulum", {{2, q2 - 1e-9}}, {}, false, rule);  // tip higher
  probe("inverted_double_pendulum", {{1, 2.0}}, {}, true, rule);         // fallen
  probe("inverted_double_pendulum", {}, {}, false, rule);                // upright
}

TEST(Termination, HalfCheetahSwimmerAndReacherNeverTerminate) {
  for (const char* name : {"half_cheetah", "swimmer", "reacher"}) {
    Sim s(name);
    s.set({{1, -5.0}, {2, 3.0}}, {{0, 200.0}});
    Rng rng(7);
    for (int k = 0; k < 50; ++k) {
      std::vector<double> a(s.nu());
      for (double& x : a) x = rng.uniform(-1, 1);
      EXPECT_FALSE(s.step(a).terminated) << name << " " << k;
    }
  }
}

// ---------------------------------------------------------------- reset noise

struct NoiseStats {
  double max_abs_qpos_dev = 0, max_abs_qvel = 0;
  double qvel_sum = 0, qvel_sum2 = 0;
  long qvel_count = 0;
};

NoiseStats collectNoise(Sim& s, int resets, uint64_t seed) {
  NoiseStats st;
  Rng rng(seed);
  for (int k = 0; k < resets; ++k) {
    // The noise as the task drew it: the env's mj_forward afterwards renormalizes a free joint's
    // quaternion (ant), which is MuJoCo's business, not the task's.
    mj_resetData(s.m.get(), s.d.get());
    s.task->resetNoise(s.m.get(), s.d.get(), rng, 1.0);
    for (int i = 0; i < s.nq(); ++i)
      st.max_abs_qpos_dev = std::max(st.max_abs_qpos_dev, std::fabs(s.d->qpos[i] - s.m->qpos0[i]));
    for (int i = 0; i < s.nv(); ++i) {
      st.max_abs_qvel = std::max(st.max_abs_qvel, std::fabs(s.d->qvel[i]));
      st.qvel_sum += s.d->qvel[i];
      st.qvel_sum2 += s.d->qvel[i] * s.d->qvel[i];
      ++st.qvel_count;
    }
  }
  return st;
}

TEST(ResetNoise, UniformTasksStayWithinScaleAndUseIt) {
  struct Case {
    const char* task;
    double scale;
  };
  for (const Case& c :
       {Case{"hopper", 5e-3}, Case{"walker2d", 5e-3}, Case{"swimmer", 0.1}, Case{"inverted_pendulum", 0.01}}) {
    Sim s(c.task);
    const NoiseStats st = collectNoise(s, 200, 11);
    EXPECT_LE(st.max_abs_qpos_dev, c.scale) << c.task;
    EXPECT_LE(st.max_abs_qvel, c.scale) << c.task;
    EXPECT_GT(st.max_abs_qpos_dev, 0.95 * c.scale) << c.task;  // the range is actually covered
    EXPECT_GT(st.max_abs_qvel, 0.95 * c.scale) << c.task;
    // U(-s, s) has std s/sqrt(3).
    const double mean = st.qvel_sum / st.qvel_count;
    const double sd = std::sqrt(st.qvel_sum2 / st.qvel_count - mean * mean);
    EXPECT_NEAR(sd, c.scale / std::sqrt(3.0), 0.1 * c.scale) << c.task;
  }
}

TEST(ResetNoise, NormalVelocityTasksHaveStdOneTenth) {
  for (const char* name : {"half_cheetah", "ant", "inverted_double_pendulum"}) {
    Sim s(name);
    const int resets = std::string(name) == "inverted_double_pendulum" ? 1000 : 200;
    const NoiseStats st = collectNoise(s, resets, 12);
    EXPECT_LE(st.max_abs_qpos_dev, 0.1) << name;  // qpos is still U(±0.1)
    EXPECT_GT(st.max_abs_qpos_dev, 0.095) << name;
    const double mean = st.qvel_sum / st.qvel_count;
    const double sd = std::sqrt(st.qvel_sum2 / st.qvel_count - mean * mean);
    EXPECT_GT(sd, 0.085) << name;
    EXPECT_LT(sd, 0.115) << name;
    EXPECT_NEAR(mean, 0.0, 0.02) << name;
    EXPECT_GT(st.max_abs_qvel, 0.2) << name;  // a normal, not a U(±0.1)
  }
}

TEST(ResetNoise, DrawOrderIsAllQposThenAllQvel) {
  {
    Sim s("hopper");
    Rng rng(99), mirror(99);
    s.reset(rng);
    for (int i = 0; i < s.nq(); ++i) EXPECT_EQ(s.d->qpos[i], s.m->qpos0[i] + mirror.uniform(-5e-3, 5e-3)) << i;
    for (int i = 0; i < s.nv(); ++i) EXPECT_EQ(s.d->qvel[i], mirror.uniform(-5e-3, 5e-3)) << i;
    EXPECT_EQ(rng.next(), mirror.next());  // nothing else drawn
  }
  {
    Sim s("ant");
    Rng rng(5), mirror(5);
    mj_resetData(s.m.get(), s.d.get());
    s.task->resetNoise(s.m.get(), s.d.get(), rng, 1.0);  // before mj_forward renormalizes the quaternion
    for (int i = 0; i < s.nq(); ++i) EXPECT_EQ(s.d->qpos[i], s.m->qpos0[i] + mirror.uniform(-0.1, 0.1)) << i;
    for (int i = 0; i < s.nv(); ++i) EXPECT_EQ(s.d->qvel[i], 0.1 * mirror.normal()) << i;
  }
}

TEST(ResetNoise, SameSeedSameEpisodeBitwise) {
  for (const std::string& name : kAll) {
    Sim a(name), b(name);
    Rng ra(3), rb(3);
    a.reset(ra);
    b.reset(rb);
    std::vector<double> act(a.nu(), 0.3);
    for (int k = 0; k < 5; ++k) {
      const TaskStep x = a.step(act), y = b.step(act);
      EXPECT_EQ(x.reward, y.reward) << name;
      EXPECT_EQ(a.observe(), b.observe()) << name;
    }
  }
}

TEST(ResetNoise, ReacherGoalInDiskTargetAtRestArmNoise) {
  Sim s("reacher");
  Rng rng(21);
  double max_goal = 0, max_arm_q = 0, max_arm_v = 0;
  for (int k = 0; k < 200; ++k) {
    s.reset(rng);
    const double g = std::hypot(s.d->qpos[2], s.d->qpos[3]);
    EXPECT_LT(g, 0.2) << k;
    max_goal = std::max(max_goal, g);
    EXPECT_EQ(s.d->qvel[2], 0.0) << k;
    EXPECT_EQ(s.d->qvel[3], 0.0) << k;
    for (int i = 0; i < 2; ++i) {
      EXPECT_LE(std::fabs(s.d->qpos[i] - s.m->qpos0[i]), 0.1) << k;
      EXPECT_LE(std::fabs(s.d->qvel[i]), 0.005) << k;
      max_arm_q = std::max(max_arm_q, std::fabs(s.d->qpos[i]));
      max_arm_v = std::max(max_arm_v, std::fabs(s.d->qvel[i]));
    }
    // The observation's target entries are the goal.
    const std::vector<double> o = s.observe();
    EXPECT_EQ(o[4], s.d->qpos[2]);
    EXPECT_EQ(o[5], s.d->qpos[3]);
  }
  EXPECT_GT(max_goal, 0.18);  // the whole disk is used
  EXPECT_GT(max_arm_q, 0.095);
  EXPECT_GT(max_arm_v, 0.0045);
}

TEST(ResetNoise, ReacherDrawOrder) {
  Sim s("reacher");
  Rng rng(8), mirror(8);
  s.reset(rng);
  double q[4];
  for (int i = 0; i < 4; ++i) q[i] = s.m->qpos0[i] + mirror.uniform(-0.1, 0.1);
  double gx, gy;
  do {
    gx = mirror.uniform(-0.2, 0.2);
    gy = mirror.uniform(-0.2, 0.2);
  } while (!(std::hypot(gx, gy) < 0.2));
  EXPECT_EQ(s.d->qpos[0], q[0]);
  EXPECT_EQ(s.d->qpos[1], q[1]);
  EXPECT_EQ(s.d->qpos[2], gx);
  EXPECT_EQ(s.d->qpos[3], gy);
  for (int i = 0; i < 2; ++i) EXPECT_EQ(s.d->qvel[i], mirror.uniform(-0.005, 0.005)) << i;
}

}  // namespace
