#include "planner/search/navigation_function.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <queue>
#include <utility>

namespace intent::planner {
namespace {

constexpr int kNeighbourOffset[6][3] = {{1, 0, 0},  {-1, 0, 0}, {0, 1, 0},
                                        {0, -1, 0}, {0, 0, 1},  {0, 0, -1}};

Cell neighbour(const Cell& c, int k) {
  return {c[0] + kNeighbourOffset[k][0], c[1] + kNeighbourOffset[k][1],
          c[2] + kNeighbourOffset[k][2]};
}

bool freeCell(const WorkspaceGrid& grid, const Cell& c) {
  return !grid.occupied(c);
}

}  // namespace

double NavigationFunction::interpolate(const WorkspaceGrid& grid, const Eigen::Vector3d& p) const {
  const Eigen::Vector3d f = (p - grid.origin()) / grid.cellSize() - Eigen::Vector3d::Constant(0.5);
  const Cell base{static_cast<int>(std::floor(f.x())), static_cast<int>(std::floor(f.y())),
                  static_cast<int>(std::floor(f.z()))};
  const Eigen::Vector3d t = f - Eigen::Vector3d(base[0], base[1], base[2]);
  double sum = 0.0, weight = 0.0;
  for (int corner = 0; corner < 8; ++corner) {
    const Cell c{base[0] + (corner & 1), base[1] + ((corner >> 1) & 1), base[2] + (corner >> 2)};
    const int v = at(grid, c);
    if (v == kNavigationInfinity) continue;
    const double w = ((corner & 1) ? t.x() : 1 - t.x()) *
                     (((corner >> 1) & 1) ? t.y() : 1 - t.y()) *
                     ((corner >> 2) ? t.z() : 1 - t.z());
    sum += w * v;
    weight += w;
  }
  if (weight <= 1e-12) {
    const int v = at(grid, grid.cellAt(p));
    return v == kNavigationInfinity ? std::numeric_limits<double>::infinity() : v;
  }
  return sum / weight;
}

NavigationFunction computeNf1(const WorkspaceGrid& grid, const Cell& goal) {
  NavigationFunction nf{std::vector<int>(grid.cellCount(), kNavigationInfinity)};
  if (!freeCell(grid, goal)) return nf;
  std::deque<Cell> queue{goal};
  nf.value[grid.index(goal)] = 0;
  while (!queue.empty()) {
    const Cell c = queue.front();
    queue.pop_front();
    const int next = nf.value[grid.index(c)] + 1;
    for (int k = 0; k < 6; ++k) {
      const Cell n = neighbour(c, k);
      if (!freeCell(grid, n) || nf.value[grid.index(n)] != kNavigationInfinity) continue;
      nf.value[grid.index(n)] = next;
      queue.push_back(n);
    }
  }
  return nf;
}

ObstacleDistanceField computeObstacleDistance(const WorkspaceGrid& grid) {
  const int count = grid.cellCount();
  ObstacleDistanceField field;
  field.distance.assign(count, kNavigationInfinity);
  field.seed.assign(count, Cell{0, 0, 0});
  field.skeleton.assign(count, 0);
  std::deque<int> queue;
  // Obstacle cells are their own seeds at distance 0.
  for (int i = 0; i < count; ++i) {
    if (grid.occupied(grid.cellOf(i))) {
      field.distance[i] = 0;
      field.seed[i] = grid.cellOf(i);
      queue.push_back(i);
    }
  }
  // Free cells on the grid's faces are one step from the outside (an obstacle too).
  for (int i = 0; i < count; ++i) {
    if (field.distance[i] == 0) continue;
    const Cell c = grid.cellOf(i);
    for (int k = 0; k < 6; ++k) {
      const Cell n = neighbour(c, k);
      if (!grid.inside(n)) {
        field.distance[i] = 1;
        field.seed[i] = n;
        queue.push_back(i);
        break;
      }
    }
  }
  // Breadth-first wavefront; each cell inherits the seed of the cell that reached it first.
  while (!queue.empty()) {
    const int i = queue.front();
    queue.pop_front();
    const Cell c = grid.cellOf(i);
    for (int k = 0; k < 6; ++k) {
      const Cell n = neighbour(c, k);
      if (!grid.inside(n)) continue;
      const int j = grid.index(n);
      if (field.distance[j] != kNavigationInfinity) continue;
      field.distance[j] = field.distance[i] + 1;
      field.seed[j] = field.seed[i];
      queue.push_back(j);
    }
  }
  // Skeleton: fronts from far-apart seeds meet.
  for (int i = 0; i < count; ++i) {
    const int d = field.distance[i];
    if (d == 0 || d == kNavigationInfinity) continue;
    const Cell c = grid.cellOf(i);
    const int threshold = std::max(4, d * d);
    for (int k = 0; k < 6 && !field.skeleton[i]; ++k) {
      const Cell n = neighbour(c, k);
      if (!grid.inside(n) || field.distance[grid.index(n)] == 0) continue;
      const Cell& s = field.seed[i];
      const Cell& t = field.seed[grid.index(n)];
      const int dx = s[0] - t[0], dy = s[1] - t[1], dz = s[2] - t[2];
      if (dx * dx + dy * dy + dz * dz > threshold) field.skeleton[i] = 1;
    }
  }
  return field;
}

NavigationFunction computeNf2(const WorkspaceGrid& grid, const ObstacleDistanceField& field,
                              const Cell& goal) {
  const int count = grid.cellCount();
  NavigationFunction nf{std::vector<int>(count, kNavigationInfinity)};
  if (!freeCell(grid, goal)) return nf;
  std::vector<std::uint8_t> skeleton = field.skeleton;
  // Join the goal to S by climbing the obstacle distance (steepest ascent).
  Cell c = goal;
  while (!skeleton[grid.index(c)]) {
    skeleton[grid.index(c)] = 1;
    int best = field.distance[grid.index(c)];
    Cell up = c;
    for (int k = 0; k < 6; ++k) {
      const Cell n = neighbour(c, k);
      if (!grid.inside(n)) continue;
      const int d = field.distance[grid.index(n)];
      if (d != kNavigationInfinity && d > best) {
        best = d;
        up = n;
      }
    }
    if (up == c) break;  // a local maximum of the distance: on S by definition
    c = up;
  }
  // Wavefront along S from the goal.
  std::deque<Cell> queue{goal};
  nf.value[grid.index(goal)] = 0;
  while (!queue.empty()) {
    const Cell s = queue.front();
    queue.pop_front();
    const int next = nf.value[grid.index(s)] + 1;
    for (int k = 0; k < 6; ++k) {
      const Cell n = neighbour(s, k);
      if (!freeCell(grid, n) || !skeleton[grid.index(n)]) continue;
      if (nf.value[grid.index(n)] != kNavigationInfinity) continue;
      nf.value[grid.index(n)] = next;
      queue.push_back(n);
    }
  }
  // Wavefront from S into the rest of the free space (unit steps, sources at their S values).
  using Entry = std::pair<int, int>;  // (value, cell index)
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
  for (int i = 0; i < count; ++i) {
    if (nf.value[i] != kNavigationInfinity) open.emplace(nf.value[i], i);
  }
  while (!open.empty()) {
    const auto [value, i] = open.top();
    open.pop();
    if (value != nf.value[i]) continue;
    const Cell s = grid.cellOf(i);
    for (int k = 0; k < 6; ++k) {
      const Cell n = neighbour(s, k);
      if (!freeCell(grid, n)) continue;
      const int j = grid.index(n);
      if (nf.value[j] <= value + 1) continue;
      nf.value[j] = value + 1;
      open.emplace(value + 1, j);
    }
  }
  return nf;
}

Cell nearestFreeCell(const WorkspaceGrid& grid, const Eigen::Vector3d& p) {
  Cell start = grid.cellAt(p);
  for (int k = 0; k < 3; ++k) start[k] = std::clamp(start[k], 0, grid.size()[k] - 1);
  if (freeCell(grid, start)) return start;
  std::vector<std::uint8_t> seen(grid.cellCount(), 0);
  std::deque<Cell> queue{start};
  seen[grid.index(start)] = 1;
  while (!queue.empty()) {
    const Cell c = queue.front();
    queue.pop_front();
    if (freeCell(grid, c)) return c;
    for (int k = 0; k < 6; ++k) {
      const Cell n = neighbour(c, k);
      if (!grid.inside(n) || seen[grid.index(n)]) continue;
      seen[grid.index(n)] = 1;
      queue.push_back(n);
    }
  }
  return start;
}

}  // namespace intent::planner
