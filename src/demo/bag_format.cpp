#include "gail_vr/demo/bag_format.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include "gail_vr/demo/demonstration_error.h"

namespace gail_vr {

namespace {

std::string where(const std::string& file, const std::string& topic, int64_t index) {
  std::string s = file.empty() ? std::string("(no file)") : file;
  if (!topic.empty()) s += ": topic " + topic;
  if (index >= 0) s += (topic.empty() ? ": message " : ", message ") + std::to_string(index);
  return s;
}

}  // namespace

DemonstrationError::DemonstrationError(const std::string& file, const std::string& topic, int64_t index,
                                       const std::string& detail)
    : std::runtime_error(where(file, topic, index) + ": " + detail),
      file_(file),
      topic_(topic),
      detail_(detail),
      index_(index) {}

std::string demoNumber(double value) {
  char buf[40];
  for (int digits : {15, 16, 17}) {  // the shortest that reads back as the same double
    std::snprintf(buf, sizeof buf, "%.*g", digits, value);
    if (!std::isfinite(value) || std::strtod(buf, nullptr) == value) break;
  }
  return buf;
}

BagFormat parseBagFormat(const std::string& name) {
  if (name == "native") return BagFormat::kNative;
  if (name == "joint_state") return BagFormat::kJointState;
  throw std::invalid_argument("unknown bag format '" + name + "', expected native or joint_state");
}

BagCompression parseBagCompression(const std::string& name) {
  if (name == "none") return BagCompression::kNone;
  if (name == "lz4") return BagCompression::kLz4;
  if (name == "bz2") return BagCompression::kBz2;
  throw std::invalid_argument("unknown bag compression '" + name + "', expected none, lz4 or bz2");
}

std::string bagFormatName(BagFormat format) { return format == BagFormat::kNative ? "native" : "joint_state"; }

std::string bagCompressionName(BagCompression compression) {
  switch (compression) {
    case BagCompression::kNone:
      return "none";
    case BagCompression::kLz4:
      return "lz4";
    case BagCompression::kBz2:
      return "bz2";
  }
  return "?";
}

}  // namespace gail_vr
