// Compiled-model checks for the eight locomotion task models and the arm3 URDF.
//
// Expected values are the published Gymnasium v4 models' (statistics, gears, control ranges,
// compiled masses, joint ranges, qpos0), for MuJoCo 2.2.2.
// The model directory is given by the compile definition GAIL_VR_MODEL_DIR (a string literal).
// No main(): the build links gtest_main.

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cmath>
#include <memory>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

#ifndef GAIL_VR_MODEL_DIR
#error "GAIL_VR_MODEL_DIR must be defined, e.g. -DGAIL_VR_MODEL_DIR='\"/path/to/models\"'"
#endif

namespace {

// ---------------------------------------------------------------- MuJoCo plumbing

std::vector<std::string>& warnings() {
  static std::vector<std::string> w;
  return w;
}

// MuJoCo's default error handler prints and exits (and may wait for input); throw instead.
void throwingErrorHandler(const char* msg) { throw std::runtime_error(std::string("MuJoCo error: ") + msg); }
void recordingWarningHandler(const char* msg) { warnings().emplace_back(msg); }

void installHandlers() {
  mju_user_error = throwingErrorHandler;
  mju_user_warning = recordingWarningHandler;
}

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

std::string modelPath(const std::string& file) { return std::string(GAIL_VR_MODEL_DIR) + "/" + file; }

// Loads a model; on failure returns null and puts the loader message in *error.
ModelPtr load(const std::string& file, std::string* error) {
  installHandlers();
  char err[1000] = "";
  ModelPtr m(mj_loadXML(modelPath(file).c_str(), nullptr, err, sizeof(err)));
  if (error) *error = err;
  return m;
}

double totalMass(const mjModel* m) {
  double s = 0;
  for (int i = 0; i < m->nbody; ++i) s += m->body_mass[i];
  return s;
}

int id(const mjModel* m, mjtObj type, const char* name) { return mj_name2id(m, type, name); }

::testing::AssertionResult relNear(double got, double expected, double rel) {
  const double tol = rel * std::max(std::fabs(expected), 1e-300);
  if (std::fabs(got - expected) <= tol) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "got " << got << ", expected " << expected << " (rel tol " << rel << ")";
}

constexpr double kDeg = M_PI / 180.0;

// ---------------------------------------------------------------- expected facts

struct BodyMass {
  const char* body;  // nullptr: use index
  int index;
  double mass;
};

struct ActuatorFact {
  const char* joint;  // joint the motor drives (order = action order)
  double gear;
  double lo, hi;
};

struct TaskFacts {
  const char* task;
  int nbody, njnt, nq, nv, nu;
  double timestep;
  int integrator;  // mjINT_EULER = 0, mjINT_RK4 = 1
  double total_mass;
  std::vector<double> qpos0;
  std::vector<BodyMass> bodies;
  std::vector<ActuatorFact> actuators;
};

// gtest prints a failing parameter with this instead of a byte dump
void PrintTo(const TaskFacts& f, std::ostream* os) { *os << f.task; }

std::vector<TaskFacts> allTasks() {
  return {
      {"half_cheetah",
       8,
       9,
       9,
       9,
       6,
       0.01,
       mjINT_EULER,
       14.0,
       {0, 0, 0, 0, 0, 0, 0, 0, 0},
       {{"torso", 0, 6.250209205}, {"bthigh", 0, 1.543514644}, {"bfoot", 0, 1.09539749}, {"ffoot", 0, 0.8845188285}},
       {{"bthigh", 120, -1, 1},
        {"bshin", 90, -1, 1},
        {"bfoot", 60, -1, 1},
        {"fthigh", 120, -1, 1},
        {"fshin", 60, -1, 1},
        {"ffoot", 30, -1, 1}}},
      {"hopper",
       5,
       6,
       6,
       6,
       3,
       0.002,
       mjINT_RK4,
       15.82001341,
       {0, 1.25, 0, 0, 0, 0},
       {{"torso", 0, 3.665191429}, {"thigh", 0, 4.057890511}, {"leg", 0, 2.781356696}, {"foot", 0, 5.31557477}},
       {{"thigh_joint", 200, -1, 1}, {"leg_joint", 200, -1, 1}, {"foot_joint", 200, -1, 1}}},
      {"walker2d",
       8,
       9,
       9,
       9,
       6,
       0.002,
       mjINT_RK4,
       23.67713663,
       {0, 1.25, 0, 0, 0, 0, 0, 0, 0},
       {{"torso", 0, 3.665191429},
        {"thigh", 0, 4.057890511},
        {"foot", 0, 3.166725395},
        {"leg_left", 0, 2.781356696},
        {"foot_left", 0, 3.166725395}},
       {{"thigh_joint", 100, -1, 1},
        {"leg_joint", 100, -1, 1},
        {"foot_joint", 100, -1, 1},
        {"thigh_left_joint", 100, -1, 1},
        {"leg_left_joint", 100, -1, 1},
        {"foot_left_joint", 100, -1, 1}}},
      {"ant",
       14,
       9,
       15,
       14,
       8,
       0.01,
       mjINT_RK4,
       0.9108800827,
       {0, 0, 0.75, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0},
       {{"torso", 0, 0.3272492347},
        {"front_left_leg", 0, 0.03915775373},
        {"aux_3", 0, 0.03915775373},
        {nullptr, 4, 0.06759220453},
        {nullptr, 13, 0.06759220453}},  // 4, 13: unnamed ankle bodies
       {{"hip_4", 150, -1, 1},
        {"ankle_4", 150, -1, 1},
        {"hip_1", 150, -1, 1},
        {"ankle_1", 150, -1, 1},
        {"hip_2", 150, -1, 1},
        {"ankle_2", 150, -1, 1},
        {"hip_3", 150, -1, 1},
        {"ankle_3", 150, -1, 1}}},
      {"swimmer",
       4,
       5,
       5,
       5,
       2,
       0.01,
       mjINT_RK4,
       106.8141502,
       {0, 0, 0, 0, 0},
       {{"torso", 0, 35.60471674}, {"mid", 0, 35.60471674}, {"back", 0, 35.60471674}},
       {{"motor1_rot", 150, -1, 1}, {"motor2_rot", 150, -1, 1}}},
      {"reacher",
       5,
       4,
       4,
       4,
       2,
       0.01,
       mjINT_RK4,
       0.07845185175,
       {0, 0, 0.1, -0.1},
       {{"body0", 0, 0.03560471674},
        {"body1", 0, 0.03560471674},
        {"fingertip", 0, 0.004188790205},
        {"target", 0, 0.003053628059}},
       {{"joint0", 200, -1, 1}, {"joint1", 200, -1, 1}}},
      {"inverted_pendulum",
       3,
       2,
       2,
       2,
       1,
       0.02,
       mjINT_RK4,
       15.49056715,
       {0, 0},
       {{"cart", 0, 10.47197551}, {"pole", 0, 5.018591641}},
       {{"slider", 100, -3, 3}}},
      {"inverted_double_pendulum",
       4,
       3,
       3,
       3,
       1,
       0.01,
       mjINT_RK4,
       18.86945268,
       {0, 0, 0},
       {{"cart", 0, 10.47197551}, {"pole", 0, 4.198738582}, {"pole2", 0, 4.198738582}},
       {{"slider", 500, -1, 1}}},
  };
}

// ---------------------------------------------------------------- parameterised checks

class TaskModel : public ::testing::TestWithParam<TaskFacts> {
protected:
  void SetUp() override {
    warnings().clear();
    std::string err;
    model_ = load(std::string(GetParam().task) + ".xml", &err);
    ASSERT_NE(model_, nullptr) << "failed to load " << GetParam().task << ".xml: " << err;
    EXPECT_TRUE(warnings().empty()) << "first warning: " << (warnings().empty() ? "" : warnings()[0]);
  }
  ModelPtr model_;
};

TEST_P(TaskModel, Sizes) {
  const TaskFacts& f = GetParam();
  const mjModel* m = model_.get();
  EXPECT_EQ(m->nbody, f.nbody);
  EXPECT_EQ(m->njnt, f.njnt);
  EXPECT_EQ(m->nq, f.nq);
  EXPECT_EQ(m->nv, f.nv);
  EXPECT_EQ(m->nu, f.nu);
}

TEST_P(TaskModel, Options) {
  const TaskFacts& f = GetParam();
  EXPECT_DOUBLE_EQ(model_->opt.timestep, f.timestep);
  EXPECT_EQ(model_->opt.integrator, f.integrator);
}

TEST_P(TaskModel, TotalMass) { EXPECT_TRUE(relNear(totalMass(model_.get()), GetParam().total_mass, 1e-6)); }

TEST_P(TaskModel, BodyMasses) {
  const mjModel* m = model_.get();
  for (const BodyMass& b : GetParam().bodies) {
    const int bid = b.body ? id(m, mjOBJ_BODY, b.body) : b.index;
    ASSERT_GE(bid, 0) << "missing body " << b.body;
    ASSERT_LT(bid, m->nbody);
    EXPECT_TRUE(relNear(m->body_mass[bid], b.mass, 1e-8)) << "body " << (b.body ? b.body : "#") << bid;
  }
}

TEST_P(TaskModel, Actuators) {
  const mjModel* m = model_.get();
  const auto& acts = GetParam().actuators;
  ASSERT_EQ(m->nu, static_cast<int>(acts.size()));
  for (int i = 0; i < m->nu; ++i) {
    SCOPED_TRACE("actuator " + std::to_string(i) + " on " + acts[i].joint);
    EXPECT_EQ(m->actuator_trntype[i], mjTRN_JOINT);
    EXPECT_EQ(m->actuator_trnid[2 * i], id(m, mjOBJ_JOINT, acts[i].joint));
    EXPECT_DOUBLE_EQ(m->actuator_gear[6 * i], acts[i].gear);
    for (int k = 1; k < 6; ++k) EXPECT_EQ(m->actuator_gear[6 * i + k], 0.0);
    EXPECT_EQ(m->actuator_ctrllimited[i], 1);
    EXPECT_DOUBLE_EQ(m->actuator_ctrlrange[2 * i], acts[i].lo);
    EXPECT_DOUBLE_EQ(m->actuator_ctrlrange[2 * i + 1], acts[i].hi);
    // plain motor: force = gear * ctrl
    EXPECT_EQ(m->actuator_dyntype[i], mjDYN_NONE);
    EXPECT_EQ(m->actuator_gaintype[i], mjGAIN_FIXED);
    EXPECT_EQ(m->actuator_biastype[i], mjBIAS_NONE);
    EXPECT_DOUBLE_EQ(m->actuator_gainprm[mjNGAIN * i], 1.0);
    EXPECT_EQ(m->actuator_forcelimited[i], 0);
  }
}

TEST_P(TaskModel, Qpos0) {
  const auto& q = GetParam().qpos0;
  ASSERT_EQ(model_->nq, static_cast<int>(q.size()));
  for (int i = 0; i < model_->nq; ++i) EXPECT_NEAR(model_->qpos0[i], q[i], 1e-12) << "qpos0[" << i << "]";
}

// Zero and random control for 2 s of simulated time: no warnings, finite state.
TEST_P(TaskModel, SimulatesWithoutWarnings) {
  const mjModel* m = model_.get();
  DataPtr d(mj_makeData(m));
  ASSERT_NE(d, nullptr);
  const int steps = static_cast<int>(std::lround(2.0 / m->opt.timestep));
  unsigned seed = 12345;
  for (int pass = 0; pass < 2; ++pass) {
    warnings().clear();
    mj_resetData(m, d.get());
    for (int t = 0; t < steps; ++t) {
      for (int k = 0; k < m->nu; ++k) {
        seed = seed * 1664525u + 1013904223u;  // LCG, uniform in [lo, hi]
        const double u = (seed >> 8) / double(1u << 24);
        const double lo = m->actuator_ctrlrange[2 * k], hi = m->actuator_ctrlrange[2 * k + 1];
        d->ctrl[k] = pass == 0 ? 0.0 : lo + (hi - lo) * u;
      }
      mj_step(m, d.get());
    }
    for (int i = 0; i < m->nq; ++i) ASSERT_TRUE(std::isfinite(d->qpos[i])) << "pass " << pass << " qpos[" << i << "]";
    for (int w = 0; w < mjNWARNING; ++w) EXPECT_EQ(d->warning[w].number, 0) << "pass " << pass << " warning " << w;
    EXPECT_TRUE(warnings().empty()) << "pass " << pass << ": " << (warnings().empty() ? "" : warnings()[0]);
  }
}

INSTANTIATE_TEST_SUITE_P(Gym, TaskModel, ::testing::ValuesIn(allTasks()),
                         [](const ::testing::TestParamInfo<TaskFacts>& info) { return std::string(info.param.task); });

// ---------------------------------------------------------------- model-specific facts

struct Loaded {
  explicit Loaded(const char* file) {
    std::string err;
    m = load(file, &err);
    if (!m) ADD_FAILURE() << "failed to load " << file << ": " << err;
  }
  ModelPtr m;
};

TEST(HopperModel, JointsAndContacts) {
  Loaded l("hopper.xml");
  const mjModel* m = l.m.get();
  ASSERT_NE(m, nullptr);
  const int rootz = id(m, mjOBJ_JOINT, "rootz");
  ASSERT_GE(rootz, 0);
  EXPECT_EQ(m->jnt_type[rootz], mjJNT_SLIDE);
  EXPECT_EQ(m->jnt_limited[rootz], 0);
  const int thigh = id(m, mjOBJ_JOINT, "thigh_joint");
  ASSERT_GE(thigh, 0);
  EXPECT_NEAR(m->jnt_range[2 * thigh], -150 * kDeg, 1e-12);
  EXPECT_NEAR(m->jnt_range[2 * thigh + 1], 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(m->jnt_axis[3 * thigh + 1], -1.0);
  EXPECT_DOUBLE_EQ(m->dof_damping[m->jnt_dofadr[thigh]], 1.0);
  EXPECT_DOUBLE_EQ(m->dof_armature[m->jnt_dofadr[thigh]], 1.0);
  const int foot = id(m, mjOBJ_JOINT, "foot_joint");
  ASSERT_GE(foot, 0);
  EXPECT_NEAR(m->jnt_range[2 * foot + 1], 45 * kDeg, 1e-12);
  const int foot_geom = id(m, mjOBJ_GEOM, "foot_geom");
  const int floor = id(m, mjOBJ_GEOM, "floor");
  ASSERT_GE(foot_geom, 0);
  ASSERT_GE(floor, 0);
  EXPECT_DOUBLE_EQ(m->geom_friction[3 * foot_geom], 2.0);
  EXPECT_DOUBLE_EQ(m->geom_friction[3 * floor], 1.0);
  EXPECT_EQ(m->geom_condim[foot_geom], 1);
  EXPECT_EQ(m->geom_condim[floor], 3);
  EXPECT_DOUBLE_EQ(m->geom_margin[floor], 0.001);
  EXPECT_DOUBLE_EQ(m->geom_solimp[5 * floor], 0.8);
  EXPECT_TRUE(relNear(m->body_inertia[3 * id(m, mjOBJ_BODY, "foot")], 0.1035230806, 1e-8));
}

// With zero control the hopper falls: its torso height qpos[1] ends well below the healthy 0.7.
TEST(HopperModel, FallsWithZeroControl) {
  Loaded l("hopper.xml");
  const mjModel* m = l.m.get();
  ASSERT_NE(m, nullptr);
  DataPtr d(mj_makeData(m));
  mj_resetData(m, d.get());
  for (int t = 0; t < 1000; ++t) mj_step(m, d.get());  // 2 s
  EXPECT_LT(d->qpos[1], 0.7);
  EXPECT_GT(d->qpos[1], 0.0);  // but still above the floor
}

TEST(HalfCheetahModel, JointsAndContacts) {
  Loaded l("half_cheetah.xml");
  const mjModel* m = l.m.get();
  ASSERT_NE(m, nullptr);
  const int bthigh = id(m, mjOBJ_JOINT, "bthigh");
  ASSERT_GE(bthigh, 0);
  EXPECT_DOUBLE_EQ(m->jnt_range[2 * bthigh], -0.52);
  EXPECT_DOUBLE_EQ(m->jnt_range[2 * bthigh + 1], 1.05);
  EXPECT_DOUBLE_EQ(m->jnt_stiffness[bthigh], 240.0);
  EXPECT_DOUBLE_EQ(m->dof_damping[m->jnt_dofadr[bthigh]], 6.0);
  EXPECT_DOUBLE_EQ(m->dof_armature[m->jnt_dofadr[bthigh]], 0.1);
  const int ffoot = id(m, mjOBJ_JOINT, "ffoot");
  ASSERT_GE(ffoot, 0);
  EXPECT_DOUBLE_EQ(m->jnt_stiffness[ffoot], 60.0);
  EXPECT_DOUBLE_EQ(m->dof_damping[m->jnt_dofadr[ffoot]], 1.5);
  const int rootx = id(m, mjOBJ_JOINT, "rootx");
  EXPECT_DOUBLE_EQ(m->jnt_stiffness[rootx], 0.0);
  EXPECT_DOUBLE_EQ(m->dof_armature[m->jnt_dofadr[rootx]], 0.0);
  const int floor = id(m, mjOBJ_GEOM, "floor");
  ASSERT_GE(floor, 0);
  EXPECT_DOUBLE_EQ(m->geom_friction[3 * floor], 0.4);
  EXPECT_DOUBLE_EQ(m->geom_solimp[5 * floor], 0.0);
  EXPECT_EQ(m->geom_conaffinity[id(m, mjOBJ_GEOM, "bfoot")], 0);
  EXPECT_TRUE(relNear(m->body_inertia[3 * id(m, mjOBJ_BODY, "torso")], 0.8971176881, 1e-8));
}

TEST(Walker2dModel, FootFrictionAsymmetry) {
  Loaded l("walker2d.xml");
  const mjModel* m = l.m.get();
  ASSERT_NE(m, nullptr);
  const int right = id(m, mjOBJ_GEOM, "foot_geom"), left = id(m, mjOBJ_GEOM, "foot_left_geom");
  ASSERT_GE(right, 0);
  ASSERT_GE(left, 0);
  EXPECT_DOUBLE_EQ(m->geom_friction[3 * right], 0.9);
  EXPECT_DOUBLE_EQ(m->geom_friction[3 * left], 1.9);
  EXPECT_DOUBLE_EQ(m->geom_friction[3 * left + 1], 0.1);
  const int leg = id(m, mjOBJ_JOINT, "leg_left_joint");
  ASSERT_GE(leg, 0);
  EXPECT_DOUBLE_EQ(m->dof_damping[m->jnt_dofadr[leg]], 0.1);
  EXPECT_DOUBLE_EQ(m->dof_armature[m->jnt_dofadr[leg]], 0.01);
  EXPECT_NEAR(m->jnt_range[2 * leg], -150 * kDeg, 1e-12);
}

TEST(AntModel, JointsAndContacts) {
  Loaded l("ant.xml");
  const mjModel* m = l.m.get();
  ASSERT_NE(m, nullptr);
  const int root = id(m, mjOBJ_JOINT, "root");
  ASSERT_EQ(root, 0);
  EXPECT_EQ(m->jnt_type[root], mjJNT_FREE);
  EXPECT_EQ(id(m, mjOBJ_BODY, "torso"), 1);
  struct {
    const char* name;
    double lo, hi, ax, ay;
  } ankles[] = {
      {"ankle_1", 30, 70, -1, 1}, {"ankle_2", -70, -30, 1, 1}, {"ankle_3", -70, -30, -1, 1}, {"ankle_4", 30, 70, 1, 1}};
  for (const auto& a : ankles) {
    const int j = id(m, mjOBJ_JOINT, a.name);
    ASSERT_GE(j, 0) << a.name;
    EXPECT_NEAR(m->jnt_range[2 * j], a.lo * kDeg, 1e-12) << a.name;
    EXPECT_NEAR(m->jnt_range[2 * j + 1], a.hi * kDeg, 1e-12) << a.name;
    EXPECT_NEAR(m->jnt_axis[3 * j], a.ax / std::sqrt(2.0), 1e-12) << a.name;
    EXPECT_NEAR(m->jnt_axis[3 * j + 1], a.ay / std::sqrt(2.0), 1e-12) << a.name;
  }
  const int hip = id(m, mjOBJ_JOINT, "hip_1");
  EXPECT_NEAR(m->jnt_range[2 * hip + 1], 30 * kDeg, 1e-12);
  const int floor = id(m, mjOBJ_GEOM, "floor"), torso = id(m, mjOBJ_GEOM, "torso_geom");
  ASSERT_GE(floor, 0);
  ASSERT_GE(torso, 0);
  EXPECT_DOUBLE_EQ(m->geom_friction[3 * floor + 1], 0.5);
  EXPECT_DOUBLE_EQ(m->geom_margin[floor], 0.01);
  EXPECT_EQ(m->geom_conaffinity[torso], 0);
  EXPECT_EQ(m->geom_conaffinity[floor], 1);
}

TEST(SwimmerModel, MediumAndNoContacts) {
  Loaded l("swimmer.xml");
  const mjModel* m = l.m.get();
  ASSERT_NE(m, nullptr);
  EXPECT_DOUBLE_EQ(m->opt.density, 4000.0);
  EXPECT_DOUBLE_EQ(m->opt.viscosity, 0.1);
  EXPECT_EQ(m->opt.collision, mjCOL_PAIR);
  EXPECT_EQ(m->npair, 0);
  for (int j = 0; j < m->njnt; ++j) EXPECT_DOUBLE_EQ(m->dof_armature[m->jnt_dofadr[j]], 0.1);
  const int motor1 = id(m, mjOBJ_JOINT, "motor1_rot");
  ASSERT_GE(motor1, 0);
  EXPECT_NEAR(m->jnt_range[2 * motor1 + 1], 100 * kDeg, 1e-12);
  EXPECT_TRUE(relNear(m->body_inertia[3 * id(m, mjOBJ_BODY, "mid")], 3.917566039, 1e-8));
}

TEST(ReacherModel, NamesAndTarget) {
  Loaded l("reacher.xml");
  const mjModel* m = l.m.get();
  ASSERT_NE(m, nullptr);
  EXPECT_GE(id(m, mjOBJ_BODY, "fingertip"), 0);
  EXPECT_GE(id(m, mjOBJ_BODY, "target"), 0);
  const int j0 = id(m, mjOBJ_JOINT, "joint0"), j1 = id(m, mjOBJ_JOINT, "joint1");
  const int tx = id(m, mjOBJ_JOINT, "target_x");
  ASSERT_GE(j0, 0);
  ASSERT_GE(j1, 0);
  ASSERT_GE(tx, 0);
  EXPECT_EQ(m->jnt_limited[j0], 0);
  EXPECT_DOUBLE_EQ(m->jnt_range[2 * j1 + 1], 3.0);
  EXPECT_DOUBLE_EQ(m->jnt_range[2 * tx + 1], 0.27);
  EXPECT_DOUBLE_EQ(m->dof_damping[m->jnt_dofadr[tx]], 0.0);
  EXPECT_DOUBLE_EQ(m->dof_armature[m->jnt_dofadr[tx]], 0.0);
  EXPECT_DOUBLE_EQ(m->dof_armature[m->jnt_dofadr[j0]], 1.0);
  // fingertip welded 0.11 beyond body1
  const int tip = id(m, mjOBJ_BODY, "fingertip");
  EXPECT_DOUBLE_EQ(m->body_pos[3 * tip], 0.11);
  for (int g = 0; g < m->ngeom; ++g) EXPECT_EQ(m->geom_contype[g], 0);
}

TEST(InvertedPendulumModel, Joints) {
  Loaded l("inverted_pendulum.xml");
  const mjModel* m = l.m.get();
  ASSERT_NE(m, nullptr);
  const int hinge = id(m, mjOBJ_JOINT, "hinge"), slider = id(m, mjOBJ_JOINT, "slider");
  ASSERT_GE(hinge, 0);
  ASSERT_GE(slider, 0);
  EXPECT_NEAR(m->jnt_range[2 * hinge + 1], 90 * kDeg, 1e-12);
  EXPECT_DOUBLE_EQ(m->jnt_range[2 * slider + 1], 1.0);
  EXPECT_DOUBLE_EQ(m->dof_damping[m->jnt_dofadr[hinge]], 1.0);
  EXPECT_TRUE(relNear(m->body_ipos[3 * id(m, mjOBJ_BODY, "pole")], 0.0005, 1e-8));
}

TEST(InvertedDoublePendulumModel, TipSiteAndGravity) {
  Loaded l("inverted_double_pendulum.xml");
  const mjModel* m = l.m.get();
  ASSERT_NE(m, nullptr);
  ASSERT_EQ(m->nsite, 1);
  EXPECT_EQ(id(m, mjOBJ_SITE, "tip"), 0);
  EXPECT_EQ(m->site_bodyid[0], id(m, mjOBJ_BODY, "pole2"));
  EXPECT_DOUBLE_EQ(m->site_pos[2], 0.6);
  EXPECT_DOUBLE_EQ(m->opt.gravity[0], 1e-5);
  const int slider = id(m, mjOBJ_JOINT, "slider"), hinge2 = id(m, mjOBJ_JOINT, "hinge2");
  EXPECT_DOUBLE_EQ(m->jnt_margin[slider], 0.01);
  EXPECT_EQ(m->jnt_limited[hinge2], 0);
  EXPECT_DOUBLE_EQ(m->dof_damping[m->jnt_dofadr[hinge2]], 0.05);
  // tip at world z 1.2 at qpos0
  DataPtr d(mj_makeData(m));
  mj_forward(m, d.get());
  EXPECT_NEAR(d->site_xpos[2], 1.2, 1e-12);
}

// ---------------------------------------------------------------- arm3 URDF

TEST(Arm3Urdf, LoadsWithLimits) {
  warnings().clear();
  Loaded l("urdf/arm3.urdf");
  const mjModel* m = l.m.get();
  ASSERT_NE(m, nullptr);
  EXPECT_TRUE(warnings().empty());
  EXPECT_EQ(m->njnt, 3);
  EXPECT_EQ(m->nq, 3);
  EXPECT_EQ(m->nu, 0);     // URDF carries no actuators; effort limits are for the controller
  EXPECT_EQ(m->nbody, 5);  // world + base_link (kept: fusestatic="false") + 3 links
  struct {
    const char* name;
    double lo, hi;
  } joints[] = {{"shoulder_yaw", -2.6, 2.6}, {"shoulder_pitch", -1.6, 1.6}, {"elbow", -2.4, 2.4}};
  for (const auto& j : joints) {
    const int jid = id(m, mjOBJ_JOINT, j.name);
    ASSERT_GE(jid, 0) << j.name;
    EXPECT_EQ(m->jnt_type[jid], mjJNT_HINGE) << j.name;
    EXPECT_EQ(m->jnt_limited[jid], 1) << j.name;
    EXPECT_DOUBLE_EQ(m->jnt_range[2 * jid], j.lo) << j.name;
    EXPECT_DOUBLE_EQ(m->jnt_range[2 * jid + 1], j.hi) << j.name;
  }
  EXPECT_TRUE(relNear(totalMass(m), 2.7, 1e-12));
  EXPECT_EQ(m->body_parentid[id(m, mjOBJ_BODY, "base_link")], 0);
  EXPECT_EQ(m->body_jntnum[id(m, mjOBJ_BODY, "base_link")], 0);  // fixed base
}

}  // namespace
