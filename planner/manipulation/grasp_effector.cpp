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

}  // namespace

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
      if (it != posture.end()) x.rotate(Eigen::AngleAxisd(it->second, d.axis));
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

}  // namespace intent::planner
