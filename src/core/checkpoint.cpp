#include "gail_vr/core/checkpoint.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

#include "gail_vr/core/path_note.h"

namespace gail_vr {

namespace {
const char kMagic[8] = {'G', 'A', 'I', 'L', 'V', 'R', 'C', 'K'};

template <typename T>
void append(std::string& out, T value) {
  out.append(reinterpret_cast<const char*>(&value), sizeof(T));
}

class Reader {
public:
  Reader(const std::string& data, const std::string& path) : data_(data), path_(path) {}
  template <typename T>
  T take(const char* what) {
    T value;
    std::memcpy(&value, need(sizeof(T), what), sizeof(T));
    return value;
  }
  const char* need(size_t n, const char* what) {
    if (data_.size() - pos_ < n)
      throw CheckpointError(path_ + ": truncated checkpoint (reading " + what + " at byte " + std::to_string(pos_) +
                            ")");
    const char* p = data_.data() + pos_;
    pos_ += n;
    return p;
  }
  size_t pos() const { return pos_; }

private:
  const std::string& data_;
  const std::string& path_;
  size_t pos_ = 0;
};
}  // namespace

uint64_t fnv1a(const char* data, size_t size) {
  uint64_t h = 14695981039346656037ull;
  for (size_t i = 0; i < size; ++i) {
    h ^= static_cast<unsigned char>(data[i]);
    h *= 1099511628211ull;
  }
  return h;
}

void Checkpoint::put(const std::string& name, const Eigen::VectorXd& values) {
  entries_[name] = Entry{false, values, {}};
}
void Checkpoint::putBytes(const std::string& name, const std::string& bytes) {
  entries_[name] = Entry{true, {}, bytes};
}
void Checkpoint::putInt(const std::string& name, int64_t value) {
  std::string bytes;
  append(bytes, value);
  putBytes(name, bytes);
}

const Checkpoint::Entry& Checkpoint::entry(const std::string& name, bool is_bytes) const {
  auto it = entries_.find(name);
  if (it == entries_.end()) throw CheckpointError(source_ + ": no entry '" + name + "'");
  if (it->second.is_bytes != is_bytes)
    throw CheckpointError(source_ + ": entry '" + name + "' is " + (is_bytes ? "numeric" : "bytes") + ", expected " +
                          (is_bytes ? "bytes" : "numeric"));
  return it->second;
}

Eigen::VectorXd Checkpoint::get(const std::string& name, Eigen::Index expected_size) const {
  const Entry& e = entry(name, false);
  if (expected_size >= 0 && e.values.size() != expected_size)
    throw CheckpointError(source_ + ": entry '" + name + "' has " + std::to_string(e.values.size()) +
                          " values, expected " + std::to_string(expected_size) +
                          " (was it written for another task or network size?)");
  // Nothing the package writes is NaN or infinite: such a value would only fail later, far from here.
  for (Eigen::Index i = 0; i < e.values.size(); ++i)
    if (!std::isfinite(e.values[i]))
      throw CheckpointError(source_ + ": entry '" + name + "' holds a non-finite value (" +
                            std::to_string(e.values[i]) + " at index " + std::to_string(i) + ")");
  return e.values;
}

std::vector<int> Checkpoint::getLayerSizes(const std::string& name, const std::string& params_name,
                                           int extra_per_output) const {
  const Eigen::VectorXd s = get(name, -1);
  if (s.size() < 2 || s.size() > kMaxLayers + 2)
    throw CheckpointError(label(name) + " has " + std::to_string(s.size()) + " layer sizes, expected 2 to " +
                          std::to_string(kMaxLayers + 2));
  std::vector<int> sizes;
  int64_t params = 0;
  for (Eigen::Index i = 0; i < s.size(); ++i) {
    if (!(s[i] >= 1 && s[i] <= kMaxLayerSize && s[i] == std::floor(s[i])))
      throw CheckpointError(label(name) + " size " + std::to_string(i) + " is " + std::to_string(s[i]) +
                            ", expected an integer in [1, " + std::to_string(kMaxLayerSize) + "]");
    sizes.push_back(int(s[i]));
    if (i > 0) params += (int64_t(sizes[size_t(i - 1)]) + 1) * sizes[size_t(i)];
  }
  params += int64_t(extra_per_output) * sizes.back();
  // Compared before any network is built: a hostile size list cannot make the reader allocate more
  // than the file holds.
  const Eigen::Index stored = entry(params_name, false).values.size();
  if (stored != params)
    throw CheckpointError(label(params_name) + " has " + std::to_string(stored) + " values, its layer sizes (" + name +
                          ") need " + std::to_string(params));
  return sizes;
}

int64_t Checkpoint::getCount(const std::string& name) const {
  const int64_t v = getInt(name);
  if (v < 0) throw CheckpointError(label(name) + " is " + std::to_string(v) + ", expected a count >= 0");
  return v;
}

std::string Checkpoint::label(const std::string& name) const { return source_ + ": entry '" + name + "'"; }

std::string Checkpoint::getBytes(const std::string& name) const { return entry(name, true).bytes; }

int64_t Checkpoint::getInt(const std::string& name) const {
  const std::string& b = entry(name, true).bytes;
  if (b.size() != sizeof(int64_t)) throw CheckpointError(source_ + ": entry '" + name + "' is not an integer");
  int64_t v;
  std::memcpy(&v, b.data(), sizeof v);
  return v;
}

void Checkpoint::write(const std::string& path) const {
  std::string out(kMagic, sizeof kMagic);
  append(out, kVersion);
  append(out, static_cast<uint32_t>(entries_.size()));
  for (const auto& [name, e] : entries_) {
    append(out, static_cast<uint32_t>(name.size()));
    out += name;
    append(out, static_cast<uint8_t>(e.is_bytes));
    if (e.is_bytes) {
      append(out, static_cast<uint64_t>(e.bytes.size()));
      out += e.bytes;
    } else {
      append(out, static_cast<uint64_t>(e.values.size()));
      out.append(reinterpret_cast<const char*>(e.values.data()), e.values.size() * sizeof(double));
    }
  }
  append(out, fnv1a(out.data(), out.size()));

  // A name of this process's own, created exclusively (O_EXCL also refuses a planted symlink):
  // two writers never share a temporary file. The old checkpoint stays until the rename.
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) throw CheckpointError(path + ": cannot create " + tmp + ": " + std::strerror(errno));
  // Every failure from here on leaves no descriptor and no temporary behind.
  auto fail = [&](const std::string& what) {
    const int err = errno;
    if (fd >= 0) ::close(fd);
    ::unlink(tmp.c_str());
    throw CheckpointError(path + ": " + what + " failed: " + std::strerror(err));
  };
  size_t done = 0;
  while (done < out.size()) {
    const ssize_t n = ::write(fd, out.data() + done, out.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) fail("write of " + tmp);
    done += size_t(n);
  }
  if (::fsync(fd) != 0) fail("fsync of " + tmp);
  const int closed = ::close(fd);
  fd = -1;
  if (closed != 0) fail("close of " + tmp);
  if (std::rename(tmp.c_str(), path.c_str()) != 0) fail("rename from " + tmp);
  // The rename itself is durable only once the directory is.
  const size_t slash = path.rfind('/');
  const std::string dir = slash == std::string::npos ? "." : slash == 0 ? "/" : path.substr(0, slash);
  const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd < 0) throw CheckpointError(path + ": cannot open its directory " + dir + ": " + std::strerror(errno));
  const int synced = ::fsync(dfd), err = errno;
  ::close(dfd);
  if (synced != 0) throw CheckpointError(path + ": fsync of its directory " + dir + " failed: " + std::strerror(err));
}

