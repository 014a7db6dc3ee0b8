#pragma once
// Native-format transitions (gail_vr/Transition) assembled into validated episodes, one message
// at a time, under the rules of bag_reader.h. The file reader feeds it a bag's messages in
// bag-time order; demo_node's live mode feeds it the messages as they arrive. So both validate
// the same way, and live mode checks every message once, in memory.
#include <ros/time.h>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "gail_vr/demo/bag_reader.h"
#include "gail_vr/demo/demo_msgs.h"

namespace gail_vr {

// One episode as read: observations and actions flat, pair after pair.
struct AssembledEpisode {
  std::vector<double> obs, act;
  double ret = 0;  // the sum of the rewards; NaN for joint_state (no reward)
  bool ended = false, terminated = false;
  uint32_t last_step = 0;
  ros::Time last_stamp, last_time;  // header stamp and bag time of the last message
  int64_t last_index = -1;          // its index on the topic
};

// A dimension and where it was fixed, for "expected N (...)".
struct DemoDim {
  int value = 0;       // 0: the first message fixes it
  std::string origin;  // "BagReadOptions::obs_dim", "as in message 0", "as in a.bag"
};

class TransitionAssembler {
public:
  // source and topic name the input in errors ("a.bag", "live /expert/transition").
  TransitionAssembler(std::string source, std::string topic, DemoDim obs_dim, DemoDim act_dim);

  // Adds message `index` of the topic, at bag time t, to episode `key` (the file reader: the
  // message's episode number; live mode: the episode's arrival number). Returns whether it ended
  // the episode. Throws DemonstrationError naming the source, topic, index, episode and step: a
  // wrong size or a non-finite value, a first step other than 0, a step after the end, a gap in
  // the steps, a header stamp going backwards. A refused message is not kept.
  bool add(uint32_t key, const gail_vr::Transition& m, const ros::Time& t, int64_t index);
  // Forgets episode `key` (live mode: a rejected episode, or one that never ended).
  void drop(uint32_t key);
  // Removes and returns episode `key`.
  AssembledEpisode take(uint32_t key);
  // The episodes in key order, keys 0, 1, 2, ...; throws DemonstrationError for an episode that
  // never ended ("truncated bag") or a key missing ("episode numbers have a hole").
  std::vector<AssembledEpisode> wholeEpisodes() const;

  const DemoDim& obsDim() const { return obs_dim_; }
  const DemoDim& actDim() const { return act_dim_; }

private:
  std::string source_, topic_;
  DemoDim obs_dim_, act_dim_;
  std::map<uint32_t, AssembledEpisode> episodes_;
};

// joint_state-format input (sensor_msgs/JointState states, std_msgs/Float64MultiArray actions)
// assembled into episodes under the rules of bag_reader.h. Each message is checked as it is added
// (joint names as the first state's, sizes, finiteness, the action's layout); episodes() then
// pairs states and actions one to one in time order within pair_tolerance and cuts episodes at
// pauses longer than episode_gap. The file reader adds a bag's messages topic by topic;
// demo_node's live mode adds one episode's messages as they arrive (each topic in arrival order),
// so both validate the same way, in memory.
class JointStateAssembler {
public:
  // source names the input in errors ("a.bag", "live"); t is the message's bag (or arrival) time,
  // index its number on its topic. Each add throws DemonstrationError naming source, topic,
  // index and time; a refused message is not kept.
  JointStateAssembler(std::string source, std::string state_topic, std::string action_topic, DemoDim obs_dim,
                      DemoDim act_dim, double pair_tolerance, double episode_gap);
  void addState(const sensor_msgs::JointState& m, const ros::Time& t, int64_t index);
  void addAction(const std_msgs::Float64MultiArray& m, const ros::Time& t, int64_t index);
  // The episodes of every message added, in time order; throws DemonstrationError for a message
  // left unpaired or a header stamp going backwards within an episode.
  std::vector<AssembledEpisode> episodes() const;

  const DemoDim& obsDim() const { return obs_dim_; }
  const DemoDim& actDim() const { return act_dim_; }

private:
  struct Stamped {
    ros::Time time, stamp;  // bag time, header stamp (states only)
    int64_t index;
  };
  std::string source_, state_topic_, action_topic_;
  DemoDim obs_dim_, act_dim_;
  double pair_tolerance_, episode_gap_;
  std::vector<Stamped> states_, actions_;
  std::vector<double> positions_, action_values_;  // flat, one observation (action) after another
  std::vector<std::string> names_;
  bool with_velocity_ = false;  // as the first state: the observation is position, or position then velocity
};

// The demonstration set of whole episodes (in order) and its summary: returns, lengths, episode
// ends (native), dimensions and counts; the other summary fields as given in `summary`.
LoadedDemonstrations toDemonstrations(const std::vector<AssembledEpisode>& episodes, int obs_dim, int act_dim,
                                      DemonstrationSummary summary);

}  // namespace gail_vr
