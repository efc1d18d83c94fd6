#include "planner/manipulation/grasp_effector.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace intent::planner {
namespace {

using Eigen::Isometry3d;
using Eigen::Vector3d;
constexpr double kFar = std::numeric_limits<double>::infinity();
constexpr double kMinAdvance_m = 5e-4;  // closeByAdvancement's smallest step (point travel)

double linkDistance(const ContactObject& object, const EffectorLink& link,
                    const Isometry3d& object_from_link) {
  // Only distances near contact matter to the searches: exact below kCutoff_m, and a
  // penetration is measured no deeper than kDepthCap_m (it only has to be seen as negative).
  constexpr double kCutoff_m = 0.05, kDepthCap_m = 5e-4;
  double d = kFar;
  for (const Capsule& c : link.capsules)
    d = std::min(d, object.capsuleSignedDistance(
                        {object_from_link * c.a, object_from_link * c.b, c.radius_m}, kCutoff_m));
  if (link.mesh)
    d = std::min(d,
                 object.meshSignedDistance(*link.mesh, object_from_link, kCutoff_m, kDepthCap_m));
  return d;
}

// Like linkDistance, but a penetration reads as -kContactResolution_m without measuring its
// depth: a mesh's depth is sampled over its surface (thousands of insideness tests), while the
// searches need only the sign. Positive distances are the same exact values.
double linkClearance(const ContactObject& object, const EffectorLink& link,
                     const Isometry3d& object_from_link) {
  constexpr double kCutoff_m = 0.05;
  double d = kFar;
  for (const Capsule& c : link.capsules) {
    const Vector3d a = object_from_link * c.a, b = object_from_link * c.b;
    // An end or the middle inside the object: penetrating, without sampling the axis for its
    // depth.
    if (object.winding(b) > 0 || object.winding(a) > 0 || object.winding(0.5 * (a + b)) > 0)
      return -kContactResolution_m;
    d = std::min(d, object.capsuleSignedDistance({a, b, c.radius_m}, kCutoff_m));
  }
  if (link.mesh && d > 0) {
    // Mesh-mesh distances are exact below 1 cm only (1 cm is returned for anything farther: a
    // lower bound, so the advancing steps stay safe, and the BVH pairs to visit stay few).
    const double gap = object.meshDistance(*link.mesh, object_from_link, 0.01);
    const auto& lv = link.mesh->mesh().vertices;
    const auto& ov = object.mesh().vertices;
    const bool inside = gap > 0 && ((!lv.empty() && object.winding(object_from_link * lv[0]) > 0) ||
                                    (!ov.empty() && link.mesh->winding(object_from_link.inverse() * ov[0]) > 0));
    d = std::min(d, gap > 0 && !inside ? gap : -kContactResolution_m);
  }
  return std::min(d, d < 0 ? -kContactResolution_m : d);
}

}  // namespace

double linksClearance(const ContactObject& object, const EffectorModel& model,
                      const EffectorPosture& posture, const Isometry3d& object_from_effector,
                      const std::vector<int>& links) {
  const auto world = poseEffector(model, posture, object_from_effector);
  double d = kFar;
  for (int i : links)
    d = std::min(d, linkClearance(object, model.links.at(static_cast<std::size_t>(i)),
                                  world[static_cast<std::size_t>(i)]));
  return d;
}

int EffectorModel::find(const std::string& link) const {
  for (std::size_t i = 0; i < links.size(); ++i)
    if (links[i].name == link) return static_cast<int>(i);
  return -1;
}

std::pair<double, double> EffectorModel::limits(const std::string& key) const {
  for (const EffectorLink& l : links)
    for (const EffectorDof& d : l.dofs)
      if (d.key == key) return {d.min_rad, d.max_rad};
  throw std::out_of_range("effector " + name + " has no DOF '" + key + "'");
}

std::vector<int> EffectorModel::movedBy(const std::string& key) const {
  std::vector<bool> moved(links.size(), false);
  std::vector<int> out;
  for (std::size_t i = 0; i < links.size(); ++i) {
    const EffectorLink& l = links[i];
    bool has = false;
    for (const EffectorDof& d : l.dofs) has = has || d.key == key;
    moved[i] = has || (l.parent >= 0 && moved[static_cast<std::size_t>(l.parent)]);
    if (moved[i]) out.push_back(static_cast<int>(i));
  }
  return out;
}

