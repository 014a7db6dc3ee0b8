# Sourced by the scripts that start ROS nodes. ROS 1 has no authentication: anyone who reaches
# the master or a node can step the simulator, feed demonstrations or call the trainer's
# services. Unless the caller set them, the master listens and every node advertises itself on
# the loopback interface only (README, "Network").
export ROS_IP=${ROS_IP:-127.0.0.1}
export ROS_MASTER_URI=${ROS_MASTER_URI:-http://127.0.0.1:11311}
