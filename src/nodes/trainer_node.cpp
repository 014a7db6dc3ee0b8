// trainer_node: a GAIL-VR (or GAIL, GAIL-GP, WGAIL, BC, PPO) training session
// (gail_vr::TrainerRos; parameters and topics in include/gail_vr/ros/trainer_ros.h).
#include <ros/ros.h>

#include <csignal>
#include <cstdio>
#include <cstring>

#include "gail_vr/ros/trainer_ros.h"

int main(int argc, char** argv) {
  // A file-size limit (ulimit -f) then fails a write with EFBIG, which the session reports like
  // a full disk, instead of killing the process.
  std::signal(SIGXFSZ, SIG_IGN);
  for (int i = 1; i < argc; ++i)
    if (!std::strcmp(argv[i], "--help") || !std::strcmp(argv[i], "-h")) {
      std::printf("usage: rosrun gail_vr trainer_node [_param:=value ...]   (_describe:=true lists them for an "
                  "algorithm's defaults)\nparameters (algorithm gail_vr's defaults):\n%s",
                  gail_vr::describeTrainerParams().c_str());
      return 0;
    }
  ros::init(argc, argv, "trainer");
  ros::NodeHandle nh, pnh("~");
  try {
    gail_vr::TrainerRos trainer(nh, pnh);
    return trainer.run();
  } catch (const gail_vr::ConfigError& e) {
    ROS_FATAL("%s: %s", ros::this_node::getName().c_str(), e.what());
    return 2;
  } catch (const std::exception& e) {
    ROS_FATAL("%s: %s", ros::this_node::getName().c_str(), e.what());
    return 1;
  }
}
