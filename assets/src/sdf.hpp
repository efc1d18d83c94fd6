#pragma once
// Signed distance primitives (capped cones, ellipsoids, rounded boxes) and the smooth union of
// them that the human's body and hand surfaces are polygonised from (surface_nets.hpp). Each
// primitive names the bone that owns the surface near it and its material. Pure functions.

#include <Eigen/Core>
#include <algorithm>
#include <map>
#include <string>
#include <vector>

namespace intent::assets {

enum class PrimKind { kCone, kEllipsoid, kRoundBox };
struct Prim {
  PrimKind kind = PrimKind::kCone;
  Eigen::Vector3d a = Eigen::Vector3d::Zero(),
                  b = Eigen::Vector3d::Zero();      // cone ends / centre (a)
  double ra = 0, rb = 0;                            // cone radii
  Eigen::Vector3d radii = Eigen::Vector3d::Ones();  // ellipsoid radii / box half extents
  double round = 0;                                 // box rounding
  std::string bone, material;
  double blend = 0.02;  // smooth-union radius with what precedes
};

// Signed distance from x to the primitive (negative inside).
double primDistance(const Prim& p, const Eigen::Vector3d& x);
// Polynomial smooth minimum with radius k (k <= 0: the plain minimum).
double smoothMin(double a, double b, double k);

// A capped cone from a (radius ra) to b (radius rb).
Prim cone(Eigen::Vector3d a, Eigen::Vector3d b, double ra, double rb, std::string bone,
          std::string mat, double blend = 0.02);
// An ellipsoid at c with radii r.
Prim ellipsoid(Eigen::Vector3d c, Eigen::Vector3d r, std::string bone, std::string mat,
               double blend = 0.03);
// A box at c with half extents `half`, edges rounded by `round`.
Prim roundBox(Eigen::Vector3d c, Eigen::Vector3d half, double round, std::string bone,
              std::string mat, double blend = 0.02);

// A surface built from primitives: the body is one smooth union (with hard unions where
// blend = 0); each hand groups its fingers so that neighbouring fingers never fuse.
struct Shape {
  std::vector<Prim> prims;                 // evaluated in order with smooth unions
  std::vector<std::vector<Prim>> fingers;  // hand only: each finger a chain, hard-min between
  double finger_blend = 0.0;               // smooth union of the fingers with `prims`

  double operator()(const Eigen::Vector3d& x) const {
    double d = 1e9;
    for (const Prim& p : prims) d = smoothMin(d, primDistance(p, x), p.blend);
    double f = 1e9;
    for (const auto& chain : fingers) {
      double c = 1e9;
      for (const Prim& p : chain) c = smoothMin(c, primDistance(p, x), p.blend);
      f = std::min(f, c);
    }
    return fingers.empty() ? d : smoothMin(d, f, finger_blend);
  }
  // Distance from x to the nearest primitive of each material (1e9 where none).
  std::map<std::string, double> materialDistances(const Eigen::Vector3d& x) const {
    std::map<std::string, double> out;
    auto consider = [&](const Prim& p) {
      const double d = primDistance(p, x);
      auto [it, inserted] = out.emplace(p.material, d);
      if (!inserted) it->second = std::min(it->second, d);
    };
    for (const Prim& p : prims) consider(p);
    for (const auto& chain : fingers)
      for (const Prim& p : chain) consider(p);
    return out;
  }
  // The primitive nearest to x (owner bone and material of a surface point).
  const Prim& nearest(const Eigen::Vector3d& x) const {
    const Prim* best = nullptr;
    double best_d = 1e18;
    auto consider = [&](const Prim& p) {
      const double d = primDistance(p, x);
      if (d < best_d) {
        best_d = d;
        best = &p;
      }
    };
    for (const Prim& p : prims) consider(p);
    for (const auto& chain : fingers)
      for (const Prim& p : chain) consider(p);
    return *best;
  }
};

}  // namespace intent::assets
