#include "gail_vr/core/demonstrations.h"

#include <stdexcept>

namespace gail_vr {

double Demonstrations::meanReturn() const {
  if (trajectories.empty()) return 0.0;
  double sum = 0;
  for (const auto& t : trajectories) sum += t.true_return;
  return sum / double(trajectories.size());
}

void Demonstrations::add(const Eigen::MatrixXd& traj_obs, const Eigen::MatrixXd& traj_actions,
                           double true_return) {
  if (traj_obs.cols() != traj_actions.cols() || traj_obs.cols() == 0)
    throw std::invalid_argument("Demonstrations::add: observation and action counts differ or are zero");
  if (size() > 0 && (traj_obs.rows() != obsDim() || traj_actions.rows() != actDim()))
    throw std::invalid_argument("Demonstrations::add: dimensions differ from the set's");
  const Eigen::Index start = size();
  obs.conservativeResize(traj_obs.rows(), start + traj_obs.cols());
  actions.conservativeResize(traj_actions.rows(), start + traj_actions.cols());
  obs.rightCols(traj_obs.cols()) = traj_obs;
  actions.rightCols(traj_actions.cols()) = traj_actions;
  trajectories.push_back({start, traj_obs.cols(), true_return});
}

Demonstrations Demonstrations::select(int num_trajectories, int subsample, Rng& rng) const {
  if (num_trajectories > int(trajectories.size()))
    throw std::invalid_argument("asked for " + std::to_string(num_trajectories) + " trajectories, the set has " +
                                std::to_string(trajectories.size()));
  if (subsample < 1) throw std::invalid_argument("subsample must be >= 1");
  Demonstrations out;
  for (int k = 0; k < num_trajectories; ++k) {
    const Trajectory& t = trajectories[k];
    const Eigen::Index offset = Eigen::Index(rng.below(uint64_t(std::min<Eigen::Index>(subsample, t.length))));
    const Eigen::Index count = (t.length - offset + subsample - 1) / subsample;
    Eigen::MatrixXd o(obsDim(), count), a(actDim(), count);
    for (Eigen::Index j = 0; j < count; ++j) {
      o.col(j) = obs.col(t.start + offset + j * subsample);
      a.col(j) = actions.col(t.start + offset + j * subsample);
    }
    out.add(o, a, t.true_return);
  }
  return out;
}

}  // namespace gail_vr
