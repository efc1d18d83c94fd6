#pragma once
// The physical check of a grasp (docs/grasp-sets.md "Physical check"): given the bodies of the
// posed effector - capsules (a human hand's phalanges and palm) or triangle meshes (a gripper's
// links) - in the object frame, and the object's triangle mesh, report for every body its
// signed distance to the object (negative = penetration depth), and for every pair of opposing
// pads their distance to each other. A grasp holds physically when no body penetrates by more
// than the tolerance except the contact pads, every pad lies within the tolerance of the
// surface (neither deeper nor farther), and opposing pads stay apart.
//
// Exact geometry: capsule distances are segment-triangle distances; mesh distances are
// triangle-triangle distances; insideness is the winding number of the object along a ray, so
// objects made of overlapping closed parts (a tube pushed into a box) count as solid.
// Penetration depths are sampled along a capsule's axis every 0.1 mm (error <= 0.05 mm) or over
// a mesh's surface every 0.5 mm (error <= 0.35 mm). Pure: no I/O; immutable after construction.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

#include "planner/collision/triangle_mesh.hpp"

namespace intent::planner {

// A capsule: the points within radius_m of the segment a-b (object frame, metres).
struct Capsule {
  Eigen::Vector3d a = Eigen::Vector3d::Zero();  // segment end
  Eigen::Vector3d b = Eigen::Vector3d::Zero();  // segment end
  double radius_m = 0.0;                        // radius
};

// One body of a posed effector: a union of capsules, or a triangle mesh placed in the object
// frame (exactly one of the two is non-empty).
struct GraspBody {
  std::string name;               // bone or link name, for reports
  bool is_pad = false;            // a contact pad: must touch the surface, may press into it
  std::vector<Capsule> capsules;  // object frame
  TriangleMesh mesh;              // mesh frame (closed, outward-facing triangles)
  Eigen::Isometry3d object_from_mesh = Eigen::Isometry3d::Identity();  // mesh placement
};

// Measurements of one body.
struct BodyContact {
  std::string name;              // GraspBody::name
  bool is_pad = false;           // GraspBody::is_pad
  double signed_distance_m = 0;  // > 0 gap to the object, < 0 penetration depth (capped)
};

// The distance between two opposing pads (< 0: they overlap by that much).
struct PadPairContact {
  std::string first, second;  // body names
  double distance_m = 0;      // exact for capsules; surface distance for meshes
};

// Everything measured for one grasp.
struct GraspContactReport {
  std::vector<BodyContact> bodies;    // one per GraspBody, in order
  std::vector<PadPairContact> pairs;  // one per requested opposing pair, in order
};

// Pass/fail against a tolerance, with one line per violation.
struct GraspContactVerdict {
  bool ok = true;                     // no violation
  std::vector<std::string> problems;  // "leftIndexDistal: 2.3 mm from the surface (pad)"
};

// The object's geometry with a bounding-volume hierarchy over its triangles. Owns a copy of
// the mesh. Immutable after construction; const queries are safe from several threads.
class ContactObject {
 public:
  // Builds the hierarchy; throws std::invalid_argument for an empty or malformed mesh.
  explicit ContactObject(const TriangleMesh& mesh);
  ~ContactObject();
  ContactObject(ContactObject&&) noexcept;
  ContactObject& operator=(ContactObject&&) noexcept;

  // Distance (m) from p to the surface, exact.
  double surfaceDistance(const Eigen::Vector3d& p) const;
  // Winding number of the surface around p (>= 1 inside a closed part; 0 outside).
  int winding(const Eigen::Vector3d& p) const;
  // Signed distance: negative inside.
  double signedDistance(const Eigen::Vector3d& p) const;
  // Smallest signed distance of any point of the segment a-b, minus radius: the capsule's
  // signed distance (> 0 gap, < 0 penetration). Distances beyond cutoff_m are returned as is
  // or larger (only distances under the cutoff are exact).
  double capsuleSignedDistance(const Capsule& c, double cutoff_m = 0.05) const;
  // Signed distance of a closed triangle mesh placed by object_from_mesh: the exact surface
  // distance when apart; when they intersect, minus the deepest sampled point of either surface
  // inside the other (sampling stops once the depth exceeds depth_cap_m).
  double meshSignedDistance(const ContactObject& mesh, const Eigen::Isometry3d& object_from_mesh,
                            double cutoff_m = 0.05, double depth_cap_m = 0.01) const;
  // Exact distance between the surfaces of this mesh and another placed by
  // this_from_other (0 when they intersect).
  double meshDistance(const ContactObject& other, const Eigen::Isometry3d& this_from_other,
                      double cutoff_m = 0.05) const;
  // The mesh it was built from.
  const TriangleMesh& mesh() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Measures every body against the object and every opposing pair (indices into bodies).
GraspContactReport checkGraspContacts(const ContactObject& object,
                                      const std::vector<GraspBody>& bodies,
                                      const std::vector<std::pair<int, int>>& opposing_pads);

// Judges a report: non-pads penetrate at most tolerance_m, pads lie within tolerance_m of the
// surface on either side, opposing pads are apart (distance > 0).
GraspContactVerdict judgeGraspContacts(const GraspContactReport& report, double tolerance_m);

// Signed distance between two capsules (< 0: overlap depth).
double capsuleDistance(const Capsule& first, const Capsule& second);

}  // namespace intent::planner
