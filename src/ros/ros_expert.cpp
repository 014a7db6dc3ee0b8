#include "gail_vr/ros/ros_expert.h"

#include <gail_vr/GetActions.h>

#include <cmath>
#include <utility>

#include "gail_vr/core/vec_env.h"

namespace gail_vr {

RosExpert::RosExpert(ros::NodeHandle& nh, const std::string& service, int obs_dim, int act_dim, double connect_timeout,
                     CallDeadline call_deadline)
    : nh_(nh), service_(service), obs_dim_(obs_dim), act_dim_(act_dim), call_deadline_(std::move(call_deadline)) {
  if (!ros::service::waitForService(service_, ros::Duration(connect_timeout)))
    throw SimulatorLost("the expert service " + service_ + " did not appear within " + std::to_string(connect_timeout) +
                        " s (is a policy_node with ~serve true running?)");
  client_ = nh_.serviceClient<gail_vr::GetActions>(service_, true);
}

void RosExpert::act(const Eigen::MatrixXd& raw_obs, Eigen::MatrixXd& actions) {
  gail_vr::GetActions srv;
  srv.request.obs_dim = uint32_t(obs_dim_);
  srv.request.observations.assign(raw_obs.data(), raw_obs.data() + raw_obs.size());
  // A persistent connection breaks when the expert restarts: one fresh one before giving up.
  const std::string peer = "dagger's expert";
  if (!callWithDeadline<SimulatorLost>(client_, srv, call_deadline_, peer)) {
    client_ = nh_.serviceClient<gail_vr::GetActions>(service_, true);
    if (!callWithDeadline<SimulatorLost>(client_, srv, call_deadline_, peer))
      throw SimulatorLost("the expert service " + service_ + " failed for a batch of " +
                          std::to_string(raw_obs.cols()) + " observations (see its log for why)");
  }
  const size_t expected = size_t(act_dim_) * size_t(raw_obs.cols());
  if (srv.response.act_dim != uint32_t(act_dim_) || srv.response.actions.size() != expected)
    throw SimulatorLost("the expert service " + service_ + " answered act_dim " + std::to_string(srv.response.act_dim) +
                        " and " + std::to_string(srv.response.actions.size()) + " actions, expected " +
                        std::to_string(act_dim_) + " and " + std::to_string(expected));
  for (size_t i = 0; i < expected; ++i)
    if (!std::isfinite(srv.response.actions[i]))
      throw SimulatorLost("the expert service " + service_ + " answered actions[" + std::to_string(i) +
                          "] = " + std::to_string(srv.response.actions[i]) + ", expected a finite value");
  actions = Eigen::Map<const Eigen::MatrixXd>(srv.response.actions.data(), act_dim_, raw_obs.cols());
}

}  // namespace gail_vr
