#include "planner/collision/collision_world.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <unordered_map>

#include "planner/collision/fcl_world_data.hpp"

namespace intent::planner {
namespace {

// An OBBRSS hierarchy over the mesh (REFERENCE §5: the fastest FCL BVH under rotation).
std::shared_ptr<fcl::CollisionGeometryd> makeBvh(const TriangleMesh& mesh) {
  auto model = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
  std::vector<fcl::Vector3d> points(mesh.vertices.begin(), mesh.vertices.end());
  std::vector<fcl::Triangle> triangles;
  triangles.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles) triangles.emplace_back(t[0], t[1], t[2]);
  model->beginModel(static_cast<int>(triangles.size()), static_cast<int>(points.size()));
  model->addSubModel(points, triangles);
  model->endModel();
  model->computeLocalAABB();
  return model;
}

double maxVertexNorm(const TriangleMesh& mesh, const Eigen::Isometry3d& frame_from_mesh) {
  double r = 0.0;
  for (const auto& v : mesh.vertices) r = std::max(r, (frame_from_mesh * v).norm());
  return r;
}

}  // namespace

CollisionWorld::CollisionWorld(CollisionWorldSpec spec) : fcl_(std::make_unique<FclWorldData>()) {
  std::unordered_map<std::string, BodyId> by_name;
  auto add_body = [&](TriangleMesh mesh, BodyKind kind, int arm, int link,
                      const Eigen::Isometry3d& pose) {
    validateMesh(mesh);
    if (mesh.name.empty()) throw std::invalid_argument("collision body with an empty name");
    if (!by_name.emplace(mesh.name, bodyCount()).second) {
      throw std::invalid_argument("duplicate collision body name '" + mesh.name + "'");
    }
    BodyInfo info;
    info.name = mesh.name;
    info.kind = kind;
    info.arm = arm;
    info.link = link;
    info.bounding_radius_m = boundingRadius(mesh);
    fcl_->geometry.push_back(makeBvh(mesh));
    convex_.push_back(convexPlanes(mesh));
    bodies_.push_back(std::move(info));
    meshes_.push_back(std::move(mesh));
    static_pose_.push_back(pose);
    return bodyCount() - 1;
  };

  for (auto& obstacle : spec.obstacles) {
    add_body(std::move(obstacle.mesh), BodyKind::kStatic, -1, -1, obstacle.world_from_mesh);
  }
  for (int a = 0; a < static_cast<int>(spec.arms.size()); ++a) {
    ArmSpec& arm_spec = spec.arms[a];
    if (!arm_spec.tree) throw std::invalid_argument("arm '" + arm_spec.name + "' has no tree");
    const KinematicTree& tree = *arm_spec.tree;
    ArmModel arm{.name = arm_spec.name,
                 .tree = arm_spec.tree,
                 .world_from_root = arm_spec.world_from_root,
                 .bodies = {},
                 .link_from_body = {},
                 .displacement_radius_m = Eigen::VectorXd::Zero(tree.dof())};
    for (auto& link_spec : arm_spec.links) {
      if (link_spec.link < 0 || link_spec.link >= tree.linkCount()) {
        throw std::invalid_argument("arm '" + arm_spec.name + "': mesh '" + link_spec.mesh.name +
                                    "' names link " + std::to_string(link_spec.link) +
                                    " outside the tree");
      }
      // Certified displacement radii (REFERENCE §5): for each joint on the way to this link,
      // bound the distance from the joint's origin (a point on its axis) to every vertex by the
      // lengths of the joint offsets further down the chain plus the vertex's distance from
      // the link frame; prismatic travel lengthens the chain by its largest excursion.
      const double mesh_reach = maxVertexNorm(link_spec.mesh, link_spec.link_from_mesh);
      const std::vector<int> chain = tree.jointsToLink(link_spec.link);
      double reach = mesh_reach;
      for (int c = static_cast<int>(chain.size()) - 1; c >= 0; --c) {
        const JointSpec& joint = tree.joint(chain[c]);
        const int variable = tree.variableOfJoint(chain[c]);
        if (variable >= 0) {
          double& r = arm.displacement_radius_m[variable];
          r = std::max(r, joint.type == JointType::kPrismatic ? 1.0 : reach);
        }
        reach += joint.origin.translation().norm();
        if (joint.type == JointType::kPrismatic) {
          reach += std::max(std::abs(joint.lower), std::abs(joint.upper));
        }
      }
      const BodyId id = add_body(std::move(link_spec.mesh), BodyKind::kArmLink, a, link_spec.link,
                                 Eigen::Isometry3d::Identity());
      arm.bodies.push_back(id);
      arm.link_from_body.push_back(link_spec.link_from_mesh);
    }
    arms_.push_back(std::move(arm));
  }
  if (spec.object) {
    object_body_ =
        add_body(std::move(*spec.object), BodyKind::kObject, -1, -1, Eigen::Isometry3d::Identity());
  }
  for (std::size_t i = 0; i < arms_.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (arms_[i].name == arms_[j].name) {
        throw std::invalid_argument("duplicate arm name '" + arms_[i].name + "'");
      }
    }
  }

  // Pair filter: every pair is checked except static-static, bodies on one link, and links
  // adjacent through one joint (geometry-less links in between, such as the zero-length links
  // of a 3-DOF shoulder, are looked through).
  const int n = bodyCount();
  checked_.assign(static_cast<std::size_t>(n) * n, 1);
  auto allow = [&](BodyId a, BodyId b) {
    checked_[a * n + b] = 0;
    checked_[b * n + a] = 0;
  };
  for (BodyId a = 0; a < n; ++a) {
    allow(a, a);
    for (BodyId b = 0; b < a; ++b) {
      if (bodies_[a].kind == BodyKind::kStatic && bodies_[b].kind == BodyKind::kStatic) allow(a, b);
    }
  }
  for (const ArmModel& arm : arms_) {
    const KinematicTree& tree = *arm.tree;
    std::vector<std::vector<BodyId>> on_link(tree.linkCount());
    for (BodyId b : arm.bodies) on_link[bodies_[b].link].push_back(b);
    for (int link = 0; link < tree.linkCount(); ++link) {
      for (BodyId a : on_link[link]) {
        for (BodyId b : on_link[link]) allow(a, b);
      }
      if (on_link[link].empty()) continue;
      // The nearest ancestor link carrying geometry is adjacent.
      int up = link;
      while (tree.parentJoint(up) >= 0) {
        up = tree.joint(tree.parentJoint(up)).parent_link;
        if (!on_link[up].empty()) break;
      }
      if (up == link) continue;
      for (BodyId a : on_link[link]) {
        for (BodyId b : on_link[up]) allow(a, b);
      }
    }
  }
  for (const auto& [first, second] : spec.always_allowed) {
    const auto a = findBody(first);
    const auto b = findBody(second);
    if (!a || !b) {
      throw std::invalid_argument("always-allowed pair names an unknown body: '" + first + "' / '" +
                                  second + "'");
    }
    allow(*a, *b);
  }
}

CollisionWorld::~CollisionWorld() = default;

std::optional<BodyId> CollisionWorld::findBody(const std::string& name) const {
  for (BodyId i = 0; i < bodyCount(); ++i) {
    if (bodies_[i].name == name) return i;
  }
  return std::nullopt;
}

int CollisionWorld::findArm(const std::string& name) const {
  for (int i = 0; i < armCount(); ++i) {
    if (arms_[i].name == name) return i;
  }
  return -1;
}

std::string CollisionWorld::pairName(BodyId a, BodyId b) const {
  return bodies_[a].name + " / " + bodies_[b].name;
}

}  // namespace intent::planner
