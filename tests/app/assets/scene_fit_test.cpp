// The assets fit together: the human sits on the chair's seat (not above it, not sunk into
// it) clear of the backrest, and the glasses placed at the rig's `glasses_worn` site sit on
// the face - lenses level with the eyes and in front of them - without entering the head.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "tests/app/assets/asset_test_util.hpp"

namespace intent::asset_test {
namespace {

using Eigen::Vector3d;
using Triangles = std::vector<std::array<Vector3d, 3>>;

// Möller-Trumbore: does the ray from `o` along +Z cross the triangle?
bool rayUpHits(const Vector3d& o, const std::array<Vector3d, 3>& t) {
  const Vector3d d = Vector3d::UnitZ();
  const Vector3d e1 = t[1] - t[0], e2 = t[2] - t[0];
  const Vector3d p = d.cross(e2);
  const double det = e1.dot(p);
  if (std::abs(det) < 1e-14) return false;
  const Vector3d s = o - t[0];
  const double u = s.dot(p) / det;
  if (u < 0 || u > 1) return false;
  const Vector3d q = s.cross(e1);
  const double v = d.dot(q) / det;
  if (v < 0 || u + v > 1) return false;
  return e2.dot(q) / det > 0;
}

// Inside a closed surface: an odd number of crossings upwards.
bool inside(const Vector3d& p, const Triangles& tris) {
  int crossings = 0;
  for (const auto& t : tris) crossings += rayUpHits(p, t) ? 1 : 0;
  return crossings % 2 == 1;
}

class SceneFit : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    Assimp::Importer importer;
    const aiScene* s = importer.ReadFile(assetPath("human/human.glb"), aiProcess_Triangulate);
    ASSERT_TRUE(s);
    human_ = new Triangles(worldTriangles(s));
  }
  static void TearDownTestSuite() { delete human_; }
  static Triangles* human_;
};
Triangles* SceneFit::human_ = nullptr;

TEST_F(SceneFit, HumanSitsOnTheSeatClearOfTheBackrest) {
  // The chair's seat top is at 0.46 m over x in [-0.25, 0.21], |y| <= 0.23; its backrest pad
  // front is at x = -0.195 between z = 0.62 and 0.98 (props_asset_test checks the chair).
  double lowest_on_seat = 1e9, rearmost_at_back = 1e9;
  for (const auto& t : *human_)
    for (const auto& p : t) {
      if (p.x() > -0.25 && p.x() < 0.21 && std::abs(p.y()) < 0.23 && p.z() < 0.6)
        lowest_on_seat = std::min(lowest_on_seat, p.z());
      if (p.z() > 0.62 && p.z() < 0.98 && std::abs(p.y()) < 0.2)
        rearmost_at_back = std::min(rearmost_at_back, p.x());
    }
  EXPECT_NEAR(lowest_on_seat, 0.46, 0.015);  // resting on the cushion, sunk at most 15 mm
  EXPECT_GT(rearmost_at_back, -0.195);       // the back does not enter the backrest
}

TEST_F(SceneFit, WornGlassesSitInFrontOfTheEyesWithoutEnteringTheHead) {
  const YAML::Node rig = YAML::LoadFile(assetPath("human/human.rig.yaml"));
  const auto offset = rig["sites"]["glasses_worn"]["offset"].as<std::vector<double>>();
  Vector3d head = Vector3d::Zero();
  for (const auto& b : rig["bones"])
    if (b["name"].as<std::string>() == "head") {
      const auto h = b["head"].as<std::vector<double>>();
      head = {h[0], h[1], h[2]};
    }
  const Vector3d origin =
      head + Vector3d(offset[0], offset[1], offset[2]);  // rest: bone axes = model axes

  Assimp::Importer importer;
  const aiScene* g = importer.ReadFile(assetPath("props/glasses.glb"), aiProcess_Triangulate);
  ASSERT_TRUE(g);
  Triangles glasses = worldTriangles(g);
  for (auto& t : glasses)
    for (auto& p : t) p += origin;

  // The head's surface only (everything above the shoulders).
  Triangles head_tris;
  for (const auto& t : *human_)
    if (t[0].z() > 1.12) head_tris.push_back(t);
  ASSERT_GT(head_tris.size(), 500u);
  int entering = 0;
  double closest = 1e9;
  for (const auto& t : glasses)
    for (const auto& p : t) {
      if (inside(p, head_tris)) ++entering;
      closest = std::min(closest, distanceToMesh(p, head_tris));
    }
  EXPECT_EQ(entering, 0);
  EXPECT_GT(closest, 0.0005);  // clear of the skin and hair ...
  EXPECT_LT(closest, 0.02);    // ... but resting close to it

  // Lenses level with the eyes and 5-25 mm in front of them (the "eye" mesh).
  Vector3d lens = Vector3d::Zero(), eyes = Vector3d::Zero();
  double eye_front = -1e9;
  int nl = 0, ne = 0;
  for (unsigned m = 0; m < g->mNumMeshes; ++m)
    if (std::string(g->mMaterials[g->mMeshes[m]->mMaterialIndex]->GetName().C_Str()) == "lens")
      for (unsigned v = 0; v < g->mMeshes[m]->mNumVertices; ++v, ++nl)
        lens += zUp(g->mMeshes[m]->mVertices[v]) + origin;
  Assimp::Importer hi;
  const aiScene* h = hi.ReadFile(assetPath("human/human.glb"), aiProcess_Triangulate);
  for (unsigned m = 0; m < h->mNumMeshes; ++m)
    if (std::string(h->mMaterials[h->mMeshes[m]->mMaterialIndex]->GetName().C_Str()) == "eye")
      for (unsigned v = 0; v < h->mMeshes[m]->mNumVertices; ++v, ++ne) {
        const Vector3d p = zUp(h->mMeshes[m]->mVertices[v]);
        eyes += p;
        eye_front = std::max(eye_front, p.x());
      }
  ASSERT_GT(nl, 0);
  ASSERT_GT(ne, 0);
  lens /= nl;
  eyes /= ne;
  EXPECT_NEAR(lens.z(), eyes.z(), 0.005);
  EXPECT_GT(lens.x() - eye_front, 0.005);
  EXPECT_LT(lens.x() - eye_front, 0.025);
}

}  // namespace
}  // namespace intent::asset_test
