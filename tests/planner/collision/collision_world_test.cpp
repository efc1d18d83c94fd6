// CollisionWorld / CollisionContext: pair filter, the paper's allowed-contact rules, reports that
// name the bodies, clearance against known geometry, and the certified displacement radii checked
// against forward kinematics.

#include "planner/collision/collision_world.hpp"

#include <gtest/gtest.h>

#include <map>
#include <thread>

#include "planner/collision/arm_joint_space.hpp"
#include "planner/collision/collision_context.hpp"
#include "planner/common/random.hpp"
#include "tests/planner/search/planning_fixtures.hpp"

namespace intent::planner {
namespace {

using fixtures::makeHumanTableScene;

TEST(CollisionWorld, AdjacentLinksAreFilteredOthersChecked) {
  const auto scene = makeHumanTableScene();
  const CollisionWorld& world = *scene.world;
  const BodyId upper = *world.findBody("upper_arm"), fore = *world.findBody("forearm"),
               hand = *world.findBody("hand"), table = *world.findBody("table"),
               torso = *world.findBody("torso");
  EXPECT_FALSE(world.pairChecked(upper, fore));   // elbow joint (through a geometry-less link)
  EXPECT_FALSE(world.pairChecked(fore, hand));    // wrist joints
  EXPECT_TRUE(world.pairChecked(upper, hand));    // two joints apart: self-collision counts
  EXPECT_FALSE(world.pairChecked(table, torso));  // static / static
  EXPECT_FALSE(world.pairChecked(torso, upper));  // declared always-allowed (the shoulder)
  EXPECT_TRUE(world.pairChecked(torso, hand));
  EXPECT_TRUE(world.pairChecked(world.objectBody(), hand));
}

TEST(CollisionWorld, RejectsMalformedSpecs) {
  CollisionWorldSpec spec;
  spec.obstacles.push_back(fixtures::box("a", {1, 1, 1}, {0, 0, 0}));
  spec.obstacles.push_back(fixtures::box("a", {1, 1, 1}, {2, 0, 0}));
  EXPECT_THROW(CollisionWorld{spec}, std::invalid_argument);
  spec.obstacles.pop_back();
  spec.always_allowed.push_back({"a", "nobody"});
  EXPECT_THROW(CollisionWorld{spec}, std::invalid_argument);
  CollisionWorldSpec empty_mesh;
  empty_mesh.obstacles.push_back({TriangleMesh{"empty", {}, {}}, Eigen::Isometry3d::Identity()});
  EXPECT_THROW(CollisionWorld{empty_mesh}, std::invalid_argument);
}

// The paper's rule: the object may touch its support while resting, the grasping end-effector
// while held; nothing else may touch.
TEST(AllowedContacts, ObjectRestingOnTableIsValidArmTouchingTableIsNot) {
  auto scene = makeHumanTableScene();
  const CollisionWorld& world = *scene.world;
  CollisionContext context(world);
  const Eigen::VectorXd above = scene.reach({0.30, 0.45, 0.95});
  WorldState state = scene.state(above);
  // Sink the glasses 1 mm into the table so that they really touch it.
  state.world_from_object.translation().z() = fixtures::kTableTop + 0.0225 - 0.001;
  EXPECT_FALSE(context.inCollision(state));
  WorldState not_resting = state;
  not_resting.allowed = {};
  const CollisionReport report = context.collisionReport(not_resting);
  ASSERT_EQ(report.contacts.size(), 1u);
  EXPECT_EQ(report.describe(world), "table / glasses");

  // An arm through the table is a collision whatever the object's contacts.
  const Eigen::VectorXd through = scene.reach({0.26, 0.42, 0.70});
  const CollisionReport arm_report = context.collisionReport(scene.state(through));
  ASSERT_TRUE(arm_report.inCollision());
  bool names_table = false;
  for (const Contact& c : arm_report.contacts) {
    names_table = names_table || c.a == scene.table || c.b == scene.table;
  }
  EXPECT_TRUE(names_table) << arm_report.describe(world);
}

TEST(AllowedContacts, HeldObjectMayTouchOnlyTheGraspingBodies) {
  auto scene = makeHumanTableScene();
  const CollisionWorld& world = *scene.world;
  CollisionContext context(world);
  const Eigen::VectorXd q = scene.reach({0.30, 0.45, 0.95});
  // Put the glasses across the palm, 10 cm below the wrist centre.
  WorldState state = scene.state(q);
  state.world_from_object = scene.arm->handPose(q);
  state.world_from_object.translation() +=
      scene.arm->handPose(q).linear() * Eigen::Vector3d(0, 0, -0.10);
  const BodyId hand = *world.findBody("hand");
  state.allowed = AllowedContacts::objectHeldBy(world, {hand});
  EXPECT_FALSE(context.inCollision(state)) << context.collisionReport(state).describe(world);
  state.allowed = AllowedContacts::objectRestingOn(world, scene.table);  // not held: a collision
  const CollisionReport report = context.collisionReport(state);
  ASSERT_TRUE(report.inCollision());
  EXPECT_NE(report.describe(world).find("hand / glasses"), std::string::npos)
      << report.describe(world);
}

TEST(CollisionContext, ClearanceMatchesKnownGap) {
  auto scene = fixtures::makeSlotScene(false);  // a solid wall: faces at x = -0.02 and 0.02
  CollisionContext context(*scene.world);
  WorldState state;
  // The bar (0.05 x 0.05 x 0.30) axis-aligned, its +x face at -0.2 + 0.025.
  state.world_from_object.translation() = Eigen::Vector3d(-0.2, 0.0, 0.5);
  EXPECT_NEAR(context.clearance(state), 0.2 - 0.025 - 0.02, 1e-6);
  EXPECT_EQ(context.distanceQueries(), 1);
  state.world_from_object.translation().x() = 0.0;
  EXPECT_DOUBLE_EQ(context.clearance(state), 0.0);
  EXPECT_TRUE(context.inCollision(state));
}

// REFERENCE §5: a point of link k moves at most sum_i r_i |dq_i|. Check it against the real
// displacement of every vertex, computed by forward kinematics, over random motions.
TEST(ArmJointSpace, DisplacementBoundCoversEveryVertexMotion) {
  for (int which = 0; which < 2; ++which) {
    auto human = makeHumanTableScene();
    auto robot = fixtures::makeRobotBoxScene();
    const CollisionWorld& world = which == 0 ? *human.world : *robot.world;
    const KinematicTree& tree = *world.arm(0).tree;
    const WorldState base =
        which == 0 ? human.state(tree.midConfiguration()) : robot.state(tree.midConfiguration());
    const ArmJointSpace space(world, {0}, base);
    Random rng(42);
    std::vector<Eigen::Isometry3d> pa, pb;
    for (int trial = 0; trial < 200; ++trial) {
      const Eigen::VectorXd a = tree.randomConfiguration(rng);
      Eigen::VectorXd b = a;
      for (int i = 0; i < b.size(); ++i) b[i] += rng.uniform(-0.3, 0.3);
      const double bound = space.displacementBound(a, b);
      for (double t = 0.0; t <= 1.0; t += 0.125) {
        tree.forwardKinematics(a, pa, world.arm(0).world_from_root);
        tree.forwardKinematics(space.interpolate(a, b, t), pb, world.arm(0).world_from_root);
        for (std::size_t k = 0; k < world.arm(0).bodies.size(); ++k) {
          const BodyId id = world.arm(0).bodies[k];
          const int link = world.body(id).link;
          for (const auto& v : world.mesh(id).vertices) {
            const Eigen::Vector3d local = world.arm(0).link_from_body[k] * v;
            const double moved = (pb[link] * local - pa[link] * local).norm();
            ASSERT_LE(moved, t * bound + 1e-12) << "body " << world.body(id).name;
          }
        }
      }
    }
  }
}

// One const world, one context per thread: both threads see the same answers as a serial run.
TEST(CollisionContext, ContextsPerThreadShareOneWorld) {
  const auto scene = makeHumanTableScene();
  const KinematicTree& tree = scene.arm->tree();
  std::vector<Eigen::VectorXd> samples;
  Random rng(5);
  for (int i = 0; i < 400; ++i) samples.push_back(tree.randomConfiguration(rng));
  std::vector<char> serial(samples.size()), results[2];
  {
    CollisionContext context(*scene.world);
    for (std::size_t i = 0; i < samples.size(); ++i) {
      serial[i] = context.inCollision(scene.state(samples[i]));
    }
  }
  std::vector<std::thread> threads;
  for (int t = 0; t < 2; ++t) {
    threads.emplace_back([&, t] {
      CollisionContext context(*scene.world);
      results[t].resize(samples.size());
      for (std::size_t i = 0; i < samples.size(); ++i) {
        results[t][i] = context.inCollision(scene.state(samples[i]));
      }
    });
  }
  for (auto& thread : threads) thread.join();
  EXPECT_EQ(results[0], serial);
  EXPECT_EQ(results[1], serial);
  EXPECT_GT(std::count(serial.begin(), serial.end(), 1), 0);
  EXPECT_GT(std::count(serial.begin(), serial.end(), 0), 0);
}

TEST(TriangleMesh, BoxAndCapsuleAreClosed) {
  for (const TriangleMesh& mesh : {makeBoxMesh("b", {1, 2, 3}), makeCapsuleMesh("c", 0.1, 0.5)}) {
    validateMesh(mesh);
    // Closed surface: every directed edge appears once and its reverse once.
    std::map<std::pair<int, int>, int> edges;
    for (const auto& t : mesh.triangles) {
      for (int k = 0; k < 3; ++k) ++edges[{t[k], t[(k + 1) % 3]}];
    }
    for (const auto& [edge, count] : edges) {
      EXPECT_EQ(count, 1);
      EXPECT_EQ(edges.count({edge.second, edge.first}), 1u);
    }
  }
  EXPECT_NEAR(boundingRadius(makeBoxMesh("b", {2, 2, 2})), std::sqrt(3.0), 1e-12);
}

}  // namespace
}  // namespace intent::planner
