#include "planner/manipulation/grasp_generator.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <numbers>
#include <optional>
#include <random>
#include <sstream>
#include <thread>
#include <tuple>
#include <unordered_map>

#include "planner/collision/segment_closest_points.hpp"

namespace intent::planner {
namespace {

using Eigen::Isometry3d;
using Eigen::Matrix3d;
using Eigen::Vector3d;
constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kHeavyMass_kg = 2.0;      // heavier-looking objects need two arms
constexpr double kFingertip_m = 0.01;      // smaller objects cannot be held by pads
constexpr double kArmSpan_m = 1.8;         // larger objects cannot be reached round
constexpr double kPadPatchRadius_m = 0.005;  // a pressed fingertip's contact patch

// ---- Mesh geometry ----

struct Bounds {
  Vector3d lo = Vector3d::Constant(std::numeric_limits<double>::infinity());
  Vector3d hi = Vector3d::Constant(-std::numeric_limits<double>::infinity());
};

Bounds boundsOf(const TriangleMesh& m) {
  Bounds b;
  for (const auto& t : m.triangles)
    for (int k = 0; k < 3; ++k) {
      const Vector3d& v = m.vertices[static_cast<std::size_t>(t[k])];
      b.lo = b.lo.cwiseMin(v);
      b.hi = b.hi.cwiseMax(v);
    }
  return b;
}

// A deterministic uniform double in [0, 1) from a 64-bit generator (the standard's
// distributions may differ between library versions; this does not).
double uniform(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

// A unit vector perpendicular to `t`, rotated by `angle` about t from the part of `ref`
// perpendicular to t (any perpendicular when ref is parallel).
Vector3d around(const Vector3d& t, const Vector3d& ref, double angle) {
  Vector3d u = ref - ref.dot(t) * t;
  if (u.norm() < 1e-6) u = t.unitOrthogonal();
  return Eigen::AngleAxisd(angle, t) * u.normalized();
}

// The gradient of the signed distance (the outward surface normal near the surface).
Vector3d distanceGradient(const ContactObject& o, const Vector3d& p, double h = 2e-4) {
  Vector3d g;
  for (int k = 0; k < 3; ++k) {
    Vector3d e = Vector3d::Zero();
    e[k] = h;
    g[k] = (o.signedDistance(p + e) - o.signedDistance(p - e)) / (2 * h);
  }
  return g;
}

// One chord through the object: entered at p (outward normal n), left at q (normal nq).
struct Site {
  Vector3d p, n, q, nq, mid;
  double width = 0;
  int index = 0;  // sample number (for deterministic spreading)
  // Round cross-section: axis and the part's length along it (0 = not round).
  Vector3d axis = Vector3d::Zero();
  double length = 0;
  double axis_lo = 0, axis_hi = 0;  // the part's extent along the axis, from mid [m]
  bool flat = false;  // the faces at p and q are flat over a palm
  Vector3d tangent = Vector3d::Zero();  // a thin part's direction (0 = not elongated)
  bool hollow = false;  // the chord crosses a cavity (a cup's body): p and q on the outside
};

// The distance from `from` (inside) along `dir` to the first surface: sphere tracing on the
// exact surface distance; negative when it does not converge.
double traceInside(const ContactObject& o, const Vector3d& from, const Vector3d& dir,
                   double max_m) {
  double t = 0.0;
  for (int i = 0; i < 200; ++i) {
    const double d = o.surfaceDistance(from + t * dir);
    if (d < 2e-5) return t;
    t += d;
    if (t > max_m) return -1;
  }
  return -1;
}

// The distance from `from` along `dir` to the object's last exit within max_m, through any
// cavities on the way (a cup's wall, its inside, the far wall); -1 when the ray leaves no solid.
double lastExit(const ContactObject& o, const Vector3d& from, const Vector3d& dir, double max_m) {
  bool inside = o.winding(from) > 0.5;
  double t = 0, last = -1;
  for (int crossing = 0; crossing < 32 && t < max_m; ++crossing) {
    const double d = traceInside(o, from + t * dir, dir, max_m - t);
    if (d < 0) break;
    t += d;
    if (inside) last = t;
    inside = !inside;
    t += 1e-4;  // across the surface
  }
  return last;
}

// ---- Effector geometry derived from the roles ----

struct HandFrame {
  // Pinch: the pinch point, and the frame (closing thumb->index, wire, approach) in the
  // effector frame, from the pinch posture.
  Vector3d pinch_point = Vector3d::Zero();
  Matrix3d pinch_frame = Matrix3d::Identity();
  bool has_pinch = false;
  double thumb_sign = 1.0;  // thumb side = thumb_sign * (finger_dir x palm_normal)
  double along = 0.065;     // palm centre -> middle of the proximal phalanges, along the fingers
  double palm_width = 0.08;
};

// The tip of a link: its capsule end farthest from the link origin (effector frame) and radius.
std::pair<Vector3d, double> linkTip(const EffectorModel& m, const std::vector<Isometry3d>& world,
                                    const std::string& link) {
  const int i = m.find(link);
  if (i < 0) return {Vector3d::Zero(), 0.0};
  const auto& l = m.links[static_cast<std::size_t>(i)];
  Vector3d best = world[static_cast<std::size_t>(i)].translation();
  double far = -1, r = 0;
  for (const Capsule& c : l.capsules)
    for (const Vector3d& e : {c.a, c.b})
      if (e.norm() > far) {
        far = e.norm();
        best = world[static_cast<std::size_t>(i)] * e;
        r = c.radius_m;
      }
  return {best, r};
}

HandFrame handFrame(const GeneratorEffector& e) {
  HandFrame f;
  const HandRoles& h = e.hand;
  const auto rest = poseEffector(e.model, {}, Isometry3d::Identity());
  const Vector3d side = h.finger_dir.cross(h.palm_normal);
  if (const int t = e.model.find(h.thumb.links.empty() ? "" : h.thumb.links[0]); t >= 0)
    f.thumb_sign = (rest[static_cast<std::size_t>(t)].translation() - h.palm_point).dot(side) >= 0
                       ? 1.0
                       : -1.0;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo, along = 0;
  int n = 0;
  for (const auto& c : h.fingers) {
    if (c.links.size() < 2) continue;
    const int a = e.model.find(c.links[0]), b = e.model.find(c.links[1]);
    if (a < 0 || b < 0) continue;
    const Vector3d pa = rest[static_cast<std::size_t>(a)].translation();
    const Vector3d pb = rest[static_cast<std::size_t>(b)].translation();
    along += (0.5 * (pa + pb) - h.palm_point).dot(h.finger_dir);
    ++n;
    lo = std::min(lo, pa.dot(side));
    hi = std::max(hi, pa.dot(side));
  }
  if (n) f.along = along / n;
  if (n > 1) f.palm_width = hi - lo + 0.02;
  if (!h.pinch.empty() && h.thumb.links.size() == 3 && !h.fingers.empty() &&
      h.fingers[0].links.size() == 3) {
    const auto posed = poseEffector(e.model, h.pinch, Isometry3d::Identity());
    const auto [index, ri] = linkTip(e.model, posed, h.fingers[0].links[2]);
    const auto [thumb, rt] = linkTip(e.model, posed, h.thumb.links[2]);
    const Vector3d k = (index - thumb).normalized();
    f.pinch_point = 0.5 * ((index - ri * k) + (thumb + rt * k));
    Vector3d a = f.pinch_point - h.palm_point;
    a = (a - a.dot(k) * k).normalized();
    f.pinch_frame.col(0) = k;
    f.pinch_frame.col(1) = a.cross(k);
    f.pinch_frame.col(2) = a;
    f.has_pinch = (index - thumb).norm() > 1e-6;
  }
  return f;
}

// Orientation taking the hand's (finger_dir, palm_normal) to the object directions.
Matrix3d alignHand(const HandRoles& h, const Vector3d& finger_o, const Vector3d& normal_o) {
  Matrix3d bh, bo;
  const Vector3d fh = h.finger_dir.normalized();
  const Vector3d nh = (h.palm_normal - h.palm_normal.dot(fh) * fh).normalized();
  const Vector3d fo = finger_o.normalized();
  const Vector3d no = (normal_o - normal_o.dot(fo) * fo).normalized();
  bh << fh, nh, fh.cross(nh);
  bo << fo, no, fo.cross(no);
  return bo * bh.transpose();
}

std::vector<int> allLinks(const EffectorModel& m) {
  std::vector<int> out(m.links.size());
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = static_cast<int>(i);
  return out;
}

// ---- The families ----

struct Tools {
  const ContactObject& object;
  const GeneratorEffector& effector;
  HandFrame frame;
};

bool pushOn(const Tools& t, GraspEffector& g, const Vector3d& dir, double max_m = 0.15) {
  const double s = pushUntilContact(t.object, t.effector.model, g.fingers, g.object_from_effector,
                                    dir, max_m, allLinks(t.effector.model));
  if (s < 0) return false;
  g.object_from_effector.pretranslate(s * dir);
  return true;
}

// Closes `keys` together from their values in g.fingers along the straight line to `to`, and
// stops where a link they move first touches the object (steps of at most 0.02 rad per joint,
// then 14 bisections, to about 1e-6 rad); true if it stopped on a contact.
bool closeTogether(const Tools& t, GraspEffector& g, const std::vector<std::string>& keys,
                   const std::vector<double>& to) {
  const EffectorModel& model = t.effector.model;
  std::vector<int> moved;
  for (const auto& k : keys)
    for (int l : model.movedBy(k))
      if (std::find(moved.begin(), moved.end(), l) == moved.end()) moved.push_back(l);
  std::vector<double> from;
  double span = 0;
  for (std::size_t i = 0; i < keys.size(); ++i) {
    from.push_back(g.fingers[keys[i]]);
    span = std::max(span, std::abs(to[i] - from[i]));
  }
  auto at = [&](double s) {
    EffectorPosture p = g.fingers;
    for (std::size_t i = 0; i < keys.size(); ++i) p[keys[i]] = from[i] + s * (to[i] - from[i]);
    return p;
  };
  auto clear = [&](double s) {
    return linksClearance(t.object, model, at(s), g.object_from_effector, moved) >= 0;
  };
  const int n = std::max(1, static_cast<int>(std::ceil(span / 0.02)));
  double lo = 0;
  for (int i = 1; i <= n; ++i) {
    const double hi = static_cast<double>(i) / n;
    if (clear(hi)) {
      lo = hi;
      continue;
    }
    double a = lo, b = hi;
    for (int k = 0; k < 14; ++k) (clear(0.5 * (a + b)) ? a : b) = 0.5 * (a + b);
    g.fingers = at(a);
    return true;
  }
  g.fingers = at(1.0);
  return false;
}

void closeKey(const Tools& t, GraspEffector& g, const std::string& key, double target) {
  closeByAdvancement(t.object, t.effector.model, g.fingers, g.object_from_effector, key, target);
}

EffectorPosture zeroPosture(const EffectorModel& m) {
  EffectorPosture p;
  for (const auto& l : m.links)
    for (const auto& d : l.dofs) p[d.key] = std::clamp(0.0, d.min_rad, d.max_rad);
  return p;
}

// The effector pose that puts the pinch posture's pad midpoint at m, closing along u (thumb ->
// index), the palm-to-pinch direction a (perpendicular to u).
Isometry3d pinchPose(const HandFrame& f, const Vector3d& m, const Vector3d& u, const Vector3d& a) {
  Matrix3d object_frame;
  object_frame << u, a.cross(u), a;
  Isometry3d x = Isometry3d::Identity();
  x.linear() = object_frame * f.pinch_frame.transpose();
  x.translation() = m - x.linear() * f.pinch_point;
  return x;
}

// How well a hand pose can take the object from the surface it rests on (docs/grasp-sets.md
// "Ranking"): 0 = every capsule of the hand at `posture` at least kAboveBase_m above the
// object's base (object z = base_z, where `on:` sets it down) and the palm facing down (its
// normal's z at most -0.5); 1 = above the base, palm facing down at most half-way (z <= 0);
// 2 = the rest (a hand under or beside the base, or palm up: hand-overs, objects held up).
constexpr double kAboveBase_m = 0.003;
int takeRank(const GeneratorEffector& e, const EffectorPosture& posture, const Isometry3d& pose,
             double base_z) {
  const auto world = poseEffector(e.model, posture, pose);
  for (std::size_t i = 0; i < e.model.links.size(); ++i)
    for (const Capsule& c : e.model.links[i].capsules)
      for (const Vector3d& end : {c.a, c.b})
        if ((world[i] * end).z() - c.radius_m < base_z + kAboveBase_m) return 2;
  const double palm_z = (pose.linear() * e.hand.palm_normal).z();
  return palm_z <= -0.5 ? 0 : palm_z <= 0.0 ? 1 : 2;
}

// Pinch at m: closing direction u (thumb -> index), approach a (perpendicular to u).
// Pinch with the hand at `pose` (pinchPose): index and thumb opened, the tucked fingers opened
// until clear, then the index (last joint, middle joint) and the thumb (last, middle, base)
// close until each touches.
std::optional<GraspEffector> makePinchAt(const Tools& t, const Isometry3d& pose) {
  const HandRoles& h = t.effector.hand;
  const EffectorModel& model = t.effector.model;
  GraspEffector g;
  g.effector = model.name;
  g.posture = "pinch";
  g.fingers = zeroPosture(model);
  for (const auto& [k, v] : h.pinch) g.fingers[k] = v;
  g.object_from_effector = pose;
  const auto& index = h.fingers[0];
  const auto& thumb = h.thumb;
  g.fingers[index.keys[1]] -= 0.45;
  g.fingers[index.keys[2]] -= 0.45;
  g.fingers[thumb.keys[1]] -= 0.6;
  g.fingers[thumb.keys[2]] -= 0.6;
  g.fingers[thumb.keys[0]] -= 0.4;
  for (auto& [k, v] : g.fingers) {
    const auto [lo, hi] = model.limits(k);
    v = std::clamp(v, lo, hi);
  }
  // The tucked fingers rest on the object where their tuck would reach into it; the index and
  // thumb open further where a thick part fills the gap: each joint, last first, opens in
  // 0.05 rad steps (fingers down to straight, the thumb to its limit) until what it moves is
  // clear.
  std::vector<const HandRoles::Chain*> chains;
  for (std::size_t f = 1; f < h.fingers.size(); ++f) chains.push_back(&h.fingers[f]);
  chains.push_back(&index);
  chains.push_back(&thumb);
  for (const auto* c : chains) {
    const bool is_thumb = c == &thumb;
    for (auto it = c->keys.rbegin(); it != c->keys.rend(); ++it) {
      const std::string& k = *it;
      const auto moved = model.movedBy(k);
      const double floor = is_thumb ? model.limits(k).first : std::max(0.0, model.limits(k).first);
      while (g.fingers[k] > floor &&
             linksClearance(t.object, model, g.fingers, g.object_from_effector, moved) < 0)
        g.fingers[k] = std::max(floor, g.fingers[k] - 0.05);
    }
  }
  if (linksClearance(t.object, model, g.fingers, g.object_from_effector, allLinks(model)) <
      0)
    return std::nullopt;  // the hand itself is in the object: no room for this approach
  closeKey(t, g, index.keys[2], model.limits(index.keys[2]).second);
  closeKey(t, g, index.keys[1], model.limits(index.keys[1]).second);
  closeKey(t, g, thumb.keys[2], model.limits(thumb.keys[2]).second);
  closeKey(t, g, thumb.keys[1], model.limits(thumb.keys[1]).second);
  const double meta = h.pinch.count(thumb.keys[0]) ? h.pinch.at(thumb.keys[0])
                                                   : model.limits(thumb.keys[0]).second;
  closeKey(t, g, thumb.keys[0], std::max(meta, g.fingers[thumb.keys[0]]));
  return g;
}

// The pinch posture opened to a gap: index (middle, last joint) and thumb (base, middle, last
// joint) opened together along one line in joint space - the opening makePinch starts from -
// until the distance between the pads' tip spheres is `gap`; the pinch frame and point as
// handFrame's, for that posture (the point midway between the pads' surfaces).
struct PinchAperture {
  EffectorPosture fingers;
  Vector3d point = Vector3d::Zero();
  Matrix3d frame = Matrix3d::Identity();
  bool ok = false;
};

// The opening makePinch starts from, per key (radians added to the pinch posture): index middle
// and last joint, thumb base, middle and last joint.
std::vector<std::pair<std::string, double>> pinchOpening(const HandRoles& h) {
  return {{h.fingers[0].keys[1], -0.45},
          {h.fingers[0].keys[2], -0.45},
          {h.thumb.keys[0], -0.4},
          {h.thumb.keys[1], -0.6},
          {h.thumb.keys[2], -0.6}};
}

PinchAperture pinchAperture(const GeneratorEffector& e, double gap) {
  const HandRoles& h = e.hand;
  const EffectorModel& model = e.model;
  const auto& index = h.fingers[0];
  const auto& thumb = h.thumb;
  const auto opening = pinchOpening(h);
  auto posture = [&](double s) {
    EffectorPosture p = zeroPosture(model);
    for (const auto& [k, v] : h.pinch) p[k] = v;
    for (const auto& [k, d] : opening) {
      const auto [lo, hi] = model.limits(k);
      p[k] = std::clamp(p[k] + s * d, lo, hi);
    }
    return p;
  };
  struct Tips {
    Vector3d index, thumb;
    double ri, rt;
  };
  // The nearest points of the two pads (their capsules' axes), so that the part between the
  // pads lies where they come closest, whether at the tips or along a phalanx.
  const int il = model.find(index.links[2]), tl = model.find(thumb.links[2]);
  auto tips = [&](const EffectorPosture& p) {
    const auto world = poseEffector(model, p, Isometry3d::Identity());
    Tips best{Vector3d::Zero(), Vector3d::Zero(), 0, 0};
    double nearest = std::numeric_limits<double>::infinity();
    for (const Capsule& ci : model.links[static_cast<std::size_t>(il)].capsules)
      for (const Capsule& ct : model.links[static_cast<std::size_t>(tl)].capsules) {
        const auto [pi, pt] = closestPointsOnSegments(world[il] * ci.a, world[il] * ci.b,
                                                world[tl] * ct.a, world[tl] * ct.b);
        const double d = (pi - pt).norm() - ci.radius_m - ct.radius_m;
        if (d < nearest) {
          nearest = d;
          best = {pi, pt, ci.radius_m, ct.radius_m};
        }
      }
    return best;
  };
  auto gapAt = [&](double s) {
    const Tips t = tips(posture(s));
    return (t.index - t.thumb).norm() - t.ri - t.rt;
  };
  double lo = 0, hi = 2;  // up to twice makePinch's opening (clamped at the limits)
  if (gapAt(hi) < gap) return {};
  if (gapAt(lo) > gap) hi = lo;
  for (int k = 0; k < 30 && hi > lo; ++k)
    (gapAt(0.5 * (lo + hi)) < gap ? lo : hi) = 0.5 * (lo + hi);
  PinchAperture out;
  out.fingers = posture(hi);
  const Tips t = tips(out.fingers);
  const Vector3d k = (t.index - t.thumb).normalized();
  out.point = t.thumb + (t.rt + 0.5 * ((t.index - t.thumb).norm() - t.ri - t.rt)) * k;
  Vector3d a = out.point - h.palm_point;
  a = (a - a.dot(k) * k).normalized();
  out.frame.col(0) = k;
  out.frame.col(1) = a.cross(k);
  out.frame.col(2) = a;
  out.ok = true;
  return out;
}

// The hand pose for an aperture: its pad midpoint at m, closing along u, palm-to-pinch along a.
Isometry3d aperturePose(const PinchAperture& p, const Vector3d& m, const Vector3d& u,
                        const Vector3d& a) {
  Matrix3d object_frame;
  object_frame << u, a.cross(u), a;
  Isometry3d x = Isometry3d::Identity();
  x.linear() = object_frame * p.frame.transpose();
  x.translation() = m - x.linear() * p.point;
  return x;
}

// A pinch across a thin part of known width at m (the chord along u, thumb -> index): the pinch
// posture opened to that width (pinchAperture), placed so the pads' tip spheres lie on the
// chord's line on either side of m, each touching the part's surface (the gap is the width less
// the contact resolution on each side); the tucked fingers open until clear. None when a link
// other than the two pads is in the object (no room for the hand from this side).
std::optional<GraspEffector> makeAperturePinch(const Tools& t, const PinchAperture& ap,
                                               const Vector3d& m, const Vector3d& u,
                                               const Vector3d& a) {
  const HandRoles& h = t.effector.hand;
  const EffectorModel& model = t.effector.model;
  if (!ap.ok) return std::nullopt;
  GraspEffector g;
  g.effector = model.name;
  g.posture = "pinch";
  g.fingers = ap.fingers;
  g.object_from_effector = aperturePose(ap, m, u, a);
  // The links no finger moves (the palm) stay where they are: in the object, there is no room
  // (the check at the end would fail the same way; this only skips the work before it).
  std::vector<int> fixed;
  for (int i : allLinks(model)) {
    bool moved = false;
    for (const auto* c : {&h.thumb, &h.fingers[0]})
      for (int l : model.movedBy(c->keys[0])) moved = moved || l == i;
    for (std::size_t f = 1; f < h.fingers.size(); ++f)
      for (int l : model.movedBy(h.fingers[f].keys[0])) moved = moved || l == i;
    if (!moved) fixed.push_back(i);
  }
  if (linksClearance(t.object, model, g.fingers, g.object_from_effector, fixed) < 0)
    return std::nullopt;
  for (std::size_t f = 1; f < h.fingers.size(); ++f)
    for (auto it = h.fingers[f].keys.rbegin(); it != h.fingers[f].keys.rend(); ++it) {
      const std::string& k = *it;
      const auto moved = model.movedBy(k);
      const double floor = std::max(0.0, model.limits(k).first);
      while (g.fingers[k] > floor &&
             linksClearance(t.object, model, g.fingers, g.object_from_effector, moved) < 0)
        g.fingers[k] = std::max(floor, g.fingers[k] - 0.05);
    }
  // Where a pad's phalanx, not its tip, meets the part first (the phalanx slanting across it),
  // index and thumb open on together (0.05 of the opening per step) until clear, then each
  // closes back along the same line until it touches.
  const auto& index = h.fingers[0];
  const auto& thumb = h.thumb;
  const auto opening = pinchOpening(h);
  std::vector<int> pads_moved = model.movedBy(index.keys[1]);
  for (int l : model.movedBy(thumb.keys[0])) pads_moved.push_back(l);
  for (int step = 0; step < 40 && linksClearance(t.object, model, g.fingers, g.object_from_effector,
                                                 pads_moved) < 0;
       ++step)
    for (const auto& [k, d] : opening) {
      const auto [lo, hi] = model.limits(k);
      g.fingers[k] = std::clamp(g.fingers[k] + 0.05 * d, lo, hi);
    }
  for (const auto* c : {&index, &thumb}) {
    std::vector<std::string> keys;
    std::vector<double> to;
    for (const auto& [k, d] : opening) {
      if (std::find(c->keys.begin(), c->keys.end(), k) == c->keys.end()) continue;
      keys.push_back(k);
      to.push_back(std::max(g.fingers[k], h.pinch.count(k) ? h.pinch.at(k) : g.fingers[k]));
    }
    closeTogether(t, g, keys, to);
  }
  std::vector<int> others;
  for (int i : allLinks(model))
    if (model.links[static_cast<std::size_t>(i)].name != h.fingers[0].links[2] &&
        model.links[static_cast<std::size_t>(i)].name != h.thumb.links[2])
      others.push_back(i);
  if (linksClearance(t.object, model, g.fingers, g.object_from_effector, others) < 0)
    return std::nullopt;
  return g;
}

// Pinch at m: closing direction u (thumb -> index), approach a (perpendicular to u).
std::optional<GraspEffector> makePinch(const Tools& t, const Vector3d& m, const Vector3d& u,
                                       const Vector3d& a) {
  return makePinchAt(t, pinchPose(t.frame, m, u, a));
}

// Curls each finger: knuckle, middle joint, last joint, each until a link it moves touches.
void curlFingers(const Tools& t, GraspEffector& g) {
  for (const auto& c : t.effector.hand.fingers)
    for (const auto& k : c.keys) closeKey(t, g, k, t.effector.model.limits(k).second);
}

// A power wrap round a part with axis point c, radius R, from `radial`, thumb along `thumb`.
std::optional<GraspEffector> makeWrap(const Tools& t, const Vector3d& c, double R,
                                      const Vector3d& radial, const Vector3d& thumb,
                                      double along) {
  const HandRoles& h = t.effector.hand;
  const EffectorModel& model = t.effector.model;
  const Vector3d palm_o = -radial;
  const Vector3d finger_o = (t.frame.thumb_sign * palm_o.cross(thumb)).normalized();
  GraspEffector g;
  g.effector = model.name;
  g.posture = "wrap";
  double nearest = std::numeric_limits<double>::infinity();
  for (const auto& [diameter, name] : h.wrap_postures)
    if (std::abs(diameter - 2 * R) < nearest) {
      nearest = std::abs(diameter - 2 * R);
      g.posture = name;
    }
  g.fingers = zeroPosture(model);
  const std::string& meta = h.thumb.keys[0];
  g.fingers[meta] = model.limits(meta).first;  // thumb lifted
  g.object_from_effector = Isometry3d::Identity();
  g.object_from_effector.linear() = alignHand(h, finger_o, palm_o);
  const Vector3d surface = c + R * radial;
  g.object_from_effector.translation() =
      surface + 0.05 * radial - g.object_from_effector.linear() * h.palm_point - along * finger_o;
  if (!pushOn(t, g, -radial)) return std::nullopt;
  curlFingers(t, g);
  for (const auto& k : h.thumb.keys) closeKey(t, g, k, model.limits(k).second);
  return g;
}

// A palm on a flat face: centre c, outward normal n, thumb towards `thumb`; rolled about the
// finger axis in 2 degree steps (the thenar stands proud of the palm) until, pushed on, the
// palm touches; then the fingers curl until they touch.
std::optional<GraspEffector> makePalm(const Tools& t, const Vector3d& c, const Vector3d& n,
                                      const Vector3d& thumb, double tolerance_m) {
  const HandRoles& h = t.effector.hand;
  const EffectorModel& model = t.effector.model;
  const Vector3d palm_o = -n;
  const Vector3d finger_o = (t.frame.thumb_sign * palm_o.cross(thumb)).normalized();
  GraspEffector base;
  base.effector = model.name;
  base.posture = h.palm_posture;
  base.fingers = zeroPosture(model);
  base.fingers[h.thumb.keys[0]] = model.limits(h.thumb.keys[0]).first;
  const int palm_link = model.find(h.palm);
  for (int step = 0; step <= 20; ++step) {
    const double roll = (step % 2 ? -1.0 : 1.0) * ((step + 1) / 2) * 2 * kDeg;
    GraspEffector g = base;
    g.object_from_effector = Isometry3d::Identity();
    g.object_from_effector.linear() = Eigen::AngleAxisd(roll, finger_o) * alignHand(h, finger_o, palm_o);
    g.object_from_effector.translation() =
        c + 0.04 * n - g.object_from_effector.linear() * h.palm_point;
    if (!pushOn(t, g, -n)) continue;
    const double palm = linksClearance(t.object, model, g.fingers, g.object_from_effector,
                                            {palm_link});
    if (palm > tolerance_m) continue;
    curlFingers(t, g);
    return g;
  }
  return std::nullopt;
}

// The gripper's tool frame at `origin`, approaching along `approach`, finger 1 towards x_dir;
// each finger opens only as far as it is clear, then closes until it touches.
std::optional<GraspEffector> makeGripper(const Tools& t, const Vector3d& origin,
                                         const Vector3d& approach, const Vector3d& x_dir) {
  const GripperRoles& r = t.effector.gripper;
  const EffectorModel& model = t.effector.model;
  GraspEffector g;
  g.effector = model.name;
  const Vector3d z = approach.normalized();
  const Vector3d x = (x_dir - x_dir.dot(z) * z).normalized();
  Matrix3d rot;
  rot << x, z.cross(x), z;
  g.object_from_effector = Isometry3d::Identity();
  g.object_from_effector.linear() = rot;
  g.object_from_effector.translation() = origin;
  for (std::size_t i = 0; i < r.finger_keys.size(); ++i) g.fingers[r.finger_keys[i]] = r.open[i];
  std::vector<int> not_fingers;
  for (std::size_t i = 0; i < model.links.size(); ++i) {
    bool finger = false;
    for (const auto& k : r.finger_keys)
      for (int m : model.movedBy(k)) finger = finger || m == static_cast<int>(i);
    if (!finger) not_fingers.push_back(static_cast<int>(i));
  }
  if (linksClearance(t.object, model, g.fingers, g.object_from_effector, not_fingers) < 0)
    return std::nullopt;  // the palm is in the object
  for (std::size_t i = 0; i < r.finger_keys.size(); ++i) {
    const std::string& k = r.finger_keys[i];
    const auto moved = model.movedBy(k);
    const double dir = r.closed[i] >= r.open[i] ? 1.0 : -1.0;
    const double step = 0.05 * (dir * (r.closed[i] - r.open[i]) > 0.2 ? 1.0 : 0.1);
    while (dir * (r.closed[i] - g.fingers[k]) > 0 &&
           linksClearance(t.object, model, g.fingers, g.object_from_effector, moved) < 0)
      g.fingers[k] = dir > 0 ? std::min(r.closed[i], g.fingers[k] + step)
                             : std::max(r.closed[i], g.fingers[k] - step);
  }
  for (std::size_t i = 0; i < r.finger_keys.size(); ++i)
    closeKey(t, g, r.finger_keys[i], r.closed[i]);
  double mean = 0;
  for (const auto& k : r.finger_keys) mean += g.fingers[k] / static_cast<double>(r.finger_keys.size());
  std::ostringstream name;
  name.precision(2);
  name << std::fixed << "closed_" << mean << "rad";
  g.posture = name.str();
  return g;
}

// ---- Checks ----

const GeneratorEffector* effectorNamed(const std::vector<GeneratorEffector>& effectors,
                                       const std::string& name) {
  for (const auto& e : effectors)
    if (e.model.name == name) return &e;
  return nullptr;
}

struct PosedGrasp {
  std::vector<GraspBody> bodies;
  std::vector<std::pair<int, int>> opposing;
  std::vector<bool> soft;  // per body: a capsule pad (soft finger)
};

PosedGrasp poseGrasp(const std::vector<GeneratorEffector>& effectors, const Grasp& grasp) {
  PosedGrasp out;
  std::vector<int> palms;
  for (const GraspEffector& ge : grasp.effectors) {
    const GeneratorEffector* e = effectorNamed(effectors, ge.effector);
    if (!e) continue;
    const int first = static_cast<int>(out.bodies.size());
    auto b = effectorBodies(e->model, ge.fingers, ge.object_from_effector,
                            generatorPads(*e, ge.posture));
    auto index = [&](const std::string& name) {
      for (std::size_t i = 0; i < b.size(); ++i)
        if (b[i].name == name) return first + static_cast<int>(i);
      return -1;
    };
    if (e->kind == GeneratorEffector::Kind::kGripper) {
      std::vector<int> f;
      for (const auto& l : e->gripper.finger_links)
        if (index(l) >= 0) f.push_back(index(l));
      for (std::size_t i = 0; i < f.size(); ++i)
        for (std::size_t j = i + 1; j < f.size(); ++j) out.opposing.push_back({f[i], f[j]});
    } else {
      if (ge.posture == "pinch" && e->hand.thumb.links.size() == 3 && !e->hand.fingers.empty())
        out.opposing.push_back(
            {index(e->hand.thumb.links[2]), index(e->hand.fingers[0].links[2])});
      if (index(e->hand.palm) >= 0) palms.push_back(index(e->hand.palm));
    }
    for (auto& body : b) {
      out.soft.push_back(!body.capsules.empty());
      out.bodies.push_back(std::move(body));
    }
  }
  if (palms.size() == 2) out.opposing.push_back({palms[0], palms[1]});
  return out;
}

// Effectors of a multi-arm grasp must not touch each other (capsules against capsules, against
// the other's link meshes - their prebuilt ContactObjects - and meshes against meshes).
bool effectorsApart(const std::vector<GeneratorEffector>& effectors, const Grasp& grasp) {
  if (grasp.effectors.size() < 2) return true;
  struct Posed {
    const EffectorModel* model;
    std::vector<Isometry3d> world;
  };
  std::vector<Posed> posed;
  for (const GraspEffector& ge : grasp.effectors)
    if (const GeneratorEffector* e = effectorNamed(effectors, ge.effector))
      posed.push_back({&e->model, poseEffector(e->model, ge.fingers, ge.object_from_effector)});
  auto apart = [](const EffectorLink& la, const Isometry3d& xa, const EffectorLink& lb,
                  const Isometry3d& xb) {
    for (const Capsule& ca : la.capsules) {
      const Capsule wa{xa * ca.a, xa * ca.b, ca.radius_m};
      for (const Capsule& cb : lb.capsules)
        if (capsuleDistance(wa, {xb * cb.a, xb * cb.b, cb.radius_m}) <= 0) return false;
      if (lb.mesh) {
        const Isometry3d inv = xb.inverse();
        if (lb.mesh->capsuleSignedDistance({inv * wa.a, inv * wa.b, wa.radius_m}, 0.01) <= 0)
          return false;
      }
    }
    if (la.mesh && lb.mesh && la.mesh->meshDistance(*lb.mesh, xa.inverse() * xb, 0.01) <= 0)
      return false;
    return true;
  };
  for (std::size_t i = 0; i < posed.size(); ++i)
    for (std::size_t j = 0; j < posed.size(); ++j) {
      if (i == j) continue;
      for (std::size_t a = 0; a < posed[i].model->links.size(); ++a)
        for (std::size_t b = 0; b < posed[j].model->links.size(); ++b) {
          const EffectorLink& la = posed[i].model->links[a];
          const EffectorLink& lb = posed[j].model->links[b];
          if (la.capsules.empty() && !(la.mesh && i < j)) continue;  // mesh-mesh once
          if (!apart(la, posed[i].world[a], lb, posed[j].world[b])) return false;
        }
    }
  return true;
}

// Lawson-Hanson non-negative least squares: min |A x - b|, x >= 0. Returns the residual norm.
double nnlsResidual(const Eigen::MatrixXd& A, const Eigen::VectorXd& b) {
  const Eigen::Index n = A.cols();
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
  std::vector<bool> passive(static_cast<std::size_t>(n), false);
  for (int outer = 0; outer < 3 * n + 10; ++outer) {
    const Eigen::VectorXd w = A.transpose() * (b - A * x);
    Eigen::Index best = -1;
    double best_w = 1e-12 * (b.norm() + 1.0);
    for (Eigen::Index j = 0; j < n; ++j)
      if (!passive[static_cast<std::size_t>(j)] && w[j] > best_w) {
        best_w = w[j];
        best = j;
      }
    if (best < 0) break;
    passive[static_cast<std::size_t>(best)] = true;
    for (int inner = 0; inner < 3 * n + 10; ++inner) {
      std::vector<Eigen::Index> p;
      for (Eigen::Index j = 0; j < n; ++j)
        if (passive[static_cast<std::size_t>(j)]) p.push_back(j);
      Eigen::MatrixXd Ap(A.rows(), static_cast<Eigen::Index>(p.size()));
      for (std::size_t k = 0; k < p.size(); ++k) Ap.col(static_cast<Eigen::Index>(k)) = A.col(p[k]);
      const Eigen::VectorXd z = Ap.completeOrthogonalDecomposition().solve(b);
      bool positive = true;
      for (Eigen::Index k = 0; k < z.size(); ++k) positive = positive && z[k] > 0;
      if (positive) {
        x.setZero();
        for (std::size_t k = 0; k < p.size(); ++k) x[p[k]] = z[static_cast<Eigen::Index>(k)];
        break;
      }
      double alpha = 1.0;
      for (std::size_t k = 0; k < p.size(); ++k) {
        const double zk = z[static_cast<Eigen::Index>(k)];
        if (zk <= 0) alpha = std::min(alpha, x[p[k]] / (x[p[k]] - zk));
      }
      for (std::size_t k = 0; k < p.size(); ++k)
        x[p[k]] += alpha * (z[static_cast<Eigen::Index>(k)] - x[p[k]]);
      for (std::size_t k = 0; k < p.size(); ++k)
        if (x[p[k]] <= 1e-14) {
          x[p[k]] = 0;
          passive[static_cast<std::size_t>(p[k])] = false;
        }
    }
  }
  return (A * x - b).norm();
}

// The 26 gravity directions: faces, edges and corners of a cube.
std::vector<Vector3d> gravityDirections() {
  std::vector<Vector3d> out;
  for (int x = -1; x <= 1; ++x)
    for (int y = -1; y <= 1; ++y)
      for (int z = -1; z <= 1; ++z)
        if (x || y || z) out.push_back(Vector3d(x, y, z).normalized());
  return out;
}

// ---- Candidates ----

struct Candidate {
  std::string family;
  std::vector<std::function<std::optional<GraspEffector>()>> make;  // one per effector
  int rank = 0;  // takeRank of its starting pose (0 first; families without one: 0)
};

// Keeps at most n of `all`, spread: a seeded shuffle, then the first n in original order.
template <class T>
std::vector<T> spreadSubset(std::vector<T> all, std::size_t n, std::mt19937_64& rng) {
  if (all.size() <= n) return all;
  std::vector<std::size_t> order(all.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  for (std::size_t i = order.size() - 1; i > 0; --i)
    std::swap(order[i], order[static_cast<std::size_t>(uniform(rng) * static_cast<double>(i + 1))]);
  order.resize(n);
  std::sort(order.begin(), order.end());
  std::vector<T> out;
  for (std::size_t i : order) out.push_back(std::move(all[i]));
  return out;
}

// Keeps at most n candidates, the best-ranked first: all of rank 0 (spread over them, as
// spreadSubset, when they are more than n), then of rank 1, then 2; in their original order.
std::vector<Candidate> rankedSubset(std::vector<Candidate> all, std::size_t n,
                                    std::mt19937_64& rng) {
  std::vector<std::size_t> chosen;
  for (int rank = 0; rank <= 2 && chosen.size() < n; ++rank) {
    std::vector<std::size_t> of_rank;
    for (std::size_t i = 0; i < all.size(); ++i)
      if (all[i].rank == rank) of_rank.push_back(i);
    of_rank = spreadSubset(std::move(of_rank), n - chosen.size(), rng);
    chosen.insert(chosen.end(), of_rank.begin(), of_rank.end());
  }
  std::sort(chosen.begin(), chosen.end());
  std::vector<Candidate> out;
  for (std::size_t i : chosen) out.push_back(std::move(all[i]));
  return out;
}

}  // namespace

// ---- Public helpers ----

double meshVolume(const TriangleMesh& m) {
  double v = 0;
  for (const auto& t : m.triangles) {
    const Vector3d& a = m.vertices[static_cast<std::size_t>(t[0])];
    const Vector3d& b = m.vertices[static_cast<std::size_t>(t[1])];
    const Vector3d& c = m.vertices[static_cast<std::size_t>(t[2])];
    v += a.dot(b.cross(c)) / 6.0;
  }
  return std::abs(v);
}

Vector3d meshCentroid(const TriangleMesh& m) {
  double v = 0;
  Vector3d c = Vector3d::Zero();
  for (const auto& t : m.triangles) {
    const Vector3d& a = m.vertices[static_cast<std::size_t>(t[0])];
    const Vector3d& b = m.vertices[static_cast<std::size_t>(t[1])];
    const Vector3d& d = m.vertices[static_cast<std::size_t>(t[2])];
    const double vol = a.dot(b.cross(d)) / 6.0;
    v += vol;
    c += vol * (a + b + d) / 4.0;
  }
  if (std::abs(v) > 1e-12) return c / v;
  const Bounds b = boundsOf(m);
  return 0.5 * (b.lo + b.hi);
}

std::string graspableMeshProblem(const TriangleMesh& mesh) {
  if (mesh.triangles.empty() || mesh.vertices.empty())
    return "the mesh has no triangles: there is nothing to grasp";
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k)
      if (t[k] < 0 || static_cast<std::size_t>(t[k]) >= mesh.vertices.size())
        return "the mesh has a triangle with a vertex index out of range";
  // Weld coincident vertices (split at seams by normals or texture coordinates) to 1 um.
  std::map<std::array<long long, 3>, int> weld;
  std::vector<int> id(mesh.vertices.size());
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    const Vector3d& v = mesh.vertices[i];
    if (!v.allFinite()) return "the mesh has a vertex that is not a finite number";
    const std::array<long long, 3> key = {std::llround(v.x() * 1e6), std::llround(v.y() * 1e6),
                                          std::llround(v.z() * 1e6)};
    id[i] = weld.emplace(key, static_cast<int>(weld.size())).first->second;
  }
  std::map<std::pair<int, int>, int> edges;  // undirected edge -> uses
  int degenerate = 0;
  for (const auto& t : mesh.triangles) {
    const int a = id[static_cast<std::size_t>(t[0])], b = id[static_cast<std::size_t>(t[1])],
              c = id[static_cast<std::size_t>(t[2])];
    if (a == b || b == c || a == c) {
      ++degenerate;
      continue;
    }
    for (auto [u, v] : {std::pair{a, b}, std::pair{b, c}, std::pair{c, a}})
      ++edges[{std::min(u, v), std::max(u, v)}];
  }
  int open = 0, over = 0;
  for (const auto& [e, n] : edges) {
    if (n == 1) ++open;
    if (n > 2 && n % 2) ++over;  // an even count is overlapping closed parts sharing an edge
  }
  if (open || over) {
    std::ostringstream s;
    s << "the mesh is not closed (" << open << " edges bound only one triangle"
      << (over ? ", " + std::to_string(over) + " bound an odd number above two" : "")
      << "): grasps need a solid whose inside is defined; close the holes in a modeller";
    return s.str();
  }
  const Bounds b = boundsOf(mesh);
  const double size = (b.hi - b.lo).maxCoeff();
  if (size < kFingertip_m) {
    std::ostringstream s;
    s << "the object is " << size * 1000 << " mm across, smaller than a fingertip ("
      << kFingertip_m * 1000 << " mm): no pad can hold it (wrong units? it may be in metres "
      << "where centimetres were meant)";
    return s.str();
  }
  if (size > kArmSpan_m) {
    std::ostringstream s;
    s << "the object is " << size << " m across, larger than an arm span (" << kArmSpan_m
      << " m): no hand or pair of hands can reach round it (wrong units?)";
    return s.str();
  }
  return {};
}

bool isTooBigForOneHand(const TriangleMesh& mesh, double density, double min_chord_m) {
  const Bounds b = boundsOf(mesh);
  const double smallest = (b.hi - b.lo).minCoeff();
  if (meshVolume(mesh) * density > kHeavyMass_kg) return true;
  return smallest > kWrapMaxDiameter_m && min_chord_m > kPinchMaxWidth_m;
}

std::set<std::string> generatorPads(const GeneratorEffector& e, const std::string& posture) {
  if (e.kind == GeneratorEffector::Kind::kGripper)
    return {e.gripper.finger_links.begin(), e.gripper.finger_links.end()};
  const HandRoles& h = e.hand;
  if (posture.rfind("pinch", 0) == 0) {
    std::set<std::string> out;
    if (h.thumb.links.size() == 3) out.insert(h.thumb.links[2]);
    if (!h.fingers.empty() && h.fingers[0].links.size() == 3) out.insert(h.fingers[0].links[2]);
    return out;
  }
  if (posture == h.palm_posture) return {h.palm};
  std::set<std::string> out;
  for (const auto& c : h.fingers) out.insert(c.links.begin(), c.links.end());
  return out;
}

GraspContactVerdict checkGeneratedGrasp(const ContactObject& object,
                                        const std::vector<GeneratorEffector>& effectors,
                                        const Grasp& grasp, double tolerance_m) {
  const PosedGrasp posed = poseGrasp(effectors, grasp);
  return judgeGraspContacts(checkGraspContacts(object, posed.bodies, posed.opposing), tolerance_m);
}

GraspQuality graspQuality(const ContactObject& object,
                          const std::vector<GeneratorEffector>& effectors, const Grasp& grasp,
                          const Vector3d& centroid, double tolerance_m, double mu) {
  const PosedGrasp posed = poseGrasp(effectors, grasp);
  struct Contact {
    Vector3d point, inward;
    bool soft;
  };
  std::vector<Contact> contacts;
  for (std::size_t bi = 0; bi < posed.bodies.size(); ++bi) {
    const GraspBody& b = posed.bodies[bi];
    if (!b.is_pad) continue;
    std::vector<Contact> mine;
    std::vector<Vector3d> tried;
    // A capsule's contact normal is the object's distance gradient at its axis point (the
    // sphere's normal); a mesh pad's point counts only where the object's normal there faces
    // the pad's own triangle (within 45 degrees): a face's point beside an edge of the object
    // pushes along the face's normal, not the edge's.
    auto consider = [&](const Vector3d& s, double radius, const Vector3d& pad_normal) {
      for (const auto& p : tried)
        if ((p - s).squaredNorm() < 4e-6) return;  // within 2 mm of a point already looked at
      tried.push_back(s);
      const double d = object.signedDistance(s) - radius;
      if (std::abs(d) > tolerance_m) return;
      Vector3d n = distanceGradient(object, s);
      if (n.norm() < 0.5) return;
      n.normalize();
      if (radius == 0 && -n.dot(pad_normal) < std::cos(std::numbers::pi / 4)) return;
      const Vector3d point = s - (d + radius) * n;
      mine.push_back({point, -n, !b.capsules.empty()});
    };
    for (const Capsule& c : b.capsules)
      for (int k = 0; k <= 8; ++k)
        consider(c.a + (c.b - c.a) * (k / 8.0), c.radius_m, Vector3d::Zero());
    // A mesh pad: points on its triangles near the object (a barycentric grid at most ~2 mm
    // apart), so a flat jaw on a face gives the spread of its contact patch.
    for (const auto& t : b.mesh.triangles) {
      const Vector3d a = b.object_from_mesh * b.mesh.vertices[static_cast<std::size_t>(t[0])];
      const Vector3d bb2 = b.object_from_mesh * b.mesh.vertices[static_cast<std::size_t>(t[1])];
      const Vector3d c = b.object_from_mesh * b.mesh.vertices[static_cast<std::size_t>(t[2])];
      const Vector3d centre = (a + bb2 + c) / 3.0;
      const double reach = std::max({(a - centre).norm(), (bb2 - centre).norm(), (c - centre).norm()});
      if (object.surfaceDistance(centre) > reach + tolerance_m) continue;
      const double longest = std::max({(a - bb2).norm(), (bb2 - c).norm(), (c - a).norm()});
      const Vector3d m = (bb2 - a).cross(c - a).normalized();  // outward (closed pad mesh)
      const int n = std::clamp(static_cast<int>(std::ceil(longest / 0.002)), 1, 24);
      for (int i = 0; i <= n; ++i)
        for (int j = 0; i + j <= n; ++j)
          consider(a + (bb2 - a) * (static_cast<double>(i) / n) + (c - a) * (static_cast<double>(j) / n), 0.0, m);
    }
    if (mine.size() > 8) {  // the 8 most spread (farthest-point order from the first)
      std::vector<Contact> spread{mine.front()};
      while (spread.size() < 8) {
        std::size_t best = 0;
        double best_d = -1;
        for (std::size_t i = 0; i < mine.size(); ++i) {
          double d = std::numeric_limits<double>::infinity();
          for (const auto& c : spread) d = std::min(d, (c.point - mine[i].point).norm());
          if (d > best_d) {
            best_d = d;
            best = i;
          }
        }
        spread.push_back(mine[best]);
      }
      mine = std::move(spread);
    }
    contacts.insert(contacts.end(), mine.begin(), mine.end());
  }
  GraspQuality q;
  q.contacts = static_cast<int>(contacts.size());
  if (contacts.empty()) return q;
  const Bounds bb = boundsOf(object.mesh());
  const double L = std::max(0.5 * (bb.hi - bb.lo).norm(), 1e-3);  // torque scale
  const double gamma = (2.0 / 3.0) * mu * kPadPatchRadius_m;
  std::vector<Eigen::Matrix<double, 6, 1>> cols;
  for (const auto& c : contacts) {
    const Vector3d t1 = c.inward.unitOrthogonal(), t2 = c.inward.cross(t1);
    const Vector3d r = c.point - centroid;
    for (int k = 0; k < 8; ++k) {
      const double a = k * std::numbers::pi / 4;
      const Vector3d f = c.inward + mu * (std::cos(a) * t1 + std::sin(a) * t2);
      Eigen::Matrix<double, 6, 1> w;
      w << f, r.cross(f) / L;
      cols.push_back(w);
    }
    if (c.soft)
      for (double s : {1.0, -1.0}) {
        Eigen::Matrix<double, 6, 1> w;
        w << c.inward, (r.cross(c.inward) + s * gamma * c.inward) / L;
        cols.push_back(w);
      }
  }
  Eigen::MatrixXd A(6, static_cast<Eigen::Index>(cols.size()));
  for (std::size_t i = 0; i < cols.size(); ++i) A.col(static_cast<Eigen::Index>(i)) = cols[i];
  for (const Vector3d& g : gravityDirections()) {
    Eigen::VectorXd b(6);
    b << -g, Vector3d::Zero();  // the contacts must supply minus the weight, no net torque
    if (nnlsResidual(A, b) < 1e-6) ++q.resisted;
  }
  return q;
}

GeneratedGraspSet generateGraspSet(const TriangleMesh& mesh, const std::string& object_name,
                                   const std::vector<GeneratorEffector>& effectors,
                                   const GraspGeneratorOptions& options) {
  GeneratedGraspSet out;
  out.set.object = object_name;
  if (const std::string problem = graspableMeshProblem(mesh); !problem.empty()) {
    out.reason = problem;
    return out;
  }
  std::vector<std::string> notes;
  // Usable effectors.
  std::vector<const GeneratorEffector*> hands, grippers;
  for (const auto& e : effectors) {
    if (e.kind == GeneratorEffector::Kind::kHand) {
      const HandRoles& h = e.hand;
      bool ok = h.thumb.links.size() == 3 && h.thumb.keys.size() == 3 && !h.fingers.empty() &&
                e.model.find(h.palm) >= 0;
      for (const auto& c : h.fingers) ok = ok && c.links.size() == 3 && c.keys.size() == 3;
      for (const auto& c : h.fingers)
        for (const auto& l : c.links) ok = ok && e.model.find(l) >= 0;
      if (!ok) {
        notes.push_back(e.model.name + " has no finger bones with finger DOFs (thumb and index " +
                        "to little, three bones each): no hand grasps");
        continue;
      }
      hands.push_back(&e);
    } else {
      if (e.gripper.finger_keys.empty()) {
        notes.push_back(e.model.name + " has no finger joints: no gripper grasps");
        continue;
      }
      grippers.push_back(&e);
    }
  }
  if (hands.empty() && grippers.empty()) {
    out.reason = notes.empty() ? "no effector given" : notes.front();
    return out;
  }
  const ContactObject object(mesh);
  const Bounds bb = boundsOf(mesh);
  const double diag = (bb.hi - bb.lo).norm();
  std::mt19937_64 rng(options.seed);

  // Surface samples, area-weighted, then thinned so they lie at least `spacing` apart.
  std::vector<double> cumulative;
  double area = 0;
  for (const auto& t : mesh.triangles) {
    const Vector3d& a = mesh.vertices[static_cast<std::size_t>(t[0])];
    const Vector3d& b = mesh.vertices[static_cast<std::size_t>(t[1])];
    const Vector3d& c = mesh.vertices[static_cast<std::size_t>(t[2])];
    area += 0.5 * (b - a).cross(c - a).norm();
    cumulative.push_back(area);
  }
  const int pool = options.surface_samples * 8;
  const double spacing = std::sqrt(area / (options.surface_samples * std::numbers::pi)) * 0.8;
  std::vector<Site> sites;
  double min_chord = std::numeric_limits<double>::infinity();
  for (int s = 0; s < pool && static_cast<int>(sites.size()) < options.surface_samples; ++s) {
    const double pick = uniform(rng) * area;
    const std::size_t ti = static_cast<std::size_t>(
        std::lower_bound(cumulative.begin(), cumulative.end(), pick) - cumulative.begin());
    const auto& t = mesh.triangles[std::min(ti, mesh.triangles.size() - 1)];
    const Vector3d& a = mesh.vertices[static_cast<std::size_t>(t[0])];
    const Vector3d& b = mesh.vertices[static_cast<std::size_t>(t[1])];
    const Vector3d& c = mesh.vertices[static_cast<std::size_t>(t[2])];
    double r1 = uniform(rng), r2 = uniform(rng);
    if (r1 + r2 > 1) {
      r1 = 1 - r1;
      r2 = 1 - r2;
    }
    const Vector3d p = a + r1 * (b - a) + r2 * (c - a);
    Vector3d n = (b - a).cross(c - a);
    if (n.norm() < 1e-12) continue;
    n.normalize();
    bool near = false;
    for (const Site& o : sites) near = near || (o.p - p).norm() < spacing;
    if (near) continue;
    // Outward: the side with the smaller winding number (robust to flipped triangles).
    if (object.winding(p + 5e-4 * n) > object.winding(p - 5e-4 * n)) n = -n;
    if (object.winding(p - 5e-4 * n) <= 0) continue;  // not the skin of a solid here
    const double w = traceInside(object, p - 5e-5 * n, -n, diag + 0.01);
    if (w <= 5e-4) continue;
    Site site;
    site.p = p;
    site.n = n;
    site.width = w + 5e-5;
    site.q = p - site.width * n;
    site.mid = 0.5 * (site.p + site.q);
    Vector3d nq = distanceGradient(object, site.q);
    if (nq.norm() < 0.5) continue;
    site.nq = nq.normalized();
    site.index = s;
    // Antipodal within the friction cone (mu = tan of the half angle).
    if (-site.n.dot(site.nq) < std::cos(std::atan(options.friction))) continue;
    min_chord = std::min(min_chord, site.width);
    // Round cross-section: chords through the middle perpendicular to n; the longest gives
    // the axis, the one across it must be close to the width.
    if (site.width <= kWrapMaxDiameter_m) {
      double longest = 0, across = 0, ahead = 0, behind = 0;
      Vector3d axis = Vector3d::Zero();
      std::vector<std::pair<double, Vector3d>> chords;
      for (int k = 0; k < 6; ++k) {
        const Vector3d v = around(n, n.unitOrthogonal(), k * 30 * kDeg);
        const double f = traceInside(object, site.mid, v, diag), g = traceInside(object, site.mid, -v, diag);
        if (f < 0 || g < 0) continue;
        chords.push_back({f + g, v});
        if (f + g > longest) {
          longest = f + g;
          axis = v;
          ahead = f;
          behind = g;
        }
      }
      for (const auto& [len, v] : chords)
        if (std::abs(v.dot(axis)) < 0.1) across = len;
      // A wire, rim or edge: the part runs along `axis` (for pinches round it).
      if (longest > 2.0 * site.width) {
        // Refined to 5 degrees: the longest chord within 15 degrees of the best of the six.
        site.tangent = axis;
        double best = longest;
        for (int k = -3; k <= 3; ++k) {
          if (k == 0) continue;
          const Vector3d v = Eigen::AngleAxisd(k * 5 * kDeg, n) * axis;
          const double f = traceInside(object, site.mid, v, diag),
                       g = traceInside(object, site.mid, -v, diag);
          if (f >= 0 && g >= 0 && f + g > best) {
            best = f + g;
            site.tangent = v;
          }
        }
      }
      if (site.width >= kWrapMinDiameter_m && across > 0.65 * site.width && across < 1.35 * site.width && longest > 1.5 * site.width) {
        site.axis = axis;
        site.length = longest;
        site.axis_lo = -behind;
        site.axis_hi = ahead;
      }
    }
    // Flat faces over a palm (a 3 cm ring on each face within 2 mm of its plane).
    if (site.width > kWrapMaxDiameter_m * 0.5) {
      bool flat = true;
      for (const auto& [c0, nn] : {std::pair{site.p, site.n}, std::pair{site.q, site.nq}})
        for (int k = 0; k < 6 && flat; ++k) {
          const Vector3d v = around(nn, nn.unitOrthogonal(), k * 60 * kDeg);
          flat = std::abs(object.signedDistance(c0 + 0.03 * v)) < 0.002;
        }
      site.flat = flat;
    }
    sites.push_back(site);
    // The outer chord of a hollow part (a cup's body, a tube, a ring): along -n through the
    // cavity to the last exit. Its wall chord above is too thin to wrap and pinches only the
    // rim; the outside is wrapped, or gripped, as a solid of the outer chord's width.
    const double outer = lastExit(object, p - 5e-5 * n, -n, diag + 0.01);
    if (outer > site.width + 0.002 && outer <= 0.12) {
      Site h = site;
      h.hollow = true;
      h.flat = false;
      h.tangent = Vector3d::Zero();
      h.axis = Vector3d::Zero();
      h.length = 0;
      h.width = outer + 5e-5;
      h.q = p - h.width * n;
      h.mid = 0.5 * (h.p + h.q);
      const Vector3d hq = distanceGradient(object, h.q);
      if (hq.norm() < 0.5) continue;
      h.nq = hq.normalized();
      if (-h.n.dot(h.nq) < std::cos(std::atan(options.friction))) continue;
      // Round: among directions v perpendicular to n, the one whose cross chord (along
      // n x v, through the middle, cavities included) is nearest the width is the axis; the
      // part's extent along it is that of the vertices within the wrap's reach of the axis.
      if (h.width >= kWrapMinDiameter_m && h.width <= kWrapMaxDiameter_m) {
        double best = std::numeric_limits<double>::infinity();
        Vector3d axis = Vector3d::Zero();
        for (int k = 0; k < 6; ++k) {
          const Vector3d v = around(n, n.unitOrthogonal(), k * 30 * kDeg);
          const Vector3d cross = n.cross(v).normalized();
          const double f = lastExit(object, h.mid, cross, diag),
                       g = lastExit(object, h.mid, -cross, diag);
          if (f < 0 || g < 0) continue;
          if (std::abs(f + g - h.width) < std::abs(best - h.width)) {
            best = f + g;
            axis = v;
          }
        }
        if (axis.norm() > 0 && std::abs(best - h.width) < 0.35 * h.width) {
          const double reach = 0.5 * h.width + 0.01;
          double lo = std::numeric_limits<double>::infinity(), hi = -lo;
          for (const Vector3d& vtx : mesh.vertices) {
            const Vector3d r = vtx - h.mid;
            const double along = r.dot(axis);
            if ((r - along * axis).norm() > reach) continue;
            lo = std::min(lo, along);
            hi = std::max(hi, along);
          }
          // Long enough for three fingers round it (a phalanx is ~1.6 cm wide).
          if (hi - lo >= 0.045) {
            h.axis = axis;
            h.length = hi - lo;
            h.axis_lo = lo;
            h.axis_hi = hi;
          }
        }
      }
      sites.push_back(h);
    }
  }
  if (sites.empty()) {
    out.reason = "no chord through the object could be measured (is it a solid?)";
    return out;
  }
  out.heavy = isTooBigForOneHand(mesh, options.density_kg_m3, min_chord);

  // Candidates per effector and family.
  std::vector<Candidate> candidates;
  auto frames = std::make_shared<std::map<const GeneratorEffector*, HandFrame>>();
  for (const auto* h : hands) (*frames)[h] = handFrame(*h);
  auto tools = [&object, frames](const GeneratorEffector* e) {
    return Tools{object, *e, frames->count(e) ? frames->at(e) : HandFrame{}};
  };
  const double tol = options.tolerance_m;
  auto clearAt = [&](const Vector3d& p, double clearance) {
    return object.signedDistance(p) > clearance;
  };
  // Budgets per effector and family keep the run near 2 s (docs/grasp-sets.md).
  auto budget = [&](double n) {
    return static_cast<std::size_t>(std::max(1.0, std::round(n * options.budget_scale)));
  };
  const std::size_t kPinchBudget = budget(200), kWrapBudget = budget(40),
                    kGripperBudget = budget(110), kPalmBudget = budget(96),
                    kComboBudget = budget(60);
  std::vector<std::vector<Candidate>> per_family;
  for (const auto* h : out.heavy ? std::vector<const GeneratorEffector*>{} : hands) {
    const HandFrame& f = frames->at(h);
    std::vector<Candidate> pinches, wraps;
    for (const Site& s : sites) {
      if (f.has_pinch && s.width <= kPinchMaxWidth_m && s.tangent.norm() > 0) {
        // A thin elongated part (wire, rim, edge): the pads close across it from every side -
        // the closing direction u turned about the part's direction in 30 degree steps, the
        // part running between the pads (along the pinch frame's a x u), the hand on either side
        // of it (a, -a). Kept where the chord along u through the part is thin enough to pinch
        // and antipodal within the friction cone; the pads meet at its middle.
        const Vector3d tangent = s.tangent.normalized();
        for (int k = 0; k < 12; ++k) {
          const Vector3d u = around(tangent, s.n, (k * 30 + (s.index % 2) * 15) * kDeg);
          const double fwd = traceInside(object, s.mid, u, kPinchMaxWidth_m),
                       back = traceInside(object, s.mid, -u, kPinchMaxWidth_m);
          if (fwd < 0 || back < 0 || fwd + back > kPinchMaxWidth_m) continue;
          const Vector3d end_u = s.mid + fwd * u, end_back = s.mid - back * u;
          const Vector3d n1 = distanceGradient(object, end_u),
                         n2 = distanceGradient(object, end_back);
          if (n1.norm() < 0.5 || n2.norm() < 0.5 ||
              -n1.normalized().dot(n2.normalized()) < std::cos(std::atan(options.friction)))
            continue;
          const Vector3d m = 0.5 * (end_u + end_back);
          const auto ap = std::make_shared<PinchAperture>(
              pinchAperture(*h, fwd + back - 2 * kContactResolution_m));
          if (!ap->ok) continue;
          for (double side : {1.0, -1.0}) {
            const Vector3d a = side * tangent.cross(u).normalized();
            const int rank = takeRank(*h, ap->fingers, aperturePose(*ap, m, u, a), bb.lo.z());
            pinches.push_back({"pinch",
                               {[=, t = tools(h)] { return makeAperturePinch(t, *ap, m, u, a); }},
                               rank});
          }
        }
      } else if (f.has_pinch && s.width <= kPinchMaxWidth_m) {
        // A thin part without a direction (a plate's edge, a small tab): as before version 4,
        // 8 approaches 45 degrees apart round the chord, the pads closing along it.
        for (int k = 0; k < 8; ++k) {
          const Vector3d a = around(s.n, Vector3d::UnitZ(), (k * 45 + (s.index % 2) * 22.5) * kDeg);
          // Room for the hand behind the pads, along -a.
          if (!clearAt(s.mid - a * (0.5 * s.width + 0.012), 0.006) ||
              !clearAt(s.mid - a * 0.035, 0.01))
            continue;
          for (double flip : {1.0, -1.0}) {
            const Vector3d u = -flip * s.n;  // thumb -> index across the chord
            const int rank = takeRank(*h, h->hand.pinch, pinchPose(f, s.mid, u, a), bb.lo.z());
            pinches.push_back(
                {"pinch", {[=, t = tools(h)] { return makePinch(t, s.mid, u, a); }}, rank});
          }
        }
      }
      if (s.length > 0) {
        const Vector3d axis = s.axis;
        const double R = 0.5 * s.width;
        for (int k = 0; k < 6; ++k) {
          const Vector3d radial = around(axis, Vector3d::UnitZ(), k * 60 * kDeg);
          if (!clearAt(s.mid + radial * (R + 0.03), 0.02)) continue;
          // The hand's span along the part kept on it: the axis point moved, where the part is
          // short, so the palm's width lies within the part's extent (centred if it is shorter).
          const double half = 0.5 * f.palm_width;
          const double offset = s.axis_hi - s.axis_lo <= 2 * half
                                    ? 0.5 * (s.axis_lo + s.axis_hi)
                                    : std::clamp(0.0, s.axis_lo + half, s.axis_hi - half);
          const Vector3d centre = s.mid + offset * axis;
          for (double th : {1.0, -1.0})
            wraps.push_back({"wrap", {[=, t = tools(h)] {
                               // The part under the proximal phalanges, else 1 cm nearer the
                               // tips, 1 cm nearer the palm, 2 cm nearer the tips: the first
                               // placement whose every pad touches.
                               std::optional<GraspEffector> made;
                               for (double shift : {0.0, 0.01, -0.01, 0.02}) {
                                 made = makeWrap(t, centre, R, radial, th * axis, t.frame.along + shift);
                                 if (!made) continue;
                                 Grasp one;
                                 one.effectors = {*made};
                                 if (checkGeneratedGrasp(t.object, {t.effector}, one, tol).ok) break;
                               }
                               return made;
                             }}});
        }
      }
    }
    per_family.push_back(rankedSubset(std::move(pinches), kPinchBudget, rng));
    per_family.push_back(spreadSubset(std::move(wraps), kWrapBudget, rng));
  }
  const bool two_hands = hands.size() >= 2;
  for (const auto* g : out.heavy && !two_hands ? std::vector<const GeneratorEffector*>{} : grippers) {
    std::vector<Candidate> closures;
    for (const Site& s : sites) {
      if (s.width > 0.12) continue;
      for (int k = 0; k < 8; ++k) {
        const Vector3d a = around(s.n, Vector3d::UnitZ(), (k * 45 + (s.index % 2) * 22.5) * kDeg);
        if (!clearAt(s.mid - a * 0.06, 0.02)) continue;
        for (double flip : {1.0, -1.0}) {
          const Vector3d x = flip * s.n;
          closures.push_back(
              {"gripper", {[=, t = tools(g)] { return makeGripper(t, s.mid, a, x); }}});
        }
      }
    }
    per_family.push_back(spreadSubset(std::move(closures), kGripperBudget, rng));
  }
  // Two hands on opposing flat faces.
  const GeneratorEffector *left = nullptr, *right = nullptr;
  for (const auto* h : hands) (h->model.name == "right_hand" ? right : left) = h;
  if (out.heavy && left && right && left != right) {
    std::vector<Candidate> squeezes;
    for (const Site& s : sites) {
      if (!s.flat || s.width < 0.06) continue;
      const Vector3d up = std::abs(s.n.z()) > 0.9 ? Vector3d::UnitX() : Vector3d::UnitZ();
      for (double tilt : {-30.0, 0.0, 30.0}) {
        const Vector3d thumb_l = around(s.n, up, tilt * kDeg);
        const Vector3d thumb_r = around(s.nq, up, -tilt * kDeg);
        squeezes.push_back(
            {"palm_squeeze",
             {[=, t = tools(left)] { return makePalm(t, s.p, s.n, thumb_l, tol); },
              [=, t = tools(right)] { return makePalm(t, s.q, s.nq, thumb_r, tol); }}});
      }
    }
    per_family.push_back(spreadSubset(std::move(squeezes), kPalmBudget, rng));
  }
  for (auto& f : per_family)
    for (auto& c : f) candidates.push_back(std::move(c));

  // Make and check every candidate (in parallel; results in candidate order).
  struct Result {
    std::optional<Grasp> grasp;
    GraspQuality quality;
    const char* dropped = nullptr;  // the stage that dropped it
    std::string problem;            // the physical check's first problem
  };
  std::vector<Result> results(candidates.size());
  const Vector3d centroid = meshCentroid(mesh);
  auto work = [&](std::size_t i) {
    const Candidate& c = candidates[i];
    Grasp g;
    g.family = c.family;
    for (const auto& make : c.make) {
      std::optional<GraspEffector> e;
      try {
        e = make();
      } catch (const std::exception&) {
        e.reset();  // a DOF the roles name but the model lacks: not this candidate
      }
      if (!e) {
        results[i].dropped = "no room";  // the hand starts inside, or never touches
        return;
      }
      g.effectors.push_back(std::move(*e));
    }
    g.grasp_class = static_cast<GraspClass>(g.effectors.size());
    if (!effectorsApart(effectors, g)) {
      results[i].dropped = "effectors touch";
      return;
    }
    if (const auto verdict = checkGeneratedGrasp(object, effectors, g, tol); !verdict.ok) {
      results[i].dropped = "physical check";
      results[i].problem = verdict.problems.empty() ? "" : verdict.problems.front();
      return;
    }
    const GraspQuality q = graspQuality(object, effectors, g, centroid, tol, options.friction);
    // Pinches need twice the margin (version 4): two pads on a thin part touch it at a few
    // points each, and where they resist only 3-5 directions the independent test's own contact
    // sampling (tests/app/assets/generated_grasp_sets_test.cpp) found some resisting none.
    const int min_resisted = c.family == "pinch" ? 2 * options.min_resisted : options.min_resisted;
    if (q.resisted < min_resisted) {
      results[i].dropped = "quality";
      return;
    }
    results[i] = {std::move(g), q, nullptr};
  };
  const int threads = std::max(1, options.threads);
  std::vector<std::thread> pool_threads;
  std::atomic_size_t next{0};
  for (int k = 0; k < threads; ++k)
    pool_threads.emplace_back([&] {
      for (std::size_t i = next++; i < candidates.size(); i = next++) work(i);
    });
  for (auto& th : pool_threads) th.join();

  // Hands and gripper: palm squeezes with a gripper closure touching neither hand.
  std::vector<Result> combos;
  if (out.heavy && !grippers.empty()) {
    std::vector<const Result*> squeezes, closures;
    for (std::size_t i = 0; i < candidates.size(); ++i) {
      if (!results[i].grasp) continue;
      if (candidates[i].family == "palm_squeeze") squeezes.push_back(&results[i]);
      if (candidates[i].family == "gripper") closures.push_back(&results[i]);
    }
    std::vector<std::pair<const Result*, const Result*>> pairs;
    for (const auto* s : squeezes)
      for (const auto* c : closures) pairs.push_back({s, c});
    pairs = spreadSubset(std::move(pairs), kComboBudget * 2, rng);
    for (const auto& [s, c] : pairs) {
      if (combos.size() >= kComboBudget) break;
      Grasp g;
      g.family = "hands_and_gripper";
      g.effectors = s->grasp->effectors;
      g.effectors.push_back(c->grasp->effectors[0]);
      g.grasp_class = GraspClass::kThreeArm;
      ++out.candidates[g.family];
      if (!effectorsApart(effectors, g) || !checkGeneratedGrasp(object, effectors, g, tol).ok)
        continue;
      const GraspQuality q = graspQuality(object, effectors, g, centroid, tol, options.friction);
      if (q.resisted < options.min_resisted) continue;
      combos.push_back({std::move(g), q});
    }
  }

  // Collect: heavy objects keep only multi-arm grasps. Groups by (effectors, family); the cap
  // takes from each group in proportion, evenly spread over it.
  std::map<std::string, std::vector<Result*>> groups;
  std::vector<std::string> group_order;
  auto add = [&](Result& r) {
    if (!r.grasp) return;
    std::string key;
    for (const auto& e : r.grasp->effectors) key += e.effector + "+";
    key += r.grasp->family;
    if (!groups.count(key)) group_order.push_back(key);
    groups[key].push_back(&r);
  };
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    ++out.candidates[candidates[i].family];
    if (results[i].grasp) ++out.kept[candidates[i].family];
    if (results[i].dropped) ++out.dropped[candidates[i].family + ": " + results[i].dropped];
    if (!results[i].problem.empty() && !out.first_problem.count(candidates[i].family))
      out.first_problem[candidates[i].family] = results[i].problem;
    if (out.heavy && results[i].grasp && results[i].grasp->effectors.size() == 1) continue;
    add(results[i]);
  }
  for (auto& r : combos) {
    ++out.kept[r.grasp->family];
    add(r);
  }
  std::size_t total = 0;
  for (const auto& [k, v] : groups) total += v.size();
  const std::size_t cap = static_cast<std::size_t>(std::max(0, options.max_grasps));
  for (const std::string& key : group_order) {
    auto& v = groups[key];
    std::size_t take = v.size();
    if (total > cap)
      take = static_cast<std::size_t>(std::floor(static_cast<double>(v.size()) * cap / total));
    for (std::size_t k = 0; k < take; ++k) {
      const std::size_t i = take == v.size() ? k : k * v.size() / take;
      Grasp g = *v[i]->grasp;
      g.id = static_cast<int>(out.set.grasps.size());
      out.set.grasps.push_back(std::move(g));
      out.quality.push_back(v[i]->quality);
    }
  }
  // Rule text and the reason when nothing held.
  std::ostringstream rule;
  rule << "generated (intent grasps, seed " << options.seed << "): " << sites.size()
       << " chord sites;";
  for (const auto& [family, n] : out.candidates)
    rule << " " << family << " " << (out.kept.count(family) ? out.kept.at(family) : 0) << "/" << n;
  rule << " kept/tried" << (out.heavy ? "; heavy-looking: multi-arm grasps only" : "");
  out.rule = rule.str();
  if (out.set.grasps.empty()) {
    std::ostringstream why;
    if (out.heavy && (grippers.empty() || !left || !right))
      why << "the object looks too large or heavy for one hand (about "
          << std::lround(meshVolume(mesh) * options.density_kg_m3 * 10) / 10.0
          << " kg at " << options.density_kg_m3 << " kg/m^3, smallest extent "
          << (bb.hi - bb.lo).minCoeff() * 1000 << " mm) and no two-hand effectors were given";
    else if (min_chord > kWrapMaxDiameter_m && grippers.empty())
      why << "no part is thin enough to pinch or wrap (thinnest chord " << min_chord * 1000
          << " mm; pinch <= " << kPinchMaxWidth_m * 1000 << " mm, wrap <= "
          << kWrapMaxDiameter_m * 1000 << " mm)";
    else
      why << "no candidate passed the physical check and the quality test (" << candidates.size()
          << " tried)";
    out.reason = why.str();
  }
  for (const auto& n : notes) out.reason += (out.reason.empty() ? "" : "; ") + n;
  return out;
}

}  // namespace intent::planner
