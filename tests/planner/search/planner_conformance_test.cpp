// The conformance suite every path planner passes (OMPL tests/base/PlannerTest.h in spirit):
// easy and narrow-passage problems solved; impossible ones answered with a failure status within
// the limit; same seed, same path; exact end points; every segment valid under an independent
// re-check at 1 mm / 0.1 deg that does not use the planner's MotionValidator.

#include <ompl/util/Console.h>

#include <gtest/gtest.h>

#include <functional>
#include <memory>

#include "planner/search/default_planners.hpp"
#include "planner/search/object_rpp_planner.hpp"
#include "planner/search/path_smoother.hpp"
#include "planner/search/rpp_planner.hpp"
#include "planner/search/rrt_connect_planner.hpp"
#include "tests/planner/search/planning_fixtures.hpp"

namespace intent::planner {
namespace {

// A problem with everything it borrows.
struct Case {
  std::string name;
  std::shared_ptr<void> keep_alive;  // scene
  std::shared_ptr<const ConfigurationSpace> space;
  std::shared_ptr<const MotionValidator> validator;
  Eigen::VectorXd start, goal;
  std::shared_ptr<const PathPlanner> rpp;  // the RPP variant for this space

  PlanningProblem problem(std::uint64_t seed) const {
    return {space.get(), validator.get(), start, goal, seed};
  }
};

Case humanTable() {
  auto scene = std::make_shared<fixtures::HumanTableScene>(fixtures::makeHumanTableScene());
  auto space = std::make_shared<ArmJointSpace>(*scene->world, std::vector<int>{0},
                                               scene->state(scene->arm->tree().midConfiguration()));
  return {"human_under_over_table",
          scene,
          space,
          std::make_shared<MotionValidator>(*space),
          scene->reach({0.24, 0.33, 0.58}),
          scene->reach({0.30, 0.45, 0.95}),
          std::make_shared<JointSpaceRpp>()};
}

Case robotBox() {
  auto scene = std::make_shared<fixtures::RobotBoxScene>(fixtures::makeRobotBoxScene());
  auto space = std::make_shared<ArmJointSpace>(*scene->world, std::vector<int>{0},
                                               scene->state(Eigen::VectorXd::Zero(6)));
  return {"robot_around_box",
          scene,
          space,
          std::make_shared<MotionValidator>(*space),
          scene->reach({0.62, -0.40, 0.35}, Vector6d::Zero()),
          scene->reach({0.62, 0.40, 0.35}, Vector6d::Zero()),
          std::make_shared<JointSpaceRpp>()};
}

Case objectSlot(bool open, double slot_m) {
  auto scene = std::make_shared<fixtures::SlotScene>(fixtures::makeSlotScene(open, slot_m));
  auto space =
      std::make_shared<ObjectPoseSpace>(*scene->world, scene->base(), scene->lower, scene->upper);
  return {open ? "object_slot" : "object_behind_solid_wall",
          scene,
          space,
          std::make_shared<MotionValidator>(*space),
          scene->start,
          scene->goal,
          std::make_shared<ObjectRpp>(*space)};
}

std::vector<std::shared_ptr<const PathPlanner>> plannersFor(const Case& c) {
  return {c.rpp, std::make_shared<RrtConnectPlanner>()};
}

void expectValidSolution(const Case& c, const PlannerResult& result, const std::string& who) {
  ASSERT_TRUE(result.status.ok()) << who << " on " << c.name << ": " << result.status.message;
  ASSERT_GE(result.path.size(), 2u);
  EXPECT_EQ(result.path.front(), c.start) << who;  // exact, not approximately
  EXPECT_EQ(result.path.back(), c.goal) << who;
  EXPECT_EQ(fixtures::firstInvalidSegment(*c.space, result.path), -1) << who << " on " << c.name;
  EXPECT_GT(result.stats.collision_checks, 0);
}

class PlannerConformance : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { ompl::msg::setLogLevel(ompl::msg::LOG_NONE); }
};

TEST_F(PlannerConformance, SolvesEasyAndNarrowPassageProblems) {
  // A slot 20 cm square for a 30 cm bar: it must turn to within ~40 deg of the slot normal.
  for (const Case& c : {robotBox(), humanTable(), objectSlot(true, 0.20)}) {
    for (const auto& planner : plannersFor(c)) {
      const PlannerResult result = planner->solve(c.problem(1), {.time_limit_s = 10.0});
      expectValidSolution(c, result, planner->name());
    }
  }
}

TEST_F(PlannerConformance, RppSolvesTheTightSlot) {
  // 10 cm slot, 5 cm bar: 2.5 cm clearance; OMPL's RRT-Connect does not solve this in 10 s
  // (bench_planner), RPP's NF2 potential leads the bar through.
  const Case c = objectSlot(true, 0.10);
  for (std::uint64_t seed : {1, 2, 3}) {
    expectValidSolution(c, c.rpp->solve(c.problem(seed), {.time_limit_s = 10.0}), "rpp");
  }
}

TEST_F(PlannerConformance, ImpossibleProblemFailsWithinTheLimit) {
  const Case c = objectSlot(false, 0.10);
  for (const auto& planner : plannersFor(c)) {
    const PlannerResult result = planner->solve(c.problem(1), {.time_limit_s = 1.0});
    EXPECT_FALSE(result.status.ok()) << planner->name();
    EXPECT_TRUE(result.status.code == StatusCode::kTimeout ||
                result.status.code == StatusCode::kNoSolution)
        << result.status.message;
    EXPECT_FALSE(result.status.message.empty());
    EXPECT_LT(result.stats.time_s, 1.5) << planner->name();
    EXPECT_TRUE(result.path.empty());
  }
  // An iteration limit alone also stops both.
  for (const auto& planner : plannersFor(c)) {
    const PlannerResult result =
        planner->solve(c.problem(1), {.time_limit_s = 0.0, .max_iterations = 2000});
    EXPECT_FALSE(result.status.ok());
    EXPECT_LE(result.stats.iterations, 2000);
  }
}

TEST_F(PlannerConformance, SameSeedSamePath) {
  for (const Case& c : {humanTable(), objectSlot(true, 0.20)}) {
    for (const auto& planner : plannersFor(c)) {
      const TerminationCondition iterations{.time_limit_s = 0.0, .max_iterations = 1000000};
      const PlannerResult a = planner->solve(c.problem(7), iterations);
      const PlannerResult b = planner->solve(c.problem(7), iterations);
      ASSERT_TRUE(a.status.ok()) << planner->name() << ": " << a.status.message;
      ASSERT_EQ(a.path.size(), b.path.size()) << planner->name();
      for (std::size_t i = 0; i < a.path.size(); ++i) EXPECT_EQ(a.path[i], b.path[i]);
      EXPECT_EQ(a.stats.collision_checks, b.stats.collision_checks);
    }
  }
}

TEST_F(PlannerConformance, StartOrGoalInCollisionNamesTheBodies) {
  Case c = humanTable();
  const auto* scene = static_cast<fixtures::HumanTableScene*>(c.keep_alive.get());
  const Eigen::VectorXd through_table = scene->reach({0.26, 0.42, 0.70});
  for (const auto& planner : plannersFor(c)) {
    PlanningProblem p = c.problem(1);
    p.start = through_table;
    PlannerResult result = planner->solve(p, {.time_limit_s = 1.0});
    EXPECT_EQ(result.status.code, StatusCode::kStartInCollision);
    EXPECT_NE(result.status.message.find("table"), std::string::npos) << result.status.message;
    p = c.problem(1);
    p.goal = through_table;
    result = planner->solve(p, {.time_limit_s = 1.0});
    EXPECT_EQ(result.status.code, StatusCode::kGoalInCollision);
    // Joint limits count as obstacles.
    p = c.problem(1);
    p.goal[HumanArm::kElbowFlexion] = -0.5;
    result = planner->solve(p, {.time_limit_s = 1.0});
    EXPECT_EQ(result.status.code, StatusCode::kGoalInCollision);
    EXPECT_NE(result.status.message.find("ElbowFlexion"), std::string::npos)
        << result.status.message;
  }
}

TEST_F(PlannerConformance, SmootherShortensAndRevalidates) {
  for (const Case& c : {humanTable(), objectSlot(true, 0.10)}) {
    const PlannerResult result = c.rpp->solve(c.problem(3), {.time_limit_s = 10.0});
    ASSERT_TRUE(result.status.ok()) << result.status.message;
    CollisionContext context(c.space->world());
    const PathSmoother smoother;
    const auto smooth = smoother.smooth(*c.validator, context, result.path, 3);
    EXPECT_EQ(smooth.front(), c.start);
    EXPECT_EQ(smooth.back(), c.goal);
    EXPECT_LT(pathLength(*c.space, smooth), 0.5 * pathLength(*c.space, result.path)) << c.name;
    EXPECT_EQ(fixtures::firstInvalidSegment(*c.space, smooth), -1) << c.name;
    EXPECT_EQ(smoother.smooth(*c.validator, context, result.path, 3), smooth);  // deterministic
  }
}

TEST_F(PlannerConformance, RppAcceptHookIsConsultedBeforeEveryInsertedConfiguration) {
  const Case c = objectSlot(true, 0.20);
  const auto& rpp = static_cast<const ObjectRpp&>(*c.rpp);
  // The caller forbids the object origin above z = 0.62 (as a grasp-feasibility test would).
  int calls = 0;
  const RppAcceptHook below = [&](const Eigen::VectorXd&, const Eigen::VectorXd& to, RppMove) {
    ++calls;
    return to[2] <= 0.62;
  };
  const PlannerResult result = rpp.solve(c.problem(1), {.time_limit_s = 10.0}, below);
  ASSERT_TRUE(result.status.ok()) << result.status.message;
  EXPECT_GT(calls, 0);
  for (const auto& q : result.path) EXPECT_LE(q[2], 0.62 + 1e-12);
  const RppAcceptHook never = [](const Eigen::VectorXd& from, const Eigen::VectorXd& to, RppMove) {
    return from == to;  // only the start itself
  };
  const PlannerResult blocked = rpp.solve(c.problem(1), {.time_limit_s = 2.0}, never);
  EXPECT_FALSE(blocked.status.ok());
}

TEST_F(PlannerConformance, DefaultPlannersSolveTheirProblems) {
  const Case transit = humanTable();
  const auto transit_planner = makeTransitPlanner();
  EXPECT_EQ(transit_planner->name(), "rrt_connect");
  expectValidSolution(transit, transit_planner->solve(transit.problem(5), {.time_limit_s = 5.0}),
                      transit_planner->name());
  const Case object = objectSlot(true, 0.10);
  const auto object_planner =
      makeObjectPathPlanner(static_cast<const ObjectPoseSpace&>(*object.space));
  expectValidSolution(object, object_planner->solve(object.problem(5), {.time_limit_s = 5.0}),
                      object_planner->name());
}

}  // namespace
}  // namespace intent::planner
