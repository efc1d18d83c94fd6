#include "engine/assets/primitives.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace intent::engine {
namespace {

constexpr float kPi = std::numbers::pi_v<float>;

void addQuad(Mesh& mesh, const Eigen::Vector3f& origin, const Eigen::Vector3f& u,
             const Eigen::Vector3f& v) {
  const auto base = static_cast<std::uint32_t>(mesh.positions.size());
  const Eigen::Vector3f normal = u.cross(v).normalized();
  for (const Eigen::Vector2f& c : {Eigen::Vector2f(0, 0), Eigen::Vector2f(1, 0),
                                   Eigen::Vector2f(1, 1), Eigen::Vector2f(0, 1)}) {
    mesh.positions.push_back(origin + c.x() * u + c.y() * v);
    mesh.normals.push_back(normal);
    mesh.uvs.push_back(c);
  }
  mesh.indices.insert(mesh.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
}

}  // namespace

Mesh makeBox(const Eigen::Vector3f& size) {
  Mesh mesh;
  mesh.name = "box";
  const Eigen::Vector3f h = size / 2;
  const float x = h.x(), y = h.y(), z = h.z();
  addQuad(mesh, {-x, -y, z}, {2 * x, 0, 0}, {0, 2 * y, 0});   // +Z
  addQuad(mesh, {-x, y, -z}, {2 * x, 0, 0}, {0, -2 * y, 0});  // -Z
  addQuad(mesh, {x, -y, -z}, {0, 2 * y, 0}, {0, 0, 2 * z});   // +X
  addQuad(mesh, {-x, y, -z}, {0, -2 * y, 0}, {0, 0, 2 * z});  // -X
  addQuad(mesh, {x, y, -z}, {-2 * x, 0, 0}, {0, 0, 2 * z});   // +Y
  addQuad(mesh, {-x, -y, -z}, {2 * x, 0, 0}, {0, 0, 2 * z});  // -Y
  return mesh;
}

Mesh makeSphere(float radius, int segments) {
  Mesh mesh;
  mesh.name = "sphere";
  const int rings = std::max(2, segments / 2);
  for (int r = 0; r <= rings; ++r) {
    const float theta = kPi * static_cast<float>(r) / static_cast<float>(rings);
    for (int s = 0; s <= segments; ++s) {
      const float phi = 2 * kPi * static_cast<float>(s) / static_cast<float>(segments);
      const Eigen::Vector3f n(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi),
                              std::cos(theta));
      mesh.positions.push_back(radius * n);
      mesh.normals.push_back(n);
      mesh.uvs.emplace_back(static_cast<float>(s) / segments, static_cast<float>(r) / rings);
    }
  }
  const auto stride = static_cast<std::uint32_t>(segments + 1);
  for (std::uint32_t r = 0; r < static_cast<std::uint32_t>(rings); ++r)
    for (std::uint32_t s = 0; s < static_cast<std::uint32_t>(segments); ++s) {
      const std::uint32_t a = r * stride + s, b = a + stride;
      mesh.indices.insert(mesh.indices.end(), {a, b, a + 1, a + 1, b, b + 1});
    }
  return mesh;
}

Mesh makeCylinder(float radius, float height, int segments) {
  Mesh mesh;
  mesh.name = "cylinder";
  const auto ring = [&](float z, bool side_normal, float cap_nz) {
    for (int s = 0; s <= segments; ++s) {
      const float phi = 2 * kPi * static_cast<float>(s) / static_cast<float>(segments);
      const Eigen::Vector3f radial(std::cos(phi), std::sin(phi), 0);
      mesh.positions.push_back(radius * radial + Eigen::Vector3f(0, 0, z));
      mesh.normals.push_back(side_normal ? radial : Eigen::Vector3f(0, 0, cap_nz));
      mesh.uvs.emplace_back(static_cast<float>(s) / segments, z / height);
    }
  };
  const auto stride = static_cast<std::uint32_t>(segments + 1);
  ring(0, true, 0);
  ring(height, true, 0);
  for (std::uint32_t s = 0; s < static_cast<std::uint32_t>(segments); ++s)
    mesh.indices.insert(mesh.indices.end(),
                        {s, s + 1, s + stride, s + 1, s + 1 + stride, s + stride});
  // Caps: a centre vertex and a ring with axial normals each.
  for (const float z : {0.0f, height}) {
    const float nz = z > 0 ? 1.0f : -1.0f;
    const auto centre = static_cast<std::uint32_t>(mesh.positions.size());
    mesh.positions.emplace_back(0, 0, z);
    mesh.normals.emplace_back(0, 0, nz);
    mesh.uvs.emplace_back(0.5f, 0.5f);
    ring(z, false, nz);
    for (std::uint32_t s = 0; s < static_cast<std::uint32_t>(segments); ++s) {
      const std::uint32_t a = centre + 1 + s;
      if (nz > 0)
        mesh.indices.insert(mesh.indices.end(), {centre, a, a + 1});
      else
        mesh.indices.insert(mesh.indices.end(), {centre, a + 1, a});
    }
  }
  return mesh;
}

