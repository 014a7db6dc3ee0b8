#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

#include "gail_vr/sim/mujoco_vec_env.h"
#include "gail_vr/sim/urdf_task.h"

using namespace gail_vr;

namespace {

SimConfig config(const std::string& task, int num_envs, int threads, uint64_t seed = 3) {
  SimConfig c;
  c.task = task;
  c.model_dir = GAIL_VR_MODEL_DIR;
  c.num_envs = num_envs;
  c.num_threads = threads;
  c.seed = seed;
  return c;
}

Eigen::MatrixXd randomActions(Rng& rng, int act, int n) {
  Eigen::MatrixXd a(act, n);
  for (int e = 0; e < n; ++e)
    for (int i = 0; i < act; ++i) a(i, e) = rng.uniform(-1, 1);
  return a;
}

bool bitwiseEqual(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), sizeof(double) * size_t(a.size())) == 0;
}

// Runs reset + K random steps and returns every observation, reward and end flag in one matrix.
// groups > 1: each step is taken as that many env ranges, all started before any is finished.
Eigen::MatrixXd trace(const SimConfig& c, int steps, int groups = 1) {
  MujocoVecEnv env(c);
  const int N = env.numEnvs();
  Rng rng(99);
  Eigen::MatrixXd obs;
  env.reset(obs);
  StepResult s;
  Eigen::MatrixXd out(env.obsDim() * 2 + 3, N * steps);
  auto first = [&](int g) { return N * g / groups; };
  for (int t = 0; t < steps; ++t) {
    const Eigen::MatrixXd a = randomActions(rng, env.actDim(), N);
    if (groups == 1) env.step(a, s);
    for (int g = 0; g < groups; ++g)
      if (groups > 1) env.startStep(first(g), a.middleCols(first(g), first(g + 1) - first(g)));
    for (int g = 0; g < groups; ++g) {
      if (groups > 1) env.finishStep(first(g), s);
      for (int j = 0; j < first(g + 1) - first(g); ++j) {
        auto col = out.col(t * N + first(g) + j);
        col.head(env.obsDim()) = s.obs.col(j);
        col.segment(env.obsDim(), env.obsDim()) = s.final_obs.col(j);
        col[2 * env.obsDim()] = s.reward[j];
        col[2 * env.obsDim() + 1] = s.terminated[size_t(j)];
        col[2 * env.obsDim() + 2] = s.truncated[size_t(j)];
      }
    }
  }
  return out;
}

TEST(MujocoVecEnv, SameSeedIsBitwiseEqualAndThreadCountDoesNotMatter) {
  for (const std::string task : {"hopper", "half_cheetah", "ant"}) {
    SimConfig c = config(task, 5, 1);
    c.max_episode_steps = 40;  // exercise auto-reset
    const Eigen::MatrixXd one = trace(c, 120);
    EXPECT_TRUE(bitwiseEqual(one, trace(c, 120))) << task;
    c.num_threads = 2;
    EXPECT_TRUE(bitwiseEqual(one, trace(c, 120))) << task << " with 2 threads";
    c.seed = 4;
    EXPECT_FALSE(bitwiseEqual(one, trace(c, 120))) << task << " seed must matter";
  }
}

TEST(MujocoVecEnv, SteppingInRangesEqualsSteppingTheWholeBatch) {
  SimConfig c = config("hopper", 5, 2);
  c.max_episode_steps = 30;
  const Eigen::MatrixXd whole = trace(c, 90);
  EXPECT_TRUE(bitwiseEqual(whole, trace(c, 90, 2)));
  EXPECT_TRUE(bitwiseEqual(whole, trace(c, 90, 5)));

  MujocoVecEnv env(c);
  Eigen::MatrixXd obs;
  env.reset(obs);
  StepResult s;
  env.startStep(1, Eigen::MatrixXd::Zero(3, 2));
  EXPECT_THROW(env.startStep(1, Eigen::MatrixXd::Zero(3, 2)), std::logic_error) << "envs 1, 2 are in flight";
  EXPECT_THROW(env.finishStep(0, s), std::logic_error) << "nothing from env 0 was started";
  env.finishStep(1, s);
  EXPECT_EQ(s.obs.cols(), 2);
}

