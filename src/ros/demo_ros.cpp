#include "gail_vr/ros/demo_ros.h"

#include <rosbag/bag.h>
#include <std_msgs/String.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "gail_vr/ros/msgs.h"
#include "gail_vr/demo/conversions.h"
#include "gail_vr/demo/demonstration_error.h"
#include "gail_vr/demo/summary.h"

namespace gail_vr {

DemoNodeConfig loadDemoNodeConfig(const ros::NodeHandle& pnh) {
  DemoNodeConfig c;
  c.read.bags = readStringListParam(pnh, "bags", {});
  try {
    c.read.format = parseBagFormat(readStringParam(pnh, "format", "native"));
  } catch (const std::invalid_argument& e) {
    throw ConfigError(paramLabel("format") + ": " + e.what());
  }
  c.read.topics.transition = readNameParam(pnh, "transition_topic", c.read.topics.transition);
  c.read.topics.info = readNameParam(pnh, "info_topic", c.read.topics.info);
  c.read.topics.joint_states = readNameParam(pnh, "joint_state_topic", c.read.topics.joint_states);
  c.read.topics.action = readNameParam(pnh, "action_topic", c.read.topics.action);
  c.read.pair_tolerance = readDoubleParam(pnh, "pair_tolerance", c.read.pair_tolerance, 0, 3600);
  c.read.episode_gap = readDoubleParam(pnh, "episode_gap", c.read.episode_gap, 1e-9, 86400);
  c.read.obs_dim = readIntParam(pnh, "obs_dim", 0, 0, 1 << 20);
  c.read.act_dim = readIntParam(pnh, "act_dim", 0, 0, 1 << 20);
  c.task = readStringParam(pnh, "task", "");
  c.task_info_service = readNameParam(pnh, "task_info_service", "");
  c.num_trajectories = readIntParam(pnh, "num_trajectories", 0, 0, 1 << 24);
  c.subsample = readIntParam(pnh, "subsample", 1, 1, 1 << 20);
  c.seed = readUint64Param(pnh, "seed", 0);
  c.live = readBoolParam(pnh, "live", false);
  c.connect_timeout = readDoubleParam(pnh, "connect_timeout", c.connect_timeout, 0.1, 86400);
  if (!c.live && c.read.bags.empty()) throw ConfigError(paramLabel("bags") + " must name at least one bag (or set ~live)");
  if (c.live && c.read.format != BagFormat::kNative)
    throw ConfigError(paramLabel("live") + " needs ~format native (episode ends are only marked there)");
  if (c.live && c.num_trajectories == 0)
    throw ConfigError(paramLabel("num_trajectories") + " must be > 0 with ~live (how many episodes to wait for)");
  for (const std::string& p :
       unknownParams(pnh, {"bags", "format", "transition_topic", "info_topic", "joint_state_topic", "action_topic",
                           "pair_tolerance", "episode_gap", "obs_dim", "act_dim", "task", "task_info_service",
                           "num_trajectories", "subsample", "seed", "live", "connect_timeout"}))
    ROS_WARN("%s: unknown parameter ~%s (a typo?) is ignored", ros::this_node::getName().c_str(), p.c_str());
  return c;
}

DemoRos::DemoRos(ros::NodeHandle nh, ros::NodeHandle pnh) : nh_(nh), pnh_(pnh), config_(loadDemoNodeConfig(pnh)) {
  if (!config_.task_info_service.empty()) {
    if (!ros::service::waitForService(config_.task_info_service, ros::Duration(config_.connect_timeout)))
      throw ConfigError(paramLabel("task_info_service") + ": " + config_.task_info_service + " did not appear within " +
                        std::to_string(config_.connect_timeout) + " s");
    gail_vr::GetTaskInfo info;
    if (!ros::service::call(config_.task_info_service, info))
      throw ConfigError(paramLabel("task_info_service") + ": calling " + config_.task_info_service + " failed");
    if (!config_.task.empty() && info.response.task != config_.task)
      throw ConfigError(paramLabel("task") + " is '" + config_.task + "' but " + config_.task_info_service +
                        " runs '" + info.response.task + "'");
    config_.task = info.response.task;
    config_.read.obs_dim = int(info.response.obs_dim);
    config_.read.act_dim = int(info.response.act_dim);
  }
  set_pub_ = pnh_.advertise<gail_vr::DemonstrationSet>("demonstrations", 1, true);
  summary_pub_ = pnh_.advertise<std_msgs::String>("summary", 1, true);
  response_.ok = false;
  response_.pending = true;  // file mode: still loading (not an error); live: waiting for episodes
  response_.error_message = config_.live ? "live: waiting for episodes on " + config_.read.topics.transition : "loading";
  get_srv_ = pnh_.advertiseService("get_demonstrations", &DemoRos::onGet, this);
  if (config_.live)
    transition_sub_ = nh_.subscribe(config_.read.topics.transition, 10000, &DemoRos::onTransition, this);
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

void DemoRos::serve(const LoadedDemonstrations& loaded, const std::string& source, bool live) {
  try {
    if (!config_.task.empty() && !loaded.summary.task.empty() && loaded.summary.task != config_.task)
      throw DemonstrationError(joinSources(loaded.summary.sources), config_.read.topics.info, -1,
                               "recorded on task '" + loaded.summary.task + "', expected '" + config_.task + "'");
    const int available = int(loaded.set.trajectories.size());
    if (live && available < config_.num_trajectories) {
      std::lock_guard<std::mutex> lock(mutex_);
      response_.ok = false;
      response_.pending = true;
      response_.error_message =
          "live: " + std::to_string(available) + " of " + std::to_string(config_.num_trajectories) + " episodes so far";
      ROS_INFO("%s", response_.error_message.c_str());
      return;
    }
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

void DemoRos::writeLiveBag(const std::string& path, const std::vector<std::vector<Arrival>>& episodes) const {
  rosbag::Bag bag(path, rosbag::bagmode::Write);
  for (size_t k = 0; k < episodes.size(); ++k)
    for (const Arrival& a : episodes[k]) {
      gail_vr::Transition m = *a.msg;
      m.episode = uint32_t(k);
      bag.write(config_.read.topics.transition, a.time, m);
    }
  bag.close();
}

void DemoRos::endLiveEpisode(const std::string& tmp) {
  std::vector<Arrival> ended;
  ended.swap(episode_);
  if (int(accepted_.size()) >= config_.num_trajectories) return;  // served already
  ++live_ended_;
  std::vector<std::vector<Arrival>> candidate = accepted_;
  candidate.push_back(std::move(ended));
  LoadedDemonstrations loaded;
  try {
    writeLiveBag(tmp, candidate);
    BagReadOptions read = config_.read;
    read.bags = {tmp};
    loaded = readDemonstrations(read);
  } catch (const std::exception& e) {
    ROS_WARN("%s: live: episode %d (received %d) rejected: %s", ros::this_node::getName().c_str(),
             int(accepted_.size()), live_ended_, e.what());
    std::lock_guard<std::mutex> lock(mutex_);
    if (response_.pending)
      response_.error_message = "live: " + std::to_string(accepted_.size()) + " of " +
                                std::to_string(config_.num_trajectories) + " episodes so far; the last one was rejected: " +
                                e.what();
    return;
  }
  accepted_ = std::move(candidate);
  serve(loaded, "live " + config_.read.topics.transition, true);
}

void DemoRos::run() {
  ros::AsyncSpinner spinner(1);
  spinner.start();
  if (!config_.live) {
    try {
      serve(readDemonstrations(config_.read), joinSources(config_.read.bags), false);
    } catch (const std::exception& e) {
      fail(e.what());
    }
    ros::waitForShutdown();
    return;
  }
  // Live: episodes are assembled as they arrive (a step 0 starts one, whatever its episode
  // number, so a second `rosbag play` brings new episodes). When one ends, it is written with the
  // episodes accepted so far to a temporary bag and read back with the file reader, so live and
  // file mode apply the same rules and give the same dataset; an episode that fails them is
  // dropped with its reason, and the ones before and after it count.
  char tmpl[] = "/tmp/gail_vr_live_XXXXXX.bag";
  const int fd = mkstemps(tmpl, 4);  // created here, exclusively: no planted file or link is followed
  if (fd < 0) throw ConfigError(std::string("live: cannot create a temporary bag in /tmp: ") + std::strerror(errno));
  close(fd);
  const std::string tmp = tmpl;
  while (ros::ok()) {
    std::vector<Arrival> batch;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait_for(lock, std::chrono::milliseconds(200), [&] { return !incoming_.empty(); });
      batch.assign(incoming_.begin(), incoming_.end());
      incoming_.clear();
    }
    for (const Arrival& a : batch) {
      const gail_vr::Transition& m = *a.msg;
      if (m.step == 0 && !episode_.empty()) {
        ROS_WARN("%s: live: dropped an episode of %zu steps that never ended (a new one started)",
                 ros::this_node::getName().c_str(), episode_.size());
        episode_.clear();
      }
      if (episode_.empty() && m.step != 0) {
        ROS_WARN_THROTTLE(5, "%s: live: episode %u step %u arrived without its episode's step 0: dropped",
                          ros::this_node::getName().c_str(), m.episode, m.step);
        continue;
      }
      episode_.push_back(a);
      if (m.terminated || m.truncated) endLiveEpisode(tmp);
    }
  }
  std::remove(tmp.c_str());
}

}  // namespace gail_vr
