#include "core/kinematics/robot_model.hpp"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <mutex>
#include <sstream>

namespace ppsbed::core::kinematics {
namespace {

// urdfdom reports its errors through console_bridge; collect them so the one message we
// throw says what urdfdom found, instead of letting it print to stderr.
class CollectingHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) messages.push_back(text);
  }
  std::vector<std::string> messages;
};

std::mutex& parseMutex() {
  static std::mutex m;
  return m;
}

Eigen::Isometry3d toIsometry(const urdf::Pose& p) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  X.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  return X;
}

[[noreturn]] void fail(const std::string& source, const std::string& element,
                       const std::string& what) {
  throw ModelError(source + ": " + element + ": " + what);
}

void requireFinite(const std::string& source, const std::string& element,
                   std::initializer_list<double> xs) {
  for (double x : xs)
    if (!std::isfinite(x)) fail(source, element, "non-finite number (expected finite values)");
}

void requireFinitePose(const std::string& source, const std::string& element, const urdf::Pose& p) {
  requireFinite(source, element + " <origin>",
                {p.position.x, p.position.y, p.position.z, p.rotation.x, p.rotation.y, p.rotation.z,
                 p.rotation.w});
}

Geometry convertGeometry(const urdf::GeometrySharedPtr& g, const urdf::Pose& origin,
                         const std::string& source, const std::string& element,
                         const std::string& mesh_dir) {
  if (!g) fail(source, element, "has no <geometry>");
  requireFinitePose(source, element, origin);
  Geometry out;
  out.X_LG = toIsometry(origin);
  switch (g->type) {
    case urdf::Geometry::BOX: {
      auto b = std::static_pointer_cast<urdf::Box>(g);
      requireFinite(source, element + " <box>", {b->dim.x, b->dim.y, b->dim.z});
      out.type = GeometryType::kBox;
      out.size = Eigen::Vector3d(b->dim.x, b->dim.y, b->dim.z);
      break;
    }
    case urdf::Geometry::CYLINDER: {
      auto c = std::static_pointer_cast<urdf::Cylinder>(g);
      requireFinite(source, element + " <cylinder>", {c->radius, c->length});
      out.type = GeometryType::kCylinder;
      out.size = Eigen::Vector3d(c->radius, c->radius, c->length);
      break;
    }
    case urdf::Geometry::SPHERE: {
      auto s = std::static_pointer_cast<urdf::Sphere>(g);
      requireFinite(source, element + " <sphere>", {s->radius});
      out.type = GeometryType::kSphere;
      out.size = Eigen::Vector3d::Constant(s->radius);
      break;
    }
    case urdf::Geometry::MESH: {
      auto m = std::static_pointer_cast<urdf::Mesh>(g);
      out.type = GeometryType::kMesh;
      std::string f = m->filename;
      if (f.rfind("file://", 0) == 0) f = f.substr(7);
      if (f.rfind("package://", 0) == 0)
        fail(source, element,
             "mesh '" + f +
                 "': package:// URIs are not supported (use a path relative to the URDF)");
      std::filesystem::path p(f);
      if (p.is_relative()) p = std::filesystem::path(mesh_dir) / p;
      if (!std::filesystem::exists(p))
        fail(source, element, "mesh file '" + p.string() + "' does not exist");
      out.mesh_path = p.lexically_normal().string();
      requireFinite(source, element + " <mesh scale>", {m->scale.x, m->scale.y, m->scale.z});
      out.mesh_scale = Eigen::Vector3d(m->scale.x, m->scale.y, m->scale.z);
      break;
    }
  }
  return out;
}

}  // namespace

int RobotModel::linkIndex(const std::string& n) const {
  for (std::size_t i = 0; i < links.size(); ++i)
    if (links[i].name == n) return static_cast<int>(i);
  throw ModelError(source + ": no link or frame named '" + n + "'");
}

int RobotModel::jointIndex(const std::string& n) const {
  for (std::size_t i = 0; i < joints.size(); ++i)
    if (joints[i].name == n) return static_cast<int>(i);
  throw ModelError(source + ": no joint named '" + n + "'");
}

bool RobotModel::hasLink(const std::string& n) const {
  return std::any_of(links.begin(), links.end(), [&](const Link& l) { return l.name == n; });
}

std::vector<std::string> RobotModel::positionNames() const {
  std::vector<std::string> names;
  for (int j : movable) names.push_back(joints[j].name);
  return names;
}

