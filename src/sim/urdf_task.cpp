#include "gail_vr/sim/urdf_task.h"

#include <urdf_parser/urdf_parser.h>

#include <unistd.h>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace gail_vr {

namespace {

std::string readText(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open URDF '" + path + "'");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

bool startsWith(const std::string& s, const std::string& prefix) { return s.compare(0, prefix.size(), prefix) == 0; }

std::string lowerExtension(const std::string& path) {
  const size_t dot = path.rfind('.');
  if (dot == std::string::npos || path.find('/', dot) != std::string::npos) return "";
  std::string ext = path.substr(dot + 1);
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

// The file a collision mesh URI names, checked to exist and to be in a format MuJoCo 2.2 reads.
std::string resolveMesh(const std::string& urdf, const std::string& link, const std::string& uri,
                        const UrdfOptions& options) {
  auto fail = [&](const std::string& why) {
    throw std::runtime_error("URDF '" + urdf + "': link '" + link + "': collision mesh '" + uri + "' " + why);
  };
  std::string path;
  if (startsWith(uri, "package://")) {
    const std::string rest = uri.substr(10);
    const size_t slash = rest.find('/');
    if (slash == std::string::npos || slash == 0) fail("is not of the form package://PACKAGE/PATH");
    const std::string package = rest.substr(0, slash);
    if (!options.package_path) fail("needs the ROS package path, which this program does not have");
    const std::string dir = options.package_path(package);
    if (dir.empty()) fail("names package '" + package + "', which is not on the ROS package path (ROS_PACKAGE_PATH)");
    path = dir + rest.substr(slash);
  } else if (startsWith(uri, "file://")) {
    path = uri.substr(7);
  } else if (uri.find("://") != std::string::npos) {
    fail("has a URI scheme other than package:// and file://");
  } else if (startsWith(uri, "/")) {
    path = uri;
  } else {
    const size_t slash = urdf.rfind('/');
    path = (slash == std::string::npos ? std::string(".") : urdf.substr(0, slash)) + "/" + uri;
  }
  const std::string ext = lowerExtension(path);
  if (ext == "dae")
    fail("is COLLADA, which MuJoCo 2.2 cannot read: convert it to STL (e.g. meshlab, or `assimp export " + path +
         " out.stl`) and point the <collision> mesh at the .stl");
  if (ext != "stl" && ext != "obj" && ext != "msh")
    fail("has extension '" + ext + "': MuJoCo 2.2 reads STL, OBJ and MSH meshes");
  if (!std::ifstream(path).good()) fail("resolves to '" + path + "', which cannot be read");
  return path;
}

// Replaces every quoted occurrence of `from` (an attribute value) by `to`.
void replaceAttribute(std::string& text, const std::string& from, const std::string& to) {
  for (const char q : {'"', '\''}) {
    const std::string f = q + from + q, t = q + to + q;
    for (size_t at = text.find(f); at != std::string::npos; at = text.find(f, at + t.size()))
      text.replace(at, f.size(), t);
  }
}

// MuJoCo's URDF extension <mujoco><compiler .../></mujoco> with strippath="false", added to the
// file's own extension element if it has one (MuJoCo refuses two).
void keepMeshPaths(const std::string& path, std::string& urdf) {
  const std::string keep = "strippath=\"false\"";
  const size_t ext = urdf.find("<mujoco>");
  const size_t compiler = ext == std::string::npos ? ext : urdf.find("<compiler", ext);
  if (compiler != std::string::npos && compiler < urdf.find("</mujoco>", ext)) {
    const size_t strip = urdf.find("strippath", compiler);
    if (strip != std::string::npos && strip < urdf.find('>', compiler))
      throw std::runtime_error("URDF '" + path +
                               "': remove strippath from its <mujoco><compiler>: mesh paths are resolved here");
    urdf.insert(compiler + 9, " " + keep);
  } else if (ext != std::string::npos) {
    urdf.insert(ext + 8, "<compiler " + keep + "/>");
  } else {
    const size_t robot_tag = urdf.find("<robot");
    const size_t robot_end = robot_tag == std::string::npos ? robot_tag : urdf.find('>', robot_tag);
    if (robot_end == std::string::npos) throw std::runtime_error("URDF '" + path + "' has no <robot> element");
    urdf.insert(robot_end + 1, "<mujoco><compiler " + keep + "/></mujoco>");
  }
}

struct TempFile {
  std::string path;
  explicit TempFile(const std::string& suffix) {
    char tmpl[] = "/tmp/gail_vr_urdf_XXXXXX";
    const int fd = mkstemp(tmpl);
    if (fd < 0) throw std::runtime_error("cannot create a temporary file in /tmp");
    close(fd);
    std::remove(tmpl);
    path = std::string(tmpl) + suffix;
  }
  ~TempFile() { std::remove(path.c_str()); }
  void write(const std::string& text) const {
    std::ofstream out(path);
    out << text;
    if (!out.flush()) throw std::runtime_error("cannot write the temporary file '" + path + "'");
  }
};

}  // namespace

UrdfRobot readUrdf(const std::string& path, const UrdfOptions& options) {
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(readText(path));
  if (!model) throw std::runtime_error("URDF '" + path + "' could not be parsed (see urdfdom's message above)");
  UrdfRobot robot;
  robot.name = model->getName();
  // Depth first from the root, so that a serial chain is in chain order already; compileUrdf
  // puts branches in MuJoCo's order.
  std::vector<urdf::JointConstSharedPtr> tree_order;
  for (std::vector<urdf::LinkConstSharedPtr> stack{model->getRoot()}; !stack.empty();) {
    const urdf::LinkConstSharedPtr link = stack.back();
    stack.pop_back();
    for (auto it = link->child_links.rbegin(); it != link->child_links.rend(); ++it) stack.push_back(*it);
    if (link->parent_joint) tree_order.push_back(link->parent_joint);
  }
  for (const urdf::JointConstSharedPtr& j : tree_order) {
    const std::string& name = j->name;
    // The name goes into the MJCF's motor and joint attributes: these characters would break it.
    if (name.find_first_of("\"<>&") != std::string::npos)
      throw std::runtime_error("URDF '" + path + "': joint '" + name +
                               "' has a character MuJoCo's model file cannot hold in a name (\" < > &)");
    if (j->type != urdf::Joint::REVOLUTE && j->type != urdf::Joint::CONTINUOUS && j->type != urdf::Joint::PRISMATIC) {
      if (j->type != urdf::Joint::FIXED)
        throw std::runtime_error("URDF '" + path + "': joint '" + name +
                                 "' is floating or planar, which this task does not support (fixed base robots only)");
      continue;
    }
    UrdfJoint uj;
    uj.name = name;
    if (j->mimic) {
      uj.mimic = j->mimic->joint_name;
      uj.multiplier = j->mimic->multiplier;
      uj.offset = j->mimic->offset;
    } else if (j->limits && j->limits->effort > 0) {
      uj.effort = j->limits->effort;
    } else if (options.default_effort > 0) {
      uj.effort = options.default_effort;
      std::ostringstream w;
      w << "joint '" << name << "' has no effort limit: using the default effort " << options.default_effort;
      robot.warnings.push_back(w.str());
    } else {
      throw std::runtime_error("URDF '" + path + "': joint '" + name +
                               "' has no positive effort limit: give it one in the URDF, or a default effort "
                               "(sim_node ~default_effort, the tools' --default-effort)");
    }
    if (j->limits) {
      uj.velocity = j->limits->velocity;
      uj.lower = j->limits->lower;
      uj.upper = j->limits->upper;
    }
    uj.limited = j->type != urdf::Joint::CONTINUOUS;
    if (uj.limited && j->limits && !(j->limits->lower <= j->limits->upper))
      throw std::runtime_error("URDF '" + path + "': joint '" + name + "' has lower limit " +
                               std::to_string(j->limits->lower) + " above its upper limit " +
                               std::to_string(j->limits->upper));
    robot.joints.push_back(uj);
  }
  if (robot.joints.empty()) throw std::runtime_error("URDF '" + path + "' has no movable joint");
  for (const UrdfJoint& j : robot.joints) {
    if (j.mimic.empty()) continue;
    const auto master =
        std::find_if(robot.joints.begin(), robot.joints.end(), [&](const UrdfJoint& o) { return o.name == j.mimic; });
    if (master == robot.joints.end() || !master->mimic.empty())
      throw std::runtime_error("URDF '" + path + "': joint '" + j.name + "' mimics '" + j.mimic +
                               "', which is not an actuated movable joint");
  }
  for (const auto& [name, a] : options.actuators) {
    const auto j =
        std::find_if(robot.joints.begin(), robot.joints.end(), [&](const UrdfJoint& o) { return o.name == name; });
    if (j == robot.joints.end() || !j->mimic.empty())
      throw std::runtime_error("URDF '" + path + "': actuator options for '" + name + "', which is no actuated joint");
    if (!(a.gear > 0) || !std::isfinite(a.gear))
      throw std::runtime_error("actuator '" + name + "': gear must be positive and finite");
    if (!std::isfinite(a.low) || !std::isfinite(a.high) || a.low > a.high)
      throw std::runtime_error("actuator '" + name + "': control range must be finite with low <= high");
  }
  for (const auto& [name, link] : model->links_) {
    const urdf::InertialSharedPtr& in = link->inertial;
    if (in && !(in->mass >= 0 && std::isfinite(in->mass)))
      throw std::runtime_error("URDF '" + path + "': link '" + name + "' has mass " + std::to_string(in->mass) +
                               ", expected a finite value >= 0");
    if (in && !(in->ixx >= 0 && in->iyy >= 0 && in->izz >= 0 && std::isfinite(in->ixx + in->iyy + in->izz)))
      throw std::runtime_error("URDF '" + path + "': link '" + name +
                               "' has a negative or non-finite principal inertia (ixx, iyy, izz)");
  }
  for (const auto& [name, link] : model->links_)
    for (const urdf::CollisionSharedPtr& c : link->collision_array)
      if (c && c->geometry && c->geometry->type == urdf::Geometry::MESH) {
        const std::string& uri = static_cast<const urdf::Mesh&>(*c->geometry).filename;
        robot.meshes[uri] = resolveMesh(path, name, uri, options);
      }
  return robot;
}

ModelPtr compileUrdf(const std::string& path, UrdfRobot& robot, const UrdfOptions& options) {
  // MuJoCo reads a URDF without actuators and strips mesh paths to their file names: give it
  // the resolved paths and keep them, load it, save it as MJCF, add motors and mimic
  // constraints, reload.
  std::string urdf = readText(path);
  for (const auto& [uri, file] : robot.meshes) replaceAttribute(urdf, uri, file);
  keepMeshPaths(path, urdf);
  const TempFile urdf_file(".urdf"), mjcf_file(".xml");
  // MuJoCo's messages name the file it loads, a temporary copy gone after this call: name the
  // user's URDF instead.
  auto load = [&](const TempFile& file) {
    try {
      return loadModel(file.path);
    } catch (const std::runtime_error& e) {
      std::string message = e.what();
      for (size_t at; (at = message.find(file.path)) != std::string::npos;)
        message.replace(at, file.path.size(), path + (&file == &mjcf_file ? " (as MJCF)" : ""));
      throw std::runtime_error(message);
    }
  };
  urdf_file.write(urdf);
  const ModelPtr bare = load(urdf_file);
  char error[1024] = "";
  if (!mj_saveLastXML(mjcf_file.path.c_str(), bare.get(), error, sizeof error))
    throw std::runtime_error("cannot convert URDF '" + path + "' to MJCF: " + error);

  // Motors in MuJoCo joint order, so that the action follows the observation's joint order.
  for (UrdfJoint& j : robot.joints)
    if (mj_name2id(bare.get(), mjOBJ_JOINT, j.name.c_str()) < 0)
      throw std::runtime_error("URDF '" + path + "': MuJoCo's model has no joint '" + j.name + "'");
  std::stable_sort(robot.joints.begin(), robot.joints.end(), [&](const UrdfJoint& a, const UrdfJoint& b) {
    return mj_name2id(bare.get(), mjOBJ_JOINT, a.name.c_str()) < mj_name2id(bare.get(), mjOBJ_JOINT, b.name.c_str());
  });
  std::ostringstream extra;
  extra.precision(17);
  extra << "<actuator>\n";
  for (const UrdfJoint& j : robot.joints) {
    if (!j.mimic.empty()) continue;
    const auto a = options.actuators.find(j.name);
    const UrdfActuator act = a == options.actuators.end() ? UrdfActuator{} : a->second;
    const double low = act.low < act.high ? act.low : -j.effort, high = act.low < act.high ? act.high : j.effort;
    extra << "  <motor name=\"" << j.name << "\" joint=\"" << j.name << "\" gear=\"" << act.gear
          << "\" ctrllimited=\"true\" ctrlrange=\"" << low << ' ' << high << "\"/>\n";
  }
  extra << "</actuator>\n<equality>\n";
  for (const UrdfJoint& j : robot.joints)
    if (!j.mimic.empty())
      extra << "  <joint joint1=\"" << j.name << "\" joint2=\"" << j.mimic << "\" polycoef=\"" << j.offset << ' '
            << j.multiplier << " 0 0 0\"/>\n";
  extra << "</equality>\n</mujoco>";
  std::stringstream xml;
  xml << std::ifstream(mjcf_file.path).rdbuf();
  std::string text = xml.str();
  const size_t end = text.rfind("</mujoco>");
  if (end == std::string::npos) throw std::runtime_error("MuJoCo's MJCF of '" + path + "' has no </mujoco>");
  text.replace(end, std::string("</mujoco>").size(), extra.str());
  mjcf_file.write(text);
  return load(mjcf_file);
}

void UrdfTask::resetNoise(const mjModel* m, mjData* d, Rng& rng, double scale) const {
  for (int i = 0; i < m->nq; ++i) d->qpos[i] = m->qpos0[i] + scale * rng.uniform(-0.01, 0.01);
  for (int i = 0; i < m->nv; ++i) d->qvel[i] = scale * rng.uniform(-0.01, 0.01);
}

void UrdfTask::observe(const mjModel* m, const mjData* d, double* obs) const {
  for (int i = 0; i < m->nq; ++i) obs[i] = d->qpos[i];
  for (int i = 0; i < m->nv; ++i) obs[m->nq + i] = d->qvel[i];
}

TaskStep UrdfTask::step(const mjModel* m, mjData* d, const double* action) const {
  simulate(m, d, action);
  return {0.0, false};
}

std::vector<std::string> urdfObservationNames(const mjModel* m) {
  std::vector<std::string> names;
  for (const char* kind : {"/position", "/velocity"})
    for (int j = 0; j < m->njnt; ++j) {
      const char* n = mj_id2name(m, mjOBJ_JOINT, j);
      names.push_back(std::string(n ? n : "joint_" + std::to_string(j)) + kind);
    }
  return names;
}

std::vector<std::string> urdfObservationJoints(const std::vector<std::string>& observation_names) {
  std::vector<std::string> joints;
  for (size_t i = 0; i < observation_names.size() / 2; ++i)
    joints.push_back(observation_names[i].substr(0, observation_names[i].rfind('/')));
  return joints;
}

}  // namespace gail_vr
