#pragma once
// The collision world of a shot (DESIGN.md "collision"; Koga et al. 1994 §3.1): static
// obstacles (table, chair, walls), the links of every arm and hand, and one movable object,
// each a triangle mesh turned into an FCL OBBRSS bounding-volume hierarchy. The world is
// built once and never changes; every query runs through a per-thread CollisionContext.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "planner/collision/convex_core.hpp"
#include "planner/collision/triangle_mesh.hpp"
#include "planner/kinematics/kinematic_tree.hpp"

namespace intent::planner {

// Index of a body in a CollisionWorld (0 .. bodyCount() - 1).
using BodyId = int;

// What a body is; decides where its pose comes from.
enum class BodyKind {
  kStatic,   // fixed in the world (table, chair, wall)
  kArmLink,  // rigidly attached to a link of an arm; moves with its joints
  kObject,   // the movable object; its pose is part of the world state
};

// A static obstacle: a mesh placed once in the world.
struct StaticObstacleSpec {
  TriangleMesh mesh;                                                  // name = body name
  Eigen::Isometry3d world_from_mesh = Eigen::Isometry3d::Identity();  // placement
};

// A mesh rigidly attached to one link of an arm.
struct LinkGeometrySpec {
  int link = 0;                                                      // KinematicTree link index
  TriangleMesh mesh;                                                 // name = body name
  Eigen::Isometry3d link_from_mesh = Eigen::Isometry3d::Identity();  // placement on the link
};

// An arm (or a hand, or an arm with its hand): a kinematic tree placed in the world plus the
// meshes of its links. Links joined by one joint never collide with each other (adjacency filter).
struct ArmSpec {
  std::string name;                                                   // "left_arm", "robot"
  std::shared_ptr<const KinematicTree> tree;                          // shared, immutable
  Eigen::Isometry3d world_from_root = Eigen::Isometry3d::Identity();  // base placement
  std::vector<LinkGeometrySpec> links;                                // geometry per link
};

// Everything the world is built from. Body names must be unique.
struct CollisionWorldSpec {
  std::vector<StaticObstacleSpec> obstacles;                        // static bodies
  std::vector<ArmSpec> arms;                                        // articulated bodies
  std::optional<TriangleMesh> object;                               // the movable object, if any
  std::vector<std::pair<std::string, std::string>> always_allowed;  // pairs never checked
};

// Description of one body, for reports and rules.
struct BodyInfo {
  std::string name;  // unique name
  BodyKind kind = BodyKind::kStatic;
  int arm = -1;                  // arm index for kArmLink
  int link = -1;                 // tree link index for kArmLink
  double bounding_radius_m = 0;  // farthest vertex from the body's own frame origin
};

// One arm as the world sees it: its tree, placement, the bodies on each link and the certified
// displacement radii of REFERENCE §5.
struct ArmModel {
  std::string name;                               // arm name
  std::shared_ptr<const KinematicTree> tree;      // kinematics
  Eigen::Isometry3d world_from_root;              // base placement
  std::vector<BodyId> bodies;                     // bodies attached to this arm
  std::vector<Eigen::Isometry3d> link_from_body;  // per entry of `bodies`
  // Per variable i: an upper bound (m) on the distance from joint i's axis to any point of any
  // body it moves, over all configurations; prismatic joints get 1 (they translate).
  Eigen::VectorXd displacement_radius_m;
};

struct FclWorldData;  // FCL geometry, private to the collision module (fcl_world_data.hpp)

// An immutable collision world. Ownership: owns its geometry; shares the kinematic trees.
// Threading: every const method may be called concurrently; queries need a CollisionContext
// per thread. Throws std::invalid_argument for a malformed spec (duplicate names, bad meshes,
// unknown link indices or allowed-pair names).
class CollisionWorld {
 public:
  // Builds the BVHs (OBBRSS) and the pair filter.
  explicit CollisionWorld(CollisionWorldSpec spec);
  ~CollisionWorld();
  CollisionWorld(const CollisionWorld&) = delete;
  CollisionWorld& operator=(const CollisionWorld&) = delete;

  // Number of bodies (static, link and object bodies together).
  int bodyCount() const { return static_cast<int>(bodies_.size()); }
  // Body description.
  const BodyInfo& body(BodyId id) const { return bodies_[id]; }
  // Body with this name, or std::nullopt.
  std::optional<BodyId> findBody(const std::string& name) const;
  // Number of arms.
  int armCount() const { return static_cast<int>(arms_.size()); }
  // Arm i.
  const ArmModel& arm(int i) const { return arms_[i]; }
  // Arm with this name, or -1.
  int findArm(const std::string& name) const;
  // The movable object's body, or -1 when the world has none.
  BodyId objectBody() const { return object_body_; }
  // Pose of a static body.
  const Eigen::Isometry3d& staticPose(BodyId id) const { return static_pose_[id]; }
  // The mesh a body was built from (object frame = mesh frame).
  const TriangleMesh& mesh(BodyId id) const { return meshes_[id]; }
  // The face planes of a body whose mesh is convex (up to 4096 triangles), else std::nullopt:
  // how allowed contacts measure penetration into it (world_state.hpp).
  const std::optional<ConvexPlanes>& convexShape(BodyId id) const { return convex_[id]; }
  // False for pairs never checked: static-static, same body, adjacent links, always-allowed.
  bool pairChecked(BodyId a, BodyId b) const { return checked_[a * bodyCount() + b] != 0; }
  // "a / b" with body names, for status messages.
  std::string pairName(BodyId a, BodyId b) const;

  // FCL geometry for contexts (internal to planner/collision).
  const FclWorldData& fclData() const { return *fcl_; }

 private:
  std::vector<BodyInfo> bodies_;
  std::vector<TriangleMesh> meshes_;
  std::vector<std::optional<ConvexPlanes>> convex_;
  std::vector<Eigen::Isometry3d> static_pose_;
  std::vector<ArmModel> arms_;
  std::vector<char> checked_;
  BodyId object_body_ = -1;
  std::unique_ptr<FclWorldData> fcl_;
};

}  // namespace intent::planner
