#pragma once
// The checks the demonstration readers share (bag_reader.cpp, episode_assembler.cpp).
#include <ros/time.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "gail_vr/demo/demonstration_error.h"
#include "gail_vr/demo/episode_assembler.h"

namespace gail_vr {

inline std::string seconds(const ros::Time& t) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%u.%09u s", t.sec, t.nsec);
  return buf;
}

// Fixes dim from the first value count seen, or checks against it.
inline void checkDim(DemoDim& dim, size_t actual, const std::string& what, int64_t index,
                     const std::function<void(const std::string&)>& fail) {
  if (dim.value == 0) {
    if (actual == 0) fail(what + " is empty, expected at least one value");
    dim.value = int(actual);
    dim.origin = "as in message " + std::to_string(index);
  } else if (actual != size_t(dim.value)) {
    fail(what + " has " + std::to_string(actual) + " values, expected " + std::to_string(dim.value) + " (" +
         dim.origin + ")");
  }
}

inline void checkFinite(const std::vector<double>& v, const std::string& what,
                        const std::function<void(const std::string&)>& fail) {
  for (size_t i = 0; i < v.size(); ++i)
    if (!std::isfinite(v[i]))
      fail(what + "[" + std::to_string(i) + "] is " + demoNumber(v[i]) + ", expected a finite value");
}

}  // namespace gail_vr
