#include "assets/src/grasps.hpp"

#include <cmath>
#include <numbers>
#include <sstream>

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

// A hand pressing its palm on a surface point `c` with outward surface normal `n`, thumb `t`.
EffectorGrasp palmGrasp(const Skeleton& sk, Side side, const Vector3d& c, const Vector3d& n,
                        const Vector3d& thumb, const std::string& posture_name,
                        const HandPosture& posture) {
  const HandContact hc = handContact(sk, side);
  const Vector3d palm_o = -n;  // the palm faces into the object
  // Left hand: thumb = palm_normal x finger; right hand: thumb = finger x palm_normal.
  const Vector3d finger_o = side == Side::kLeft ? thumb.cross(palm_o) : palm_o.cross(thumb);
  EffectorGrasp g;
  g.effector = side == Side::kLeft ? "left_hand" : "right_hand";
  g.object_from_effector = Isometry3d::Identity();
  g.object_from_effector.linear() = alignHand(hc, finger_o.normalized(), palm_o);
  g.object_from_effector.translation() = c - g.object_from_effector.linear() * hc.palm_point;
  g.posture = posture_name;
  g.fingers = posture;
  return g;
}

// A left-hand pinch on a wire at `p` with tangent `t`, approaching along `a` (a _|_ t).
EffectorGrasp pinchGrasp(const Skeleton& sk, const Vector3d& p, const Vector3d& t,
                         const Vector3d& a, const HandPosture& posture) {
  const HandContact hc = handContact(sk, Side::kLeft);
  Matrix3d object_frame;
  object_frame << t.cross(a), t, a;  // closing, wire, approach (as pinch_frame's columns)
  EffectorGrasp g;
  g.effector = "left_hand";
  g.object_from_effector = Isometry3d::Identity();
  g.object_from_effector.linear() = object_frame * hc.pinch_frame.transpose();
  g.object_from_effector.translation() = p - g.object_from_effector.linear() * hc.pinch_point;
  g.posture = "pinch";
  g.fingers = posture;
  return g;
}

