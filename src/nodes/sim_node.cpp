// sim_node: N MuJoCo environments behind the lock-step ActionBatch/StepBatch interface
// (gail_vr::SimulatorRos; parameters and topics in include/gail_vr/ros/simulator_ros.h).
#include <ros/ros.h>

#include "gail_vr/ros/simulator_ros.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "sim_node");
  ros::NodeHandle nh, pnh("~");
  try {
    gail_vr::SimulatorRos sim(nh, pnh);
    sim.run();
  } catch (const gail_vr::ConfigError& e) {
    ROS_FATAL("%s: %s", ros::this_node::getName().c_str(), e.what());
    return 1;
  } catch (const std::exception& e) {
    ROS_FATAL("%s: %s", ros::this_node::getName().c_str(), e.what());
    return 2;
  }
  return 0;
}
