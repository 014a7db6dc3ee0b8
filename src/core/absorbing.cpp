#include "gail_vr/core/absorbing.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace gail_vr {

Eigen::MatrixXd withIndicator(const Eigen::MatrixXd& obs) {
  Eigen::MatrixXd out(obs.rows() + 1, obs.cols());
  out.topRows(obs.rows()) = obs;
  out.row(obs.rows()).setZero();
  return out;
}

Eigen::VectorXd absorbingState(int obs_dim) {
  Eigen::VectorXd s = Eigen::VectorXd::Zero(obs_dim + 1);
  s[obs_dim] = 1.0;
  return s;
}

ExpertPairs::ExpertPairs(const Demonstrations& demos, bool absorbing) {
  const Eigen::Index M = demos.size();
  if (M == 0) throw std::invalid_argument("the demonstrations hold no pair");
  if (absorbing)
    for (size_t k = 0; k < demos.trajectories.size(); ++k) {
      const EpisodeEnd end = demos.trajectories[k].end;
      if (end == EpisodeEnd::Unknown)
        throw std::invalid_argument(
            "absorbing: demonstration trajectory " + std::to_string(k) +
            " does not say whether it terminated or was truncated (a joint_state bag records no episode ends); "
            "record native gail_vr/Transition bags, or set absorbing false");
      absorbing_pairs += end == EpisodeEnd::Terminated;
    }
  const Eigen::Index n = M + absorbing_pairs;
  obs = Eigen::MatrixXd::Zero(demos.obsDim() + (absorbing ? 1 : 0), n);
  obs.topLeftCorner(demos.obsDim(), M) = demos.obs;
  actions = Eigen::MatrixXd::Zero(demos.actDim(), n);
  actions.leftCols(M) = demos.actions;
  weights = Eigen::VectorXd::Ones(n);
  for (Eigen::Index j = M; j < n; ++j) {
    obs.col(j) = absorbingState(demos.obsDim());
    weights[j] = 1.0 / double(demos.subsample);
  }
  cumulative_.resize(size_t(n));
  double sum = 0;
  for (Eigen::Index j = 0; j < n; ++j) cumulative_[size_t(j)] = sum += weights[j];
}

std::vector<Eigen::Index> ExpertPairs::sample(int batch, Rng& rng) const {
  std::vector<Eigen::Index> out(static_cast<size_t>(batch));
  const double total = cumulative_.back();
  for (Eigen::Index& i : out) {
    const double u = rng.uniform(0.0, total);
    i = std::min<Eigen::Index>(Eigen::Index(std::upper_bound(cumulative_.begin(), cumulative_.end(), u) -
                                            cumulative_.begin()),
                               Eigen::Index(cumulative_.size()) - 1);
  }
  return out;
}

}  // namespace gail_vr
