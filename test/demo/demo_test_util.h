#pragma once
// Fixtures of the demonstration tests: a short hopper recording made with a real MuJoCo env,
// hand-made Transition streams to break in one way each, and small bag helpers.
#include <gtest/gtest.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>

#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "gail_vr/demo/bag_reader.h"
#include "gail_vr/demo/bag_writer.h"
#include "gail_vr/demo/demo_msgs.h"
#include "gail_vr/sim/mujoco_vec_env.h"

namespace gail_vr {
namespace demo_test {

// A file name unique to the running test, under gtest's temporary directory.
inline std::string tempPath(const std::string& suffix) {
  const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string name = std::string("gail_vr_demo_") + info->test_suite_name() + "_" + info->name() + "_" + suffix;
  for (char& c : name)
    if (c == '/') c = '_';
  return ::testing::TempDir() + name;
}

inline bool bitwiseEqual(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return a.rows() == b.rows() && a.cols() == b.cols() &&
         std::memcmp(a.data(), b.data(), sizeof(double) * size_t(a.size())) == 0;
}

struct RecordedEpisode {
  Eigen::MatrixXd obs, actions;  // (obs_dim x L), (act_dim x L)
  std::vector<double> rewards, times;
  bool terminated = false, truncated = false;
  double sum() const {
    double s = 0;
    for (double r : rewards) s += r;  // in step order, as the reader sums
    return s;
  }
};

// Whole hopper episodes (one env, max_episode_steps limit) under deterministic pseudo-random
// actions: episode k uses amplitude amplitudes[k] (small ones reach the time limit, large ones
// make the hopper fall).
inline std::vector<RecordedEpisode> recordHopper(const std::vector<double>& amplitudes, int max_episode_steps,
                                                 uint64_t seed = 7) {
  SimConfig c;
  c.task = "hopper";
  c.model_dir = GAIL_VR_MODEL_DIR;
  c.seed = seed;
  c.max_episode_steps = max_episode_steps;
  MujocoVecEnv env(c);
  Rng rng(seed + 100);
  Eigen::MatrixXd obs, action(env.actDim(), 1);
  StepResult step;
  env.reset(obs);
  std::vector<RecordedEpisode> out;
  for (double amplitude : amplitudes) {
    std::vector<Eigen::VectorXd> o, a;
    RecordedEpisode ep;
    for (;;) {
      for (int i = 0; i < env.actDim(); ++i) action(i, 0) = amplitude * rng.uniform(-1, 1);
      ep.times.push_back(env.env(0).data()->time);
      o.push_back(obs.col(0));
      a.push_back(action.col(0));
      env.step(action, step);
      ep.rewards.push_back(step.reward[0]);
      obs = step.obs;
      if (step.terminated[0] || step.truncated[0]) {
        ep.terminated = step.terminated[0];
        ep.truncated = step.truncated[0];
        break;
      }
    }
    ep.obs.resize(env.obsDim(), Eigen::Index(o.size()));
    ep.actions.resize(env.actDim(), Eigen::Index(a.size()));
    for (size_t t = 0; t < o.size(); ++t) {
      ep.obs.col(Eigen::Index(t)) = o[t];
      ep.actions.col(Eigen::Index(t)) = a[t];
    }
    out.push_back(std::move(ep));
  }
  return out;
}

inline void writeEpisodes(const std::vector<RecordedEpisode>& episodes, const std::string& path,
                          const DemonstrationWriterOptions& options) {
  DemonstrationWriter w(path, int(episodes[0].obs.rows()), int(episodes[0].actions.rows()), options);
  w.setSource("hopper", "scripted", true, 7);
  for (const RecordedEpisode& ep : episodes)
    for (Eigen::Index t = 0; t < ep.obs.cols(); ++t) {
      const bool last = t + 1 == ep.obs.cols();
      w.write(ep.obs.col(t), ep.actions.col(t), ep.rewards[size_t(t)], last && ep.terminated, last && ep.truncated,
              ep.times[size_t(t)]);
    }
  w.close();
}

// A well-formed native stream: `episodes` episodes of `steps` steps, dt 0.008 s, the last step
// truncated, values depending on (episode, step, component).
inline std::vector<gail_vr::Transition> goodTransitions(int episodes = 2, int steps = 5, int obs_dim = 4,
                                                        int act_dim = 2) {
  std::vector<gail_vr::Transition> out;
  double t = 1.0;
  for (int e = 0; e < episodes; ++e) {
    for (int s = 0; s < steps; ++s) {
      gail_vr::Transition m;
      m.header.stamp = ros::Time(t);
      m.episode = uint32_t(e);
      m.step = uint32_t(s);
      for (int i = 0; i < obs_dim; ++i) m.observation.push_back(e + 0.1 * s + 0.01 * i);
      for (int i = 0; i < act_dim; ++i) m.action.push_back(-0.5 + 0.1 * i + 0.01 * s);
      m.reward = 1.0 + 0.25 * s;
      m.truncated = s + 1 == steps;
      out.push_back(m);
      t += 0.008;
    }
    t += 1.0;
  }
  return out;
}

// Writes the messages with bag time = header.stamp (or the given times).
inline void writeTransitions(const std::string& path, const std::vector<gail_vr::Transition>& msgs,
                             const std::string& topic = "/expert/transition") {
  rosbag::Bag bag(path, rosbag::bagmode::Write);
  for (const gail_vr::Transition& m : msgs) bag.write(topic, m.header.stamp, m);
}

// A well-formed joint_state stream (no info message): `episodes` x `steps` pairs.
struct JointStateStream {
  std::vector<sensor_msgs::JointState> states;
  std::vector<std_msgs::Float64MultiArray> actions;
  std::vector<ros::Time> state_times, action_times;
};

inline JointStateStream goodJointStates(int episodes = 2, int steps = 5, int obs_dim = 3, int act_dim = 2) {
  JointStateStream s;
  double t = 1.0;
  for (int e = 0; e < episodes; ++e) {
    for (int k = 0; k < steps; ++k) {
      sensor_msgs::JointState js;
      js.header.stamp = ros::Time(t);
      for (int i = 0; i < obs_dim; ++i) {
        js.name.push_back("obs_" + std::to_string(i));
        js.position.push_back(e + 0.1 * k + 0.01 * i);
      }
      std_msgs::Float64MultiArray a;
      for (int i = 0; i < act_dim; ++i) a.data.push_back(0.2 * i - 0.01 * k);
      s.states.push_back(js);
      s.actions.push_back(a);
      s.state_times.push_back(ros::Time(t));
      s.action_times.push_back(ros::Time(t));
      t += 0.01;
    }
    t += 1.0;
  }
  return s;
}

inline void writeJointStates(const std::string& path, const JointStateStream& s) {
  rosbag::Bag bag(path, rosbag::bagmode::Write);
  for (size_t i = 0; i < s.states.size(); ++i) bag.write("/joint_states", s.state_times[i], s.states[i]);
  for (size_t i = 0; i < s.actions.size(); ++i) bag.write("/expert/action", s.action_times[i], s.actions[i]);
}

inline BagReadOptions nativeOptions(const std::string& path) {
  BagReadOptions o;
  o.bags = {path};
  return o;
}

inline BagReadOptions jointStateOptions(const std::string& path) {
  BagReadOptions o;
  o.bags = {path};
  o.format = BagFormat::kJointState;
  return o;
}

inline size_t fileSize(const std::string& path) {
  std::ifstream f(path, std::ios::binary | std::ios::ate);
  return f ? size_t(f.tellg()) : 0;
}

}  // namespace demo_test
}  // namespace gail_vr
