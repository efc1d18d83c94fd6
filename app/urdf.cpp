#include "app/urdf.hpp"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "app/diagnostic.hpp"

namespace intent::app {

namespace {

namespace fs = std::filesystem;

// Collects urdfdom's error messages instead of letting them reach stderr.
class CapturingHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR && first_error.empty())
      first_error = text;
  }
  std::string first_error;
};

// Line and column (1-based) of `<tag ... name="value"` in the text, or 0/0.
SourceLocation locate(const std::string& xml, const std::string& file, const std::string& tag,
                      const std::string& name) {
  SourceLocation where{file, 0, 0};
  const std::string needle = "name=\"" + name + "\"";
  for (std::size_t at = xml.find(needle); at != std::string::npos; at = xml.find(needle, at + 1)) {
    const std::size_t open = xml.rfind('<', at);
    if (open == std::string::npos || xml.compare(open + 1, tag.size(), tag) != 0) continue;
    where.line = 1 + static_cast<int>(std::count(xml.begin(), xml.begin() + open, '\n'));
    const std::size_t line_start = xml.rfind('\n', open);
    where.column =
        static_cast<int>(open - (line_start == std::string::npos ? 0 : line_start + 1)) + 1;
    return where;
  }
  return where;
}

// Position in the text of an element, for ordering by file order.
std::size_t position(const std::string& xml, const std::string& tag, const std::string& name) {
  const std::string needle = "<" + tag;
  for (std::size_t at = xml.find(needle); at != std::string::npos; at = xml.find(needle, at + 1)) {
    const std::size_t end = xml.find('>', at);
    const std::string head =
        xml.substr(at, end == std::string::npos ? std::string::npos : end - at);
    if (head.find("name=\"" + name + "\"") != std::string::npos) return at;
  }
  return std::string::npos;
}

Eigen::Isometry3d toIsometry(const urdf::Pose& pose) {
  Eigen::Isometry3d iso = Eigen::Isometry3d::Identity();
  iso.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  iso.linear() =
      Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z)
          .normalized()
          .toRotationMatrix();
  return iso;
}

std::string resolveMesh(const std::string& uri, const std::string& base_dir) {
  std::string path = uri;
  if (path.rfind("file://", 0) == 0) {
    path = path.substr(7);
  } else if (path.rfind("package://", 0) == 0) {
    // No ROS package index here: package://PKG/rest is taken relative to the URDF.
    const std::string rest = path.substr(10);
    const std::size_t slash = rest.find('/');
    path = slash == std::string::npos ? rest : rest.substr(slash + 1);
  }
  if (!base_dir.empty() && fs::path(path).is_relative())
    path = (fs::path(base_dir) / path).string();
  return fs::path(path).lexically_normal().string();
}

UrdfGeometry convertGeometry(const urdf::GeometrySharedPtr& geometry, const urdf::Pose& origin,
                             const std::string& base_dir, const SourceLocation& where,
                             const std::string& link) {
  UrdfGeometry out;
  out.origin = toIsometry(origin);
  if (!geometry)
    throw InputError(where, "URDF link '" + link + "' has a visual/collision without geometry");
  switch (geometry->type) {
    case urdf::Geometry::MESH: {
      const auto* mesh = static_cast<const urdf::Mesh*>(geometry.get());
      out.kind = UrdfGeometry::Kind::kMesh;
      out.mesh_uri = mesh->filename;
      out.mesh_path = resolveMesh(mesh->filename, base_dir);
      out.scale = Eigen::Vector3d(mesh->scale.x, mesh->scale.y, mesh->scale.z);
      if (!base_dir.empty() && !fs::exists(out.mesh_path))
        throw InputError(where, "URDF link '" + link + "': mesh '" + mesh->filename +
                                    "' not found (looked for " + out.mesh_path + ")");
      break;
    }
    case urdf::Geometry::BOX: {
      const auto* box = static_cast<const urdf::Box*>(geometry.get());
      out.kind = UrdfGeometry::Kind::kBox;
      out.size = Eigen::Vector3d(box->dim.x, box->dim.y, box->dim.z);
      break;
    }
    case urdf::Geometry::CYLINDER: {
      const auto* cylinder = static_cast<const urdf::Cylinder*>(geometry.get());
      out.kind = UrdfGeometry::Kind::kCylinder;
      out.size = Eigen::Vector3d(cylinder->radius, cylinder->length, 0);
      break;
    }
    case urdf::Geometry::SPHERE: {
      const auto* sphere = static_cast<const urdf::Sphere*>(geometry.get());
      out.kind = UrdfGeometry::Kind::kSphere;
      out.size = Eigen::Vector3d(sphere->radius, 0, 0);
      break;
    }
  }
  return out;
}

}  // namespace

UrdfRobot parseUrdfFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError({path, 0, 0}, "cannot read URDF file");
  std::stringstream text;
  text << in.rdbuf();
  const std::string dir = fs::absolute(fs::path(path)).parent_path().string();
  return parseUrdfString(text.str(), path, dir);
}

