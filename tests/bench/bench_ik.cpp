// bench_ik: success rate and time per solve of the project's IK solvers and KDL's, on
// the same random reachable hand poses (FK of random in-limit joint vectors).
// One JSON object per line per (solver, arm). Success = position error < 1e-5 m AND
// orientation error < 1e-4 rad AND every joint within its limits, checked by our FK on
// whatever joint vector the solver left (whether or not it claimed success).
// reached_rate: pose within tolerance, limits ignored; answers_within_limits: share of
// the solver's claimed answers that respect every limit.
//
//   build/bench_ik [--poses N] [--seed S] [--skip-nr-jl]

#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_lma.hpp>
#include <kdl/chainiksolverpos_nr_jl.hpp>
#include <kdl/chainiksolvervel_pinv.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

#include "app/diagnostic.hpp"
#include "app/urdf.hpp"
#include "planner/common/random.hpp"
#include "planner/ik/dls_ik.hpp"
#include "planner/ik/human_arm_ik.hpp"
#include "planner/ik/six_r_ik.hpp"
#include "planner/kinematics/human_arm.hpp"
#include "planner/kinematics/kinematic_chain.hpp"
#include "planner/kinematics/puma_arm.hpp"

namespace {

using intent::planner::KinematicChain;
using Clock = std::chrono::steady_clock;

constexpr double kPositionTolerance = 1e-5;     // [m]
constexpr double kOrientationTolerance = 1e-4;  // [rad]

// A solver under test: fills q and returns whether it claims success.
using Solve = std::function<bool(const Eigen::Isometry3d& target, Eigen::VectorXd& q)>;

struct Result {
  std::string solver, arm;
  int poses = 0, claimed = 0, reached = 0, within_limits = 0, success = 0;
  double median_us = 0, p99_us = 0, mean_us = 0;
  double max_success_position_error = 0, max_success_orientation_error = 0;
  std::string extra;  // additional JSON fields
};

KDL::Frame toKdl(const Eigen::Isometry3d& t) {
  const Eigen::Matrix3d& r = t.linear();
  return KDL::Frame(KDL::Rotation(r(0, 0), r(0, 1), r(0, 2), r(1, 0), r(1, 1), r(1, 2), r(2, 0),
                                  r(2, 1), r(2, 2)),
                    KDL::Vector(t.translation().x(), t.translation().y(), t.translation().z()));
}

// The same chain as KDL segments: KDL's joint rotates about a line given in the segment's
// base frame, then applies f_tip; ours applies the origin, then the rotation.
KDL::Chain toKdlChain(const KinematicChain& chain) {
  KDL::Chain out;
  for (int j : chain.joints()) {
    const intent::planner::JointSpec& spec = chain.tree().joint(j);
    const KDL::Frame origin = toKdl(spec.origin);
    const Eigen::Vector3d axis = spec.origin.linear() * spec.axis;
    const KDL::Vector kdl_axis(axis.x(), axis.y(), axis.z());
    switch (spec.type) {
      case intent::planner::JointType::kRevolute:
        out.addSegment(KDL::Segment(
            spec.name, KDL::Joint(spec.name, origin.p, kdl_axis, KDL::Joint::RotAxis), origin));
        break;
      case intent::planner::JointType::kPrismatic:
        out.addSegment(KDL::Segment(
            spec.name, KDL::Joint(spec.name, origin.p, kdl_axis, KDL::Joint::TransAxis), origin));
        break;
      case intent::planner::JointType::kFixed:
        out.addSegment(KDL::Segment(spec.name, KDL::Joint(KDL::Joint::None), origin));
        break;
    }
  }
  return out;
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t i = std::min(v.size() - 1, static_cast<std::size_t>(p * (v.size() - 1) + 0.5));
  return v[i];
}

Result run(const std::string& solver, const std::string& arm, const KinematicChain& chain,
           const std::vector<Eigen::Isometry3d>& targets, const Solve& solve) {
  Result r;
  r.solver = solver;
  r.arm = arm;
  r.poses = static_cast<int>(targets.size());
  std::vector<double> times;
  times.reserve(targets.size());
  Eigen::VectorXd q(chain.dof());
  for (const Eigen::Isometry3d& target : targets) {
    const auto start = Clock::now();
    const bool claimed = solve(target, q);
    const auto stop = Clock::now();
    times.push_back(std::chrono::duration<double, std::micro>(stop - start).count());
    // Every answer is checked, claimed or not: KDL leaves its last iterate in q, and a
    // pose within tolerance counts whatever the return code said.
    r.claimed += claimed;
    const Eigen::Isometry3d reached = chain.tipPose(q);
    const double position = (reached.translation() - target.translation()).norm();
    const double orientation =
        Eigen::AngleAxisd(reached.linear().transpose() * target.linear()).angle();
    const bool at_pose = position < kPositionTolerance && orientation < kOrientationTolerance;
    const bool in_limits = chain.withinLimits(q);
    r.reached += at_pose;
    r.within_limits += claimed && in_limits;
    if (at_pose && in_limits) {
      ++r.success;
      r.max_success_position_error = std::max(r.max_success_position_error, position);
      r.max_success_orientation_error = std::max(r.max_success_orientation_error, orientation);
    }
  }
  r.median_us = percentile(times, 0.5);
  r.p99_us = percentile(times, 0.99);
  double sum = 0;
  for (double t : times) sum += t;
  r.mean_us = times.empty() ? 0 : sum / times.size();
  return r;
}

void print(const Result& r) {
  const double n = std::max(1, r.poses);
  std::printf(
      "{\"bench\":\"ik\",\"solver\":\"%s\",\"arm\":\"%s\",\"poses\":%d,\"success_rate\":%.4f,"
      "\"reached_rate\":%.4f,\"answers_within_limits\":%.4f,\"median_us\":%.2f,\"p99_us\":%.2f,"
      "\"mean_us\":%.2f,\"max_position_error_m\":%.3g,\"max_orientation_error_rad\":%.3g%s}\n",
      r.solver.c_str(), r.arm.c_str(), r.poses, r.success / n, r.reached / n,
      r.claimed > 0 ? static_cast<double>(r.within_limits) / r.claimed : 0.0, r.median_us, r.p99_us,
      r.mean_us, r.max_success_position_error, r.max_success_orientation_error, r.extra.c_str());
  std::fflush(stdout);
}

std::vector<Eigen::Isometry3d> randomTargets(const KinematicChain& chain, int n,
                                             std::uint64_t seed) {
  intent::planner::Random rng(seed);
  std::vector<Eigen::Isometry3d> targets;
  Eigen::VectorXd q(chain.dof());
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < chain.dof(); ++j)
      q[j] = rng.uniform(chain.lowerLimits()[j], chain.upperLimits()[j]);
    targets.push_back(chain.tipPose(q));
  }
  return targets;
}

