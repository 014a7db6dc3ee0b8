#pragma once
// The one exception of the demonstration layer. Its message always says where the bad input is
// (file, topic, message index when they apply) and what was expected against what was found:
//   expert.bag: topic /expert/transition, message 17: observation has 10 values, expected 11 (as in message 0)
#include <cstdint>
#include <stdexcept>
#include <string>

namespace gail_vr {

class DemonstrationError : public std::runtime_error {
public:
  // topic empty and index < 0 when they do not apply.
  DemonstrationError(const std::string& file, const std::string& topic, int64_t index, const std::string& detail);

  const std::string& file() const { return file_; }
  const std::string& topic() const { return topic_; }
  int64_t index() const { return index_; }
  const std::string& detail() const { return detail_; }

private:
  std::string file_, topic_, detail_;
  int64_t index_;
};

// A double as the error messages print it: the shortest of 15-17 significant digits that reads back
// as the same value; "nan", "inf", "-inf" as such.
std::string demoNumber(double value);

}  // namespace gail_vr