// The gripper's tool frame at `origin`, approaching along `approach`, finger 1 towards `x_dir`.
EffectorGrasp gripperGrasp(const Vector3d& origin, const Vector3d& approach, const Vector3d& x_dir,
                           double object_radius) {
  EffectorGrasp g;
  g.effector = "gripper";
  const Vector3d z = approach.normalized();
  const Vector3d x = (x_dir - x_dir.dot(z) * z).normalized();
  Matrix3d r;
  r << x, z.cross(x), z;
  g.object_from_effector = Isometry3d::Identity();
  g.object_from_effector.linear() = r;
  g.object_from_effector.translation() = origin;
  const double q = gripperAngleForRadius(object_radius);
  g.posture = "closed_on_" + num(object_radius * 1000, 1) + "mm";
  g.fingers = {{"finger1_joint", q}, {"finger2_joint", q}, {"finger3_joint", q}};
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

// Glasses: pinches along both temples (7 points x 5 approaches) and along the upper rims
// (6 points per rim x 3 approaches), left hand; the right hand's are their mirror images.
std::vector<Grasp> glassesGrasps(const Skeleton& sk) {
  const GlassesGeometry g = glassesGeometry();
  const HandPosture pinch = namedPostures(sk).at("pinch");
  std::vector<EffectorGrasp> left;
  for (const auto& temple : g.temples) {
    for (int k = 0; k < 7; ++k) {
      const std::size_t i = 2 + static_cast<std::size_t>(k);  // the straight part, past the hinge
      const Vector3d t = tangentAt(temple, i, false);
      for (int a = -2; a <= 2; ++a) {
        const Vector3d approach = -around(t, Vector3d::UnitZ(), a * 30.0 * kDeg);
        left.push_back(pinchGrasp(sk, temple[i], t, approach, pinch));
      }
    }
  }
  for (const auto& rim : g.rims) {
    // Upper arc of the loop: the six points nearest the top, spread evenly.
    const std::size_t n = rim.size();
    for (int k = 0; k < 6; ++k) {
      const std::size_t i = (n / 4 - 10 + 4 * static_cast<std::size_t>(k)) % n;
      const Vector3d t = tangentAt(rim, i, true);
      for (const Vector3d& from : {Vector3d(0, 0, -1), Vector3d(-1, 0, 0), Vector3d(1, 0, 0)}) {
        left.push_back(pinchGrasp(sk, rim[i], t, around(t, from, 0.0), pinch));
      }
    }
  }
  // The first 70 left-hand grasps hold a temple, the rest a rim.
  std::vector<Grasp> out;
  for (std::size_t i = 0; i < left.size(); ++i)
    out.push_back({i < 70 ? "temple_pinch" : "rim_pinch", {left[i]}});
  for (std::size_t i = 0; i < left.size(); ++i)
    out.push_back({i < 70 ? "temple_pinch" : "rim_pinch", {mirrored(left[i])}});
  return out;
}

// Chess box: two-arm palm squeezes on opposite faces; three-arm = the two hands on the long
// faces plus the gripper on an end handle.
std::vector<Grasp> chessBoxGrasps(const Skeleton& sk) {
  const Vector3d h = kChessBoxHalf;
  const HandPosture palm = namedPostures(sk).at("palm");
  struct Face {
    Vector3d n, along;
    double half;
  };
  const Face py{{0, 1, 0}, {1, 0, 0}, h.x()}, ny{{0, -1, 0}, {1, 0, 0}, h.x()};
  const Face px{{1, 0, 0}, {0, 1, 0}, h.y()}, nx{{-1, 0, 0}, {0, 1, 0}, h.y()};
  const Vector3d centre(0, 0, h.z());
  auto handOn = [&](Side side, const Face& f, int slot, double tilt_deg) {
    const double s = 0.55 * f.half * slot;
    const Vector3d c = centre + f.n.cwiseProduct(h).cwiseAbs().norm() * f.n + s * f.along;
    const Vector3d thumb = Eigen::AngleAxisd(tilt_deg * kDeg, f.n) * Vector3d::UnitZ();
    return palmGrasp(sk, side, c, f.n, thumb, "palm", palm);
  };
  std::vector<Grasp> out;
  const std::pair<const Face*, const Face*> pairs[4] = {
      {&py, &ny}, {&ny, &py}, {&px, &nx}, {&nx, &px}};
  const std::pair<int, int> slots[7] = {{-1, -1}, {0, 0}, {1, 1}, {-1, 0}, {0, -1}, {0, 1}, {1, 0}};
  for (const auto& [fl, fr] : pairs)
    for (const auto& [sl, sr] : slots)
      for (double tilt : {-30.0, 0.0, 30.0})
        out.push_back({"two_hand_squeeze",
                       {handOn(Side::kLeft, *fl, sl, tilt), handOn(Side::kRight, *fr, sr, tilt)}});
  // Gripper on a handle: 2 ends x 3 positions along the grip x 2 approaches (outside, above).
  std::vector<EffectorGrasp> gripper;
  for (double sx : {1.0, -1.0})
    for (double y : {-0.02, 0.0, 0.02}) {
      const Vector3d bar(sx * (h.x() + kChessHandleOut), y, h.z());
      gripper.push_back(gripperGrasp(bar, {-sx, 0, 0}, {0, 0, 1}, kChessHandleTube));
      gripper.push_back(gripperGrasp(bar, {0, 0, -1}, {0, 1, 0}, kChessHandleTube));
    }
  for (const auto& [fl, fr] : {pairs[0], pairs[1]})
    for (int slot : {-1, 0, 1})
      for (double tilt : {-30.0, 0.0, 30.0})
        for (const auto& gg : gripper)
          out.push_back(
              {"hands_and_gripper",
               {handOn(Side::kLeft, *fl, slot, tilt), handOn(Side::kRight, *fr, slot, tilt), gg}});
  return out;
}

// Bar: power grasps at the two grips and the centre (2 stations each) x 6 directions round the
// bar x thumb towards +X or -X, per hand; the gripper at the same stations x 6 directions.
std::vector<Grasp> barGrasps(const Skeleton& sk) {
  const HandPosture wrap = wrapPosture(sk, kBarRadius);
  const double grip_mid = kBarLength / 2 - kBarGripLength / 2;
  const double stations[6] = {grip_mid - 0.02,  grip_mid + 0.02, -0.03, 0.03,
                              -grip_mid - 0.02, -grip_mid + 0.02};
  std::vector<Grasp> out;
  for (Side side : {Side::kLeft, Side::kRight})
    for (double x : stations)
      for (int k = 0; k < 6; ++k) {
        const Vector3d radial =
            around(Vector3d::UnitX(), Vector3d::UnitZ(), (k < 5 ? k - 2 : 4) * 45.0 * kDeg);
        for (double thumb : {1.0, -1.0}) {
          const Vector3d c = Vector3d(x, 0, kBarRadius) + kBarRadius * radial;
          const std::string region =
              std::abs(x) < 0.1 ? "centre" : (x > 0 ? "red_end" : "blue_end");
          out.push_back(
              {"wrap_" + region,
               {palmGrasp(sk, side, c, radial, Vector3d(thumb, 0, 0), "wrap_30mm", wrap)}});
        }
      }
  for (double x : stations)
    for (int k = 0; k < 6; ++k) {
      const Vector3d radial =
          around(Vector3d::UnitX(), Vector3d::UnitZ(), (k < 5 ? k - 2 : 4) * 45.0 * kDeg);
      const std::string region = std::abs(x) < 0.1 ? "centre" : (x > 0 ? "red_end" : "blue_end");
      out.push_back(
          {"gripper_" + region,
           {gripperGrasp(Vector3d(x, 0, kBarRadius), -radial, Vector3d::UnitX(), kBarRadius)}});
    }
  return out;
}

// Mug: handle pinches (5 points on the handle arc x 2 approaches) and body wraps (7 directions
// away from the handle), per hand; the gripper from above (4 rolls) and from the side (7).
std::vector<Grasp> mugGrasps(const Skeleton& sk) {
  const auto postures = namedPostures(sk);
  const HandPosture wrap = wrapPosture(sk, kMugRadius);
  const Vector3d axis_base(kMugAxisX, 0, 0);
  const Vector3d arc_centre = axis_base + Vector3d(kMugRadius - 0.002, 0, kMugHeight / 2);
  std::vector<EffectorGrasp> left;
  std::vector<std::string> family;
  for (int k = 0; k < 5; ++k) {
    const double a = (-60.0 + 30.0 * k) * kDeg;
    const Vector3d out_dir(std::cos(a), 0, std::sin(a));
    const Vector3d p = arc_centre + (kMugHandleRadius + kMugHandleTube) * out_dir;
    const Vector3d t = Vector3d(-std::sin(a), 0, std::cos(a));
    for (const Vector3d& from : {Vector3d(-1, 0, 0), Vector3d(0, -1, 0)}) {
      left.push_back(pinchGrasp(sk, p, t, around(t, from, 0.0), postures.at("pinch")));
      family.push_back("handle_pinch");
    }
  }
  for (int k = 1; k <= 7; ++k) {
    const double a = 45.0 * k * kDeg;
    const Vector3d radial(std::cos(a), std::sin(a), 0);
    left.push_back(palmGrasp(sk, Side::kLeft,
                             axis_base + Vector3d(0, 0, 0.05) + kMugRadius * radial, radial,
                             Vector3d::UnitZ(), "wrap_82mm", wrap));
    family.push_back("body_wrap");
  }
  std::vector<Grasp> out;
  for (std::size_t i = 0; i < left.size(); ++i) out.push_back({family[i], {left[i]}});
  for (std::size_t i = 0; i < left.size(); ++i) out.push_back({family[i], {mirrored(left[i])}});
  for (int k = 0; k < 4; ++k) {
    const double a = 30.0 * k * kDeg;
    out.push_back({"gripper_top",
                   {gripperGrasp(axis_base + Vector3d(0, 0, 0.06), {0, 0, -1},
                                 {std::cos(a), std::sin(a), 0}, kMugRadius)}});
  }
  for (int k = 1; k <= 7; ++k) {
    const double a = 45.0 * k * kDeg;
    const Vector3d radial(std::cos(a), std::sin(a), 0);
    out.push_back(
        {"gripper_side",
         {gripperGrasp(axis_base + Vector3d(0, 0, 0.05), -radial, Vector3d::UnitZ(), 0.012)}});
  }
  return out;
}

std::string className(std::size_t arms) {
  return arms == 1 ? "one_arm" : arms == 2 ? "two_arm" : "three_arm";
}

}  // namespace

