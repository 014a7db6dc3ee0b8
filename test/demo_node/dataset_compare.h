#pragma once
// Bitwise comparisons of demonstration datasets (core sets and DemonstrationSet messages) and
// a scratch directory, shared by the demo_node and policy_node rostest clients.
#include "gail_vr/demo/demo_msgs.h"

#include <gtest/gtest.h>
#include <stdlib.h>

#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "gail_vr/core/demonstrations.h"

namespace gail_vr {
namespace test {

inline bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof(double)) == 0; }

inline ::testing::AssertionResult sameBits(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return ::testing::AssertionFailure() << a.size() << " values vs " << b.size();
  for (size_t i = 0; i < a.size(); ++i)
    if (!sameBits(a[i], b[i])) return ::testing::AssertionFailure() << "[" << i << "]: " << a[i] << " vs " << b[i];
  return ::testing::AssertionSuccess();
}

inline ::testing::AssertionResult sameBits(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  if (a.rows() != b.rows() || a.cols() != b.cols())
    return ::testing::AssertionFailure() << a.rows() << "x" << a.cols() << " vs " << b.rows() << "x" << b.cols();
  for (Eigen::Index i = 0; i < a.size(); ++i)
    if (!sameBits(a.data()[i], b.data()[i]))
      return ::testing::AssertionFailure() << "element " << i << " (column " << i / std::max<Eigen::Index>(a.rows(), 1)
                                           << "): " << a.data()[i] << " vs " << b.data()[i];
  return ::testing::AssertionSuccess();
}

// Same pairs, trajectories and returns, bit for bit.
inline ::testing::AssertionResult sameSet(const Demonstrations& a, const Demonstrations& b) {
  if (auto r = sameBits(a.obs, b.obs); !r) return ::testing::AssertionFailure() << "observations: " << r.message();
  if (auto r = sameBits(a.actions, b.actions); !r) return ::testing::AssertionFailure() << "actions: " << r.message();
  if (auto r = sameBits(a.next_obs, b.next_obs); !r)
    return ::testing::AssertionFailure() << "next observations: " << r.message();
  if (a.has_next != b.has_next) return ::testing::AssertionFailure() << "has_next flags differ";
  if (a.trajectories.size() != b.trajectories.size())
    return ::testing::AssertionFailure() << a.trajectories.size() << " trajectories vs " << b.trajectories.size();
  for (size_t k = 0; k < a.trajectories.size(); ++k) {
    const Trajectory &x = a.trajectories[k], &y = b.trajectories[k];
    if (x.start != y.start || x.length != y.length || !sameBits(x.true_return, y.true_return))
      return ::testing::AssertionFailure()
             << "trajectory " << k << ": start " << x.start << " length " << x.length << " return " << x.true_return
             << " vs start " << y.start << " length " << y.length << " return " << y.true_return;
  }
  return ::testing::AssertionSuccess();
}

// Every field but header and source.
inline ::testing::AssertionResult sameDataset(const gail_vr::DemonstrationSet& a, const gail_vr::DemonstrationSet& b) {
  if (a.task != b.task) return ::testing::AssertionFailure() << "task '" << a.task << "' vs '" << b.task << "'";
  if (a.obs_dim != b.obs_dim || a.act_dim != b.act_dim)
    return ::testing::AssertionFailure() << "dims " << a.obs_dim << "/" << a.act_dim << " vs " << b.obs_dim << "/"
                                         << b.act_dim;
  if (auto r = sameBits(a.observations, b.observations); !r)
    return ::testing::AssertionFailure() << "observations: " << r.message();
  if (auto r = sameBits(a.actions, b.actions); !r) return ::testing::AssertionFailure() << "actions: " << r.message();
  if (auto r = sameBits(a.next_observations, b.next_observations); !r)
    return ::testing::AssertionFailure() << "next_observations: " << r.message();
  if (a.has_next != b.has_next) return ::testing::AssertionFailure() << "has_next differs";
  if (a.trajectory_starts != b.trajectory_starts) return ::testing::AssertionFailure() << "trajectory_starts differ";
  if (a.trajectory_lengths != b.trajectory_lengths) return ::testing::AssertionFailure() << "trajectory_lengths differ";
  if (a.trajectory_ends != b.trajectory_ends) return ::testing::AssertionFailure() << "trajectory_ends differ";
  if (a.subsample != b.subsample) return ::testing::AssertionFailure() << "subsample differs";
  if (auto r = sameBits(a.trajectory_returns, b.trajectory_returns); !r)
    return ::testing::AssertionFailure() << "trajectory_returns: " << r.message();
  return ::testing::AssertionSuccess();
}

// A fresh directory under /tmp, removed on destruction unless keep() was called.
class ScratchDir {
public:
  explicit ScratchDir(const std::string& prefix) {
    std::string tmpl = "/tmp/" + prefix + "_XXXXXX";
    if (!mkdtemp(tmpl.data())) throw std::runtime_error("mkdtemp failed for " + tmpl);
    path_ = tmpl;
  }
  ~ScratchDir() {
    if (!keep_) {
      std::error_code ec;
      std::filesystem::remove_all(path_, ec);
    }
  }
  const std::string& path() const { return path_; }
  std::string file(const std::string& name) const { return path_ + "/" + name; }
  void keep() { keep_ = true; }

private:
  std::string path_;
  bool keep_ = false;
};

}  // namespace test
}  // namespace gail_vr
