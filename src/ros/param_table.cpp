#include "gail_vr/ros/param_table.h"

#include "gail_vr/ros/get_loggers.h"

#include <ros/console.h>
#include <ros/this_node.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <sstream>

namespace gail_vr {

namespace {
std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}
template <typename T>
std::string listText(const std::vector<T>& v, const std::function<std::string(const T&)>& item) {
  std::string out = "[";
  for (size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + item(v[i]);
  return out + "]";
}
std::string interval(double lo, double hi) { return "[" + number(lo) + ", " + number(hi) + "]"; }
std::string interval(int64_t lo, int64_t hi) { return "[" + std::to_string(lo) + ", " + std::to_string(hi) + "]"; }
}  // namespace

void ParamTable::declare(const std::string& name, const std::string& type, const std::string& default_text,
                         const std::string& range, ParamRole role, const std::string& help) {
  entries_.push_back({name, type, default_text, range, help, role});
}

void ParamTable::add(const std::string& name, bool& field, ParamRole role, const std::string& help) {
  declare(name, "bool", field ? "true" : "false", "", role, help);
  if (pnh_) field = readBoolParam(*pnh_, name, field);
}

void ParamTable::add(const std::string& name, int& field, int lo, int hi, ParamRole role, const std::string& help) {
  declare(name, "int", std::to_string(field), interval(int64_t(lo), int64_t(hi)), role, help);
  if (pnh_) field = readIntParam(*pnh_, name, field, lo, hi);
}

void ParamTable::add(const std::string& name, int64_t& field, int64_t lo, int64_t hi, ParamRole role,
                     const std::string& help) {
  declare(name, "integer", std::to_string(field), interval(lo, hi), role, help);
  if (!pnh_) return;
  // XML-RPC integers are 32-bit: larger values arrive as doubles, exact below 2^53.
  const double v = readDoubleParam(*pnh_, name, double(field), double(lo), double(hi));
  if (v != std::floor(v)) throw ConfigError(paramLabel(name) + " must be an integer, got " + number(v));
  field = int64_t(v);
}

void ParamTable::add(const std::string& name, double& field, double lo, double hi, ParamRole role,
                     const std::string& help) {
  declare(name, "double", number(field), interval(lo, hi), role, help);
  if (pnh_) field = readDoubleParam(*pnh_, name, field, lo, hi);
}

void ParamTable::add(const std::string& name, uint64_t& field, ParamRole role, const std::string& help) {
  declare(name, "uint64", std::to_string(field), "[0, 2^64 - 1]", role, help);
  if (pnh_) field = readUint64Param(*pnh_, name, field);
}

void ParamTable::add(const std::string& name, std::string& field, ParamRole role, const std::string& help) {
  declare(name, "string", "'" + field + "'", "", role, help);
  if (pnh_) field = readStringParam(*pnh_, name, field);
}

void ParamTable::addName(const std::string& name, std::string& field, ParamRole role, const std::string& help) {
  declare(name, "ROS name", "'" + field + "'", "", role, help);
  if (pnh_) field = readNameParam(*pnh_, name, field);
}

void ParamTable::add(const std::string& name, std::vector<int>& field, int lo, int hi, ParamRole role,
                     const std::string& help) {
  declare(name, "int list", listText<int>(field, [](const int& i) { return std::to_string(i); }),
          "each in " + interval(int64_t(lo), int64_t(hi)), role, help);
  if (pnh_) field = readIntListParam(*pnh_, name, field, lo, hi);
}

void ParamTable::add(const std::string& name, std::vector<std::string>& field, ParamRole role,
                     const std::string& help) {
  declare(name, "string list", listText<std::string>(field, [](const std::string& s) { return "'" + s + "'"; }), "",
          role, help);
  if (pnh_) field = readStringListParam(*pnh_, name, field);
}

void ParamTable::reserveSection(const std::string& section, const std::string& reason) {
  reserved_.emplace_back(section, reason);
}

void ParamTable::addDictionary(const std::string& name, ParamRole role, const std::string& help,
                               const std::function<void()>& read) {
  declare(name, "dictionary", "{}", "", role, help);
  if (pnh_) read();
}

bool printNodeHelp(int argc, char** argv, const std::string& usage, const std::function<std::string()>& listing) {
  for (int i = 1; i < argc; ++i)
    if (!std::strcmp(argv[i], "--help") || !std::strcmp(argv[i], "-h")) {
      std::printf("usage: %s\nparameters (_name:=value; _describe:=true lists them as a running node reads them):\n%s",
                  usage.c_str(), listing().c_str());
      return true;
    }
  return false;
}

int printListing(const ParamListing& listing) {
  std::printf("%s parameters:\n%s", ros::this_node::getName().c_str(), listing.text.c_str());
  return 0;
}

int runNode(const std::function<int()>& body) {
  try {
    replaceGetLoggersService();
    return body();
  } catch (const ParamListing& listing) {
    return printListing(listing);
  } catch (const ConfigError& e) {
    ROS_FATAL("%s: %s", ros::this_node::getName().c_str(), e.what());
    return 2;
  } catch (const std::exception& e) {  // e.g. ros::InvalidNameException for a malformed topic name
    ROS_FATAL("%s: %s", ros::this_node::getName().c_str(), e.what());
    return 1;
  }
}

void ParamTable::finish() {
  bool allow_unknown = false, list = false;
  add("allow_unknown", allow_unknown, ParamRole::Plumbing, "warn of unknown parameters instead of refusing to start");
  add("describe", list, ParamRole::Plumbing, "print this listing and exit");
  if (list) throw ParamListing{describe()};
  std::vector<std::string> keys;
  if (!pnh_ || !pnh_->getParamNames(keys)) return;
  const std::string prefix = pnh_->getNamespace() + "/";
  std::sort(keys.begin(), keys.end());
  for (const std::string& key : keys) {
    if (key.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string name = key.substr(prefix.size());
    std::string problem;
    for (const auto& [section, reason] : reserved_)
      if (name.compare(0, section.size() + 1, section + "/") == 0) problem = paramLabel(name) + " " + reason;
    const bool declared = std::any_of(entries_.begin(), entries_.end(), [&](const Entry& e) {
      return e.name == name || (e.type == "dictionary" && name.compare(0, e.name.size() + 1, e.name + "/") == 0);
    });
    if (problem.empty() && !declared)
      problem = "unknown parameter " + paramLabel(name) + " (a typo? `_describe:=true` lists every parameter)";
    if (problem.empty()) continue;
    if (!allow_unknown) throw ConfigError(problem + "; ~allow_unknown: true only warns");
    ROS_WARN("%s: %s; ignored (~allow_unknown)", ros::this_node::getName().c_str(), problem.c_str());
  }
}

std::string ParamTable::describe() const {
  size_t width = 0;
  for (const Entry& e : entries_) width = std::max(width, e.name.size());
  std::ostringstream out;
  for (const Entry& e : entries_) {
    out << "  ~" << e.name << std::string(width - e.name.size() + 2, ' ') << e.type << ", default " << e.default_text;
    if (!e.range.empty()) out << ", " << e.range;
    out << (e.role == ParamRole::Learning ? ", learning" : ", plumbing") << "\n      " << e.help << "\n";
  }
  return out.str();
}

std::string ParamTable::learningRecord() const {
  std::map<std::string, std::string> lines;
  for (const Entry& e : entries_) {
    XmlRpc::XmlRpcValue v;
    if (e.role != ParamRole::Learning || !pnh_ || !pnh_->getParam(e.name, v)) continue;
    std::ostringstream text;
    v.write(text);
    lines[e.name] = text.str();
  }
  std::string out;
  for (const auto& [name, value] : lines) out += name + ": " + value + "\n";
  return out;
}

}  // namespace gail_vr
