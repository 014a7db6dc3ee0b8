#pragma once
// Expert state-action pairs, grouped in trajectories.
#include <Eigen/Dense>
#include <string>
#include <vector>

#include "gail_vr/core/rng.h"

namespace gail_vr {

struct Trajectory {
  Eigen::Index start = 0, length = 0;  // columns [start, start + length) of the set
  double true_return = 0.0;            // sum of the recorded environment rewards (whole episode)
};

struct Demonstrations {
  Eigen::MatrixXd obs;      // (obs_dim x M) raw observations
  Eigen::MatrixXd actions;  // (act_dim x M)
  std::vector<Trajectory> trajectories;

  Eigen::Index size() const { return obs.cols(); }
  int obsDim() const { return static_cast<int>(obs.rows()); }
  int actDim() const { return static_cast<int>(actions.rows()); }
  double meanReturn() const;

  // Appends one trajectory (obs_dim x L, act_dim x L).
  void add(const Eigen::MatrixXd& traj_obs, const Eigen::MatrixXd& traj_actions, double true_return);
  // The first num_trajectories trajectories, each keeping every `subsample`-th pair from a random
  // offset in [0, subsample) (as GAIL does to decorrelate pairs); returns stay whole-episode.
  Demonstrations select(int num_trajectories, int subsample, Rng& rng) const;
};

}  // namespace gail_vr
