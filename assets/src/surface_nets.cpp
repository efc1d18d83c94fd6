#include "assets/src/surface_nets.hpp"

#include <cmath>
#include <cstdint>
#include <vector>

namespace intent::assets {
namespace {

using Eigen::Vector3d;

// Central-difference gradient of the field.
Vector3d gradient(const DistanceField& f, const Vector3d& p) {
  const double e = 1e-4;
  Vector3d g;
  for (int a = 0; a < 3; ++a) {
    Vector3d d = Vector3d::Zero();
    d[a] = e;
    g[a] = (f(p + d) - f(p - d)) / (2 * e);
  }
  return g;
}

}  // namespace

Mesh polygonise(const DistanceField& field, const GridSpec& grid) {
  const double h = grid.spacing_m;
  const Eigen::Vector3i n =
      (((grid.max_corner - grid.min_corner) / h).array().ceil().cast<int>() + 1);
  const auto index = [&](int i, int j, int k) {
    return (static_cast<std::size_t>(k) * n.y() + j) * n.x() + i;
  };
  const auto point = [&](int i, int j, int k) {
    return Vector3d(grid.min_corner + h * Vector3d(i, j, k));
  };
  // 1. Sample the field at every grid point.
  std::vector<double> value(static_cast<std::size_t>(n.x()) * n.y() * n.z());
  for (int k = 0; k < n.z(); ++k)
    for (int j = 0; j < n.y(); ++j)
      for (int i = 0; i < n.x(); ++i) value[index(i, j, k)] = field(point(i, j, k));

  // 2. One vertex per crossed cell: the mean of its edges' crossings, then projected.
  Mesh mesh;
  std::vector<std::int32_t> cell_vertex(value.size(), -1);
  static const int kCorner[8][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0},
                                    {0, 0, 1}, {1, 0, 1}, {0, 1, 1}, {1, 1, 1}};
  static const int kEdge[12][2] = {{0, 1}, {2, 3}, {4, 5}, {6, 7}, {0, 2}, {1, 3},
                                   {4, 6}, {5, 7}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
  for (int k = 0; k + 1 < n.z(); ++k) {
    for (int j = 0; j + 1 < n.y(); ++j) {
      for (int i = 0; i + 1 < n.x(); ++i) {
        double v[8];
        int inside = 0;
        for (int c = 0; c < 8; ++c) {
          v[c] = value[index(i + kCorner[c][0], j + kCorner[c][1], k + kCorner[c][2])];
          inside += v[c] < 0 ? 1 : 0;
        }
        if (inside == 0 || inside == 8) continue;
        Vector3d sum = Vector3d::Zero();
        int count = 0;
        for (const auto& e : kEdge) {
          const double a = v[e[0]], b = v[e[1]];
          if ((a < 0) == (b < 0)) continue;
          const double t = a / (a - b);
          const Vector3d pa(kCorner[e[0]][0], kCorner[e[0]][1], kCorner[e[0]][2]);
          const Vector3d pb(kCorner[e[1]][0], kCorner[e[1]][1], kCorner[e[1]][2]);
          sum += pa + t * (pb - pa);
          ++count;
        }
        const Vector3d cell_min = point(i, j, k);
        Vector3d p = cell_min + h * sum / count;
        // Project onto the level set (Newton steps along the gradient), staying near the cell.
        for (int it = 0; it < 3; ++it) {
          const Vector3d g = gradient(field, p);
          const double g2 = g.squaredNorm();
          if (g2 < 1e-12) break;
          const Vector3d q = p - field(p) * g / g2;
          const Vector3d lo = cell_min - 0.5 * h * Vector3d::Ones();
          const Vector3d hi = cell_min + 1.5 * h * Vector3d::Ones();
          p = q.cwiseMax(lo).cwiseMin(hi);
        }
        cell_vertex[index(i, j, k)] = static_cast<std::int32_t>(mesh.positions.size());
        mesh.positions.push_back(p);
        const Vector3d g = gradient(field, p);
        mesh.normals.push_back(g.norm() > 1e-12 ? Vector3d(g.normalized()) : Vector3d::UnitZ());
      }
    }
  }

  // 3. One quad per crossed grid edge, joining the four cells around it.
  const auto emitQuad = [&](std::int32_t a, std::int32_t b, std::int32_t c, std::int32_t d) {
    if (a < 0 || b < 0 || c < 0 || d < 0) return;
    const auto A = static_cast<std::uint32_t>(a), B = static_cast<std::uint32_t>(b);
    const auto C = static_cast<std::uint32_t>(c), D = static_cast<std::uint32_t>(d);
    // Split along the shorter diagonal for better-shaped triangles.
    if ((mesh.positions[A] - mesh.positions[C]).squaredNorm() <=
        (mesh.positions[B] - mesh.positions[D]).squaredNorm()) {
      mesh.triangles.push_back({A, B, C});
      mesh.triangles.push_back({A, C, D});
    } else {
      mesh.triangles.push_back({A, B, D});
      mesh.triangles.push_back({B, C, D});
    }
  };
  for (int k = 0; k < n.z(); ++k) {
    for (int j = 0; j < n.y(); ++j) {
      for (int i = 0; i < n.x(); ++i) {
        const int ijk[3] = {i, j, k};
        for (int axis = 0; axis < 3; ++axis) {
          int end[3] = {i, j, k};
          end[axis] += 1;
          if (end[axis] >= n[axis]) continue;
          const double a = value[index(i, j, k)], b = value[index(end[0], end[1], end[2])];
          if ((a < 0) == (b < 0)) continue;
          const int u = (axis + 1) % 3, w = (axis + 2) % 3;
          if (ijk[u] < 1 || ijk[w] < 1 || ijk[u] >= n[u] - 1 || ijk[w] >= n[w] - 1) continue;
          // The four cells around the edge, counter-clockwise about +axis in the (u, w) plane.
          auto cell = [&](int du, int dw) {
            int c[3] = {i, j, k};
            c[u] += du;
            c[w] += dw;
            return cell_vertex[index(c[0], c[1], c[2])];
          };
          const std::int32_t c00 = cell(-1, -1), c10 = cell(0, -1), c11 = cell(0, 0),
                             c01 = cell(-1, 0);
          if (a < 0) {
            emitQuad(c00, c10, c11, c01);  // inside at the start: the surface faces +axis
          } else {
            emitQuad(c01, c11, c10, c00);
          }
        }
      }
    }
  }
  return mesh;
}

}  // namespace intent::assets
