// The eight benchmark tasks with the published semantics of their Gymnasium v4 environments.
//
// Tasks are stateless and model-free: every call receives the model, so one task object may be
// shared by many environments (and threads). Model sizes and the names a task needs are checked
// once, in obsDim(), which the environment calls at construction; the per-step functions do not
// re-check. Body and site ids are looked up by name on use (mj_name2id is a scan over a handful
// of names here, negligible next to frame_skip physics steps).
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "gail_vr/core/rng.h"
#include "gail_vr/sim/task.h"

namespace gail_vr {

// ------------------------------------------------------------------------------ free functions

void Task::simulate(const mjModel* m, mjData* d, const double* action) const {
  // Raw action: MuJoCo clamps to ctrlrange inside mj_fwdActuation without touching d->ctrl.
  std::copy(action, action + m->nu, d->ctrl);
  for (int i = 0; i < frameSkip(); ++i) mj_step(m, d);
  mj_rnePostConstraint(m, d);  // fills cacc, cfrc_int, cfrc_ext (zero otherwise)
}

double controlCost(const double* action, int n) {
  double s = 0;
  for (int i = 0; i < n; ++i) s += action[i] * action[i];
  return s;
}

std::string defaultModelPath(const std::string& model_dir, const std::string& task) {
  return model_dir + "/" + task + ".xml";
}

namespace {

// ------------------------------------------------------------------------------ helpers

double clip(double v, double lo, double hi) { return std::min(std::max(v, lo), hi); }

bool allFinite(const double* v, int n) {
  for (int i = 0; i < n; ++i)
    if (!std::isfinite(v[i])) return false;
  return true;
}

// dst[0..n) = clip(src[0..n), -bound, bound); returns dst + n.
double* copyClipped(const double* src, int n, double bound, double* dst) {
  for (int i = 0; i < n; ++i) dst[i] = clip(src[i], -bound, bound);
  return dst + n;
}

double* copyRange(const double* src, int n, double* dst) { return std::copy(src, src + n, dst); }

// The tasks' reset draws (uniform or normal noise of a task's scale), in a fixed order: all qpos entries first, then
// all qvel entries. mj_resetData has already set qpos = qpos0 and qvel = 0.
void addUniformQpos(const mjModel* m, mjData* d, Rng& rng, double scale) {
  for (int i = 0; i < m->nq; ++i) d->qpos[i] += rng.uniform(-scale, scale);
}
void addUniformQvel(const mjModel* m, mjData* d, Rng& rng, double scale) {
  for (int i = 0; i < m->nv; ++i) d->qvel[i] += rng.uniform(-scale, scale);
}
void addNormalQvel(const mjModel* m, mjData* d, Rng& rng, double scale) {
  for (int i = 0; i < m->nv; ++i) d->qvel[i] += scale * rng.normal();
}

int bodyId(const mjModel* m, const char* name) { return mj_name2id(m, mjOBJ_BODY, name); }
int siteId(const mjModel* m, const char* name) { return mj_name2id(m, mjOBJ_SITE, name); }

// Fail fast on a model that does not fit the task's index layout (observe/step would read out of
// bounds otherwise).
void requireSizes(const mjModel* m, const std::string& task, int nq, int nv, int nu) {
  if (m->nq != nq || m->nv != nv || m->nu != nu)
    throw std::invalid_argument("task " + task + " needs a model with nq=" + std::to_string(nq) +
                                ", nv=" + std::to_string(nv) + ", nu=" + std::to_string(nu) +
                                "; got nq=" + std::to_string(m->nq) + ", nv=" + std::to_string(m->nv) +
                                ", nu=" + std::to_string(m->nu));
}
void requireBody(const mjModel* m, const std::string& task, const char* name) {
  if (bodyId(m, name) < 0) throw std::invalid_argument("task " + task + " needs a body named '" + name + "'");
}
void requireSite(const mjModel* m, const std::string& task, const char* name) {
  if (siteId(m, name) < 0) throw std::invalid_argument("task " + task + " needs a site named '" + name + "'");
}

double stepDt(const mjModel* m, int frame_skip) { return m->opt.timestep * frame_skip; }

// ------------------------------------------------------------------------------ HalfCheetah

// half_cheetah (HalfCheetah-v4), nq = nv = 9, nu = 6, frame_skip 5, dt 0.05.
// Observation (17):
//   [0..7]   qpos[1..8]: rootz (relative to 0.7), rooty, bthigh, bshin, bfoot, fthigh, fshin, ffoot
//   [8..16]  qvel[0..8]: rootx, rootz, rooty, bthigh, bshin, bfoot, fthigh, fshin, ffoot velocities
// Action (6), ±1: bthigh, bshin, bfoot, fthigh, fshin, ffoot (gears 120, 90, 60, 120, 60, 30).
// Reward: vx - 0.1·ctrl2, vx = (qpos[0]_after - qpos[0]_before)/dt.
// Termination: never.
// Reset: qpos = qpos0 + U(±0.1), qvel = 0.1·N(0, 1).
class HalfCheetahTask : public Task {
public:
  std::string name() const override { return "half_cheetah"; }
  int frameSkip() const override { return 5; }
  int obsDim(const mjModel* m) const override {
    requireSizes(m, name(), 9, 9, 6);
    return 17;
  }
  void resetNoise(const mjModel* m, mjData* d, Rng& rng, double scale) const override {
    addUniformQpos(m, d, rng, scale * 0.1);
    addNormalQvel(m, d, rng, scale * 0.1);
  }
  void observe(const mjModel* m, const mjData* d, double* obs) const override {
    obs = copyRange(d->qpos + 1, m->nq - 1, obs);
    copyRange(d->qvel, m->nv, obs);
  }
  TaskStep step(const mjModel* m, mjData* d, const double* action) const override {
    const double x_before = d->qpos[0];
    simulate(m, d, action);
    const double vx = (d->qpos[0] - x_before) / stepDt(m, frameSkip());
    TaskStep r;
    r.reward = vx - 0.1 * controlCost(action, m->nu);
    return r;
  }
};

// ------------------------------------------------------------------------------ Hopper

// hopper (Hopper-v4), nq = nv = 6, nu = 3, frame_skip 4, dt 0.008.
// Observation (11):
//   [0]      qpos[1]  torso height z (rootz has ref 1.25, so this is the world z)
//   [1]      qpos[2]  torso pitch (rooty)
//   [2..4]   qpos[3..5] thigh, leg, foot joint angles
//   [5..10]  clip(qvel[0..5], ±10): rootx, rootz, rooty, thigh, leg, foot velocities
// Action (3), ±1, gear 200: thigh, leg, foot.
// Reward: vx + 1 - 1e-3·ctrl2 (vx from qpos[0]); the healthy reward 1 is paid on every step,
//   the terminating one included.
// Termination: unless healthy after the step, healthy iff z = qpos[1] > 0.7, |qpos[2]| < 0.2 and
//   every entry of qpos[2..5] and of the unclipped qvel[0..5] is strictly inside (-100, 100)
//   (a NaN fails every test, so a non-finite state is unhealthy).
// Reset: qpos = qpos0 + U(±5e-3), qvel = U(±5e-3).
class HopperTask : public Task {
public:
  bool canTerminate() const override { return true; }
  std::string name() const override { return "hopper"; }
  int frameSkip() const override { return 4; }
  int obsDim(const mjModel* m) const override {
    requireSizes(m, name(), 6, 6, 3);
    return 11;
  }
  void resetNoise(const mjModel* m, mjData* d, Rng& rng, double scale) const override {
    addUniformQpos(m, d, rng, scale * 5e-3);
    addUniformQvel(m, d, rng, scale * 5e-3);
  }
  void observe(const mjModel* m, const mjData* d, double* obs) const override {
    obs = copyRange(d->qpos + 1, m->nq - 1, obs);
    copyClipped(d->qvel, m->nv, 10.0, obs);
  }
  TaskStep step(const mjModel* m, mjData* d, const double* action) const override {
    const double x_before = d->qpos[0];
    simulate(m, d, action);
    const double vx = (d->qpos[0] - x_before) / stepDt(m, frameSkip());
    TaskStep r;
    r.reward = (vx + 1.0) - 1e-3 * controlCost(action, m->nu);
    r.terminated = !healthy(m, d);
    return r;
  }

private:
  static bool healthy(const mjModel* m, const mjData* d) {
    const double z = d->qpos[1], angle = d->qpos[2];
    if (!(z > 0.7) || !(angle > -0.2 && angle < 0.2)) return false;
    for (int i = 2; i < m->nq; ++i)
      if (!(d->qpos[i] > -100.0 && d->qpos[i] < 100.0)) return false;
    for (int i = 0; i < m->nv; ++i)
      if (!(d->qvel[i] > -100.0 && d->qvel[i] < 100.0)) return false;
    return true;
  }
};

// ------------------------------------------------------------------------------ Walker2d

// walker2d (Walker2d-v4), nq = nv = 9, nu = 6, frame_skip 4, dt 0.008.
// Observation (17):
//   [0]      qpos[1]  torso height z (rootz has ref 1.25)
//   [1]      qpos[2]  torso pitch (rooty)
//   [2..7]   qpos[3..8] thigh, leg, foot (right), thigh_left, leg_left, foot_left angles
//   [8..16]  clip(qvel[0..8], ±10)
// Action (6), ±1, gear 100: thigh, leg, foot, thigh_left, leg_left, foot_left.
// Reward: vx + 1 - 1e-3·ctrl2 (vx from qpos[0]); the healthy reward is paid on the terminating
//   step too.
// Termination: unless healthy after the step, healthy iff 0.8 < z = qpos[1] < 2.0 and
//   -1 < qpos[2] < 1 (strict; NaN is unhealthy).
// Reset: qpos = qpos0 + U(±5e-3), qvel = U(±5e-3).
class Walker2dTask : public Task {
public:
  bool canTerminate() const override { return true; }
  std::string name() const override { return "walker2d"; }
  int frameSkip() const override { return 4; }
  int obsDim(const mjModel* m) const override {
    requireSizes(m, name(), 9, 9, 6);
    return 17;
  }
  void resetNoise(const mjModel* m, mjData* d, Rng& rng, double scale) const override {
    addUniformQpos(m, d, rng, scale * 5e-3);
    addUniformQvel(m, d, rng, scale * 5e-3);
  }
  void observe(const mjModel* m, const mjData* d, double* obs) const override {
    obs = copyRange(d->qpos + 1, m->nq - 1, obs);
    copyClipped(d->qvel, m->nv, 10.0, obs);
  }
  TaskStep step(const mjModel* m, mjData* d, const double* action) const override {
    const double x_before = d->qpos[0];
    simulate(m, d, action);
    const double vx = (d->qpos[0] - x_before) / stepDt(m, frameSkip());
    TaskStep r;
    r.reward = (vx + 1.0) - 1e-3 * controlCost(action, m->nu);
    const double z = d->qpos[1], angle = d->qpos[2];
    r.terminated = !(z > 0.8 && z < 2.0 && angle > -1.0 && angle < 1.0);
    return r;
  }
};

// ------------------------------------------------------------------------------ Ant

// ant (Ant-v4, use_contact_forces=False), nq = 15, nv = 14, nu = 8, frame_skip 5, dt 0.05.
// Observation (27):
//   [0]      qpos[2]  torso z
//   [1..4]   qpos[3..6] torso orientation quaternion (w, x, y, z), as stored (not renormalized)
//   [5..12]  qpos[7..14] hip_1, ankle_1, hip_2, ankle_2, hip_3, ankle_3, hip_4, ankle_4
//   [13..18] qvel[0..5] free joint: linear velocity (world x, y, z), angular velocity (local)
//   [19..26] qvel[6..13] hinge velocities in the qpos order above
// Action (8), ±1, gear 150, actuator order hip_4, ankle_4, hip_1, ankle_1, hip_2, ankle_2, hip_3,
//   ankle_3 (not the joint order).
// Reward: vx + 1 - 0.5·ctrl2 with x = xpos of body "torso" (x_before read before stepping,
//   x_after right after: body positions lag qpos by one substep, as in the reference).
// Termination: unless healthy after the step, healthy iff qpos and qvel are all finite and
//   0.2 <= qpos[2] <= 1.0 (inclusive).
// Reset: qpos = qpos0 + U(±0.1) (the quaternion too, as in the reference), qvel = 0.1·N(0, 1).
class AntTask : public Task {
public:
  bool canTerminate() const override { return true; }
  std::string name() const override { return "ant"; }
  int frameSkip() const override { return 5; }
  int obsDim(const mjModel* m) const override {
    requireSizes(m, name(), 15, 14, 8);
    requireBody(m, name(), "torso");
    return 27;
  }
  void resetNoise(const mjModel* m, mjData* d, Rng& rng, double scale) const override {
    addUniformQpos(m, d, rng, scale * 0.1);
    addNormalQvel(m, d, rng, scale * 0.1);
  }
  void observe(const mjModel* m, const mjData* d, double* obs) const override {
    obs = copyRange(d->qpos + 2, m->nq - 2, obs);
    copyRange(d->qvel, m->nv, obs);
  }
  TaskStep step(const mjModel* m, mjData* d, const double* action) const override {
    const int torso = bodyId(m, "torso");
    const double x_before = d->xpos[3 * torso];
    simulate(m, d, action);
    const double vx = (d->xpos[3 * torso] - x_before) / stepDt(m, frameSkip());
    TaskStep r;
    r.reward = (vx + 1.0) - 0.5 * controlCost(action, m->nu);
    const double z = d->qpos[2];
    const bool healthy = allFinite(d->qpos, m->nq) && allFinite(d->qvel, m->nv) && z >= 0.2 && z <= 1.0;
    r.terminated = !healthy;
    return r;
  }
};

// ------------------------------------------------------------------------------ Swimmer

// swimmer (Swimmer-v4), nq = nv = 5, nu = 2, frame_skip 4, dt 0.04.
// Observation (8):
//   [0]      qpos[2]  free_body_rot (heading)
//   [1..2]   qpos[3..4] motor1_rot, motor2_rot
//   [3..7]   qvel[0..4] slider1, slider2, free_body_rot, motor1_rot, motor2_rot velocities
// Action (2), ±1, gear 150: motor1_rot, motor2_rot.
// Reward: vx - 1e-4·ctrl2 (vx from qpos[0]).
// Termination: never.
// Reset: qpos = qpos0 + U(±0.1), qvel = U(±0.1).
class SwimmerTask : public Task {
public:
  std::string name() const override { return "swimmer"; }
  int frameSkip() const override { return 4; }
  int obsDim(const mjModel* m) const override {
    requireSizes(m, name(), 5, 5, 2);
    return 8;
  }
  void resetNoise(const mjModel* m, mjData* d, Rng& rng, double scale) const override {
    addUniformQpos(m, d, rng, scale * 0.1);
    addUniformQvel(m, d, rng, scale * 0.1);
  }
  void observe(const mjModel* m, const mjData* d, double* obs) const override {
    obs = copyRange(d->qpos + 2, m->nq - 2, obs);
    copyRange(d->qvel, m->nv, obs);
  }
  TaskStep step(const mjModel* m, mjData* d, const double* action) const override {
    const double x_before = d->qpos[0];
    simulate(m, d, action);
    const double vx = (d->qpos[0] - x_before) / stepDt(m, frameSkip());
    TaskStep r;
    r.reward = vx - 1e-4 * controlCost(action, m->nu);
    return r;
  }
};

// ------------------------------------------------------------------------------ Reacher

// reacher (Reacher-v4), nq = nv = 4, nu = 2, frame_skip 2, dt 0.02, episode length 50.
// Observation (11):
//   [0..1]   cos(qpos[0]), cos(qpos[1])  arm joint0, joint1
//   [2..3]   sin(qpos[0]), sin(qpos[1])
//   [4..5]   qpos[2..3]  target world x, y (target_x/target_y have ref 0.1/-0.1)
//   [6..7]   qvel[0..1]  arm joint velocities
//   [8..10]  xpos(fingertip) - xpos(target), world x, y, z
// Action (2), ±1, gear 200: joint0, joint1.
// Reward: -||xpos(fingertip) - xpos(target)|| - ctrl2, computed BEFORE stepping (from the body
//   positions the previous step or the reset's mj_forward left in mjData).
// Termination: never.
// Reset: qpos = qpos0 + U(±0.1) (all 4 entries), then the goal qpos[2..3] is redrawn as
//   U(±0.2)^2 until its norm is < 0.2 (uniform in the disk); qvel = U(±0.005) for all 4 entries,
//   then the target's qvel[2..3] set to 0.
class ReacherTask : public Task {
public:
  std::string name() const override { return "reacher"; }
  int frameSkip() const override { return 2; }
  int defaultMaxEpisodeSteps() const override { return 50; }
  int obsDim(const mjModel* m) const override {
    requireSizes(m, name(), 4, 4, 2);
    requireBody(m, name(), "fingertip");
    requireBody(m, name(), "target");
    return 11;
  }
  void resetNoise(const mjModel* m, mjData* d, Rng& rng, double scale) const override {
    addUniformQpos(m, d, rng, scale * 0.1);
    double gx, gy;
    do {
      gx = rng.uniform(-0.2, 0.2);
      gy = rng.uniform(-0.2, 0.2);
    } while (!(std::sqrt(gx * gx + gy * gy) < 0.2));
    d->qpos[m->nq - 2] = gx;
    d->qpos[m->nq - 1] = gy;
    addUniformQvel(m, d, rng, scale * 0.005);
    d->qvel[m->nv - 2] = 0;
    d->qvel[m->nv - 1] = 0;
  }
  void observe(const mjModel* m, const mjData* d, double* obs) const override {
    obs[0] = std::cos(d->qpos[0]);
    obs[1] = std::cos(d->qpos[1]);
    obs[2] = std::sin(d->qpos[0]);
    obs[3] = std::sin(d->qpos[1]);
    obs[4] = d->qpos[2];
    obs[5] = d->qpos[3];
    obs[6] = d->qvel[0];
    obs[7] = d->qvel[1];
    const double* tip = d->xpos + 3 * bodyId(m, "fingertip");
    const double* target = d->xpos + 3 * bodyId(m, "target");
    for (int k = 0; k < 3; ++k) obs[8 + k] = tip[k] - target[k];
  }
  TaskStep step(const mjModel* m, mjData* d, const double* action) const override {
    const double* tip = d->xpos + 3 * bodyId(m, "fingertip");
    const double* target = d->xpos + 3 * bodyId(m, "target");
    double dist2 = 0;
    for (int k = 0; k < 3; ++k) dist2 += (tip[k] - target[k]) * (tip[k] - target[k]);
    TaskStep r;
    r.reward = -std::sqrt(dist2) - controlCost(action, m->nu);
    simulate(m, d, action);
    return r;
  }
};

// ------------------------------------------------------------------------------ InvertedPendulum

// inverted_pendulum (InvertedPendulum-v4), nq = nv = 2, nu = 1, frame_skip 2, dt 0.04.
// Observation (4):
//   [0]      qpos[0]  cart position (slider)
//   [1]      qpos[1]  pole angle (hinge)
//   [2..3]   qvel[0..1] cart and pole velocities
// Action (1), ±3 (the model's ctrlrange), gear 100: slider force.
// Reward: +1 every step, the terminating one included.
// Termination: the observation after the step is not finite, or |qpos[1]| > 0.2.
// Reset: qpos = qpos0 + U(±0.01), qvel = U(±0.01).
class InvertedPendulumTask : public Task {
public:
  bool canTerminate() const override { return true; }
  std::string name() const override { return "inverted_pendulum"; }
  int frameSkip() const override { return 2; }
  int obsDim(const mjModel* m) const override {
    requireSizes(m, name(), 2, 2, 1);
    return 4;
  }
  void resetNoise(const mjModel* m, mjData* d, Rng& rng, double scale) const override {
    addUniformQpos(m, d, rng, scale * 0.01);
    addUniformQvel(m, d, rng, scale * 0.01);
  }
  void observe(const mjModel* m, const mjData* d, double* obs) const override {
    obs = copyRange(d->qpos, m->nq, obs);
    copyRange(d->qvel, m->nv, obs);
  }
  TaskStep step(const mjModel* m, mjData* d, const double* action) const override {
    simulate(m, d, action);
    TaskStep r;
    r.reward = 1.0;
    r.terminated = !allFinite(d->qpos, m->nq) || !allFinite(d->qvel, m->nv) || std::abs(d->qpos[1]) > 0.2;
    return r;
  }
};

// ------------------------------------------------------------------------------ InvertedDoublePendulum

// inverted_double_pendulum (InvertedDoublePendulum-v4), nq = nv = 3, nu = 1, frame_skip 5, dt 0.05.
// Observation (11):
//   [0]      qpos[0]  cart position (slider)
//   [1..2]   sin(qpos[1]), sin(qpos[2])  hinge (pole), hinge2 (pole2 relative to pole)
//   [3..4]   cos(qpos[1]), cos(qpos[2])
//   [5..7]   clip(qvel[0..2], ±10)
//   [8..10]  clip(qfrc_constraint[0..2], ±10)  (non-zero near the slider limits)
// Action (1), ±1, gear 500: slider force.
// Reward: 10 - (0.01·x_tip² + (z_tip - 2)²) - (1e-3·qvel[1]² + 5e-3·qvel[2]²), with
//   (x_tip, ·, z_tip) = site_xpos of site "tip" (site 0) after the step. The alive bonus 10 is
//   paid on the terminating step too; there is no control cost.
// Termination: z_tip <= 1.
// Reset: qpos = qpos0 + U(±0.1), qvel = 0.1·N(0, 1).
class InvertedDoublePendulumTask : public Task {
public:
  bool canTerminate() const override { return true; }
  std::string name() const override { return "inverted_double_pendulum"; }
  int frameSkip() const override { return 5; }
  int obsDim(const mjModel* m) const override {
    requireSizes(m, name(), 3, 3, 1);
    requireSite(m, name(), "tip");
    return 11;
  }
  void resetNoise(const mjModel* m, mjData* d, Rng& rng, double scale) const override {
    addUniformQpos(m, d, rng, scale * 0.1);
    addNormalQvel(m, d, rng, scale * 0.1);
  }
  void observe(const mjModel* m, const mjData* d, double* obs) const override {
    obs[0] = d->qpos[0];
    obs[1] = std::sin(d->qpos[1]);
    obs[2] = std::sin(d->qpos[2]);
    obs[3] = std::cos(d->qpos[1]);
    obs[4] = std::cos(d->qpos[2]);
    obs = copyClipped(d->qvel, m->nv, 10.0, obs + 5);
    copyClipped(d->qfrc_constraint, m->nv, 10.0, obs);
  }
  TaskStep step(const mjModel* m, mjData* d, const double* action) const override {
    simulate(m, d, action);
    const double* tip = d->site_xpos + 3 * siteId(m, "tip");
    const double x = tip[0], z = tip[2];
    const double v1 = d->qvel[1], v2 = d->qvel[2];
    const double dist_penalty = 0.01 * x * x + (z - 2) * (z - 2);
    const double vel_penalty = 1e-3 * v1 * v1 + 5e-3 * v2 * v2;
    TaskStep r;
    r.reward = 10.0 - dist_penalty - vel_penalty;
    r.terminated = z <= 1.0;
    return r;
  }
};

}  // namespace

// ------------------------------------------------------------------------------ registry

std::vector<std::string> taskNames() {
  return {"half_cheetah", "hopper",  "walker2d",          "ant",
          "swimmer",      "reacher", "inverted_pendulum", "inverted_double_pendulum"};
}

std::shared_ptr<const Task> makeTask(const std::string& name) {
  if (name == "half_cheetah") return std::make_shared<HalfCheetahTask>();
  if (name == "hopper") return std::make_shared<HopperTask>();
  if (name == "walker2d") return std::make_shared<Walker2dTask>();
  if (name == "ant") return std::make_shared<AntTask>();
  if (name == "swimmer") return std::make_shared<SwimmerTask>();
  if (name == "reacher") return std::make_shared<ReacherTask>();
  if (name == "inverted_pendulum") return std::make_shared<InvertedPendulumTask>();
  if (name == "inverted_double_pendulum") return std::make_shared<InvertedDoublePendulumTask>();
  std::string valid;
  for (const std::string& n : taskNames()) valid += (valid.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown task '" + name + "'; valid names: " + valid);
}

}  // namespace gail_vr
