#include "core/kinematics/robot_model.hpp"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <set>

#include "core/input/files.hpp"
#include "core/input/text.hpp"

namespace ppsbed::core::kinematics {
namespace {

// urdfdom reports its errors through console_bridge; collect them so the one message we
// throw says what urdfdom found, instead of letting it print to stderr.
class CollectingHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) messages.push_back(text);
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) errors.push_back(text);
  }
  std::vector<std::string> messages, errors;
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

// Where the meshes of one URDF are found.
struct MeshContext {
  std::string dir;  // the URDF's folder
  const PackagePath* packages = nullptr;
};

Geometry convertGeometry(const urdf::GeometrySharedPtr& g, const urdf::Pose& origin,
                         const std::string& source, const std::string& element,
                         const MeshContext& meshes) {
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
      const std::filesystem::path p =
          resolveMeshUri(m->filename, meshes.dir, *meshes.packages, source + ": " + element);
      if (!ppsbed::core::input::pathExists(p))
        fail(source, element, "mesh file '" + p.string() + "' does not exist");
      std::error_code ec;
      if (!std::filesystem::is_regular_file(p, ec))
        core::input::fail<ModelError>(source + ": " + element, "a mesh file (a regular file)",
                                      "'" + p.string() + "', which is a folder or not a file");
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

namespace {

// urdfdom's links hold their children by shared_ptr: releasing a 20,000-link chain frees it
// one nested destructor per link. Cutting those edges first lets the map free them flat.
struct FlatRelease {
  urdf::ModelInterfaceSharedPtr& model;
  ~FlatRelease() {
    if (!model) return;
    for (auto& [name, link] : model->links_) {
      link->child_links.clear();
      link->child_joints.clear();
    }
  }
};

// Parses with urdfdom, its console output collected into the message. tinyxml (under
// urdfdom) recurses once per element level: deeper nesting than a URDF can have is refused
// before it parses.
urdf::ModelInterfaceSharedPtr parse(const std::string& xml, const std::string& source) {
  namespace in = core::input;
  if (in::xmlNestingDepth(xml) > in::kMaxNesting)
    in::fail<ModelError>(source,
                         fmt::format("XML elements nested at most {} levels deep", in::kMaxNesting),
                         "a deeper nesting");
  urdf::ModelInterfaceSharedPtr urdf;
  CollectingHandler handler;
  {
    std::lock_guard<std::mutex> lock(parseMutex());
    console_bridge::useOutputHandler(&handler);
    urdf = urdf::parseURDF(xml);
    console_bridge::restorePreviousOutputHandler();
  }
  // urdfdom drops an <inertial>, <visual> or <collision> it cannot parse (a NaN, "1 2" for
  // three numbers, an empty mass) and goes on with an error on the console: any error it
  // reports fails the load, so a link never loses its mass or shapes silently.
  if (!urdf || !handler.errors.empty()) {
    FlatRelease release{urdf};
    const auto& msgs = handler.errors.empty() ? handler.messages : handler.errors;
    std::string why = msgs.empty() ? "not a valid URDF" : in::quote(msgs.front());
    for (std::size_t i = 1; i < msgs.size() && i < 3; ++i) why += "; " + in::quote(msgs[i]);
    throw ModelError(source + ": cannot parse URDF: " + why);
  }
  return urdf;
}

// A revolute joint's unit axis; a zero, non-finite or overflowing axis is an error.
Eigen::Vector3d unitAxis(const urdf::Vector3& a, const std::string& source,
                         const std::string& element) {
  const Eigen::Vector3d axis(a.x, a.y, a.z);
  requireFinite(source, element, {axis.x(), axis.y(), axis.z()});
  const double n = axis.norm();
  if (!std::isfinite(n))
    core::input::fail<ModelError>(
        source + ": " + element, "an axis whose length is a finite number",
        fmt::format("({}, {}, {})", core::input::number(axis.x()), core::input::number(axis.y()),
                    core::input::number(axis.z())));
  if (n < 1e-9) fail(source, element, "zero axis (expected a unit vector)");
  return axis.normalized();
}

Joint convertJoint(const urdf::Joint& uj, int parent_link, const std::string& source) {
  const std::string jel = "joint '" + uj.name + "'";
  Joint joint;
  joint.name = uj.name;
  joint.parent_link = parent_link;
  requireFinitePose(source, jel, uj.parent_to_joint_origin_transform);
  joint.X_PJ = toIsometry(uj.parent_to_joint_origin_transform);
  switch (uj.type) {
    case urdf::Joint::FIXED:
      joint.type = JointType::kFixed;
      break;
    case urdf::Joint::REVOLUTE: {
      joint.type = JointType::kRevolute;
      if (!uj.limits)
        fail(source, jel, "revolute joint without <limit> (expected lower, upper, velocity)");
      requireFinite(source, jel + " <limit>",
                    {uj.limits->lower, uj.limits->upper, uj.limits->velocity});
      if (!(uj.limits->lower < uj.limits->upper))
        fail(source, jel + " <limit>", "lower limit must be below the upper limit");
      joint.lower = uj.limits->lower;
      joint.upper = uj.limits->upper;
      joint.velocity_limit = uj.limits->velocity;
      joint.effort_limit = uj.limits->effort;
      joint.axis_J = unitAxis(uj.axis, source, jel + " <axis>");
      break;
    }
    default:
      fail(source, jel, "unsupported joint type (ppsbed supports revolute and fixed joints)");
  }
  return joint;
}

// Appends a link with its inertial and shapes; returns its index.
int addLink(RobotModel& model, const urdf::Link& ul, int parent_joint, const std::string& source,
            const MeshContext& mesh_dir) {
  const int li = static_cast<int>(model.links.size());
  model.links.push_back({});
  Link& link = model.links.back();
  link.name = ul.name;
  link.parent_joint = parent_joint;
  const std::string el = "link '" + ul.name + "'";
  if (ul.inertial) {
    const auto& in = *ul.inertial;
    requireFinitePose(source, el + " <inertial>", in.origin);
    requireFinite(source, el + " <inertial>",
                  {in.mass, in.ixx, in.ixy, in.ixz, in.iyy, in.iyz, in.izz});
    link.inertial.mass = in.mass;
    link.inertial.X_LI = toIsometry(in.origin);
    link.inertial.I_I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  }
  for (const auto& v : ul.visual_array) {
    Geometry g = convertGeometry(v->geometry, v->origin, source, el + " <visual>", mesh_dir);
    if (v->material)
      g.rgba = Eigen::Vector4d(v->material->color.r, v->material->color.g, v->material->color.b,
                               v->material->color.a);
    link.visuals.push_back(g);
  }
  for (const auto& c : ul.collision_array)
    link.collisions.push_back(
        convertGeometry(c->geometry, c->origin, source, el + " <collision>", mesh_dir));
  return li;
}

}  // namespace

RobotModel loadUrdfString(const std::string& xml, const std::string& source,
                          const std::string& mesh_dir, const UrdfOptions& options) {
  const MeshContext meshes{mesh_dir, &options.package_path};
  urdf::ModelInterfaceSharedPtr urdf = parse(xml, source);
  FlatRelease release{urdf};
  RobotModel model;
  model.name = urdf->getName();
  model.source = source;
  auto root = urdf->getRoot();
  if (!root) throw ModelError(source + ": URDF has no root link");

  // Depth-first walk from the root, children in joint-name order, with an explicit stack: a
  // chain of 20,000 links is as deep as a call stack can go.
  struct Frame {
    int link;
    std::vector<urdf::JointSharedPtr> children;
    std::size_t next = 0;
  };
  std::set<std::string> visited;
  auto enter = [&](const urdf::LinkConstSharedPtr& ul, int parent_joint) {
    if (!visited.insert(ul->name).second)
      fail(source, "link '" + ul->name + "'", "reached twice (expected one tree, got a loop)");
    Frame f{addLink(model, *ul, parent_joint, source, meshes), ul->child_joints};
    std::sort(f.children.begin(), f.children.end(),
              [](const auto& a, const auto& b) { return a->name < b->name; });
    return f;
  };
  std::vector<Frame> stack;
  stack.push_back(enter(root, -1));
  while (!stack.empty()) {
    Frame& f = stack.back();
    if (f.next == f.children.size()) {
      stack.pop_back();
      continue;
    }
    const urdf::Joint& uj = *f.children[f.next++];
    const int li = f.link;
    Joint joint = convertJoint(uj, li, source);
    const int ji = static_cast<int>(model.joints.size());
    if (joint.type == JointType::kRevolute) {
      joint.movable_index = static_cast<int>(model.movable.size());
      model.movable.push_back(ji);
    }
    model.joints.push_back(joint);
    model.links[li].child_joints.push_back(ji);
    auto child = urdf->getLink(uj.child_link_name);
    if (!child)
      fail(source, "joint '" + uj.name + "'",
           "child link '" + uj.child_link_name + "' does not exist");
    model.joints[ji].child_link = static_cast<int>(model.links.size());
    stack.push_back(enter(child, ji));  // f is not used after this
  }
  if (model.links.size() != urdf->links_.size())
    throw ModelError(source + ": " + std::to_string(urdf->links_.size() - model.links.size()) +
                     " link(s) are not connected to the root '" + root->name +
                     "' (expected one tree)");
  return model;
}

RobotModel loadUrdfFile(const std::string& path, const UrdfOptions& options) {
  const std::string xml =
      core::input::readInputFileAs<ModelError>(path, "URDF file", kMaxUrdfBytes);
  const std::string dir = std::filesystem::path(path).parent_path().string();
  return loadUrdfString(xml, path, dir.empty() ? "." : dir, options);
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
