#include "planner/collision/collision_context.hpp"

#include <algorithm>
#include <cstdint>
#include <shared_mutex>
#include <stdexcept>

#include "planner/collision/fcl_world_data.hpp"

namespace intent::planner {
namespace {

BodyId bodyOf(const fcl::CollisionObjectd* object) {
  return static_cast<BodyId>(reinterpret_cast<std::intptr_t>(object->getUserData()));
}

// Shared by the broadphase callbacks of one query.
struct QueryData {
  const CollisionWorld* world = nullptr;
  const AllowedContacts* allowed = nullptr;
  bool collect_all = false;  // collisionReport: keep going after the first contact
  bool done = false;
  CollisionReport* report = nullptr;
  fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  fcl::DistanceRequestd distance_request;
  fcl::DistanceResultd distance_result;
  double min_distance = 0.0;
  double limit = 0.0;

  bool skip(BodyId a, BodyId b) const { return !world->pairChecked(a, b) || allowed->allows(a, b); }
};

// True when two touching bodies of an allowed contact overlap by at most its tolerance
// (the three measures of AllowedContact, world_state.hpp).
bool withinTolerance(const CollisionWorld& world, const AllowedContact& contact,
                     const fcl::CollisionObjectd& object_a, const fcl::CollisionObjectd& object_b,
                     fcl::CollisionResultd& scratch) {
  const double depth = contact.max_penetration_m;
  if (!(depth > 0.0)) return false;
  const Eigen::Isometry3d pose_a(object_a.getTransform().matrix());
  const Eigen::Isometry3d pose_b(object_b.getTransform().matrix());
  const auto& shell_a = world.convexShape(contact.a);
  const auto& shell_b = world.convexShape(contact.b);
  if (contact.separation.isZero() && (shell_a || shell_b)) {
    if (shell_a && reachesDeeperThan(*shell_a, pose_a, world.mesh(contact.b), pose_b, depth)) {
      return false;
    }
    if (shell_b && reachesDeeperThan(*shell_b, pose_b, world.mesh(contact.a), pose_a, depth)) {
      return false;
    }
    return true;
  }
  // Directional: `a` moved by the tolerance along the separation must be clear of `b`.
  const Eigen::Vector3d direction =
      contact.separation.isZero() ? Eigen::Vector3d::UnitZ() : contact.separation.normalized();
  fcl::Transform3d lifted = object_a.getTransform();
  lifted.translation() += depth * direction;
  fcl::CollisionRequestd request;
  scratch.clear();
  fcl::collide(object_a.collisionGeometry().get(), lifted, object_b.collisionGeometry().get(),
               object_b.getTransform(), request, scratch);
  return !scratch.isCollision();
}

bool collideCallback(fcl::CollisionObjectd* o1, fcl::CollisionObjectd* o2, void* raw) {
  QueryData& data = *static_cast<QueryData*>(raw);
  if (data.done) return true;
  const BodyId a = bodyOf(o1), b = bodyOf(o2);
  if (!data.world->pairChecked(a, b)) return false;
  data.result.clear();
  fcl::collide(o1, o2, data.request, data.result);
  if (!data.result.isCollision()) return false;
  const AllowedContact* allowed = data.allowed->find(a, b);
  if (allowed != nullptr) {
    const bool forward = allowed->a == a;
    if (withinTolerance(*data.world, *allowed, forward ? *o1 : *o2, forward ? *o2 : *o1,
                        data.result)) {
      return false;
    }
  }
  data.report->contacts.push_back({std::min(a, b), std::max(a, b), allowed != nullptr});
  data.done = !data.collect_all;
  return data.done;
}

bool distanceCallback(fcl::CollisionObjectd* o1, fcl::CollisionObjectd* o2, void* raw,
                      double& best) {
  QueryData& data = *static_cast<QueryData*>(raw);
  const BodyId a = bodyOf(o1), b = bodyOf(o2);
  if (data.skip(a, b)) {
    best = data.min_distance;
    return false;
  }
  data.distance_result.clear();
  fcl::distance(o1, o2, data.distance_request, data.distance_result);
  data.min_distance = std::min(data.min_distance, std::max(0.0, data.distance_result.min_distance));
  best = data.min_distance;
  return data.min_distance <= 0.0;
}

}  // namespace

std::string CollisionReport::describe(const CollisionWorld& world) const {
  std::string text;
  for (const Contact& c : contacts) {
    if (!text.empty()) text += ", ";
    text += world.pairName(c.a, c.b);
    if (c.too_deep) text += " (deeper than the contact allows)";
  }
  return text;
}

struct CollisionContext::Impl {
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> objects;  // per BodyId
  fcl::DynamicAABBTreeCollisionManagerd static_manager;
  fcl::DynamicAABBTreeCollisionManagerd dynamic_manager;
  std::vector<std::vector<Eigen::Isometry3d>> link_poses;  // per arm, FK scratch
  bool has_static = false;
  bool has_dynamic = false;
  QueryData query;
};

CollisionContext::CollisionContext(const CollisionWorld& world)
    : world_(world), impl_(std::make_unique<Impl>()) {
  const FclWorldData& data = world.fclData();
  {
    std::unique_lock<std::shared_mutex> lock(data.geometry_mutex);
    for (BodyId id = 0; id < world.bodyCount(); ++id) {
      auto object = std::make_unique<fcl::CollisionObjectd>(data.geometry[id]);
      object->setUserData(reinterpret_cast<void*>(static_cast<std::intptr_t>(id)));
      if (world.body(id).kind == BodyKind::kStatic) {
        const Eigen::Isometry3d& pose = world.staticPose(id);
        object->setTransform(pose.linear(), pose.translation());
        object->computeAABB();
      }
      impl_->objects.push_back(std::move(object));
    }
  }
  for (BodyId id = 0; id < world.bodyCount(); ++id) {
    if (world.body(id).kind == BodyKind::kStatic) {
      impl_->static_manager.registerObject(impl_->objects[id].get());
      impl_->has_static = true;
    } else {
      impl_->dynamic_manager.registerObject(impl_->objects[id].get());
      impl_->has_dynamic = true;
    }
  }
  impl_->static_manager.setup();
  impl_->dynamic_manager.setup();
  impl_->link_poses.resize(world.armCount());
  impl_->query.world = &world;
  impl_->query.distance_request.enable_nearest_points = false;
}

CollisionContext::~CollisionContext() = default;

void CollisionContext::place(const WorldState& state) {
  if (static_cast<int>(state.arm_q.size()) != world_.armCount()) {
    throw std::invalid_argument("WorldState has " + std::to_string(state.arm_q.size()) +
                                " arm configurations, the world has " +
                                std::to_string(world_.armCount()) + " arms");
  }
  for (int a = 0; a < world_.armCount(); ++a) {
    const ArmModel& arm = world_.arm(a);
    if (arm.bodies.empty()) continue;
    std::vector<Eigen::Isometry3d>& poses = impl_->link_poses[a];
    arm.tree->forwardKinematics(state.arm_q[a], poses, arm.world_from_root);
    for (std::size_t k = 0; k < arm.bodies.size(); ++k) {
      const BodyId id = arm.bodies[k];
      const Eigen::Isometry3d pose = poses[world_.body(id).link] * arm.link_from_body[k];
      impl_->objects[id]->setTransform(pose.linear(), pose.translation());
      impl_->objects[id]->computeAABB();
    }
  }
  if (world_.objectBody() >= 0) {
    fcl::CollisionObjectd& object = *impl_->objects[world_.objectBody()];
    object.setTransform(state.world_from_object.linear(), state.world_from_object.translation());
    object.computeAABB();
  }
  if (impl_->has_dynamic) impl_->dynamic_manager.update();
  impl_->query.allowed = &state.allowed;
}

bool CollisionContext::inCollision(const WorldState& state) {
  std::shared_lock<std::shared_mutex> lock(world_.fclData().geometry_mutex);
  CollisionReport report;
  place(state);
  ++collision_checks_;
  QueryData& q = impl_->query;
  q.collect_all = false;
  q.done = false;
  q.report = &report;
  if (impl_->has_dynamic) {
    if (impl_->has_static)
      impl_->dynamic_manager.collide(&impl_->static_manager, &q, collideCallback);
    if (!q.done) impl_->dynamic_manager.collide(&q, collideCallback);
  }
  return report.inCollision();
}

CollisionReport CollisionContext::collisionReport(const WorldState& state) {
  std::shared_lock<std::shared_mutex> lock(world_.fclData().geometry_mutex);
  CollisionReport report;
  place(state);
  ++collision_checks_;
  QueryData& q = impl_->query;
  q.collect_all = true;
  q.done = false;
  q.request.num_max_contacts = 1;
  q.report = &report;
  if (impl_->has_dynamic) {
    if (impl_->has_static)
      impl_->dynamic_manager.collide(&impl_->static_manager, &q, collideCallback);
    impl_->dynamic_manager.collide(&q, collideCallback);
  }
  std::sort(report.contacts.begin(), report.contacts.end(),
            [](const Contact& x, const Contact& y) { return x.a != y.a ? x.a < y.a : x.b < y.b; });
  return report;
}

double CollisionContext::clearance(const WorldState& state, double limit_m) {
  std::shared_lock<std::shared_mutex> lock(world_.fclData().geometry_mutex);
  place(state);
  ++distance_queries_;
  QueryData& q = impl_->query;
  q.min_distance = limit_m;
  if (impl_->has_dynamic) {
    if (impl_->has_static)
      impl_->dynamic_manager.distance(&impl_->static_manager, &q, distanceCallback);
    if (q.min_distance > 0.0) impl_->dynamic_manager.distance(&q, distanceCallback);
  }
  return q.min_distance;
}

}  // namespace intent::planner
