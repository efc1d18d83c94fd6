#pragma once
// Grasp sets generated for any object and any effector (issue 14; docs/grasp-sets.md
// "Generated sets"): from an object's triangle mesh and effector models - a human hand (a tree
// of finger bones with capsules, roles named below) or a robot gripper (links with collision
// meshes and finger joints) - a finite set of grasps in the schema of grasp.hpp.
//
// How: the object's surface is sampled (deterministically from the seed); at every sample the
// chord through the object along the inward normal is measured (sphere tracing on the exact
// distance of grasp_contact_check.hpp), and the local geometry picks the families:
//   pinch        chord <= kPinchMaxWidth_m: thumb and index pads close on a thin part (wire,
//                rim, edge, handle), approaches spread round the chord;
//   wrap         a roughly round cross-section (the chord across it within 35% of the chord)
//                of diameter within the hand's wrap range, long enough for the fingers: the
//                part under the proximal phalanges, every finger curled until each phalanx
//                touches, then the thumb; directions round the part, thumb either way;
//   palm_squeeze both hands' palms pushed onto two opposing flat faces (two_arm) for an object
//                too large or heavy-looking for one hand (see isTooBigForOneHand);
//   gripper      the gripper's tool frame at the chord's middle, approaching from directions
//                spread round the chord, fingers opened as far as clear, then closed;
//   hands_and_gripper  a palm squeeze with a gripper closure that touches neither hand.
// Every candidate is made with grasp_effector's moves (push until contact, close until the
// pads touch, 0.05 mm resolution) and kept only when the physical check holds (no body but a
// pad deeper than 1 mm, every pad within 1 mm of the surface, opposing pads apart) and its
// contact quality (graspQuality below) resists gravity in at least min_resisted directions.
//
// Pure: no I/O. Deterministic for a given mesh, effectors, options and seed (the worker
// threads' results are merged in candidate order). Thread-safe: no shared mutable state.

#include <Eigen/Geometry>
#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "planner/collision/triangle_mesh.hpp"
#include "planner/manipulation/grasp.hpp"
#include "planner/manipulation/grasp_contact_check.hpp"
#include "planner/manipulation/grasp_effector.hpp"