// KDL's two position solvers, seeded at the middle of the joint ranges.
void runKdl(const std::string& arm, const KinematicChain& chain,
            const std::vector<Eigen::Isometry3d>& targets, bool nr_jl) {
  const KDL::Chain kdl_chain = toKdlChain(chain);
  const int n = chain.dof();
  KDL::JntArray seed(n), out(n), lower(n), upper(n);
  for (int j = 0; j < n; ++j) {
    lower(j) = chain.lowerLimits()[j];
    upper(j) = chain.upperLimits()[j];
    seed(j) = 0.5 * (lower(j) + upper(j));
  }
  const auto copy = [&](Eigen::VectorXd& q) {
    for (int j = 0; j < n; ++j) q[j] = out(j);
  };
  {
    // Unit weights (the default weighs orientation 0.01) so that its stopping test, error
    // norm < 1e-5, implies the success criterion; 500 iterations (default).
    Eigen::Matrix<double, 6, 1> weights = Eigen::Matrix<double, 6, 1>::Ones();
    KDL::ChainIkSolverPos_LMA lma(kdl_chain, weights, 1e-5, 500);
    print(run("kdl_lma", arm, chain, targets, [&](const Eigen::Isometry3d& t, Eigen::VectorXd& q) {
      const bool ok = lma.CartToJnt(seed, toKdl(t), out) >= 0;
      copy(q);
      return ok;
    }));
  }
  if (nr_jl) {
    KDL::ChainFkSolverPos_recursive fk(kdl_chain);
    KDL::ChainIkSolverVel_pinv vel(kdl_chain);
    KDL::ChainIkSolverPos_NR_JL nr(kdl_chain, lower, upper, fk, vel);  // 100 iterations, eps 1e-6
    print(
        run("kdl_nr_jl", arm, chain, targets, [&](const Eigen::Isometry3d& t, Eigen::VectorXd& q) {
          const bool ok = nr.CartToJnt(seed, toKdl(t), out) >= 0;
          copy(q);
          return ok;
        }));
  }
}