Checkpoint Checkpoint::read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw CheckpointError(path + ": cannot open checkpoint" + relativePathNote(path));
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string data = ss.str();
  if (data.size() < sizeof kMagic + 16 || std::memcmp(data.data(), kMagic, sizeof kMagic) != 0)
    throw CheckpointError(path + ": not a gail_vr checkpoint (bad magic)");
  uint64_t stored;
  std::memcpy(&stored, data.data() + data.size() - 8, 8);
  if (stored != fnv1a(data.data(), data.size() - 8))
    throw CheckpointError(path + ": checksum mismatch: the file is corrupted");
  Reader r(data, path);
  r.need(sizeof kMagic, "magic");
  const auto version = r.take<uint32_t>("version");
  if (version != kVersion)
    throw CheckpointError(path + ": checkpoint version " + std::to_string(version) + ", this build reads " +
                          std::to_string(kVersion));
  const auto count = r.take<uint32_t>("entry count");
  Checkpoint ck;
  ck.source_ = path;
  for (uint32_t k = 0; k < count; ++k) {
    const auto name_len = r.take<uint32_t>("entry name length");
    const std::string name(r.need(name_len, "entry name"), name_len);
    const auto kind = r.take<uint8_t>("entry kind");
    const auto len = r.take<uint64_t>("entry length");
    if (kind == 1) {
      ck.entries_[name] = Entry{true, {}, std::string(r.need(len, "entry bytes"), len)};
    } else if (kind == 0) {
      if (len > data.size() / sizeof(double))
        throw CheckpointError(path + ": entry '" + name + "' claims " + std::to_string(len) +
                              " values, more than the file holds");
      const char* values = r.need(len * sizeof(double), "entry values");
      Eigen::VectorXd v(static_cast<Eigen::Index>(len));
      // An empty vector has no storage: memcpy into its null pointer is undefined (and crashed).
      if (len > 0) std::memcpy(v.data(), values, len * sizeof(double));
      ck.entries_[name] = Entry{false, std::move(v), {}};
    } else {
      throw CheckpointError(path + ": entry '" + name + "' has unknown kind " + std::to_string(kind));
    }
  }
  if (r.pos() != data.size() - 8) throw CheckpointError(path + ": trailing bytes after the last entry");
  return ck;
}

}  // namespace gail_vr
