#pragma once
// Test and benchmark worlds for the collision and search modules: a seated human's right arm
// (planner/kinematics HumanArm) at a table with the glasses on it, a PUMA 560 around a box, and a
// rigid bar passing a narrow slot in a wall. Link geometry is made of capsules and boxes here,
// the way app/ will later attach meshes. Shared by tests/planner/** and tests/bench/bench_planner.

#include <Eigen/Geometry>
#include <cmath>
#include <memory>
#include <numbers>
#include <stdexcept>

#include "planner/collision/arm_joint_space.hpp"
#include "planner/collision/collision_world.hpp"
#include "planner/collision/object_pose_space.hpp"
#include "planner/ik/human_arm_ik.hpp"
#include "planner/ik/six_r_ik.hpp"
#include "planner/kinematics/human_arm.hpp"
#include "planner/kinematics/puma_arm.hpp"

namespace intent::planner::fixtures {

// A capsule on `link` around the segment from -> to (link frame).
inline LinkGeometrySpec capsuleBetween(int link, std::string name, double radius,
                                       const Eigen::Vector3d& from, const Eigen::Vector3d& to) {
  LinkGeometrySpec spec;
  spec.link = link;
  spec.mesh = makeCapsuleMesh(std::move(name), radius, (to - from).norm());
  spec.link_from_mesh.translation() = from;
  spec.link_from_mesh.linear() =
      Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), to - from).toRotationMatrix();
  return spec;
}

// A static box obstacle of full size `size` centred at `centre`.
inline StaticObstacleSpec box(std::string name, const Eigen::Vector3d& size,
                              const Eigen::Vector3d& centre) {
  StaticObstacleSpec spec{makeBoxMesh(std::move(name), size), Eigen::Isometry3d::Identity()};
  spec.world_from_mesh.translation() = centre;
  return spec;
}

inline constexpr double kTableTop = 0.72;    // table surface height (m)
inline constexpr double kTableEdgeY = 0.25;  // near edge of the table (m, forward of the shoulder)

// The seated human's right arm at a table, the glasses resting on it.
struct HumanTableScene {
  std::shared_ptr<HumanArm> arm;
  std::unique_ptr<CollisionWorld> world;
  BodyId table = -1, glasses = -1;
  Eigen::Isometry3d glasses_pose = Eigen::Isometry3d::Identity();

  // World state: the arm at q, glasses on the table (contact with the table allowed).
  WorldState state(const Eigen::VectorXd& q) const {
    WorldState s;
    s.arm_q = {q};
    s.world_from_object = glasses_pose;
    s.allowed = AllowedContacts::objectRestingOn(*world, table);
    return s;
  }
  // Arm configuration whose wrist centre reaches `wrist` (world) by the human-arm IK.
  Eigen::VectorXd reach(const Eigen::Vector3d& wrist) const {
    HumanArmIk ik(*arm);
    HumanArmIkSolution solution;
    const Status status = ik.solvePosition(wrist, solution);
    if (!status.ok()) throw std::runtime_error("fixture IK: " + status.message);
    return solution.q;
  }
  // Arm configuration with the wrist centre at `wrist` (world), the wrist flexed so that the
  // fingertips point as low as the wrist's range allows (a side grasp of an object on the table).
  Eigen::VectorXd reachHandDown(const Eigen::Vector3d& wrist) const {
    Eigen::VectorXd q = reach(wrist);
    const KinematicTree& tree = arm->tree();
    const int flexion = HumanArm::kWristFlexion;
    double best_z = 1e9, best = 0.0;
    for (double f = tree.lowerLimits()[flexion]; f <= tree.upperLimits()[flexion]; f += 0.05) {
      q[flexion] = f;
      const double z = (arm->handPose(q) * Eigen::Vector3d(0, 0, -0.17)).z();
      if (z < best_z) {
        best_z = z;
        best = f;
      }
    }
    q[flexion] = best;
    return q;
  }
};

