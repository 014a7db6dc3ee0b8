#include "gail_vr/ros/sim_visualizer.h"

#include <algorithm>

namespace gail_vr {

namespace {

geometry_msgs::Quaternion toQuat(const mjtNum q[4]) {  // MuJoCo (w, x, y, z)
  geometry_msgs::Quaternion r;
  r.w = q[0];
  r.x = q[1];
  r.y = q[2];
  r.z = q[3];
  return r;
}

geometry_msgs::Point toPoint(const mjtNum p[3]) {
  geometry_msgs::Point r;
  r.x = p[0];
  r.y = p[1];
  r.z = p[2];
  return r;
}

// p + R(q) * (0, 0, dz): a point on the geom's local z axis, in the body frame.
geometry_msgs::Point alongZ(const mjtNum p[3], const mjtNum q[4], double dz) {
  const mjtNum local[3] = {0, 0, dz};
  mjtNum off[3];
  mju_rotVecQuat(off, local, q);
  const mjtNum r[3] = {p[0] + off[0], p[1] + off[1], p[2] + off[2]};
  return toPoint(r);
}

// MuJoCo's rendering rule: a material's colour wins over a geom's default grey.
std_msgs::ColorRGBA geomColor(const mjModel* m, int g) {
  const float* c = m->geom_rgba + 4 * g;
  const bool default_rgba = c[0] == 0.5f && c[1] == 0.5f && c[2] == 0.5f && c[3] == 1.0f;
  if (m->geom_matid[g] >= 0 && default_rgba) c = m->mat_rgba + 4 * m->geom_matid[g];
  std_msgs::ColorRGBA r;
  r.r = c[0];
  r.g = c[1];
  r.b = c[2];
  r.a = c[3];
  return r;
}

}  // namespace

std::vector<std::string> bodyFrames(const mjModel* m, const std::string& prefix) {
  std::vector<std::string> frames;
  for (int b = 0; b < m->nbody; ++b) {
    const char* name = b == 0 ? "world" : mj_id2name(m, mjOBJ_BODY, b);  // body 0 is world, whatever its name
    frames.push_back(prefix + (name && *name ? std::string(name) : "body_" + std::to_string(b)));
  }
  return frames;
}

visualization_msgs::MarkerArray geomMarkers(const mjModel* m, const std::vector<std::string>& body_frames) {
  using visualization_msgs::Marker;
  visualization_msgs::MarkerArray out;
  Marker clear;
  clear.action = Marker::DELETEALL;
  clear.header.frame_id = body_frames.at(0);
  clear.ns = "geoms";
  out.markers.push_back(clear);

  for (int g = 0; g < m->ngeom; ++g) {
    const std_msgs::ColorRGBA color = geomColor(m, g);
    if (color.a <= 0.0f) continue;
    const mjtNum* size = m->geom_size + 3 * g;
    const mjtNum* pos = m->geom_pos + 3 * g;
    const mjtNum* quat = m->geom_quat + 4 * g;
    Marker mk;
    mk.header.frame_id = body_frames.at(size_t(m->geom_bodyid[g]));
    mk.header.stamp = ros::Time(0);
    mk.ns = "geoms";
    mk.id = 3 * g;
    mk.action = Marker::ADD;
    mk.frame_locked = true;
    mk.pose.position = toPoint(pos);
    mk.pose.orientation = toQuat(quat);
    mk.color = color;
    mk.scale.x = mk.scale.y = mk.scale.z = 1.0;
    switch (m->geom_type[g]) {
      case mjGEOM_PLANE: {
        const double thickness = 0.01;
        mk.type = Marker::CUBE;
        mk.scale.x = 2 * (size[0] > 0 ? size[0] : 50.0);
        mk.scale.y = 2 * (size[1] > 0 ? size[1] : 50.0);
        mk.scale.z = thickness;
        mk.pose.position = alongZ(pos, quat, -thickness / 2);
        break;
      }
      case mjGEOM_SPHERE:
        mk.type = Marker::SPHERE;
        mk.scale.x = mk.scale.y = mk.scale.z = 2 * size[0];
        break;
      case mjGEOM_ELLIPSOID:
        mk.type = Marker::SPHERE;
        mk.scale.x = 2 * size[0];
        mk.scale.y = 2 * size[1];
        mk.scale.z = 2 * size[2];
        break;
      case mjGEOM_BOX:
        mk.type = Marker::CUBE;
        mk.scale.x = 2 * size[0];
        mk.scale.y = 2 * size[1];
        mk.scale.z = 2 * size[2];
        break;
      case mjGEOM_CYLINDER:
      case mjGEOM_CAPSULE:  // size: radius, half length along the geom's z
        mk.type = Marker::CYLINDER;
        mk.scale.x = mk.scale.y = 2 * size[0];
        mk.scale.z = 2 * size[1];
        break;
      case mjGEOM_MESH: {
        const int mesh = m->geom_dataid[g];
        if (mesh < 0) continue;
        mk.type = Marker::TRIANGLE_LIST;
        const float* vert = m->mesh_vert + 3 * m->mesh_vertadr[mesh];  // in the geom frame
        const int* face = m->mesh_face + 3 * m->mesh_faceadr[mesh];
        mk.points.reserve(size_t(3 * m->mesh_facenum[mesh]));
        for (int f = 0; f < 3 * m->mesh_facenum[mesh]; ++f) {
          const float* v = vert + 3 * face[f];
          geometry_msgs::Point p;
          p.x = v[0];
          p.y = v[1];
          p.z = v[2];
          mk.points.push_back(p);
        }
        break;
      }
      default:
        continue;  // height fields and anything newer
    }
    out.markers.push_back(mk);
    if (m->geom_type[g] == mjGEOM_CAPSULE) {
      for (int end = 0; end < 2; ++end) {
        Marker cap = mk;
        cap.id = 3 * g + 1 + end;
        cap.type = Marker::SPHERE;
        cap.scale.x = cap.scale.y = cap.scale.z = 2 * size[0];
        cap.pose.position = alongZ(pos, quat, end == 0 ? size[1] : -size[1]);
        out.markers.push_back(cap);
      }
    }
  }
  return out;
}

SimVisualizer::SimVisualizer(ros::NodeHandle nh, ros::NodeHandle pnh, ModelPtr model, const std::string& frame_prefix)
    : model_(std::move(model)), data_(mj_makeData(model_.get())), frames_(bodyFrames(model_.get(), frame_prefix)) {
  if (!data_) throw std::runtime_error("SimVisualizer: mj_makeData failed");
  const mjModel* m = model_.get();
  for (int j = 0; j < m->njnt; ++j) {
    if (m->jnt_type[j] != mjJNT_HINGE && m->jnt_type[j] != mjJNT_SLIDE) continue;
    state_joints_.push_back(j);
    const char* name = mj_id2name(m, mjOBJ_JOINT, j);
    joint_msg_.name.push_back(name && *name ? name : "joint_" + std::to_string(j));
  }
  joint_msg_.position.resize(state_joints_.size());
  joint_msg_.velocity.resize(state_joints_.size());
  joint_msg_.effort.resize(state_joints_.size());
  transforms_.resize(size_t(std::max(0, m->nbody - 1)));
  for (int b = 1; b < m->nbody; ++b) {
    geometry_msgs::TransformStamped& t = transforms_[size_t(b - 1)];
    t.header.frame_id = frames_[size_t(m->body_parentid[b])];
    t.child_frame_id = frames_[size_t(b)];
  }
  for (Snapshot* s : {&pending_, &working_}) {
    s->qpos.resize(size_t(m->nq));
    s->qvel.resize(size_t(m->nv));
    s->qfrc_actuator.resize(size_t(m->nv));
    s->mocap_pos.resize(size_t(3 * m->nmocap));
    s->mocap_quat.resize(size_t(4 * m->nmocap));
  }
  joint_pub_ = nh.advertise<sensor_msgs::JointState>("joint_states", 10);
  marker_pub_ = pnh.advertise<visualization_msgs::MarkerArray>("markers", 1, /*latch=*/true);
  marker_pub_.publish(geomMarkers(m, frames_));
  thread_ = std::thread([this] { loop(); });
}

SimVisualizer::~SimVisualizer() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  cv_.notify_one();
  thread_.join();
}

