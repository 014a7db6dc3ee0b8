#pragma once
// The off-policy learners' replay buffer: a ring of the last `capacity` transitions
// (s, a, r, s', terminated, truncated), stored in float32 (what the off-policy networks take) as
// columns, sampled uniformly with the trainer's Rng. Terminated and truncated are kept apart: a
// truncated transition bootstraps from V(s'), a terminated one does not. Part of the checkpoint,
// so that a resumed run continues bit for bit.
#include <Eigen/Dense>
#include <cstdint>
#include <string>
#include <vector>

#include "gail_vr/core/checkpoint.h"
#include "gail_vr/core/rng.h"

namespace gail_vr {

// A sampled minibatch, one column per transition (float; double for the learners' tests).
template <typename Scalar>
struct ReplayBatchT {
  using Matrix = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
  using Vector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;
  Matrix obs, actions, next_obs;          // (obs_dim x B), (act_dim x B), (obs_dim x B)
  Vector rewards, terminated, truncated;  // (B); the flags 0 or 1
};
using ReplayBatch = ReplayBatchT<float>;

// With absorbing states (absorbing.h) the observations carry the indicator in row `row` (-1: they
// do not): 1 for each column that is a real state, 0 for the absorbing state. There the only
// action is zero and nothing is decided, so a target bootstraps from Q(s_abs, 0) without entropy,
// and the actor does not learn there (its action at s_abs would only feed the critics' guesses).
template <typename Matrix>
Eigen::Matrix<typename Matrix::Scalar, Eigen::Dynamic, 1> realStates(const Matrix& obs, int row) {
  using Scalar = typename Matrix::Scalar;
  Eigen::Matrix<Scalar, Eigen::Dynamic, 1> keep = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>::Ones(obs.cols());
  if (row >= 0)
    for (Eigen::Index j = 0; j < obs.cols(); ++j)
      if (obs(row, j) > Scalar(0.5)) keep[j] = Scalar(0);
  return keep;
}

class ReplayBuffer {
public:
  ReplayBuffer() = default;
  // Throws std::invalid_argument when capacity < 1, or when the buffer would need more memory than
  // the machine has (saying how much it would need).
  ReplayBuffer(int64_t capacity, int obs_dim, int act_dim);

  // Appends n transitions (columns), overwriting the oldest once full.
  void add(const Eigen::MatrixXd& obs, const Eigen::MatrixXd& actions, const Eigen::VectorXd& rewards,
           const Eigen::MatrixXd& next_obs, const std::vector<uint8_t>& terminated,
           const std::vector<uint8_t>& truncated);
  // B transitions drawn uniformly (with replacement) from those stored; throws std::logic_error
  // when the buffer is empty.
  void sample(int batch, Rng& rng, ReplayBatch& out) const;

  // `chunks` runs of up to `horizon` consecutive transitions of one env, each from a uniform
  // stored start. The loop stores its N envs' transitions interleaved, an env's next one `stride`
  // (N) columns on, which holds without absorbing states (their extra columns break the stride).
  // Step k of chunk c is steps[k].col(c); valid[k][c] is 1 where it exists: a chunk ends after
  // a terminated or truncated step and at the newest transition stored (the columns past it are
  // zero). Throws std::logic_error when the buffer is empty.
  void sampleChunks(int chunks, int horizon, int stride, Rng& rng, std::vector<ReplayBatch>& steps,
                    std::vector<Eigen::VectorXf>& valid) const;

  int64_t size() const { return size_; }
  int64_t capacity() const { return capacity_; }
  int64_t added() const { return added_; }  // transitions ever added
  // Bytes the storage of `capacity` transitions of these dimensions takes.
  static double bytesNeeded(int64_t capacity, int obs_dim, int act_dim);

  // "replay.*" entries; load throws CheckpointError when they do not hold a buffer of this
  // capacity and these dimensions (a truncated or foreign entry is named).
  void save(Checkpoint& ck) const;
  void load(const Checkpoint& ck);

private:
  void shapeBatch(ReplayBatch& out, int n, bool zeroed) const;                       // n columns, zeroed or not
  void copyTransition(Eigen::Index i, ReplayBatch& out, Eigen::Index column) const;  // stored i into out's column
  int64_t capacity_ = 0, size_ = 0, next_ = 0, added_ = 0;
  Eigen::MatrixXf obs_, actions_, next_obs_;
  Eigen::VectorXf rewards_, terminated_, truncated_;
};

}  // namespace gail_vr
