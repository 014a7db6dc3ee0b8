#pragma once
// Writes demonstrations to a bag in one of the layouts of gail_vr/demo/bag_format.h.
//
//   DemonstrationWriter w("expert.bag", obs_dim, act_dim, options);
//   w.setSource("hopper", "data/experts/hopper.ck", true, seed);
//   for every env step: w.write(obs_before_step, action_sent, reward, terminated, truncated, sim_time);
//   w.close();  // writes /expert/info and renames <path>.partial to <path>
//
// The bag is written to "<path>.partial" and renamed on close(), so <path> is either a complete
// recording or absent. Destroyed without close() (an exception unwinding), the writer closes the
// partial bag and leaves it at "<path>.partial" for inspection; readers report its last, unfinished
// episode as a truncated bag.
#include <Eigen/Dense>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "gail_vr/demo/bag_format.h"

namespace rosbag {
class Bag;
}

namespace gail_vr {

struct DemonstrationWriterOptions {
  BagFormat format = BagFormat::kNative;
  BagCompression compression = BagCompression::kLz4;
  DemoTopics topics;
  // joint_state: with joint_names (a robot's layout), JointState.name = joint_names, position =
  // the first half of the observation, velocity = the second (obs_dim = 2 x joints); without,
  // name = observation_names (empty: "obs_0", "obs_1", ...) and position = the observation.
  std::vector<std::string> joint_names;
  std::vector<std::string> observation_names;
  double start_time = 1.0;   // [s] bag time of the first observation (must be > 0)
  double episode_gap = 1.0;  // [s] between the last step of an episode and the first of the next
};

class DemonstrationWriter {
public:
  // Opens "<path>.partial" for writing; throws DemonstrationError naming the file.
  DemonstrationWriter(const std::string& path, int obs_dim, int act_dim,
                      const DemonstrationWriterOptions& options = {});
  ~DemonstrationWriter();
  DemonstrationWriter(const DemonstrationWriter&) = delete;
  DemonstrationWriter& operator=(const DemonstrationWriter&) = delete;

  // What produced the data (goes into the info message).
  void setSource(const std::string& task, const std::string& policy, bool deterministic, uint64_t seed);

  // One env step of the current episode: the observation the action was chosen from (obs_dim),
  // the action sent (act_dim), the true reward, the end flags, and the env's simulated time of the
  // observation [s] (mjData::time, restarting at 0 each episode; must not decrease within one).
  // A step with terminated or truncated ends the episode; the next write starts a new one.
  // Throws DemonstrationError (nothing written) on a wrong size, a non-finite value or time
  // going backwards.
  void write(const Eigen::Ref<const Eigen::VectorXd>& obs, const Eigen::Ref<const Eigen::VectorXd>& action,
             double reward, bool terminated, bool truncated, double sim_time);

  // Writes the info message (completed episodes only), closes the bag and renames it to the
  // final path. Idempotent.
  void close();

  int numEpisodes() const { return int(episode_returns_.size()); }  // completed episodes
  const std::vector<double>& episodeReturns() const { return episode_returns_; }
  const std::vector<uint32_t>& episodeLengths() const { return episode_lengths_; }
  int64_t numSteps() const { return num_steps_; }
  const std::string& path() const { return path_; }

private:
  std::string topicOfStep() const;
  std::string path_, partial_path_;
  int obs_dim_, act_dim_;
  DemonstrationWriterOptions options_;
  std::unique_ptr<rosbag::Bag> bag_;
  std::string task_, policy_;
  bool deterministic_ = true;
  uint64_t seed_ = 0;
  // Recording clock: stamp = episode_base_ + sim_time.
  double episode_base_;
  double last_stamp_ = 0, last_sim_time_ = 0;
  uint32_t episode_ = 0, step_ = 0;
  double running_return_ = 0;
  int64_t num_steps_ = 0;
  std::vector<double> episode_returns_;
  std::vector<uint32_t> episode_lengths_;
};

}  // namespace gail_vr
