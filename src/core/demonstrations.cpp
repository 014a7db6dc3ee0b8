#include "gail_vr/core/demonstrations.h"

#include <stdexcept>

namespace gail_vr {

double Demonstrations::meanReturn() const {
  if (trajectories.empty()) return 0.0;
  double sum = 0;
  for (const auto& t : trajectories) sum += t.true_return;
  return sum / double(trajectories.size());
}

Eigen::Index Demonstrations::numWithNext() const {
  Eigen::Index n = 0;
  for (uint8_t h : has_next) n += h;
  return n;
}

void Demonstrations::add(const Eigen::MatrixXd& traj_obs, const Eigen::MatrixXd& traj_actions, double true_return,
                         EpisodeEnd end) {
  const Eigen::Index L = traj_obs.cols();
  Eigen::MatrixXd next(traj_obs.rows(), L);
  std::vector<uint8_t> flags(size_t(L), 1);
  if (L > 0) {
    next.leftCols(L - 1) = traj_obs.rightCols(L - 1);
    next.col(L - 1).setZero();
    flags.back() = 0;
  }
  add(traj_obs, traj_actions, next, flags, true_return, end);
}

void Demonstrations::add(const Eigen::MatrixXd& traj_obs, const Eigen::MatrixXd& traj_actions,
                         const Eigen::MatrixXd& traj_next, const std::vector<uint8_t>& next_flags, double true_return,
                         EpisodeEnd end) {
  if (traj_obs.cols() != traj_actions.cols() || traj_obs.cols() == 0)
    throw std::invalid_argument("Demonstrations::add: observation and action counts differ or are zero");
  if (size() > 0 && (traj_obs.rows() != obsDim() || traj_actions.rows() != actDim()))
    throw std::invalid_argument("Demonstrations::add: dimensions differ from the set's");
  if (traj_next.rows() != traj_obs.rows() || traj_next.cols() != traj_obs.cols() ||
      Eigen::Index(next_flags.size()) != traj_obs.cols())
    throw std::invalid_argument("Demonstrations::add: one successor (and flag) per pair expected");
  const Eigen::Index start = size();
  obs.conservativeResize(traj_obs.rows(), start + traj_obs.cols());
  actions.conservativeResize(traj_actions.rows(), start + traj_actions.cols());
  obs.rightCols(traj_obs.cols()) = traj_obs;
  actions.rightCols(traj_actions.cols()) = traj_actions;
  next_obs.conservativeResize(traj_obs.rows(), start + traj_obs.cols());
  next_obs.rightCols(traj_obs.cols()) = traj_next;
  has_next.insert(has_next.end(), next_flags.begin(), next_flags.end());
  trajectories.push_back({start, traj_obs.cols(), true_return, end});
}

void Demonstrations::deriveSuccessors() {
  next_obs = Eigen::MatrixXd::Zero(obs.rows(), obs.cols());
  has_next.assign(size_t(obs.cols()), 0);
  for (const Trajectory& t : trajectories)
    for (Eigen::Index j = t.start; j + 1 < t.start + t.length; ++j) {
      next_obs.col(j) = obs.col(j + 1);
      has_next[size_t(j)] = 1;
    }
}

Demonstrations Demonstrations::select(int num_trajectories, int subsample, Rng& rng) const {
  if (num_trajectories > int(trajectories.size()))
    throw std::invalid_argument("asked for " + std::to_string(num_trajectories) + " trajectories, the set has " +
                                std::to_string(trajectories.size()));
  if (subsample < 1) throw std::invalid_argument("subsample must be >= 1");
  // A set assembled without successors (has_next empty) selects to one without them.
  const bool known = Eigen::Index(has_next.size()) == size() && next_obs.cols() == size();
  Demonstrations out;
  out.subsample = this->subsample * subsample;
  for (int k = 0; k < num_trajectories; ++k) {
    const Trajectory& t = trajectories[k];
    const Eigen::Index offset = Eigen::Index(rng.below(uint64_t(std::min<Eigen::Index>(subsample, t.length))));
    const Eigen::Index count = (t.length - offset + subsample - 1) / subsample;
    Eigen::MatrixXd o(obsDim(), count), a(actDim(), count), next(obsDim(), count);
    std::vector<uint8_t> flags(static_cast<size_t>(count), 0);
    for (Eigen::Index j = 0; j < count; ++j) {
      const Eigen::Index c = t.start + offset + j * subsample;
      o.col(j) = obs.col(c);
      a.col(j) = actions.col(c);
      next.col(j) = known ? Eigen::VectorXd(next_obs.col(c)) : Eigen::VectorXd::Zero(obsDim());
      flags[size_t(j)] = known ? has_next[size_t(c)] : 0;
    }
    out.add(o, a, next, flags, t.true_return, t.end);
  }
  return out;
}

}  // namespace gail_vr
