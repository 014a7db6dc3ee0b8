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

Eigen::MatrixXd absorbingInputs(const Eigen::MatrixXd& obs, const Eigen::MatrixXd& actions,
                                const RunningNormalizer& norm) {
  const Eigen::Index d = obs.rows() - 1;
  Eigen::MatrixXd x(obs.rows() + actions.rows(), obs.cols());
  x.topRows(d) = norm.normalize(obs.topRows(d));
  x.row(d) = obs.row(d);
  x.bottomRows(actions.rows()) = actions;
  return x;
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

Eigen::Index ExpertPairs::sampleOne(Rng& rng) const {
  const double u = rng.uniform(0.0, cumulative_.back());
  const auto at = std::upper_bound(cumulative_.begin(), cumulative_.end(), u) - cumulative_.begin();
  return std::min<Eigen::Index>(Eigen::Index(at), Eigen::Index(cumulative_.size()) - 1);
}

std::vector<Eigen::Index> ExpertPairs::sample(int batch, Rng& rng) const {
  std::vector<Eigen::Index> out(static_cast<size_t>(batch));
  for (Eigen::Index& i : out) i = sampleOne(rng);
  return out;
}

void ExpertPairs::sampleColumns(const Eigen::MatrixXd& inputs, int batch, Rng& rng, Eigen::MatrixXd& out) const {
  const std::vector<Eigen::Index> picks = sample(batch, rng);
  out.resize(inputs.rows(), batch);
  for (int b = 0; b < batch; ++b) out.col(b) = inputs.col(picks[size_t(b)]);
}

}  // namespace gail_vr
