#include "gail_vr/ros/demo_ros.h"

#include <std_msgs/String.h>

#include <cstdio>
#include <cstring>

#include "gail_vr/demo/conversions.h"
#include "gail_vr/demo/demonstration_error.h"
#include "gail_vr/demo/summary.h"
#include "gail_vr/ros/call_deadline.h"
#include "gail_vr/ros/msgs.h"
#include "gail_vr/ros/param_table.h"

namespace gail_vr {

namespace {
constexpr ParamRole L = ParamRole::Learning, P = ParamRole::Plumbing;

// The demo node's table; with pnh null it only declares (--help).
DemoNodeConfig readDemoTable(ParamTable& t) {
  DemoNodeConfig c;
  t.add("bags", c.read.bags, L, "the demonstration bags");
  t.addChoice("format", c.read.format, parseBagFormat, bagFormatName, "native | joint_state", L,
              "native: gail_vr/Transition; joint_state: sensor_msgs/JointState states and Float64MultiArray actions");
  t.addName("transition_topic", c.read.topics.transition, P, "native: the transitions' topic");
  t.addName("info_topic", c.read.topics.info, P, "the episodes' info topic");
  t.addName("joint_state_topic", c.read.topics.joint_states, P, "joint_state: the states' topic");
  t.addName("action_topic", c.read.topics.action, P, "joint_state: the actions' topic");
  t.add("pair_tolerance", c.read.pair_tolerance, 0, 3600, L, "joint_state: [s] between a state and its action");
  t.add("episode_gap", c.read.episode_gap, 1e-9, 86400, L, "joint_state: [s] of silence that ends an episode");
  t.add("obs_dim", c.read.obs_dim, 0, 1 << 20, L, "expected observation size (0: the bag's)");
  t.add("act_dim", c.read.act_dim, 0, 1 << 20, L, "expected action size (0: the bag's)");
  t.add("task", c.task, L, "expected task (empty: the bag's)");
  t.addName("task_info_service", c.task_info_service, P, "a sim node's get_task_info to check the shapes against");
  t.add("num_trajectories", c.num_trajectories, 0, 1 << 24, L, "episodes served (0: every one; live: awaited)");
  t.add("subsample", c.subsample, 1, 1 << 20, L, "every k-th pair of an episode, from a random offset");
  t.add("seed", c.seed, L, "seed of the episode choice and subsampling offsets");
  t.add("live", c.live, P, "take the demonstrations from the topics (rosbag play) instead of bags");
  t.add("connect_timeout", c.connect_timeout, 0.1, 86400, P, "[s] for the task info service to appear and to answer");
  t.finish();
  return c;
}
}  // namespace

std::string describeDemoParams() {
  ParamTable table(nullptr);
  readDemoTable(table);
  return table.describe();
}

DemoNodeConfig loadDemoNodeConfig(const ros::NodeHandle& pnh) {
  ParamTable table(&pnh);
  DemoNodeConfig c = readDemoTable(table);
  if (!c.live && c.read.bags.empty())
    throw ConfigError(paramLabel("bags") + " must name at least one bag (or set ~live)");
  if (c.live && c.num_trajectories == 0)
    throw ConfigError(paramLabel("num_trajectories") + " must be > 0 with ~live (how many episodes to wait for)");
  return c;
}

DemoRos::DemoRos(ros::NodeHandle nh, ros::NodeHandle pnh) : nh_(nh), pnh_(pnh), config_(loadDemoNodeConfig(pnh)) {
  if (!config_.task_info_service.empty()) {
    if (!ros::service::waitForService(config_.task_info_service, ros::Duration(config_.connect_timeout)))
      throw ConfigError(paramLabel("task_info_service") + ": " + config_.task_info_service + " did not appear within " +
                        std::to_string(config_.connect_timeout) + " s");
    ros::ServiceClient client = nh_.serviceClient<gail_vr::GetTaskInfo>(config_.task_info_service);
    gail_vr::GetTaskInfo info;
    if (!callWithDeadline<ConfigError>(client, info, {"connect_timeout", config_.connect_timeout},
                                       paramLabel("task_info_service")))
      throw ConfigError(paramLabel("task_info_service") + ": calling " + config_.task_info_service + " failed");
    if (!config_.task.empty() && info.response.task != config_.task)
      throw ConfigError(paramLabel("task") + " is '" + config_.task + "' but " + config_.task_info_service + " runs '" +
                        info.response.task + "'");
    config_.task = info.response.task;
    config_.read.obs_dim = int(info.response.obs_dim);
    config_.read.act_dim = int(info.response.act_dim);
  }
  set_pub_ = pnh_.advertise<gail_vr::DemonstrationSet>("demonstrations", 1, true);
  summary_pub_ = pnh_.advertise<std_msgs::String>("summary", 1, true);
  response_.ok = false;
  response_.pending = true;  // file mode: still loading (not an error); live: waiting for episodes
  response_.error_message = !config_.live
                                ? "loading"
                                : "live: waiting for episodes on " +
                                      (config_.read.format == BagFormat::kNative
                                           ? config_.read.topics.transition
                                           : config_.read.topics.joint_states + " and " + config_.read.topics.action);
  get_srv_ = pnh_.advertiseService("get_demonstrations", &DemoRos::onGet, this);
  if (config_.live && config_.read.format == BagFormat::kNative) {
    subs_.push_back(nh_.subscribe(config_.read.topics.transition, 10000, &DemoRos::onTransition, this));
  } else if (config_.live) {
    subs_.push_back(nh_.subscribe(config_.read.topics.joint_states, 10000, &DemoRos::onJointState, this));
    subs_.push_back(nh_.subscribe(config_.read.topics.action, 10000, &DemoRos::onAction, this));
  }
}

bool DemoRos::onGet(gail_vr::GetDemonstrations::Request&, gail_vr::GetDemonstrations::Response& res) {
  std::lock_guard<std::mutex> lock(mutex_);
  res = response_;
  return true;
}

void DemoRos::onTransition(const gail_vr::Transition::ConstPtr& msg) {
  // Validation happens on the whole recording in the loop (the bag reader's rules); here only queue.
  const ros::Time arrival(ros::SteadyTime::now().toSec());
  std::lock_guard<std::mutex> lock(mutex_);
  incoming_.push_back({msg, arrival});
  wake_.notify_one();
}

void DemoRos::onJointState(const sensor_msgs::JointState::ConstPtr& msg) {
  const ros::Time arrival(ros::SteadyTime::now().toSec());
  std::lock_guard<std::mutex> lock(mutex_);
  robot_incoming_.push_back({msg, nullptr, arrival});
  wake_.notify_one();
}

void DemoRos::onAction(const std_msgs::Float64MultiArray::ConstPtr& msg) {
  const ros::Time arrival(ros::SteadyTime::now().toSec());
  std::lock_guard<std::mutex> lock(mutex_);
  robot_incoming_.push_back({nullptr, msg, arrival});
  wake_.notify_one();
}

void DemoRos::fail(const std::string& error) {
  ROS_ERROR("%s: %s", ros::this_node::getName().c_str(), error.c_str());
  std_msgs::String s;
  s.data = "error: " + error;
  summary_pub_.publish(s);
  std::lock_guard<std::mutex> lock(mutex_);
  response_ = gail_vr::GetDemonstrations::Response();
  response_.ok = false;
  response_.error_message = error;
}

void DemoRos::serve(const LoadedDemonstrations& loaded, const std::string& source) {
  try {
    if (!config_.task.empty() && !loaded.summary.task.empty() && loaded.summary.task != config_.task)
      throw DemonstrationError(joinSources(loaded.summary.sources), config_.read.topics.info, -1,
                               "recorded on task '" + loaded.summary.task + "', expected '" + config_.task + "'");
    const int available = int(loaded.set.trajectories.size());
    Rng rng(config_.seed);
    const int wanted = config_.num_trajectories > 0 ? config_.num_trajectories : available;
    const Demonstrations selected = selectTrajectories(loaded, wanted, config_.subsample, rng);
    gail_vr::GetDemonstrations::Response res;
    res.ok = true;
    demonstrationsToMsg(selected, config_.task.empty() ? loaded.summary.task : config_.task, source, res.dataset);
    res.dataset.header.stamp = ros::Time::now();
    std_msgs::String s;
    s.data = formatSummary(loaded.summary) + "selected:      " + std::to_string(wanted) + " trajectories, " +
             std::to_string(selected.size()) + " pairs (every " + std::to_string(config_.subsample) + ")\n";
    ROS_INFO("%s: serving demonstrations\n%s", ros::this_node::getName().c_str(), s.data.c_str());
    set_pub_.publish(res.dataset);
    summary_pub_.publish(s);
    std::lock_guard<std::mutex> lock(mutex_);
    response_ = res;
  } catch (const std::exception& e) {
    fail(e.what());
  }
}

void DemoRos::setPending(const std::string& message) {
  std::lock_guard<std::mutex> lock(mutex_);
  response_.ok = false;
  response_.pending = true;
  response_.error_message = message;
}

void DemoRos::receive(const Arrival& a) {
  const gail_vr::Transition& m = *a.msg;
  const int64_t index = live_index_++;
  if (int(accepted_.size()) >= config_.num_trajectories) return;  // served already
  if (m.step == 0) {
    if (receiving_) {
      ROS_WARN("%s: live: dropped an episode of %d steps that never ended (a new one started)",
               ros::this_node::getName().c_str(), live_steps_);
      assembler_->drop(live_key_);
    }
    receiving_ = true;
    ++live_key_;
    ++live_started_;
    live_steps_ = 0;
  } else if (!receiving_) {
    if (!skipping_)
      ROS_WARN_THROTTLE(5, "%s: live: episode %u step %u arrived without its episode's step 0: dropped",
                        ros::this_node::getName().c_str(), m.episode, m.step);
    return;
  }
  skipping_ = false;
  bool ended = false;
  try {
    ended = assembler_->add(live_key_, m, a.time, index);
    ++live_steps_;
  } catch (const DemonstrationError& e) {
    // The rest of this episode is skipped quietly; the ones before and after it count.
    assembler_->drop(live_key_);
    receiving_ = false;
    skipping_ = true;
    reject(e.what());
    return;
  }
  if (!ended) return;
  receiving_ = false;
  accept(assembler_->take(live_key_), assembler_->obsDim().value, assembler_->actDim().value);
}

void DemoRos::reject(const std::string& reason) {
  ROS_WARN("%s: live: episode %d (received %d) rejected: %s", ros::this_node::getName().c_str(), int(accepted_.size()),
           live_started_, reason.c_str());
  setPending("live: " + std::to_string(accepted_.size()) + " of " + std::to_string(config_.num_trajectories) +
             " episodes so far; the last one was rejected: " + reason);
}

void DemoRos::accept(AssembledEpisode episode, int obs_dim, int act_dim) {
  accepted_.push_back(std::move(episode));
  const std::string so_far = "live: " + std::to_string(accepted_.size()) + " of " +
                             std::to_string(config_.num_trajectories) + " episodes so far";
  if (int(accepted_.size()) < config_.num_trajectories) {
    ROS_INFO("%s", so_far.c_str());
    setPending(so_far);
    return;
  }
  const bool native = config_.read.format == BagFormat::kNative;
  const std::string source = "live " + (native ? config_.read.topics.transition
                                               : config_.read.topics.joint_states + " + " + config_.read.topics.action);
  DemonstrationSummary summary;
  summary.format = config_.read.format;
  summary.sources = {source};
  summary.num_messages = live_index_;
  serve(toDemonstrations(accepted_, obs_dim, act_dim, summary), source);
}

void DemoRos::endRobotEpisode() {
  // A robot's episode ends with a pause (~episode_gap): its states and commands, at their arrival
  // times, are assembled under the file reader's joint_state rules (pairing, names, sizes), in
  // memory; later episodes must have the first accepted one's dimensions.
  std::vector<RobotArrival> ended;
  ended.swap(robot_episode_);
  if (int(accepted_.size()) >= config_.num_trajectories) return;  // served already
  ++live_started_;
  const bool first = accepted_.empty();
  JointStateAssembler assembler("live", config_.read.topics.joint_states, config_.read.topics.action,
                                first ? DemoDim{config_.read.obs_dim, "BagReadOptions::obs_dim"}
                                      : DemoDim{robot_obs_dim_, "as in live episode 0"},
                                first ? DemoDim{config_.read.act_dim, "BagReadOptions::act_dim"}
                                      : DemoDim{robot_act_dim_, "as in live episode 0"},
                                config_.read.pair_tolerance, config_.read.episode_gap);
  std::vector<AssembledEpisode> episodes;
  try {
    int64_t states = 0, actions = 0;  // each topic's messages numbered within the episode
    for (const RobotArrival& a : ended) {
      if (a.state)
        assembler.addState(*a.state, a.time, states++);
      else
        assembler.addAction(*a.action, a.time, actions++);
    }
    episodes = assembler.episodes();
  } catch (const std::exception& e) {
    reject(e.what());
    return;
  }
  robot_obs_dim_ = assembler.obsDim().value;
  robot_act_dim_ = assembler.actDim().value;
  for (AssembledEpisode& ep : episodes) {
    if (int(accepted_.size()) >= config_.num_trajectories) break;
    accept(std::move(ep), robot_obs_dim_, robot_act_dim_);
  }
}

// Waits up to `wait` for the callbacks to queue something and takes all of it.
template <typename T>
std::vector<T> DemoRos::drain(std::deque<T>& queue, std::chrono::milliseconds wait) {
  std::unique_lock<std::mutex> lock(mutex_);
  wake_.wait_for(lock, wait, [&] { return !queue.empty(); });
  std::vector<T> batch(std::make_move_iterator(queue.begin()), std::make_move_iterator(queue.end()));
  queue.clear();
  return batch;
}

void DemoRos::run() {
  ros::AsyncSpinner spinner(1);
  spinner.start();
  if (!config_.live) {
    try {
      serve(readDemonstrations(config_.read), joinSources(config_.read.bags));
    } catch (const std::exception& e) {
      fail(e.what());
    }
    ros::waitForShutdown();
  } else if (config_.read.format == BagFormat::kNative) {
    runLiveNative();
  } else {
    runLiveJointState();
  }
}

void DemoRos::runLiveNative() {
  // Episodes are assembled as they arrive, each message checked once by the file reader's rules
  // (TransitionAssembler). A step 0 starts an episode, whatever its number, so a second `rosbag
  // play` brings new episodes; an episode that fails a rule is dropped with its reason, and the
  // ones before and after it count.
  assembler_ = std::make_unique<TransitionAssembler>("live", config_.read.topics.transition,
                                                     DemoDim{config_.read.obs_dim, "BagReadOptions::obs_dim"},
                                                     DemoDim{config_.read.act_dim, "BagReadOptions::act_dim"});
  while (ros::ok())
    for (const Arrival& a : drain(incoming_, std::chrono::milliseconds(200))) receive(a);
}

void DemoRos::runLiveJointState() {
  while (ros::ok()) {
    // Short waits: the end of an episode is noticed as a pause of episode_gap.
    for (RobotArrival& a : drain(robot_incoming_, std::chrono::milliseconds(50))) {
      ++live_index_;
      robot_episode_.push_back(std::move(a));
    }
    const ros::Time now(ros::SteadyTime::now().toSec());
    if (!robot_episode_.empty() && (now - robot_episode_.back().time).toSec() > config_.read.episode_gap)
      endRobotEpisode();
  }
}

}  // namespace gail_vr
