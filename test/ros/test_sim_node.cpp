// rostest client of sim_node (test/ros/sim_node.test): the lock-step protocol is bitwise the
// in-process MujocoVecEnv (whole batches, and ranges pipelined through RosVecEnv), malformed batches are rejected
// without a state change, the visualization of env 0 matches the simulated state, /clock is monotonic across resets,
// diverging envs (an unstable model, node started by the test) are reported and reset exactly
// as in-process, and a bad parameter makes the node exit at start naming it.
//
// Compile definitions: GAIL_VR_MODEL_DIR (the source models), GAIL_VR_SIM_NODE (the sim_node
// binary, for the bad-configuration runs).
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/JointState.h>
#include <sys/wait.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>
#include <visualization_msgs/MarkerArray.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <memory>
#include <mutex>
#include <set>
#include <sstream>

#include "child_process.h"
#include "gail_vr/ros/ros_vec_env.h"
#include "gail_vr/ros/sim_conversions.h"
#include "gail_vr/sim/mujoco_vec_env.h"
#include "sim_client.h"

#ifndef GAIL_VR_MODEL_DIR
#error "GAIL_VR_MODEL_DIR must name the models directory"
#endif
#ifndef GAIL_VR_SIM_NODE
#error "GAIL_VR_SIM_NODE must name the sim_node binary"
#endif

using namespace gail_vr;

