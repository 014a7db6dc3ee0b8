#include "gail_vr/demo/bag_writer.h"

#include <sys/stat.h>

#include <rosbag/bag.h>

#include <boost/make_shared.hpp>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "gail_vr/demo/demo_msgs.h"
#include "gail_vr/demo/demonstration_error.h"

namespace gail_vr {

namespace {

rosbag::compression::CompressionType toRosbag(BagCompression c) {
  switch (c) {
    case BagCompression::kNone:
      return rosbag::compression::Uncompressed;
    case BagCompression::kLz4:
      return rosbag::compression::LZ4;
    case BagCompression::kBz2:
      return rosbag::compression::BZ2;
  }
  return rosbag::compression::LZ4;
}

// First non-finite component, or -1.
Eigen::Index firstNonFinite(const Eigen::Ref<const Eigen::VectorXd>& v) {
  for (Eigen::Index i = 0; i < v.size(); ++i)
    if (!std::isfinite(v[i])) return i;
  return -1;
}

}  // namespace

DemonstrationWriter::DemonstrationWriter(const std::string& path, int obs_dim, int act_dim,
                                         const DemonstrationWriterOptions& options)
    : path_(path),
      partial_path_(path + ".partial"),
      obs_dim_(obs_dim),
      act_dim_(act_dim),
      options_(options),
      episode_base_(options.start_time) {
  if (obs_dim <= 0 || act_dim <= 0)
    throw DemonstrationError(
        path, "", -1,
        "obs_dim and act_dim must be positive, got " + std::to_string(obs_dim) + " and " + std::to_string(act_dim));
  // Bag times below ros::TIME_MIN (0 s + 1 ns) are refused by rosbag and skipped by View.
  if (!(options.start_time > 0) || !std::isfinite(options.start_time))
    throw DemonstrationError(path, "", -1, "start_time must be > 0 s, got " + demoNumber(options.start_time));
  if (!(options.episode_gap > 0) || !std::isfinite(options.episode_gap))
    throw DemonstrationError(path, "", -1, "episode_gap must be > 0 s, got " + demoNumber(options.episode_gap));
  if (!options_.joint_names.empty()) {
    if (options_.format != BagFormat::kJointState || !options_.observation_names.empty() ||
        int(2 * options_.joint_names.size()) != obs_dim)
      throw DemonstrationError(path, options_.topics.joint_states, -1,
                               "joint_names (" + std::to_string(options_.joint_names.size()) +
                                   ") need the joint_state format, no observation_names and obs_dim = 2 x joints, "
                                   "got obs_dim " +
                                   std::to_string(obs_dim));
  } else if (options_.observation_names.empty()) {
    for (int i = 0; i < obs_dim; ++i) options_.observation_names.push_back("obs_" + std::to_string(i));
  } else if (int(options_.observation_names.size()) != obs_dim) {
    throw DemonstrationError(path, options_.topics.joint_states, -1,
                             "observation_names has " + std::to_string(options_.observation_names.size()) +
                                 " names, expected obs_dim = " + std::to_string(obs_dim));
  }
  // The final rename can only replace a file: a directory there would fail it after all the work.
  struct stat st;
  if (::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode))
    throw DemonstrationError(path, "", -1, "is a directory: name the bag file to write");
  bag_ = std::make_unique<rosbag::Bag>();
  try {
    bag_->open(partial_path_, rosbag::bagmode::Write);
    bag_->setCompression(toRosbag(options_.compression));
  } catch (const rosbag::BagException& e) {
    bag_.reset();
    throw DemonstrationError(partial_path_, "", -1, std::string("cannot open the bag for writing: ") + e.what());
  }
}

DemonstrationWriter::~DemonstrationWriter() {
  if (!bag_) return;
  try {
    bag_->close();  // leaves <path>.partial: see the header
  } catch (...) {
  }
}

void DemonstrationWriter::setSource(const std::string& task, const std::string& policy, bool deterministic,
                                    uint64_t seed) {
  task_ = task;
  policy_ = policy;
  deterministic_ = deterministic;
  seed_ = seed;
}

std::string DemonstrationWriter::topicOfStep() const {
  return options_.format == BagFormat::kNative ? options_.topics.transition : options_.topics.joint_states;
}

