// Message conversions and the geom markers, without a ROS master (links gtest_main).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <set>

#include "gail_vr/ros/sim_conversions.h"
#include "gail_vr/ros/sim_visualizer.h"

#ifndef GAIL_VR_MODEL_DIR
#error "GAIL_VR_MODEL_DIR must name the models directory"
#endif

using namespace gail_vr;
using visualization_msgs::Marker;

namespace {

ModelPtr inlineModel(const std::string& xml) {
  char path[] = "/tmp/gail_vr_test_model_XXXXXX.xml";
  const int fd = mkstemps(path, 4);
  if (fd < 0) throw std::runtime_error("mkstemps failed");
  close(fd);
  std::ofstream(path) << xml;
  ModelPtr m = loadModel(path);
  std::remove(path);
  return m;
}

bool bitwiseEqual(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return a.rows() == b.rows() && a.cols() == b.cols() &&
         std::memcmp(a.data(), b.data(), sizeof(double) * size_t(a.size())) == 0;
}

}  // namespace

TEST(SimConversions, StepBatchRoundTripIsBitwise) {
  StepResult b;
  b.obs = Eigen::MatrixXd::Random(5, 3);
  b.final_obs = Eigen::MatrixXd::Random(5, 3);
  b.obs(2, 1) = -0.0;
  b.final_obs(4, 2) = 1e-310;  // a denormal survives
  b.reward = Eigen::VectorXd::Random(3);
  b.terminated = {0, 1, 0};
  b.truncated = {1, 0, 0};
  b.diverged = {0};
  gail_vr::StepBatch msg;
  stepBatchToMsg(b, 77, 42, 6, msg);
  EXPECT_EQ(msg.session, 77u);
  EXPECT_EQ(msg.seq, 42u);
  EXPECT_EQ(msg.first_env, 6u);
  EXPECT_FALSE(msg.error);
  EXPECT_EQ(msg.num_envs, 3u);
  EXPECT_EQ(msg.obs_dim, 5u);
  // env-major: env 1's observation is obs[5 .. 10)
  for (int i = 0; i < 5; ++i) EXPECT_EQ(msg.obs[size_t(5 + i)], b.obs(i, 1));
  StepResult back;
  ASSERT_EQ(stepBatchFromMsg(msg, 6, 3, 5, back), "");
  EXPECT_TRUE(bitwiseEqual(back.obs, b.obs));
  EXPECT_TRUE(bitwiseEqual(back.final_obs, b.final_obs));
  EXPECT_TRUE(bitwiseEqual(back.reward, b.reward));
  EXPECT_EQ(back.terminated, b.terminated);
  EXPECT_EQ(back.truncated, b.truncated);
  EXPECT_EQ(back.diverged, b.diverged);

  // A reply for another range or dimension is refused before anything is copied.
  const StepResult kept = back;
  EXPECT_EQ(stepBatchFromMsg(msg, 5, 3, 5, back),
            "StepResult seq 42 is for envs from 6 (3 envs, obs_dim 5), expected envs from 5 (3 envs, obs_dim 5)");
  EXPECT_NE(stepBatchFromMsg(msg, 6, 2, 5, back).find("expected envs from 6 (2 envs, obs_dim 5)"), std::string::npos);
  EXPECT_NE(stepBatchFromMsg(msg, 6, 3, 4, back).find("expected envs from 6 (3 envs, obs_dim 4)"), std::string::npos);
  EXPECT_TRUE(bitwiseEqual(back.obs, kept.obs));
  msg.reward.pop_back();
  EXPECT_NE(stepBatchFromMsg(msg, 6, 3, 5, back).find("reward has 2 values, expected 3"), std::string::npos);
  errorToMsg(78, 43, "act_dim is 2, expected 3", 2, 3, 5, msg);
  EXPECT_EQ(msg.session, 78u);
  EXPECT_TRUE(msg.error);
  EXPECT_EQ(msg.first_env, 2u);
  EXPECT_EQ(msg.num_envs, 3u);
  EXPECT_TRUE(msg.obs.empty());
  EXPECT_NE(stepBatchFromMsg(msg, 2, 3, 5, back).find("act_dim is 2"), std::string::npos);
}

