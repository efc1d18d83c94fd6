#pragma once
// A 3-D occupancy grid over the workspace (Latombe, Robot Motion Planning ch. 7; Koga et al. 1994
// §3.2 plans the object over such a grid): cells are cubes of side cell_m; a cell is occupied when
// an obstacle triangle meets it (exact triangle/box overlap test), so closed surfaces are
// watertight for 6-connected wavefronts. The outside of the grid counts as an obstacle.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <vector>

#include "planner/collision/collision_world.hpp"
#include "planner/collision/world_state.hpp"

namespace intent::planner {

// Integer cell coordinates (ix, iy, iz).
using Cell = std::array<int, 3>;

// An axis-aligned voxel grid. A value type; immutable once built. Thread-safe for reading.
class WorkspaceGrid {
 public:
  // An all-free grid of `size` cells with its minimum corner at `origin` (m).
  WorkspaceGrid(const Eigen::Vector3d& origin, double cell_m, const Cell& size);

  // Grid covering [lower, upper] at cell_m, with every body of `world` except the object
  // occupying cells (their surfaces, then the cells they enclose: fillEnclosed) (static bodies at their poses, arm links at `state`). Arm links the object
  // may touch at `state` (the contact links of the effectors holding it) are left out: they
  // carry the object and never block its path. Static bodies it may touch (its support) stay:
  // touching is allowed, passing through is not.
  static WorkspaceGrid fromWorld(const CollisionWorld& world, const WorldState& state,
                                 const Eigen::Vector3d& lower, const Eigen::Vector3d& upper,
                                 double cell_m);

  // Marks every cell a triangle (world coordinates) touches as occupied.
  void addTriangle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c);
  // Marks every free cell that no 6-connected path of free cells joins to the grid's boundary
  // as occupied: the inside of a closed body (a capsule's interior, a box's hollow). Surface
  // voxelization leaves those cells free, and a goal point inside a body (worn glasses in the
  // head's capsule) would otherwise seed its navigation function in a sealed pocket.
  // fromWorld calls it. Returns the number of cells filled.
  int fillEnclosed();
  // Marks one cell occupied (ignored outside the grid).
  void setOccupied(const Cell& cell, bool occupied = true);

  // Cells per axis.
  const Cell& size() const { return size_; }
  // Total number of cells.
  int cellCount() const { return size_[0] * size_[1] * size_[2]; }
  // Cube side (m).
  double cellSize() const { return cell_m_; }
  // Minimum corner (m).
  const Eigen::Vector3d& origin() const { return origin_; }
  // True when the cell lies inside the grid.
  bool inside(const Cell& c) const {
    return c[0] >= 0 && c[1] >= 0 && c[2] >= 0 && c[0] < size_[0] && c[1] < size_[1] &&
           c[2] < size_[2];
  }
  // Linear index of an inside cell.
  int index(const Cell& c) const { return (c[2] * size_[1] + c[1]) * size_[0] + c[0]; }
  // Cell of a linear index.
  Cell cellOf(int index) const {
    return {index % size_[0], (index / size_[0]) % size_[1], index / (size_[0] * size_[1])};
  }
  // Cell containing point p (may be outside the grid).
  Cell cellAt(const Eigen::Vector3d& p) const;
  // Centre of a cell (m).
  Eigen::Vector3d center(const Cell& c) const;
  // True for occupied cells and for every cell outside the grid.
  bool occupied(const Cell& c) const { return !inside(c) || occupied_[index(c)] != 0; }
  // Number of occupied cells.
  int occupiedCount() const;

 private:
  Eigen::Vector3d origin_;
  double cell_m_;
  Cell size_;
  std::vector<std::uint8_t> occupied_;
};

// True when the triangle (a, b, c) intersects the axis-aligned box centre/half (separating axis
// test of Akenine-Moeller).
bool triangleIntersectsBox(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                           const Eigen::Vector3d& c, const Eigen::Vector3d& center,
                           const Eigen::Vector3d& half);

}  // namespace intent::planner
