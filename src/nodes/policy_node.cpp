// policy_node: runs a policy checkpoint on a sim_node in lock-step and publishes env 0's steps
// as a demonstration stream (/expert/transition, then the latched /expert/info), so that
// `rosbag record` of it is a native demonstration bag (gail_vr::PolicyRos; parameters and topics
// in include/gail_vr/ros/policy_ros.h).
//   roslaunch gail_vr record_demos.launch task:=hopper episodes:=10 output:=/tmp/hopper.bag
// Exit status: 0 when the episodes are done (or on SIGINT, after the info message of
// the completed episodes), 1 when the simulator is lost or diverges, 2 for a bad parameter.
#include <ros/ros.h>

#include <signal.h>
#include <unistd.h>
#include "gail_vr/ros/param_table.h"

#include <atomic>

#include "gail_vr/ros/policy_ros.h"

namespace {
std::atomic<bool> g_running{false}, g_stop{false};
// In the episode loop, the first SIGINT ends it gracefully; before it (waiting for the simulator)
// and on a second SIGINT the node exits at once.
void onSignal(int) {
  if (!g_running || g_stop) _exit(130);
  g_stop = true;
}
}  // namespace

int main(int argc, char** argv) {
  if (gail_vr::printNodeHelp(argc, argv, "rosrun gail_vr policy_node _policy:=CHECKPOINT [_name:=value ...]",
                             gail_vr::describePolicyParams))
    return 0;
  // Our own SIGINT handler: roscpp's would shut the node down before the info message is out.
  ros::init(argc, argv, "policy_node", ros::init_options::NoSigintHandler);
  struct sigaction sa {};
  sa.sa_handler = onSignal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  ros::NodeHandle nh, pnh("~");
  const int status = gail_vr::runNode([&] {
    gail_vr::PolicyRos node(nh, pnh);
    g_running = true;
    node.run([] { return !g_stop.load(); });
    return 0;
  });
  ros::shutdown();
  return status;
}
