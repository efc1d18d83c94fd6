// CollisionWorld / CollisionContext: pair filter, the paper's allowed-contact rules, reports that
// name the bodies, clearance against known geometry, and the certified displacement radii checked
// against forward kinematics.

#include "planner/collision/collision_world.hpp"

#include <gtest/gtest.h>

#include <atomic>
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
  // Sink the glasses 0.5 mm into the table (within the 1 mm a resting contact allows).
  state.world_from_object.translation().z() = fixtures::kTableTop + 0.0225 - 0.0005;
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

// The glasses against the palm's face (hand frame y), overlapping it by `overlap_m`; `lift`
// moves them along the palm's normal (negative: into the palm).
WorldState glassesAgainstPalm(const fixtures::HumanTableScene& scene, const Eigen::VectorXd& q,
                              double overlap_m) {
  WorldState state = scene.state(q);
  const Eigen::Isometry3d hand = scene.arm->handPose(q);
  state.world_from_object = hand;
  // Palm box: 3 cm thick (y), centred 9 cm down the hand's z; glasses 5 cm deep (y).
  state.world_from_object.translation() +=
      hand.linear() * Eigen::Vector3d(0, 0.015 + 0.025 - overlap_m, -0.09);
  return state;
}

// Held: only the grasping hand may touch, by at most 1 mm; the hand through the object is a
// collision even though the pair is allowed.
TEST(AllowedContacts, HeldObjectMayTouchOnlyTheGraspingBodies) {
  auto scene = makeHumanTableScene();
  const CollisionWorld& world = *scene.world;
  CollisionContext context(world);
  const Eigen::VectorXd q = scene.reach({0.30, 0.45, 0.95});
  const BodyId hand = *world.findBody("hand");
  WorldState state = glassesAgainstPalm(scene, q, 0.0005);
  state.allowed = AllowedContacts::objectHeldBy(world, {hand});
  EXPECT_FALSE(context.inCollision(state)) << context.collisionReport(state).describe(world);
  state.allowed = AllowedContacts::objectRestingOn(world, scene.table);  // not held: a collision
  const CollisionReport report = context.collisionReport(state);
  ASSERT_TRUE(report.inCollision());
  EXPECT_NE(report.describe(world).find("hand / glasses"), std::string::npos)
      << report.describe(world);
  // The hand's link index gives the same rule (ActorModel::contact_links).
  state.allowed = AllowedContacts::objectHeldByLinks(world, 0, {world.body(hand).link});
  ASSERT_EQ(state.allowed.pairs.size(), 1u);
  EXPECT_EQ(state.allowed.pairs[0].b, hand);
  EXPECT_FALSE(context.inCollision(state));
}

TEST(AllowedContacts, PadTouchingTheObjectIsAcceptedThePalmThroughItIsNot) {
  auto scene = makeHumanTableScene();
  const CollisionWorld& world = *scene.world;
  CollisionContext context(world);
  const Eigen::VectorXd q = scene.reach({0.30, 0.45, 0.95});
  const AllowedContacts held = AllowedContacts::objectHeldBy(world, {*world.findBody("hand")});
  // Overlaps up to the 1 mm tolerance touch; deeper ones (down to the hand right through the
  // glasses: overlap 4 cm) do not.
  for (double overlap : {0.0, 0.0005, 0.0009}) {
    WorldState state = glassesAgainstPalm(scene, q, overlap);
    state.allowed = held;
    EXPECT_FALSE(context.inCollision(state)) << overlap;
  }
  for (double overlap : {0.0011, 0.002, 0.005, 0.02, 0.04}) {
    WorldState state = glassesAgainstPalm(scene, q, overlap);
    state.allowed = held;
    const CollisionReport report = context.collisionReport(state);
    ASSERT_TRUE(report.inCollision()) << overlap;
    EXPECT_EQ(report.describe(world), "hand / glasses (deeper than the contact allows)");
  }
}

// Resting: the object may touch its support by at most 1 mm, measured along the support's up.
TEST(AllowedContacts, RestingObjectSunkFiveMillimetresIntoItsTableIsRejected) {
  auto scene = makeHumanTableScene();
  const CollisionWorld& world = *scene.world;
  CollisionContext context(world);
  const WorldState resting = scene.state(scene.reach({0.30, 0.45, 0.95}));
  for (double sink : {0.0, 0.0005, 0.001 - 1e-6}) {
    WorldState state = resting;
    state.world_from_object.translation().z() -= sink;
    EXPECT_FALSE(context.inCollision(state)) << sink;
  }
  for (double sink : {0.0011, 0.005, 0.03}) {
    WorldState state = resting;
    state.world_from_object.translation().z() -= sink;
    EXPECT_TRUE(context.inCollision(state)) << sink;
  }
  // A tighter tolerance is honoured.
  WorldState state = resting;
  state.world_from_object.translation().z() -= 0.0005;
  state.allowed = AllowedContacts::objectRestingOn(world, scene.table, 0.0002);
  EXPECT_TRUE(context.inCollision(state));
}

