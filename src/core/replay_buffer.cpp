#include "gail_vr/core/replay_buffer.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <stdexcept>

namespace gail_vr {

namespace {
std::string gib(double bytes) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f GiB", bytes / double(1ull << 30));
  return buf;
}

Eigen::VectorXd flat(const Eigen::MatrixXf& m, int64_t cols) {
  return Eigen::Map<const Eigen::VectorXf>(m.data(), m.rows() * cols).cast<double>();
}
}  // namespace

double ReplayBuffer::bytesNeeded(int64_t capacity, int obs_dim, int act_dim) {
  return double(capacity) * double(2 * obs_dim + act_dim + 3) * sizeof(float);
}

ReplayBuffer::ReplayBuffer(int64_t capacity, int obs_dim, int act_dim) : capacity_(capacity) {
  if (capacity < 1) throw std::invalid_argument("replay buffer capacity must be >= 1, got " + std::to_string(capacity));
  if (obs_dim < 1 || act_dim < 1) throw std::invalid_argument("replay buffer dimensions must be >= 1");
  const double need = bytesNeeded(capacity, obs_dim, act_dim);
  const double have = double(::sysconf(_SC_PHYS_PAGES)) * double(::sysconf(_SC_PAGESIZE));
  if (have > 0 && need > have)
    throw std::invalid_argument("a replay buffer of " + std::to_string(capacity) + " transitions (obs " +
                                std::to_string(obs_dim) + ", act " + std::to_string(act_dim) + ") needs " + gib(need) +
                                ", more than this machine's " + gib(have));
  obs_.resize(obs_dim, capacity);
  next_obs_.resize(obs_dim, capacity);
  actions_.resize(act_dim, capacity);
  rewards_.resize(capacity);
  terminated_.resize(capacity);
  truncated_.resize(capacity);
}

void ReplayBuffer::add(const Eigen::MatrixXd& obs, const Eigen::MatrixXd& actions, const Eigen::VectorXd& rewards,
                       const Eigen::MatrixXd& next_obs, const std::vector<uint8_t>& terminated,
                       const std::vector<uint8_t>& truncated) {
  const Eigen::Index n = obs.cols();
  if (obs.rows() != obs_.rows() || next_obs.rows() != obs_.rows() || actions.rows() != actions_.rows() ||
      actions.cols() != n || next_obs.cols() != n || rewards.size() != n || Eigen::Index(terminated.size()) != n ||
      Eigen::Index(truncated.size()) != n)
    throw std::invalid_argument("ReplayBuffer::add: the transitions' shapes differ from the buffer's");
  for (Eigen::Index j = 0; j < n; ++j) {
    obs_.col(next_) = obs.col(j).cast<float>();
    next_obs_.col(next_) = next_obs.col(j).cast<float>();
    actions_.col(next_) = actions.col(j).cast<float>();
    rewards_[next_] = float(rewards[j]);
    terminated_[next_] = terminated[size_t(j)] ? 1.0f : 0.0f;
    truncated_[next_] = truncated[size_t(j)] && !terminated[size_t(j)] ? 1.0f : 0.0f;
    next_ = (next_ + 1) % capacity_;
  }
  size_ = std::min(capacity_, size_ + n);
  added_ += n;
}

void ReplayBuffer::sample(int batch, Rng& rng, ReplayBatch& out) const {
  if (size_ == 0) throw std::logic_error("ReplayBuffer::sample: the buffer is empty");
  shapeBatch(out, batch, false);  // every column is written below
  for (int b = 0; b < batch; ++b) copyTransition(Eigen::Index(rng.below(uint64_t(size_))), out, b);
}

void ReplayBuffer::shapeBatch(ReplayBatch& out, int n, bool zeroed) const {
  auto shape = [&](auto& m, Eigen::Index rows, Eigen::Index cols) {
    m.resize(rows, cols);
    if (zeroed) m.setZero();
  };
  shape(out.obs, obs_.rows(), n);
  shape(out.next_obs, obs_.rows(), n);
  shape(out.actions, actions_.rows(), n);
  shape(out.rewards, n, 1);
  shape(out.terminated, n, 1);
  shape(out.truncated, n, 1);
}

void ReplayBuffer::copyTransition(Eigen::Index i, ReplayBatch& out, Eigen::Index column) const {
  out.obs.col(column) = obs_.col(i);
  out.next_obs.col(column) = next_obs_.col(i);
  out.actions.col(column) = actions_.col(i);
  out.rewards[column] = rewards_[i];
  out.terminated[column] = terminated_[i];
  out.truncated[column] = truncated_[i];
}

