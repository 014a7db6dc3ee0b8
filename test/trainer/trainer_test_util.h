#pragma once
// Helpers of the trainer rostests (test/trainer/*.test): progress.csv and checkpoint files as
// data, temporary directories, polling with a deadline and parameter templates (child
// processes: child_process.h). Header-only; each rostest client includes it.
#include <ros/param.h>

#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "child_process.h"
#include "gail_vr/core/checkpoint.h"

namespace gail_vr {
namespace test {

using SteadyClock = std::chrono::steady_clock;

inline double secondsSince(SteadyClock::time_point t0) {
  return std::chrono::duration<double>(SteadyClock::now() - t0).count();
}

// Polls pred every 10 ms until it holds or timeout_s passes; returns whether it held.
inline bool waitUntil(const std::function<bool()>& pred, double timeout_s) {
  const auto t0 = SteadyClock::now();
  while (!pred()) {
    if (secondsSince(t0) > timeout_s) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return true;
}

// Sets the parameters under `from` (a template a .test file loads) as `to` (a trainer's private
// namespace), with the overrides; returns what it set, throws when `from` has nothing.
inline XmlRpc::XmlRpcValue copyParams(const std::string& from, const std::string& to,
                                      const std::map<std::string, XmlRpc::XmlRpcValue>& overrides) {
  XmlRpc::XmlRpcValue params;
  if (!ros::param::get(from, params)) throw std::runtime_error("no parameters under " + from);
  for (const auto& [key, value] : overrides) params[key] = value;
  ros::param::del(to);
  ros::param::set(to, params);
  return params;
}

// A fresh directory under /tmp, removed by the destructor unless keep() was called (on a
// failure the files stay for inspection).
class TempDir {
public:
  explicit TempDir(const std::string& prefix) {
    std::string templ = "/tmp/" + prefix + "_XXXXXX";
    if (!::mkdtemp(templ.data())) throw std::runtime_error("mkdtemp " + templ + ": " + std::strerror(errno));
    path_ = templ;
  }
  ~TempDir() {
    if (!keep_) {
      std::error_code ec;
      std::filesystem::remove_all(path_, ec);
    }
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::string& path() const { return path_; }
  std::string operator/(const std::string& name) const { return path_ + "/" + name; }
  void keep() { keep_ = true; }

private:
  std::string path_;
  bool keep_ = false;
};

inline bool fileExists(const std::string& path) { return std::filesystem::exists(path); }

inline std::string readText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// progress.csv: the header's column names and every row's cells, as printed (%.9g).
struct Csv {
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;

  int column(const std::string& name) const {
    for (size_t k = 0; k < columns.size(); ++k)
      if (columns[k] == name) return int(k);
    return -1;
  }
  double value(size_t row, const std::string& name) const {
    const int c = column(name);
    if (c < 0 || row >= rows.size() || size_t(c) >= rows[row].size())
      throw std::out_of_range("csv: no cell " + name + " in row " + std::to_string(row));
    return std::strtod(rows[row][size_t(c)].c_str(), nullptr);
  }
};

inline std::vector<std::string> splitComma(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream s(line);
  std::string cell;
  while (std::getline(s, cell, ',')) out.push_back(cell);
  if (!line.empty() && line.back() == ',') out.push_back("");
  return out;
}

inline Csv readCsv(const std::string& path) {
  Csv csv;
  std::ifstream in(path);
  std::string line;
  if (!std::getline(in, line)) return csv;
  csv.columns = splitComma(line);
  while (std::getline(in, line))
    if (!line.empty()) csv.rows.push_back(splitComma(line));
  return csv;
}

// The columns that must agree between two runs of the same seed: all but the wall-clock rate.
inline bool isDeterministicColumn(const std::string& name) { return name != "env_steps_per_sec"; }

// Compares two rows cell by cell (as printed) on the deterministic columns; empty when equal,
// else the first difference.
inline std::string compareRows(const Csv& a, size_t ra, const Csv& b, size_t rb) {
  if (a.columns != b.columns) return "different CSV headers";
  if (ra >= a.rows.size() || rb >= b.rows.size()) return "missing row";
  const auto& x = a.rows[ra];
  const auto& y = b.rows[rb];
  if (x.size() != a.columns.size() || y.size() != b.columns.size())
    return "row " + std::to_string(ra) + "/" + std::to_string(rb) + " has " + std::to_string(x.size()) + "/" +
           std::to_string(y.size()) + " cells, header " + std::to_string(a.columns.size());
  for (size_t k = 0; k < a.columns.size(); ++k)
    if (isDeterministicColumn(a.columns[k]) && x[k] != y[k])
      return "column " + a.columns[k] + ": " + x[k] + " vs " + y[k];
  return {};
}

// The raw entries of a checkpoint file (layout in gail_vr/core/checkpoint.h): name -> kind byte
// followed by the payload bytes, for bitwise comparisons of whole files entry by entry. The file
// is first read with Checkpoint::read, which verifies magic, version and checksum.
inline std::map<std::string, std::string> checkpointEntries(const std::string& path) {
  Checkpoint::read(path);  // throws CheckpointError on anything malformed
  const std::string data = readText(path);
  std::map<std::string, std::string> out;
  size_t pos = 8 + 4;  // magic, version
  auto take = [&](size_t n) {
    if (pos + n > data.size()) throw std::runtime_error(path + ": cut short");
    const std::string s = data.substr(pos, n);
    pos += n;
    return s;
  };
  auto u32 = [&] {
    uint32_t v;
    std::memcpy(&v, take(4).data(), 4);
    return v;
  };
  auto u64 = [&] {
    uint64_t v;
    std::memcpy(&v, take(8).data(), 8);
    return v;
  };
  const uint32_t count = u32();
  for (uint32_t k = 0; k < count; ++k) {
    const std::string name = take(u32());
    const std::string kind = take(1);
    const uint64_t len = u64();
    out[name] = kind + take(kind[0] == 0 ? len * sizeof(double) : len);
  }
  return out;
}

// Entry-by-entry bitwise comparison; empty when equal (ignoring the names in skip), else the
// differences.
inline std::string compareCheckpoints(const std::map<std::string, std::string>& a,
                                      const std::map<std::string, std::string>& b,
                                      const std::vector<std::string>& skip = {}) {
  auto skipped = [&](const std::string& n) {
    for (const std::string& s : skip)
      if (s == n) return true;
    return false;
  };
  std::string diff;
  for (const auto& [name, bytes] : a) {
    if (skipped(name)) continue;
    auto it = b.find(name);
    if (it == b.end())
      diff += "entry '" + name + "' only in the first; ";
    else if (it->second != bytes)
      diff += "entry '" + name + "' differs; ";
  }
  for (const auto& [name, bytes] : b)
    if (!skipped(name) && !a.count(name)) diff += "entry '" + name + "' only in the second; ";
  return diff;
}

}  // namespace test
}  // namespace gail_vr
