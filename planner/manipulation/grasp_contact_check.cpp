#include "planner/manipulation/grasp_contact_check.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "planner/collision/segment_closest_points.hpp"

namespace intent::planner {
namespace {

using Eigen::Vector3d;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kCapsuleStep = 1e-4;  // axis samples for penetration depth (m)
constexpr double kMeshStep = 5e-4;     // surface samples for mesh penetration depth (m)

struct Box {
  Vector3d lo = Vector3d::Constant(kInf), hi = Vector3d::Constant(-kInf);
  void add(const Vector3d& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  void add(const Box& b) {
    lo = lo.cwiseMin(b.lo);
    hi = hi.cwiseMax(b.hi);
  }
};

// Distance between two boxes (0 when they overlap).
double boxDistance(const Box& a, const Box& b) {
  const Vector3d gap = (a.lo - b.hi).cwiseMax(b.lo - a.hi).cwiseMax(0.0);
  return gap.norm();
}

using Tri = std::array<Vector3d, 3>;

// Closest point of triangle abc to p (Ericson, Real-Time Collision Detection, 5.1.5).
Vector3d closestOnTriangle(const Vector3d& p, const Tri& t) {
  const Vector3d &a = t[0], &b = t[1], &c = t[2];
  const Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + d1 / (d1 - d3) * ab;
  const Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + d2 / (d2 - d6) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
  const double denom = 1.0 / (va + vb + vc);
  return a + ab * vb * denom + ac * vc * denom;
}

// Whether segment pq crosses triangle t (Moller-Trumbore, both sides).
bool segmentHitsTriangle(const Vector3d& p, const Vector3d& q, const Tri& t) {
  const Vector3d dir = q - p, e1 = t[1] - t[0], e2 = t[2] - t[0];
  const Vector3d h = dir.cross(e2);
  const double det = e1.dot(h);
  if (std::abs(det) < 1e-20) return false;
  const double inv = 1.0 / det;
  const Vector3d s = p - t[0];
  const double u = inv * s.dot(h);
  if (u < 0 || u > 1) return false;
  const Vector3d qv = s.cross(e1);
  const double v = inv * dir.dot(qv);
  if (v < 0 || u + v > 1) return false;
  const double w = inv * e2.dot(qv);
  return w >= 0 && w <= 1;
}

// Distance between segment pq and triangle t (0 when it crosses).
double segmentTriangleDistance(const Vector3d& p, const Vector3d& q, const Tri& t) {
  if (segmentHitsTriangle(p, q, t)) return 0.0;
  double d = std::min((p - closestOnTriangle(p, t)).norm(), (q - closestOnTriangle(q, t)).norm());
  for (int k = 0; k < 3; ++k) d = std::min(d, segmentDistance(p, q, t[k], t[(k + 1) % 3]));
  return d;
}

// Distance between two triangles (0 when they intersect).
double triangleTriangleDistance(const Tri& x, const Tri& y) {
  double d = kInf;
  for (int k = 0; k < 3; ++k) {
    const Vector3d &a = x[k], &b = x[(k + 1) % 3];
    const Vector3d &c = y[k], &e = y[(k + 1) % 3];
    if (segmentHitsTriangle(a, b, y) || segmentHitsTriangle(c, e, x)) return 0.0;
    d = std::min(d, (x[k] - closestOnTriangle(x[k], y)).norm());
    d = std::min(d, (y[k] - closestOnTriangle(y[k], x)).norm());
    for (int j = 0; j < 3; ++j) d = std::min(d, segmentDistance(a, b, y[j], y[(j + 1) % 3]));
  }
  return d;
}

}  // namespace

struct ContactObject::Impl {
  struct Node {
    Box box;
    int left = -1, right = -1;  // children (-1 for a leaf)
    int first = 0, count = 0;   // leaf: triangles [first, first + count) of `order`
  };
  TriangleMesh mesh;
  std::vector<Tri> tris;    // in BVH order
  std::vector<Box> boxes;   // per triangle, BVH order
  std::vector<Node> nodes;  // nodes[0] = root

