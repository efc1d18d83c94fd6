#include "assets/src/grasps.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <algorithm>
#include <assimp/Importer.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <optional>
#include <set>
#include <tuple>
#include <sstream>

#include "assets/src/effectors.hpp"
#include "assets/src/human.hpp"
#include "assets/src/props.hpp"
#include "assets/src/robot.hpp"
#include "assets/src/text.hpp"

namespace intent::assets {
namespace {

using Eigen::Isometry3d;
using Eigen::Matrix3d;
using Eigen::Vector3d;
constexpr double kDeg = std::numbers::pi / 180.0;

Vector3d mirrorY(const Vector3d& v) {
  return {v.x(), -v.y(), v.z()};
}

// The mirror image of a grasp across the object's XZ plane, for the other hand.
EffectorGrasp mirrored(const EffectorGrasp& g) {
  const Matrix3d M = Vector3d(1, -1, 1).asDiagonal();
  EffectorGrasp out = g;
  out.effector = g.effector == "left_hand"    ? "right_hand"
                 : g.effector == "right_hand" ? "left_hand"
                                              : g.effector;
  out.object_from_effector.linear() = M * g.object_from_effector.linear() * M;
  out.object_from_effector.translation() = mirrorY(g.object_from_effector.translation());
  return out;
}

// Orientation taking the hand's (finger_dir, palm_normal) to the object directions.
Matrix3d alignHand(const HandContact& hc, const Vector3d& finger_o, const Vector3d& normal_o) {
  Matrix3d bh, bo;
  bh << hc.finger_dir, hc.palm_normal, hc.finger_dir.cross(hc.palm_normal);
  bo << finger_o, normal_o, finger_o.cross(normal_o);
  return bo * bh.transpose();
}

// ---- Making grasps physically (docs/grasp-sets.md "Closing") ----
// Every grasp is made on the prop's own mesh (read back from the .glb just written) with the
// effector models of effectors.hpp: the hand or gripper is placed, pushed along its approach
// until it first touches, and its fingers close joint by joint until they touch. A grasp is
// kept only if the physical check passes (kTolerance_m, the 1 mm).
constexpr double kTolerance_m = 0.001;

struct Tools {
  const Skeleton& sk;
  const planner::ContactObject& object;
  planner::EffectorModel left, right, gripper;
  std::map<std::string, int>* rejected;  // by family
};

const planner::EffectorModel& modelOf(const Tools& t, const std::string& effector) {
  return effector == "left_hand" ? t.left : effector == "right_hand" ? t.right : t.gripper;
}

std::string sidePrefix(const std::string& effector) {
  return effector == "left_hand" ? "left" : "right";
}

// The contact pads of a posture: thumb and index tips for a pinch, the palm for a palm grasp,
// every phalanx of the four fingers for a wrap, the three fingers of the gripper.
}  // namespace

std::set<std::string> graspPads(const EffectorGrasp& g) {
  if (g.effector == "gripper") return {"finger1", "finger2", "finger3"};
  const std::string s = sidePrefix(g.effector);
  if (g.posture == "pinch") return {s + "ThumbDistal", s + "IndexDistal"};
  if (g.posture == "palm") return {s + "Hand"};
  std::set<std::string> out;
  for (const char* f : {"Index", "Middle", "Ring", "Little"})
    for (const char* seg : {"Proximal", "Intermediate", "Distal"}) out.insert(s + f + seg);
  return out;
}

namespace {

// The physical check of a whole grasp (every effector at once).
bool holds(const Tools& t, const Grasp& g) {
  std::vector<planner::GraspBody> bodies;
  std::vector<std::pair<int, int>> opposing;
  std::vector<int> palms;
  for (const EffectorGrasp& e : g.effectors) {
    const auto& model = modelOf(t, e.effector);
    const int first = static_cast<int>(bodies.size());
    const auto b = planner::effectorBodies(model, e.fingers, e.object_from_effector, graspPads(e));
    auto index = [&](const std::string& name) {
      for (std::size_t i = 0; i < b.size(); ++i)
        if (b[i].name == name) return first + static_cast<int>(i);
      return -1;
    };
    bodies.insert(bodies.end(), b.begin(), b.end());
    if (e.effector == "gripper") {
      const int f1 = index("finger1"), f2 = index("finger2"), f3 = index("finger3");
      opposing.insert(opposing.end(), {{f1, f2}, {f1, f3}, {f2, f3}});
    } else {
      const std::string s = sidePrefix(e.effector);
      if (e.posture == "pinch")
        opposing.push_back({index(s + "ThumbDistal"), index(s + "IndexDistal")});
      palms.push_back(index(s + "Hand"));
    }
  }
  if (palms.size() == 2) opposing.push_back({palms[0], palms[1]});
  const auto verdict = planner::judgeGraspContacts(
      planner::checkGraspContacts(t.object, bodies, opposing), kTolerance_m);
  if (!verdict.ok && std::getenv("MAKE_ASSETS_GRASP_DEBUG") &&
      (*t.rejected)[g.family] < 3) {  // why the first few of a family fail
    std::fprintf(stderr, "%s:", g.family.c_str());
    for (const auto& p : verdict.problems) std::fprintf(stderr, " [%s]", p.c_str());
    std::fprintf(stderr, "\n");
  }
  if (!verdict.ok) ++(*t.rejected)[g.family];
  return verdict.ok;
}

HandPosture zeroPosture() {
  HandPosture p;
  for (const auto& k : handPostureKeys()) p[k] = 0.0;
  return p;
}

// Pushes the effector along `dir` until any link touches; false if it never does (within 15 cm)
// or starts inside.
bool pushOn(const Tools& t, EffectorGrasp& g, const Vector3d& dir) {
  const auto& model = modelOf(t, g.effector);
  std::vector<int> all(model.links.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
  const double s =
      planner::pushUntilContact(t.object, model, g.fingers, g.object_from_effector, dir, 0.15, all);
  if (s < 0) return false;
  g.object_from_effector.pretranslate(s * dir);
  return true;
}

// The lowest point of the given links' capsules (object frame z).
double lowestPoint(const planner::EffectorModel& model, const EffectorGrasp& g,
                   const std::vector<int>& links) {
  const auto poses = planner::poseEffector(model, g.fingers, g.object_from_effector);
  double z = 1e9;
  for (int l : links)
    for (const planner::Capsule& c : model.links[static_cast<std::size_t>(l)].capsules)
      z = std::min({z, (poses[static_cast<std::size_t>(l)] * c.a).z() - c.radius_m,
                    (poses[static_cast<std::size_t>(l)] * c.b).z() - c.radius_m});
  return z;
}

// Clearance a grasp keeps above the plane z = 0, the surface an object standing on its bottom
// rests on: a finger grazing the table is a contact the planner's collision check (its own 1 mm
// rule) rejects, so such a grasp could never take the object from where it stands.
constexpr double kClear_m = 0.003;

// True when every link of the hand lies `margin` above the plane z = 0.
bool allAbove(const Tools& t, const EffectorGrasp& g, double margin) {
  const auto& model = modelOf(t, g.effector);
  std::vector<int> all(model.links.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
  return lowestPoint(model, g, all) >= margin;
}

// Closes the given DOFs in order, each from its current value towards `target` until a link it
// moves touches.
void closeDofs(const Tools& t, EffectorGrasp& g, const std::vector<std::string>& keys,
               const std::map<std::string, double>& target) {
  const auto& model = modelOf(t, g.effector);
  for (const auto& k : keys)
    planner::closeUntilContact(t.object, model, g.fingers, g.object_from_effector, k, target.at(k));
}

// Curls each finger onto the object: knuckle, then middle joint, then last joint, each until a
// link it moves touches (or its limit).
void curlFingers(const Tools& t, EffectorGrasp& g, const std::vector<std::string>& fingers) {
  const auto& model = modelOf(t, g.effector);
  for (const auto& f : fingers)
    for (const char* seg : {"Proximal", "Intermediate", "Distal"}) {
      const std::string k = f + seg;
      closeDofs(t, g, {k}, {{k, model.limits(k).second}});
    }
}

// A palm grasp on a flat face: centre c, outward normal n, thumb direction `thumb`. The fingers
// start straight and the thumb lifted (its metacarpal at its extension limit); the hand is
// rolled about the finger axis (the thenar stands 10 mm proud of the palm) in 1 degree steps
// until, pushed onto the face, the palm touches; then the fingers curl until they touch.
std::optional<EffectorGrasp> palmOnFace(const Tools& t, Side side, const Vector3d& c,
                                        const Vector3d& n, const Vector3d& thumb) {
  const HandContact hc = handContact(t.sk, side);
  const Vector3d palm_o = -n;
  const Vector3d finger_o =
      (side == Side::kLeft ? thumb.cross(palm_o) : palm_o.cross(thumb)).normalized();
  EffectorGrasp base;
  base.effector = side == Side::kLeft ? "left_hand" : "right_hand";
  base.posture = "palm";
  base.fingers = zeroPosture();
  const auto& model = modelOf(t, base.effector);
  base.fingers["thumbMetacarpal"] = model.limits("thumbMetacarpal").first;
  const std::string s = sidePrefix(base.effector);
  const int hand_link = model.find(s + "Hand");
  for (int step = 0; step <= 40; ++step) {
    const double roll = (step % 2 ? -1.0 : 1.0) * ((step + 1) / 2) * kDeg;
    EffectorGrasp g = base;
    g.object_from_effector = Isometry3d::Identity();
    g.object_from_effector.linear() =
        Eigen::AngleAxisd(roll, finger_o) * alignHand(hc, finger_o, palm_o);
    g.object_from_effector.translation() =
        c + 0.04 * n - g.object_from_effector.linear() * hc.palm_point;
    if (!pushOn(t, g, -n)) continue;
    const double palm = planner::linksSignedDistance(t.object, model, g.fingers,
                                                     g.object_from_effector, {hand_link});
    if (palm > kTolerance_m) continue;
    curlFingers(t, g, {"index", "middle", "ring", "little"});
    return g;
  }
  return std::nullopt;
}

// A power wrap round a cylinder (axis point `c`, radius R) from the radial direction `radial`,
// thumb along `thumb` (the axis, either way), the cylinder under the palm `along` metres past
// the palm centre towards the fingers: pushed on, then the fingers curl joint by joint and the
// thumb closes until each touches.
std::optional<EffectorGrasp> wrapCylinder(const Tools& t, Side side, const Vector3d& c, double R,
                                          const Vector3d& radial, const Vector3d& thumb,
                                          double along, const std::string& posture_name) {
  const HandContact hc = handContact(t.sk, side);
  const Vector3d palm_o = -radial;
  const Vector3d finger_o =
      (side == Side::kLeft ? thumb.cross(palm_o) : palm_o.cross(thumb)).normalized();
  EffectorGrasp g;
  g.effector = side == Side::kLeft ? "left_hand" : "right_hand";
  g.posture = posture_name;
  g.fingers = zeroPosture();
  const auto& model = modelOf(t, g.effector);
  g.fingers["thumbMetacarpal"] = model.limits("thumbMetacarpal").first;  // thumb lifted
  g.object_from_effector = Isometry3d::Identity();
  g.object_from_effector.linear() = alignHand(hc, finger_o, palm_o);
  const Vector3d surface = c + R * radial;
  g.object_from_effector.translation() =
      surface + 0.05 * radial - g.object_from_effector.linear() * hc.palm_point - along * finger_o;
  if (!pushOn(t, g, -radial)) return std::nullopt;
  curlFingers(t, g, {"index", "middle", "ring", "little"});
  closeDofs(t, g, {"thumbMetacarpal", "thumbProximal", "thumbDistal"},
            {{"thumbMetacarpal", model.limits("thumbMetacarpal").second},
             {"thumbProximal", model.limits("thumbProximal").second},
             {"thumbDistal", model.limits("thumbDistal").second}});
  return g;
}

// A pinch on a wire at p (tangent `tan`, radius of the wire r_w) approached along `a`: the hand
// is placed as the solved pinch posture puts the wire between the thumb and index pads, with
// the index and thumb opened; then the index closes (last joint, middle joint) until it
// touches, and the thumb (last joint, middle joint, base) until it touches.
std::optional<EffectorGrasp> pinchWire(const Tools& t, const Vector3d& p, const Vector3d& tan,
                                       const Vector3d& a, const HandPosture& pinch) {
  const HandContact hc = handContact(t.sk, Side::kLeft);
  Matrix3d object_frame;
  object_frame << tan.cross(a), tan, a;
  EffectorGrasp g;
  g.effector = "left_hand";
  g.posture = "pinch";
  g.fingers = pinch;
  g.object_from_effector = Isometry3d::Identity();
  g.object_from_effector.linear() = object_frame * hc.pinch_frame.transpose();
  g.object_from_effector.translation() = p - g.object_from_effector.linear() * hc.pinch_point;
  const auto& model = modelOf(t, g.effector);
  HandPosture target = pinch;
  for (const char* k : {"indexIntermediate", "indexDistal"}) g.fingers[k] -= 0.45;
  for (const char* k : {"thumbProximal", "thumbDistal"}) g.fingers[k] -= 0.6;
  g.fingers["thumbMetacarpal"] -= 0.4;
  for (auto& [k, v] : g.fingers) {
    const auto [lo, hi] = model.limits(k);
    v = std::clamp(v, lo, hi);
  }
  // The tucked fingers rest on the object where their tuck would reach into it, and the index
  // and thumb open further where a thick part still fills the gap: each joint, last first,
  // opens (0.05 rad steps, down to straight or its limit) until what it moves is clear.
  for (const char* f : {"middle", "ring", "little", "index", "thumb"}) {
    const bool thumb = std::string(f) == "thumb";
    for (const char* seg : thumb ? std::vector<const char*>{"Distal", "Proximal", "Metacarpal"}
                                 : std::vector<const char*>{"Distal", "Intermediate", "Proximal"}) {
      const std::string k = std::string(f) + seg;
      const auto moved = model.movedBy(k);
      const double floor = thumb ? model.limits(k).first : 0.0;
      while (g.fingers[k] > floor &&
             planner::linksSignedDistance(t.object, model, g.fingers, g.object_from_effector,
                                          moved) < 0)
        g.fingers[k] = std::max(floor, g.fingers[k] - 0.05);
    }
  }
  for (const char* k :
       {"indexIntermediate", "indexDistal", "thumbProximal", "thumbDistal", "thumbMetacarpal"})
    target[k] = model.limits(k).second;
  target["thumbMetacarpal"] = pinch.at("thumbMetacarpal");
  closeDofs(t, g,
            {"indexDistal", "indexIntermediate", "thumbDistal", "thumbProximal", "thumbMetacarpal"},
            target);
  return g;
}

// The gripper's tool frame at `origin`, approaching along `approach`, finger 1 towards `x_dir`,
// fingers open; then each finger closes until it touches. The posture is named after the mean
// joint angle.
std::optional<EffectorGrasp> gripperClose(const Tools& t, const Vector3d& origin,
                                          const Vector3d& approach, const Vector3d& x_dir) {
  EffectorGrasp g;
  g.effector = "gripper";
  const Vector3d z = approach.normalized();
  const Vector3d x = (x_dir - x_dir.dot(z) * z).normalized();
  Matrix3d r;
  r << x, z.cross(x), z;
  g.object_from_effector = Isometry3d::Identity();
  g.object_from_effector.linear() = r;
  g.object_from_effector.translation() = origin;
  const auto& model = t.gripper;
  const auto [lo, hi] = model.limits("finger1_joint");
  std::map<std::string, double> target;
  for (int i = 1; i <= 3; ++i) {
    const std::string k = "finger" + std::to_string(i) + "_joint";
    g.fingers[k] = lo;
    target[k] = hi;
  }
  // Each finger opens only as far as it is clear: from the open limit towards closed, the first
  // angle (0.05 rad steps) at which the finger is clear of the object.
  for (int i = 1; i <= 3; ++i) {
    const std::string k = "finger" + std::to_string(i) + "_joint";
    const auto moved = model.movedBy(k);
    while (g.fingers[k] < hi && planner::linksSignedDistance(t.object, model, g.fingers,
                                                             g.object_from_effector, moved) < 0)
      g.fingers[k] = std::min(hi, g.fingers[k] + 0.05);
  }
  closeDofs(t, g, {"finger1_joint", "finger2_joint", "finger3_joint"}, target);
  double mean = 0;
  for (const auto& [k, v] : g.fingers) mean += v / 3;
  g.posture = "closed_" + num(mean, 2) + "rad";
  return g;
}

// A unit vector perpendicular to `t`, rotated by `angle` about `t` from the component of `ref`.
Vector3d around(const Vector3d& t, const Vector3d& ref, double angle) {
  const Vector3d u = (ref - ref.dot(t) * t).normalized();
  return Eigen::AngleAxisd(angle, t.normalized()) * u;
}

Vector3d tangentAt(const std::vector<Vector3d>& line, std::size_t i, bool loop) {
  const std::size_t n = line.size();
  const std::size_t a = loop ? (i + n - 1) % n : (i == 0 ? 0 : i - 1);
  const std::size_t b = loop ? (i + 1) % n : std::min(i + 1, n - 1);
  return (line[b] - line[a]).normalized();
}

// Keeps the one-hand grasps that hold, for the left hand and, mirrored, for the right.
void addBothHands(const Tools& t, std::vector<Grasp>& out, const std::string& family,
                  const std::optional<EffectorGrasp>& left) {
  if (!left) {
    ++(*t.rejected)[family];
    return;
  }
  std::vector<Grasp> pair = {{family, {*left}}, {family, {mirrored(*left)}}};
  for (const auto& g : pair)
    if (holds(t, g)) out.push_back(g);
}

// Glasses: pinches along both temples (7 points x 5 approaches) and along the upper rims
// (6 points per rim x 3 approaches), left hand; the right hand's are their mirror images.
std::vector<Grasp> glassesGrasps(const Tools& t) {
  const GlassesGeometry geo = glassesGeometry();
  const HandPosture pinch = namedPostures(t.sk).at("pinch");
  std::vector<Grasp> left;
  for (const auto& temple : geo.temples) {
    for (int k = 0; k < 7; ++k) {
      const std::size_t i = 2 + static_cast<std::size_t>(k);  // the straight part, past the hinge
      const Vector3d tan = tangentAt(temple, i, false);
      for (int a = -2; a <= 2; ++a) {
        const Vector3d approach = -around(tan, Vector3d::UnitZ(), a * 30.0 * kDeg);
        addBothHands(t, left, "temple_pinch", pinchWire(t, temple[i], tan, approach, pinch));
      }
    }
  }
  for (const auto& rim : geo.rims) {
    const std::size_t n = rim.size();
    for (int k = 0; k < 6; ++k) {
      const std::size_t i = (n / 4 - 10 + 4 * static_cast<std::size_t>(k)) % n;
      const Vector3d tan = tangentAt(rim, i, true);
      for (const Vector3d& from : {Vector3d(0, 0, -1), Vector3d(-1, 0, 0), Vector3d(1, 0, 0)})
        addBothHands(t, left, "rim_pinch",
                     pinchWire(t, rim[i], tan, around(tan, from, 0.0), pinch));
    }
  }
  // Left-hand grasps first, then the right hand's.
  std::vector<Grasp> out;
  for (const auto& g : left)
    if (g.effectors[0].effector == "left_hand") out.push_back(g);
  for (const auto& g : left)
    if (g.effectors[0].effector == "right_hand") out.push_back(g);
  return out;
}

// Chess box: two-arm palm presses on opposite faces; three-arm = the two hands on the long
// faces plus the gripper on an end handle. The palms press 1.2 cm above the faces' mid-height:
// centred, the little finger of an upright hand reaches 1 cm below the bottom edge, into the
// table the box rests on (measured on the shipped scene: the box lifted 1 cm clears it). A
// two-hand squeeze holds the box only when the line between the palms crosses its centre
// (off it, the weight turns the box about that line, which the palms' friction cannot hold
// long): both hands at the middle station of their face. The three-arm grasps may hold nearer
// one end, since the gripper on the other end's handle carries that end.
std::vector<Grasp> chessBoxGrasps(const Tools& t) {
  const Vector3d h = kChessBoxHalf;
  struct Face {
    Vector3d n, along;
    double half;
  };
  const Face py{{0, 1, 0}, {1, 0, 0}, h.x()}, ny{{0, -1, 0}, {1, 0, 0}, h.x()};
  const Face px{{1, 0, 0}, {0, 1, 0}, h.y()}, nx{{-1, 0, 0}, {0, 1, 0}, h.y()};
  const Vector3d centre(0, 0, h.z());
  constexpr double kPalmRaise = 0.012;
  // Each (hand, face, station, tilt) is made once and reused by every grasp that has it.
  std::map<std::tuple<int, const Face*, int, double>, std::optional<EffectorGrasp>> made;
  auto handOn = [&](Side side, const Face& f, int slot, double tilt_deg) {
    const auto key = std::make_tuple(side == Side::kLeft ? 0 : 1, &f, slot, tilt_deg);
    if (const auto it = made.find(key); it != made.end()) return it->second;
    const double s = 0.55 * f.half * slot;
    const Vector3d c = centre + Vector3d(0, 0, kPalmRaise) +
                       f.n.cwiseProduct(h).cwiseAbs().norm() * f.n + s * f.along;
    const Vector3d thumb = Eigen::AngleAxisd(tilt_deg * kDeg, f.n) * Vector3d::UnitZ();
    return made[key] = palmOnFace(t, side, c, f.n, thumb);
  };
  std::vector<Grasp> out;
  auto keep = [&](const std::string& family, const std::vector<std::optional<EffectorGrasp>>& e) {
    Grasp g{family, {}};
    for (const auto& x : e) {
      if (!x) {
        ++(*t.rejected)[family];
        return;
      }
      g.effectors.push_back(*x);
    }
    if (holds(t, g)) out.push_back(g);
  };
  const std::pair<const Face*, const Face*> pairs[4] = {
      {&py, &ny}, {&ny, &py}, {&px, &nx}, {&nx, &px}};
  for (const auto& [fl, fr] : pairs)
    for (double tilt : {-30.0, 0.0, 30.0})
      keep("two_hand_squeeze",
           {handOn(Side::kLeft, *fl, 0, tilt), handOn(Side::kRight, *fr, 0, tilt)});
  // Gripper on a handle: 2 ends x 3 positions along the grip x 2 approaches (outside, above).
  std::vector<std::optional<EffectorGrasp>> gripper;
  for (double sx : {1.0, -1.0})
    for (double y : {-0.02, 0.0, 0.02}) {
      const Vector3d bar(sx * (h.x() + kChessHandleOut), y, h.z());
      // From outside: finger 1 above, or towards either leg of the U (the other two fingers
      // then close on the grip from above and below); from above: finger 1 outside.
      for (const Vector3d& x_dir : {Vector3d(0, 0, 1), Vector3d(0, 1, 0), Vector3d(0, -1, 0)})
        gripper.push_back(gripperClose(t, bar, {-sx, 0, 0}, x_dir));
      gripper.push_back(gripperClose(t, bar, {0, 0, -1}, {sx, 0, 0}));
    }
  for (const auto& [fl, fr] : {pairs[0], pairs[1]})
    for (int slot : {-1, 0, 1})
      for (double tilt : {-30.0, 0.0, 30.0}) {
        const auto l = handOn(Side::kLeft, *fl, slot, tilt),
                   r = handOn(Side::kRight, *fr, slot, tilt);
        for (const auto& gg : gripper) keep("hands_and_gripper", {l, r, gg});
      }
  return out;
}

// Bar: power wraps at the two grips and the centre (2 stations each) x 6 directions round the
// bar x thumb towards +X or -X, per hand; pinches from above that take it off the table (both
// grips and five centre stations x 3 pinch axes x either way along the bar), per hand
// (mirrored); the gripper at the wrap stations x 6 directions.
std::vector<Grasp> barGrasps(const Tools& t) {
  const double grip_mid = kBarLength / 2 - kBarGripLength / 2;
  const double stations[6] = {grip_mid - 0.02,  grip_mid + 0.02, -0.03, 0.03,
                              -grip_mid - 0.02, -grip_mid + 0.02};
  std::vector<Grasp> out;
  auto region = [](double x) {
    return std::abs(x) < 0.1 ? std::string("centre") : (x > 0 ? "red_end" : "blue_end");
  };
  for (Side side : {Side::kLeft, Side::kRight})
    for (double x : stations)
      for (int k = 0; k < 6; ++k) {
        const Vector3d radial =
            around(Vector3d::UnitX(), Vector3d::UnitZ(), (k < 5 ? k - 2 : 4) * 45.0 * kDeg);
        for (double thumb : {1.0, -1.0}) {
          const std::string family = "wrap_" + region(x);
          std::optional<EffectorGrasp> made;
          for (double along : {0.06, 0.07, 0.05, 0.08}) {
            made = wrapCylinder(t, side, Vector3d(x, 0, kBarRadius), kBarRadius, radial,
                                Vector3d(thumb, 0, 0), along, "wrap_30mm");
            if (made && holds(t, {family, {*made}})) break;
            made.reset();
          }
          if (made) out.push_back({family, {*made}});
        }
      }
  // Pinches that take the bar off the table: the thumb and index tips closing on the bar's
  // upper flanks, the hand above it (the pinch axis 100, 105 or 110 deg from the vertical,
  // round the bar), the pinch point 1.0, 1.2 or 1.4 kBarRadius above the axis (at or just
  // above the top: lower, the tips close under the bar's sides), at both grips and five centre
  // stations, either way along the bar; kept where the whole hand stays kClear_m above the
  // surface the bar lies on (the wraps reach under the bar: they can only take it in the air).
  const HandPosture pinch = namedPostures(t.sk).at("pinch");
  const double pinch_stations[9] = {grip_mid - 0.02, grip_mid + 0.02, -0.06, -0.03, 0.0, 0.03,
                                    0.06, -grip_mid - 0.02, -grip_mid + 0.02};
  std::vector<Grasp> pinches;
  for (double x : pinch_stations)
    for (double dir : {1.0, -1.0})
      for (double across : {105.0, 100.0, 110.0}) {
        const Vector3d a = around(Vector3d::UnitX(), Vector3d::UnitZ(), dir * across * kDeg);
        const std::string family = "pinch_" + region(x);
        std::optional<EffectorGrasp> made;
        for (double h : {1.0, 1.2, 1.4}) {
          made = pinchWire(t, Vector3d(x, 0, kBarRadius + h * kBarRadius), Vector3d(dir, 0, 0), a,
                           pinch);
          if (made && allAbove(t, *made, kClear_m) && holds(t, {family, {*made}}) &&
              holds(t, {family, {mirrored(*made)}}))
            break;
          made.reset();
        }
        addBothHands(t, pinches, family, made);
      }
  for (const auto& g : pinches)
    if (g.effectors[0].effector == "left_hand") out.push_back(g);
  for (const auto& g : pinches)
    if (g.effectors[0].effector == "right_hand") out.push_back(g);
  for (double x : stations)
    for (int k = 0; k < 6; ++k) {
      const Vector3d radial =
          around(Vector3d::UnitX(), Vector3d::UnitZ(), (k < 5 ? k - 2 : 4) * 45.0 * kDeg);
      const auto g =
          gripperClose(t, Vector3d(x, 0, kBarRadius), -radial, radial.cross(Vector3d::UnitX()));
      const Grasp grasp{"gripper_" + region(x), {*g}};
      if (holds(t, grasp)) out.push_back(grasp);
    }
  return out;
}

// Mug: handle pinches (5 points on the handle arc x 2 approaches) and body wraps (7 directions
// away from the handle, on the upper half of the body, the hand clear of the table), per hand;
// the gripper from above (4 rolls) and from the side (7).
std::vector<Grasp> mugGrasps(const Tools& t) {
  const HandPosture pinch = namedPostures(t.sk).at("pinch");
  const Vector3d axis_base(kMugAxisX, 0, 0);
  const Vector3d arc_centre = axis_base + Vector3d(kMugRadius - 0.002, 0, kMugHeight / 2);
  std::vector<Grasp> both;
  for (int k = 0; k < 5; ++k) {
    const double a = (-60.0 + 30.0 * k) * kDeg;
    const Vector3d out_dir(std::cos(a), 0, std::sin(a));
    const Vector3d p = arc_centre + kMugHandleRadius * out_dir;  // on the tube's centre line
    const Vector3d tan = Vector3d(-std::sin(a), 0, std::cos(a));
    for (const Vector3d& from : {Vector3d(-1, 0, 0), Vector3d(0, -1, 0)})
      addBothHands(t, both, "handle_pinch", pinchWire(t, p, tan, around(tan, from, 0.0), pinch));
  }
  for (int k = 1; k <= 7; ++k) {
    const double a = 45.0 * k * kDeg;
    const Vector3d radial(std::cos(a), std::sin(a), 0);
    std::optional<EffectorGrasp> made;
    // The wrap sits high enough on the body that the little finger, the lowest of the hand,
    // stays kClear_m above the table the mug stands on: tried at 6 cm (the upper half of the
    // body), then 5.5 cm.
    for (double height : {0.06, 0.055}) {
      for (double along : {0.06, 0.07, 0.05, 0.08, 0.04}) {
        made = wrapCylinder(t, Side::kLeft, axis_base + Vector3d(0, 0, height), kMugRadius,
                            radial, Vector3d::UnitZ(), along, "wrap_82mm");
        if (made && allAbove(t, *made, kClear_m) && holds(t, {"body_wrap", {*made}}) &&
            holds(t, {"body_wrap", {mirrored(*made)}}))
          break;
        made.reset();
      }
      if (made) break;
    }
    addBothHands(t, both, "body_wrap", made);
  }
  std::vector<Grasp> out;
  for (const auto& g : both)
    if (g.effectors[0].effector == "left_hand") out.push_back(g);
  for (const auto& g : both)
    if (g.effectors[0].effector == "right_hand") out.push_back(g);
  for (int k = 0; k < 4; ++k) {
    const double a = 30.0 * k * kDeg;
    const auto g = gripperClose(t, axis_base + Vector3d(0, 0, 0.06), {0, 0, -1},
                                {std::cos(a), std::sin(a), 0});
    const Grasp grasp{"gripper_top", {*g}};
    if (holds(t, grasp)) out.push_back(grasp);
  }
  for (int k = 1; k <= 7; ++k) {
    const double a = 45.0 * k * kDeg;
    const Vector3d radial(std::cos(a), std::sin(a), 0);
    const auto g = gripperClose(t, axis_base + Vector3d(0, 0, 0.05), -radial, Vector3d::UnitZ());
    const Grasp grasp{"gripper_side", {*g}};
    if (holds(t, grasp)) out.push_back(grasp);
  }
  return out;
}

std::string className(std::size_t arms) {
  return arms == 1 ? "one_arm" : arms == 2 ? "two_arm" : "three_arm";
}

// The prop's triangles as the .glb stores them (glTF's Y-up axes turned back to Z up).
}  // namespace

planner::TriangleMesh readPropMesh(const std::string& path) {
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(path, aiProcess_Triangulate);
  planner::TriangleMesh m;
  m.name = path;
  if (!scene) return m;
  std::vector<std::pair<const aiNode*, aiMatrix4x4>> stack{
      {scene->mRootNode, scene->mRootNode->mTransformation}};
  while (!stack.empty()) {
    const auto [n, g] = stack.back();
    stack.pop_back();
    for (unsigned i = 0; i < n->mNumMeshes; ++i) {
      const aiMesh* mesh = scene->mMeshes[n->mMeshes[i]];
      for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
        if (mesh->mFaces[f].mNumIndices != 3) continue;
        const int base = static_cast<int>(m.vertices.size());
        for (int k = 0; k < 3; ++k) {
          const aiVector3D v = g * mesh->mVertices[mesh->mFaces[f].mIndices[k]];
          m.vertices.emplace_back(v.x, -v.z, v.y);
        }
        m.triangles.emplace_back(base, base + 1, base + 2);
      }
    }
    for (unsigned c = 0; c < n->mNumChildren; ++c)
      stack.push_back({n->mChildren[c], g * n->mChildren[c]->mTransformation});
  }
  return m;
}

std::vector<Grasp> makeGraspSet(const std::string& object, const std::string& assets_dir,
                                std::map<std::string, int>* rejected) {
  const Skeleton sk = makeSkeleton();
  const planner::TriangleMesh mesh = readPropMesh(assets_dir + "/props/" + object + ".glb");
  if (mesh.triangles.empty()) return {};
  const planner::ContactObject contact(mesh);
  std::map<std::string, int> ignored;
  const Tools t{sk,
                contact,
                handEffector(sk, Side::kLeft),
                handEffector(sk, Side::kRight),
                gripperEffector(),
                rejected ? rejected : &ignored};
  if (object == "glasses") return glassesGrasps(t);
  if (object == "chess_box") return chessBoxGrasps(t);
  if (object == "bar") return barGrasps(t);
  if (object == "mug") return mugGrasps(t);
  return {};
}

std::string generateGraspSets(const std::string& dir, std::string& report) {
  const std::map<std::string, std::string> rules = {
      {"glasses",
       "pinches on the temples (7 stations x 5 approach directions 30 deg apart, centred on "
       "'from above') and on the upper rims (6 stations per rim x from above/front/behind); "
       "left-hand grasps, each mirrored for the right hand"},
      {"chess_box",
       "palms 1.2 cm above the faces' mid-height; two_arm: palms on opposite faces, both at "
       "the middle station (the line between them crosses the centre), 4 ordered face pairs x "
       "thumb tilt -30/0/+30 deg; three_arm: palms on the long faces (2 orders x 3 stations "
       "x 3 tilts) x the gripper on an end handle (2 ends x 3 stations x from outside/above)"},
      {"bar",
       "power grasps at the red end, the centre and the blue end (2 stations each) x 6 "
       "directions round the bar x thumb towards +X/-X, per hand; pinches from above, the hand 3 "
       "mm above the table (2 stations per grip, 5 at the centre x 3 pinch axes 100-110 deg from "
       "the vertical x either way along the bar), per hand (mirrored); gripper at the power "
       "grasps' stations x 6 directions"},
      {"mug",
       "handle pinches (5 points x 2 approaches) and body wraps (7 directions away from the "
       "handle, at 6 or 5.5 cm, the hand 3 mm above the table), per hand (mirrored); gripper "
       "from above (4 rolls) and from the side (7)"},
  };
  for (const auto& [object, rule] : rules) {
    std::map<std::string, int> rejected;
    const std::vector<Grasp> grasps = makeGraspSet(object, dir, &rejected);
    std::map<std::string, int> counts;
    for (const auto& g : grasps) ++counts[className(g.effectors.size())];
    std::ostringstream y;
    y << "# Generated by make_assets (assets/src/grasps.cpp); do not edit. Schema: "
         "docs/grasp-sets.md.\n"
      << "object: " << object << "\n"
      << "asset: " << object << ".glb\n"
      << "frame: object frame, Z up, X forward, origin at the bottom centre of the bounding box, "
         "metres\n"
      << "poses: object_from_effector; left_hand/right_hand = that hand bone's frame "
         "(../human/human.rig.yaml), gripper = link 'tool' of ../robots/arm6/arm6.urdf\n"
      << "rule: \"" << rule << "\"\n"
      << "counts: {total: " << grasps.size() << ", one_arm: " << counts["one_arm"]
      << ", two_arm: " << counts["two_arm"] << ", three_arm: " << counts["three_arm"] << "}\n"
      << "grasps:\n";
    for (std::size_t i = 0; i < grasps.size(); ++i) {
      const Grasp& g = grasps[i];
      y << "  - id: " << i << "\n    class: " << className(g.effectors.size())
        << "\n    family: " << g.family << "\n    effectors:\n";
      for (const auto& e : g.effectors) {
        const Eigen::Quaterniond q(e.object_from_effector.linear());
        y << "      - effector: " << e.effector
          << "\n        position: " << vec(e.object_from_effector.translation())
          << "\n        orientation_wxyz: " << quatWxyz(q) << "\n        posture: " << e.posture
          << "\n        fingers: {";
        bool first = true;
        if (e.effector == "gripper") {
          for (const auto& [k, v] : e.fingers) {
            y << (first ? "" : ", ") << k << ": " << num(v, 4);
            first = false;
          }
        } else {
          for (const auto& k : handPostureKeys()) {
            y << (first ? "" : ", ") << k << ": " << num(e.fingers.at(k), 4);
            first = false;
          }
        }
        y << "}\n";
      }
    }
    if (auto e = writeText(dir + "/props/" + object + ".grasps.yaml", y.str()); !e.empty())
      return e;
    report += object + ".grasps.yaml: " + std::to_string(grasps.size()) + " grasps (one_arm " +
              std::to_string(counts["one_arm"]) + ", two_arm " + std::to_string(counts["two_arm"]) +
              ", three_arm " + std::to_string(counts["three_arm"]) +
              "); dropped by the physical check:";
    for (const auto& [family, n] : rejected) report += " " + family + " " + std::to_string(n);
    report += "\n";
  }
  return {};
}

}  // namespace intent::assets
