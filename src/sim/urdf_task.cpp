#include "gail_vr/sim/urdf_task.h"

#include <urdf_parser/urdf_parser.h>

#include <cstdio>
#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <unistd.h>

namespace gail_vr {

UrdfRobot readUrdf(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open URDF '" + path + "'");
  std::stringstream text;
  text << in.rdbuf();
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(text.str());
  if (!model) throw std::runtime_error("URDF '" + path + "' could not be parsed (see urdfdom's message above)");
  UrdfRobot robot;
  robot.name = model->getName();
  // urdfdom keeps joints in a map; MuJoCo numbers them in tree order. Walk the tree from the
  // root the way MuJoCo does (depth first, children in file order) so both agree.
  std::vector<urdf::LinkConstSharedPtr> stack{model->getRoot()};
  while (!stack.empty()) {
    const urdf::LinkConstSharedPtr link = stack.back();
    stack.pop_back();
    for (auto it = link->child_links.rbegin(); it != link->child_links.rend(); ++it) stack.push_back(*it);
    const urdf::JointConstSharedPtr j = link->parent_joint;
    if (!j || (j->type != urdf::Joint::REVOLUTE && j->type != urdf::Joint::CONTINUOUS &&
               j->type != urdf::Joint::PRISMATIC))
      continue;
    UrdfJoint uj;
    uj.name = j->name;
    if (!j->limits || !(j->limits->effort > 0))
      throw std::runtime_error("URDF '" + path + "': joint '" + j->name + "' has no positive effort limit");
    uj.effort = j->limits->effort;
    uj.velocity = j->limits->velocity;
    uj.limited = j->type != urdf::Joint::CONTINUOUS;
    uj.lower = j->limits->lower;
    uj.upper = j->limits->upper;
    robot.joints.push_back(uj);
  }
  if (robot.joints.empty()) throw std::runtime_error("URDF '" + path + "' has no movable joint");
  return robot;
}

ModelPtr compileUrdf(const std::string& path, const UrdfRobot& robot) {
  // MuJoCo reads URDF without actuators: load it, save it as MJCF, add the motors, reload.
  const ModelPtr bare = loadModel(path);
  char tmpl[] = "/tmp/gail_vr_urdf_XXXXXX";
  const int fd = mkstemp(tmpl);
  if (fd < 0) throw std::runtime_error("cannot create a temporary file for '" + path + "'");
  close(fd);
  const std::string mjcf = std::string(tmpl) + ".xml";
  char error[1024] = "";
  if (!mj_saveLastXML(mjcf.c_str(), bare.get(), error, sizeof error)) {
    std::remove(tmpl);
    throw std::runtime_error("cannot convert URDF '" + path + "' to MJCF: " + error);
  }
  std::stringstream xml;
  xml << std::ifstream(mjcf).rdbuf();
  std::ostringstream motors;
  motors.precision(17);
  motors << "<actuator>\n";
  for (const UrdfJoint& j : robot.joints)
    motors << "  <motor name=\"" << j.name << "\" joint=\"" << j.name << "\" gear=\"1\" ctrllimited=\"true\" ctrlrange=\""
           << -j.effort << ' ' << j.effort << "\"/>\n";
  motors << "</actuator>\n</mujoco>";
  std::string text = xml.str();
  const size_t end = text.rfind("</mujoco>");
  if (end == std::string::npos) throw std::runtime_error("MuJoCo's MJCF of '" + path + "' has no </mujoco>");
  text.replace(end, std::string("</mujoco>").size(), motors.str());
  std::ofstream(mjcf) << text;
  ModelPtr model;
  try {
    model = loadModel(mjcf);
  } catch (...) {
    std::remove(mjcf.c_str());
    std::remove(tmpl);
    throw;
  }
  std::remove(mjcf.c_str());
  std::remove(tmpl);
  if (model->nu != int(robot.joints.size()))
    throw std::runtime_error("URDF '" + path + "': MuJoCo made " + std::to_string(model->nu) + " motors for " +
                             std::to_string(robot.joints.size()) + " joints");
  return model;
}

void UrdfTask::resetNoise(const mjModel* m, mjData* d, Rng& rng) const {
  for (int i = 0; i < m->nq; ++i) d->qpos[i] = m->qpos0[i] + rng.uniform(-0.01, 0.01);
  for (int i = 0; i < m->nv; ++i) d->qvel[i] = rng.uniform(-0.01, 0.01);
}

void UrdfTask::observe(const mjModel* m, const mjData* d, double* obs) const {
  for (int i = 0; i < m->nq; ++i) obs[i] = d->qpos[i];
  for (int i = 0; i < m->nv; ++i) obs[m->nq + i] = d->qvel[i];
}

TaskStep UrdfTask::step(const mjModel* m, mjData* d, const double* action) const {
  simulate(m, d, action);
  return {0.0, false};
}

}  // namespace gail_vr
