#pragma once
// A NumPy .npz archive writer: a ZIP file (stored, no compression) of .npy arrays (format 1.0),
// float64 matrices and vectors and raw bytes (uint8), which numpy.load reads without anything
// else installed.
#include <Eigen/Dense>

#include <array>
#include <cstdint>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace gail_vr {

class NpzWriter {
public:
  // A matrix keeps its shape (rows, cols), a vector is 1-D; both are stored column-major
  // (fortran_order), as Eigen holds them.
  void add(const std::string& name, const Eigen::MatrixXd& m) {
    addArray(name, "<f8", "(" + std::to_string(m.rows()) + ", " + std::to_string(m.cols()) + ")", m.data(),
             size_t(m.size()) * sizeof(double));
  }
  void add(const std::string& name, const Eigen::VectorXd& v) {
    addArray(name, "<f8", "(" + std::to_string(v.size()) + ",)", v.data(), size_t(v.size()) * sizeof(double));
  }
  void addScalar(const std::string& name, double x) { addArray(name, "<f8", "()", &x, sizeof x); }
  void addBytes(const std::string& name, const std::string& bytes) {
    addArray(name, "|u1", "(" + std::to_string(bytes.size()) + ",)", bytes.data(), bytes.size());
  }

  // Writes the archive; throws std::runtime_error naming the path when it cannot.
  void write(const std::string& path) const {
    std::string central;
    std::string out;
    for (const Entry& e : entries_) {
      const uint32_t offset = uint32_t(out.size());
      header(out, 0x04034b50, e, false, 0);
      out += e.data;
      header(central, 0x02014b50, e, true, offset);
    }
    const uint32_t central_at = uint32_t(out.size());
    out += central;
    put32(out, 0x06054b50);
    put16(out, 0);
    put16(out, 0);
    put16(out, uint16_t(entries_.size()));
    put16(out, uint16_t(entries_.size()));
    put32(out, uint32_t(central.size()));
    put32(out, central_at);
    put16(out, 0);
    std::ofstream f(path, std::ios::binary | std::ios::trunc);
    f.write(out.data(), std::streamsize(out.size()));
    if (!f.flush()) throw std::runtime_error("cannot write " + path);
  }

private:
  struct Entry {
    std::string name, data;
    uint32_t crc = 0;
  };

  void addArray(const std::string& name, const std::string& descr, const std::string& shape, const void* data,
                size_t bytes) {
    std::string h = "{'descr': '" + descr + "', 'fortran_order': True, 'shape': " + shape + ", }";
    const size_t fixed = 10;                      // magic, version, header length
    h.append(63 - (fixed + h.size()) % 64, ' ');  // the data starts at a multiple of 64 bytes
    h += '\n';
    Entry e;
    e.name = name + ".npy";
    e.data = std::string("\x93NUMPY\x01\x00", 8);
    put16(e.data, uint16_t(h.size()));
    e.data += h;
    e.data.append(static_cast<const char*>(data), bytes);
    e.crc = crc32(e.data);
    if (e.data.size() > 0xffffffffu) throw std::runtime_error("npz: array " + name + " exceeds 4 GiB");
    entries_.push_back(std::move(e));
  }

  static void put16(std::string& s, uint16_t v) { s += char(v & 0xff), s += char(v >> 8); }
  static void put32(std::string& s, uint32_t v) { put16(s, uint16_t(v & 0xffff)), put16(s, uint16_t(v >> 16)); }

  // A local (central = false) or central-directory file header, "stored", dated 1980-01-01.
  static void header(std::string& s, uint32_t signature, const Entry& e, bool central, uint32_t offset) {
    put32(s, signature);
    if (central) put16(s, 20);  // version made by
    put16(s, 20);               // version needed
    put16(s, 0);                // flags
    put16(s, 0);                // stored
    put16(s, 0);                // time
    put16(s, 0x21);             // date
    put32(s, e.crc);
    put32(s, uint32_t(e.data.size()));
    put32(s, uint32_t(e.data.size()));
    put16(s, uint16_t(e.name.size()));
    put16(s, 0);  // extra field
    if (central) {
      put16(s, 0);  // comment
      put16(s, 0);  // disk
      put16(s, 0);  // internal attributes
      put32(s, 0);  // external attributes
      put32(s, offset);
    }
    s += e.name;
  }

  static uint32_t crc32(const std::string& data) {
    static const std::array<uint32_t, 256> table = [] {
      std::array<uint32_t, 256> t{};
      for (uint32_t i = 0; i < 256; ++i) {
        uint32_t c = i;
        for (int k = 0; k < 8; ++k) c = c & 1 ? 0xedb88320u ^ (c >> 1) : c >> 1;
        t[i] = c;
      }
      return t;
    }();
    uint32_t c = 0xffffffffu;
    for (unsigned char b : data) c = table[(c ^ b) & 0xff] ^ (c >> 8);
    return c ^ 0xffffffffu;
  }

  std::vector<Entry> entries_;
};

}  // namespace gail_vr