TEST(MujocoVecEnv, AutoResetReturnsTheTrueFinalObservationAndTruncatesAtTheLimit) {
  SimConfig c = config("half_cheetah", 2, 1);
  c.max_episode_steps = 7;
  MujocoVecEnv env(c);
  c.max_episode_steps = 0;
  MujocoVecEnv unlimited(c);  // same seed: the same episode, without the time limit
  Eigen::MatrixXd obs;
  env.reset(obs);
  unlimited.reset(obs);
  StepResult s, u;
  const Eigen::MatrixXd act = Eigen::MatrixXd::Constant(6, 2, 0.5);
  for (int t = 0; t < 6; ++t) {
    env.step(act, s);
    EXPECT_FALSE(s.truncated[0] || s.terminated[0]);
    EXPECT_TRUE(bitwiseEqual(s.obs, s.final_obs));
  }
  for (int t = 0; t < 7; ++t) unlimited.step(act, u);
  env.step(act, s);
  EXPECT_EQ(s.truncated[0], 1);
  EXPECT_EQ(s.terminated[0], 0);
  EXPECT_EQ(env.env(0).episodeStep(), 0);                  // reset
  EXPECT_TRUE(bitwiseEqual(s.final_obs, u.obs));           // the true last observation of the episode
  EXPECT_FALSE(bitwiseEqual(s.obs.col(0), u.obs.col(0)));  // the next episode's first
}

TEST(MujocoVecEnv, HopperTerminatesWhenItFalls) {
  MujocoVecEnv env(config("hopper", 1, 1));
  Eigen::MatrixXd obs;
  env.reset(obs);
  StepResult s;
  int t = 0;
  for (; t < 1000; ++t) {
    env.step(Eigen::MatrixXd::Zero(3, 1), s);
    if (s.terminated[0]) break;
  }
  EXPECT_LT(t, 200);
  EXPECT_EQ(s.truncated[0], 0);
  // Unhealthy: height obs[0] <= 0.7 or |angle| obs[1] >= 0.2.
  EXPECT_TRUE(s.final_obs(0, 0) <= 0.7 || std::abs(s.final_obs(1, 0)) >= 0.2);
}

TEST(MujocoVecEnv, BadActionsAreRefusedWithTheirPlaceAndNothingIsStepped) {
  MujocoVecEnv env(config("hopper", 3, 1));
  Eigen::MatrixXd obs;
  env.reset(obs);
  StepResult s;
  const std::string before = env.saveState();
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(3, 3);
  a(1, 2) = std::nan("");
  try {
    env.step(a, s);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "action of env 2, component 1 is nan (must be finite)");
  }
  a(1, 2) = INFINITY;
  EXPECT_THROW(env.step(a, s), std::invalid_argument);
  try {
    env.step(Eigen::MatrixXd::Zero(2, 3), s);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "action batch is 2 x 3, expected 3 rows (act_dim), one column per env");
  }
  try {
    env.step(Eigen::MatrixXd::Zero(3, 2), s);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "step: actions are 3 x 2, expected act_dim x num_envs = 3 x 3");
  }
  try {
    env.stepRange(2, Eigen::MatrixXd::Zero(3, 2), s);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "action batch for envs [2, 4) is not a non-empty range of the 3 envs");
  }
  Eigen::MatrixXd b = Eigen::MatrixXd::Zero(3, 2);
  b(1, 1) = INFINITY;
  try {
    env.stepRange(1, b, s);  // env 2 is column 1 of this range
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "action of env 2, component 1 is inf (must be finite)");
  }
  EXPECT_EQ(env.saveState(), before);
}

TEST(MujocoVecEnv, DivergingSimulationResetsThatEnvAndIsCounted) {
  MujocoVecEnv env(config("hopper", 2, 1));
  Eigen::MatrixXd obs;
  env.reset(obs);
  StepResult s;
  env.env(1).data()->qvel[3] = 1e30;  // MuJoCo flags qvel beyond its limit as bad
  env.step(Eigen::MatrixXd::Zero(3, 2), s);
  ASSERT_EQ(s.diverged.size(), 1u);
  EXPECT_EQ(s.diverged[0], 1);
  EXPECT_EQ(env.divergedCount(), 1);
  EXPECT_EQ(s.truncated[1], 1);
  EXPECT_EQ(s.terminated[1], 0);
  EXPECT_EQ(s.reward[1], 0.0);
  EXPECT_TRUE(s.obs.allFinite());
  EXPECT_TRUE(s.final_obs.allFinite());
  EXPECT_EQ(s.truncated[0], 0);
  env.step(Eigen::MatrixXd::Zero(3, 2), s);
  EXPECT_TRUE(s.diverged.empty());
}