namespace {

std::unique_ptr<test::SimClient> g_sim;  // the node under test (~sim_ns), connected in main()
std::string g_sim_ns, g_clock_ns;
int g_steps = 120;
int g_action_seed = 4242;

SimConfig nodeConfig(const std::string& ns) { return test::nodeSimConfig(ns, GAIL_VR_MODEL_DIR); }

Eigen::MatrixXd randomActions(Rng& rng, int act_dim, int n) {
  Eigen::MatrixXd a(act_dim, n);
  for (int e = 0; e < n; ++e)
    for (int i = 0; i < act_dim; ++i) a(i, e) = rng.uniform(-1, 1);
  return a;
}

::testing::AssertionResult sameBits(const char* what, const std::vector<double>& msg, const Eigen::MatrixXd& ref) {
  if (msg.size() != size_t(ref.size()))
    return ::testing::AssertionFailure() << what << ": " << msg.size() << " values, expected " << ref.size();
  if (std::memcmp(msg.data(), ref.data(), sizeof(double) * msg.size()) != 0) {
    for (size_t k = 0; k < msg.size(); ++k)
      if (std::memcmp(&msg[k], ref.data() + k, sizeof(double)) != 0)
        return ::testing::AssertionFailure()
               << what << "[" << k << "] is " << msg[k] << ", in-process " << ref.data()[k];
  }
  return ::testing::AssertionSuccess();
}

// The reply of a stepped batch equals the in-process StepResult bit for bit.
::testing::AssertionResult sameStep(const gail_vr::StepBatch& r, const StepResult& ref) {
  if (r.error) return ::testing::AssertionFailure() << "error reply: " << r.error_message;
  for (auto res : {sameBits("obs", r.obs, ref.obs), sameBits("final_obs", r.final_obs, ref.final_obs),
                   sameBits("reward", r.reward, ref.reward)})
    if (!res) return res;
  if (std::vector<uint8_t>(r.terminated.begin(), r.terminated.end()) != ref.terminated)
    return ::testing::AssertionFailure() << "terminated differs";
  if (std::vector<uint8_t>(r.truncated.begin(), r.truncated.end()) != ref.truncated)
    return ::testing::AssertionFailure() << "truncated differs";
  if (std::vector<int>(r.diverged.begin(), r.diverged.end()) != ref.diverged)
    return ::testing::AssertionFailure() << "diverged differs";
  return ::testing::AssertionSuccess();
}

// Resets the node with the configured seed (reseed: a fresh stream, whatever ran before) and a
// fresh in-process twin; checks the reset observations agree.
void resetBoth(test::SimClient& sim, MujocoVecEnv& local, uint64_t seed) {
  Eigen::MatrixXd obs;
  local.reset(obs);
  gail_vr::StepBatch r;
  ASSERT_TRUE(sim.reset(r, true, seed));
  EXPECT_FALSE(r.error);
  EXPECT_EQ(r.seq, 0u);
  EXPECT_TRUE(sameBits("reset obs", r.obs, obs));
}

gail_vr::ActionBatch actionMsg(const Eigen::MatrixXd& a, uint64_t seq) {
  gail_vr::ActionBatch m;
  actionsToMsg(a, 0, seq, 0, m);  // session 0: SimClient::exchange fills in its own
  return m;
}

// Runs a command, returns its exit status (-1 if it did not exit normally) and its output.
int runCommand(const std::string& cmd, std::string& output) {
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return -1;
  char buf[512];
  while (std::fgets(buf, sizeof buf, p)) output += buf;
  const int status = pclose(p);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

TEST(SimNode, TaskInfo) {
  const SimConfig c = nodeConfig(g_sim_ns);
  gail_vr::GetTaskInfo::Response info;
  ASSERT_TRUE(g_sim->getTaskInfo(info));
  EXPECT_EQ(info.task, "hopper");
  EXPECT_EQ(info.obs_dim, 11u);
  EXPECT_EQ(info.act_dim, 3u);
  EXPECT_EQ(info.num_envs, uint32_t(c.num_envs));
  EXPECT_EQ(info.num_envs, 4u);
  EXPECT_EQ(info.max_episode_steps, uint32_t(c.max_episode_steps));
  EXPECT_NEAR(info.dt, 0.008, 1e-15);
  EXPECT_TRUE(info.can_terminate);  // hopper falls
  EXPECT_EQ(info.joint_names,
            (std::vector<std::string>{"rootx", "rootz", "rooty", "thigh_joint", "leg_joint", "foot_joint"}));
  EXPECT_EQ(info.body_names, (std::vector<std::string>{"world", "torso", "thigh", "leg", "foot"}));
  ASSERT_EQ(info.action_low.size(), 3u);
  ASSERT_EQ(info.action_high.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(info.action_low[size_t(i)], -1.0);
    EXPECT_EQ(info.action_high[size_t(i)], 1.0);
  }
  MujocoVecEnv local(c);  // the same numbers as the in-process twin
  EXPECT_EQ(info.dt, local.info().dt);
  EXPECT_EQ(info.model_path.substr(info.model_path.size() - 10), "hopper.xml");
}

TEST(SimNode, LockStepIsBitwiseTheInProcessEnv) {
  const SimConfig c = nodeConfig(g_sim_ns);
  MujocoVecEnv local(c);
  ASSERT_NO_FATAL_FAILURE(resetBoth(*g_sim, local, c.seed));
  Rng rng{uint64_t(g_action_seed)};
  StepResult ref;
  int ended = 0, terminated = 0;
  for (int t = 1; t <= g_steps; ++t) {
    const Eigen::MatrixXd a = randomActions(rng, local.actDim(), local.numEnvs());
    local.step(a, ref);
    gail_vr::StepBatch::ConstPtr r = g_sim->exchange(actionMsg(a, uint64_t(t)));
    ASSERT_TRUE(r) << "no StepResult for seq " << t;
    ASSERT_EQ(r->seq, uint64_t(t));
    ASSERT_EQ(r->num_envs, 4u);
    ASSERT_EQ(r->obs_dim, 11u);
    ASSERT_TRUE(sameStep(*r, ref)) << "at seq " << t;
    for (int e = 0; e < local.numEnvs(); ++e) {
      ended += ref.terminated[size_t(e)] || ref.truncated[size_t(e)];
      terminated += ref.terminated[size_t(e)];
    }
  }
  // 4 envs x 120 steps with episodes of at most 50 steps: at least 8 episode ends, so the
  // auto-reset path (final_obs != obs) was compared too.
  EXPECT_GE(ended, 8);
  RecordProperty("episodes_ended", ended);
  RecordProperty("episodes_terminated", terminated);
}

TEST(SimNode, MalformedBatchesAreRejectedWithoutStateChange) {
  const SimConfig c = nodeConfig(g_sim_ns);
  MujocoVecEnv local(c);
  ASSERT_NO_FATAL_FAILURE(resetBoth(*g_sim, local, c.seed));
  Rng rng(uint64_t(g_action_seed) + 1);
  StepResult ref;
  uint64_t seq = 0;
  auto good = [&] {
    const Eigen::MatrixXd a = randomActions(rng, local.actDim(), local.numEnvs());
    local.step(a, ref);
    ++seq;
    gail_vr::StepBatch::ConstPtr r = g_sim->exchange(actionMsg(a, seq));
    ASSERT_TRUE(r) << "no StepResult for seq " << seq;
    ASSERT_TRUE(sameStep(*r, ref)) << "at seq " << seq;
  };
  for (int k = 0; k < 3; ++k) ASSERT_NO_FATAL_FAILURE(good());

  struct Bad {
    const char* what;
    gail_vr::ActionBatch msg;
    std::vector<std::string> expect;  // substrings of error_message
  };
  std::vector<Bad> bad;
  const Eigen::MatrixXd ok = randomActions(rng, local.actDim(), local.numEnvs());
  const uint64_t next = seq + 1;
  {
    Bad b{"wrong act_dim", actionMsg(Eigen::MatrixXd::Zero(2, 4), next), {"act_dim is 2, expected 3"}};
    bad.push_back(b);
  }
  {
    Bad b{"envs beyond the node", actionMsg(Eigen::MatrixXd::Zero(3, 3), next), {"[2, 5)", "simulator's 4 envs"}};
    b.msg.first_env = 2;
    bad.push_back(b);
  }
  {
    Bad b{"no envs", actionMsg(Eigen::MatrixXd::Zero(3, 0), next), {"[0, 0)", "non-empty"}};
    bad.push_back(b);
  }
  {
    Bad b{"short array", actionMsg(ok, next), {"actions has 11 values", "12"}};
    b.msg.actions.pop_back();
    bad.push_back(b);
  }
  {
    Bad b{"long array", actionMsg(ok, next), {"actions has 13 values"}};
    b.msg.actions.push_back(0.0);
    bad.push_back(b);
  }
  {
    Bad b{"NaN", actionMsg(ok, next), {"env 2, component 1", "nan"}};
    b.msg.actions[2 * 3 + 1] = std::nan("");
    bad.push_back(b);
  }
  {
    Bad b{"+Inf", actionMsg(ok, next), {"env 0, component 2", "inf"}};
    b.msg.actions[2] = INFINITY;
    bad.push_back(b);
  }
  {
    Bad b{"-Inf", actionMsg(ok, next), {"env 3, component 0", "-inf"}};
    b.msg.actions[3 * 3] = -INFINITY;
    bad.push_back(b);
  }
  bad.push_back(Bad{"stale seq", actionMsg(ok, next - 1), {"seq 3", "stale", "expected 4"}});
  {
    Bad b{"another session", actionMsg(ok, next), {"is not the simulator's current one", "call ~reset"}};
    b.msg.session = g_sim->session() + 1;
    bad.push_back(b);
  }
  bad.push_back(Bad{"seq 0", actionMsg(ok, 0), {"seq 0", "stale"}});
  bad.push_back(Bad{"skipped seq", actionMsg(ok, next + 5), {"seq 9", "skips ahead", "expected 4"}});

  for (const Bad& b : bad) {
    gail_vr::StepBatch::ConstPtr r = g_sim->exchange(b.msg);
    ASSERT_TRUE(r) << b.what << ": no reply (the node must answer a malformed batch)";
    EXPECT_TRUE(r->error) << b.what;
    EXPECT_EQ(r->seq, b.msg.seq) << b.what;
    EXPECT_EQ(r->session, b.msg.session ? b.msg.session : g_sim->session()) << b.what << ": the reply is the sender's";
    EXPECT_EQ(r->first_env, b.msg.first_env) << b.what << ": the reply names the batch's envs";
    for (const std::string& s : b.expect)
      EXPECT_NE(r->error_message.find(s), std::string::npos)
          << b.what << ": '" << r->error_message << "' lacks '" << s << "'";
    EXPECT_TRUE(r->obs.empty() && r->reward.empty() && r->final_obs.empty())
        << b.what << ": an error reply carries no state";
  }
  // Nothing was stepped: the next good batches are exactly the in-process ones.
  for (int k = 0; k < 3; ++k) ASSERT_NO_FATAL_FAILURE(good());
  EXPECT_EQ(seq, 6u);
}

// The trainer's pipelined stepping through RosVecEnv: two ranges in flight at once (finished in
// either order) give bitwise the in-process results of the same ranges.
// A second client's reset starts a new session: the first client's next batch, with the seq the
// node expects, is refused by name (it would otherwise step envs the other client now owns), and
// the second client's reply never reaches the first (other session).
TEST(SimNode, AnotherClientsResetEndsTheSession) {
  ros::NodeHandle nh;
  test::SimClient other(nh, g_sim_ns);
  ASSERT_EQ(other.waitReady(20), "");
  gail_vr::StepBatch r0;
  ASSERT_TRUE(g_sim->reset(r0));
  const uint64_t first = g_sim->session();
  ASSERT_NE(first, 0u);
  const Eigen::MatrixXd a = Eigen::MatrixXd::Zero(3, 4);
  gail_vr::StepBatch::ConstPtr r = g_sim->exchange(actionMsg(a, 1));
  ASSERT_TRUE(r && !r->error);
  ASSERT_TRUE(other.reset(r0));
  EXPECT_NE(other.session(), first);
  r = g_sim->exchange(actionMsg(a, 2));
  ASSERT_TRUE(r);
  EXPECT_TRUE(r->error);
  EXPECT_EQ(r->session, first);
  EXPECT_NE(r->error_message.find("session " + std::to_string(first) + " is not the simulator's current one"),
            std::string::npos)
      << r->error_message;
  r = other.exchange(actionMsg(a, 1));
  ASSERT_TRUE(r);
  EXPECT_FALSE(r->error) << r->error_message;
  EXPECT_EQ(r->session, other.session());
}

TEST(SimNode, PipelinedRangesAreBitwiseTheInProcessEnv) {
  const SimConfig c = nodeConfig(g_sim_ns);
  MujocoVecEnv local(c);
  ASSERT_NO_FATAL_FAILURE(resetBoth(*g_sim, local, c.seed));
  RosVecEnvConfig rc;
  rc.sim_namespaces = {g_sim_ns};
  RosVecEnv remote(ros::NodeHandle(), rc);
  Eigen::MatrixXd obs_remote, obs_local;
  remote.reset(obs_remote);
  local.reset(obs_local);
  ASSERT_TRUE(
      sameBits("reset obs", std::vector<double>(obs_remote.data(), obs_remote.data() + obs_remote.size()), obs_local));

  auto same = [](const StepResult& a, const StepResult& b) {
    return a.obs.size() == b.obs.size() &&
           std::memcmp(a.obs.data(), b.obs.data(), sizeof(double) * a.obs.size()) == 0 &&
           std::memcmp(a.final_obs.data(), b.final_obs.data(), sizeof(double) * a.obs.size()) == 0 &&
           std::memcmp(a.reward.data(), b.reward.data(), sizeof(double) * a.reward.size()) == 0 &&
           a.terminated == b.terminated && a.truncated == b.truncated && a.diverged == b.diverged;
  };
  Rng rng(uint64_t(g_action_seed) + 2);
  StepResult got0, got1, ref0, ref1;
  int ended = 0;
  for (int t = 1; t <= 60; ++t) {
    const Eigen::MatrixXd a = randomActions(rng, local.actDim(), local.numEnvs());
    remote.startStep(0, a.leftCols(1));
    remote.startStep(1, a.rightCols(3));
    if (t == 1) {
      EXPECT_THROW(remote.startStep(3, a.rightCols(1)), std::logic_error) << "env 3 is in flight";
      EXPECT_THROW(remote.startStep(4, a.rightCols(1)), std::invalid_argument) << "there is no env 4";
    }
    local.stepRange(0, a.leftCols(1), ref0);
    local.stepRange(1, a.rightCols(3), ref1);
    if (t % 2) {
      remote.finishStep(1, got1);
      remote.finishStep(0, got0);
    } else {
      remote.finishStep(0, got0);
      remote.finishStep(1, got1);
    }
    ASSERT_TRUE(same(got0, ref0)) << "envs [0, 1) at step " << t;
    ASSERT_TRUE(same(got1, ref1)) << "envs [1, 4) at step " << t;
    for (uint8_t e : ref1.terminated) ended += e;
    for (uint8_t e : ref1.truncated) ended += e;
  }
  EXPECT_GE(ended, 3) << "the auto-reset path was compared too";
  EXPECT_THROW(remote.finishStep(0, got0), std::logic_error) << "nothing is in flight";
}

// No client steps: env 0's joint states still come, at ~idle_rate (10 Hz), so that rviz and
// `rostopic echo -n 1 /joint_states` see the robot at rest. Then a burst of steps as fast as
// the round trip allows is shown at most max_rate (30 Hz) times a second, and its last state
// does arrive.
TEST(SimNode, RobotAtRestIsShownAndStepsAreRateLimited) {
  ros::NodeHandle nh;
  std::mutex mu;
  std::vector<sensor_msgs::JointState::ConstPtr> got;
  ros::Subscriber js =
      nh.subscribe<sensor_msgs::JointState>("/joint_states", 1000, [&](const sensor_msgs::JointState::ConstPtr& m) {
        std::lock_guard<std::mutex> l(mu);
        got.push_back(m);
      });
  const ros::WallTime connect_end = ros::WallTime::now() + ros::WallDuration(10);
  while (js.getNumPublishers() == 0 && ros::WallTime::now() < connect_end) ros::WallDuration(0.01).sleep();
  ASSERT_GT(js.getNumPublishers(), 0u);
  ros::WallDuration(0.3).sleep();  // the connection settles
  auto count = [&] {
    std::lock_guard<std::mutex> l(mu);
    return got.size();
  };
  const size_t before_rest = count();
  ros::WallDuration(2.0).sleep();
  const size_t at_rest = count() - before_rest;
  EXPECT_GE(at_rest, 8u) << "2 s at rest";
  EXPECT_LE(at_rest, 25u) << "2 s at rest";

  const SimConfig c = nodeConfig(g_sim_ns);
  MujocoVecEnv local(c);
  ASSERT_NO_FATAL_FAILURE(resetBoth(*g_sim, local, c.seed));
  Rng rng(uint64_t(g_action_seed) + 3);
  StepResult ref;
  const size_t before_burst = count();
  const ros::WallTime start = ros::WallTime::now();
  for (int t = 1; t <= 400; ++t) {
    const Eigen::MatrixXd a = randomActions(rng, local.actDim(), local.numEnvs());
    local.step(a, ref);
    ASSERT_TRUE(g_sim->exchange(actionMsg(a, uint64_t(t))));
  }
  const double seconds = (ros::WallTime::now() - start).toSec();
  ros::WallDuration(0.2).sleep();
  const size_t shown = count() - before_burst;
  RecordProperty("burst_seconds", std::to_string(seconds));
  EXPECT_LE(double(shown), 30.0 * seconds + 3.0 + 0.2 * 10.0) << "400 steps in " << seconds << " s";
  std::lock_guard<std::mutex> l(mu);
  ASSERT_FALSE(got.empty());
  const mjModel* m = local.model().get();
  const mjData* d = local.env(0).data();
  for (int j = 0; j < 6; ++j)
    EXPECT_EQ(got.back()->position[size_t(j)], d->qpos[m->jnt_qposadr[j]]) << "the last state shown is the last step's";
}

TEST(SimNode, VisualizationOfEnv0) {
  ros::NodeHandle nh;
  std::mutex mu;
  sensor_msgs::JointState::ConstPtr joints;
  visualization_msgs::MarkerArray::ConstPtr markers;
  ros::Subscriber js =
      nh.subscribe<sensor_msgs::JointState>("/joint_states", 10, [&](const sensor_msgs::JointState::ConstPtr& m) {
        std::lock_guard<std::mutex> l(mu);
        joints = m;
      });
  ros::Subscriber ms = nh.subscribe<visualization_msgs::MarkerArray>(
      g_sim_ns + "/markers", 1, [&](const visualization_msgs::MarkerArray::ConstPtr& m) {
        std::lock_guard<std::mutex> l(mu);
        markers = m;
      });
  tf2_ros::Buffer tf_buffer;
  tf2_ros::TransformListener tf_listener(tf_buffer);
  const ros::WallTime connect_end = ros::WallTime::now() + ros::WallDuration(10);
  while (js.getNumPublishers() == 0 && ros::WallTime::now() < connect_end) ros::WallDuration(0.01).sleep();
  ASSERT_GT(js.getNumPublishers(), 0u) << "nobody publishes /joint_states";

  const SimConfig c = nodeConfig(g_sim_ns);
  MujocoVecEnv local(c);
  ASSERT_NO_FATAL_FAILURE(resetBoth(*g_sim, local, c.seed));
  Rng rng(uint64_t(g_action_seed) + 2);
  StepResult ref;
  for (int t = 1; t <= 10; ++t) {
    const Eigen::MatrixXd a = randomActions(rng, local.actDim(), local.numEnvs());
    local.step(a, ref);
    ASSERT_TRUE(g_sim->exchange(actionMsg(a, uint64_t(t))));
  }
  const mjModel* m = local.model().get();
  const mjData* d = local.env(0).data();

  // joint_states: the hopper's six hinge/slide joints; the latest one is the state after step 10.
  const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(10);
  bool matched = false;
  while (!matched && ros::WallTime::now() < end) {
    {
      std::lock_guard<std::mutex> l(mu);
      if (joints && joints->position.size() == 6) {
        matched = true;
        for (int j = 0; j < 6; ++j) matched &= joints->position[size_t(j)] == d->qpos[m->jnt_qposadr[j]];
      }
    }
    if (!matched) ros::WallDuration(0.01).sleep();
  }
  {
    std::lock_guard<std::mutex> l(mu);
    ASSERT_TRUE(joints) << "no /joint_states";
    EXPECT_EQ(joints->name,
              (std::vector<std::string>{"rootx", "rootz", "rooty", "thigh_joint", "leg_joint", "foot_joint"}));
    EXPECT_EQ(joints->velocity.size(), 6u);
    EXPECT_TRUE(matched) << "the latest /joint_states is not env 0's state after the last step";
  }

  // tf: world -> torso is (rootx, 0, rootz) of env 0 (the slides are anchored at the origin).
  geometry_msgs::TransformStamped torso;
  bool tf_matched = false;
  std::string tf_error;
  // Its own deadline: on a loaded machine the listener may need a while for its first message.
  const ros::WallTime tf_end = ros::WallTime::now() + ros::WallDuration(15);
  while (!tf_matched && ros::WallTime::now() < tf_end) {
    try {
      torso = tf_buffer.lookupTransform("world", "torso", ros::Time(0), ros::Duration(1.0));
      tf_matched = std::fabs(torso.transform.translation.x - d->qpos[0]) < 1e-9 &&
                   std::fabs(torso.transform.translation.z - d->qpos[1]) < 1e-9;
    } catch (const tf2::TransformException& e) {
      tf_error = e.what();
    }
    if (!tf_matched) ros::WallDuration(0.01).sleep();
  }
  EXPECT_TRUE(tf_matched || tf_error.empty()) << "world -> torso: " << tf_error;
  EXPECT_TRUE(tf_matched) << "world -> torso is (" << torso.transform.translation.x << ", "
                          << torso.transform.translation.z << "), env 0 has (" << d->qpos[0] << ", " << d->qpos[1]
                          << ")";
  EXPECT_NEAR(torso.transform.translation.y, 0.0, 1e-12);
  EXPECT_TRUE(tf_buffer.canTransform("world", "foot", ros::Time(0), ros::Duration(2.0))) << "no chain world -> foot";

  // markers: latched; 1 plane (CUBE) + 4 capsules x (cylinder + 2 spheres), frame-locked.
  while (ros::WallTime::now() < end) {
    {
      std::lock_guard<std::mutex> l(mu);
      if (markers) break;
    }
    ros::WallDuration(0.01).sleep();
  }
  std::lock_guard<std::mutex> l(mu);
  ASSERT_TRUE(markers) << "no " << g_sim_ns << "/markers";
  int planes = 0;
  for (int g = 0; g < m->ngeom; ++g) planes += m->geom_type[g] == mjGEOM_PLANE;
  std::set<int> ids;
  int added = 0;
  for (const visualization_msgs::Marker& mk : markers->markers) {
    if (mk.action != visualization_msgs::Marker::ADD) continue;
    ++added;
    EXPECT_TRUE(ids.insert(mk.id).second) << "duplicate marker id " << mk.id;
    EXPECT_TRUE(mk.frame_locked);
    EXPECT_TRUE(mk.header.frame_id == "world" || mk.header.frame_id == "torso" || mk.header.frame_id == "thigh" ||
                mk.header.frame_id == "leg" || mk.header.frame_id == "foot")
        << mk.header.frame_id;
  }
  EXPECT_GE(added, m->ngeom - planes);
  EXPECT_EQ(added, 13);
}

TEST(SimNode, ClockIsMonotonicAcrossResets) {
  ros::NodeHandle nh;
  std::mutex mu;
  std::vector<double> clock;
  ros::Subscriber cs = nh.subscribe<rosgraph_msgs::Clock>("/clock", 100, [&](const rosgraph_msgs::Clock::ConstPtr& m) {
    std::lock_guard<std::mutex> l(mu);
    clock.push_back(m->clock.toSec());
  });
  test::SimClient sim(nh, g_clock_ns);
  ASSERT_EQ(sim.waitReady(20), "");
  const ros::WallTime connect_end = ros::WallTime::now() + ros::WallDuration(10);
  while (cs.getNumPublishers() == 0 && ros::WallTime::now() < connect_end) ros::WallDuration(0.01).sleep();
  ASSERT_GT(cs.getNumPublishers(), 0u);
  gail_vr::GetTaskInfo::Response info;
  ASSERT_TRUE(sim.getTaskInfo(info));

  // ticks: node start 1, reset 2, steps 3..7, reset 8, steps 9..11.
  gail_vr::StepBatch r0;
  gail_vr::StepBatch::ConstPtr r;
  Rng rng(1);
  uint64_t seq = 0;
  for (int episode = 0; episode < 2; ++episode) {
    ASSERT_TRUE(sim.reset(r0));
    seq = 0;
    for (int t = 0; t < (episode == 0 ? 5 : 3); ++t) {
      r = sim.exchange(actionMsg(randomActions(rng, int(info.act_dim), int(info.num_envs)), ++seq));
      ASSERT_TRUE(r && !r->error);
    }
  }
  EXPECT_NEAR(r->header.stamp.toSec(), 11 * info.dt, 1e-9);
  const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(5);
  for (;;) {
    {
      std::lock_guard<std::mutex> l(mu);
      if ((!clock.empty() && std::fabs(clock.back() - 11 * info.dt) < 1e-9) || ros::WallTime::now() > end) break;
    }
    ros::WallDuration(0.01).sleep();
  }
  std::lock_guard<std::mutex> l(mu);
  ASSERT_GE(clock.size(), 2u);
  for (size_t k = 1; k < clock.size(); ++k) EXPECT_GT(clock[k], clock[k - 1]) << "at " << k;
  EXPECT_NEAR(clock.back(), 11 * info.dt, 1e-9);
}

TEST(SimNode, DivergingEnvsAreReportedAndResetLikeInProcess) {
  // hopper with a 0.5 s integrator step: MuJoCo flags bad accelerations within a few steps.
  std::ifstream in(std::string(GAIL_VR_MODEL_DIR) + "/hopper.xml");
  std::stringstream text;
  text << in.rdbuf();
  std::string xml = text.str();
  const std::string stable = "timestep=\"0.002\"";
  ASSERT_NE(xml.find(stable), std::string::npos);
  xml.replace(xml.find(stable), stable.size(), "timestep=\"0.5\"");
  const std::string path = "/tmp/gail_vr_test_unstable_hopper_" + std::to_string(getpid()) + ".xml";
  std::ofstream(path) << xml;

  SimConfig c;
  c.task = "hopper";
  c.model = path;
  c.num_envs = 2;
  c.seed = 3;
  MujocoVecEnv local(c);
  ros::NodeHandle nh;
  test::ChildProcess node({GAIL_VR_SIM_NODE, "__name:=sim_diverge", "_task:=hopper", "_model:=" + path, "_num_envs:=2",
                           "_seed:=3", "_visualize:=false"});
  test::SimClient sim(nh, "/sim_diverge");
  ASSERT_EQ(sim.waitReady(20), "");
  ASSERT_NO_FATAL_FAILURE(resetBoth(sim, local, c.seed));
  Rng rng(7);
  StepResult ref;
  size_t diverged = 0;
  for (int t = 1; t <= 60; ++t) {
    const Eigen::MatrixXd a = randomActions(rng, local.actDim(), local.numEnvs());
    local.step(a, ref);
    gail_vr::StepBatch::ConstPtr r = sim.exchange(actionMsg(a, uint64_t(t)));
    ASSERT_TRUE(r) << "no StepResult for seq " << t;
    ASSERT_TRUE(sameStep(*r, ref)) << "at seq " << t;  // includes the diverged list
    diverged += r->diverged.size();
  }
  EXPECT_GE(diverged, 3u) << "the unstable model should diverge repeatedly";
  EXPECT_EQ(int64_t(diverged), local.divergedCount());
  EXPECT_TRUE(node.running());
  std::remove(path.c_str());
}

// --help lists the table without a master; ~describe lists it as the node read it; both exit 0.
TEST(SimNode, HelpAndDescribeListEveryParameter) {
  std::string out;
  ASSERT_EQ(runCommand("timeout 20 " GAIL_VR_SIM_NODE " --help 2>&1 </dev/null", out), 0) << out;
  for (const char* name : {"~task ", "~num_envs ", "~actuators ", "~frame_prefix ", "~allow_unknown ", "~describe "})
    EXPECT_NE(out.find(name), std::string::npos) << name << " missing:\n" << out;
  EXPECT_NE(out.find("int, default 1, [1, 4096], plumbing"), std::string::npos) << out;
  ASSERT_EQ(
      runCommand("timeout 20 " GAIL_VR_SIM_NODE " __name:=described_sim _describe:=true _num_envs:=3 2>&1 </dev/null",
                 out),
      0)
      << out;
  EXPECT_NE(out.find("/described_sim parameters:"), std::string::npos) << out;
  EXPECT_NE(out.find("~num_envs"), std::string::npos) << out;
}

TEST(SimNode, BadParameterExitsAtStartNamingIt) {
  struct Case {
    std::string args, expect;
  };
  const std::vector<Case> cases = {
      {"_num_envs:=0", "~num_envs must be in [1, 4096], got 0"},
      {"_num_envs:=many", "~num_envs must be an integer"},
      {"_task:=nope", "~task must be one of"},
      {"_visualize_every:=0", "~visualize_every"},
      {"_seed:=-3", "~seed"},
      {"_model:=/nonexistent/robot.xml", "~model: cannot read '/nonexistent/robot.xml'"},
      {"_task:=urdf", "~model (the URDF file) is required"},
      {"_task:=hopper _default_effort:=3", "~default_effort and ~actuators apply to ~task 'urdf' only"},
      // The node's table: an unknown key at any depth is refused, naming it.
      {"_num_env:=4", "unknown parameter ~num_env (a typo?"},
      {"_actuators/elbow/gear:=2 _task:=hopper _nested/key:=1", "unknown parameter ~nested/key"},
      // The URDF loader's message, its package:// meshes resolved through the ROS package path.
      {"_task:=urdf _model:=" GAIL_VR_MODEL_DIR "/../test/urdf/gripper_arm.urdf",
       "joint 'elbow' has no positive effort limit: give it one in the URDF, or a default effort (sim_node "
       "~default_effort"},
  };
  int k = 0;
  for (const Case& c : cases) {
    std::string out;
    const std::string cmd =
        "timeout 20 " GAIL_VR_SIM_NODE " __name:=bad_sim_" + std::to_string(k++) + " " + c.args + " 2>&1 </dev/null";
    const int status = runCommand(cmd, out);
    EXPECT_EQ(status, 2) << cmd << "\n" << out;  // a bad parameter, as every node's
    EXPECT_NE(out.find(c.expect), std::string::npos) << cmd << ": output lacks '" << c.expect << "':\n" << out;
  }
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_sim_node");
  ros::NodeHandle nh, pnh("~");
  pnh.param<std::string>("sim_ns", g_sim_ns, "/sim");
  pnh.param<std::string>("clock_ns", g_clock_ns, "/sim_clock");
  pnh.param("steps", g_steps, 120);
  pnh.param("action_seed", g_action_seed, 4242);
  ros::AsyncSpinner spinner(1);  // the visualization and clock subscriptions
  spinner.start();
  g_sim = std::make_unique<test::SimClient>(nh, g_sim_ns);
  const std::string problem = g_sim->waitReady(30);
  if (!problem.empty()) {
    ADD_FAILURE() << problem;
    return 1;
  }
  const int result = RUN_ALL_TESTS();
  g_sim.reset();
  return result;
}
