#include "assets/src/robot.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <sstream>
#include <vector>

#include "assets/src/mesh.hpp"
#include "assets/src/scene_writer.hpp"
#include "assets/src/text.hpp"

namespace intent::assets {
namespace {

using Eigen::Isometry3d;
using Eigen::Vector3d;
constexpr double kPi = std::numbers::pi;

// PUMA 560 link parameters (Craig, Introduction to Robotics), metres.
constexpr double kA2 = 0.4318, kA3 = 0.0203, kD3 = 0.15005, kD4 = 0.4318;
constexpr double kShoulderHeight = 0.6604;  // floor mount to the joint-2 axis
constexpr double kJoint1Height = 0.40;      // top of the pedestal
constexpr double kFlange = 0.056;           // wrist centre to the flange face (d6)
constexpr double kPalmThickness = 0.03;

Eigen::Matrix3d zToY() {
  return Eigen::AngleAxisd(-kPi / 2, Vector3d::UnitX()).toRotationMatrix();
}

// A cylinder of `length` along Y centred at `c`.
Mesh cylinderY(const Vector3d& c, double r, double length, int seg) {
  return transformed(makeCylinder(r, length, seg, "m"), at(c - Vector3d(0, length / 2, 0), zToY()));
}
// A cylinder along Z from z0 to z1 at (x, y).
Mesh cylinderZ(double x, double y, double z0, double z1, double r, int seg) {
  return transformed(makeCylinder(r, z1 - z0, seg, "m"), at({x, y, z0}));
}
Mesh box(const Vector3d& c, const Vector3d& half) {
  return transformed(makeBox(half, "m"), at(c));
}

// Visual (fine) and collision (coarse, convex pieces) meshes of one link, in the link frame.
struct LinkMeshes {
  std::string name;
  Mesh visual, collision;
  std::string material;
};

std::vector<LinkMeshes> buildLinks(const GripperGeometry& g) {
  std::vector<LinkMeshes> links;
  auto add = [&](const std::string& name, const std::string& material, auto build) {
    LinkMeshes l;
    l.name = name;
    l.material = material;
    l.visual.material = l.collision.material = "m";
    build(l.visual, 32);
    build(l.collision, 10);
    links.push_back(l);
  };
  add("base_link", "grey", [](Mesh& m, int s) {
    append(m, cylinderZ(0, 0, 0, 0.04, 0.16, s));
    append(m, cylinderZ(0, 0, 0.04, kJoint1Height - 0.03, 0.085, s));
    append(m, cylinderZ(0, 0, kJoint1Height - 0.03, kJoint1Height, 0.11, s));
  });
  const double j2 = kShoulderHeight - kJoint1Height;
  add("link1", "orange", [&](Mesh& m, int s) {
    append(m, cylinderZ(0, 0, 0, j2 - 0.05, 0.095, s));
    append(m, cylinderY({0, -0.02, j2}, 0.10, 0.20, s));
  });
  add("link2", "orange", [](Mesh& m, int s) {
    append(m, cylinderY({0, -0.075, 0}, 0.085, 0.09, s));
    append(m, box({0, -0.075, kA2 / 2}, {0.055, 0.04, kA2 / 2 - 0.04}));
    append(m, cylinderY({0, -0.075, kA2}, 0.07, 0.08, s));
  });
  add("link3", "orange", [](Mesh& m, int s) {
    append(m, cylinderY({0, 0, 0}, 0.065, 0.07, s));
    append(m, transformed(makeFrustum(0.055, 0.045, 0.20, s, "m"), at({kA3, 0, 0.03})));
  });
  add("link4", "grey",
      [](Mesh& m, int s) { append(m, cylinderZ(0, 0, 0, kD4 - 0.23 - 0.045, 0.045, s)); });
  add("link5", "grey", [](Mesh& m, int s) { append(m, cylinderY({0, 0, 0}, 0.042, 0.10, s)); });
  add("link6", "grey",
      [](Mesh& m, int s) { append(m, cylinderZ(0, 0, 0.035, kFlange, 0.032, s)); });
  add("gripper_palm", "dark", [&](Mesh& m, int s) {
    append(m, cylinderZ(0, 0, 0, kPalmThickness, g.palm_radius + 0.012, s));
  });
  add("finger", "dark", [&](Mesh& m, int s) {
    append(m, box({0, 0, g.finger_length / 2}, {g.finger_radius, 0.010, g.finger_length / 2}));
    append(m, transformed(makeSphere(g.finger_radius, s, s / 2, "m"), at({0, 0, g.finger_length})));
  });
  return links;
}

std::string origin(const Vector3d& xyz, const Vector3d& rpy = Vector3d::Zero()) {
  return "<origin xyz=\"" + num(xyz.x()) + " " + num(xyz.y()) + " " + num(xyz.z()) + "\" rpy=\"" +
         num(rpy.x(), 9) + " " + num(rpy.y(), 9) + " " + num(rpy.z(), 9) + "\"/>";
}

struct JointSpec {
  std::string name, parent, child;
  Vector3d xyz, rpy = Vector3d::Zero(), axis;
  double lower_deg, upper_deg, velocity, acceleration, effort;
};

}  // namespace

GripperGeometry gripperGeometry() {
  return {};
}

double gripperAngleForRadius(double radius) {
  const GripperGeometry g;
  const double s = (g.palm_radius - g.finger_radius - radius) / g.finger_length;
  return std::clamp(std::asin(std::clamp(s, -1.0, 1.0)), g.min_rad, g.max_rad);
}

GripperCollision gripperCollision() {
  const GripperGeometry g = gripperGeometry();
  GripperCollision c;
  for (const auto& l : buildLinks(g)) {
    if (l.name == "gripper_palm") c.palm = l.collision;
    if (l.name == "finger") c.finger = l.collision;
  }
  for (int i = 0; i < 3; ++i) {
    const double a = 2 * kPi * i / 3;
    c.palm_from_joint[static_cast<std::size_t>(i)] =
        at({g.palm_radius * std::cos(a), g.palm_radius * std::sin(a), kPalmThickness},
           Eigen::AngleAxisd(a, Vector3d::UnitZ()).toRotationMatrix());
  }
  c.palm_from_tool = at({0, 0, kPalmThickness + g.tool_depth});
  c.min_rad = g.min_rad;
  c.max_rad = g.max_rad;
  return c;
}

std::string generateRobot(const std::string& dir, std::string& report) {
  const GripperGeometry g = gripperGeometry();
  const std::string root = dir + "/robots/arm6/";
  std::filesystem::create_directories(root + "meshes");
  const auto links = buildLinks(g);
  std::size_t visual_tris = 0, collision_tris = 0;
  for (const auto& l : links) {
    if (auto e = writeStl(l.visual, root + "meshes/" + l.name + ".visual.stl"); !e.empty())
      return e;
    if (auto e = writeStl(l.collision, root + "meshes/" + l.name + ".collision.stl"); !e.empty())
      return e;
    visual_tris += l.visual.triangles.size();
    collision_tris += l.collision.triangles.size();
  }

  const double j2 = kShoulderHeight - kJoint1Height;
  std::vector<JointSpec> joints = {
      {"joint1",
       "base_link",
       "link1",
       {0, 0, kJoint1Height},
       {0, 0, 0},
       {0, 0, 1},
       -160,
       160,
       2.0,
       4.0,
       97.6},
      {"joint2", "link1", "link2", {0, 0, j2}, {0, 0, 0}, {0, 1, 0}, -110, 110, 1.8, 3.5, 186.4},
      {"joint3", "link2", "link3", {0, -kD3, kA2}, {0, 0, 0}, {0, 1, 0}, -135, 135, 2.2, 4.5, 89.4},
      {"joint4", "link3", "link4", {kA3, 0, 0.23}, {0, 0, 0}, {0, 0, 1}, -170, 170, 4.0, 8.0, 24.2},
      {"joint5",
       "link4",
       "link5",
       {0, 0, kD4 - 0.23},
       {0, 0, 0},
       {0, 1, 0},
       -100,
       100,
       4.0,
       8.0,
       20.1},
      {"joint6", "link5", "link6", {0, 0, 0}, {0, 0, 0}, {0, 0, 1}, -180, 180, 5.0, 10.0, 21.3},
  };
  for (int i = 0; i < 3; ++i) {
    const double a = 2 * kPi * i / 3;
    joints.push_back({"finger" + std::to_string(i + 1) + "_joint",
                      "gripper_palm",
                      "finger" + std::to_string(i + 1),
                      {g.palm_radius * std::cos(a), g.palm_radius * std::sin(a), kPalmThickness},
                      {0, 0, a},
                      {0, -1, 0},
                      g.min_rad * 180 / kPi,
                      g.max_rad * 180 / kPi,
                      2.0,
                      6.0,
                      10.0});
  }

  std::ostringstream u;
  u << "<?xml version=\"1.0\"?>\n"
    << "<!-- Generated by make_assets (assets/src/robot.cpp); do not edit. See docs/assets.md.\n"
    << "     arm6: a six-revolute-joint arm with PUMA 560 link geometry (a2 = 0.4318, a3 = "
       "0.0203,\n"
    << "     d3 = 0.15005, d4 = 0.4318 m; joints 4, 5, 6 intersect at the wrist centre) and a\n"
    << "     three-finger gripper (finger1_joint..finger3_joint, 3 DOF). Z up, metres, radians.\n"
    << "     Zero configuration = \"vertical\": the arm stands straight up; this is its named\n"
    << "     non-obstructive configuration. Acceleration limits and named configurations are in\n"
    << "     arm6.limits.yaml (URDF has no field for them). Mesh paths are relative to this file. "
       "-->\n"
    << "<robot name=\"arm6\">\n"
    << "  <material name=\"orange\"><color rgba=\"0.85 0.45 0.1 1\"/></material>\n"
    << "  <material name=\"grey\"><color rgba=\"0.6 0.6 0.62 1\"/></material>\n"
    << "  <material name=\"dark\"><color rgba=\"0.15 0.15 0.17 1\"/></material>\n";
  auto link = [&](const std::string& name, const LinkMeshes* m) {
    u << "  <link name=\"" << name << "\">\n";
    if (m) {
      u << "    <visual>" << origin({0, 0, 0}) << "<geometry><mesh filename=\"meshes/" << m->name
        << ".visual.stl\"/></geometry><material name=\"" << m->material << "\"/></visual>\n"
        << "    <collision>" << origin({0, 0, 0}) << "<geometry><mesh filename=\"meshes/" << m->name
        << ".collision.stl\"/></geometry></collision>\n";
    }
    u << "  </link>\n";
  };
  for (const auto& l : links) {
    if (l.name == "finger") {
      for (int i = 1; i <= 3; ++i) link("finger" + std::to_string(i), &l);
    } else {
      link(l.name, &l);
    }
  }
  link("tool", nullptr);
  for (const auto& j : joints) {
    u << "  <joint name=\"" << j.name << "\" type=\"revolute\">\n"
      << "    <parent link=\"" << j.parent << "\"/><child link=\"" << j.child << "\"/>\n"
      << "    " << origin(j.xyz, j.rpy) << "\n"
      << "    <axis xyz=\"" << num(j.axis.x()) << " " << num(j.axis.y()) << " " << num(j.axis.z())
      << "\"/>\n"
      << "    <limit lower=\"" << num(j.lower_deg * kPi / 180, 6) << "\" upper=\""
      << num(j.upper_deg * kPi / 180, 6) << "\" velocity=\"" << num(j.velocity) << "\" effort=\""
      << num(j.effort) << "\"/>\n"
      << "  </joint>\n";
    if (j.name == "joint6") {
      u << "  <joint name=\"gripper_mount\" type=\"fixed\">\n"
        << "    <parent link=\"link6\"/><child link=\"gripper_palm\"/>\n    "
        << origin({0, 0, kFlange}) << "\n  </joint>\n";
    }
  }
  u << "  <joint name=\"tool_frame\" type=\"fixed\">\n"
    << "    <parent link=\"gripper_palm\"/><child link=\"tool\"/>\n    "
    << origin({0, 0, kPalmThickness + g.tool_depth}) << "\n  </joint>\n"
    << "</robot>\n";
  if (auto e = writeText(root + "arm6.urdf", u.str()); !e.empty()) return e;

  std::ostringstream y;
  y << "# Generated by make_assets (assets/src/robot.cpp); do not edit. See docs/assets.md.\n"
    << "# Joint limits of arm6.urdf in MoveIt's joint_limits.yaml layout (radians, rad/s, "
       "rad/s^2),\n"
    << "# adding the acceleration limits URDF cannot express, and the named configurations.\n"
    << "joint_limits:\n";
  for (const auto& j : joints) {
    y << "  " << j.name
      << ": {has_position_limits: true, min_position: " << num(j.lower_deg * kPi / 180)
      << ", max_position: " << num(j.upper_deg * kPi / 180)
      << ", has_velocity_limits: true, max_velocity: " << num(j.velocity)
      << ", has_acceleration_limits: true, max_acceleration: " << num(j.acceleration) << "}\n";
  }
  y << "named_configurations:\n"
    << "  vertical: {joint1: 0, joint2: 0, joint3: 0, joint4: 0, joint5: 0, joint6: 0}  # "
       "non-obstructive\n"
    << "gripper_postures:\n"
    << "  open: {finger1_joint: " << num(g.min_rad) << ", finger2_joint: " << num(g.min_rad)
    << ", finger3_joint: " << num(g.min_rad) << "}\n"
    << "  closed: {finger1_joint: 0.9, finger2_joint: 0.9, finger3_joint: 0.9}\n"
    << "kinematics:  # PUMA 560 parameters of the chain (metres)\n"
    << "  a2: " << num(kA2) << "\n  a3: " << num(kA3) << "\n  d3: " << num(kD3)
    << "\n  d4: " << num(kD4) << "\n  shoulder_height: " << num(kShoulderHeight)
    << "\n  flange: " << num(kFlange)
    << "\n  tool_from_flange: " << num(kPalmThickness + g.tool_depth) << "\n";
  if (auto e = writeText(root + "arm6.limits.yaml", y.str()); !e.empty()) return e;
  report += "arm6.urdf: 6 arm joints + 3 finger joints, " + std::to_string(links.size()) +
            " link meshes, " + std::to_string(visual_tris) + " visual / " +
            std::to_string(collision_tris) + " collision triangles\n";
  return {};
}

}  // namespace intent::assets
