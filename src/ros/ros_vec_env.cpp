#include "gail_vr/ros/ros_vec_env.h"

#include "gail_vr/ros/call_deadline.h"
#include "gail_vr/ros/sim_conversions.h"

#include <algorithm>

namespace gail_vr {

namespace {
void copyInto(const StepResult& part, int first, StepResult& out) {
  const int n = int(part.reward.size());
  out.obs.middleCols(first, n) = part.obs;
  out.final_obs.middleCols(first, n) = part.final_obs;
  out.reward.segment(first, n) = part.reward;
  std::copy(part.terminated.begin(), part.terminated.end(), out.terminated.begin() + first);
  std::copy(part.truncated.begin(), part.truncated.end(), out.truncated.begin() + first);
  for (int e : part.diverged) out.diverged.push_back(first + e);
}
}  // namespace

RosVecEnv::RosVecEnv(ros::NodeHandle nh, const RosVecEnvConfig& config) : config_(config), nh_(nh) {
  if (config_.sim_namespaces.empty()) throw std::invalid_argument("RosVecEnv needs at least one simulator namespace");
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(config_.connect_timeout);
  for (size_t k = 0; k < config_.sim_namespaces.size(); ++k) {
    auto node = std::make_unique<Node>();
    node->ns = config_.sim_namespaces[k];
    ros::SubscribeOptions so = ros::SubscribeOptions::create<gail_vr::StepBatch>(
        node->ns + "/step", 8, [this, k](const gail_vr::StepBatch::ConstPtr& m) { onStep(k, m); }, ros::VoidPtr(),
        &queue_);
    so.transport_hints = ros::TransportHints().tcpNoDelay();
    node->step_sub = nh_.subscribe(so);
    node->action_pub = nh_.advertise<gail_vr::ActionBatch>(node->ns + "/action", 8);
    for (const std::string srv : {"/reset", "/get_task_info"}) {
      const double left = (deadline - ros::WallTime::now()).toSec();
      if (left <= 0 || !ros::service::waitForService(node->ns + srv, ros::Duration(left)))
        throw SimulatorLost("simulator " + node->ns + ": service " + node->ns + srv + " did not appear within " +
                            std::to_string(config_.connect_timeout) + " s (is sim_node running in that namespace?)");
    }
    node->reset_srv = nh_.serviceClient<gail_vr::Reset>(node->ns + "/reset", true);
    node->info_srv = nh_.serviceClient<gail_vr::GetTaskInfo>(node->ns + "/get_task_info", true);
    gail_vr::GetTaskInfo info;
    if (!callWithDeadline<SimulatorLost>(node->info_srv, info, {"connect_timeout", config_.connect_timeout},
                                         "simulator " + node->ns))
      throw SimulatorLost("simulator " + node->ns + ": get_task_info failed");
    const auto& r = info.response;
    if (r.num_envs < 1 || r.obs_dim < 1 || r.act_dim < 1 || r.action_low.size() != r.act_dim ||
        r.action_high.size() != r.act_dim)
      throw SimulatorLost("simulator " + node->ns + ": get_task_info reply has num_envs " + std::to_string(r.num_envs) +
                          ", obs_dim " + std::to_string(r.obs_dim) + ", act_dim " + std::to_string(r.act_dim) +
                          " and " + std::to_string(r.action_low.size()) + "/" + std::to_string(r.action_high.size()) +
                          " action bounds: expected dimensions >= 1 and act_dim bounds each");
    const Eigen::VectorXd low =
        Eigen::Map<const Eigen::VectorXd>(r.action_low.data(), Eigen::Index(r.action_low.size()));
    const Eigen::VectorXd high =
        Eigen::Map<const Eigen::VectorXd>(r.action_high.data(), Eigen::Index(r.action_high.size()));
    if (k == 0) {
      task_ = r.task;
      obs_dim_ = int(r.obs_dim);
      act_dim_ = int(r.act_dim);
      dt_ = r.dt;
      low_ = low;
      high_ = high;
    } else if (r.task != task_ || int(r.obs_dim) != obs_dim_ || int(r.act_dim) != act_dim_ || low != low_ ||
               high != high_) {
      throw std::invalid_argument("simulator " + node->ns + " runs task '" + r.task + "' (obs " +
                                  std::to_string(r.obs_dim) + ", act " + std::to_string(r.act_dim) + "), but " +
                                  nodes_[0]->ns + " runs '" + task_ + "' (obs " + std::to_string(obs_dim_) + ", act " +
                                  std::to_string(act_dim_) + ")");
    }
    can_terminate_ = can_terminate_ || r.can_terminate;
    node->first_env = num_envs_;
    node->num_envs = int(r.num_envs);
    num_envs_ += node->num_envs;
    nodes_.push_back(std::move(node));
  }
  for (auto& node : nodes_)
    while (node->action_pub.getNumSubscribers() == 0 || node->step_sub.getNumPublishers() == 0) {
      if (ros::WallTime::now() > deadline)
        throw SimulatorLost("simulator " + node->ns + ": no topic connection (action/step) within " +
                            std::to_string(config_.connect_timeout) + " s");
      ros::WallDuration(0.01).sleep();  // start-up only, not the lock-step path
    }
}

void RosVecEnv::onStep(size_t node, const gail_vr::StepBatch::ConstPtr& msg) {
  // A seq that is not in flight is a late answer to a step already given up on; another
  // session's reply (another client of the node, with the same seq) is not an answer at all.
  if (msg->session != nodes_[node]->session) return;
  for (InFlight& f : nodes_[node]->in_flight)
    if (f.seq == msg->seq) f.reply = msg;
}

void RosVecEnv::reset(Eigen::MatrixXd& obs) {
  StepResult all;
  all.obs.resize(obs_dim_, num_envs_);
  all.final_obs.resize(obs_dim_, num_envs_);
  all.reward.resize(num_envs_);
  all.terminated.assign(size_t(num_envs_), 0);
  all.truncated.assign(size_t(num_envs_), 0);
  started_.clear();
  for (auto& node : nodes_) {
    node->seq = 0;
    node->in_flight.clear();
    gail_vr::Reset srv;
    if (!callWithDeadline<SimulatorLost>(node->reset_srv, srv, {"step_timeout", config_.step_timeout},
                                         "simulator " + node->ns))
      throw SimulatorLost("simulator " + node->ns + ": reset service call failed (did the node die?)");
    const std::string problem = stepBatchFromMsg(srv.response.batch, 0, node->num_envs, obs_dim_, part_);
    if (!problem.empty()) throw SimulatorLost("simulator " + node->ns + ": bad reset reply: " + problem);
    node->session = srv.response.batch.session;
    copyInto(part_, node->first_env, all);
  }
  obs = all.obs;
}

void RosVecEnv::stepRange(int first, const Eigen::MatrixXd& actions, StepResult& out) {
  startStep(first, actions);
  finishStep(first, out);
}

void RosVecEnv::startStep(int first, const Eigen::MatrixXd& actions) {
  const int n = int(actions.cols());
  if (actions.rows() != act_dim_)
    throw std::invalid_argument("RosVecEnv: actions have " + std::to_string(actions.rows()) +
                                " rows, expected act_dim " + std::to_string(act_dim_));
  checkEnvRange(first, n, num_envs_);
  for (const Range& r : started_)
    if (first < r.first + r.count && r.first < first + n)
      throw std::logic_error("RosVecEnv::startStep: envs [" + std::to_string(first) + ", " + std::to_string(first + n) +
                             ") overlap a step in flight");
  // One ActionBatch to every node the range touches, for the part of the range it holds.
  for (auto& node : nodes_) {
    const int begin = std::max(first, node->first_env), end = std::min(first + n, node->first_env + node->num_envs);
    if (begin >= end) continue;
    actionsToMsg(actions.middleCols(begin - first, end - begin), node->session, ++node->seq, begin - node->first_env,
                 node->action_msg);
    node->action_pub.publish(node->action_msg);
    node->in_flight.push_back({node->seq, begin, end - begin, nullptr});
  }
  started_.push_back({first, n});
}

void RosVecEnv::finishStep(int first, StepResult& out) {
  const auto range =
      std::find_if(started_.begin(), started_.end(), [first](const Range& r) { return r.first == first; });
  if (range == started_.end())
    throw std::logic_error("RosVecEnv::finishStep: no step of envs from " + std::to_string(first) + " was started");
  const int n = range->count;
  started_.erase(range);
  out.obs.resize(obs_dim_, n);
  out.final_obs.resize(obs_dim_, n);
  out.reward.resize(n);
  out.terminated.assign(size_t(n), 0);
  out.truncated.assign(size_t(n), 0);
  out.diverged.clear();
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(config_.step_timeout);
  for (auto& node : nodes_) {
    auto f = std::find_if(node->in_flight.begin(), node->in_flight.end(),
                          [&](const InFlight& x) { return x.first_env >= first && x.first_env < first + n; });
    if (f == node->in_flight.end()) continue;
    const uint64_t seq = f->seq;
    while (!f->reply) {
      const ros::WallDuration left = deadline - ros::WallTime::now();
      if (!ros::ok()) throw SessionInterrupted("shutdown during step " + std::to_string(seq));
      if (left <= ros::WallDuration(0))
        throw SimulatorLost("simulator " + node->ns + " did not answer step " + std::to_string(seq) + " within " +
                            describeDeadline({"step_timeout", config_.step_timeout}) +
                            " (is the node alive? rosnode ping " + node->ns + ")");
      // In slices, so that a Ctrl-C (ros::ok false) is seen within 0.1 s even when the simulator,
      // stopped by the same Ctrl-C, will never answer. Replies of other ranges in flight are kept
      // in their entries.
      queue_.callOne(std::min(left, ros::WallDuration(0.1)));
    }
    const std::string problem =
        stepBatchFromMsg(*f->reply, f->first_env - node->first_env, f->num_envs, obs_dim_, part_);
    if (!problem.empty())
      throw SimulatorLost("simulator " + node->ns + ": bad reply to step " + std::to_string(seq) + ": " + problem);
    copyInto(part_, f->first_env - first, out);
    node->in_flight.erase(f);
  }
}

}  // namespace gail_vr
