#include "gail_vr/ros/params.h"

#include <ros/names.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace gail_vr {

namespace {

const char* typeName(XmlRpc::XmlRpcValue::Type t) {
  switch (t) {
    case XmlRpc::XmlRpcValue::TypeBoolean:
      return "bool";
    case XmlRpc::XmlRpcValue::TypeInt:
      return "int";
    case XmlRpc::XmlRpcValue::TypeDouble:
      return "double";
    case XmlRpc::XmlRpcValue::TypeString:
      return "string";
    case XmlRpc::XmlRpcValue::TypeDateTime:
      return "date";
    case XmlRpc::XmlRpcValue::TypeBase64:
      return "binary";
    case XmlRpc::XmlRpcValue::TypeArray:
      return "list";
    case XmlRpc::XmlRpcValue::TypeStruct:
      return "dictionary";
    default:
      return "invalid";
  }
}

// The value as a user would have written it, with its type.
std::string describe(XmlRpc::XmlRpcValue& v) {
  char buf[64];
  switch (v.getType()) {
    case XmlRpc::XmlRpcValue::TypeBoolean:
      return bool(v) ? "true (bool)" : "false (bool)";
    case XmlRpc::XmlRpcValue::TypeInt:
      return std::to_string(int(v)) + " (int)";
    case XmlRpc::XmlRpcValue::TypeDouble:
      std::snprintf(buf, sizeof buf, "%.17g (double)", double(v));
      return buf;
    case XmlRpc::XmlRpcValue::TypeString:
      return "'" + std::string(v) + "' (string)";
    default:
      return std::string("a ") + typeName(v.getType());
  }
}

[[noreturn]] void fail(const std::string& name, const std::string& expected, XmlRpc::XmlRpcValue& v) {
  throw ConfigError(paramLabel(name) + " must be " + expected + ", got " + describe(v));
}

}  // namespace

std::string paramLabel(const std::string& name) { return "~" + name; }

std::string readStringParam(const ros::NodeHandle& pnh, const std::string& name, const std::string& def) {
  XmlRpc::XmlRpcValue v;
  if (!pnh.getParam(name, v)) return def;
  if (v.getType() != XmlRpc::XmlRpcValue::TypeString) fail(name, "a string", v);
  return std::string(v);
}

void checkNameParam(const std::string& name, const std::string& value) {
  std::string why;
  if (!ros::names::validate(value, why))
    throw ConfigError(paramLabel(name) + ": '" + value + "' is not a valid ROS name: " + why);
}

std::string readNameParam(const ros::NodeHandle& pnh, const std::string& name, const std::string& def) {
  const std::string value = readStringParam(pnh, name, def);
  if (!value.empty()) checkNameParam(name, value);
  return value;
}

bool readBoolParam(const ros::NodeHandle& pnh, const std::string& name, bool def) {
  XmlRpc::XmlRpcValue v;
  if (!pnh.getParam(name, v)) return def;
  if (v.getType() != XmlRpc::XmlRpcValue::TypeBoolean) fail(name, "true or false", v);
  return bool(v);
}

int readIntParam(const ros::NodeHandle& pnh, const std::string& name, int def, int lo, int hi) {
  XmlRpc::XmlRpcValue v;
  if (!pnh.getParam(name, v)) return def;
  const std::string range = "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  long long x = 0;
  if (v.getType() == XmlRpc::XmlRpcValue::TypeInt) {
    x = int(v);
  } else if (v.getType() == XmlRpc::XmlRpcValue::TypeDouble && std::isfinite(double(v)) &&
             double(v) == std::floor(double(v)) && std::fabs(double(v)) < 1e15) {
    x = static_cast<long long>(double(v));
  } else {
    fail(name, range, v);
  }
  if (x < lo || x > hi) fail(name, "in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]", v);
  return int(x);
}

uint64_t readUint64Param(const ros::NodeHandle& pnh, const std::string& name, uint64_t def) {
  XmlRpc::XmlRpcValue v;
  if (!pnh.getParam(name, v)) return def;
  const char* expected = "a non-negative integer (or a decimal string for values >= 2^31)";
  switch (v.getType()) {
    case XmlRpc::XmlRpcValue::TypeInt:
      if (int(v) < 0) fail(name, expected, v);
      return uint64_t(int(v));
    case XmlRpc::XmlRpcValue::TypeDouble: {
      // Only where the double is exact (the command line turns large integers into doubles).
      const double d = v;
      if (!(d >= 0 && d <= 9007199254740992.0 && d == std::floor(d))) fail(name, expected, v);
      return uint64_t(d);
    }
    case XmlRpc::XmlRpcValue::TypeString: {
      const std::string s = v;
      if (s.empty() || s.size() > 20 || !std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; }))
        fail(name, expected, v);
      uint64_t x = 0;
      for (char c : s) {
        const uint64_t digit = uint64_t(c - '0');
        if (x > (std::numeric_limits<uint64_t>::max() - digit) / 10) fail(name, "at most 2^64 - 1", v);
        x = x * 10 + digit;
      }
      return x;
    }
    default:
      fail(name, expected, v);
  }
}

double readDoubleParam(const ros::NodeHandle& pnh, const std::string& name, double def, double lo, double hi) {
  XmlRpc::XmlRpcValue v;
  if (!pnh.getParam(name, v)) return def;
  char range[96];
  std::snprintf(range, sizeof range, "a number in [%g, %g]", lo, hi);
  double x = 0;
  if (v.getType() == XmlRpc::XmlRpcValue::TypeDouble)
    x = double(v);
  else if (v.getType() == XmlRpc::XmlRpcValue::TypeInt)
    x = int(v);
  else
    fail(name, range, v);
  if (!std::isfinite(x) || x < lo || x > hi) fail(name, range, v);
  return x;
}

std::vector<int> readIntListParam(const ros::NodeHandle& pnh, const std::string& name, const std::vector<int>& def,
                                  int lo, int hi) {
  XmlRpc::XmlRpcValue v;
  if (!pnh.getParam(name, v)) return def;
  const std::string expected =
      "a non-empty list of integers in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  if (v.getType() != XmlRpc::XmlRpcValue::TypeArray || v.size() == 0) fail(name, expected, v);
  std::vector<int> out;
  for (int i = 0; i < v.size(); ++i) {
    if (v[i].getType() != XmlRpc::XmlRpcValue::TypeInt || int(v[i]) < lo || int(v[i]) > hi)
      fail(name + "[" + std::to_string(i) + "]",
           "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]", v[i]);
    out.push_back(int(v[i]));
  }
  return out;
}

std::vector<std::string> readStringListParam(const ros::NodeHandle& pnh, const std::string& name,
                                             const std::vector<std::string>& def) {
  XmlRpc::XmlRpcValue v;
  if (!pnh.getParam(name, v)) return def;
  if (v.getType() == XmlRpc::XmlRpcValue::TypeString) return {std::string(v)};
  if (v.getType() != XmlRpc::XmlRpcValue::TypeArray) fail(name, "a list of strings", v);
  std::vector<std::string> out;
  for (int i = 0; i < v.size(); ++i) {
    if (v[i].getType() != XmlRpc::XmlRpcValue::TypeString) fail(name + "[" + std::to_string(i) + "]", "a string", v[i]);
    out.push_back(std::string(v[i]));
  }
  return out;
}

}  // namespace gail_vr
