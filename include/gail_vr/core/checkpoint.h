#pragma once
// A checkpoint is a set of named entries (double arrays or byte strings) in one binary file:
//   "GAILVRCK" | u32 version | u32 entry count | entries | u64 FNV-1a checksum of all bytes before it
//   entry = u32 name length | name | u8 kind (0 doubles, 1 bytes) | u64 length | payload
// written atomically (temporary file, fsync, rename). Reading verifies magic, version, checksum
// and, on access, each entry's size, and refuses anything else with a CheckpointError.
#include <Eigen/Dense>
#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace gail_vr {

class CheckpointError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

class Checkpoint {
public:
  static constexpr uint32_t kVersion = 1;

  void put(const std::string& name, const Eigen::VectorXd& values);
  void putBytes(const std::string& name, const std::string& bytes);
  void putInt(const std::string& name, int64_t value);
  void putDouble(const std::string& name, double value) { put(name, Eigen::VectorXd::Constant(1, value)); }

  bool has(const std::string& name) const { return entries_.count(name) > 0; }
  // Each getter throws CheckpointError naming the file, the entry and the expected vs. actual size.
  // Numeric entries must be finite: a NaN or infinity is refused, naming the entry and index.
  Eigen::VectorXd get(const std::string& name, Eigen::Index expected_size) const;
  // A network's layer sizes (input, hidden..., output): integers in [1, kMaxLayerSize], 2 to
  // kMaxLayers + 2 of them, whose weights and biases (plus extra_per_output values per output, a
  // policy's log-stds) are exactly the numeric entry params_name: a hostile file cannot make a
  // reader allocate a huge network.
  std::vector<int> getLayerSizes(const std::string& name, const std::string& params_name, int extra_per_output) const;
  static constexpr int kMaxLayerSize = 1 << 16, kMaxLayers = 64;
  // "file: entry 'name'", for the messages of checks made outside this class.
  std::string label(const std::string& name) const;
  std::string getBytes(const std::string& name) const;
  int64_t getInt(const std::string& name) const;
  int64_t getCount(const std::string& name) const;  // an integer >= 0 (steps, iterations)
  double getDouble(const std::string& name) const { return get(name, 1)[0]; }

  void write(const std::string& path) const;
  static Checkpoint read(const std::string& path);

private:
  struct Entry {
    bool is_bytes = false;
    Eigen::VectorXd values;
    std::string bytes;
  };
  const Entry& entry(const std::string& name, bool is_bytes) const;
  std::map<std::string, Entry> entries_;
  std::string source_ = "(in memory)";
};

uint64_t fnv1a(const char* data, size_t size);

}  // namespace gail_vr
