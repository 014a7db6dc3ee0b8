#pragma once
// Absorbing states (DAC, Kostrikov et al. 2019, §4.2). An episode that terminates does not stop:
// it goes on into an absorbing state, observation zero with one more feature, the indicator, set
// to 1 (every real state has it 0), which loops into itself under a zero action. Its transitions
// are judged by the discriminator and bootstrapped by the critics like any other, so that the
// learned reward, not its sign, decides what ending an episode is worth. A truncated episode (the
// time limit) does not enter it. The expert's side: each terminated demonstration adds one
// absorbing pair, weighted by 1/subsample, since each kept pair stands for `subsample` steps and
// the absorbing pair for one.
#include <Eigen/Dense>
#include <vector>

#include "gail_vr/core/demonstrations.h"
#include "gail_vr/core/normalizer.h"
#include "gail_vr/core/rng.h"

namespace gail_vr {

// obs (d x N) with the indicator row (0) appended: (d + 1) x N.
Eigen::MatrixXd withIndicator(const Eigen::MatrixXd& obs);
// The absorbing state of d-dimensional observations: d + 1 values, zeros and the indicator 1.
Eigen::VectorXd absorbingState(int obs_dim);
// A discriminator's inputs [norm(obs); indicator; actions] of raw observations that carry the
// indicator row ((d + 1) x n). The absorbing state's observation is the raw zero, as DAC's,
// normalized like any other: far from the expert's states wherever those are far from zero (a
// hopper's height), so a gradient penalty leaves the discriminator room to tell it apart. (A
// zero in normalized units sits at the expert's mean state: measured on hopper, dac's policy then
// learned to end every episode within 6 steps.)
Eigen::MatrixXd absorbingInputs(const Eigen::MatrixXd& obs, const Eigen::MatrixXd& actions,
                                const RunningNormalizer& norm);

// The expert's pairs as a discriminator samples them: columns of observations (with the
// indicator row when absorbing), actions and a sampling weight each.
struct ExpertPairs {
  Eigen::MatrixXd obs, actions;
  Eigen::VectorXd weights;
  Eigen::Index absorbing_pairs = 0;  // the last columns, one per terminated trajectory

  // Without absorbing: demos' pairs, weight 1. With it: the same with indicator 0, then one
  // absorbing pair (zero action, weight 1 / demos.subsample) per terminated trajectory. Throws
  // std::invalid_argument when absorbing and a trajectory's end is unknown (a joint_state bag
  // holds no episode ends), naming it.
  ExpertPairs(const Demonstrations& demos, bool absorbing);
  // A column index drawn with probability weight / (sum of weights); `batch` of them.
  Eigen::Index sampleOne(Rng& rng) const;
  std::vector<Eigen::Index> sample(int batch, Rng& rng) const;
  // `batch` columns of `inputs` (the pairs as a discriminator sees them, one column each) drawn so.
  void sampleColumns(const Eigen::MatrixXd& inputs, int batch, Rng& rng, Eigen::MatrixXd& out) const;

private:
  std::vector<double> cumulative_;
};

}  // namespace gail_vr