UrdfRobot parseUrdfString(const std::string& xml, const std::string& file,
                          const std::string& base_dir) {
  CapturingHandler handler;
  console_bridge::useOutputHandler(&handler);
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(xml);
  console_bridge::restorePreviousOutputHandler();
  if (!model)
    throw InputError({file, 0, 0},
                     "invalid URDF" + (handler.first_error.empty() ? std::string()
                                                                   : ": " + handler.first_error));
  UrdfRobot robot;
  robot.name = model->getName();
  robot.file = file;
  robot.root_link = model->getRoot()->name;

  // Links: root first, then file order.
  std::vector<urdf::LinkSharedPtr> links;
  for (const auto& [name, link] : model->links_) links.push_back(link);
  std::sort(links.begin(), links.end(), [&](const auto& a, const auto& b) {
    if ((a->name == robot.root_link) != (b->name == robot.root_link))
      return a->name == robot.root_link;
    return position(xml, "link", a->name) < position(xml, "link", b->name);
  });
  for (const urdf::LinkSharedPtr& link : links) {
    const SourceLocation where = locate(xml, file, "link", link->name);
    UrdfLink out;
    out.name = link->name;
    for (const urdf::VisualSharedPtr& visual : link->visual_array) {
      if (!visual) continue;
      out.visuals.push_back(convertGeometry(visual->geometry, visual->origin, base_dir, where, link->name));
      // urdfdom resolves <material name=.../> references to the robot's named materials.
      if (visual->material) {
        const urdf::Color& c = visual->material->color;
        out.visuals.back().color = Eigen::Vector4d(c.r, c.g, c.b, c.a);
      }
    }
    for (const urdf::CollisionSharedPtr& collision : link->collision_array)
      if (collision)
        out.collisions.push_back(
            convertGeometry(collision->geometry, collision->origin, base_dir, where, link->name));
    robot.links.push_back(std::move(out));
  }

  // Joints in file order.
  std::vector<urdf::JointSharedPtr> joints;
  for (const auto& [name, joint] : model->joints_) joints.push_back(joint);
  std::sort(joints.begin(), joints.end(), [&](const auto& a, const auto& b) {
    return position(xml, "joint", a->name) < position(xml, "joint", b->name);
  });
  for (const urdf::JointSharedPtr& joint : joints) {
    const SourceLocation where = locate(xml, file, "joint", joint->name);
    UrdfJoint out;
    out.name = joint->name;
    out.parent = joint->parent_link_name;
    out.child = joint->child_link_name;
    out.origin = toIsometry(joint->parent_to_joint_origin_transform);
    out.axis = Eigen::Vector3d(joint->axis.x, joint->axis.y, joint->axis.z);
    switch (joint->type) {
      case urdf::Joint::REVOLUTE:
        out.type = planner::JointType::kRevolute;
        break;
      case urdf::Joint::CONTINUOUS:
        out.type = planner::JointType::kRevolute;
        out.continuous = true;
        break;
      case urdf::Joint::PRISMATIC:
        out.type = planner::JointType::kPrismatic;
        break;
      case urdf::Joint::FIXED:
        out.type = planner::JointType::kFixed;
        break;
      default:
        throw InputError(where, "URDF joint '" + joint->name +
                                    "': only revolute, continuous, prismatic and fixed joints "
                                    "are supported");
    }
    if (out.type != planner::JointType::kFixed) {
      if (!(out.axis.norm() > 1e-9))
        throw InputError(where, "URDF joint '" + joint->name + "' has a zero axis");
      out.axis.normalize();
      if (out.continuous) {
        out.lower = -M_PI;
        out.upper = M_PI;
      } else if (joint->limits) {
        out.lower = joint->limits->lower;
        out.upper = joint->limits->upper;
      }
      if (joint->limits) {
        out.max_effort = joint->limits->effort;
        if (joint->limits->velocity > 0) out.max_velocity = joint->limits->velocity;
      }
      if (!(out.lower <= out.upper))
        throw InputError(where, "URDF joint '" + joint->name + "': lower limit " +
                                    std::to_string(out.lower) + " exceeds upper limit " +
                                    std::to_string(out.upper));
    }
    robot.joints.push_back(std::move(out));
  }
  return robot;
}

planner::KinematicTree toKinematicTree(const UrdfRobot& robot) {
  std::vector<std::string> names;
  for (const UrdfLink& link : robot.links) names.push_back(link.name);
  const auto index = [&](const std::string& name) {
    return static_cast<int>(std::find(names.begin(), names.end(), name) - names.begin());
  };
  std::vector<planner::JointSpec> specs;
  for (const UrdfJoint& joint : robot.joints) {
    planner::JointSpec spec;
    spec.name = joint.name;
    spec.type = joint.type;
    spec.parent_link = index(joint.parent);
    spec.child_link = index(joint.child);
    spec.origin = joint.origin;
    spec.axis = joint.axis;
    spec.lower = joint.lower;
    spec.upper = joint.upper;
    spec.max_velocity = joint.max_velocity;
    spec.max_acceleration = 2.0 * joint.max_velocity;
    specs.push_back(std::move(spec));
  }
  try {
    return planner::KinematicTree(std::move(names), std::move(specs));
  } catch (const std::invalid_argument& e) {
    throw InputError({robot.file, 0, 0},
                     std::string("URDF robot '") + robot.name + "': " + e.what());
  }
}

}  // namespace intent::app