  int build(std::vector<int>& idx, int first, int count, const std::vector<Tri>& all,
            const std::vector<Box>& all_boxes) {
    Node n;
    Box centroids;
    for (int i = first; i < first + count; ++i) {
      n.box.add(all_boxes[static_cast<std::size_t>(idx[static_cast<std::size_t>(i)])]);
      const Tri& t = all[static_cast<std::size_t>(idx[static_cast<std::size_t>(i)])];
      centroids.add((t[0] + t[1] + t[2]) / 3.0);
    }
    const int id = static_cast<int>(nodes.size());
    nodes.push_back(n);
    if (count <= 4) {
      nodes[static_cast<std::size_t>(id)].first = first;
      nodes[static_cast<std::size_t>(id)].count = count;
      return id;
    }
    int axis = 0;
    (centroids.hi - centroids.lo).maxCoeff(&axis);
    const auto begin = idx.begin() + first, mid = begin + count / 2, end = begin + count;
    std::nth_element(begin, mid, end, [&](int a, int b) {
      const Tri& ta = all[static_cast<std::size_t>(a)];
      const Tri& tb = all[static_cast<std::size_t>(b)];
      const double ca = ta[0][axis] + ta[1][axis] + ta[2][axis];
      const double cb = tb[0][axis] + tb[1][axis] + tb[2][axis];
      return ca != cb ? ca < cb : a < b;
    });
    const int l = build(idx, first, count / 2, all, all_boxes);
    const int r = build(idx, first + count / 2, count - count / 2, all, all_boxes);
    nodes[static_cast<std::size_t>(id)].left = l;
    nodes[static_cast<std::size_t>(id)].right = r;
    return id;
  }