std::vector<Isometry3d> poseEffector(const EffectorModel& model, const EffectorPosture& posture,
                                     const Isometry3d& object_from_effector) {
  std::vector<Isometry3d> local(model.links.size());
  for (std::size_t i = 0; i < model.links.size(); ++i) {
    const EffectorLink& l = model.links[i];
    Isometry3d x = l.parent_from_link;
    for (const EffectorDof& d : l.dofs) {
      const auto it = posture.find(d.key);
      if (it == posture.end()) continue;
      if (d.prismatic)
        x.translate(it->second * d.axis);
      else
        x.rotate(Eigen::AngleAxisd(it->second, d.axis));
    }
    local[i] = l.parent < 0 ? x : local[static_cast<std::size_t>(l.parent)] * x;
  }
  const Isometry3d object_from_root = object_from_effector * model.root_from_effector.inverse();
  for (Isometry3d& x : local) x = object_from_root * x;
  return local;
}

std::vector<GraspBody> effectorBodies(const EffectorModel& model, const EffectorPosture& posture,
                                      const Isometry3d& object_from_effector,
                                      const std::set<std::string>& pads,
                                      std::vector<int>* link_of_body) {
  const auto world = poseEffector(model, posture, object_from_effector);
  std::vector<GraspBody> out;
  if (link_of_body) link_of_body->clear();
  for (std::size_t i = 0; i < model.links.size(); ++i) {
    const EffectorLink& l = model.links[i];
    if (l.capsules.empty() && !l.mesh) continue;
    GraspBody b;
    b.name = l.name;
    b.is_pad = pads.count(l.name) > 0;
    for (const Capsule& c : l.capsules)
      b.capsules.push_back({world[i] * c.a, world[i] * c.b, c.radius_m});
    if (l.mesh) {
      b.mesh = l.mesh->mesh();
      b.object_from_mesh = world[i];
    }
    out.push_back(std::move(b));
    if (link_of_body) link_of_body->push_back(static_cast<int>(i));
  }
  return out;
}

double linksSignedDistance(const ContactObject& object, const EffectorModel& model,
                           const EffectorPosture& posture, const Isometry3d& object_from_effector,
                           const std::vector<int>& links) {
  const auto world = poseEffector(model, posture, object_from_effector);
  double d = kFar;
  for (int i : links)
    d = std::min(d, linkDistance(object, model.links.at(static_cast<std::size_t>(i)),
                                 world[static_cast<std::size_t>(i)]));
  return d;
}

double pushUntilContact(const ContactObject& object, const EffectorModel& model,
                        const EffectorPosture& posture, const Isometry3d& object_from_effector,
                        const Vector3d& direction, double max_travel_m,
                        const std::vector<int>& links) {
  auto at = [&](double s) {
    Isometry3d x = object_from_effector;
    x.pretranslate(s * direction);
    return linksSignedDistance(object, model, posture, x, links);
  };
  double lo = 0.0;
  double d = at(lo);
  if (d < 0) return -1.0;
  // Conservative advancement: a rigid translation by less than the distance cannot penetrate.
  while (d > kContactResolution_m) {
    lo += std::min(d, 0.05);  // distances past the 5 cm cutoff are lower bounds only
    if (lo > max_travel_m) return -1.0;
    d = at(lo);
    if (d < 0) break;  // numerical guard: step back by bisection
  }
  if (d >= 0) return lo;
  double a = lo - 2 * kContactResolution_m, b = lo;
  while (b - a > 0.1 * kContactResolution_m) {
    const double m = 0.5 * (a + b);
    (at(m) >= 0 ? a : b) = m;
  }
  return a;
}

