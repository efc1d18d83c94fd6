// MotionValidator: a segment whose end points are free but which crosses a thin plate is
// rejected (the failure mode of endpoint-only and FCL-continuous checking), in sampled and in
// clearance-certified mode; free segments pass; the 5 mm resolution cap is enforced.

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

// A 6 mm plate at x = 0 and a small cube (1 cm) as the object.
PlateScene makePlateScene() {
  CollisionWorldSpec spec;
  spec.obstacles.push_back(fixtures::box("plate", {0.006, 1.0, 1.0}, {0, 0, 0}));
  spec.object = makeBoxMesh("cube", {0.01, 0.01, 0.01});
  PlateScene scene;
  scene.world = std::make_unique<CollisionWorld>(std::move(spec));
  scene.space = std::make_unique<ObjectPoseSpace>(
      *scene.world, WorldState{}, Eigen::Vector3d(-1, -1, -1), Eigen::Vector3d(1, 1, 1));
  return scene;
}

Eigen::VectorXd at(double x, double y) {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(6);
  q[0] = x;
  q[1] = y;
  return q;
}

TEST(MotionValidator, RejectsCrossingAThinPlate) {
  const PlateScene scene = makePlateScene();
  for (bool clearance : {false, true}) {
    const MotionValidator validator(*scene.space,
                                    {.resolution_m = 0.005, .use_clearance = clearance});
    CollisionContext context(*scene.world);
    ASSERT_TRUE(scene.space->isValid(context, at(-0.2, 0)));
    ASSERT_TRUE(scene.space->isValid(context, at(0.2, 0)));
    EXPECT_FALSE(validator.checkMotion(context, at(-0.2, 0), at(0.2, 0))) << clearance;
    // A 1.3 cm jump across the plate: the end points are 3.5 mm clear of it on either side.
    EXPECT_FALSE(validator.checkMotion(context, at(-0.0065, 0), at(0.0065, 0))) << clearance;
    EXPECT_TRUE(validator.checkMotion(context, at(-0.2, -0.3), at(-0.05, 0.3))) << clearance;
    if (clearance) {
      EXPECT_GT(context.distanceQueries(), 0);
    }
  }
}

TEST(MotionValidator, RotationCountsThroughTheObjectRadius) {
  // A bar 30 cm long whose tip sweeps through the plate while its centre stays 10 cm away.
  CollisionWorldSpec spec;
  spec.obstacles.push_back(fixtures::box("plate", {0.006, 1.0, 1.0}, {0, 0, 0}));
  spec.object = makeBoxMesh("bar", {0.01, 0.01, 0.30});
  CollisionWorld world(std::move(spec));
  ObjectPoseSpace space(world, WorldState{}, Eigen::Vector3d(-1, -1, -1), Eigen::Vector3d(1, 1, 1));
  const MotionValidator validator(space);
  CollisionContext context(world);
  // Centre 10 cm from the plate: upright is free, any tilt past ~42 deg reaches the plate.
  Eigen::VectorXd upright = at(-0.1, 0), flipped = at(-0.1, 0);
  flipped[4] = std::numbers::pi - 0.01;  // a half turn about y: passes lying along x
  ASSERT_TRUE(space.isValid(context, upright));
  ASSERT_TRUE(space.isValid(context, flipped));
  EXPECT_FALSE(validator.checkMotion(context, upright, flipped));
  // Centre 20 cm away: the same half turn stays clear (tips reach x = -0.05).
  Eigen::VectorXd far_upright = at(-0.2, 0), far_flipped = at(-0.2, 0);
  far_flipped[4] = std::numbers::pi - 0.01;
  EXPECT_TRUE(validator.checkMotion(context, far_upright, far_flipped));
}

TEST(MotionValidator, ResolutionCappedAtFiveMillimetres) {
  const PlateScene scene = makePlateScene();
  EXPECT_THROW(MotionValidator(*scene.space, {.resolution_m = 0.01}), std::invalid_argument);
  EXPECT_THROW(MotionValidator(*scene.space, {.resolution_m = 0.0}), std::invalid_argument);
  EXPECT_NO_THROW(MotionValidator(*scene.space, {.resolution_m = 0.001}));
}

TEST(ObjectPoseSpace, MetricAndPoseConventions) {
  const PlateScene scene = makePlateScene();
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