TEST(SimConversions, ActionShapeIsChecked) {
  const Eigen::MatrixXd a = Eigen::MatrixXd::Random(3, 4);
  gail_vr::ActionBatch msg;
  actionsToMsg(a, 5, 7, 0, msg);
  EXPECT_EQ(msg.session, 5u);
  EXPECT_EQ(msg.seq, 7u);
  EXPECT_EQ(msg.first_env, 0u);
  EXPECT_EQ(msg.num_envs, 4u);
  EXPECT_EQ(msg.act_dim, 3u);
  Eigen::MatrixXd out;
  ASSERT_EQ(actionsFromMsg(msg, 4, 3, out), "");
  EXPECT_TRUE(bitwiseEqual(out, a));
  EXPECT_EQ(actionsFromMsg(msg, 5, 3, out), "") << "envs [0, 4) of a simulator of 5 envs";
  EXPECT_EQ(actionsFromMsg(msg, 3, 3, out),
            "envs [first_env, first_env + num_envs) = [0, 4) is not a non-empty range of the simulator's 3 envs");
  msg.first_env = 2;
  EXPECT_EQ(actionsFromMsg(msg, 6, 3, out), "");
  EXPECT_EQ(actionsFromMsg(msg, 5, 3, out),
            "envs [first_env, first_env + num_envs) = [2, 6) is not a non-empty range of the simulator's 5 envs");
  msg.first_env = 0xffffffffu;  // no wrap-around in the range check
  EXPECT_NE(actionsFromMsg(msg, 5, 3, out), "");
  msg.first_env = 0;
  EXPECT_EQ(actionsFromMsg(msg, 4, 2, out), "act_dim is 3, expected 2");
  msg.actions.pop_back();
  EXPECT_EQ(actionsFromMsg(msg, 4, 3, out), "actions has 11 values, expected num_envs x act_dim = 4 x 3 = 12");
  EXPECT_TRUE(bitwiseEqual(out, a)) << "a rejected batch leaves the output alone";
}

TEST(SimVisualizer, HopperMarkers) {
  const ModelPtr model = loadModel(std::string(GAIL_VR_MODEL_DIR) + "/hopper.xml");
  const mjModel* m = model.get();
  const std::vector<std::string> frames = bodyFrames(m, "");
  EXPECT_EQ(frames, (std::vector<std::string>{"world", "torso", "thigh", "leg", "foot"}));
  EXPECT_EQ(bodyFrames(m, "sim_1/").at(2), "sim_1/thigh");
  const visualization_msgs::MarkerArray a = geomMarkers(m, frames);
  ASSERT_EQ(a.markers.size(), 14u);  // DELETEALL + floor + 4 capsules x 3
  EXPECT_EQ(a.markers[0].action, Marker::DELETEALL);
  const Marker& floor = a.markers[1];
  EXPECT_EQ(floor.type, Marker::CUBE);
  EXPECT_EQ(floor.header.frame_id, "world");
  EXPECT_DOUBLE_EQ(floor.scale.x, 40.0);
  EXPECT_DOUBLE_EQ(floor.scale.z, 0.01);
  EXPECT_DOUBLE_EQ(floor.pose.position.z, -0.005);  // top face at z = 0
  // torso_geom: fromto (0 0 0.2) (0 0 -0.2), radius 0.05.
  const Marker& torso = a.markers[2];
  EXPECT_EQ(torso.type, Marker::CYLINDER);
  EXPECT_EQ(torso.header.frame_id, "torso");
  EXPECT_NEAR(torso.scale.x, 0.1, 1e-12);
  EXPECT_NEAR(torso.scale.z, 0.4, 1e-12);
  std::set<double> ends;
  for (int k = 3; k <= 4; ++k) {
    EXPECT_EQ(a.markers[size_t(k)].type, Marker::SPHERE);
    EXPECT_NEAR(a.markers[size_t(k)].scale.x, 0.1, 1e-12);
    EXPECT_NEAR(a.markers[size_t(k)].pose.position.x, 0.0, 1e-12);
    ends.insert(std::round(a.markers[size_t(k)].pose.position.z * 1e9) / 1e9);
  }
  EXPECT_EQ(ends, (std::set<double>{-0.2, 0.2}));
  // foot_geom: fromto (-0.26 0 0.1) (0.13 0 0.1): ends at x = -0.26 and 0.13.
  std::set<double> foot_ends;
  for (const Marker& mk : a.markers)
    if (mk.header.frame_id == "foot" && mk.type == Marker::SPHERE)
      foot_ends.insert(std::round(mk.pose.position.x * 1e9) / 1e9);
  EXPECT_EQ(foot_ends, (std::set<double>{-0.26, 0.13}));
  std::set<int> ids;
  for (size_t k = 1; k < a.markers.size(); ++k) {
    EXPECT_TRUE(ids.insert(a.markers[k].id).second);
    EXPECT_TRUE(a.markers[k].frame_locked);
  }
}