void DemonstrationWriter::write(const Eigen::Ref<const Eigen::VectorXd>& obs,
                                const Eigen::Ref<const Eigen::VectorXd>& action, double reward, bool terminated,
                                bool truncated, double sim_time) {
  const std::string topic = topicOfStep();
  auto fail = [&](const std::string& detail) {
    throw DemonstrationError(partial_path_, topic, num_steps_,
                             "episode " + std::to_string(episode_) + " step " + std::to_string(step_) + ": " + detail);
  };
  if (!bag_) fail("the writer is closed");
  if (obs.size() != obs_dim_)
    fail("observation has " + std::to_string(obs.size()) + " values, expected obs_dim = " + std::to_string(obs_dim_));
  if (action.size() != act_dim_)
    fail("action has " + std::to_string(action.size()) + " values, expected act_dim = " + std::to_string(act_dim_));
  if (const Eigen::Index i = firstNonFinite(obs); i >= 0)
    fail("observation[" + std::to_string(i) + "] is " + demoNumber(obs[i]) + ", expected a finite value");
  if (const Eigen::Index i = firstNonFinite(action); i >= 0)
    fail("action[" + std::to_string(i) + "] is " + demoNumber(action[i]) + ", expected a finite value");
  if (!std::isfinite(reward)) fail("reward is " + demoNumber(reward) + ", expected a finite value");
  if (!std::isfinite(sim_time) || sim_time < 0) fail("sim_time is " + demoNumber(sim_time) + ", expected >= 0");
  if (step_ > 0 && sim_time < last_sim_time_)
    fail("sim_time goes backwards: " + demoNumber(sim_time) + " s after " + demoNumber(last_sim_time_) + " s");

  const double stamp = episode_base_ + sim_time;
  const ros::Time t(stamp);
  try {
    if (options_.format == BagFormat::kNative) {
      gail_vr::Transition msg;
      msg.header.seq = uint32_t(num_steps_);
      msg.header.stamp = t;
      msg.episode = episode_;
      msg.step = step_;
      msg.observation.assign(obs.data(), obs.data() + obs.size());
      msg.action.assign(action.data(), action.data() + action.size());
      msg.reward = reward;
      msg.terminated = terminated;
      msg.truncated = truncated;
      bag_->write(options_.topics.transition, t, msg);
    } else {
      sensor_msgs::JointState state;
      state.header.seq = uint32_t(num_steps_);
      state.header.stamp = t;
      if (options_.joint_names.empty()) {
        state.name = options_.observation_names;
        state.position.assign(obs.data(), obs.data() + obs.size());
      } else {
        const Eigen::Index n = Eigen::Index(options_.joint_names.size());
        state.name = options_.joint_names;
        state.position.assign(obs.data(), obs.data() + n);
        state.velocity.assign(obs.data() + n, obs.data() + 2 * n);
      }
      std_msgs::Float64MultiArray act;
      act.layout.dim.resize(1);
      act.layout.dim[0].label = "action";
      act.layout.dim[0].size = uint32_t(act_dim_);
      act.layout.dim[0].stride = uint32_t(act_dim_);
      act.layout.data_offset = 0;
      act.data.assign(action.data(), action.data() + action.size());
      bag_->write(options_.topics.joint_states, t, state);
      bag_->write(options_.topics.action, t, act);
    }
  } catch (const rosbag::BagException& e) {
    fail(std::string("rosbag cannot write: ") + e.what());
  }

  last_stamp_ = stamp;
  last_sim_time_ = sim_time;
  running_return_ += reward;
  ++step_;
  ++num_steps_;
  if (terminated || truncated) {
    episode_returns_.push_back(running_return_);
    episode_lengths_.push_back(step_);
    episode_base_ = stamp + options_.episode_gap;
    ++episode_;
    step_ = 0;
    running_return_ = 0;
    last_sim_time_ = 0;
  }
}

void DemonstrationWriter::close() {
  if (!bag_) return;
  gail_vr::DemonstrationInfo info;
  info.task = task_;
  info.obs_dim = uint32_t(obs_dim_);
  info.act_dim = uint32_t(act_dim_);
  info.num_episodes = uint32_t(episode_returns_.size());
  info.episode_returns = episode_returns_;
  info.episode_lengths = episode_lengths_;
  info.policy = policy_;
  info.deterministic = deterministic_;
  info.seed = seed_;
  // Latched, so that `rosbag play` re-advertises it latched for late subscribers (demo_node live).
  auto header = boost::make_shared<ros::M_string>();
  (*header)["type"] = ros::message_traits::datatype(info);
  (*header)["md5sum"] = ros::message_traits::md5sum(info);
  (*header)["message_definition"] = ros::message_traits::definition(info);
  (*header)["callerid"] = "/gail_vr_demonstration_writer";
  (*header)["latching"] = "1";
  try {
    bag_->write(options_.topics.info, ros::Time(num_steps_ > 0 ? last_stamp_ : options_.start_time), info, header);
    bag_->close();
  } catch (const rosbag::BagException& e) {
    throw DemonstrationError(partial_path_, options_.topics.info, -1, std::string("rosbag cannot write: ") + e.what());
  }
  bag_.reset();
  if (std::rename(partial_path_.c_str(), path_.c_str()) != 0)
    throw DemonstrationError(path_, "", -1, "cannot rename " + partial_path_ + " to it: " + std::strerror(errno));
}

}  // namespace gail_vr