std::vector<Grasp> makeGraspSet(const std::string& object) {
  const Skeleton sk = makeSkeleton();
  if (object == "glasses") return glassesGrasps(sk);
  if (object == "chess_box") return chessBoxGrasps(sk);
  if (object == "bar") return barGrasps(sk);
  if (object == "mug") return mugGrasps(sk);
  return {};
}

std::string generateGraspSets(const std::string& dir, std::string& report) {
  const std::map<std::string, std::string> rules = {
      {"glasses",
       "pinches on the temples (7 stations x 5 approach directions 30 deg apart, centred on "
       "'from above') and on the upper rims (6 stations per rim x from above/front/behind); "
       "left-hand grasps, each mirrored for the right hand"},
      {"chess_box",
       "two_arm: palms on opposite faces (4 ordered face pairs x 7 station pairs x thumb "
       "tilt -30/0/+30 deg); three_arm: palms on the long faces (2 orders x 3 stations x 3 "
       "tilts) x the gripper on an end handle (2 ends x 3 stations x from outside/above)"},
      {"bar",
       "power grasps at the red end, the centre and the blue end (2 stations each) x 6 "
       "directions round the bar x thumb towards +X/-X, per hand; gripper at the same stations x "
       "6 directions"},
      {"mug",
       "handle pinches (5 points x 2 approaches) and body wraps (7 directions away from the "
       "handle), per hand (mirrored); gripper from above (4 rolls) and from the side (7)"},
  };
  for (const auto& [object, rule] : rules) {
    const std::vector<Grasp> grasps = makeGraspSet(object);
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
              ", three_arm " + std::to_string(counts["three_arm"]) + ")\n";
  }
  return {};
}

}  // namespace intent::assets