inline HumanTableScene makeHumanTableScene() {
  HumanTableScene scene;
  HumanArmParameters parameters;
  parameters.parent_from_shoulder.translation() = Eigen::Vector3d(0.18, 0.0, 1.00);
  scene.arm = std::make_shared<HumanArm>(parameters);
  const KinematicTree& tree = scene.arm->tree();
  auto tree_ptr = std::shared_ptr<const KinematicTree>(scene.arm, &scene.arm->tree());

  CollisionWorldSpec spec;
  spec.obstacles.push_back(
      box("table", {1.3, 0.75, 0.04}, {0.15, kTableEdgeY + 0.375, kTableTop - 0.02}));
  spec.obstacles.push_back(box("torso", {0.30, 0.22, 0.62}, {0.0, -0.02, 0.76}));
  ArmSpec arm{.name = "right_arm",
              .tree = tree_ptr,
              .world_from_root = Eigen::Isometry3d::Identity(),
              .links = {}};
  const HumanArmParameters& p = scene.arm->parameters();
  const int upper = tree.findLink("rightUpperArm"), lower = tree.findLink("rightLowerArm"),
            hand = tree.findLink("rightHand");
  arm.links.push_back(capsuleBetween(upper, "upper_arm", 0.045, Eigen::Vector3d::Zero(),
                                     {0, 0, -p.upper_arm_length_m}));
  arm.links.push_back(capsuleBetween(lower, "forearm", 0.035, Eigen::Vector3d::Zero(),
                                     {0, 0, -p.forearm_length_m}));
  LinkGeometrySpec palm{hand, makeBoxMesh("hand", {0.08, 0.03, 0.16}),
                        Eigen::Isometry3d::Identity()};
  palm.link_from_mesh.translation() = Eigen::Vector3d(0, 0, -0.09);
  arm.links.push_back(palm);
  spec.arms.push_back(std::move(arm));
  spec.object = makeBoxMesh("glasses", {0.14, 0.05, 0.045});
  spec.always_allowed.push_back({"torso", "upper_arm"});
  scene.world = std::make_unique<CollisionWorld>(std::move(spec));
  scene.table = *scene.world->findBody("table");
  scene.glasses = scene.world->objectBody();
  scene.glasses_pose.translation() = Eigen::Vector3d(0.30, 0.40, kTableTop + 0.0225);
  return scene;
}

// A PUMA 560 on the floor with a box in front of it.
struct RobotBoxScene {
  std::shared_ptr<const KinematicTree> tree;
  std::unique_ptr<CollisionWorld> world;

  WorldState state(const Eigen::VectorXd& q) const {
    WorldState s;
    s.arm_q = {q};
    return s;
  }
  // Joint values (closed-form 6R IK, the solution nearest `reference`) that put the flange at
  // `flange` pointing straight down.
  Eigen::VectorXd reach(const Eigen::Vector3d& flange, const Vector6d& reference) const {
    const KinematicChain chain(*tree, 0, tree->findLink("arm_flange"));
    SixRGeometry geometry;
    Status status = extractSixRGeometry(chain, geometry);
    if (!status.ok()) throw std::runtime_error("fixture 6R geometry: " + status.message);
    Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
    target.translation() = flange;
    target.linear() =
        Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitX()).toRotationMatrix();
    Vector6d q;
    status = SixRIk(geometry).solve(target, reference, q);
    if (!status.ok()) throw std::runtime_error("fixture 6R IK: " + status.message);
    return q;
  }
};

inline RobotBoxScene makeRobotBoxScene(bool with_box = true) {
  RobotBoxScene scene;
  scene.tree = std::make_shared<const KinematicTree>(buildPumaTree(PumaParameters::puma560()));
  const KinematicTree& tree = *scene.tree;
  CollisionWorldSpec spec;
  spec.obstacles.push_back(box("floor", {2.0, 2.0, 0.02}, {0, 0, -0.01}));
  if (with_box) spec.obstacles.push_back(box("box", {0.25, 0.40, 0.75}, {0.62, 0.0, 0.375}));
  ArmSpec arm{.name = "robot",
              .tree = scene.tree,
              .world_from_root = Eigen::Isometry3d::Identity(),
              .links = {}};
  arm.links.push_back(capsuleBetween(0, "column", 0.09, Eigen::Vector3d::Zero(), {0, 0, 0.58}));
  // One capsule per link along the offset to the next joint (the DH geometry).
  for (int i = 1; i <= 5; ++i) {
    const int link = tree.findLink("arm_link" + std::to_string(i));
    const int next = tree.findJoint("arm_joint_" + std::to_string(i + 1));
    const Eigen::Vector3d offset = tree.joint(next).origin.translation();
    if (offset.norm() < 1e-6) continue;
    arm.links.push_back(capsuleBetween(link, "link" + std::to_string(i), i == 2 ? 0.06 : 0.05,
                                       Eigen::Vector3d::Zero(), offset));
  }
  arm.links.push_back(capsuleBetween(tree.findLink("arm_link6"), "gripper", 0.04,
                                     Eigen::Vector3d::Zero(), {0, 0, 0.12}));
  spec.arms.push_back(std::move(arm));
  spec.always_allowed.push_back({"floor", "column"});
  scene.world = std::make_unique<CollisionWorld>(std::move(spec));
  return scene;
}

