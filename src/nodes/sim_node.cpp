// sim_node: N MuJoCo environments behind the lock-step ActionBatch/StepBatch interface
// (gail_vr::SimulatorRos; parameters and topics in include/gail_vr/ros/simulator_ros.h), or with
// ~command_topic one robot stepped in real time (gail_vr::SimRobotRos, sim_robot_ros.h).
// Exit status as every node's (docs/ARCHITECTURE.md §6): 2 for a bad parameter, 1 for a failure.
#include <ros/ros.h>

#include "gail_vr/ros/param_table.h"
#include "gail_vr/ros/sim_robot_ros.h"
#include "gail_vr/ros/simulator_ros.h"

int main(int argc, char** argv) {
  if (gail_vr::printNodeHelp(argc, argv, "rosrun gail_vr sim_node [_name:=value ...]",
                             gail_vr::describeSimulatorParams))
    return 0;
  ros::init(argc, argv, "sim_node");
  ros::NodeHandle nh, pnh("~");
  return gail_vr::runNode([&] {
    const gail_vr::SimulatorRosConfig config =
        gail_vr::loadSimulatorRosConfig(pnh, gail_vr::SimulatorRos::defaultModelDir());
    if (!config.node.command_topic.empty()) {
      gail_vr::SimRobotRos(nh, pnh, config).run();
    } else {
      gail_vr::SimulatorRos sim(nh, pnh);
      sim.run();
    }
    return 0;
  });
}
