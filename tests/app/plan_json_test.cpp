// plan.json: writing is deterministic and complete (a hand-built plan with two mechanisms, an
// object, timing, events and totals reads back equal), and reading rejects broken files with
// FILE:LINE:COL or the JSON pointer of the bad field.

#include "app/plan_json.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "app/diagnostic.hpp"

namespace intent::app {
namespace {

using planner::ArmGrasp;
using planner::ManipulationPlan;

ManipulationPlan samplePlan() {
  ManipulationPlan plan;
  plan.seed = 42;
  planner::PlanMechanism human;
  human.name = "human";
  human.kind = planner::MechanismKind::kHuman;
  human.variable_names = {"chairSwivel", "leftShoulderYaw", "leftElbowFlexion"};
  human.swivel_variable = 0;
  human.arms.push_back({"human.left", "left_hand", {1, 2}, {}, 5});
  planner::PlanMechanism robot;
  robot.name = "robot";
  robot.kind = planner::MechanismKind::kRobot;
  robot.variable_names = {"joint1", "finger1_joint"};
  robot.arms.push_back({"robot", "gripper", {0}, {1}, 3});
  plan.mechanisms = {human, robot};
  plan.objects = {"mug"};

  auto waypoint = [](double s) {
    planner::PlanWaypoint w;
    w.mechanism_q = {Eigen::Vector3d(0.1 * s, -1.0 / 3.0, 2.0 + s), Eigen::Vector2d(s, 0.25)};
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = Eigen::AngleAxisd(0.3 + s, Eigen::Vector3d(1, 2, 3).normalized()).matrix();
    pose.translation() = Eigen::Vector3d(0.5, -0.1 * s, 0.75);
    w.world_from_object = {pose};
    return w;
  };
  planner::PlanSegment transit;
  transit.kind = planner::SegmentKind::kTransit;
  transit.task = 0;
  transit.moving_arms = {ArmGrasp{0, 0, -1}};
  transit.assignment.grasp_id = 7;
  transit.assignment.arms = {ArmGrasp{0, 0, 0}};
  transit.assignment.ik_branches = {0};
  planner::ObjectHold rest;
  rest.object = 0;
  rest.support = "table";
  transit.holds = {rest};
  transit.path = {waypoint(0), waypoint(0.5)};
  planner::PlanSegment handover = transit;
  handover.kind = planner::SegmentKind::kHandOver;
  handover.moving_arms = {ArmGrasp{1, 0, -1}};
  handover.assignment.grasp_id = 3;
  handover.assignment.arms = {ArmGrasp{1, 0, 0}};
  handover.assignment.ik_branches = {5};
  planner::ObjectHold held;
  held.object = 0;
  held.grasp_id = 7;
  held.holders = {ArmGrasp{0, 0, 0}};
  handover.holds = {held};
  handover.path = {waypoint(0.5), waypoint(0.75), waypoint(1)};
  plan.segments = {transit, handover};
  planner::PlanEvent grasp;
  grasp.kind = planner::PlanEvent::Kind::kGrasp;
  grasp.segment = 0;
  grasp.object = 0;
  grasp.arm = ArmGrasp{0, 0, 0};
  grasp.grasp_id = 7;
  grasp.effector_from_object =
      Eigen::Translation3d(0, 0.02, -0.1) * Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitY());
  plan.events = {grasp};
  plan.stats.regrasps = 1;
  plan.stats.collision_checks = 123456789012;
  plan.stats.ik_calls = 987;
  plan.stats.object_path_s = 0.25;
  plan.stats.layer_search_s = 0.125;
  plan.stats.transit_s = 1.5;
  plan.stats.total_s = 2.0;
  return plan;
}

PlanJsonOptions sampleOptions() {
  PlanJsonOptions options;
  options.shot = "hand_over";
  options.timing = {{0, 0.0, 1.25}, {1, 1.25, 2.5}};
  return options;
}

void expectPoseNear(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  EXPECT_LT((a.translation() - b.translation()).norm(), 1e-15);
  EXPECT_LT((a.linear() - b.linear()).norm(), 1e-14);
}

TEST(PlanJson, RoundTripKeepsEveryField) {
  const ManipulationPlan plan = samplePlan();
  PlanJsonOptions options = sampleOptions();
  options.planning_times = true;
  const PlanJsonFile back = planFromJson(planToJson(plan, options), "plan.json");
  const ManipulationPlan& p = back.plan;
  EXPECT_EQ(p.seed, 42u);
  EXPECT_TRUE(p.status.ok());
  ASSERT_EQ(p.mechanisms.size(), 2u);
  EXPECT_EQ(p.mechanisms[0].variable_names, plan.mechanisms[0].variable_names);
  EXPECT_EQ(p.mechanisms[0].swivel_variable, 0);
  EXPECT_EQ(p.mechanisms[1].kind, planner::MechanismKind::kRobot);
  EXPECT_EQ(p.mechanisms[1].arms[0].finger_variables, std::vector<int>{1});
  EXPECT_EQ(p.mechanisms[1].arms[0].effector_link, 3);
  ASSERT_EQ(p.segments.size(), 2u);
  EXPECT_EQ(p.segments[1].kind, planner::SegmentKind::kHandOver);
  EXPECT_EQ(p.segments[1].assignment.grasp_id, 3);
  EXPECT_EQ(p.segments[1].assignment.ik_branches, std::vector<int>{5});
  EXPECT_EQ(p.segments[1].moving_arms[0].mechanism, 1);
  EXPECT_EQ(p.segments[1].holds[0].holders[0].arm, 0);
  EXPECT_EQ(p.segments[1].holds[0].grasp_id, 7);
  EXPECT_EQ(p.segments[0].holds[0].support, "table");
  for (size_t s = 0; s < plan.segments.size(); ++s) {
    ASSERT_EQ(p.segments[s].path.size(), plan.segments[s].path.size());
    for (size_t w = 0; w < plan.segments[s].path.size(); ++w) {
      for (size_t m = 0; m < 2; ++m)  // joint values are exact: shortest round-trip doubles
        EXPECT_EQ(p.segments[s].path[w].mechanism_q[m], plan.segments[s].path[w].mechanism_q[m]);
      expectPoseNear(p.segments[s].path[w].world_from_object[0],
                     plan.segments[s].path[w].world_from_object[0]);
    }
  }
  ASSERT_EQ(p.events.size(), 1u);
  EXPECT_EQ(p.events[0].grasp_id, 7);
  expectPoseNear(p.events[0].effector_from_object, plan.events[0].effector_from_object);
  EXPECT_EQ(p.stats.collision_checks, 123456789012);
  EXPECT_EQ(p.stats.ik_calls, 987);
  EXPECT_EQ(p.stats.regrasps, 1);
  EXPECT_DOUBLE_EQ(p.stats.transit_s, 1.5);
  EXPECT_EQ(back.options.shot, "hand_over");
  ASSERT_EQ(back.options.timing.size(), 2u);
  EXPECT_DOUBLE_EQ(back.options.timing[1].start_s, 1.25);
  EXPECT_DOUBLE_EQ(back.options.timing[1].duration_s, 2.5);
  EXPECT_TRUE(back.options.planning_times);
}

// Timed events (issue 11: grasp/release with their frame in plan.json) read back; untimed
// plans write neither time_s nor frame.
TEST(PlanJson, TimedEventsKeepTheirTimeAndFrame) {
  const ManipulationPlan plan = samplePlan();
  PlanJsonOptions options = sampleOptions();
  planner::TimedEvent timed;
  timed.event = plan.events[0];
  timed.time_s = 1.25;
  timed.frame = 31;
  options.events = {timed};
  const std::string text = planToJson(plan, options);
  EXPECT_NE(text.find("\"frame\": 31"), std::string::npos) << text;
  const PlanJsonFile back = planFromJson(text, "plan.json");
  ASSERT_EQ(back.options.events.size(), 1u);
  EXPECT_DOUBLE_EQ(back.options.events[0].time_s, 1.25);
  EXPECT_EQ(back.options.events[0].frame, 31);
  EXPECT_EQ(back.options.events[0].event.segment, 0);
  const std::string untimed = planToJson(plan, sampleOptions());
  EXPECT_EQ(untimed.find("\"frame\""), std::string::npos);
  EXPECT_TRUE(planFromJson(untimed, "plan.json").options.events.empty());
}

TEST(PlanJson, SameInputSameBytesAndNoWallClockByDefault) {
  const std::string a = planToJson(samplePlan(), sampleOptions());
  const std::string b = planToJson(samplePlan(), sampleOptions());
  EXPECT_EQ(a, b);
  EXPECT_EQ(a.find("planning_time_s"), std::string::npos);
  PlanJsonOptions with_times = sampleOptions();
  with_times.planning_times = true;
  EXPECT_NE(planToJson(samplePlan(), with_times).find("\"planning_time_s\""), std::string::npos);
}

TEST(PlanJson, FailedPlansKeepTheirStage) {
  ManipulationPlan plan = samplePlan();
  plan.status = planner::Status::failure(planner::StatusCode::kNoSolution,
                                         "glasses: object path: no path within 30 s");
  const PlanJsonFile back = planFromJson(planToJson(plan, {}), "plan.json");
  EXPECT_EQ(back.plan.status.code, planner::StatusCode::kNoSolution);
  EXPECT_EQ(back.plan.status.message, "glasses: object path: no path within 30 s");
}

std::string errorOf(const std::string& text) {
  try {
    planFromJson(text, "p.json");
  } catch (const InputError& e) {
    return e.format();
  }
  return "(no error)";
}

TEST(PlanJson, SyntaxErrorsHaveLineAndColumn) {
  EXPECT_EQ(errorOf("{\n  \"format\": \"intent-plan\",\n  \"version\": 1,,\n}")
                .rfind("p.json:3:16: error: not valid JSON", 0),
            0u)
      << errorOf("{\n  \"format\": \"intent-plan\",\n  \"version\": 1,,\n}");
}

TEST(PlanJson, FieldErrorsNameThePointer) {
  const std::string good = planToJson(samplePlan(), sampleOptions());
  auto replaced = [&](const std::string& from, const std::string& to) {
    std::string text = good;
    const size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return text.replace(at, from.size(), to);
  };
  EXPECT_NE(errorOf(replaced("\"intent-plan\"", "\"x\"")).find("/format"), std::string::npos);
  EXPECT_NE(errorOf(replaced("\"arm\": \"robot\"", "\"arm\": \"robt\""))
                .find("/segments/1/moving_arms/0/arm: mechanism 'robot' has no arm 'robt'"),
            std::string::npos)
      << errorOf(replaced("\"arm\": \"robot\"", "\"arm\": \"robt\""));
  EXPECT_NE(errorOf(replaced("\"kind\": \"hand_over\"", "\"kind\": \"swap\""))
                .find("/segments/1/kind: expected transit, transfer, regrasp or hand_over"),
            std::string::npos);
  EXPECT_NE(errorOf(replaced("\"seed\": 42", "\"seed\": -1")).find("/seed"), std::string::npos);
  EXPECT_NE(errorOf(replaced("\"ik_calls\": 987", "\"ik_call\": 987"))
                .find("/totals: missing field 'ik_calls'"),
            std::string::npos);
}

TEST(PlanJson, WritesAndReadsAFile) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / "intent_plan_json_test";
  std::filesystem::create_directories(dir);
  const std::filesystem::path file = dir / "plan.json";
  writePlanJson(file, samplePlan(), sampleOptions());
  EXPECT_EQ(readPlanJson(file).plan.segments.size(), 2u);
  EXPECT_THROW(readPlanJson(dir / "missing.json"), InputError);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace intent::app
