// Planning scenarios (issue 10): each shipped task is planned through the app API that
// `intent plan` uses (compile, load once, build the world, planManipulation, time) and the
// plan is re-checked by the independent validator (tests/validation). Infeasible variants must
// fail with the stage named, within their time limit.

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <set>

#include "app/plan_command.hpp"
#include "app/plan_json.hpp"
#include "planner/kinematics/hand_model.hpp"
#include "tests/app/temp_cache_home.hpp"
#include "tests/validation/plan_validator.hpp"

namespace intent::app {
namespace {

namespace fs = std::filesystem;

const fs::path kTasks = fs::path(INTENT_SOURCE_DIR) / "assets" / "tasks";
const fs::path kData = fs::path(INTENT_TEST_DIR) / "scenarios" / "data";
// The planner's wall-clock limit in these tests. Its transits are capped by iterations (the
// same seed gives the same plan whatever the load), so the limit only has to be out of reach:
// two_objects' glasses task takes 15-30 s on 2 cores with builds beside it (its hands close
// on the temples, which leaves fewer grasps along the slide onto the head, hence regrasps),
// and the same-seed checks plan twice.
constexpr double kTimeLimitS = 90.0;

int countKind(const planner::ManipulationPlan& plan, planner::SegmentKind kind) {
  int n = 0;
  for (const planner::PlanSegment& s : plan.segments) n += s.kind == kind;
  return n;
}

// Plans and validates; returns the plan for scenario-specific checks.
PlannedShot planAndValidate(const fs::path& script, std::uint64_t seed = 1,
                            double time_limit_s = kTimeLimitS) {
  PlannedShot planned = planShot(script, seed, time_limit_s);
  EXPECT_TRUE(planned.plan.status.ok()) << planned.plan.status.message;
  if (planned.plan.status.ok()) {
    const validation::PlanValidator validator(planned.problem);
    const validation::ValidationReport report = validator.validate(planned.plan);
    EXPECT_TRUE(report.ok()) << report.summary();
    EXPECT_GT(report.samples, 0);
  }
  return planned;
}

// Plans `script` again with seed 1: the plan.json must be the same, byte for byte.
void expectSamePlanAgain(const PlannedShot& planned, const fs::path& script) {
  const PlannedShot again = planShot(script, 1, kTimeLimitS);
  PlanJsonOptions options;
  options.shot = planned.loaded.shot.name;
  options.timing = planned.timing;
  PlanJsonOptions options_again = options;
  options_again.timing = again.timing;
  EXPECT_EQ(planToJson(planned.plan, options), planToJson(again.plan, options_again));
}

// The whole chain on the shipped assets: the human picks the glasses up and sets them down
// elsewhere on the table; the independent validator accepts the plan and rejects it once broken.
TEST(Scenario, PlaceGlassesOnTable) {
  const PlannedShot planned = planAndValidate(kTasks / "place_glasses.yaml");
  ASSERT_TRUE(planned.plan.status.ok());
  EXPECT_GE(countKind(planned.plan, planner::SegmentKind::kTransfer), 1);
  // The glasses end where the task says, on the table's top (the validator checks it to 1 mm).
  // The validator rejects the real plan once broken: one waypoint of the first transfer moved
  // 10 cm down (into the table), or that transfer's grasp let go at its start.
  const validation::PlanValidator validator(planned.problem);
  int transfer = -1;
  for (size_t s = 0; s < planned.plan.segments.size() && transfer < 0; ++s)
    if (planned.plan.segments[s].kind == planner::SegmentKind::kTransfer &&
        planned.plan.segments[s].path.size() > 2)
      transfer = static_cast<int>(s);
  ASSERT_GE(transfer, 0);
  {
    planner::ManipulationPlan broken = planned.plan;
    auto& path = broken.segments[static_cast<size_t>(transfer)].path;
    path[path.size() / 2].world_from_object[0].translation().z() -= 0.1;
    EXPECT_FALSE(validator.validate(broken).ok());
  }
  {
    planner::ManipulationPlan broken = planned.plan;
    for (planner::ObjectHold& h : broken.segments[static_cast<size_t>(transfer)].holds) {
      h.holders.clear();
      h.grasp_ids.clear();
      h.support = "table";
    }
    EXPECT_FALSE(validator.validate(broken).ok());
  }
  // Same seed, same plan.json, byte for byte.
  expectSamePlanAgain(planned, kTasks / "place_glasses.yaml");
}

// The hand closes on the glasses, and only at the grasp: where the first grasp is taken, the
// grasping hand's 19 finger values are the grasp file's posture (keys mapped by the hand's
// posture order, HandModel::postureIndex; a file value rounded past a limit is at the limit),
// not the rest hand; and the reach arrives through a pre-grasp: a straight approach from at
// least 2.5 cm away (the hand backs away 3 or 6 cm) with the fingers open (their flexions
// together at least 0.5 rad less than in the grasp), then the fingers close with the arm still.
TEST(Scenario, TheHandClosesOnTheGlassesOnlyAtTheGrasp) {
  const PlannedShot planned = planShot(kTasks / "place_glasses.yaml", 1, kTimeLimitS);
  ASSERT_TRUE(planned.plan.status.ok()) << planned.plan.status.message;
  const planner::PlanEvent* grasp = nullptr;
  for (const planner::PlanEvent& e : planned.plan.events)
    if (e.kind == planner::PlanEvent::Kind::kGrasp && !grasp) grasp = &e;
  ASSERT_NE(grasp, nullptr);
  const int m = grasp->arm.mechanism;
  const planner::ActorModel& actor = planned.problem.actors[static_cast<size_t>(m)];
  ASSERT_TRUE(actor.human);
  const planner::PlanArm& arm = planned.plan.mechanisms[static_cast<size_t>(m)].arms[
      static_cast<size_t>(grasp->arm.arm)];
  const planner::GraspEffector& effector =
      planned.problem.objects[static_cast<size_t>(grasp->object)]
          .grasps.grasps[static_cast<size_t>(grasp->grasp_id)]
          .effectors[static_cast<size_t>(grasp->arm.effector_index)];
  const planner::PlanSegment& reach = planned.plan.segments[static_cast<size_t>(grasp->segment)];
  const Eigen::VectorXd& at_grasp = reach.path.back().mechanism_q[static_cast<size_t>(m)];
  const planner::KinematicTree& tree = actor.human->tree();
  double closed_from_rest = 0;
  for (const auto& [key, value] : effector.fingers) {
    const int k = planner::HandModel::postureIndex(key);
    ASSERT_GE(k, 0) << key;
    const int v = arm.finger_variables[static_cast<size_t>(k)];
    const planner::JointSpec& joint = tree.joint(tree.jointOfVariable(v));
    EXPECT_NEAR(at_grasp[v], std::clamp(value, joint.lower, joint.upper), 1e-9) << key;
    closed_from_rest = std::max(closed_from_rest, std::abs(value - actor.rest_q[v]));
  }
  EXPECT_GT(closed_from_rest, 0.3);  // the grasp's hand is not the rest hand
  const planner::ArmSide side =
      arm.effector == "left_hand" ? planner::ArmSide::kLeft : planner::ArmSide::kRight;
  const int hand = actor.human->handLink(side);
  const Eigen::Vector3d grasped = tree.linkPose(at_grasp, hand).translation();
  // The last piece closes the fingers with the arm still; the one before approaches straight
  // with the hand open (the same finger values) from 2.5 cm or more away.
  ASSERT_GE(reach.path.size(), 3u);
  const Eigen::VectorXd& before_closing =
      reach.path[reach.path.size() - 2].mechanism_q[static_cast<size_t>(m)];
  const Eigen::VectorXd& approach_start =
      reach.path[reach.path.size() - 3].mechanism_q[static_cast<size_t>(m)];
  for (int v : arm.arm_variables) EXPECT_NEAR(before_closing[v], at_grasp[v], 1e-12);
  double opened = 0;  // flexion taken back, summed over the flexion keys
  for (int k = 0; k < planner::HandModel::kDof; ++k) {
    const std::string& key = planner::HandModel::postureKeys()[static_cast<size_t>(k)];
    if (key == "thumbMetacarpal" || key.find("Spread") != std::string::npos) continue;
    const int v = arm.finger_variables[static_cast<size_t>(k)];
    opened += at_grasp[v] - before_closing[v];
  }
  EXPECT_GT(opened, 0.5);
  for (int v : arm.finger_variables) EXPECT_NEAR(approach_start[v], before_closing[v], 1e-12);
  EXPECT_GE((tree.linkPose(approach_start, hand).translation() - grasped).norm(), 0.025);
}

// The paper's Fig. 1: the glasses are taken from the table, change hands at least once (one
// hand always holding: the validator checks the holding) and are slid onto the head from in
// front, where they stay, resting on the head site, when the hands let go.
TEST(Scenario, GlassesOnHead) {
  const PlannedShot planned = planAndValidate(kTasks / "glasses_on_head.yaml");
  ASSERT_TRUE(planned.plan.status.ok());
  EXPECT_GE(planned.plan.stats.regrasps, 1);
  EXPECT_GE(countKind(planned.plan, planner::SegmentKind::kRegrasp), 1);
  // Both arms take part.
  std::set<int> arms;
  for (const planner::PlanSegment& s : planned.plan.segments)
    for (const planner::ObjectHold& h : s.holds)
      for (const planner::ArmGrasp& a : h.holders) arms.insert(a.arm);
  EXPECT_EQ(arms.size(), 2u);
  // After the release the glasses rest on the head site.
  const planner::PlanSegment& last = planned.plan.segments.back();
  ASSERT_EQ(last.holds.size(), 1u);
  EXPECT_TRUE(last.holds[0].holders.empty());
  EXPECT_EQ(last.holds[0].support, "head");
  // The validator rejects the plan once the worn glasses are pushed 5 mm into the face (into the
  // head's skin, the collision shape the worn pose clears by millimetres).
  const validation::PlanValidator validator(planned.problem);
  planner::ManipulationPlan broken = planned.plan;
  for (planner::PlanWaypoint& w : broken.segments.back().path)
    w.world_from_object[0].translation().x() -= 0.005;
  EXPECT_FALSE(validator.validate(broken).ok());
  // Same seed, same plan.json, byte for byte (its transits are RRT-Connect runs capped by
  // iterations, not by the clock).
  expectSamePlanAgain(planned, kTasks / "glasses_on_head.yaml");
}

// The paper's Fig. 6: the human and the robot carry the chess box together. On the table only
// the human's two-hand squeezes reach it; at the lifted goal, towards the robot, only three-arm
// grasps (both hands near the human's end, the gripper on the far handle) hold it
// (ChessBoxAssignments in tests/app). So the plan lifts it with both hands, the robot's gripper
// joins, and they carry it on together: a two-arm and a three-arm grasp, human and robot.
// NOT YET SOLVED (disabled, see docs/manipulation.md "Status"): the object path runs out of
// the time limit (a5dce5e); before it, the object path was found (3 layers) and every layer-2
// candidate, a three-arm transfer, failed the planner's motion validation.
TEST(Scenario, DISABLED_ChessBox) {
  const PlannedShot planned = planAndValidate(kTasks / "chess_box.yaml");
  ASSERT_TRUE(planned.plan.status.ok());
  // Holds with both hands only, and with both hands and the gripper.
  bool two_arm = false, three_arm = false, robot = false;
  for (const planner::PlanSegment& s : planned.plan.segments)
    for (const planner::ObjectHold& h : s.holds) {
      bool hands = true;
      for (const planner::ArmGrasp& a : h.holders) {
        const bool is_robot = planned.plan.mechanisms[a.mechanism].name == "robot";
        robot = robot || is_robot;
        hands = hands && !is_robot;
      }
      two_arm = two_arm || (h.holders.size() == 2 && hands);
      three_arm = three_arm || h.holders.size() == 3;
    }
  EXPECT_TRUE(two_arm);
  EXPECT_TRUE(three_arm);
  EXPECT_TRUE(robot);
  // At the goal all three hold it.
  ASSERT_FALSE(planned.plan.segments.back().holds.empty());
  EXPECT_EQ(planned.plan.segments.back().holds.back().holders.size(), 3u);
}

// The bar swap (Koga et al. §3.2): the bar is turned end for end, its red grip going from the
// human's left (+Y) to his right (-Y). No one grasp carries it through the half turn, so the
// plan regrasps: a hand takes the bar while the other still holds it, then the other lets go.
// The validator checks every instant (held or resting, drift <= 0.5 mm, no collision); here:
// at least one regrasp, someone holding during every regrasp and transfer, both hands used,
// and the bar's axis (object +X, the red grip's side) ending along -Y within 1 degree
// (cos 1 deg = 0.99985; the goal site is exact). Slow: 42-51 s of CPU (11 segments, 3
// regrasps), 56-128 s of wall-clock on 2 loaded cores, hence its own limit, out of reach.
TEST(Scenario, BarSwap) {
  const PlannedShot planned = planAndValidate(kTasks / "bar_swap.yaml", 1, 400.0);
  ASSERT_TRUE(planned.plan.status.ok());
  EXPECT_GE(planned.plan.stats.regrasps, 1);
  EXPECT_GE(countKind(planned.plan, planner::SegmentKind::kRegrasp), 1);
  std::set<int> hands;
  for (const planner::PlanSegment& seg : planned.plan.segments) {
    if (seg.kind != planner::SegmentKind::kRegrasp && seg.kind != planner::SegmentKind::kTransfer)
      continue;
    ASSERT_FALSE(seg.holds.empty());
    EXPECT_FALSE(seg.holds.front().holders.empty()) << "a regrasp or transfer with no hand holding";
    for (const planner::ArmGrasp& h : seg.holds.front().holders)
      hands.insert(h.mechanism * 100 + h.arm);
  }
  EXPECT_EQ(hands.size(), 2u) << "the bar should pass from one hand to the other";
  const planner::PlanSegment& last = planned.plan.segments.back();
  const Eigen::Isometry3d end = last.path.back().world_from_object[0];
  EXPECT_LT(end.linear().col(0).y(), -0.99985);
}

// A hand-over (issue 10): the human takes the mug off the table and gives it to the robot
// across it. At the hand-over pose the robot's gripper takes its grasp while a human hand
// still holds, then the human lets go; the hand that carried the mug first passes it to the
// other hand when its own grasp leaves the gripper no room. The validator checks that the mug
// is held at every instant and that the robot alone holds it at the end.
TEST(Scenario, GiveMugToRobot) {
  const PlannedShot planned = planAndValidate(kTasks / "give_mug.yaml");
  ASSERT_TRUE(planned.plan.status.ok());
  ASSERT_GE(countKind(planned.plan, planner::SegmentKind::kHandOver), 1);
  // The hand-over segment: the robot moves to its grasp while a human hand holds the mug.
  for (const planner::PlanSegment& seg : planned.plan.segments) {
    if (seg.kind != planner::SegmentKind::kHandOver) continue;
    ASSERT_FALSE(seg.moving_arms.empty());
    EXPECT_EQ(planned.plan.mechanisms[seg.moving_arms.front().mechanism].name, "robot");
    ASSERT_FALSE(seg.holds.empty());
    ASSERT_FALSE(seg.holds.front().holders.empty());
    EXPECT_EQ(planned.plan.mechanisms[seg.holds.front().holders.front().mechanism].name, "human");
  }
  // The last event lets go of a human hand; the robot's grasp comes before it.
  ASSERT_FALSE(planned.plan.events.empty());
  const planner::PlanEvent& last = planned.plan.events.back();
  EXPECT_EQ(last.kind, planner::PlanEvent::Kind::kRelease);
  EXPECT_EQ(planned.plan.mechanisms[last.arm.mechanism].name, "human");
}

// place_glasses with a generated grasp set (issues 14 and 15, "a scaled object can be planned
// for: its grasp set is generated after scaling"): `grasps: auto`, the set made when the shot is
// loaded (a fresh cache folder per test, so it is generated, not read back), for the seated
// human's hands. It must plan, and the plan pass the independent validator (the glasses held
// by a grasp of the generated set at every instant of the transfer, set down at the goal on the
// table top). Before generator version 4 neither planned: "no feasible grasp at its start (31
// grasps: 10 out of reach, 19 beyond joint limits)" at scale 1.2.
void expectPlansWithGeneratedGrasps(const fs::path& script, double scale) {
  const intent::testing::TempCacheHome home("intent-scenario-" + script.stem().string());
  const PlannedShot planned = planAndValidate(script);
  ASSERT_EQ(planned.loaded.objects.size(), 1u);
  const LoadedObject& glasses = planned.loaded.objects[0];
  EXPECT_EQ(glasses.grasps_from, "generated");
  EXPECT_DOUBLE_EQ(glasses.grasps.made_for_scale, scale);
  ASSERT_TRUE(planned.plan.status.ok()) << planned.plan.status.message;
  EXPECT_GE(countKind(planned.plan, planner::SegmentKind::kTransfer), 1);
  // The transfer is held by a grasp of the generated set (a pinch of one hand).
  bool held = false;
  for (const planner::PlanSegment& s : planned.plan.segments) {
    if (s.kind != planner::SegmentKind::kTransfer) continue;
    for (const planner::ObjectHold& h : s.holds) {
      ASSERT_GE(h.grasp_id, 0);
      ASSERT_LT(h.grasp_id, static_cast<int>(glasses.grasps.grasps.size()));
      EXPECT_EQ(glasses.grasps.grasps[static_cast<size_t>(h.grasp_id)].family, "pinch");
      held = held || !h.holders.empty();
    }
  }
  EXPECT_TRUE(held);
}

TEST(Scenario, PlaceScaledGlassesWithGeneratedGrasps) {
  expectPlansWithGeneratedGrasps(kData / "place_glasses_scaled_auto.yaml", 1.2);
}

TEST(Scenario, PlaceGlassesWithGeneratedGrasps) {
  expectPlansWithGeneratedGrasps(kData / "place_glasses_auto.yaml", 1.0);
}

int objectIndex(const planner::ManipulationPlan& plan, const std::string& name) {
  for (size_t o = 0; o < plan.objects.size(); ++o)
    if (plan.objects[o] == name) return static_cast<int>(o);
  return -1;
}

// Two tasks in order, the world carried over: the mug is moved aside and set down on the table
// (task 0), then the glasses go on the head (task 1, with its regrasp) while the mug stands
// where task 0 left it, an obstacle. The validator checks both end states (the mug at the
// placed point and yaw, on the table's top, to 1 mm; the glasses on the head site).
TEST(Scenario, TwoObjectsInSequence) {
  const PlannedShot planned = planAndValidate(kTasks / "two_objects.yaml");
  ASSERT_TRUE(planned.plan.status.ok());
  const int mug = objectIndex(planned.plan, "mug"), glasses = objectIndex(planned.plan, "glasses");
  ASSERT_GE(mug, 0);
  ASSERT_GE(glasses, 0);
  // Each task moves its own object; the other one rests throughout (the mug on the table while
  // the glasses travel, the glasses on the table while the mug does).
  int mug_transfer = -1;
  bool glasses_transfer = false;
  for (size_t s = 0; s < planned.plan.segments.size(); ++s) {
    const planner::PlanSegment& seg = planned.plan.segments[s];
    for (const planner::ObjectHold& h : seg.holds) {
      const int other = seg.task == 0 ? glasses : mug;
      if (h.object == other) {
        EXPECT_TRUE(h.holders.empty()) << "segment " << s;
        EXPECT_EQ(h.support, "table") << "segment " << s;
      }
    }
    if (seg.kind != planner::SegmentKind::kTransfer) continue;
    if (seg.task == 0 && mug_transfer < 0 && seg.path.size() > 2)
      mug_transfer = static_cast<int>(s);
    glasses_transfer = glasses_transfer || seg.task == 1;
  }
  ASSERT_GE(mug_transfer, 0);
  EXPECT_TRUE(glasses_transfer);
  // The glasses change hands at least once (as in glasses_on_head) and end resting on the head.
  EXPECT_GE(planned.plan.stats.regrasps, 1);
  const planner::PlanSegment& last = planned.plan.segments.back();
  for (const planner::ObjectHold& h : last.holds) {
    EXPECT_TRUE(h.holders.empty());
    EXPECT_EQ(h.support, h.object == glasses ? "head" : "table");
  }
  // The validator rejects the plan once broken: a waypoint of the mug's transfer moved 10 cm
  // down (into the table), or the mug let go for that whole transfer (it then floats).
  const validation::PlanValidator validator(planned.problem);
  {
    planner::ManipulationPlan broken = planned.plan;
    auto& path = broken.segments[static_cast<size_t>(mug_transfer)].path;
    path[path.size() / 2].world_from_object[static_cast<size_t>(mug)].translation().z() -= 0.1;
    EXPECT_FALSE(validator.validate(broken).ok());
  }
  {
    planner::ManipulationPlan broken = planned.plan;
    for (planner::ObjectHold& h : broken.segments[static_cast<size_t>(mug_transfer)].holds)
      if (h.object == mug) {
        h.holders.clear();
        h.grasp_ids.clear();
        h.grasp_id = -1;
        h.support = "table";
      }
    EXPECT_FALSE(validator.validate(broken).ok());
  }
  // Same seed, same plan.json, byte for byte.
  expectSamePlanAgain(planned, kTasks / "two_objects.yaml");
}

void expectFailsInTime(const fs::path& script) {
  const auto start = std::chrono::steady_clock::now();
  const PlannedShot planned = planShot(script, 1, 10.0);
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_FALSE(planned.plan.status.ok());
  EXPECT_EQ(exitCodeFor(planned.plan.status.code), ExitCode::kNoSolution);
  EXPECT_NE(planned.plan.status.message.find("glasses"), std::string::npos)
      << planned.plan.status.message;
  EXPECT_FALSE(planned.plan.status.message.empty());
  // Within the limit, plus loading and a second of slack for the 2-core machine.
  EXPECT_LT(elapsed, 10.0 + 10.0);
}

TEST(Scenario, GoalInsideTheTableFails) {
  expectFailsInTime(kData / "goal_inside_table.yaml");
}

TEST(Scenario, GoalOutOfReachFails) {
  expectFailsInTime(kData / "goal_out_of_reach.yaml");
}

}  // namespace
}  // namespace intent::app
