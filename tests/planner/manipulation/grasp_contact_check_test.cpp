// The grasp contact check against closed-form geometry: capsules and boxes near and inside a
// box whose distances are known exactly, the winding number of overlapping parts, and the
// verdict's three rules (non-pad penetration, pad distance, opposing pads apart).
#include "planner/manipulation/grasp_contact_check.hpp"

#include <gtest/gtest.h>

namespace intent::planner {
namespace {

using Eigen::Vector3d;

TriangleMesh shifted(TriangleMesh m, const Vector3d& by) {
  for (auto& v : m.vertices) v += by;
  return m;
}

TriangleMesh merged(const TriangleMesh& a, const TriangleMesh& b) {
  TriangleMesh m = a;
  const int n = static_cast<int>(m.vertices.size());
  m.vertices.insert(m.vertices.end(), b.vertices.begin(), b.vertices.end());
  for (const auto& t : b.triangles) m.triangles.emplace_back(t + Eigen::Vector3i::Constant(n));
  return m;
}

// A 10 cm cube centred at the origin.
const ContactObject& cube() {
  static const ContactObject c(makeBoxMesh("cube", Vector3d(0.1, 0.1, 0.1)));
  return c;
}

TEST(GraspContactCheck, PointDistanceAndWindingOfACube) {
  EXPECT_NEAR(cube().surfaceDistance({0.08, 0, 0}), 0.03, 1e-12);
  EXPECT_NEAR(cube().surfaceDistance({0.08, 0.08, 0}), std::sqrt(2.0) * 0.03, 1e-12);
  EXPECT_EQ(cube().winding({0.01, 0.02, -0.03}), 1);
  EXPECT_EQ(cube().winding({0.2, 0, 0}), 0);
  EXPECT_NEAR(cube().signedDistance({0.04, 0, 0}), -0.01, 1e-12);
}

TEST(GraspContactCheck, OverlappingPartsCountAsSolid) {
  // Two cubes overlapping by half: a point inside both has winding 2, still inside.
  const ContactObject two(merged(makeBoxMesh("a", Vector3d(0.1, 0.1, 0.1)),
                                 shifted(makeBoxMesh("b", Vector3d(0.1, 0.1, 0.1)), {0.05, 0, 0})));
  EXPECT_EQ(two.winding({0.03, 0, 0}), 2);
  EXPECT_LT(two.signedDistance({0.03, 0, 0}), 0.0);
  EXPECT_GT(two.signedDistance({0.11, 0, 0}), 0.0);
}

TEST(GraspContactCheck, CapsuleOutsideIsExact) {
  // Axis parallel to the +X face, 7 mm out, radius 5 mm: gap 2 mm.
  const Capsule c{{0.057, -0.02, 0.0}, {0.057, 0.02, 0.0}, 0.005};
  EXPECT_NEAR(cube().capsuleSignedDistance(c), 0.002, 1e-12);
  // Axis across an edge region: nearest to the edge x = y = 0.05.
  const Capsule e{{0.06, 0.06, -0.01}, {0.06, 0.06, 0.01}, 0.001};
  EXPECT_NEAR(cube().capsuleSignedDistance(e), std::sqrt(2.0) * 0.01 - 0.001, 1e-12);
}

TEST(GraspContactCheck, CapsulePenetrationDepth) {
  // Axis 3 mm inside the +X face, radius 5 mm: the capsule reaches 8 mm deep... its deepest
  // point is the far side of the capsule: depth = 3 mm + 5 mm.
  const Capsule in{{0.047, -0.02, 0.0}, {0.047, 0.02, 0.0}, 0.005};
  EXPECT_NEAR(cube().capsuleSignedDistance(in), -0.008, 6e-5);
  // Axis 2 mm outside, radius 5 mm: surface 3 mm deep into the cube.
  const Capsule skim{{0.052, -0.02, 0.0}, {0.052, 0.02, 0.0}, 0.005};
  EXPECT_NEAR(cube().capsuleSignedDistance(skim), -0.003, 1e-12);
  // Axis piercing the face at right angles, reaching 4 mm in: 4 + 2 mm.
  const Capsule pierce{{0.046, 0, 0}, {0.08, 0, 0}, 0.002};
  EXPECT_NEAR(cube().capsuleSignedDistance(pierce), -0.006, 6e-5);
}

TEST(GraspContactCheck, MeshDistanceAndDepth) {
  const ContactObject small(makeBoxMesh("small", Vector3d(0.02, 0.02, 0.02)));
  Eigen::Isometry3d x = Eigen::Isometry3d::Identity();
  x.translation() = Vector3d(0.065, 0.0, 0.0);  // faces 5 mm apart
  EXPECT_NEAR(cube().meshSignedDistance(small, x), 0.005, 1e-12);
  x.translation() = Vector3d(0.057, 0.0, 0.0);  // 3 mm into the face
  EXPECT_NEAR(cube().meshSignedDistance(small, x), -0.003, 1e-9);
  // Rotated 45 deg about Z, the edge 2 mm in: the edge's depth.
  x.linear() = Eigen::AngleAxisd(M_PI / 4, Vector3d::UnitZ()).toRotationMatrix();
  x.translation() = Vector3d(0.05 + 0.01 * std::sqrt(2.0) - 0.002, 0.0, 0.0);
  EXPECT_NEAR(cube().meshSignedDistance(small, x), -0.002, 1e-9);
}

TEST(GraspContactCheck, VerdictAppliesTheThreeRules) {
  // Two pads squeezing the cube's +/-X faces 0.4 mm deep, a knuckle 3 mm away.
  std::vector<GraspBody> bodies(3);
  bodies[0] = {"thumb", true, {{{0.0546, -0.01, 0}, {0.0546, 0.01, 0}, 0.005}}, {}, {}};
  bodies[1] = {"index", true, {{{-0.0546, -0.01, 0}, {-0.0546, 0.01, 0}, 0.005}}, {}, {}};
  bodies[2] = {"knuckle", false, {{{0.0, 0.0, 0.063}, {0.0, 0.02, 0.063}, 0.01}}, {}, {}};
  GraspContactReport r = checkGraspContacts(cube(), bodies, {{0, 1}});
  ASSERT_EQ(r.bodies.size(), 3u);
  EXPECT_NEAR(r.bodies[0].signed_distance_m, -0.0004, 1e-12);
  EXPECT_NEAR(r.bodies[2].signed_distance_m, 0.003, 1e-12);
  EXPECT_NEAR(r.pairs[0].distance_m, 0.1092 - 0.01, 1e-12);
  EXPECT_TRUE(judgeGraspContacts(r, 0.001).ok);
  // The knuckle 2 mm into the top face: a violation; the pads alone may press in.
  bodies[2].capsules[0].a.z() = bodies[2].capsules[0].b.z() = 0.058;
  r = checkGraspContacts(cube(), bodies, {{0, 1}});
  EXPECT_FALSE(judgeGraspContacts(r, 0.001).ok);
  // A pad 1.5 mm off the surface fails; so do two pads that overlap.
  bodies[2].capsules[0].a.z() = bodies[2].capsules[0].b.z() = 0.07;
  bodies[0].capsules[0].a.x() = bodies[0].capsules[0].b.x() = 0.0565;
  EXPECT_FALSE(judgeGraspContacts(checkGraspContacts(cube(), bodies, {{0, 1}}), 0.001).ok);
  bodies[0].capsules[0].a.x() = bodies[0].capsules[0].b.x() = 0.0546;
  EXPECT_TRUE(judgeGraspContacts(checkGraspContacts(cube(), bodies, {{0, 1}}), 0.001).ok);
  const Capsule p{{0, 0, 0.1}, {0, 0.01, 0.1}, 0.003},
      q{{0.005, 0, 0.1}, {0.005, 0.01, 0.1}, 0.003};
  EXPECT_NEAR(capsuleDistance(p, q), -0.001, 1e-12);
  std::vector<GraspBody> overlapping = {{"a", true, {p}, {}, {}}, {"b", true, {q}, {}, {}}};
  EXPECT_FALSE(judgeGraspContacts(checkGraspContacts(cube(), overlapping, {{0, 1}}), 0.01).ok);
}

TEST(GraspContactCheck, RejectsAnEmptyMesh) {
  EXPECT_THROW(ContactObject(TriangleMesh{"empty", {}, {}}), std::invalid_argument);
}

}  // namespace
}  // namespace intent::planner