TEST(MujocoVecEnv, SaveAndLoadStateContinueBitwise) {
  SimConfig c = config("walker2d", 3, 2);
  MujocoVecEnv a(c), b(config("walker2d", 3, 1, 77));
  Eigen::MatrixXd obs;
  a.reset(obs);
  b.reset(obs);
  Rng rng(5);
  StepResult sa, sb;
  for (int t = 0; t < 30; ++t) a.step(randomActions(rng, 6, 3), sa);
  b.loadState(a.saveState());
  for (int t = 0; t < 30; ++t) {
    const Eigen::MatrixXd act = randomActions(rng, 6, 3);
    a.step(act, sa);
    b.step(act, sb);
    ASSERT_TRUE(bitwiseEqual(sa.obs, sb.obs)) << t;
    ASSERT_TRUE(bitwiseEqual(sa.reward, sb.reward)) << t;
  }
}

// reset_noise_scale multiplies the state's reset noise: hopper's observation (qpos[1:], qvel) is
// linear in it, so scale 2 moves every start twice as far from the noiseless one as scale 1, and 0
// starts every env there. Reacher's target is not the state's noise and stays where it was drawn.
TEST(MujocoVecEnv, ResetNoiseScaleMultipliesTheStateNoiseOnly) {
  auto starts = [](const std::string& task, double scale) {
    SimConfig c = config(task, 3, 1);
    c.reset_noise_scale = scale;
    MujocoVecEnv env(c);
    Eigen::MatrixXd obs;
    env.reset(obs);
    return obs;
  };
  const Eigen::MatrixXd none = starts("hopper", 0), one = starts("hopper", 1), two = starts("hopper", 2);
  EXPECT_TRUE(bitwiseEqual(one, starts("hopper", 1.0)));
  for (int e = 1; e < 3; ++e) EXPECT_TRUE(bitwiseEqual(none.col(e), none.col(0)));
  EXPECT_GT((one - none).cwiseAbs().maxCoeff(), 1e-4);
  EXPECT_LT((two - none - 2 * (one - none)).cwiseAbs().maxCoeff(), 1e-12);
  const Eigen::MatrixXd reacher_none = starts("reacher", 0), reacher_one = starts("reacher", 1);
  EXPECT_TRUE(bitwiseEqual(reacher_none.middleRows(4, 2), reacher_one.middleRows(4, 2)));
  EXPECT_GT((reacher_none.col(0).segment(4, 2) - reacher_none.col(1).segment(4, 2)).norm(), 1e-3);
  for (double bad : {-0.5, 101.0, std::nan("")}) {
    SimConfig c = config("hopper", 1, 1);
    c.reset_noise_scale = bad;
    try {
      MujocoVecEnv env(c);
      ADD_FAILURE() << bad << " accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("reset_noise_scale must be in [0, 100]"), std::string::npos) << e.what();
    }
  }
}

TEST(MujocoVecEnv, TaskInfoAndBadConfig) {
  MujocoVecEnv env(config("inverted_pendulum", 2, 1));
  EXPECT_EQ(env.info().obs_dim, 4);
  EXPECT_EQ(env.info().act_dim, 1);
  EXPECT_DOUBLE_EQ(env.info().action_high[0], 3.0);
  EXPECT_DOUBLE_EQ(env.info().action_low[0], -3.0);
  EXPECT_NEAR(env.info().dt, 0.04, 1e-15);
  EXPECT_EQ(env.info().max_episode_steps, 1000);
  SimConfig bad = config("hoper", 1, 1);
  try {
    MujocoVecEnv e(bad);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("unknown task 'hoper'"), std::string::npos);
  }
  bad = config("hopper", 0, 1);
  EXPECT_THROW(MujocoVecEnv e(bad), std::invalid_argument);
  bad = config("hopper", 1, 1);
  bad.model = "/nonexistent/hopper.xml";
  EXPECT_THROW(MujocoVecEnv e(bad), std::runtime_error);
}

