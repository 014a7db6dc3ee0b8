#include "gail_vr/ros/sim_params.h"

#include <ros/package.h>

#include <algorithm>
#include <cmath>
#include <fstream>

#include "gail_vr/core/path_note.h"
#include "gail_vr/ros/params.h"

namespace gail_vr {

namespace {
constexpr ParamRole L = ParamRole::Learning;

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

bool readable(const std::string& path) { return std::ifstream(path).good(); }

// ~actuators: {JOINT: {gear: G, ctrl_range: [LOW, HIGH]}, ...}, both keys optional.
std::map<std::string, UrdfActuator> readActuators(const ros::NodeHandle& pnh) {
  std::map<std::string, UrdfActuator> out;
  XmlRpc::XmlRpcValue v;
  if (!pnh.getParam("actuators", v)) return out;
  if (v.getType() != XmlRpc::XmlRpcValue::TypeStruct)
    throw ConfigError("~actuators must be a dictionary {joint: {gear: G, ctrl_range: [low, high]}}");
  for (auto& [joint, spec] : v) {
    const std::string key = "actuators/" + joint;
    if (spec.getType() != XmlRpc::XmlRpcValue::TypeStruct)
      throw ConfigError(paramLabel(key) + " must be a dictionary with gear and/or ctrl_range");
    for (const auto& [field, value] : spec)
      if (field != "gear" && field != "ctrl_range")
        throw ConfigError(paramLabel(key + "/" + field) + ": unknown field (expected gear, ctrl_range)");
    UrdfActuator a;
    a.gear = readDoubleParam(pnh, key + "/gear", a.gear, 1e-9, 1e9);
    if (spec.hasMember("ctrl_range")) {
      XmlRpc::XmlRpcValue& r = spec["ctrl_range"];
      auto number = [&](int i) {
        const auto t = r[i].getType();
        if (t == XmlRpc::XmlRpcValue::TypeInt) return double(int(r[i]));
        if (t == XmlRpc::XmlRpcValue::TypeDouble) return double(r[i]);
        throw ConfigError(paramLabel(key + "/ctrl_range") + " must hold two numbers");
      };
      if (r.getType() != XmlRpc::XmlRpcValue::TypeArray || r.size() != 2)
        throw ConfigError(paramLabel(key + "/ctrl_range") + " must be a list [low, high]");
      a.low = number(0);
      a.high = number(1);
      if (!(a.low < a.high) || !std::isfinite(a.low) || !std::isfinite(a.high))
        throw ConfigError(paramLabel(key + "/ctrl_range") + " must be finite with low < high");
    }
    out[joint] = a;
  }
  return out;
}

}  // namespace

void addSimModelParams(ParamTable& t, SimConfig& s, const ros::NodeHandle* pnh, const std::string& help_prefix) {
  const std::string& h = help_prefix;
  t.add("model", s.model, L, h + "an MJCF or URDF file overriding the task's own model (required with task urdf)");
  t.add("frame_skip", s.frame_skip, 1, 1000, L, h + "urdf: physics steps per env step");
  t.add("default_effort", s.urdf.default_effort, 0, 1e9, L, h + "urdf: effort limit of joints without one");
  t.addDictionary("actuators", L, h + "urdf: {joint: {gear: G, ctrl_range: [low, high]}}",
                  [&] { s.urdf.actuators = readActuators(*pnh); });
  s.urdf.package_path = [](const std::string& package) { return ros::package::getPath(package); };
}

void checkSimModel(const SimConfig& s) {
  const std::vector<std::string> names = taskNames();
  if (s.task != "urdf" && std::find(names.begin(), names.end(), s.task) == names.end()) {
    std::string list;
    for (const std::string& t : names) list += t + ", ";
    throw ConfigError("~task must be one of " + list + "urdf; got '" + s.task + "'");
  }
  if (s.task == "urdf" && s.model.empty()) throw ConfigError("~model (the URDF file) is required with ~task 'urdf'");
  if (s.task != "urdf" && (s.urdf.default_effort > 0 || !s.urdf.actuators.empty()))
    throw ConfigError("~default_effort and ~actuators apply to ~task 'urdf' only (~task is '" + s.task + "')");
  if (!s.model.empty()) {
    if (!readable(s.model)) throw ConfigError("~model: cannot read '" + s.model + "'" + relativePathNote(s.model));
    if (s.task != "urdf" && endsWith(s.model, ".urdf"))
      throw ConfigError("~model '" + s.model + "' is a URDF: use it with ~task 'urdf' (~task is '" + s.task + "')");
  } else if (s.task != "urdf") {
    if (s.model_dir.empty())
      throw ConfigError(
          "~model_dir: package gail_vr is not on ROS_PACKAGE_PATH and neither ~model_dir nor ~model is set");
    const std::string path = defaultModelPath(s.model_dir, s.task);
    if (!readable(path))
      throw ConfigError("~task '" + s.task + "': no model at '" + path + "' (~model_dir '" + s.model_dir +
                        "'; set ~model or ~model_dir)");
  }
  try {
    s.validate();  // the last word on the core's own rules
  } catch (const std::invalid_argument& e) {
    throw ConfigError(std::string("private parameters: ") + e.what());
  }
}

}  // namespace gail_vr
