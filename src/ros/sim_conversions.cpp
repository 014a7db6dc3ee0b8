#include "gail_vr/ros/sim_conversions.h"

#include <cstring>
#include <sstream>

namespace gail_vr {

std::string actionsFromMsg(const gail_vr::ActionBatch& msg, int total_envs, int act_dim, Eigen::MatrixXd& actions) {
  std::ostringstream s;
  const size_t num_envs = msg.num_envs;
  if (num_envs < 1 || uint64_t(msg.first_env) + num_envs > uint64_t(total_envs)) {
    s << "envs [first_env, first_env + num_envs) = [" << msg.first_env << ", " << uint64_t(msg.first_env) + num_envs
      << ") is not a non-empty range of the simulator's " << total_envs << " envs";
  } else if (msg.act_dim != uint32_t(act_dim)) {
    s << "act_dim is " << msg.act_dim << ", expected " << act_dim;
  } else if (msg.actions.size() != num_envs * size_t(act_dim)) {
    s << "actions has " << msg.actions.size() << " values, expected num_envs x act_dim = " << num_envs << " x "
      << act_dim << " = " << num_envs * size_t(act_dim);
  } else {
    actions.resize(act_dim, Eigen::Index(num_envs));
    if (!msg.actions.empty()) std::memcpy(actions.data(), msg.actions.data(), sizeof(double) * msg.actions.size());
  }
  return s.str();
}

void actionsToMsg(const Eigen::MatrixXd& actions, uint64_t session, uint64_t seq, int first_env,
                  gail_vr::ActionBatch& msg) {
  msg.session = session;
  msg.seq = seq;
  msg.first_env = uint32_t(first_env);
  msg.num_envs = uint32_t(actions.cols());
  msg.act_dim = uint32_t(actions.rows());
  msg.actions.assign(actions.data(), actions.data() + actions.size());
}

void stepBatchToMsg(const StepResult& batch, uint64_t session, uint64_t seq, int first_env, gail_vr::StepBatch& msg) {
  msg.session = session;
  msg.seq = seq;
  msg.first_env = uint32_t(first_env);
  msg.error = false;
  msg.error_message.clear();
  msg.num_envs = uint32_t(batch.obs.cols());
  msg.obs_dim = uint32_t(batch.obs.rows());
  msg.obs.assign(batch.obs.data(), batch.obs.data() + batch.obs.size());
  msg.reward.assign(batch.reward.data(), batch.reward.data() + batch.reward.size());
  msg.terminated.assign(batch.terminated.begin(), batch.terminated.end());
  msg.truncated.assign(batch.truncated.begin(), batch.truncated.end());
  msg.final_obs.assign(batch.final_obs.data(), batch.final_obs.data() + batch.final_obs.size());
  msg.diverged.assign(batch.diverged.begin(), batch.diverged.end());
}

void resetToMsg(const Eigen::MatrixXd& obs, uint64_t session, gail_vr::StepBatch& msg) {
  const size_t n = size_t(obs.cols());
  msg.session = session;
  msg.seq = 0;
  msg.first_env = 0;
  msg.error = false;
  msg.error_message.clear();
  msg.num_envs = uint32_t(n);
  msg.obs_dim = uint32_t(obs.rows());
  msg.obs.assign(obs.data(), obs.data() + obs.size());
  msg.reward.assign(n, 0.0);
  msg.terminated.assign(n, false);
  msg.truncated.assign(n, false);
  msg.final_obs = msg.obs;
  msg.diverged.clear();
}

void errorToMsg(uint64_t session, uint64_t seq, const std::string& reason, int first_env, int num_envs, int obs_dim,
                gail_vr::StepBatch& msg) {
  msg.session = session;
  msg.seq = seq;
  msg.first_env = uint32_t(first_env);
  msg.error = true;
  msg.error_message = reason;
  msg.num_envs = uint32_t(num_envs);
  msg.obs_dim = uint32_t(obs_dim);
  msg.obs.clear();
  msg.reward.clear();
  msg.terminated.clear();
  msg.truncated.clear();
  msg.final_obs.clear();
  msg.diverged.clear();
}

std::string stepBatchFromMsg(const gail_vr::StepBatch& msg, int first_env, int num_envs, int obs_dim,
                             StepResult& batch) {
  if (msg.error) return "StepResult seq " + std::to_string(msg.seq) + " is an error reply: " + msg.error_message;
  const size_t n = msg.num_envs, d = msg.obs_dim;
  std::ostringstream s;
  if (msg.first_env != uint32_t(first_env) || n != size_t(num_envs) || d != size_t(obs_dim)) {
    s << "StepResult seq " << msg.seq << " is for envs from " << msg.first_env << " (" << n << " envs, obs_dim " << d
      << "), expected envs from " << first_env << " (" << num_envs << " envs, obs_dim " << obs_dim << ")";
    return s.str();
  }
  auto check = [&](const char* field, size_t actual, size_t expected) {
    if (s.tellp() == 0 && actual != expected)
      s << "StepResult seq " << msg.seq << ": " << field << " has " << actual << " values, expected " << expected
        << " (num_envs " << n << ", obs_dim " << d << ")";
  };
  check("obs", msg.obs.size(), n * d);
  check("final_obs", msg.final_obs.size(), n * d);
  check("reward", msg.reward.size(), n);
  check("terminated", msg.terminated.size(), n);
  check("truncated", msg.truncated.size(), n);
  for (uint32_t e : msg.diverged)
    if (s.tellp() == 0 && e >= n) s << "StepResult seq " << msg.seq << ": diverged env " << e << " >= num_envs " << n;
  if (s.tellp() != 0) return s.str();
  batch.obs = Eigen::Map<const Eigen::MatrixXd>(msg.obs.data(), Eigen::Index(d), Eigen::Index(n));
  batch.final_obs = Eigen::Map<const Eigen::MatrixXd>(msg.final_obs.data(), Eigen::Index(d), Eigen::Index(n));
  batch.reward = Eigen::Map<const Eigen::VectorXd>(msg.reward.data(), Eigen::Index(n));
  batch.terminated.assign(msg.terminated.begin(), msg.terminated.end());
  batch.truncated.assign(msg.truncated.begin(), msg.truncated.end());
  batch.diverged.assign(msg.diverged.begin(), msg.diverged.end());
  return {};
}

void taskInfoToMsg(const TaskInfo& info, gail_vr::GetTaskInfo::Response& res) {
  res.task = info.task;
  res.model_path = info.model_path;
  res.num_envs = uint32_t(info.num_envs);
  res.obs_dim = uint32_t(info.obs_dim);
  res.act_dim = uint32_t(info.act_dim);
  res.max_episode_steps = uint32_t(info.max_episode_steps);
  res.dt = info.dt;
  res.can_terminate = info.can_terminate;
  res.action_low.assign(info.action_low.data(), info.action_low.data() + info.action_low.size());
  res.action_high.assign(info.action_high.data(), info.action_high.data() + info.action_high.size());
  res.joint_names = info.joint_names;
  res.body_names = info.body_names;
  res.actuator_names = info.actuator_names;
  res.observation_names = info.observation_names;
}

}  // namespace gail_vr