namespace intent::planner {

// The roles of a human hand's links (VRM names: the hand bone, <side>Thumb..., <side>Index...).
struct HandRoles {
  struct Chain {
    std::vector<std::string> links;  // base to tip (3 links)
    std::vector<std::string> keys;   // the flexion DOF keys of those links, base to tip
  };
  std::string palm;              // the hand bone's link (link 0 of the model)
  Chain thumb;                   // metacarpal, proximal, distal
  std::vector<Chain> fingers;    // index, middle, ring, little (index first)
  Eigen::Vector3d palm_point = Eigen::Vector3d::Zero();     // palm centre, effector frame [m]
  Eigen::Vector3d palm_normal = -Eigen::Vector3d::UnitZ();  // unit, out of the palm
  Eigen::Vector3d finger_dir = Eigen::Vector3d::UnitY();    // unit, wrist -> fingertips
  EffectorPosture pinch;  // the named pinch posture (thumb pad meets index pad); empty = no pinch
  // Named wrap postures (diameter [m], name, e.g. {0.03, "wrap_30mm"}): a wrap is named after
  // the one nearest its part's diameter ("wrap" when there are none).
  std::vector<std::pair<double, std::string>> wrap_postures;
  std::string palm_posture = "palm";  // the name palm grasps carry
};

// The roles of a gripper's links.
struct GripperRoles {
  std::vector<std::string> finger_keys;   // the finger joints (URDF names)
  std::vector<std::string> finger_links;  // the links each moves (its pad), same order
  std::vector<double> open, closed;       // per key: the open and the closed limit
};

// One effector the generator makes grasps for.
struct GeneratorEffector {
  enum class Kind { kHand, kGripper };
  Kind kind = Kind::kHand;
  EffectorModel model;  // model.name = the grasp files' effector ("left_hand", "gripper")
  HandRoles hand;       // kHand
  GripperRoles gripper;  // kGripper: the tool frame (effector frame) approaches along its +Z
};

// The generator's version: raised whenever a change makes it generate different sets from
// the same input, so that sets cached from an older generator (app/auto_grasps.hpp) are not
// used again.
inline constexpr int kGraspGeneratorVersion = 4;

struct GraspGeneratorOptions {
  std::uint64_t seed = 1;            // surface sampling
  int max_grasps = 300;              // cap on the whole set (the paper's sets: 100-300)
  double tolerance_m = 0.001;        // the physical check's 1 mm
  double friction = 0.5;             // Coulomb coefficient of the quality test
  int surface_samples = 160;         // chord sites examined per object
  int threads = 2;                   // worker threads (results do not depend on it)
  double density_kg_m3 = 1000.0;     // for the heavy-looking rule
  // A grasp is kept when it resists gravity in at least this many of the 26 directions: the
  // issue asks for "some direction"; 3 keeps a margin, since a grasp that holds in one
  // direction only depends on how the normals at an edge are estimated.
  int min_resisted = 3;
  // Candidates tried per effector and family: pinch 200, wrap 40, gripper 110, palm squeeze 96,
  // hands and gripper 60, times this (fewer: faster, smaller sets).
  double budget_scale = 1.0;
};

// The contact quality of one grasp (docs/grasp-sets.md "Quality"): the contacts are the
// object-surface points under every pad (within the tolerance, 1 mm: a soft pad pressed that far;
// at most the 8 most spread per pad), each with a friction cone of
// coefficient mu (8-sided pyramid) and, for soft (capsule) pads, torsional friction
// mu * 5 mm about its normal. Gravity directions: 26 (faces, edges and corners of a cube).
// A direction is resisted when the gravity wrench about the object's centroid lies in the
// cone of the contact wrenches (non-negative least squares, residual < 1e-6 relative).
struct GraspQuality {
  int contacts = 0;             // contact points found under the pads
  int resisted = 0;             // gravity directions (of 26) the contacts can resist
  double score() const { return resisted / 26.0; }  // the reported quality, 0..1
};

// A generated set with what the generator saw.
struct GeneratedGraspSet {
  GraspSet set;                                  // ids 0..n-1; object = options' name
  std::vector<GraspQuality> quality;             // per grasp, same order
  std::map<std::string, int> candidates, kept;   // per family: made and tried / kept
  std::map<std::string, int> dropped;  // "family: stage" -> count (no room, effectors touch,
                                       // physical check, quality)
  std::map<std::string, std::string> first_problem;  // family -> first physical-check problem
  std::string reason;  // why the set is empty (or why a family is missing), for the user
  std::string rule;    // one line describing what was generated (the files' `rule`)
  bool heavy = false;  // too large or heavy-looking for one hand (one-arm grasps left out)
};

// Widths of the families (the shipped hand: pads 7.8-9.4 mm in radius, fingers 2 cm per
// phalanx): the pinch opening, the wrap diameters the curled fingers can close on.
inline constexpr double kPinchMaxWidth_m = 0.03;
inline constexpr double kWrapMinDiameter_m = 0.015, kWrapMaxDiameter_m = 0.09;

// Checks the mesh: non-empty, closed (every edge, after welding coincident vertices, bounds
// exactly two triangles), within a fingertip and an arm span. Empty string when usable, else
// the reason.
std::string graspableMeshProblem(const TriangleMesh& mesh);

// The two-arm rule: the object's smallest bounding-box extent exceeds kWrapMaxDiameter_m and
// no chord is thin enough to pinch, or its volume times density exceeds 2 kg.
bool isTooBigForOneHand(const TriangleMesh& mesh, double density_kg_m3, double min_chord_m);

// Generates the set. Effectors with problems (a hand without the finger roles, a gripper
// without fingers) are reported in `reason` and skipped. Never throws for bad geometry: an
// unusable mesh gives an empty set and the reason.
GeneratedGraspSet generateGraspSet(const TriangleMesh& object, const std::string& object_name,
                                   const std::vector<GeneratorEffector>& effectors,
                                   const GraspGeneratorOptions& options = {});

// The contact pads of a grasp effector by its posture, as docs/grasp-sets.md states them:
// thumb and index distal for a pinch, the palm for palm, every finger phalanx for a wrap, the
// fingers for a gripper.
std::set<std::string> generatorPads(const GeneratorEffector& effector, const std::string& posture);

// The physical check of a grasp with these effectors (bodies posed, pads by posture, opposing
// pads: thumb/index for a pinch, each pair of gripper fingers, two palms).
GraspContactVerdict checkGeneratedGrasp(const ContactObject& object,
                                        const std::vector<GeneratorEffector>& effectors,
                                        const Grasp& grasp, double tolerance_m);

// The contact quality of a grasp (see GraspQuality). `centroid` = the object's centre of mass.
GraspQuality graspQuality(const ContactObject& object,
                          const std::vector<GeneratorEffector>& effectors, const Grasp& grasp,
                          const Eigen::Vector3d& centroid, double tolerance_m, double friction);

// The object's centroid (of the enclosed volume; of the vertices for a degenerate mesh).
Eigen::Vector3d meshCentroid(const TriangleMesh& mesh);
// The enclosed volume (m^3, >= 0).
double meshVolume(const TriangleMesh& mesh);

}  // namespace intent::planner
