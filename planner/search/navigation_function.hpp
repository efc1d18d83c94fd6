#pragma once
// The workspace navigation functions of RPP (Barraquand & Latombe 1991; Latombe, Robot Motion
// Planning ch. 7; REFERENCE §4), on a WorkspaceGrid with 6-connected cells:
// - NF1: a breadth-first wavefront from the goal cell (unit cost, obstacles infinite). It has no
//   local minima on the goal's connected free space; descending it hugs obstacles.
// - NF2: a wavefront out of the obstacles labels every free cell with its distance to, and the
//   seed cell of, the nearest obstacle; where fronts from far-apart seeds meet lies the skeleton S.
//   The goal is joined to S by climbing the distance, a wavefront along S from the goal gives S its
//   values, and a wavefront from S outwards gives the rest. Descending NF2 keeps clear of
//   obstacles.

#include <cstdint>
#include <limits>
#include <vector>

#include "planner/search/workspace_grid.hpp"

namespace intent::planner {

// Value of cells a navigation function never reached (obstacles, enclosed pockets).
inline constexpr int kNavigationInfinity = std::numeric_limits<int>::max();

// A navigation function: one integer value per grid cell (kNavigationInfinity where unreachable).
// A value type; reading is thread-safe.
struct NavigationFunction {
  std::vector<int> value;  // indexed by WorkspaceGrid::index

  // Value of a cell (infinity outside the grid).
  int at(const WorkspaceGrid& grid, const Cell& c) const {
    return grid.inside(c) ? value[grid.index(c)] : kNavigationInfinity;
  }
  // Trilinear interpolation between cell centres around p over the finite corners (+inf when
  // every corner is unreachable): a continuous potential for control points.
  double interpolate(const WorkspaceGrid& grid, const Eigen::Vector3d& p) const;
};

// The distance-from-obstacles wavefront behind NF2.
struct ObstacleDistanceField {
  std::vector<int> distance;           // L1 wavefront distance to the nearest obstacle (0 inside)
  std::vector<Cell> seed;              // the obstacle cell (or outside-the-grid cell) it came from
  std::vector<std::uint8_t> skeleton;  // 1 on the skeleton S
};

// NF1 with its goal at `goal` (a free cell; otherwise every value is infinite).
NavigationFunction computeNf1(const WorkspaceGrid& grid, const Cell& goal);

// Obstacle distances, seeds and the skeleton: a free cell is on S when a 6-neighbour's seed lies
// farther from its own seed than max(2, distance) cells (fronts from different obstacles, or from
// far-apart parts of one obstacle, meet there).
ObstacleDistanceField computeObstacleDistance(const WorkspaceGrid& grid);

// NF2 for `goal` on a field from computeObstacleDistance (the goal is joined to S first).
NavigationFunction computeNf2(const WorkspaceGrid& grid, const ObstacleDistanceField& field,
                              const Cell& goal);

// The free cell nearest to p (breadth-first from p's cell, clamped into the grid), or p's cell.
Cell nearestFreeCell(const WorkspaceGrid& grid, const Eigen::Vector3d& p);

}  // namespace intent::planner
