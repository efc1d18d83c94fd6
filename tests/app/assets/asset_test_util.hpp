#pragma once
// Shared helpers of the asset import tests: loading with assimp, Y-up to Z-up, welding
// vertices by position, closed-mesh checks. Header-only (not a test file itself).

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>

#include <Eigen/Geometry>
#include <cmath>
#include <map>
#include <string>
#include <tuple>
#include <vector>

namespace intent::asset_test {

// Absolute path of a file under assets/.
inline std::string assetPath(const std::string& relative) {
  return std::string(INTENT_SOURCE_DIR) + "/assets/" + relative;
}

// glTF Y-up to the project's Z-up world: (x, y, z) -> (x, -z, y).
inline Eigen::Vector3d zUp(const aiVector3D& v) {
  return {v.x, -v.z, v.y};
}

// Global transform of a node (product of its ancestors' transforms).
inline aiMatrix4x4 globalTransform(const aiNode* node) {
  aiMatrix4x4 m;
  for (const aiNode* n = node; n; n = n->mParent) m = n->mTransformation * m;
  return m;
}

// Welds a mesh's vertices by position (0.01 mm grid) and returns triangles over welded ids.
inline std::vector<std::array<int, 3>> weldedTriangles(const aiMesh* mesh,
                                                       std::vector<Eigen::Vector3d>* points) {
  std::map<std::tuple<long, long, long>, int> ids;
  std::vector<int> id(mesh->mNumVertices);
  for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
    const aiVector3D& p = mesh->mVertices[v];
    const auto key =
        std::make_tuple(std::lround(p.x * 1e5), std::lround(p.y * 1e5), std::lround(p.z * 1e5));
    auto [it, inserted] = ids.emplace(key, static_cast<int>(ids.size()));
    if (inserted && points) points->emplace_back(p.x, p.y, p.z);
    id[v] = it->second;
  }
  std::vector<std::array<int, 3>> tris;
  for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
    const aiFace& face = mesh->mFaces[f];
    if (face.mNumIndices != 3) continue;
    const std::array<int, 3> t{id[face.mIndices[0]], id[face.mIndices[1]], id[face.mIndices[2]]};
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) continue;  // collapsed by welding (poles)
    tris.push_back(t);
  }
  return tris;
}

// Number of directed edges without their opposite (0 for a closed, consistently wound mesh).
inline int openEdges(const std::vector<std::array<int, 3>>& tris) {
  std::map<std::pair<int, int>, int> directed;
  for (const auto& t : tris)
    for (int k = 0; k < 3; ++k) ++directed[{t[k], t[(k + 1) % 3]}];
  int open = 0;
  for (const auto& [e, n] : directed) {
    const auto back = directed.find({e.second, e.first});
    if (back == directed.end() || back->second != n) ++open;
  }
  return open;
}

// Signed volume of a closed mesh (positive when its triangles face outwards).
inline double signedVolume(const std::vector<std::array<int, 3>>& tris,
                           const std::vector<Eigen::Vector3d>& p) {
  double v = 0;
  for (const auto& t : tris) v += p[t[0]].dot(p[t[1]].cross(p[t[2]])) / 6.0;
  return v;
}

// Distance from a point to a triangle (Ericson, Real-Time Collision Detection, 5.1.5).
inline double pointTriangleDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                    const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return (p - a).norm();
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return (p - b).norm();
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return (p - (a + d1 / (d1 - d3) * ab)).norm();
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return (p - c).norm();
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return (p - (a + d2 / (d2 - d6) * ac)).norm();
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    return (p - (b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b))).norm();
  const double denom = 1.0 / (va + vb + vc);
  return (p - (a + ab * vb * denom + ac * vc * denom)).norm();
}

// All triangles of a scene in the Z-up world frame (node transforms applied).
inline std::vector<std::array<Eigen::Vector3d, 3>> worldTriangles(const aiScene* scene) {
  std::vector<std::array<Eigen::Vector3d, 3>> out;
  std::vector<const aiNode*> stack{scene->mRootNode};
  while (!stack.empty()) {
    const aiNode* n = stack.back();
    stack.pop_back();
    const aiMatrix4x4 g = globalTransform(n);
    for (unsigned i = 0; i < n->mNumMeshes; ++i) {
      const aiMesh* m = scene->mMeshes[n->mMeshes[i]];
      for (unsigned f = 0; f < m->mNumFaces; ++f) {
        if (m->mFaces[f].mNumIndices != 3) continue;
        std::array<Eigen::Vector3d, 3> t;
        for (int k = 0; k < 3; ++k)
          t[static_cast<std::size_t>(k)] = zUp(g * m->mVertices[m->mFaces[f].mIndices[k]]);
        out.push_back(t);
      }
    }
    for (unsigned c = 0; c < n->mNumChildren; ++c) stack.push_back(n->mChildren[c]);
  }
  return out;
}

// Distance from a point to the nearest of the given triangles.
inline double distanceToMesh(const Eigen::Vector3d& p,
                             const std::vector<std::array<Eigen::Vector3d, 3>>& tris) {
  double best = 1e18;
  for (const auto& t : tris) best = std::min(best, pointTriangleDistance(p, t[0], t[1], t[2]));
  return best;
}

}  // namespace intent::asset_test
