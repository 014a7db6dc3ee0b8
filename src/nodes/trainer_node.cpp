// trainer_node: a GAIL-VR (or GAIL, GAIL-GP, WGAIL, BC, PPO) training session
// (gail_vr::TrainerRos; parameters and topics in include/gail_vr/ros/trainer_ros.h).
#include <ros/ros.h>

#include <csignal>
#include "gail_vr/ros/param_table.h"
#include "gail_vr/ros/trainer_ros.h"

int main(int argc, char** argv) {
  // A file-size limit (ulimit -f) then fails a write with EFBIG, which the session reports like
  // a full disk, instead of killing the process.
  std::signal(SIGXFSZ, SIG_IGN);
  if (gail_vr::printNodeHelp(argc, argv, "rosrun gail_vr trainer_node [_name:=value ...] (defaults of gail_vr below)",
                             gail_vr::describeTrainerParams))
    return 0;
  ros::init(argc, argv, "trainer");
  ros::NodeHandle nh, pnh("~");
  const int status = gail_vr::runNode([&] {
    gail_vr::TrainerRos trainer(nh, pnh);
    return trainer.run();
  });
  // Before the exit's static destructors: ends a service call abandoned at its deadline
  // (call_deadline.h) while roscpp is whole.
  ros::shutdown();
  return status;
}