void ReplayBuffer::sampleChunks(int chunks, int horizon, int stride, Rng& rng, std::vector<ReplayBatch>& steps,
                                std::vector<Eigen::VectorXf>& valid) const {
  if (size_ == 0) throw std::logic_error("ReplayBuffer::sampleChunks: the buffer is empty");
  steps.resize(size_t(horizon));
  valid.resize(size_t(horizon));
  for (int k = 0; k < horizon; ++k) {
    shapeBatch(steps[size_t(k)], chunks, true);  // a chunk that ends early leaves its later columns zero
    valid[size_t(k)].setZero(chunks);
  }
  const int64_t oldest = size_ < capacity_ ? 0 : next_;  // where the ring's order starts
  for (int c = 0; c < chunks; ++c) {
    const int64_t start = int64_t(rng.below(uint64_t(size_)));
    const int64_t age = (start - oldest + capacity_) % capacity_;  // 0: the oldest stored
    for (int k = 0; k < horizon && age + int64_t(k) * stride < size_; ++k) {
      const Eigen::Index i = Eigen::Index((start + int64_t(k) * stride) % capacity_);
      copyTransition(i, steps[size_t(k)], c);
      valid[size_t(k)][c] = 1.0f;
      if (terminated_[i] > 0.5f || truncated_[i] > 0.5f) break;
    }
  }
}

void ReplayBuffer::save(Checkpoint& ck) const {
  ck.putInt("replay.capacity", capacity_);
  ck.putInt("replay.size", size_);
  ck.putInt("replay.next", next_);
  ck.putInt("replay.added", added_);
  ck.put("replay.obs", flat(obs_, size_));
  ck.put("replay.next_obs", flat(next_obs_, size_));
  ck.put("replay.actions", flat(actions_, size_));
  ck.put("replay.rewards", rewards_.head(size_).cast<double>());
  ck.put("replay.terminated", terminated_.head(size_).cast<double>());
  ck.put("replay.truncated", truncated_.head(size_).cast<double>());
}

void ReplayBuffer::load(const Checkpoint& ck) {
  if (ck.getInt("replay.capacity") != capacity_)
    throw CheckpointError(ck.label("replay.capacity") + " is " + std::to_string(ck.getInt("replay.capacity")) +
                          ", this run's buffer holds " + std::to_string(capacity_));
  const int64_t size = ck.getCount("replay.size"), next = ck.getCount("replay.next"),
                added = ck.getCount("replay.added");
  if (size > capacity_ || next >= capacity_ || added < size || (size < capacity_ && next != size))
    throw CheckpointError(ck.label("replay.size") + " and replay.next do not describe a buffer of capacity " +
                          std::to_string(capacity_));
  // Each get checks its entry's size: a truncated or foreign entry is named there.
  const Eigen::VectorXd obs = ck.get("replay.obs", obs_.rows() * size),
                        next_obs = ck.get("replay.next_obs", obs_.rows() * size);
  const Eigen::VectorXd actions = ck.get("replay.actions", actions_.rows() * size);
  const Eigen::VectorXd rewards = ck.get("replay.rewards", size), terminated = ck.get("replay.terminated", size),
                        truncated = ck.get("replay.truncated", size);
  auto checkFlags = [&](const char* name, const Eigen::VectorXd& f) {
    if (((f.array() != 0.0) && (f.array() != 1.0)).any())
      throw CheckpointError(ck.label(name) + " holds a flag other than 0 or 1");
  };
  checkFlags("replay.terminated", terminated);
  checkFlags("replay.truncated", truncated);
  obs_.leftCols(size) = Eigen::Map<const Eigen::MatrixXd>(obs.data(), obs_.rows(), size).cast<float>();
  next_obs_.leftCols(size) = Eigen::Map<const Eigen::MatrixXd>(next_obs.data(), obs_.rows(), size).cast<float>();
  actions_.leftCols(size) = Eigen::Map<const Eigen::MatrixXd>(actions.data(), actions_.rows(), size).cast<float>();
  rewards_.head(size) = rewards.cast<float>();
  terminated_.head(size) = terminated.cast<float>();
  truncated_.head(size) = truncated.cast<float>();
  size_ = size;
  next_ = next;
  added_ = added;
}

}  // namespace gail_vr