  // Smallest value of `exact(tri)` over triangles whose box passes `bound(box) < best`.
  template <typename Bound, typename Exact>
  double minimise(Bound bound, Exact exact, double best) const {
    std::vector<int> stack{0};
    while (!stack.empty()) {
      const Node& n = nodes[static_cast<std::size_t>(stack.back())];
      stack.pop_back();
      if (bound(n.box) >= best) continue;
      if (n.left < 0) {
        for (int i = n.first; i < n.first + n.count; ++i) {
          if (bound(boxes[static_cast<std::size_t>(i)]) >= best) continue;
          best = std::min(best, exact(tris[static_cast<std::size_t>(i)]));
          if (best <= 0.0) return 0.0;
        }
      } else {
        stack.push_back(n.left);
        stack.push_back(n.right);
      }
    }
    return best;
  }
};

ContactObject::ContactObject(const TriangleMesh& mesh) : impl_(std::make_unique<Impl>()) {
  validateMesh(mesh);
  impl_->mesh = mesh;
  std::vector<Tri> all;
  std::vector<Box> all_boxes;
  for (const auto& t : mesh.triangles) {
    Tri tri{mesh.vertices[static_cast<std::size_t>(t[0])],
            mesh.vertices[static_cast<std::size_t>(t[1])],
            mesh.vertices[static_cast<std::size_t>(t[2])]};
    if (((tri[1] - tri[0]).cross(tri[2] - tri[0])).squaredNorm() <= 0.0) continue;  // degenerate
    Box b;
    for (const auto& p : tri) b.add(p);
    all.push_back(tri);
    all_boxes.push_back(b);
  }
  if (all.empty()) throw std::invalid_argument("mesh '" + mesh.name + "' has no area");
  std::vector<int> idx(all.size());
  for (std::size_t i = 0; i < idx.size(); ++i) idx[i] = static_cast<int>(i);
  impl_->build(idx, 0, static_cast<int>(idx.size()), all, all_boxes);
  for (int i : idx) {
    impl_->tris.push_back(all[static_cast<std::size_t>(i)]);
    impl_->boxes.push_back(all_boxes[static_cast<std::size_t>(i)]);
  }
}

ContactObject::~ContactObject() = default;
ContactObject::ContactObject(ContactObject&&) noexcept = default;
ContactObject& ContactObject::operator=(ContactObject&&) noexcept = default;

const TriangleMesh& ContactObject::mesh() const {
  return impl_->mesh;
}

double ContactObject::surfaceDistance(const Vector3d& p) const {
  Box pb;
  pb.add(p);
  return impl_->minimise([&](const Box& b) { return boxDistance(b, pb); },
                         [&](const Tri& t) { return (p - closestOnTriangle(p, t)).norm(); }, kInf);
}

int ContactObject::winding(const Vector3d& p) const {
  // Signed crossings of a ray in a fixed direction that no axis-aligned part lies along:
  // +1 where the ray leaves through an outward-facing triangle, -1 where it enters.
  const Vector3d dir = Vector3d(0.5712, 0.6143, 0.5443).normalized();
  const Vector3d inv = dir.cwiseInverse();
  int w = 0;
  std::vector<int> stack{0};
  while (!stack.empty()) {
    const auto& n = impl_->nodes[static_cast<std::size_t>(stack.back())];
    stack.pop_back();
    // Slab test of the ray against the node's box.
    const Vector3d t0 = (n.box.lo - p).cwiseProduct(inv), t1 = (n.box.hi - p).cwiseProduct(inv);
    const double t_enter = t0.cwiseMin(t1).maxCoeff(), t_exit = t0.cwiseMax(t1).minCoeff();
    if (t_exit < std::max(t_enter, 0.0)) continue;
    if (n.left >= 0) {
      stack.push_back(n.left);
      stack.push_back(n.right);
      continue;
    }
    for (int i = n.first; i < n.first + n.count; ++i) {
      const Tri& t = impl_->tris[static_cast<std::size_t>(i)];
      const Vector3d e1 = t[1] - t[0], e2 = t[2] - t[0], h = dir.cross(e2);
      const double det = e1.dot(h);
      if (std::abs(det) < 1e-20) continue;
      const Vector3d s = p - t[0];
      const double u = s.dot(h) / det;
      if (u < 0 || u > 1) continue;
      const Vector3d q = s.cross(e1);
      const double v = dir.dot(q) / det;
      if (v < 0 || u + v > 1) continue;
      if (e2.dot(q) / det <= 0) continue;
      w += e1.cross(e2).dot(dir) > 0 ? 1 : -1;
    }
  }
  return w;
}

double ContactObject::signedDistance(const Vector3d& p) const {
  const double d = surfaceDistance(p);
  return winding(p) > 0 ? -d : d;
}

double ContactObject::capsuleSignedDistance(const Capsule& c, double cutoff_m) const {
  Box sb;
  sb.add(c.a);
  sb.add(c.b);
  const double d = impl_->minimise(
      [&](const Box& b) { return boxDistance(b, sb); },
      [&](const Tri& t) { return segmentTriangleDistance(c.a, c.b, t); }, cutoff_m + c.radius_m);
  if (d > 0.0 && winding(c.a) <= 0) return d - c.radius_m;  // the axis is outside: exact
  // The axis crosses or lies inside the object: sample its signed distance (1-Lipschitz, so a
  // step h errs by at most h / 2).
  const int n = 1 + static_cast<int>(std::ceil((c.b - c.a).norm() / kCapsuleStep));
  double best = 0.0;
  for (int i = 0; i <= n; ++i) {
    const Vector3d p = c.a + (c.b - c.a) * (static_cast<double>(i) / n);
    best = std::min(best, signedDistance(p));
  }
  return best - c.radius_m;
}

double ContactObject::meshDistance(const ContactObject& other, const Eigen::Isometry3d& x,
                                   double cutoff_m) const {
  double best = cutoff_m;
  for (const Tri& t : other.impl_->tris) {
    const Tri moved{x * t[0], x * t[1], x * t[2]};
    Box tb;
    for (const auto& p : moved) tb.add(p);
    best = impl_->minimise([&](const Box& b) { return boxDistance(b, tb); },
                           [&](const Tri& u) { return triangleTriangleDistance(moved, u); }, best);
    if (best <= 0.0) return 0.0;
  }
  return best;
}

double ContactObject::meshSignedDistance(const ContactObject& link, const Eigen::Isometry3d& x,
                                         double cutoff_m, double depth_cap_m) const {
  const double d = meshDistance(link, x, cutoff_m);
  if (d > 0.0 && winding(x * link.impl_->tris[0][0]) <= 0 &&
      link.winding(x.inverse() * impl_->tris[0][0]) <= 0)
    return d;  // apart, neither inside the other: exact
  // Intersecting (or one inside the other): the deepest sample of either surface inside the
  // other. Each triangle is split in four, recursively, where it crosses the other surface or
  // lies inside it, down to edges under kMeshStep; the corners of the pieces are the samples.
  double depth = 0.0;
  auto sampleInto = [&](const std::vector<Tri>& tris, const Eigen::Isometry3d& to,
                        const ContactObject& into) {
    const Box into_box = into.impl_->nodes[0].box;
    std::vector<Tri> stack;
    for (const Tri& t0 : tris) {
      stack.push_back({to * t0[0], to * t0[1], to * t0[2]});
      while (!stack.empty() && depth <= depth_cap_m) {
        const Tri t = stack.back();
        stack.pop_back();
        Box tb;
        for (const auto& p : t) tb.add(p);
        if (boxDistance(tb, into_box) > 0.0) continue;
        const double gap = into.impl_->minimise(
            [&](const Box& b) { return boxDistance(b, tb); },
            [&](const Tri& u) { return triangleTriangleDistance(t, u); }, kInf);
        const bool inside = into.winding(t[0]) > 0;
        if (gap > 0.0 && !inside) continue;  // wholly outside
        for (const auto& p : t)
          if (into.winding(p) > 0) depth = std::max(depth, into.surfaceDistance(p));
        const double edge =
            std::max({(t[1] - t[0]).norm(), (t[2] - t[1]).norm(), (t[0] - t[2]).norm()});
        if (edge <= kMeshStep) {
          const Vector3d c = (t[0] + t[1] + t[2]) / 3.0;
          if (into.winding(c) > 0) depth = std::max(depth, into.surfaceDistance(c));
          continue;
        }
        const Vector3d m01 = 0.5 * (t[0] + t[1]), m12 = 0.5 * (t[1] + t[2]),
                       m20 = 0.5 * (t[2] + t[0]);
        stack.push_back({t[0], m01, m20});
        stack.push_back({m01, t[1], m12});
        stack.push_back({m20, m12, t[2]});
        stack.push_back({m01, m12, m20});
      }
      stack.clear();
      if (depth > depth_cap_m) return;
    }
  };
  sampleInto(link.impl_->tris, x, *this);
  if (depth <= depth_cap_m) sampleInto(impl_->tris, x.inverse(), link);
  return -depth;
}

double capsuleDistance(const Capsule& first, const Capsule& second) {
  return segmentDistance(first.a, first.b, second.a, second.b) - first.radius_m -
         second.radius_m;
}

GraspContactReport checkGraspContacts(const ContactObject& object,
                                      const std::vector<GraspBody>& bodies,
                                      const std::vector<std::pair<int, int>>& opposing_pads) {
  GraspContactReport report;
  std::vector<std::unique_ptr<ContactObject>> meshes(bodies.size());
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    const GraspBody& b = bodies[i];
    BodyContact c{b.name, b.is_pad, kInf};
    for (const Capsule& cap : b.capsules)
      c.signed_distance_m = std::min(c.signed_distance_m, object.capsuleSignedDistance(cap));
    if (!b.mesh.triangles.empty()) {
      meshes[i] = std::make_unique<ContactObject>(b.mesh);
      c.signed_distance_m =
          std::min(c.signed_distance_m, object.meshSignedDistance(*meshes[i], b.object_from_mesh));
    }
    report.bodies.push_back(c);
  }
  for (const auto& [i, j] : opposing_pads) {
    const GraspBody& a = bodies.at(static_cast<std::size_t>(i));
    const GraspBody& b = bodies.at(static_cast<std::size_t>(j));
    double d = kInf;
    for (const Capsule& x : a.capsules)
      for (const Capsule& y : b.capsules) d = std::min(d, capsuleDistance(x, y));
    if (meshes[static_cast<std::size_t>(i)] && meshes[static_cast<std::size_t>(j)])
      d = std::min(d, meshes[static_cast<std::size_t>(i)]->meshDistance(
                          *meshes[static_cast<std::size_t>(j)],
                          a.object_from_mesh.inverse() * b.object_from_mesh, 1.0));
    report.pairs.push_back({a.name, b.name, d});
  }
  return report;
}

GraspContactVerdict judgeGraspContacts(const GraspContactReport& report, double tolerance_m) {
  GraspContactVerdict v;
  auto mm = [](double m) {
    const double r = std::round(m * 1e4) / 10.0;
    std::string s = std::to_string(r);
    return s.substr(0, s.find('.') + 2) + " mm";
  };
  for (const BodyContact& b : report.bodies) {
    if (b.is_pad && b.signed_distance_m > tolerance_m)
      v.problems.push_back(b.name + ": pad " + mm(b.signed_distance_m) + " from the surface");
    else if (b.signed_distance_m < -tolerance_m)
      v.problems.push_back(b.name + (b.is_pad ? ": pad" : ":") + " penetrates " +
                           mm(-b.signed_distance_m));
  }
  for (const PadPairContact& p : report.pairs)
    if (p.distance_m <= 0.0)
      v.problems.push_back(p.first + " and " + p.second + ": opposing pads overlap by " +
                           mm(-p.distance_m));
  v.ok = v.problems.empty();
  return v;
}

}  // namespace intent::planner