// The 6R closed form (all solutions timed), DLS and KDL on one PUMA-like chain.
bool benchSixR(const std::string& arm, const KinematicChain& chain, int poses, std::uint64_t seed,
               bool nr_jl) {
  using namespace intent::planner;
  const std::vector<Eigen::Isometry3d> targets = randomTargets(chain, poses, seed);
  SixRGeometry geometry;
  if (!extractSixRGeometry(chain, geometry).ok()) return false;
  const SixRIk ik(geometry);
  const Vector6d middle = Vector6d(0.5 * (chain.lowerLimits() + chain.upperLimits()));
  SixRSolutions solutions;
  double worst_all = 0;
  long total_solutions = 0;
  Result closed = run("intent_six_r_closed_form", arm, chain, targets,
                      [&](const Eigen::Isometry3d& t, Eigen::VectorXd& q) {
                        ik.solveAll(t, middle, solutions);
                        if (solutions.count == 0) return false;
                        q = solutions.q[0];
                        return true;
                      });
  // Accuracy of every returned solution (outside the timed loop).
  for (const Eigen::Isometry3d& t : targets) {
    ik.solveAll(t, middle, solutions);
    total_solutions += solutions.count;
    for (int k = 0; k < solutions.count; ++k) {
      const Eigen::Isometry3d reached = chain.tipPose(solutions.q[k]);
      worst_all = std::max(
          worst_all, (reached.translation() - t.translation()).norm() +
                         Eigen::AngleAxisd(reached.linear().transpose() * t.linear()).angle());
    }
  }
  char extra[160];
  std::snprintf(
      extra, sizeof extra,
      ",\"timed\":\"all solutions\",\"mean_solutions\":%.3f,\"max_error_all_solutions\":%.3g",
      static_cast<double>(total_solutions) / std::max(1, poses), worst_all);
  closed.extra = extra;
  print(closed);
  const DlsIk dls(chain);
  print(run("intent_dls", arm, chain, targets, [&](const Eigen::Isometry3d& t, Eigen::VectorXd& q) {
    return dls.solve(t, Eigen::VectorXd(middle), q).ok();
  }));
  runKdl(arm, chain, targets, nr_jl);
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  int poses = 10000;
  std::uint64_t seed = 2024;
  bool nr_jl = true;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--poses") && i + 1 < argc) {
      poses = std::atoi(argv[++i]);
    } else if (!std::strcmp(argv[i], "--seed") && i + 1 < argc) {
      seed = std::strtoull(argv[++i], nullptr, 10);
    } else if (!std::strcmp(argv[i], "--skip-nr-jl")) {
      nr_jl = false;
    } else {
      std::fprintf(stderr, "usage: bench_ik [--poses N] [--seed S] [--skip-nr-jl]\n");
      return 2;
    }
  }
  using namespace intent::planner;

  // The human arm (1.75 m human, right side, REFERENCE §2 limits).
  {
    const HumanArm arm(
        HumanArmParameters::fromStature(1.75, ArmSide::kRight, Eigen::Isometry3d::Identity()));
    const KinematicChain chain(arm.tree(), 0, arm.handLink());
    const std::vector<Eigen::Isometry3d> targets = randomTargets(chain, poses, seed);
    const HumanArmIk ik(arm);
    HumanArmIkSolution solution;
    int refined = 0;
    Result human = run("intent_human_arm_ik", "human_arm_7dof", chain, targets,
                       [&](const Eigen::Isometry3d& t, Eigen::VectorXd& q) {
                         const bool ok = ik.solve(t, solution).ok();
                         refined += solution.refinement_iterations > 0;
                         q = solution.q;
                         return ok;
                       });
    human.extra = ",\"used_final_adjustment\":" + std::to_string(refined);
    print(human);
    const DlsIk dls(chain);
    const Eigen::VectorXd middle = 0.5 * (chain.lowerLimits() + chain.upperLimits());
    print(run("intent_dls", "human_arm_7dof", chain, targets,
              [&](const Eigen::Isometry3d& t, Eigen::VectorXd& q) {
                return dls.solve(t, middle, q).ok();
              }));
    runKdl("human_arm_7dof", chain, targets, nr_jl);
  }

  // The PUMA 560 (Craig's geometry, manual limits), built from its DH numbers.
  {
    const KinematicTree tree = buildPumaTree(PumaParameters::puma560());
    const KinematicChain chain(tree, 0, tree.findLink("arm_flange"));
    if (!benchSixR("puma560", chain, poses, seed + 1, nr_jl)) return 1;
  }
  // The shipped robot, read from its URDF (base_link -> tool frame between the fingers).
  {
    const std::string path = std::string(INTENT_SOURCE_DIR) + "/assets/robots/arm6/arm6.urdf";
    try {
      const KinematicTree tree = intent::app::toKinematicTree(intent::app::parseUrdfFile(path));
      const KinematicChain chain(tree, 0, tree.findLink("tool"));
      if (!benchSixR("arm6_urdf", chain, poses, seed + 2, nr_jl)) return 1;
    } catch (const intent::app::InputError& e) {
      std::fprintf(stderr, "bench_ik: arm6 skipped: %s\n", e.format().c_str());
    }
  }
  return 0;
}
