#pragma once
// A service call with a deadline. roscpp's ServiceClient::call has no timeout: a peer that has
// accepted the connection but never answers (a stopped process, kill -STOP; a hung node) blocks
// it forever. callWithDeadline makes the call on a thread of its own and waits for it at most
// the deadline. On a timeout that thread is abandoned, still blocked, and the caller throws:
// every caller stops its node on that error, and the node's ros::shutdown at exit drops the
// connection, which ends the blocked call.
#include <ros/service_client.h>

#include <chrono>
#include <future>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <utility>

namespace gail_vr {

// How long a call may take, and the parameter that sets it (named in the error).
struct CallDeadline {
  std::string param;  // "connect_timeout": the node's ~connect_timeout
  double seconds;
};

// "~connect_timeout 2 s", for messages.
inline std::string describeDeadline(const CallDeadline& d) {
  std::ostringstream s;
  s << '~' << d.param << ' ' << d.seconds << " s";
  return s.str();
}

// Calls `client` with `srv` and returns what ServiceClient::call returns (false: the connection
// failed or the peer's handler refused) if that comes within the deadline; otherwise throws
// Error("<peer>: <service> did not answer within ~param N s ..."). `peer` names who should have
// answered ("simulator /sim").
template <class Error, class Service>
bool callWithDeadline(ros::ServiceClient& client, Service& srv, const CallDeadline& deadline, const std::string& peer) {
  // The thread works on copies (a client copy shares the connection), so that an abandoned call
  // outlives the caller's objects.
  auto call = std::make_shared<std::pair<ros::ServiceClient, Service>>(client, srv);
  std::packaged_task<bool()> task([call] { return call->first.call(call->second); });
  std::future<bool> answered = task.get_future();
  std::thread(std::move(task)).detach();
  if (answered.wait_for(std::chrono::duration<double>(deadline.seconds)) == std::future_status::timeout) {
    // Never released: if the blocked call ends while the process exits, its thread must not be
    // the one that destroys a ROS client.
    new std::shared_ptr<std::pair<ros::ServiceClient, Service>>(call);
    throw Error(peer + ": " + client.getService() + " did not answer within " + describeDeadline(deadline) +
                " (is the node stopped or hung? the call was abandoned)");
  }
  const bool ok = answered.get();
  srv.response = std::move(call->second.response);
  return ok;
}

}  // namespace gail_vr
