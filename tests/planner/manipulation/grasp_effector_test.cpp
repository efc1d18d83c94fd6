// The effector moves of grasp making against closed forms: a capsule finger hinged above a box
// closes to the angle where its tip sphere meets the top face, stops at its target when that
// comes first, and a hovering effector pushed down travels exactly its gap.
#include "planner/manipulation/grasp_effector.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "planner/collision/triangle_mesh.hpp"

namespace intent::planner {
namespace {

using Eigen::Isometry3d;
using Eigen::Vector3d;

constexpr double kLength = 0.1, kRadius = 0.01, kDepth = 0.05;  // finger; pivot above the face

// A box whose top face is the plane z = -kDepth, much larger than the finger's sweep.
ContactObject table() {
  TriangleMesh box = makeBoxMesh("box", Vector3d(0.6, 0.6, 0.1));
  for (Vector3d& v : box.vertices) v += Vector3d(0, 0, -kDepth - 0.05);
  return ContactObject(box);
}

// A root (no geometry) with one finger hinged at its origin about +Y: angle q takes the finger
// axis x to (cos q, 0, -sin q), down towards the box.
EffectorModel finger() {
  EffectorModel m;
  m.name = "test";
  m.links.push_back({"root", -1, Isometry3d::Identity(), {}, {}, nullptr});
  EffectorLink f;
  f.name = "finger";
  f.parent = 0;
  f.dofs.push_back({"hinge", Vector3d::UnitY(), -1.0, 1.5});
  f.capsules.push_back({Vector3d::Zero(), Vector3d(kLength, 0, 0), kRadius});
  m.links.push_back(f);
  return m;
}

TEST(GraspEffector, ClosesToTheAngleWhereTheTipTouches) {
  const ContactObject object = table();
  const EffectorModel model = finger();
  EffectorPosture posture{{"hinge", 0.0}};
  ASSERT_TRUE(closeUntilContact(object, model, posture, Isometry3d::Identity(), "hinge", 1.5));
  // The tip sphere's lowest point kLength sin q + kRadius below the pivot meets the face.
  const double expected = std::asin((kDepth - kRadius) / kLength);
  // The distance is within kContactResolution_m of touching; d(distance)/dq = kLength cos q.
  const double angle_tolerance = kContactResolution_m / (kLength * std::cos(expected)) + 1e-9;
  EXPECT_NEAR(posture.at("hinge"), expected, angle_tolerance);
  const double d = linksSignedDistance(object, model, posture, Isometry3d::Identity(), {1});
  EXPECT_GE(d, 0.0);
  EXPECT_LE(d, kContactResolution_m);
}

TEST(GraspEffector, StopsAtTheTargetWhenNothingIsInTheWay) {
  const ContactObject object = table();
  const EffectorModel model = finger();
  EffectorPosture posture{{"hinge", 0.0}};
  EXPECT_FALSE(closeUntilContact(object, model, posture, Isometry3d::Identity(), "hinge", 0.3));
  EXPECT_DOUBLE_EQ(posture.at("hinge"), 0.3);
  // Opening (towards negative angles) moves away from the box: no contact either.
  EXPECT_FALSE(closeUntilContact(object, model, posture, Isometry3d::Identity(), "hinge", -0.5));
  EXPECT_DOUBLE_EQ(posture.at("hinge"), -0.5);
}

TEST(GraspEffector, PushTravelsExactlyTheGap) {
  const ContactObject object = table();
  const EffectorModel model = finger();
  const EffectorPosture posture{{"hinge", 0.0}};
  // Finger level: its underside is kDepth - kRadius above the face.
  const double travel = pushUntilContact(object, model, posture, Isometry3d::Identity(),
                                         -Vector3d::UnitZ(), 0.2, {1});
  EXPECT_NEAR(travel, kDepth - kRadius, kContactResolution_m);
  EXPECT_LE(travel, kDepth - kRadius);
  // Too short a travel: no contact; starting inside: refused.
  EXPECT_LT(pushUntilContact(object, model, posture, Isometry3d::Identity(), -Vector3d::UnitZ(),
                             0.02, {1}),
            0.0);
  Isometry3d inside = Isometry3d::Identity();
  inside.translation().z() = -kDepth;
  EXPECT_LT(pushUntilContact(object, model, posture, inside, -Vector3d::UnitZ(), 0.2, {1}), 0.0);
}

TEST(GraspEffector, PosesChainsAndTheEffectorFrame) {
  EffectorModel m = finger();
  EffectorLink tip;
  tip.name = "tip";
  tip.parent = 1;
  tip.parent_from_link = Isometry3d(Eigen::Translation3d(kLength, 0, 0));
  tip.dofs.push_back({"tip_hinge", Vector3d::UnitY(), -1.0, 1.5});
  m.links.push_back(tip);
  m.root_from_effector = Isometry3d(Eigen::Translation3d(0, 0, 0.2));
  const auto world = poseEffector(m, {{"hinge", 0.5}, {"tip_hinge", 0.25}}, Isometry3d::Identity());
  // The root sits 0.2 below the effector frame; the tip's origin is the finger's end.
  EXPECT_NEAR((world[0].translation() - Vector3d(0, 0, -0.2)).norm(), 0, 1e-12);
  const Vector3d end(kLength * std::cos(0.5), 0, -0.2 - kLength * std::sin(0.5));
  EXPECT_NEAR((world[2].translation() - end).norm(), 0, 1e-12);
  // The tip's axis turned by both hinges.
  const Vector3d axis = world[2].linear() * Vector3d::UnitX();
  EXPECT_NEAR((axis - Vector3d(std::cos(0.75), 0, -std::sin(0.75))).norm(), 0, 1e-12);
  EXPECT_EQ(m.movedBy("hinge"), (std::vector<int>{1, 2}));
  EXPECT_EQ(m.movedBy("tip_hinge"), (std::vector<int>{2}));
  EXPECT_THROW(m.limits("nope"), std::out_of_range);
}

// closeByAdvancement meets the same closed form as closeUntilContact, a 0.2 mm needle sweeping
// across a 0.5 mm slab stops on it (clear of it), and a prismatic DOF slides exactly its gap.
TEST(GraspEffector, ClosesByAdvancementToTheClosedFormAndDoesNotTunnel) {
  const ContactObject object = table();
  const EffectorModel model = finger();
  EffectorPosture posture{{"hinge", 0.0}};
  ASSERT_TRUE(closeByAdvancement(object, model, posture, Isometry3d::Identity(), "hinge", 1.5));
  const double expected = std::asin((kDepth - kRadius) / kLength);
  const double angle_tolerance = kContactResolution_m / (kLength * std::cos(expected)) + 1e-9;
  EXPECT_NEAR(posture.at("hinge"), expected, angle_tolerance);
  const double d = linksSignedDistance(object, model, posture, Isometry3d::Identity(), {1});
  EXPECT_GE(d, 0.0);
  EXPECT_LE(d, kContactResolution_m);

  // A slab 0.5 mm thick across the tip's arc at 45 degrees.
  TriangleMesh slab = makeBoxMesh("slab", Vector3d(0.0005, 0.05, 0.01));
  const double q45 = M_PI / 4;
  Isometry3d at = Isometry3d::Identity();
  at.translation() = Vector3d(kLength * std::cos(q45), 0, -kLength * std::sin(q45));
  at.linear() = Eigen::AngleAxisd(-q45, Vector3d::UnitY()).toRotationMatrix() *
                Eigen::AngleAxisd(M_PI / 2, Vector3d::UnitY()).toRotationMatrix();
  for (Vector3d& v : slab.vertices) v = at * v;
  const ContactObject thin(slab);
  EffectorModel needle = finger();
  needle.links[1].capsules = {{Vector3d::Zero(), Vector3d(kLength, 0, 0), 0.0002}};
  EffectorPosture p{{"hinge", 0.0}};
  ASSERT_TRUE(closeByAdvancement(thin, needle, p, Isometry3d::Identity(), "hinge", 1.5));
  EXPECT_LT(p.at("hinge"), q45);
  EXPECT_GE(linksSignedDistance(thin, needle, p, Isometry3d::Identity(), {1}), 0.0);

  // A slider: the finger moved down along -Z by its DOF travels exactly its gap.
  EffectorModel slider = finger();
  slider.links[1].dofs = {{"slide", -Vector3d::UnitZ(), 0.0, 0.2, true}};
  EffectorPosture s{{"slide", 0.0}};
  ASSERT_TRUE(closeByAdvancement(object, slider, s, Isometry3d::Identity(), "slide", 0.2));
  EXPECT_NEAR(s.at("slide"), kDepth - kRadius, kContactResolution_m);
  EXPECT_LE(s.at("slide"), kDepth - kRadius);
}

}  // namespace
}  // namespace intent::planner
