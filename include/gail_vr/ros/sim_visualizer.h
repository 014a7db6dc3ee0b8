#pragma once
// rviz output of one simulated environment (env 0 of a simulator node):
//   - joint_states (sensor_msgs/JointState, relative to nh): every hinge and slide joint, position
//     [rad|m], velocity [rad/s|m/s] and actuator effort [N m|N] (qfrc_actuator). Free and ball
//     joints are not joint states; they show up in tf.
//   - tf: every body relative to its parent body; frames <prefix>world and <prefix><body name>
//     (unnamed bodies: <prefix>body_<id>).
//   - markers (visualization_msgs/MarkerArray on pnh, latched, published once): the model's
//     geoms, frame-locked to their body frames, so only tf has to move (see geomMarkers()).
// post() copies the few arrays it needs and returns; the messages are built and published on
// the visualizer's own thread, so the simulation loop pays for a copy only. A snapshot not yet
// published when the next one arrives is replaced (rviz wants the latest state, not every one).
#include <ros/ros.h>
#include <sensor_msgs/JointState.h>
#include <tf2_ros/transform_broadcaster.h>
#include <visualization_msgs/MarkerArray.h>

#include <condition_variable>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "gail_vr/sim/mujoco_env.h"

namespace gail_vr {

// tf frame of every body, world (body 0) first.
std::vector<std::string> bodyFrames(const mjModel* m, const std::string& prefix);

// One ADD marker per geom, frame-locked to its body frame with the geom's local pose, ns "geoms",
// id 3 * geom id + part, stamp 0 (latest transform), preceded by one DELETEALL marker that
// clears what an earlier run left in rviz. Shapes: sphere, box, cylinder and ellipsoid as
// themselves; a capsule as a cylinder (part 0) plus two end spheres (parts 1, 2); a plane as
// a 1 cm thick CUBE whose top face is the plane (half sizes 0, i.e. infinite, drawn 50 m);
// a mesh as a TRIANGLE_LIST. Not drawn: height fields and geoms whose alpha is 0.
visualization_msgs::MarkerArray geomMarkers(const mjModel* m, const std::vector<std::string>& body_frames);

class SimVisualizer {
public:
  SimVisualizer(ros::NodeHandle nh, ros::NodeHandle pnh, ModelPtr model, const std::string& frame_prefix);
  ~SimVisualizer();
  SimVisualizer(const SimVisualizer&) = delete;
  SimVisualizer& operator=(const SimVisualizer&) = delete;

  // Queues the state of d (qpos, qvel, qfrc_actuator, mocap) for publication with this stamp.
  void post(const mjData* d, const ros::Time& stamp);

  // Snapshots published so far (for tests and statistics).
  int64_t published() const;

private:
  struct Snapshot {
    std::vector<double> qpos, qvel, qfrc_actuator, mocap_pos, mocap_quat;
    ros::Time stamp;
  };
  void loop();
  void publish(const Snapshot& s);

  ModelPtr model_;
  DataPtr data_;  // kinematics of the snapshot (the env's own mjData is never touched here)
  std::vector<std::string> frames_;
  std::vector<int> state_joints_;  // hinge and slide joints, in MuJoCo order
  ros::Publisher joint_pub_, marker_pub_;
  tf2_ros::TransformBroadcaster tf_;
  sensor_msgs::JointState joint_msg_;
  std::vector<geometry_msgs::TransformStamped> transforms_;

  mutable std::mutex mutex_;
  std::condition_variable cv_;
  Snapshot pending_, working_;
  bool has_pending_ = false, stop_ = false;
  int64_t published_ = 0;
  std::thread thread_;
};

}  // namespace gail_vr
