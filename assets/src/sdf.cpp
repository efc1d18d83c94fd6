#include "assets/src/sdf.hpp"

#include <cmath>

namespace intent::assets {

using Eigen::Vector3d;

double primDistance(const Prim& p, const Vector3d& x) {
  switch (p.kind) {
    case PrimKind::kCone: {
      const Vector3d ab = p.b - p.a;
      const double t = std::clamp((x - p.a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
      return (x - (p.a + t * ab)).norm() - (p.ra + t * (p.rb - p.ra));
    }
    case PrimKind::kEllipsoid: {
      const Vector3d q = x - p.a;
      const double k0 = q.cwiseQuotient(p.radii).norm();
      const double k1 = q.cwiseQuotient(p.radii.cwiseProduct(p.radii)).norm();
      if (k1 < 1e-12) return -p.radii.minCoeff();
      return k0 * (k0 - 1.0) / k1;
    }
    case PrimKind::kRoundBox: {
      const Vector3d q = (x - p.a).cwiseAbs() - (p.radii - Vector3d::Constant(p.round));
      return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0) - p.round;
    }
  }
  return 1e9;
}

double smoothMin(double a, double b, double k) {
  if (k <= 0) return std::min(a, b);
  const double h = std::max(k - std::abs(a - b), 0.0) / k;
  return std::min(a, b) - h * h * k * 0.25;
}

Prim cone(Vector3d a, Vector3d b, double ra, double rb, std::string bone, std::string mat,
          double blend) {
  Prim p;
  p.kind = PrimKind::kCone;
  p.a = a;
  p.b = b;
  p.ra = ra;
  p.rb = rb;
  p.bone = std::move(bone);
  p.material = std::move(mat);
  p.blend = blend;
  return p;
}
Prim ellipsoid(Vector3d c, Vector3d r, std::string bone, std::string mat, double blend) {
  Prim p;
  p.kind = PrimKind::kEllipsoid;
  p.a = c;
  p.radii = r;
  p.bone = std::move(bone);
  p.material = std::move(mat);
  p.blend = blend;
  return p;
}
Prim roundBox(Vector3d c, Vector3d half, double round, std::string bone, std::string mat,
              double blend) {
  Prim p;
  p.kind = PrimKind::kRoundBox;
  p.a = c;
  p.radii = half;
  p.round = round;
  p.bone = std::move(bone);
  p.material = std::move(mat);
  p.blend = blend;
  return p;
}

}  // namespace intent::assets