void SimVisualizer::post(const mjData* d, const ros::Time& stamp) {
  const mjModel* m = model_.get();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    std::copy(d->qpos, d->qpos + m->nq, pending_.qpos.begin());
    std::copy(d->qvel, d->qvel + m->nv, pending_.qvel.begin());
    std::copy(d->qfrc_actuator, d->qfrc_actuator + m->nv, pending_.qfrc_actuator.begin());
    std::copy(d->mocap_pos, d->mocap_pos + 3 * m->nmocap, pending_.mocap_pos.begin());
    std::copy(d->mocap_quat, d->mocap_quat + 4 * m->nmocap, pending_.mocap_quat.begin());
    pending_.stamp = stamp;
    has_pending_ = true;
  }
  cv_.notify_one();
}

int64_t SimVisualizer::published() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return published_;
}

void SimVisualizer::loop() {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    cv_.wait(lock, [this] { return stop_ || has_pending_; });
    if (stop_) return;
    std::swap(pending_, working_);  // vectors swap their buffers: no allocation
    has_pending_ = false;
    lock.unlock();
    publish(working_);
    lock.lock();
    ++published_;
  }
}

void SimVisualizer::publish(const Snapshot& s) {
  const mjModel* m = model_.get();
  mjData* d = data_.get();
  std::copy(s.qpos.begin(), s.qpos.end(), d->qpos);
  std::copy(s.mocap_pos.begin(), s.mocap_pos.end(), d->mocap_pos);
  std::copy(s.mocap_quat.begin(), s.mocap_quat.end(), d->mocap_quat);
  mj_kinematics(m, d);

  joint_msg_.header.stamp = s.stamp;
  for (size_t k = 0; k < state_joints_.size(); ++k) {
    const int j = state_joints_[k];
    joint_msg_.position[k] = s.qpos[size_t(m->jnt_qposadr[j])];
    joint_msg_.velocity[k] = s.qvel[size_t(m->jnt_dofadr[j])];
    joint_msg_.effort[k] = s.qfrc_actuator[size_t(m->jnt_dofadr[j])];
  }
  joint_pub_.publish(joint_msg_);

  for (int b = 1; b < m->nbody; ++b) {
    const int p = m->body_parentid[b];
    // Pose of b in its parent's frame: R_p^T (x_b - x_p), q_p^-1 q_b.
    mjtNum dx[3], rel[3], qinv[4], qrel[4];
    mju_sub3(dx, d->xpos + 3 * b, d->xpos + 3 * p);
    mju_rotVecMatT(rel, dx, d->xmat + 9 * p);
    mju_negQuat(qinv, d->xquat + 4 * p);
    mju_mulQuat(qrel, qinv, d->xquat + 4 * b);
    mju_normalize4(qrel);
    geometry_msgs::TransformStamped& t = transforms_[size_t(b - 1)];
    t.header.stamp = s.stamp;
    t.transform.translation.x = rel[0];
    t.transform.translation.y = rel[1];
    t.transform.translation.z = rel[2];
    t.transform.rotation = toQuat(qrel);
  }
  if (!transforms_.empty()) tf_.sendTransform(transforms_);
}

}  // namespace gail_vr
