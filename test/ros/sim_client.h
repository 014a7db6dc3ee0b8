#pragma once
// A minimal lock-step client of one sim_node, shared by the rostest client and the benchmark.
// The StepBatch subscription has its own callback queue, served by exchange() on the calling
// thread, so a round trip is: publish, wake on the reply, return (no spinner thread between).
#include <ros/callback_queue.h>
#include <ros/ros.h>

#include <stdexcept>
#include <string>

#include "gail_vr/ros/msgs.h"
#include "gail_vr/sim/mujoco_vec_env.h"

namespace gail_vr {
namespace test {

class SimClient {
public:
  SimClient(ros::NodeHandle nh, const std::string& ns) : ns_(ns), nh_(nh) {
    ros::SubscribeOptions so = ros::SubscribeOptions::create<gail_vr::StepBatch>(
        ns + "/step", 64, [this](const gail_vr::StepBatch::ConstPtr& m) { last_ = m; }, ros::VoidPtr(), &queue_);
    so.transport_hints = ros::TransportHints().tcpNoDelay();
    step_sub_ = nh.subscribe(so);
    action_pub_ = nh.advertise<gail_vr::ActionBatch>(ns + "/action", 64);
  }

  // Waits for both services and both topic connections; returns the problem or empty.
  std::string waitReady(double timeout_s) {
    const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(timeout_s);
    for (const std::string srv : {"/reset", "/get_task_info"})
      if (!ros::service::waitForService(ns_ + srv, ros::Duration(timeout_s))) return "no service " + ns_ + srv;
    reset_ = nh_.serviceClient<gail_vr::Reset>(ns_ + "/reset", true);
    info_ = nh_.serviceClient<gail_vr::GetTaskInfo>(ns_ + "/get_task_info", true);
    while (action_pub_.getNumSubscribers() == 0 || step_sub_.getNumPublishers() == 0) {
      if (ros::WallTime::now() > end) return "no topic connection to " + ns_ + " (action/step)";
      ros::WallDuration(0.01).sleep();  // setup only, not the lock-step path
    }
    return {};
  }

  bool getTaskInfo(gail_vr::GetTaskInfo::Response& res) {
    gail_vr::GetTaskInfo srv;
    if (!info_.call(srv)) return false;
    res = srv.response;
    return true;
  }

  bool reset(gail_vr::StepBatch& out, bool reseed = false, uint64_t seed = 0) {
    gail_vr::Reset srv;
    srv.request.reseed = reseed;
    srv.request.seed = seed;
    if (!reset_.call(srv)) return false;
    out = srv.response.batch;
    session_ = out.session;
    return true;
  }

  // Publishes msg (in the session of the last reset unless msg names one) and returns the
  // StepBatch carrying its session and seq (other replies are dropped), or null after timeout_s.
  gail_vr::StepBatch::ConstPtr exchange(gail_vr::ActionBatch msg, double timeout_s = 10) {
    if (msg.session == 0) msg.session = session_;
    last_.reset();
    action_pub_.publish(msg);
    const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(timeout_s);
    for (;;) {
      if (last_ && last_->seq == msg.seq && last_->session == msg.session) {
        gail_vr::StepBatch::ConstPtr r = last_;
        last_.reset();
        return r;
      }
      last_.reset();
      const ros::WallDuration left = end - ros::WallTime::now();
      if (left <= ros::WallDuration(0)) return {};
      queue_.callOne(left);
    }
  }

  uint64_t session() const { return session_; }

private:
  uint64_t session_ = 0;
  std::string ns_;
  ros::NodeHandle nh_;
  ros::CallbackQueue queue_;
  ros::Subscriber step_sub_;
  ros::Publisher action_pub_;
  ros::ServiceClient reset_, info_;
  gail_vr::StepBatch::ConstPtr last_;
};

// The SimConfig a running sim_node in namespace ns was started with, from its parameters, for an
// in-process twin; throws std::runtime_error naming a missing parameter.
inline SimConfig nodeSimConfig(const std::string& ns, const std::string& model_dir) {
  auto get = [&](const std::string& name, auto& value) {
    if (!ros::param::get(ns + "/" + name, value)) throw std::runtime_error("no parameter " + ns + "/" + name);
  };
  SimConfig c;
  int num_envs = 0, seed = -1, max_steps = -1;
  get("task", c.task);
  get("num_envs", num_envs);
  get("seed", seed);
  get("max_episode_steps", max_steps);
  c.num_envs = num_envs;
  c.seed = uint64_t(seed);
  c.max_episode_steps = max_steps;
  c.model_dir = model_dir;
  return c;
}

}  // namespace test
}  // namespace gail_vr
