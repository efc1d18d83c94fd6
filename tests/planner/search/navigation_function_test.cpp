// NF1 / NF2 on small known maps: exact wavefront distances, unreachable pockets, the skeleton of
// a corridor on its centre plane, the goal joined to the skeleton, and no local minima.

#include "planner/search/navigation_function.hpp"

#include <gtest/gtest.h>

#include <cstdlib>

namespace intent::planner {
namespace {

constexpr int kOffsets[6][3] = {{1, 0, 0},  {-1, 0, 0}, {0, 1, 0},
                                {0, -1, 0}, {0, 0, 1},  {0, 0, -1}};

// Every reachable cell except the goal has a 6-neighbour exactly one lower (no local minima).
void expectNoLocalMinima(const WorkspaceGrid& grid, const NavigationFunction& nf) {
  for (int i = 0; i < grid.cellCount(); ++i) {
    const int v = nf.value[i];
    if (v == kNavigationInfinity || v == 0) continue;
    const Cell c = grid.cellOf(i);
    bool lower = false;
    for (const auto& o : kOffsets) {
      const int n = nf.at(grid, {c[0] + o[0], c[1] + o[1], c[2] + o[2]});
      lower = lower || n == v - 1;
    }
    ASSERT_TRUE(lower) << "local minimum at " << c[0] << "," << c[1] << "," << c[2];
  }
}

TEST(Nf1, EmptyGridGivesManhattanDistances) {
  const WorkspaceGrid grid(Eigen::Vector3d::Zero(), 0.1, {7, 5, 4});
  const Cell goal{3, 2, 1};
  const NavigationFunction nf = computeNf1(grid, goal);
  for (int i = 0; i < grid.cellCount(); ++i) {
    const Cell c = grid.cellOf(i);
    EXPECT_EQ(nf.value[i], std::abs(c[0] - 3) + std::abs(c[1] - 2) + std::abs(c[2] - 1));
  }
}

TEST(Nf1, WallWithOneHoleForcesTheDetour) {
  // 2-D map (one layer): a wall at x = 5 from y = 0 to y = 8, open at y = 9.
  WorkspaceGrid grid(Eigen::Vector3d::Zero(), 0.1, {11, 10, 1});
  for (int y = 0; y <= 8; ++y) grid.setOccupied({5, y, 0});
  const NavigationFunction nf = computeNf1(grid, {0, 0, 0});
  // From (10, 0): up to y = 9, across the gap, down to (0, 0): 9 + 10 + 9.
  EXPECT_EQ(nf.at(grid, {10, 0, 0}), 28);
  EXPECT_EQ(nf.at(grid, {5, 9, 0}), 14);
  EXPECT_EQ(nf.at(grid, {5, 3, 0}), kNavigationInfinity);  // an obstacle cell
  expectNoLocalMinima(grid, nf);
}

TEST(Nf1, EnclosedPocketIsUnreachable) {
  WorkspaceGrid grid(Eigen::Vector3d::Zero(), 0.1, {9, 9, 9});
  for (int x = 4; x <= 8; ++x)
    for (int y = 4; y <= 8; ++y)
      for (int z = 4; z <= 8; ++z)
        if (x == 4 || x == 8 || y == 4 || y == 8 || z == 4 || z == 8) grid.setOccupied({x, y, z});
  const NavigationFunction nf = computeNf1(grid, {0, 0, 0});
  EXPECT_EQ(nf.at(grid, {6, 6, 6}), kNavigationInfinity);
  EXPECT_EQ(nf.at(grid, {3, 3, 3}), 9);
  expectNoLocalMinima(grid, nf);
}

TEST(Voxelisation, TriangleBoxOverlapAndWatertightSurfaces) {
  const Eigen::Vector3d half = Eigen::Vector3d::Constant(0.5);
  EXPECT_TRUE(
      triangleIntersectsBox({-2, -2, 0}, {2, -2, 0}, {0, 2, 0}, Eigen::Vector3d::Zero(), half));
  EXPECT_FALSE(triangleIntersectsBox({-2, -2, 0.6}, {2, -2, 0.6}, {0, 2, 0.6},
                                     Eigen::Vector3d::Zero(), half));
  // Near a corner: the triangle's plane passes the box but the triangle itself does not.
  EXPECT_FALSE(triangleIntersectsBox({1.0, 0.2, 0}, {2, 0.2, 0}, {1.5, 2, 0},
                                     Eigen::Vector3d::Zero(), half));
  // A tilted box voxelised from its triangles: a closed shell, the inside unreachable from out.
  CollisionWorldSpec spec;
  StaticObstacleSpec tilted{makeBoxMesh("tilted", {0.4, 0.4, 0.4}), Eigen::Isometry3d::Identity()};
  tilted.world_from_mesh.linear() =
      Eigen::AngleAxisd(0.5, Eigen::Vector3d(1, 1, 0).normalized()).toRotationMatrix();
  tilted.world_from_mesh.translation() = Eigen::Vector3d(0.5, 0.5, 0.5);
  spec.obstacles.push_back(tilted);
  const CollisionWorld world(std::move(spec));
  const WorkspaceGrid grid = WorkspaceGrid::fromWorld(world, WorldState{}, Eigen::Vector3d::Zero(),
                                                      Eigen::Vector3d::Ones(), 0.05);
  EXPECT_EQ(grid.size(), (Cell{20, 20, 20}));
  EXPECT_GT(grid.occupiedCount(), 0);
  const NavigationFunction nf = computeNf1(grid, {0, 0, 0});
  EXPECT_EQ(nf.at(grid, grid.cellAt({0.5, 0.5, 0.5})), kNavigationInfinity);
  EXPECT_LT(nf.at(grid, grid.cellAt({0.95, 0.95, 0.95})), kNavigationInfinity);
}

// A corridor 9 cells wide in y (the grid's own faces are the walls), long in x and z.
TEST(Nf2, CorridorSkeletonIsTheCentrePlane) {
  const WorkspaceGrid grid(Eigen::Vector3d::Zero(), 0.1, {40, 9, 40});
  const ObstacleDistanceField field = computeObstacleDistance(grid);
  // Distance to the nearest wall (outside cells at y = -1 and y = 9), away from the x/z ends.
  EXPECT_EQ(field.distance[grid.index({20, 0, 20})], 1);
  EXPECT_EQ(field.distance[grid.index({20, 4, 20})], 5);
  for (int x = 12; x < 28; ++x) {
    for (int z = 12; z < 28; ++z) {
      int on_skeleton = 0;
      for (int y = 0; y < 9; ++y) {
        if (!field.skeleton[grid.index({x, y, z})]) continue;
        ++on_skeleton;
        EXPECT_GE(y, 3);
        EXPECT_LE(y, 5);
      }
      EXPECT_GE(on_skeleton, 1) << x << "," << z;
    }
  }
  // NF2 from a goal next to a wall: the goal climbs to S in 4 steps, S carries the distance along
  // itself, the rest gets the distance to S on top; no local minima.
  const NavigationFunction nf = computeNf2(grid, field, {30, 0, 20});
  EXPECT_EQ(nf.at(grid, {30, 0, 20}), 0);
  EXPECT_EQ(nf.at(grid, {30, 4, 20}), 4);
  EXPECT_EQ(nf.at(grid, {12, 4, 20}), 4 + 18);
  EXPECT_EQ(nf.at(grid, {12, 8, 20}), 4 + 18 + 4);
  expectNoLocalMinima(grid, nf);
  // Descending (ties broken towards clearance) from a cell against the far wall moves to the
  // centre plane and follows it.
  Cell c{8, 8, 20};
  int steps = 0, central = 0;
  while (nf.at(grid, c) > 0 && steps < 1000) {
    Cell best = c;
    for (const auto& o : kOffsets) {
      const Cell n{c[0] + o[0], c[1] + o[1], c[2] + o[2]};
      if (!grid.inside(n)) continue;
      const int v = nf.at(grid, n), b = nf.at(grid, best);
      if (v < b || (v == b && best != c &&
                    field.distance[grid.index(n)] > field.distance[grid.index(best)])) {
        best = n;
      }
    }
    c = best;
    ++steps;
    central += (c[1] >= 3 && c[1] <= 5) ? 1 : 0;
  }
  EXPECT_EQ(nf.at(grid, c), 0);
  EXPECT_GT(central, steps * 2 / 3) << "NF2 descent should run along the skeleton";
  // NF1 is the shortest (Manhattan) distance; NF2 is never below it.
  const NavigationFunction nf1 = computeNf1(grid, {30, 0, 20});
  EXPECT_EQ(nf1.at(grid, {8, 8, 20}), 22 + 8);
  for (int i = 0; i < grid.cellCount(); ++i) EXPECT_GE(nf.value[i], nf1.value[i]);
}

TEST(Nf2, ObstacleSeedsMeetBetweenTwoBoxes) {
  // Two slabs at x = 2..3 and x = 13..14 in a 17-wide grid: the skeleton between them is x = 8.
  WorkspaceGrid grid(Eigen::Vector3d::Zero(), 0.1, {17, 30, 30});
  for (int y = 0; y < 30; ++y)
    for (int z = 0; z < 30; ++z)
      for (int x : {2, 3, 13, 14}) grid.setOccupied({x, y, z});
  const ObstacleDistanceField field = computeObstacleDistance(grid);
  for (int y = 10; y < 20; ++y) {
    for (int x = 4; x <= 12; ++x) {
      const bool on = field.skeleton[grid.index({x, y, 15})];
      if (x < 7 || x > 9) {
        EXPECT_FALSE(on) << x;
      }
    }
    EXPECT_TRUE(field.skeleton[grid.index({8, y, 15})] || field.skeleton[grid.index({7, y, 15})] ||
                field.skeleton[grid.index({9, y, 15})]);
  }
}

}  // namespace
}  // namespace intent::planner
