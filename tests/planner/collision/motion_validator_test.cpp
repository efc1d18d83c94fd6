// MotionValidator: a segment is valid only when it is proven. A 1 cm cube jumping through a
// 2 mm plate with both end points clear is rejected, and so is a 2 mm bar jumping 4.5 mm through
// it (a piece the old 5 mm resolution accepted unchecked), in sampled and in
// conservative-advancement mode; free segments pass, far ones on two distance queries; an object
// carried through its support is rejected while sliding on it is not; the 1 mm cap is enforced.

#include "planner/collision/motion_validator.hpp"

#include <gtest/gtest.h>

#include "planner/collision/object_pose_space.hpp"
#include "planner/common/random.hpp"
#include "tests/planner/search/planning_fixtures.hpp"

namespace intent::planner {
namespace {

struct PlateScene {
  std::unique_ptr<CollisionWorld> world;
  std::unique_ptr<ObjectPoseSpace> space;
};

// A plate `thickness` thick across x = 0 and a box object of `object_size`.
PlateScene makePlateScene(double thickness, const Eigen::Vector3d& object_size,
                          WorldState base = {}) {
  CollisionWorldSpec spec;
  spec.obstacles.push_back(fixtures::box("plate", {thickness, 1.0, 1.0}, {0, 0, 0}));
  spec.object = makeBoxMesh("object", object_size);
  PlateScene scene;
  scene.world = std::make_unique<CollisionWorld>(std::move(spec));
  scene.space = std::make_unique<ObjectPoseSpace>(
      *scene.world, std::move(base), Eigen::Vector3d(-1, -1, -1), Eigen::Vector3d(1, 1, 1));
  return scene;
}

Eigen::VectorXd at(double x, double y, double z = 0.0) {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(6);
  q << x, y, z, 0, 0, 0;
  return q;
}

TEST(MotionValidator, RejectsACubeJumpingThroughATwoMillimetrePlate) {
  // Cube half-width 5 mm, plate half-thickness 1 mm: at x = -+6.5 mm the cube is 0.5 mm clear.
  const PlateScene scene = makePlateScene(0.002, {0.01, 0.01, 0.01});
  for (bool clearance : {false, true}) {
    const MotionValidator validator(*scene.space, {.use_clearance = clearance});
    CollisionContext context(*scene.world);
    ASSERT_TRUE(scene.space->isValid(context, at(-0.0065, 0)));
    ASSERT_TRUE(scene.space->isValid(context, at(0.0065, 0)));
    EXPECT_FALSE(validator.checkMotion(context, at(-0.0065, 0), at(0.0065, 0))) << clearance;
    EXPECT_FALSE(validator.checkMotion(context, at(-0.2, 0), at(0.2, 0))) << clearance;
    EXPECT_TRUE(validator.checkMotion(context, at(-0.2, -0.3), at(-0.05, 0.3))) << clearance;
  }
}

// The old validator's hole: every piece whose bound was under its 5 mm resolution was accepted
// without a check, so a 2 mm body crossed a 2 mm plate in one 4.5 mm step.
TEST(MotionValidator, RejectsAThinBarJumpingThroughAThinPlate) {
  const PlateScene scene = makePlateScene(0.002, {0.002, 0.002, 0.14});
  for (bool clearance : {false, true}) {
    const MotionValidator validator(*scene.space, {.use_clearance = clearance});
    CollisionContext context(*scene.world);
    ASSERT_TRUE(scene.space->isValid(context, at(-0.00225, 0)));  // 0.25 mm clear
    ASSERT_TRUE(scene.space->isValid(context, at(0.00225, 0)));
    EXPECT_FALSE(validator.checkMotion(context, at(-0.00225, 0), at(0.00225, 0))) << clearance;
  }
}

TEST(MotionValidator, ConservativeAdvancementCertifiesFarSegmentsAndGrazesContacts) {
  const PlateScene scene = makePlateScene(0.002, {0.01, 0.01, 0.01});
  const MotionValidator validator(*scene.space, {.use_clearance = true});
  CollisionContext context(*scene.world);
  // 24 cm clear at both ends, 40 cm long: bound 0.40 < 0.24 + 0.24 proves it at once.
  EXPECT_TRUE(validator.checkMotion(context, at(-0.246, -0.2), at(-0.246, 0.2)));
  EXPECT_EQ(context.distanceQueries(), 2);
  EXPECT_EQ(context.collisionChecks(), 1);  // the end b
  // Parallel to the plate 0.3 mm from it: proven by one-resolution steps down to the contact.
  const std::int64_t before = context.collisionChecks();
  EXPECT_TRUE(validator.checkMotion(context, at(-0.0063, -0.02), at(-0.0063, 0.02)));
  EXPECT_GE(context.collisionChecks() - before, 40 / 2);  // 40 mm at 1 mm from two fronts
}

TEST(MotionValidator, RotationCountsThroughTheObjectRadius) {
  // A bar 30 cm long whose tip sweeps through the plate while its centre stays 10 cm away.
  const PlateScene scene = makePlateScene(0.006, {0.01, 0.01, 0.30});
  for (bool clearance : {false, true}) {
    const MotionValidator validator(*scene.space, {.use_clearance = clearance});
    CollisionContext context(*scene.world);
    // Centre 10 cm from the plate: upright is free, any tilt past ~42 deg reaches the plate.
    Eigen::VectorXd upright = at(-0.1, 0), flipped = at(-0.1, 0);
    flipped[4] = std::numbers::pi - 0.01;  // a half turn about y: passes lying along x
    ASSERT_TRUE(scene.space->isValid(context, upright));
    ASSERT_TRUE(scene.space->isValid(context, flipped));
    EXPECT_FALSE(validator.checkMotion(context, upright, flipped)) << clearance;
    // Centre 20 cm away: the same half turn stays clear (tips reach x = -0.05).
    Eigen::VectorXd far_upright = at(-0.2, 0), far_flipped = at(-0.2, 0);
    far_flipped[4] = std::numbers::pi - 0.01;
    EXPECT_TRUE(validator.checkMotion(context, far_upright, far_flipped)) << clearance;
  }
}

// An object resting on a support may touch it, not pass through it: the plate is the support
// (touching allowed up to 1 mm, measured along -x, the side the object rests on).
TEST(MotionValidator, ObjectCarriedThroughItsSupportIsRejectedSlidingOnItIsNot) {
  PlateScene scene = makePlateScene(0.002, {0.01, 0.01, 0.01});
  WorldState base;
  base.allowed = AllowedContacts::objectRestingOn(*scene.world, *scene.world->findBody("plate"),
                                                  kContactPenetrationM, -Eigen::Vector3d::UnitX());
  scene.space = std::make_unique<ObjectPoseSpace>(*scene.world, base, Eigen::Vector3d(-1, -1, -1),
                                                  Eigen::Vector3d(1, 1, 1));
  const ObjectPoseSpace& space = *scene.space;
  EXPECT_TRUE(space.movesRelatively(scene.world->objectBody(), *scene.world->findBody("plate")));
  for (bool clearance : {false, true}) {
    const MotionValidator validator(space, {.use_clearance = clearance});
    CollisionContext context(*scene.world);
    const Eigen::VectorXd resting = at(-0.0055, 0);  // 0.5 mm into the plate
    const Eigen::VectorXd beyond = at(0.0065, 0);    // clear on the far side
    ASSERT_TRUE(space.isValid(context, resting));
    ASSERT_TRUE(space.isValid(context, beyond));
    ASSERT_FALSE(space.isValid(context, at(-0.0045, 0)));  // 1.5 mm in: deeper than allowed
    EXPECT_FALSE(validator.checkMotion(context, resting, beyond)) << clearance;
    EXPECT_TRUE(validator.checkMotion(context, resting, at(-0.0055, 0.3))) << clearance;
    EXPECT_TRUE(validator.checkMotion(context, resting, at(-0.1, 0.1))) << clearance;
  }
}

TEST(MotionValidator, ResolutionCappedAtOneMillimetre) {
  const PlateScene scene = makePlateScene(0.002, {0.01, 0.01, 0.01});
  EXPECT_THROW(MotionValidator(*scene.space, {.resolution_m = 0.005}), std::invalid_argument);
  EXPECT_THROW(MotionValidator(*scene.space, {.resolution_m = 0.0011}), std::invalid_argument);
  EXPECT_THROW(MotionValidator(*scene.space, {.resolution_m = 0.0}), std::invalid_argument);
  EXPECT_NO_THROW(MotionValidator(*scene.space, {.resolution_m = 0.001}));
  EXPECT_EQ(MotionValidator(*scene.space).settings().resolution_m, 0.001);
}

TEST(ObjectPoseSpace, MetricAndPoseConventions) {
  const PlateScene scene = makePlateScene(0.002, {0.01, 0.01, 0.01});
  const ObjectPoseSpace& space = *scene.space;
  Random rng(7);
  for (int i = 0; i < 100; ++i) {
    Eigen::VectorXd a(6), b(6), c(6);
    for (int k = 0; k < 6; ++k) {
      a[k] = rng.uniform(-1, 1);
      b[k] = rng.uniform(-1, 1);
      c[k] = rng.uniform(-1, 1);
    }
    EXPECT_NEAR(space.distance(a, b), space.distance(b, a), 1e-12);
    EXPECT_LE(space.distance(a, c), space.distance(a, b) + space.distance(b, c) + 1e-12);
    EXPECT_TRUE(space.interpolate(a, b, 0.0).isApprox(a));
    EXPECT_TRUE(space.interpolate(a, b, 1.0).isApprox(b));
    const Eigen::VectorXd back = ObjectPoseSpace::configuration(ObjectPoseSpace::pose(a));
    EXPECT_TRUE(ObjectPoseSpace::pose(back).isApprox(ObjectPoseSpace::pose(a), 1e-9));
  }
}

}  // namespace
}  // namespace intent::planner
