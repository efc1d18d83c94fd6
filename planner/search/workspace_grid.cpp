#include "planner/search/workspace_grid.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace intent::planner {
namespace {

// Projection interval test of the triangle and box on one axis.
bool separatedOn(const Eigen::Vector3d& axis, const Eigen::Vector3d& v0, const Eigen::Vector3d& v1,
                 const Eigen::Vector3d& v2, const Eigen::Vector3d& half) {
  if (axis.squaredNorm() < 1e-24) return false;  // degenerate axis separates nothing
  const double p0 = axis.dot(v0), p1 = axis.dot(v1), p2 = axis.dot(v2);
  const double r =
      half.x() * std::abs(axis.x()) + half.y() * std::abs(axis.y()) + half.z() * std::abs(axis.z());
  return std::min({p0, p1, p2}) > r || std::max({p0, p1, p2}) < -r;
}

}  // namespace

bool triangleIntersectsBox(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                           const Eigen::Vector3d& c, const Eigen::Vector3d& center,
                           const Eigen::Vector3d& half) {
  const Eigen::Vector3d v0 = a - center, v1 = b - center, v2 = c - center;
  const Eigen::Vector3d edges[3] = {v1 - v0, v2 - v1, v0 - v2};
  // 9 edge x box-axis cross products, the 3 box axes, the triangle normal.
  for (int i = 0; i < 3; ++i) {
    for (int k = 0; k < 3; ++k) {
      if (separatedOn(Eigen::Vector3d::Unit(i).cross(edges[k]), v0, v1, v2, half)) return false;
    }
  }
  for (int i = 0; i < 3; ++i) {
    if (separatedOn(Eigen::Vector3d::Unit(i), v0, v1, v2, half)) return false;
  }
  return !separatedOn(edges[0].cross(edges[1]), v0, v1, v2, half);
}

WorkspaceGrid::WorkspaceGrid(const Eigen::Vector3d& origin, double cell_m, const Cell& size)
    : origin_(origin), cell_m_(cell_m), size_(size) {
  if (!(cell_m > 0) || size[0] <= 0 || size[1] <= 0 || size[2] <= 0) {
    throw std::invalid_argument("WorkspaceGrid: need cell_m > 0 and a positive size");
  }
  occupied_.assign(static_cast<std::size_t>(cellCount()), 0);
}

WorkspaceGrid WorkspaceGrid::fromWorld(const CollisionWorld& world, const WorldState& state,
                                       const Eigen::Vector3d& lower, const Eigen::Vector3d& upper,
                                       double cell_m) {
  Cell size;
  for (int k = 0; k < 3; ++k) {
    size[k] = std::max(1, static_cast<int>(std::ceil((upper[k] - lower[k]) / cell_m - 1e-9)));
  }
  WorkspaceGrid grid(lower, cell_m, size);
  std::vector<Eigen::Isometry3d> link_poses;
  for (int a = 0; a < world.armCount(); ++a) {
    const ArmModel& arm = world.arm(a);
    arm.tree->forwardKinematics(state.arm_q.at(a), link_poses, arm.world_from_root);
    for (std::size_t k = 0; k < arm.bodies.size(); ++k) {
      const BodyId id = arm.bodies[k];
      // The effector links holding the object (allowed to touch it) move with it: they are no
      // obstacle to its own path.
      if (world.objectBody() >= 0 && state.allowed.allows(world.objectBody(), id)) continue;
      const Eigen::Isometry3d pose = link_poses[world.body(id).link] * arm.link_from_body[k];
      for (const auto& t : world.mesh(id).triangles) {
        const auto& v = world.mesh(id).vertices;
        grid.addTriangle(pose * v[t[0]], pose * v[t[1]], pose * v[t[2]]);
      }
    }
  }
  for (BodyId id = 0; id < world.bodyCount(); ++id) {
    if (world.body(id).kind != BodyKind::kStatic) continue;
    const Eigen::Isometry3d& pose = world.staticPose(id);
    const auto& v = world.mesh(id).vertices;
    for (const auto& t : world.mesh(id).triangles) {
      grid.addTriangle(pose * v[t[0]], pose * v[t[1]], pose * v[t[2]]);
    }
  }
  grid.fillEnclosed();
  return grid;
}

int WorkspaceGrid::fillEnclosed() {
  // Breadth-first from every free boundary cell; what it never reaches is sealed in.
  std::vector<std::uint8_t> reached(occupied_.size(), 0);
  std::vector<int> queue;
  auto visit = [&](const Cell& c) {
    const int i = index(c);
    if (occupied_[i] || reached[i]) return;
    reached[i] = 1;
    queue.push_back(i);
  };
  for (int z = 0; z < size_[2]; ++z)
    for (int y = 0; y < size_[1]; ++y)
      for (int x = 0; x < size_[0]; ++x)
        if (x == 0 || y == 0 || z == 0 || x == size_[0] - 1 || y == size_[1] - 1 ||
            z == size_[2] - 1)
          visit({x, y, z});
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const Cell c = cellOf(queue[head]);
    for (int k = 0; k < 3; ++k)
      for (int d : {-1, 1}) {
        Cell n = c;
        n[k] += d;
        if (inside(n)) visit(n);
      }
  }
  int filled = 0;
  for (std::size_t i = 0; i < occupied_.size(); ++i)
    if (!occupied_[i] && !reached[i]) {
      occupied_[i] = 1;
      ++filled;
    }
  return filled;
}

void WorkspaceGrid::addTriangle(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                const Eigen::Vector3d& c) {
  const Eigen::Vector3d lo = a.cwiseMin(b).cwiseMin(c), hi = a.cwiseMax(b).cwiseMax(c);
  Cell first = cellAt(lo), last = cellAt(hi);
  for (int k = 0; k < 3; ++k) {
    first[k] = std::max(first[k], 0);
    last[k] = std::min(last[k], size_[k] - 1);
    if (first[k] > last[k]) return;  // entirely outside
  }
  const Eigen::Vector3d half = Eigen::Vector3d::Constant(0.5 * cell_m_);
  for (int z = first[2]; z <= last[2]; ++z) {
    for (int y = first[1]; y <= last[1]; ++y) {
      for (int x = first[0]; x <= last[0]; ++x) {
        const Cell cell{x, y, z};
        std::uint8_t& flag = occupied_[index(cell)];
        if (!flag && triangleIntersectsBox(a, b, c, center(cell), half)) flag = 1;
      }
    }
  }
}

void WorkspaceGrid::setOccupied(const Cell& cell, bool occupied) {
  if (inside(cell)) occupied_[index(cell)] = occupied ? 1 : 0;
}

Cell WorkspaceGrid::cellAt(const Eigen::Vector3d& p) const {
  const Eigen::Vector3d f = (p - origin_) / cell_m_;
  return {static_cast<int>(std::floor(f.x())), static_cast<int>(std::floor(f.y())),
          static_cast<int>(std::floor(f.z()))};
}

Eigen::Vector3d WorkspaceGrid::center(const Cell& c) const {
  return origin_ + cell_m_ * Eigen::Vector3d(c[0] + 0.5, c[1] + 0.5, c[2] + 0.5);
}

int WorkspaceGrid::occupiedCount() const {
  return static_cast<int>(std::count(occupied_.begin(), occupied_.end(), 1));
}

}  // namespace intent::planner
