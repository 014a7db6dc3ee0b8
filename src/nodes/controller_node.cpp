// controller_node: runs a policy trained on a URDF robot on that robot: sensor_msgs/JointState in,
// effort commands out at a fixed rate, with a watchdog and an ~enable service
// (gail_vr::ControllerRos; parameters and topics in include/gail_vr/ros/controller_ros.h).
//   rosrun gail_vr controller_node _policy:=run/checkpoint.ck _model:=robot.urdf
// Exit status: 0 on SIGINT (after one zero command), 2 for a bad parameter, 1 otherwise.
#include <ros/ros.h>

#include <signal.h>

#include <atomic>

#include "gail_vr/ros/controller_ros.h"
#include "gail_vr/ros/param_table.h"

namespace {
std::atomic<bool> g_stop{false};
void onSignal(int) { g_stop = true; }  // the loop ends and sends its zero command
}  // namespace

int main(int argc, char** argv) {
  if (gail_vr::printNodeHelp(argc, argv,
                             "rosrun gail_vr controller_node _policy:=CHECKPOINT _model:=URDF [_name:=value ...]",
                             gail_vr::describeControllerParams))
    return 0;
  ros::init(argc, argv, "controller", ros::init_options::NoSigintHandler);
  signal(SIGINT, onSignal);
  signal(SIGTERM, onSignal);
  ros::NodeHandle nh, pnh("~");
  const int status = gail_vr::runNode([&] {
    gail_vr::ControllerRos node(nh, pnh);
    ros::AsyncSpinner spinner(1);
    spinner.start();
    node.run([] { return !g_stop.load(); });
    ros::Duration(0.1).sleep();  // the zero command reaches the subscribers
    return 0;
  });
  ros::shutdown();
  return status;
}
