#include "assets/src/skin_weights.hpp"

#include <algorithm>
#include <cmath>
#include <set>

namespace intent::assets {
namespace {

using Eigen::Vector3d;

double segmentDistance(const Vector3d& p, const Vector3d& a, const Vector3d& b) {
  const Vector3d ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / std::max(ab.squaredNorm(), 1e-12), 0.0, 1.0);
  return (p - (a + t * ab)).norm();
}

// Bones allowed to influence a vertex owned by `bone`: itself, two generations up and down
// (never siblings, so neighbouring fingers and the two legs stay independent).
std::vector<int> candidateBones(const Skeleton& sk, int bone) {
  std::set<int> out{bone};
  int p = bone;
  for (int up = 0; up < 2 && sk.bones[static_cast<std::size_t>(p)].parent >= 0; ++up) {
    p = sk.bones[static_cast<std::size_t>(p)].parent;
    out.insert(p);
  }
  std::vector<int> frontier{bone};
  for (int down = 0; down < 2; ++down) {
    std::vector<int> next;
    for (std::size_t i = 0; i < sk.bones.size(); ++i)
      for (int f : frontier)
        if (sk.bones[i].parent == f) next.push_back(static_cast<int>(i));
    out.insert(next.begin(), next.end());
    frontier = next;
  }
  return {out.begin(), out.end()};
}

}  // namespace

// Segments that stand for a bone: head -> each child's head, or head -> tail for a leaf.
std::vector<std::pair<Vector3d, Vector3d>> boneSegments(const Skeleton& sk, int bone) {
  std::vector<std::pair<Vector3d, Vector3d>> segs;
  const BoneDef& b = sk.bones[static_cast<std::size_t>(bone)];
  for (const BoneDef& c : sk.bones)
    if (c.parent == bone) segs.emplace_back(b.head, c.head);
  if (segs.empty()) segs.emplace_back(b.head, b.tail);
  return segs;
}

// The four strongest (weight, joint) influences, ties to the lower joint, with those under 1%
// of the total dropped and the rest renormalised to sum to one.
VertexWeights strongestFour(std::vector<std::pair<double, int>> influences) {
  std::sort(influences.begin(), influences.end(), [](const auto& x, const auto& y) {
    return x.first != y.first ? x.first > y.first : x.second < y.second;
  });
  influences.resize(std::min<std::size_t>(influences.size(), 4));
  double total = 0;
  for (const auto& e : influences) total += e.first;
  std::vector<std::pair<double, int>> kept;
  for (const auto& e : influences)
    if (e.first / total >= 0.01) kept.push_back(e);
  total = 0;
  for (const auto& e : kept) total += e.first;
  VertexWeights out;
  for (std::size_t k = 0; k < kept.size(); ++k) {
    out.joint[k] = kept[k].second;
    out.weight[k] = kept[k].first / total;
  }
  return out;
}

// Inverse-distance weights (power 6) over the candidates, top four, normalised.
VertexWeights skinWeights(const Skeleton& sk, const Vector3d& p, int owner,
                          const std::vector<std::vector<std::pair<Vector3d, Vector3d>>>& segs) {
  std::vector<std::pair<double, int>> w;
  for (int b : candidateBones(sk, owner)) {
    double d = 1e9;
    for (const auto& [a, c] : segs[static_cast<std::size_t>(b)])
      d = std::min(d, segmentDistance(p, a, c));
    d = std::max(d, 1e-4);
    w.emplace_back(std::pow(1.0 / d, 6.0), b);
  }
  return strongestFour(std::move(w));
}

}  // namespace intent::assets