bool closeUntilContact(const ContactObject& object, const EffectorModel& model,
                       EffectorPosture& posture, const Isometry3d& object_from_effector,
                       const std::string& key, double target, double step_rad) {
  const std::vector<int> moved = model.movedBy(key);
  auto distanceAt = [&](double q) {
    EffectorPosture p = posture;
    p[key] = q;
    return linksSignedDistance(object, model, p, object_from_effector, moved);
  };
  const double start = posture.count(key) ? posture.at(key) : 0.0;
  const double sign = target >= start ? 1.0 : -1.0;
  double a = start;
  if (distanceAt(a) <= kContactResolution_m) {
    posture[key] = a;  // already touching (or inside): it cannot close further
    return true;
  }
  while (sign * (target - a) > 0) {
    const double b = sign * (target - a) > step_rad ? a + sign * step_rad : target;
    if (distanceAt(b) > kContactResolution_m) {
      a = b;
      continue;
    }
    // Contact between a (clear) and b: bisect on the angle until a value lies within the
    // resolution above touching.
    double clear = a, hit = b;
    for (int it = 0; it < 60; ++it) {
      const double m = 0.5 * (clear + hit);
      const double d = distanceAt(m);
      if (d >= 0 && d <= kContactResolution_m) {
        clear = m;
        break;
      }
      (d > kContactResolution_m ? clear : hit) = m;
    }
    posture[key] = clear;
    return true;
  }
  posture[key] = target;
  return false;
}

bool closeByAdvancement(const ContactObject& object, const EffectorModel& model,
                        EffectorPosture& posture, const Isometry3d& object_from_effector,
                        const std::string& key, double target) {
  const std::vector<int> moved = model.movedBy(key);
  auto distanceAt = [&](double q) {
    EffectorPosture p = posture;
    p[key] = q;
    return linksClearance(object, model, p, object_from_effector, moved);
  };
  // How far a point of the moved geometry travels per unit of the DOF: 1 for a slide; for a
  // rotation at most its distance from the joint's origin (on the axis), which the rotation
  // does not change. The bound is taken over capsule ends plus radius and mesh vertices.
  double reach = 1.0;
  bool prismatic = false;
  for (int i : moved)
    for (const EffectorDof& d : model.links[static_cast<std::size_t>(i)].dofs)
      if (d.key == key) prismatic = d.prismatic;
  if (!prismatic) {
    const auto world = poseEffector(model, posture, object_from_effector);
    int owner = moved.empty() ? 0 : moved.front();  // the link that has the DOF (first in order)
    const Vector3d origin = world[static_cast<std::size_t>(owner)].translation();
    reach = 1e-3;
    for (int i : moved) {
      const EffectorLink& l = model.links[static_cast<std::size_t>(i)];
      const Isometry3d& x = world[static_cast<std::size_t>(i)];
      for (const Capsule& c : l.capsules)
        reach = std::max({reach, (x * c.a - origin).norm() + c.radius_m,
                          (x * c.b - origin).norm() + c.radius_m});
      if (l.mesh)
        for (const Vector3d& v : l.mesh->mesh().vertices)
          reach = std::max(reach, (x * v - origin).norm());
    }
  }
  const double start = posture.count(key) ? posture.at(key) : 0.0;
  const double sign = target >= start ? 1.0 : -1.0;
  double a = start;
  double d = distanceAt(a);
  if (d <= kContactResolution_m) {
    posture[key] = a;  // already touching (or inside): it cannot close further
    return true;
  }
  for (int iteration = 0; iteration < 10000; ++iteration) {
    if (sign * (target - a) <= 0) break;
    // At most the distance (capped where distances are exact), at least kMinAdvance_m of
    // travel: a smaller gap (sliding past a face) would crawl, and a step of 0.5 mm cannot pass
    // through a part together with a pad, both thicker than that; a step that lands inside is
    // bisected back.
    const double step = std::max(std::min(d, 0.05), kMinAdvance_m) / reach;
    const double b = sign * (target - a) > step ? a + sign * step : target;
    const double db = distanceAt(b);
    if (db > kContactResolution_m) {
      a = b;
      d = db;
      continue;
    }
    if (db >= 0) {
      posture[key] = b;
      return true;
    }
    double clear = a, hit = b;  // bisection on the DOF between clear and penetrating
    for (int it = 0; it < 60; ++it) {
      const double m = 0.5 * (clear + hit);
      const double dm = distanceAt(m);
      if (dm >= 0 && dm <= kContactResolution_m) {
        clear = m;
        break;
      }
      (dm > kContactResolution_m ? clear : hit) = m;
    }
    posture[key] = clear;
    return true;
  }
  posture[key] = target;
  return false;
}

}  // namespace intent::planner