// The contacts allowed change along a plan: resting; held by A while still on the table; held by
// A and B; lifted (held, off the table); resting again. Each query carries its own rules.
TEST(AllowedContacts, RulesChangeAlongAPlan) {
  CollisionWorldSpec spec;
  spec.obstacles.push_back(fixtures::box("table", {0.5, 0.5, 0.04}, {0, 0, -0.02}));
  // Two pads (stand-ins for two effectors' contact links) pressing the box's sides by 0.5 mm.
  spec.obstacles.push_back(fixtures::box("pad_a", {0.02, 0.04, 0.04}, {-0.0595, 0, 0.05}));
  spec.obstacles.push_back(fixtures::box("pad_b", {0.02, 0.04, 0.04}, {0.0595, 0, 0.05}));
  spec.object = makeBoxMesh("box", {0.10, 0.05, 0.10});
  const CollisionWorld world(std::move(spec));
  const BodyId table = *world.findBody("table"), a = *world.findBody("pad_a"),
               b = *world.findBody("pad_b");
  CollisionContext context(world);
  WorldState state;
  state.world_from_object.translation() = Eigen::Vector3d(0, 0, 0.05 - 0.0005);  // on the table
  const AllowedContacts resting = AllowedContacts::objectRestingOn(world, table);
  auto contacts = [&](const AllowedContacts& allowed) {
    state.allowed = allowed;
    return context.collisionReport(state).describe(world);
  };
  EXPECT_EQ(contacts(resting), "pad_a / box, pad_b / box");
  EXPECT_EQ(contacts(resting + AllowedContacts::objectHeldBy(world, {a})), "pad_b / box");
  EXPECT_EQ(contacts(resting + AllowedContacts::objectHeldBy(world, {a, b})), "");
  EXPECT_EQ(contacts(AllowedContacts::objectHeldBy(world, {a, b})), "table / box");
  state.world_from_object.translation().z() += 0.01;  // lifted 1 cm: the table is clear
  EXPECT_EQ(contacts(AllowedContacts::objectHeldBy(world, {a, b})), "");
  EXPECT_EQ(contacts(resting), "pad_a / box, pad_b / box");  // not held: the pads may not touch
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

// `count` random configurations of `tree` from generator seed `seed`.
std::vector<Eigen::VectorXd> randomSamples(const KinematicTree& tree, std::uint64_t seed,
                                           int count) {
  std::vector<Eigen::VectorXd> samples;
  Random rng(seed);
  for (int i = 0; i < count; ++i) samples.push_back(tree.randomConfiguration(rng));
  return samples;
}

// A context being built in one thread (its FCL objects recompute the shared geometry's local
// AABB in place) while another thread queries: the querying thread still sees the serial
// answers. Without the geometry lock (fcl_world_data.hpp) the querying thread reads a
// half-recomputed bounding radius and misses collisions.
TEST(CollisionContext, BuildingAContextWhileAnotherQueriesGivesTheSerialAnswers) {
  const auto scene = makeHumanTableScene();
  const std::vector<Eigen::VectorXd> samples = randomSamples(scene.arm->tree(), 7, 300);
  std::vector<char> serial(samples.size()), seen(samples.size());
  CollisionContext context(*scene.world);
  for (std::size_t i = 0; i < samples.size(); ++i)
    serial[i] = context.inCollision(scene.state(samples[i]));
  std::atomic<bool> querying{true};
  std::thread builder([&] {
    while (querying.load()) CollisionContext another(*scene.world);
  });
  int mismatches = 0;
  for (int round = 0; round < 20; ++round)
    for (std::size_t i = 0; i < samples.size(); ++i)
      mismatches += context.inCollision(scene.state(samples[i])) != serial[i];
  querying = false;
  builder.join();
  EXPECT_EQ(mismatches, 0);
  EXPECT_GT(std::count(serial.begin(), serial.end(), 1), 0);
}

// One const world, one context per thread: both threads see the same answers as a serial run.
TEST(CollisionContext, ContextsPerThreadShareOneWorld) {
  const auto scene = makeHumanTableScene();
  const std::vector<Eigen::VectorXd> samples = randomSamples(scene.arm->tree(), 5, 400);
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
