// bench_planner: RPP (the paper's planner) beside OMPL's RRT-Connect on four problems, 20 seeds
// each, with the same validity checking and the same shortcut smoother. Prints one JSON object
// per (problem, planner) with the peer planner's figures from the same run. RPP's time includes
// everything it builds for a solve (the object planner's grid, distance field and NF2 fields,
// also reported apart as setup) and counts against its time limit.
//   build/bench_planner [--seeds N] [--first-seed K] [--time-limit S] [--only PROBLEM]
//                       [--validator sampled|advancing] [--slot M] [--planner rpp|rrt_connect]
//                       [--no-smooth]
//                       [--rpp-escapes K] [--rpp-walk T_MAX] [--rpp-backtracks B]

#include <ompl/util/Console.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "planner/search/object_rpp_planner.hpp"
#include "planner/search/path_smoother.hpp"
#include "planner/search/rpp_planner.hpp"
#include "planner/search/rrt_connect_planner.hpp"
#include "tests/planner/search/planning_fixtures.hpp"

namespace {

using namespace intent::planner;

// One benchmark problem: a space, its validator, the planners to compare.
struct Problem {
  std::string name;
  std::shared_ptr<const ConfigurationSpace> space;
  std::shared_ptr<const MotionValidator> validator;
  Eigen::VectorXd start, goal;
  std::vector<std::shared_ptr<const PathPlanner>> planners;
};

struct Summary {
  std::string planner;
  int runs = 0, solved = 0;
  double median_time_s = 0, p90_time_s = 0, median_length = 0, median_raw_length = 0;
  double median_checks = 0, median_smooth_time_s = 0, median_setup_time_s = 0;
  std::string first_failure;
};

// The object planner as a solve really pays for it: the workspace grid and its distance field
// are built inside every solve, inside the time limit (ObjectRpp builds NF2 inside its solve).
class ObjectRppFromScratch : public PathPlanner {
 public:
  ObjectRppFromScratch(const ObjectPoseSpace& space, ObjectRppSettings settings)
      : space_(space), settings_(std::move(settings)) {}
  std::string name() const override { return "rpp"; }
  PlannerResult solve(const PlanningProblem& problem,
                      const TerminationCondition& termination) const override {
    const ObjectRpp rpp(space_, settings_);
    const double build_s = rpp.buildSeconds();
    TerminationCondition remaining = termination;
    if (remaining.time_limit_s > 0) {
      remaining.time_limit_s = std::max(1e-9, remaining.time_limit_s - build_s);
    }
    PlannerResult result = rpp.solve(problem, remaining);
    result.stats.setup_time_s += build_s;
    result.stats.time_s += build_s;
    return result;
  }

 private:
  const ObjectPoseSpace& space_;
  ObjectRppSettings settings_;
};

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const double pos = q * (v.size() - 1);
  const std::size_t lo = static_cast<std::size_t>(pos);
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (pos - lo) * (v[hi] - v[lo]);
}

bool g_smooth = true;  // --no-smooth: skip the smoother (tuning runs)