Model makeModel(std::vector<Mesh> meshes, const std::vector<Eigen::Vector3f>& colors,
                const std::string& name) {
  Model model;
  model.source = name;
  model.nodes.push_back({name, -1, Eigen::Affine3f::Identity()});
  for (size_t i = 0; i < meshes.size(); ++i) {
    Material material;
    material.name = meshes[i].name;
    const Eigen::Vector3f c = i < colors.size() ? colors[i] : Eigen::Vector3f(0.8f, 0.8f, 0.8f);
    material.base_color = {c.x(), c.y(), c.z(), 1.0f};
    meshes[i].material = static_cast<int>(i);
    meshes[i].node = 0;
    model.materials.push_back(material);
    model.meshes.push_back(std::move(meshes[i]));
  }
  return model;
}

Model makeSkinnedTube(float radius, float length, int rings, int segments) {
  Model model;
  model.source = "skinned tube";
  const float joint_z = length / 2;
  model.nodes.push_back({"root", -1, Eigen::Affine3f::Identity()});
  model.nodes.push_back({"lower", 0, Eigen::Affine3f::Identity()});
  model.nodes.push_back({"upper", 1, Eigen::Affine3f(Eigen::Translation3f(0, 0, joint_z))});

  Mesh mesh = makeCylinder(radius, length, segments);
  mesh.name = "tube";
  // Subdivide the side into rings so the bend is smooth: rebuild the side from scratch.
  mesh.positions.clear();
  mesh.normals.clear();
  mesh.uvs.clear();
  mesh.indices.clear();
  const auto stride = static_cast<std::uint32_t>(segments + 1);
  for (int r = 0; r <= rings; ++r) {
    const float z = length * static_cast<float>(r) / static_cast<float>(rings);
    for (int s = 0; s <= segments; ++s) {
      const float phi = 2 * kPi * static_cast<float>(s) / static_cast<float>(segments);
      const Eigen::Vector3f radial(std::cos(phi), std::sin(phi), 0);
      mesh.positions.push_back(radius * radial + Eigen::Vector3f(0, 0, z));
      mesh.normals.push_back(radial);
      mesh.uvs.emplace_back(static_cast<float>(s) / segments, z / length);
    }
  }
  for (std::uint32_t r = 0; r < static_cast<std::uint32_t>(rings); ++r)
    for (std::uint32_t s = 0; s < static_cast<std::uint32_t>(segments); ++s) {
      const std::uint32_t a = r * stride + s, b = a + stride;
      mesh.indices.insert(mesh.indices.end(), {a, a + 1, b, a + 1, b + 1, b});
    }
  // Weights: a smoothstep from "lower" to "upper" over +-30% of the length around the joint.
  const float blend = 0.3f * length;
  for (const auto& p : mesh.positions) {
    const float t = std::clamp((p.z() - (joint_z - blend)) / (2 * blend), 0.0f, 1.0f);
    const float w = t * t * (3 - 2 * t);
    mesh.joints.push_back({0, 1, 0, 0});
    mesh.weights.emplace_back(1 - w, w, 0, 0);
  }
  Skin skin;
  skin.joints = {1, 2};
  skin.inverse_bind = {Eigen::Matrix4f::Identity(),
                       Eigen::Affine3f(Eigen::Translation3f(0, 0, -joint_z)).matrix()};
  mesh.skin = 0;
  mesh.node = 0;
  mesh.material = 0;
  model.skins.push_back(skin);
  model.meshes.push_back(std::move(mesh));
  Material material;
  material.name = "tube";
  material.base_color = {0.75f, 0.32f, 0.18f, 1.0f};
  material.roughness = 0.4f;
  model.materials.push_back(material);
  return model;
}

}  // namespace intent::engine
