// Import tests of assets/props: every prop loads with assimp, is made of closed, outward-facing
// meshes (collision-friendly), has a modest triangle count, sits with its origin at the bottom
// centre of its bounding box, and has the sizes of the real thing; the swivel chair has a
// separate "swivel" node and a seat at sitting height.
#include <gtest/gtest.h>

#include "tests/app/assets/asset_test_util.hpp"

namespace intent::asset_test {
namespace {

using Eigen::Vector3d;

struct PropCase {
  std::string file;
  Vector3d size_m;  // expected bounding-box size (Z-up), metres
  double tolerance_m;
};

class Prop : public ::testing::TestWithParam<PropCase> {};

TEST_P(Prop, LoadsClosedAndSizedWithOriginAtBottomCentre) {
  const PropCase& c = GetParam();
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(assetPath("props/" + c.file), aiProcess_Triangulate);
  ASSERT_TRUE(scene) << importer.GetErrorString();
  ASSERT_GT(scene->mNumMeshes, 0u);
  unsigned triangles = 0;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[m];
    triangles += mesh->mNumFaces;
    std::vector<Vector3d> pts;
    const auto tris = weldedTriangles(mesh, &pts);
    EXPECT_EQ(openEdges(tris), 0) << c.file << " mesh " << mesh->mName.C_Str();
    EXPECT_GT(signedVolume(tris, pts), 0) << c.file << " mesh " << mesh->mName.C_Str();
  }
  EXPECT_LT(triangles, 10000u) << c.file;
  Vector3d lo = Vector3d::Constant(1e9), hi = Vector3d::Constant(-1e9);
  for (const auto& t : worldTriangles(scene))
    for (const auto& p : t) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
  const Vector3d size = hi - lo;
  for (int a = 0; a < 3; ++a)
    EXPECT_NEAR(size[a], c.size_m[a], c.tolerance_m) << c.file << " axis " << a;
  EXPECT_NEAR(lo.z(), 0.0, 1e-4) << c.file;
  EXPECT_NEAR(lo.x() + hi.x(), 0.0, 1e-3) << c.file;
  EXPECT_NEAR(lo.y() + hi.y(), 0.0, 1e-3) << c.file;
}

// Sizes of the real things: a 72 cm table, adult glasses (14 cm frame, temples splayed to
// clear the head), a wooden chess box,
// an 80 cm bar, a standard 8 x 9.6 cm mug (plus its handle).
INSTANTIATE_TEST_SUITE_P(Props, Prop,
                         ::testing::Values(PropCase{"table.glb", {0.80, 1.20, 0.72}, 0.005},
                                           PropCase{"glasses.glb", {0.137, 0.179, 0.042}, 0.01},
                                           PropCase{"chess_box.glb", {0.522, 0.30, 0.0905}, 0.005},
                                           PropCase{"bar.glb", {0.80, 0.03, 0.03}, 0.002},
                                           PropCase{"mug.glb", {0.111, 0.082, 0.096}, 0.004}),
                         [](const ::testing::TestParamInfo<PropCase>& p) {
                           return p.param.file.substr(0, p.param.file.find('.'));
                         });

TEST(SwivelChair, HasABaseAndASwivelNodeAtSeatHeight) {
  Assimp::Importer importer;
  const aiScene* scene =
      importer.ReadFile(assetPath("props/swivel_chair.glb"), aiProcess_Triangulate);
  ASSERT_TRUE(scene);
  const aiNode* swivel = scene->mRootNode->FindNode("swivel");
  const aiNode* base = scene->mRootNode->FindNode("base");
  ASSERT_TRUE(swivel && base);
  EXPECT_GT(swivel->mNumMeshes, 0u);
  EXPECT_GT(base->mNumMeshes, 0u);
  // The swivel turns about the vertical axis through the origin: its node sits at the origin.
  const aiMatrix4x4 g = globalTransform(swivel);
  EXPECT_NEAR(g.a4, 0, 1e-6);
  EXPECT_NEAR(g.c4, 0, 1e-6);
  // Seat surface: the highest point of the swivel part below 0.6 m and in front of the
  // backrest is the 46 cm seat.
  double seat_top = 0;
  for (unsigned i = 0; i < swivel->mNumMeshes; ++i) {
    const aiMesh* m = scene->mMeshes[swivel->mMeshes[i]];
    for (unsigned v = 0; v < m->mNumVertices; ++v) {
      const double z = zUp(m->mVertices[v]).z();
      if (z < 0.6 && zUp(m->mVertices[v]).x() > -0.2) seat_top = std::max(seat_top, z);
    }
  }
  EXPECT_NEAR(seat_top, 0.46, 0.005);
}

}  // namespace
}  // namespace intent::asset_test