RobotModel loadUrdfString(const std::string& xml, const std::string& source,
                          const std::string& mesh_dir) {
  urdf::ModelInterfaceSharedPtr urdf;
  CollectingHandler handler;
  {
    std::lock_guard<std::mutex> lock(parseMutex());
    console_bridge::useOutputHandler(&handler);
    urdf = urdf::parseURDF(xml);
    console_bridge::restorePreviousOutputHandler();
  }
  if (!urdf) {
    std::string why = handler.messages.empty() ? "not a valid URDF" : handler.messages.front();
    for (std::size_t i = 1; i < handler.messages.size() && i < 3; ++i)
      why += "; " + handler.messages[i];
    throw ModelError(source + ": cannot parse URDF: " + why);
  }
  RobotModel model;
  model.name = urdf->getName();
  model.source = source;
  auto root = urdf->getRoot();
  if (!root) throw ModelError(source + ": URDF has no root link");

  // Depth-first walk from the root, children in joint-name order (urdfdom keeps them sorted).
  std::function<void(const urdf::LinkConstSharedPtr&, int)> walk =
      [&](const urdf::LinkConstSharedPtr& ul, int parent_joint) {
        const int li = static_cast<int>(model.links.size());
        model.links.push_back({});
        Link& link = model.links.back();
        link.name = ul->name;
        link.parent_joint = parent_joint;
        const std::string el = "link '" + ul->name + "'";
        if (ul->inertial) {
          requireFinitePose(source, el + " <inertial>", ul->inertial->origin);
          requireFinite(
              source, el + " <inertial>",
              {ul->inertial->mass, ul->inertial->ixx, ul->inertial->ixy, ul->inertial->ixz,
               ul->inertial->iyy, ul->inertial->iyz, ul->inertial->izz});
          link.inertial.mass = ul->inertial->mass;
          link.inertial.X_LI = toIsometry(ul->inertial->origin);
          const auto& in = *ul->inertial;
          link.inertial.I_I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz,
              in.izz;
        }
        for (const auto& v : ul->visual_array) {
          Geometry g = convertGeometry(v->geometry, v->origin, source, el + " <visual>", mesh_dir);
          if (v->material)
            g.rgba = Eigen::Vector4d(v->material->color.r, v->material->color.g,
                                     v->material->color.b, v->material->color.a);
          model.links[li].visuals.push_back(g);
        }
        for (const auto& c : ul->collision_array)
          model.links[li].collisions.push_back(
              convertGeometry(c->geometry, c->origin, source, el + " <collision>", mesh_dir));

        std::vector<urdf::JointSharedPtr> children = ul->child_joints;
        std::sort(children.begin(), children.end(),
                  [](const auto& a, const auto& b) { return a->name < b->name; });
        for (const auto& uj : children) {
          const std::string jel = "joint '" + uj->name + "'";
          Joint joint;
          joint.name = uj->name;
          joint.parent_link = li;
          requireFinitePose(source, jel, uj->parent_to_joint_origin_transform);
          joint.X_PJ = toIsometry(uj->parent_to_joint_origin_transform);
          switch (uj->type) {
            case urdf::Joint::FIXED:
              joint.type = JointType::kFixed;
              break;
            case urdf::Joint::REVOLUTE: {
              joint.type = JointType::kRevolute;
              if (!uj->limits)
                fail(source, jel,
                     "revolute joint without <limit> (expected lower, upper, velocity)");
              requireFinite(source, jel + " <limit>",
                            {uj->limits->lower, uj->limits->upper, uj->limits->velocity});
              if (!(uj->limits->lower < uj->limits->upper))
                fail(source, jel + " <limit>", "lower limit must be below the upper limit");
              joint.lower = uj->limits->lower;
              joint.upper = uj->limits->upper;
              joint.velocity_limit = uj->limits->velocity;
              joint.effort_limit = uj->limits->effort;
              Eigen::Vector3d axis(uj->axis.x, uj->axis.y, uj->axis.z);
              requireFinite(source, jel + " <axis>", {axis.x(), axis.y(), axis.z()});
              if (axis.norm() < 1e-9)
                fail(source, jel + " <axis>", "zero axis (expected a unit vector)");
              joint.axis_J = axis.normalized();
              break;
            }
            default:
              fail(source, jel,
                   "unsupported joint type (ppsbed supports revolute and fixed joints)");
          }
          const int ji = static_cast<int>(model.joints.size());
          if (joint.type == JointType::kRevolute) {
            joint.movable_index = static_cast<int>(model.movable.size());
            model.movable.push_back(ji);
          }
          model.joints.push_back(joint);
          model.links[li].child_joints.push_back(ji);
          auto child = urdf->getLink(uj->child_link_name);
          if (!child) fail(source, jel, "child link '" + uj->child_link_name + "' does not exist");
          model.joints[ji].child_link = static_cast<int>(model.links.size());
          walk(child, ji);
        }
      };
  walk(root, -1);
  if (model.links.size() != urdf->links_.size())
    throw ModelError(source + ": " + std::to_string(urdf->links_.size() - model.links.size()) +
                     " link(s) are not connected to the root '" + root->name +
                     "' (expected one tree)");
  return model;
}

RobotModel loadUrdfFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ModelError(path + ": cannot open URDF file");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string dir = std::filesystem::path(path).parent_path().string();
  return loadUrdfString(ss.str(), path, dir.empty() ? "." : dir);
}

void linkPoses(const RobotModel& model, const Eigen::VectorXd& q,
               std::vector<Eigen::Isometry3d>& X_RL) {
  if (q.size() != model.numPositions())
    throw std::invalid_argument("linkPoses: configuration has " + std::to_string(q.size()) +
                                " entries, the model " + std::to_string(model.numPositions()));
  X_RL.resize(model.links.size());
  X_RL[0] = Eigen::Isometry3d::Identity();
  // Joints are stored depth-first, so a joint's parent link pose is always ready.
  for (const Joint& j : model.joints) {
    Eigen::Isometry3d X = X_RL[j.parent_link] * j.X_PJ;
    if (j.type == JointType::kRevolute) X = X * Eigen::AngleAxisd(q[j.movable_index], j.axis_J);
    X_RL[j.child_link] = X;
  }
}

}  // namespace ppsbed::core::kinematics
