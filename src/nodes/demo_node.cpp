// demo_node: validated expert demonstrations from bags or a live `rosbag play`
// (gail_vr::DemoRos; parameters and topics in include/gail_vr/ros/demo_ros.h).
#include <ros/ros.h>

#include "gail_vr/ros/demo_ros.h"
#include "gail_vr/ros/param_table.h"

int main(int argc, char** argv) {
  if (gail_vr::printNodeHelp(argc, argv, "rosrun gail_vr demo_node [_name:=value ...]", gail_vr::describeDemoParams))
    return 0;
  ros::init(argc, argv, "demo_node");
  ros::NodeHandle nh, pnh("~");
  const int status = gail_vr::runNode([&] {
    gail_vr::DemoRos demo(nh, pnh);
    demo.run();
    return 0;
  });
  // Before the exit's static destructors: ends a service call abandoned at its deadline
  // (call_deadline.h) while roscpp is whole.
  ros::shutdown();
  return status;
}
