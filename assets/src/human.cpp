#include "assets/src/human.hpp"

#include <algorithm>
#include <filesystem>

#include "assets/src/human_layout.hpp"
#include "assets/src/human_shape.hpp"
#include "assets/src/rig_writer.hpp"
#include "assets/src/sdf.hpp"
#include "assets/src/skin_weights.hpp"
#include "assets/src/surface_nets.hpp"
#include "assets/src/text.hpp"

namespace intent::assets {

using namespace human_layout;

std::string generateHuman(const std::string& assets_dir, std::string& report) {
  const Skeleton sk = makeSkeleton();
  // 1. Surfaces: the clothed body at 13 mm, each hand at 3 mm.
  const Shape body = bodyShape();
  GridSpec body_grid{{-0.26, -0.80, -0.01}, {0.72, 0.80, 1.42}, 0.016};
  Mesh skin_mesh = polygonise(body, body_grid);
  std::vector<const Shape*> owner_shape(skin_mesh.positions.size(), &body);
  const Shape hands[2] = {handShape(Side::kLeft), handShape(Side::kRight)};
  for (int h = 0; h < 2; ++h) {
    const Vector3d wr = h == 0 ? wristJoint() : mirror(wristJoint());
    const double sy = h == 0 ? 1.0 : -1.0;
    GridSpec g;
    g.min_corner = wr + Vector3d(-0.055, sy > 0 ? -0.08 : -0.22, -0.055);
    g.max_corner = wr + Vector3d(0.12, sy > 0 ? 0.22 : 0.08, 0.035);
    g.spacing_m = 0.004;
    const Mesh hand = polygonise(hands[h], g);
    append(skin_mesh, hand);
    owner_shape.resize(skin_mesh.positions.size(), &hands[h]);
  }

  // 2. Per vertex: owner bone and material from the nearest primitive, then skin weights.
  std::vector<std::vector<std::pair<Vector3d, Vector3d>>> segs(sk.bones.size());
  for (std::size_t b = 0; b < sk.bones.size(); ++b) segs[b] = boneSegments(sk, static_cast<int>(b));
  const std::vector<std::string> materials = {"skin", "shirt", "trousers", "shoes", "hair", "eye"};
  const auto materialIndex = [&](const std::string& m) {
    return static_cast<int>(std::find(materials.begin(), materials.end(), m) - materials.begin());
  };
  std::size_t nv = skin_mesh.positions.size();
  std::vector<int> vertex_material(nv);
  std::vector<std::vector<double>> material_distance(nv,
                                                     std::vector<double>(materials.size(), 1e9));
  std::vector<VertexWeights> weights(nv);
  for (std::size_t v = 0; v < nv; ++v) {
    const Prim& p = owner_shape[v]->nearest(skin_mesh.positions[v]);
    vertex_material[v] = materialIndex(p.material);
    for (const auto& [m, d] : owner_shape[v]->materialDistances(skin_mesh.positions[v]))
      material_distance[v][static_cast<std::size_t>(materialIndex(m))] = d;
    weights[v] = skinWeights(sk, skin_mesh.positions[v], sk.find(p.bone), segs);
  }

  // 2b. Smooth the weights over the surface (a few Jacobi steps of w <- (w + mean of the
  //     neighbours' w) / 2): owners change abruptly between neighbouring vertices, weights must
  //     not. Then keep the top four again and renormalise.
  {
    std::vector<std::vector<std::uint32_t>> neighbours(nv);
    for (const auto& t : skin_mesh.triangles)
      for (int k = 0; k < 3; ++k) {
        neighbours[t[k]].push_back(t[(k + 1) % 3]);
        neighbours[t[k]].push_back(t[(k + 2) % 3]);
      }
    std::vector<std::map<int, double>> w(nv);
    for (std::size_t v = 0; v < nv; ++v)
      for (int k = 0; k < 4; ++k)
        if (weights[v].weight[k] > 0) w[v][weights[v].joint[k]] += weights[v].weight[k];
    for (int iteration = 0; iteration < 4; ++iteration) {
      std::vector<std::map<int, double>> next(nv);
      for (std::size_t v = 0; v < nv; ++v) {
        next[v] = w[v];
        for (auto& [j, x] : next[v]) x *= 0.5;
        if (neighbours[v].empty()) {
          next[v] = w[v];
          continue;
        }
        const double share = 0.5 / static_cast<double>(neighbours[v].size());
        for (std::uint32_t n : neighbours[v])
          for (const auto& [j, x] : w[n]) next[v][j] += share * x;
      }
      w.swap(next);
    }
    for (std::size_t v = 0; v < nv; ++v) {
      std::vector<std::pair<double, int>> influences;
      for (const auto& [j, x] : w[v]) influences.emplace_back(x, j);
      weights[v] = strongestFour(std::move(influences));
    }
  }

  // 3. Cut triangles that straddle two materials along the boundary where the two materials'
  //    primitive distances are equal, so seams between cloth and skin are smooth curves.
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> cut_vertex;
  const auto cutEdge = [&](std::uint32_t a, std::uint32_t b, int ma, int mb) {
    const auto key = std::minmax(a, b);
    if (const auto it = cut_vertex.find(key); it != cut_vertex.end()) return it->second;
    const auto fa = material_distance[a][static_cast<std::size_t>(ma)] -
                    material_distance[a][static_cast<std::size_t>(mb)];
    const auto fb = material_distance[b][static_cast<std::size_t>(ma)] -
                    material_distance[b][static_cast<std::size_t>(mb)];
    const double t = std::clamp(fa / (fa - fb), 0.02, 0.98);
    const auto id = static_cast<std::uint32_t>(skin_mesh.positions.size());
    skin_mesh.positions.push_back((1 - t) * skin_mesh.positions[a] + t * skin_mesh.positions[b]);
    skin_mesh.normals.push_back(
        ((1 - t) * skin_mesh.normals[a] + t * skin_mesh.normals[b]).normalized());
    std::map<int, double> mix;
    for (int k = 0; k < 4; ++k) {
      mix[weights[a].joint[k]] += (1 - t) * weights[a].weight[k];
      mix[weights[b].joint[k]] += t * weights[b].weight[k];
    }
    std::vector<std::pair<double, int>> sorted;
    for (const auto& [j, w] : mix)
      if (w > 0) sorted.emplace_back(w, j);
    std::sort(sorted.begin(), sorted.end(), [](const auto& x, const auto& y) {
      return x.first != y.first ? x.first > y.first : x.second < y.second;
    });
    sorted.resize(std::min<std::size_t>(sorted.size(), 4));
    double total = 0;
    for (const auto& e : sorted) total += e.first;
    VertexWeights w;
    for (std::size_t k = 0; k < sorted.size(); ++k) {
      w.joint[k] = sorted[k].second;
      w.weight[k] = sorted[k].first / total;
    }
    weights.push_back(w);
    cut_vertex.emplace(key, id);
    return id;
  };
  std::vector<std::vector<std::array<std::uint32_t, 3>>> material_triangles(materials.size());
  for (const auto& t : skin_mesh.triangles) {
    const int m0 = vertex_material[t[0]], m1 = vertex_material[t[1]], m2 = vertex_material[t[2]];
    if (m0 == m1 && m1 == m2) {
      material_triangles[static_cast<std::size_t>(m0)].push_back(t);
      continue;
    }
    if (m0 != m1 && m1 != m2 && m0 != m2) {  // three materials meet: keep it whole
      material_triangles[static_cast<std::size_t>(m0)].push_back(t);
      continue;
    }
    // Rotate so that vertex 0 is the lone one.
    int lone = m1 == m2 ? 0 : (m0 == m2 ? 1 : 2);
    const std::uint32_t i = t[static_cast<std::size_t>(lone)],
                        j = t[static_cast<std::size_t>((lone + 1) % 3)],
                        k = t[static_cast<std::size_t>((lone + 2) % 3)];
    const int mi = vertex_material[i], mj = vertex_material[j];
    const std::uint32_t pij = cutEdge(i, j, mi, mj), pik = cutEdge(i, k, mi, mj);
    material_triangles[static_cast<std::size_t>(mi)].push_back({i, pij, pik});
    material_triangles[static_cast<std::size_t>(mj)].push_back({pij, j, k});
    material_triangles[static_cast<std::size_t>(mj)].push_back({pij, k, pik});
  }
  nv = skin_mesh.positions.size();

  // 4. One mesh per material.
  SceneSpec scene;
  scene.materials = {
      {"skin", {0.78, 0.57, 0.45, 1}, 0.0, 0.55},     {"shirt", {0.18, 0.32, 0.58, 1}, 0.0, 0.8},
      {"trousers", {0.20, 0.20, 0.23, 1}, 0.0, 0.85}, {"shoes", {0.09, 0.06, 0.05, 1}, 0.0, 0.4},
      {"hair", {0.14, 0.09, 0.06, 1}, 0.0, 0.7},      {"eye", {0.04, 0.04, 0.05, 1}, 0.0, 0.15}};
  scene.nodes.push_back({"human", -1, Vector3d::Zero(), Eigen::Quaterniond::Identity(), {}});
  scene.nodes.push_back({"body", 0, Vector3d::Zero(), Eigen::Quaterniond::Identity(), {}});
  const int first_bone_node = 2;
  for (const BoneDef& b : sk.bones) {
    const Vector3d parent_head =
        b.parent < 0 ? Vector3d::Zero() : sk.bones[static_cast<std::size_t>(b.parent)].head;
    scene.nodes.push_back({b.name,
                           b.parent < 0 ? 0 : b.parent + first_bone_node,
                           b.head - parent_head,
                           Eigen::Quaterniond::Identity(),
                           {}});
  }
  std::size_t triangles = 0;
  for (std::size_t m = 0; m < materials.size(); ++m) {
    Mesh part;
    part.material = materials[m];
    std::vector<VertexWeights> part_weights;
    std::vector<std::int64_t> remap(nv, -1);
    for (const auto& t : material_triangles[m]) {
      std::array<std::uint32_t, 3> out{};
      for (int k = 0; k < 3; ++k) {
        if (remap[t[k]] < 0) {
          remap[t[k]] = static_cast<std::int64_t>(part.positions.size());
          part.positions.push_back(skin_mesh.positions[t[k]]);
          part.normals.push_back(skin_mesh.normals[t[k]]);
          VertexWeights w = weights[t[k]];
          for (int j = 0; j < 4; ++j) w.joint[j] += first_bone_node;
          part_weights.push_back(w);
        }
        out[k] = static_cast<std::uint32_t>(remap[t[k]]);
      }
      part.triangles.push_back(out);
    }
    if (part.triangles.empty()) continue;
    triangles += part.triangles.size();
    scene.nodes[1].meshes.push_back(static_cast<int>(scene.meshes.size()));
    scene.meshes.push_back(part);
    scene.skins.push_back(part_weights);
  }
  const std::string glb = assets_dir + "/human/human.glb";
  std::filesystem::create_directories(assets_dir + "/human");
  if (std::string e = writeGlb(scene, glb); !e.empty()) return e;

  // 5. The rig file: bones, DOFs, limits, collision capsules, postures, hand contacts.
  int dof_count = 0;
  const std::string rig_text = rigFileText(sk, skin_mesh.positions, weights, dof_count);
  const std::string rig = assets_dir + "/human/human.rig.yaml";
  if (std::string e = writeText(rig, rig_text); !e.empty()) return e;
  report += "human.glb: " + std::to_string(sk.bones.size()) + " bones, " +
            std::to_string(dof_count) + " DOFs, " + std::to_string(nv) + " vertices, " +
            std::to_string(triangles) + " triangles, " + std::to_string(scene.meshes.size()) +
            " meshes; pinch gap " + num(handContact(sk, Side::kLeft).pinch_gap_m * 1000, 2) +
            " mm\n";
  return {};
}

}  // namespace intent::assets
