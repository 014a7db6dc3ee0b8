#pragma once
// Expert state-action pairs, grouped in trajectories.
#include <Eigen/Dense>
#include <cstdint>
#include <string>
#include <vector>

#include "gail_vr/core/rng.h"

namespace gail_vr {

// How a recorded episode ended: in a terminal state, by its time limit, or the source cannot tell
// (a joint_state bag holds no episode ends). Absorbing states (absorbing.h) need to know.
enum class EpisodeEnd : uint8_t { Unknown = 0, Terminated = 1, Truncated = 2 };

struct Trajectory {
  Eigen::Index start = 0, length = 0;  // columns [start, start + length) of the set
  double true_return = 0.0;            // sum of the recorded environment rewards (whole episode)
  EpisodeEnd end = EpisodeEnd::Unknown;
};

struct Demonstrations {
  Eigen::MatrixXd obs;      // (obs_dim x M) raw observations
  Eigen::MatrixXd actions;  // (act_dim x M)
  std::vector<Trajectory> trajectories;
  // The observation that followed each pair (obs_dim x M), where has_next[j]: AIRL's s'. A
  // recorded episode's last pair has none (a bag holds no state after its last action).
  Eigen::MatrixXd next_obs;
  std::vector<uint8_t> has_next;
  // Each pair stands for this many recorded steps: select()'s subsample (1 for whole episodes).
  int subsample = 1;

  Eigen::Index size() const { return obs.cols(); }
  int obsDim() const { return static_cast<int>(obs.rows()); }
  int actDim() const { return static_cast<int>(actions.rows()); }
  double meanReturn() const;

  Eigen::Index numWithNext() const;

  // Appends one whole recorded trajectory (obs_dim x L, act_dim x L): each pair's successor is
  // the next column, the last pair has none.
  void add(const Eigen::MatrixXd& traj_obs, const Eigen::MatrixXd& traj_actions, double true_return,
           EpisodeEnd end = EpisodeEnd::Unknown);
  // Appends one trajectory with its successors given (traj_next obs_dim x L, next_flags L).
  void add(const Eigen::MatrixXd& traj_obs, const Eigen::MatrixXd& traj_actions, const Eigen::MatrixXd& traj_next,
           const std::vector<uint8_t>& next_flags, double true_return, EpisodeEnd end = EpisodeEnd::Unknown);
  // Sets next_obs and has_next of every trajectory from its consecutive columns (for a set whose
  // trajectories are whole recorded episodes, built column by column).
  void deriveSuccessors();
  // The first num_trajectories trajectories, each keeping every `subsample`-th pair from a random
  // offset in [0, subsample) (as GAIL does to decorrelate pairs); returns stay whole-episode, and
  // each kept pair keeps its own successor, each trajectory its end; subsample multiplies.
  Demonstrations select(int num_trajectories, int subsample, Rng& rng) const;
};

}  // namespace gail_vr