Summary run(const Problem& problem, const PathPlanner& planner, int first_seed, int seeds,
            double time_limit) {
  Summary s;
  s.planner = planner.name();
  std::vector<double> times, lengths, raw_lengths, checks, smooth_times, setup_times;
  const PathSmoother smoother;
  for (int seed = first_seed; seed < first_seed + seeds; ++seed) {
    PlanningProblem p{problem.space.get(), problem.validator.get(), problem.start, problem.goal,
                      static_cast<std::uint64_t>(seed)};
    const PlannerResult result =
        planner.solve(p, {.time_limit_s = time_limit, .max_iterations = 0});
    ++s.runs;
    times.push_back(result.stats.time_s);
    setup_times.push_back(result.stats.setup_time_s);
    if (!result.status.ok()) {
      if (s.first_failure.empty()) s.first_failure = result.status.message;
      continue;
    }
    ++s.solved;
    raw_lengths.push_back(pathLength(*problem.space, result.path));
    if (!g_smooth) {
      checks.push_back(static_cast<double>(result.stats.collision_checks));
      continue;
    }
    CollisionContext context(problem.space->world());
    const auto t0 = std::chrono::steady_clock::now();
    const auto smooth = smoother.smooth(*problem.validator, context, result.path, seed);
    smooth_times.push_back(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    lengths.push_back(pathLength(*problem.space, smooth));
    checks.push_back(
        static_cast<double>(result.stats.collision_checks + context.collisionChecks()));
  }
  s.median_time_s = quantile(times, 0.5);
  s.p90_time_s = quantile(times, 0.9);
  s.median_length = quantile(lengths, 0.5);
  s.median_raw_length = quantile(raw_lengths, 0.5);
  s.median_checks = quantile(checks, 0.5);
  s.median_smooth_time_s = quantile(smooth_times, 0.5);
  s.median_setup_time_s = quantile(setup_times, 0.5);
  return s;
}

std::string escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  int seeds = 20, first_seed = 1;
  double time_limit = 1.0;
  MotionValidatorSettings validation;
  std::string only, only_planner;
  double slot_m = 0.10;
  RppSettings rpp_settings;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--no-smooth")) g_smooth = false;
  }
  for (int i = 1; i + 1 < argc; ++i) {
    if (!std::strcmp(argv[i], "--seeds"))
      seeds = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--planner"))
      only_planner = argv[++i];
    else if (!std::strcmp(argv[i], "--first-seed"))
      first_seed = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--validator"))
      validation.use_clearance = !std::strcmp(argv[++i], "advancing");
    else if (!std::strcmp(argv[i], "--time-limit"))
      time_limit = std::atof(argv[++i]);
    else if (!std::strcmp(argv[i], "--only"))
      only = argv[++i];
    else if (!std::strcmp(argv[i], "--slot"))
      slot_m = std::atof(argv[++i]);
    else if (!std::strcmp(argv[i], "--rpp-escapes"))
      rpp_settings.escape_attempts = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--rpp-walk"))
      rpp_settings.max_random_walk_steps = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--rpp-backtracks"))
      rpp_settings.backtrack_limit = std::atoi(argv[++i]);
  }
  ompl::msg::setLogLevel(std::getenv("BENCH_OMPL_LOG") ? ompl::msg::LOG_DEBUG
                                                       : ompl::msg::LOG_NONE);
  const bool describe = argc > 1 && !std::strcmp(argv[argc - 1], "--describe");

  auto human = std::make_shared<fixtures::HumanTableScene>(fixtures::makeHumanTableScene());
  auto robot = std::make_shared<fixtures::RobotBoxScene>(fixtures::makeRobotBoxScene());
  auto slot = std::make_shared<fixtures::SlotScene>(fixtures::makeSlotScene(true, slot_m));
  auto rpp = std::make_shared<JointSpaceRpp>(rpp_settings);
  auto rrt = std::make_shared<RrtConnectPlanner>();

  std::vector<Problem> problems;
  {
    auto space = std::make_shared<ArmJointSpace>(
        *human->world, std::vector<int>{0}, human->state(human->arm->tree().midConfiguration()));
    Problem p{"human_under_over_table",
              space,
              std::make_shared<MotionValidator>(*space, validation),
              human->reach({0.24, 0.33, 0.58}),
              human->reach({0.30, 0.45, 0.95}),
              {rpp, rrt}};
    problems.push_back(p);
  }
  {
    auto space = std::make_shared<ArmJointSpace>(*robot->world, std::vector<int>{0},
                                                 robot->state(Eigen::VectorXd::Zero(6)));
    const Eigen::VectorXd start = robot->reach({0.62, -0.40, 0.35}, Vector6d::Zero());
    const Eigen::VectorXd goal = robot->reach({0.62, 0.40, 0.35}, Vector6d::Zero());
    problems.push_back({"robot_around_box",
                        space,
                        std::make_shared<MotionValidator>(*space, validation),
                        start,
                        goal,
                        {rpp, rrt}});
  }
  {
    auto space =
        std::make_shared<ObjectPoseSpace>(*slot->world, slot->base(), slot->lower, slot->upper);
    ObjectRppSettings object_settings;
    object_settings.rpp = rpp_settings;
    auto object_rpp = std::make_shared<ObjectRppFromScratch>(*space, object_settings);
    problems.push_back({"object_slot",
                        space,
                        std::make_shared<MotionValidator>(*space, validation),
                        slot->start,
                        slot->goal,
                        {object_rpp, rrt}});
  }
  {
    auto space = std::make_shared<ArmJointSpace>(
        *human->world, std::vector<int>{0}, human->state(human->arm->tree().midConfiguration()));
    problems.push_back({"glasses_transit",
                        space,
                        std::make_shared<MotionValidator>(*space, validation),
                        human->reachHandDown({0.42, 0.38, 0.80}),
                        human->reachHandDown({0.18, 0.34, 0.80}),
                        {rpp, rrt}});
  }

  for (const Problem& problem : problems) {
    if (!only.empty() && problem.name != only) continue;
    // Whether the straight segment already solves it (then the obstacles do not matter).
    CollisionContext context(problem.space->world());
    const bool straight = problem.space->isValid(context, problem.start) &&
                          problem.validator->checkMotion(context, problem.start, problem.goal);
    if (describe) {
      std::fprintf(
          stderr, "%s: straight %d start %s goal %s\n", problem.name.c_str(), straight,
          problem.space->explain(context, problem.start, StatusCode::kStartInCollision, "start")
              .message.c_str(),
          problem.space->explain(context, problem.goal, StatusCode::kGoalInCollision, "goal")
              .message.c_str());
      if (auto arm = std::dynamic_pointer_cast<const ArmJointSpace>(problem.space)) {
        const ArmModel& model = problem.space->world().arm(0);
        for (const auto& q : {problem.start, problem.goal}) {
          std::vector<Eigen::Isometry3d> poses;
          model.tree->forwardKinematics(q, poses, model.world_from_root);
          for (int l = 0; l < model.tree->linkCount(); ++l) {
            std::fprintf(stderr, "  %s %.3f %.3f %.3f\n", model.tree->linkName(l).c_str(),
                         poses[l].translation().x(), poses[l].translation().y(),
                         poses[l].translation().z());
          }
        }
      }
      continue;
    }
    std::vector<Summary> summaries;
    for (const auto& planner : problem.planners) {
      if (!only_planner.empty() && planner->name() != only_planner) continue;
      summaries.push_back(run(problem, *planner, first_seed, seeds, time_limit));
    }
    for (std::size_t k = 0; k < summaries.size(); ++k) {
      const Summary& s = summaries[k];
      const Summary& peer = summaries[(k + 1) % summaries.size()];
      std::printf(
          "{\"problem\":\"%s\",\"straight_line_valid\":%s,\"planner\":\"%s\",\"seeds\":%d,\"time_"
          "limit_s\":%.3f,"
          "\"success_rate\":%.3f,\"median_time_s\":%.4f,\"p90_time_s\":%.4f,"
          "\"median_path_length\":%.4f,\"median_raw_path_length\":%.4f,"
          "\"median_collision_checks\":%.0f,\"median_smoothing_time_s\":%.4f,"
          "\"median_setup_time_s\":%.4f,\"first_seed\":%d,\"validator\":\"%s\","
          "\"peer\":\"%s\",\"peer_success_rate\":%.3f,\"peer_median_time_s\":%.4f,"
          "\"peer_p90_time_s\":%.4f,\"peer_median_path_length\":%.4f,"
          "\"peer_median_collision_checks\":%.0f,\"first_failure\":\"%s\"}\n",
          problem.name.c_str(), straight ? "true" : "false", s.planner.c_str(), s.runs, time_limit,
          s.runs ? double(s.solved) / s.runs : 0.0, s.median_time_s, s.p90_time_s, s.median_length,
          s.median_raw_length, s.median_checks, s.median_smooth_time_s, s.median_setup_time_s,
          first_seed, validation.use_clearance ? "advancing" : "sampled", peer.planner.c_str(),
          peer.runs ? double(peer.solved) / peer.runs : 0.0, peer.median_time_s, peer.p90_time_s,
          peer.median_length, peer.median_checks, escape(s.first_failure).c_str());
      std::fflush(stdout);
    }
  }
  return 0;
}
