#pragma once
// A minimal ONNX model writer: the protobuf wire format of ModelProto written by hand (varints and
// length-delimited fields, field numbers from onnx.proto), for a graph of float32 nodes with
// constant initializers, one input and one output of shape (batch, n). Enough for an MLP policy;
// no dependency beyond the standard library.
#include <Eigen/Dense>

#include <cstdint>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace gail_vr {

class OnnxGraph {
public:
  // A constant float32 tensor of the given shape from values in row-major order.
  void constant(const std::string& name, const std::vector<int64_t>& dims, const std::vector<float>& row_major) {
    std::string t;
    for (int64_t d : dims) varintField(t, 1, uint64_t(d));
    varintField(t, 2, 1);  // FLOAT
    bytesField(t, 8, name);
    bytesField(t, 9, std::string(reinterpret_cast<const char*>(row_major.data()), row_major.size() * sizeof(float)));
    bytesField(initializers_, 5, t);
  }
  void constant(const std::string& name, const Eigen::VectorXd& v) {
    std::vector<float> f(size_t(v.size()));
    for (Eigen::Index i = 0; i < v.size(); ++i) f[size_t(i)] = float(v[i]);
    constant(name, {v.size()}, f);
  }
  void constant(const std::string& name, const Eigen::MatrixXd& m) {  // stored row-major, shape (rows, cols)
    std::vector<float> f;
    f.reserve(size_t(m.size()));
    for (Eigen::Index r = 0; r < m.rows(); ++r)
      for (Eigen::Index c = 0; c < m.cols(); ++c) f.push_back(float(m(r, c)));
    constant(name, {m.rows(), m.cols()}, f);
  }

  // A node; int attributes only (Gemm's transB).
  void node(const std::string& op, const std::vector<std::string>& inputs, const std::string& output,
            const std::vector<std::pair<std::string, int64_t>>& int_attributes = {}) {
    std::string n;
    for (const std::string& in : inputs) bytesField(n, 1, in);
    bytesField(n, 2, output);
    bytesField(n, 3, output);  // the node's name: its output's
    bytesField(n, 4, op);
    for (const auto& a : int_attributes) {
      std::string attr;
      bytesField(attr, 1, a.first);
      varintField(attr, 3, uint64_t(a.second));
      varintField(attr, 20, 2);  // INT
      bytesField(n, 5, attr);
    }
    bytesField(nodes_, 1, n);
  }

  // Writes the model (opset `opset`) with input `input` (batch x in_dim) and output `output`
  // (batch x out_dim); throws std::runtime_error naming the path when it cannot.
  void write(const std::string& path, const std::string& input, int64_t in_dim, const std::string& output,
             int64_t out_dim, int64_t opset, const std::string& producer) const {
    std::string graph = nodes_;
    bytesField(graph, 2, "policy");
    graph += initializers_;
    bytesField(graph, 11, valueInfo(input, in_dim));
    bytesField(graph, 12, valueInfo(output, out_dim));
    std::string model;
    varintField(model, 1, 7);  // IR version 7 (ONNX 1.7 and later)
    bytesField(model, 2, producer);
    bytesField(model, 7, graph);
    std::string op;
    bytesField(op, 1, "");
    varintField(op, 2, uint64_t(opset));
    bytesField(model, 8, op);
    std::ofstream f(path, std::ios::binary | std::ios::trunc);
    f.write(model.data(), std::streamsize(model.size()));
    if (!f.flush()) throw std::runtime_error("cannot write " + path);
  }

private:
  static void varint(std::string& s, uint64_t v) {
    while (v >= 0x80) s += char((v & 0x7f) | 0x80), v >>= 7;
    s += char(v);
  }
  static void varintField(std::string& s, int field, uint64_t v) {
    varint(s, uint64_t(field) << 3);
    varint(s, v);
  }
  static void bytesField(std::string& s, int field, const std::string& bytes) {
    varint(s, (uint64_t(field) << 3) | 2);
    varint(s, bytes.size());
    s += bytes;
  }
  // ValueInfoProto: a float tensor of shape (batch, dim), batch symbolic.
  static std::string valueInfo(const std::string& name, int64_t dim) {
    std::string batch, width, shape, tensor, type, info;
    bytesField(batch, 2, "batch");
    varintField(width, 1, uint64_t(dim));
    bytesField(shape, 1, batch);
    bytesField(shape, 1, width);
    varintField(tensor, 1, 1);  // FLOAT
    bytesField(tensor, 2, shape);
    bytesField(type, 1, tensor);
    bytesField(info, 1, name);
    bytesField(info, 2, type);
    return info;
  }

  std::string nodes_, initializers_;
};

}  // namespace gail_vr