TEST(UrdfTask, ArmLoadsWithTheFileJointNamesLimitsAndEffortMotors) {
  const std::string path = std::string(GAIL_VR_URDF_DIR) + "/arm3.urdf";
  const UrdfRobot robot = readUrdf(path);
  ASSERT_EQ(robot.joints.size(), 3u);
  const char* names[3] = {"shoulder_yaw", "shoulder_pitch", "elbow"};
  const double lower[3] = {-2.6, -1.6, -2.4}, effort[3] = {10, 8, 5};
  for (int j = 0; j < 3; ++j) {
    EXPECT_EQ(robot.joints[size_t(j)].name, names[j]);
    EXPECT_DOUBLE_EQ(robot.joints[size_t(j)].lower, lower[j]);
    EXPECT_DOUBLE_EQ(robot.joints[size_t(j)].upper, -lower[j]);
    EXPECT_DOUBLE_EQ(robot.joints[size_t(j)].effort, effort[j]);
  }
  SimConfig c;
  c.task = "urdf";
  c.model = path;
  c.num_envs = 2;
  MujocoVecEnv env(c);
  EXPECT_EQ(env.obsDim(), 6);
  EXPECT_EQ(env.actDim(), 3);
  for (int j = 0; j < 3; ++j) {
    EXPECT_EQ(env.info().joint_names[size_t(j)], names[j]);
    EXPECT_DOUBLE_EQ(env.info().action_high[j], effort[j]);
    EXPECT_DOUBLE_EQ(env.model()->jnt_range[2 * j], lower[j]);
  }
  Eigen::MatrixXd obs;
  env.reset(obs);
  StepResult s;
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(3, 2);
  a(2, 0) = 5.0;  // elbow torque moves env 0's elbow, not env 1's
  for (int t = 0; t < 20; ++t) env.step(a, s);
  EXPECT_GT(s.obs(2, 0), 1.0);            // the elbow swung (to its 2.4 rad limit)
  EXPECT_LT(std::abs(s.obs(2, 1)), 0.1);  // the unactuated arm barely moved
  EXPECT_EQ(s.reward[0], 0.0);
  EXPECT_THROW(readUrdf("/nonexistent.urdf"), std::runtime_error);
}

// ---------------------------------------------------------------- a real robot description
// test/urdf/gripper_arm.urdf: package:// STL meshes, a fixed joint, a continuous joint without an
// effort limit, a mimic joint.

std::string gripperArm() { return std::string(GAIL_VR_TEST_DIR) + "/urdf/gripper_arm.urdf"; }

UrdfOptions armOptions() {
  UrdfOptions o;
  o.package_path = [](const std::string& p) { return p == "gail_vr" ? std::string(GAIL_VR_SOURCE_DIR) : ""; };
  o.default_effort = 4;
  return o;
}

