#include "gail_vr/sim/mujoco_vec_env.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace gail_vr {

uint64_t envSeed(uint64_t seed, int e) {
  uint64_t z = seed + 0x9e3779b97f4a7c15ull * uint64_t(e + 1);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

void SimConfig::validate() const {
  auto require = [](bool ok, const std::string& what) {
    if (!ok) throw std::invalid_argument("invalid simulator config: " + what);
  };
  require(num_envs >= 1 && num_envs <= 4096, "num_envs must be in [1, 4096], got " + std::to_string(num_envs));
  require(num_threads >= 1 && num_threads <= 256,
          "num_threads must be in [1, 256], got " + std::to_string(num_threads));
  require(max_episode_steps >= 0,
          "max_episode_steps must be >= 0 (0: the task's own), got " + std::to_string(max_episode_steps));
  require(frame_skip >= 1, "frame_skip must be >= 1");
  require(reset_noise_scale >= 0 && reset_noise_scale <= 100,
          "reset_noise_scale must be in [0, 100], got " + std::to_string(reset_noise_scale));
  require(task != "urdf" || !model.empty(), "task 'urdf' needs a model (the URDF file)");
  if (task != "urdf") {
    const auto names = taskNames();
    bool known = false;
    for (const auto& n : names) known |= n == task;
    std::string list;
    for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
    require(known, "unknown task '" + task + "' (expected one of: " + list + ", urdf)");
    require(!model.empty() || !model_dir.empty(), "model_dir or model must be set");
  }
}

MujocoVecEnv::MujocoVecEnv(const SimConfig& config) : config_(config) {
  config_.validate();
  std::shared_ptr<const Task> task;
  std::string path = config_.model;
  if (config_.task == "urdf") {
    UrdfRobot robot = readUrdf(path, config_.urdf);
    model_ = compileUrdf(path, robot, config_.urdf);
    info_.observation_names = urdfObservationNames(model_.get());
    info_.warnings = robot.warnings;
    task = std::make_shared<UrdfTask>(std::move(robot), config_.frame_skip);
  } else {
    if (path.empty()) path = defaultModelPath(config_.model_dir, config_.task);
    model_ = loadModel(path);
    task = makeTask(config_.task);
  }
  for (int e = 0; e < config_.num_envs; ++e)
    envs_.push_back(std::make_unique<MujocoEnv>(model_, task, envSeed(config_.seed, e), config_.max_episode_steps,
                                                config_.reset_noise_scale));
  pool_ = std::make_unique<ThreadPool>(std::min(config_.num_threads, config_.num_envs));

  const mjModel* m = model_.get();
  info_.task = config_.task;
  info_.model_path = path;
  info_.obs_dim = task->obsDim(m);
  info_.act_dim = m->nu;
  info_.num_envs = config_.num_envs;
  info_.max_episode_steps = config_.max_episode_steps > 0 ? config_.max_episode_steps : task->defaultMaxEpisodeSteps();
  info_.dt = m->opt.timestep * task->frameSkip();
  info_.can_terminate = task->canTerminate();
  info_.action_low.resize(m->nu);
  info_.action_high.resize(m->nu);
  for (int i = 0; i < m->nu; ++i) {
    const bool limited = m->actuator_ctrllimited[i];
    info_.action_low[i] = limited ? m->actuator_ctrlrange[2 * i] : -INFINITY;
    info_.action_high[i] = limited ? m->actuator_ctrlrange[2 * i + 1] : INFINITY;
  }
  auto name = [m](int type, int id) {
    const char* n = mj_id2name(m, type, id);
    return std::string(n ? n : "");
  };
  for (int j = 0; j < m->njnt; ++j) info_.joint_names.push_back(name(mjOBJ_JOINT, j));
  for (int b = 0; b < m->nbody; ++b) info_.body_names.push_back(name(mjOBJ_BODY, b));
  for (int a = 0; a < m->nu; ++a) info_.actuator_names.push_back(name(mjOBJ_ACTUATOR, a));
  obs_.resize(info_.obs_dim, config_.num_envs);
  results_.resize(size_t(config_.num_envs));
}

void MujocoVecEnv::reset(Eigen::MatrixXd& obs) {
  pool_->parallelFor(numEnvs(), [this](int begin, int end) {
    for (int e = begin; e < end; ++e) envs_[size_t(e)]->reset(obs_.col(e));
  });
  obs = obs_;
}

std::string MujocoVecEnv::checkActions(int first, const Eigen::MatrixXd& actions) const {
  const int N = numEnvs();
  std::ostringstream s;
  if (actions.rows() != actDim()) {
    s << "action batch is " << actions.rows() << " x " << actions.cols() << ", expected " << actDim()
      << " rows (act_dim), one column per env";
    return s.str();
  }
  if (actions.cols() < 1 || first < 0 || first > N - actions.cols()) {
    s << "action batch for envs [" << first << ", " << first + actions.cols() << ") is not a non-empty range of the "
      << N << " envs";
    return s.str();
  }
  for (Eigen::Index j = 0; j < actions.cols(); ++j)
    for (Eigen::Index i = 0; i < actions.rows(); ++i)
      if (!std::isfinite(actions(i, j))) {
        s << "action of env " << first + j << ", component " << i << " is " << actions(i, j) << " (must be finite)";
        return s.str();
      }
  return {};
}

void MujocoVecEnv::stepRange(int first, const Eigen::MatrixXd& actions, StepResult& out) {
  const std::string problem = checkActions(first, actions);
  if (!problem.empty()) throw std::invalid_argument(problem);
  const int n = int(actions.cols());
  out.obs.resize(obsDim(), n);
  out.final_obs.resize(obsDim(), n);
  out.reward.resize(n);
  out.terminated.assign(size_t(n), 0);
  out.truncated.assign(size_t(n), 0);
  pool_->parallelFor(n, [&](int begin, int end) {
    for (int j = begin; j < end; ++j) {
      const int e = first + j;
      MujocoEnv& env = *envs_[size_t(e)];
      results_[size_t(e)] = env.step(actions.col(j), out.final_obs.col(j));
      const MujocoEnv::Result& r = results_[size_t(e)];
      if (r.diverged) out.final_obs.col(j) = obs_.col(e);  // the last finite observation
      if (r.terminated || r.truncated)
        env.reset(obs_.col(e));
      else
        obs_.col(e) = out.final_obs.col(j);
    }
  });
  out.diverged.clear();
  for (int j = 0; j < n; ++j) {
    const MujocoEnv::Result& r = results_[size_t(first + j)];
    out.reward[j] = r.diverged ? 0.0 : r.reward;
    out.terminated[size_t(j)] = r.terminated && !r.diverged;
    out.truncated[size_t(j)] = r.truncated || r.diverged;
    if (r.diverged) {
      out.diverged.push_back(j);
      ++diverged_count_;
    }
  }
  out.obs = obs_.middleCols(first, n);
}

std::string MujocoVecEnv::saveState() const {
  std::ostringstream s;
  for (const auto& env : envs_) {
    const std::string one = env->saveState();
    s << one.size() << ' ' << one;
  }
  const Eigen::VectorXd flat = Eigen::Map<const Eigen::VectorXd>(obs_.data(), obs_.size());
  s.write(reinterpret_cast<const char*>(flat.data()), std::streamsize(flat.size() * sizeof(double)));
  return s.str();
}

void MujocoVecEnv::loadState(const std::string& state) {
  std::istringstream s(state);
  for (auto& env : envs_) {
    size_t size = 0;
    s >> size;
    s.get();
    if (!s || size > state.size())
      throw std::invalid_argument("MujocoVecEnv::loadState: state does not match this simulator");
    std::string one(size, '\0');
    s.read(one.data(), std::streamsize(size));
    if (!s) throw std::invalid_argument("MujocoVecEnv::loadState: state does not match this simulator");
    env->loadState(one);
  }
  s.read(reinterpret_cast<char*>(obs_.data()), std::streamsize(obs_.size() * sizeof(double)));
  if (!s) throw std::invalid_argument("MujocoVecEnv::loadState: state does not match this simulator");
}

}  // namespace gail_vr
