#include "gail_vr/sim/mujoco_env.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace gail_vr {

namespace {
void throwingError(const char* msg) { throw std::runtime_error(std::string("MuJoCo error: ") + msg); }
// MuJoCo also counts every warning in mjData::warning, which is what the envs read; printing
// is only for a human, once per process to avoid flooding a log from a diverging env.
void quietWarning(const char* msg) {
  static std::once_flag once;
  std::call_once(once,
                 [msg] { std::fprintf(stderr, "MuJoCo warning (further ones are counted, not printed): %s\n", msg); });
}
}  // namespace

void installMujocoHandlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    mju_user_error = throwingError;
    mju_user_warning = quietWarning;
  });
}

ModelPtr loadModel(const std::string& path) {
  installMujocoHandlers();
  char error[1024] = "";
  mjModel* m = mj_loadXML(path.c_str(), nullptr, error, sizeof error);
  if (!m) throw std::runtime_error("cannot load model '" + path + "': " + error);
  return ModelPtr(m, MjModelDeleter());
}

MujocoEnv::MujocoEnv(ModelPtr model, std::shared_ptr<const Task> task, uint64_t seed, int max_episode_steps,
                     double reset_noise_scale)
    : model_(std::move(model)),
      task_(std::move(task)),
      data_(mj_makeData(model_.get())),
      rng_(seed),
      max_episode_steps_(max_episode_steps > 0 ? max_episode_steps : task_->defaultMaxEpisodeSteps()),
      obs_dim_(task_->obsDim(model_.get())),
      reset_noise_scale_(reset_noise_scale) {
  if (!data_) throw std::runtime_error("mj_makeData failed");
}

int MujocoEnv::badWarnings() const {
  return data_->warning[mjWARN_BADQPOS].number + data_->warning[mjWARN_BADQVEL].number +
         data_->warning[mjWARN_BADQACC].number;
}

void MujocoEnv::reset(Eigen::Ref<Eigen::VectorXd> obs) {
  const mjModel* m = model_.get();
  mjData* d = data_.get();
  mj_resetData(m, d);  // also clears the warning counters
  task_->resetNoise(m, d, rng_, reset_noise_scale_);
  mj_forward(m, d);
  episode_step_ = 0;
  task_->observe(m, d, obs.data());
}

MujocoEnv::Result MujocoEnv::step(const Eigen::Ref<const Eigen::VectorXd>& action, Eigen::Ref<Eigen::VectorXd> obs) {
  const mjModel* m = model_.get();
  mjData* d = data_.get();
  const int bad_before = badWarnings();
  const TaskStep ts = task_->step(m, d, action.data());
  task_->observe(m, d, obs.data());
  Result r;
  r.reward = ts.reward;
  r.terminated = ts.terminated;
  ++episode_step_;
  // MuJoCo resets mjData itself on a bad qpos/qvel/qacc: the episode is over either way.
  r.diverged = badWarnings() != bad_before || !std::isfinite(r.reward) || !obs.allFinite();
  r.truncated = !r.terminated && (r.diverged || episode_step_ >= max_episode_steps_);
  return r;
}

std::string MujocoEnv::saveState() const {
  const mjModel* m = model_.get();
  const mjData* d = data_.get();
  std::string out;
  auto put = [&out](const void* p, size_t n) { out.append(static_cast<const char*>(p), n); };
  put(&d->time, sizeof(double));
  put(d->qpos, sizeof(double) * m->nq);
  put(d->qvel, sizeof(double) * m->nv);
  put(d->act, sizeof(double) * m->na);
  put(d->ctrl, sizeof(double) * m->nu);
  put(d->qacc_warmstart, sizeof(double) * m->nv);
  put(&episode_step_, sizeof(int));
  out += rng_.state();
  return out;
}

void MujocoEnv::loadState(const std::string& state) {
  const mjModel* m = model_.get();
  mjData* d = data_.get();
  const size_t doubles = 1 + m->nq + 2 * m->nv + m->na + m->nu;
  const size_t fixed = doubles * sizeof(double) + sizeof(int);
  if (state.size() <= fixed) throw std::invalid_argument("MujocoEnv::loadState: state too short for this model");
  const char* p = state.data();
  auto take = [&p](void* dst, size_t n) {
    std::memcpy(dst, p, n);
    p += n;
  };
  mj_resetData(m, d);
  take(&d->time, sizeof(double));
  take(d->qpos, sizeof(double) * m->nq);
  take(d->qvel, sizeof(double) * m->nv);
  take(d->act, sizeof(double) * m->na);
  take(d->ctrl, sizeof(double) * m->nu);
  take(d->qacc_warmstart, sizeof(double) * m->nv);
  take(&episode_step_, sizeof(int));
  rng_.setState(state.substr(fixed));
  // mj_forward uses and overwrites the solver's warm start: put the saved one back after it,
  // so that the next mj_step starts exactly where the saved run would have.
  const std::vector<mjtNum> warmstart(d->qacc_warmstart, d->qacc_warmstart + m->nv);
  mj_forward(m, d);
  std::copy(warmstart.begin(), warmstart.end(), d->qacc_warmstart);
}

}  // namespace gail_vr