// A wall across x = 0 with a square slot, and a bar that must turn to pass it. With
// `open_slot` false the wall is solid and larger than the object's reach (no path exists).
struct SlotScene {
  std::unique_ptr<CollisionWorld> world;
  Eigen::Vector3d lower{-0.45, -0.35, 0.15}, upper{0.45, 0.35, 0.85};  // object origin box (m)
  Eigen::VectorXd start, goal;  // object configurations (x, y, z, rotation vector)

  WorldState base() const { return WorldState{}; }
};

inline SlotScene makeSlotScene(bool open_slot = true, double slot_m = 0.10) {
  SlotScene scene;
  CollisionWorldSpec spec;
  const double t = 0.04, c = 0.5, half = 0.5 * slot_m,
               extent = 1.4;  // wall thickness, slot centre z
  if (open_slot) {
    spec.obstacles.push_back(
        box("wall_below", {t, extent, c - half + 0.5}, {0, 0, (c - half - 0.5) / 2}));
    spec.obstacles.push_back(
        box("wall_above", {t, extent, 1.5 - (c + half)}, {0, 0, (c + half + 1.5) / 2}));
    spec.obstacles.push_back(
        box("wall_left", {t, extent / 2 - half, slot_m}, {0, -(half + extent / 2) / 2, c}));
    spec.obstacles.push_back(
        box("wall_right", {t, extent / 2 - half, slot_m}, {0, (half + extent / 2) / 2, c}));
  } else {
    spec.obstacles.push_back(box("wall", {t, extent, 2.0}, {0, 0, 0.5}));
  }
  spec.object = makeBoxMesh("bar", {0.05, 0.05, 0.30});
  scene.world = std::make_unique<CollisionWorld>(std::move(spec));
  scene.start.resize(6);
  scene.goal.resize(6);
  scene.start << -0.32, -0.10, 0.45, std::numbers::pi / 2, 0, 0;  // bar along y
  scene.goal << 0.32, 0.12, 0.55, 0, 0, 0;                        // bar along z
  return scene;
}

}  // namespace intent::planner::fixtures

namespace intent::planner::fixtures {

// Independent path check (does not use MotionValidator): samples every segment so that no joint
// or rotation-vector coordinate moves more than 0.1 deg and no position coordinate more than
// 1 mm between samples, and checks bounds and collisions at each sample. Returns the index of the
// first bad segment, or -1.
inline int firstInvalidSegment(const ConfigurationSpace& space,
                               const std::vector<Eigen::VectorXd>& path) {
  CollisionContext context(space.world());
  const bool object = dynamic_cast<const ObjectPoseSpace*>(&space) != nullptr;
  const double angle_step = 0.1 * std::numbers::pi / 180.0, position_step = 0.001;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const Eigen::VectorXd delta = path[i + 1] - path[i];
    double samples = 1.0;
    for (int k = 0; k < delta.size(); ++k) {
      const double step = object && k < 3 ? position_step : angle_step;
      samples = std::max(samples, std::ceil(std::abs(delta[k]) / step));
    }
    for (int s = 0; s <= static_cast<int>(samples); ++s) {
      const Eigen::VectorXd q = path[i] + (s / samples) * delta;
      if (!space.withinBounds(q) || context.inCollision(space.worldState(q))) {
        return static_cast<int>(i);
      }
    }
  }
  return -1;
}

}  // namespace intent::planner::fixtures
