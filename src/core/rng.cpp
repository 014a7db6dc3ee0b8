#include "gail_vr/core/rng.h"

#include <cstdio>
#include <sstream>
#include <stdexcept>

namespace gail_vr {

std::string Rng::state() const {
  std::ostringstream out;
  char spare[32];
  std::snprintf(spare, sizeof spare, "%a", spare_);
  out << engine_ << ' ' << int(has_spare_) << ' ' << spare;
  return out.str();
}

void Rng::setState(const std::string& s) {
  std::istringstream in(s);
  std::string spare;
  int has_spare = 0;
  in >> engine_ >> has_spare >> spare;
  if (!in) throw std::invalid_argument("Rng::setState: malformed state");
  has_spare_ = has_spare != 0;
  spare_ = std::strtod(spare.c_str(), nullptr);
}

}  // namespace gail_vr
