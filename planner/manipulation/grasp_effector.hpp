#pragma once
// An effector for grasp making (docs/grasp-sets.md "Closing"): a kinematic tree of links - a
// human hand's bones with their capsules, or a gripper's palm and fingers with their collision
// meshes - with revolute DOFs, posed in an object's frame, and the two moves a grasp is made
// of: pushing the effector along a direction until it first touches the object, and closing a
// DOF until the links it carries touch. Contact is decided by the exact signed distances of
// grasp_contact_check.hpp, to a stated resolution. Pure; a model is immutable once built.

#include <Eigen/Geometry>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "planner/manipulation/grasp_contact_check.hpp"

namespace intent::planner {

// One DOF of a link, about (revolute) or along (prismatic) an axis fixed in the link's frame.
struct EffectorDof {
  std::string key;  // posture key ("indexProximal", "finger1_joint")
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  // unit, link frame
  double min_rad = 0.0;                             // lower limit (m for a prismatic DOF)
  double max_rad = 0.0;                             // upper limit (m for a prismatic DOF)
  bool prismatic = false;  // true: the link slides by q metres along the axis (URDF prismatic)
};

// One link: placed on its parent at zero DOF values, then moved by its DOFs in order
// (R(axis_1, q_1) R(axis_2, q_2) ..., a prismatic DOF a translation q axis), carrying capsules
// and/or a collision mesh.
struct EffectorLink {
  std::string name;                                                    // bone or link name
  int parent = -1;                                                     // index; parents first
  Eigen::Isometry3d parent_from_link = Eigen::Isometry3d::Identity();  // at zero DOF values
  std::vector<EffectorDof> dofs;                                       // applied in order
  std::vector<Capsule> capsules;                                       // link frame
  std::shared_ptr<const ContactObject> mesh;                           // link frame, or null
};

// The whole effector. Link 0 is the root; the effector frame (the hand bone's frame, the
// gripper's tool frame) is root_from_effector in the root's frame.
struct EffectorModel {
  std::string name;                                                      // "left_hand", "gripper"
  std::vector<EffectorLink> links;                                       // parents first
  Eigen::Isometry3d root_from_effector = Eigen::Isometry3d::Identity();  // effector frame
  // Index of a link by name, or -1.
  int find(const std::string& link) const;
  // The limits of a DOF key; throws std::out_of_range for an unknown key.
  std::pair<double, double> limits(const std::string& key) const;
  // Links that a DOF moves (the link that has it and every descendant), in link order.
  std::vector<int> movedBy(const std::string& key) const;
};

// DOF values by key (missing keys are 0).
using EffectorPosture = std::map<std::string, double>;

// Every link's pose in the object frame, with the effector frame at object_from_effector.
std::vector<Eigen::Isometry3d> poseEffector(const EffectorModel& model,
                                            const EffectorPosture& posture,
                                            const Eigen::Isometry3d& object_from_effector);

// The posed links as bodies for checkGraspContacts; links without geometry are left out;
// is_pad is set for the links named in `pads`. link_of_body receives each body's link index.
std::vector<GraspBody> effectorBodies(const EffectorModel& model, const EffectorPosture& posture,
                                      const Eigen::Isometry3d& object_from_effector,
                                      const std::set<std::string>& pads,
                                      std::vector<int>* link_of_body = nullptr);

// Signed distance (m; < 0 penetration) of the given links to the object, exact when under
// 5 cm; a penetration reads as at most 0.5 mm deep (the searches only need its sign); links
// without geometry count as far away. The physical check measures full depths.
double linksSignedDistance(const ContactObject& object, const EffectorModel& model,
                           const EffectorPosture& posture,
                           const Eigen::Isometry3d& object_from_effector,
                           const std::vector<int>& links);

// As linksSignedDistance, but any penetration reads as -kContactResolution_m (its depth is not
// measured: for a mesh link that costs thousands of insideness tests); positive distances are
// the same exact values. For searches that only need to know "clear or not".
double linksClearance(const ContactObject& object, const EffectorModel& model,
                      const EffectorPosture& posture,
                      const Eigen::Isometry3d& object_from_effector,
                      const std::vector<int>& links);

// The resolution of the contact searches below: the found contact lies within this distance
// (m) of touching, on the side of touching that was asked for.
inline constexpr double kContactResolution_m = 5e-5;

// Moves the effector along `direction` (object frame, unit) from object_from_effector by the
// smallest distance in [0, max_travel_m] at which `links` touch the object (signed distance
// within kContactResolution_m above 0). Returns the travel, or a negative value if they never
// touch within max_travel_m or already penetrate at 0.
double pushUntilContact(const ContactObject& object, const EffectorModel& model,
                        const EffectorPosture& posture,
                        const Eigen::Isometry3d& object_from_effector,
                        const Eigen::Vector3d& direction, double max_travel_m,
                        const std::vector<int>& links);

// Closes DOF `key` from its value in `posture` towards `target` (either side) and stops where
// a link it moves first touches the object (signed distance within kContactResolution_m above
// 0), or at the target if nothing touches. Writes the value into `posture`; returns true if it
// stopped on a contact. Contact is found by steps of at most step_rad followed by bisection.
bool closeUntilContact(const ContactObject& object, const EffectorModel& model,
                       EffectorPosture& posture, const Eigen::Isometry3d& object_from_effector,
                       const std::string& key, double target, double step_rad = 0.02);

// Like closeUntilContact, by conservative advancement instead of fixed steps: each step moves
// no point of the links the DOF carries by more than their current distance to the object (at
// most 5 cm, at least 0.5 mm), so no step can pass through a part together with a pad thicker
// than that, then bisection to the same resolution. Same contract and result tolerance as
// closeUntilContact; usually far fewer distance queries.
bool closeByAdvancement(const ContactObject& object, const EffectorModel& model,
                        EffectorPosture& posture, const Eigen::Isometry3d& object_from_effector,
                        const std::string& key, double target);

}  // namespace intent::planner