std::string urdfError(const std::string& path, const UrdfOptions& options) {
  try {
    UrdfRobot robot = readUrdf(path, options);
    compileUrdf(path, robot, options);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

// A directory of its own with a copy of the gripper arm's meshes/ and the arm's URDF with `from`
// replaced by `to` as robot.urdf (so that relative mesh paths have a meaning).
struct EditedArm {
  std::string dir, path;
  EditedArm(const std::string& from, const std::string& to) {
    char tmpl[] = "/tmp/gail_vr_urdf_test_XXXXXX";
    dir = mkdtemp(tmpl);
    std::stringstream text;
    text << std::ifstream(gripperArm()).rdbuf();
    std::string s = text.str();
    for (size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
      s.replace(at, from.size(), to);
    path = dir + "/robot.urdf";
    std::ofstream(path) << s;
    mkdir((dir + "/meshes").c_str(), 0755);
    for (const char* mesh : {"upper_arm.stl", "forearm.stl"})
      std::ofstream(dir + "/meshes/" + mesh, std::ios::binary)
          << std::ifstream(std::string(GAIL_VR_TEST_DIR) + "/urdf/meshes/" + mesh, std::ios::binary).rdbuf();
  }
  ~EditedArm() {
    for (const char* mesh : {"upper_arm.stl", "forearm.stl"}) std::remove((dir + "/meshes/" + mesh).c_str());
    rmdir((dir + "/meshes").c_str());
    std::remove(path.c_str());
    rmdir(dir.c_str());
  }
};

TEST(UrdfTask, RealDescriptionLoadsWithMeshesFixedMimicAndDefaultEffort) {
  SimConfig c;
  c.task = "urdf";
  c.model = gripperArm();
  c.urdf = armOptions();
  c.urdf.actuators["finger_left"] = {2.0, -1.0, 1.0};
  MujocoVecEnv env(c);
  const mjModel* m = env.model().get();
  EXPECT_EQ(m->njnt, 4);   // shoulder, elbow, finger_left, finger_right; wrist_mount merged away
  EXPECT_EQ(m->nmesh, 2);  // the two STL boxes, read through package://
  EXPECT_EQ(m->neq, 1);    // the mimic constraint
  EXPECT_EQ(env.info().joint_names, (std::vector<std::string>{"shoulder", "elbow", "finger_left", "finger_right"}));
  EXPECT_EQ(env.info().actuator_names, (std::vector<std::string>{"shoulder", "elbow", "finger_left"}));
  EXPECT_EQ(env.obsDim(), 8);
  EXPECT_EQ(env.info().observation_names[0], "shoulder/position");
  EXPECT_EQ(env.info().observation_names[7], "finger_right/velocity");
  const double low[3] = {-8, -4, -1}, high[3] = {8, 4, 1};  // URDF effort, default effort, ~actuators range
  for (int a = 0; a < 3; ++a) {
    EXPECT_DOUBLE_EQ(env.info().action_low[a], low[a]);
    EXPECT_DOUBLE_EQ(env.info().action_high[a], high[a]);
  }
  EXPECT_DOUBLE_EQ(m->actuator_gear[6 * 2], 2.0);
  ASSERT_EQ(env.info().warnings.size(), 1u);
  EXPECT_NE(env.info().warnings[0].find("joint 'elbow' has no effort limit: using the default effort 4"),
            std::string::npos);

  // The right finger follows the left one; the hanging arm swings with a shoulder torque.
  Eigen::MatrixXd obs;
  env.reset(obs);
  StepResult s;
  const Eigen::Vector3d a(3.0, 0.0, 0.5);
  for (int t = 0; t < 50; ++t) env.step(a, s);
  EXPECT_GT(s.obs(2, 0), 0.02);
  EXPECT_NEAR(s.obs(3, 0), s.obs(2, 0), 1e-3);
  EXPECT_GT(s.obs(0, 0), 0.3);
}

TEST(UrdfTask, UnusableDescriptionsAreRefusedNamingWhatAndWhere) {
  const std::string arm = gripperArm();
  UrdfOptions no_default = armOptions();
  no_default.default_effort = 0;
  EXPECT_NE(urdfError(arm, no_default).find("joint 'elbow' has no positive effort limit"), std::string::npos);

  UrdfOptions no_ros = armOptions();
  no_ros.package_path = nullptr;
  const std::string e1 = urdfError(arm, no_ros);
  EXPECT_NE(e1.find("collision mesh 'package://gail_vr/test/urdf/meshes/"), std::string::npos) << e1;
  EXPECT_NE(e1.find("needs the ROS package path"), std::string::npos) << e1;

  UrdfOptions elsewhere = armOptions();
  elsewhere.package_path = [](const std::string&) { return std::string(); };
  EXPECT_NE(urdfError(arm, elsewhere).find("names package 'gail_vr', which is not on the ROS package path"),
            std::string::npos);

  const EditedArm dae("meshes/forearm.stl", "meshes/forearm.dae");
  const std::string e2 = urdfError(dae.path, armOptions());
  EXPECT_NE(e2.find("link 'forearm': collision mesh 'package://gail_vr/test/urdf/meshes/forearm.dae' is COLLADA"),
            std::string::npos)
      << e2;
  EXPECT_NE(e2.find("convert it to STL"), std::string::npos) << e2;

  const EditedArm missing("package://gail_vr/test/urdf/meshes/forearm.stl", "meshes/nothing.stl");
  const std::string e3 = urdfError(missing.path, armOptions());
  EXPECT_NE(e3.find("collision mesh 'meshes/nothing.stl' resolves to '" + missing.dir +
                    "/meshes/nothing.stl', which cannot be read"),
            std::string::npos)
      << e3;

  // A relative path is the URDF's directory's; file:// and absolute paths are taken as they are.
  const EditedArm relative("package://gail_vr/test/urdf/meshes/", "meshes/");
  EXPECT_EQ(urdfError(relative.path, no_ros), "");
  const EditedArm file_uri("package://gail_vr/", "file://" + std::string(GAIL_VR_SOURCE_DIR) + "/");
  EXPECT_EQ(urdfError(file_uri.path, no_ros), "");

  UrdfOptions bad_act = armOptions();
  bad_act.actuators["finger_right"] = {};
  EXPECT_NE(urdfError(arm, bad_act).find("actuator options for 'finger_right', which is no actuated joint"),
            std::string::npos);
  bad_act.actuators = {{"wrist", {}}};
  EXPECT_NE(urdfError(arm, bad_act).find("'wrist'"), std::string::npos);

  const EditedArm floating("type=\"continuous\"", "type=\"floating\"");
  EXPECT_NE(urdfError(floating.path, armOptions()).find("joint 'elbow' is floating or planar"), std::string::npos);
  // Physically impossible values and names MuJoCo's model file cannot hold: refused naming the
  // user's URDF, never a temporary copy of it.
  struct Edit {
    std::string from, to, expect;
  };
  for (const Edit& e : std::vector<Edit>{
           {"<mass value=\"1.0\"/>", "<mass value=\"-1.0\"/>", "' has mass -1.000000, expected a finite value >= 0"},
           {"ixx=\"0.0077\"", "ixx=\"-0.0077\"", "' has a negative or non-finite principal inertia (ixx, iyy, izz)"},
           {"name=\"shoulder\"", "name=\"sh&quot;oulder\"", "joint 'sh\"oulder' has a character MuJoCo's model file"},
           {"lower=\"-2.5\" upper=\"2.5\"", "lower=\"2.5\" upper=\"-2.5\"",
            "joint 'shoulder' has lower limit 2.500000 above its upper limit -2.500000"},
           {"<mass value=\"1.0\"/>", "<mass value=\"0\"/>", "cannot load model '"}}) {
    const EditedArm edited(e.from, e.to);
    const std::string error = urdfError(edited.path, armOptions());
    EXPECT_NE(error.find(e.expect), std::string::npos) << e.to << ": " << error;
    EXPECT_NE(error.find(edited.path), std::string::npos) << e.to << ": " << error;
    std::string others = error;  // what the message names besides the user's URDF
    for (size_t at; (at = others.find(edited.path)) != std::string::npos;) others.erase(at, edited.path.size());
    EXPECT_EQ(others.find("/tmp/"), std::string::npos) << e.to << " names a temporary file: " << error;
  }
}

// Structure-aware fuzzing of a real URDF: 300 mutations of the gripper arm (an attribute's value
// replaced by an odd one, an element's line dropped). Each loads or ends in std::runtime_error
// naming the user's file; never a signal or another exception.
TEST(UrdfTask, FuzzedDescriptionsLoadOrAreRefused) {
  const EditedArm arm("package://gail_vr/test/urdf/meshes/", "meshes/");
  std::stringstream text;
  text << std::ifstream(arm.path).rdbuf();
  const std::string original = text.str();
  std::vector<size_t> values;  // where each attribute value starts (after =")
  for (size_t at = original.find("=\""); at != std::string::npos; at = original.find("=\"", at + 2))
    values.push_back(at + 2);
  ASSERT_GT(values.size(), 40u);
  const char* odd[] = {"nan",    "-1",   "1e308", "",        "abc",  "0",
                       "&quot;", "-inf", "1 2",   "0 0 0 0", "&lt;", "999999999999"};
  UrdfOptions no_ros = armOptions();
  no_ros.package_path = [](const std::string&) { return std::string(); };
  Rng rng(7);
  int loaded = 0, refused = 0;
  for (int trial = 0; trial < 300; ++trial) {
    std::string s = original;
    if (trial % 5 == 4) {  // drop a line
      const size_t start = s.find('\n', size_t(rng.uniform() * double(s.size() - 1)));
      const size_t end = start == std::string::npos ? start : s.find('\n', start + 1);
      if (end != std::string::npos) s.erase(start, end - start);
    } else {
      const size_t at = values[size_t(rng.uniform() * double(values.size())) % values.size()];
      s.replace(at, s.find('"', at) - at, odd[size_t(rng.uniform() * 12) % 12]);
    }
    std::ofstream(arm.path, std::ios::trunc) << s;
    const std::string error = urdfError(arm.path, no_ros);  // catches std::exception only
    if (error.empty()) {
      ++loaded;
    } else {
      ++refused;
      EXPECT_NE(error.find(arm.path), std::string::npos) << "trial " << trial << ": " << error;
    }
  }
  std::printf("fuzzed URDFs: %d refused, %d loaded\n", refused, loaded);
  EXPECT_EQ(loaded + refused, 300);
  EXPECT_GT(refused, 50);
  EXPECT_GT(loaded, 20);
}

}  // namespace