TEST(SimVisualizer, EveryShapeAndUnnamedBodies) {
  const ModelPtr model = inlineModel(R"(
<mujoco>
  <asset><mesh name="tet" vertex="0 0 0  1 0 0  0 1 0  0 0 1"/></asset>
  <worldbody>
    <geom type="plane" size="0 0 1"/>
    <body pos="0 0 1">
      <freejoint/>
      <geom type="box" size="0.1 0.2 0.3"/>
      <geom type="sphere" size="0.1" pos="0 0 0.5"/>
      <geom type="ellipsoid" size="0.1 0.2 0.3" pos="0 0 1"/>
      <geom type="cylinder" size="0.1 0.4" pos="0 0 1.5"/>
      <geom type="sphere" size="0.1" rgba="1 0 0 0"/>
      <body name="named" pos="1 0 0">
        <joint type="hinge"/>
        <geom type="mesh" mesh="tet"/>
      </body>
    </body>
  </worldbody>
</mujoco>)");
  const mjModel* m = model.get();
  const std::vector<std::string> frames = bodyFrames(m, "p/");
  EXPECT_EQ(frames, (std::vector<std::string>{"p/world", "p/body_1", "p/named"}));
  const visualization_msgs::MarkerArray a = geomMarkers(m, frames);
  ASSERT_EQ(a.markers.size(),
            7u);  // DELETEALL, plane, box, sphere, ellipsoid, cylinder, mesh (the invisible sphere is skipped)
  EXPECT_EQ(a.markers[1].type, Marker::CUBE);
  EXPECT_DOUBLE_EQ(a.markers[1].scale.x, 100.0);  // infinite plane drawn 50 m each way
  EXPECT_EQ(a.markers[2].type, Marker::CUBE);
  EXPECT_NEAR(a.markers[2].scale.y, 0.4, 1e-12);
  EXPECT_EQ(a.markers[3].type, Marker::SPHERE);
  EXPECT_NEAR(a.markers[3].scale.z, 0.2, 1e-12);
  EXPECT_EQ(a.markers[4].type, Marker::SPHERE);
  EXPECT_NEAR(a.markers[4].scale.z, 0.6, 1e-12);
  EXPECT_EQ(a.markers[5].type, Marker::CYLINDER);
  EXPECT_NEAR(a.markers[5].scale.z, 0.8, 1e-12);
  EXPECT_EQ(a.markers[6].type, Marker::TRIANGLE_LIST);
  EXPECT_EQ(a.markers[6].header.frame_id, "p/named");
  EXPECT_EQ(a.markers[6].points.size(), 12u);  // a tetrahedron: 4 faces
  EXPECT_EQ(a.markers[2].header.frame_id, "p/body_1");
}
