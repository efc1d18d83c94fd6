// bench_ik: success rate and time per solve of the project's IK solvers and KDL's, on
// the same random reachable hand poses (FK of random in-limit joint vectors).
// One JSON object per line per (solver, arm). Success = position error < 1e-5 m AND
// orientation error < 1e-4 rad AND every joint within its limits, checked by our FK on
// whatever joint vector the solver left (whether or not it claimed success), after wrapping
// each revolute joint into its limits by whole turns where that is possible.
// reached_rate: pose within tolerance, limits ignored; answers_within_limits: share of
// the solver's claimed answers that respect every limit.
// Fairness: every seeded solver (KDL's LMA and NR_JL, our DLS) runs under the same wall-time
// budget per pose (TRAC-IK's published 5 ms) with random restarts (TRAC-IK's "KDL-RR"): the
// middle of the ranges first, then uniform in-limit seeds, until it succeeds. trac_ik_style
// races KDL-RR against an SQP solve (NLopt SLSQP, joint limits as bounds, sum of squared
// Cartesian errors) on two threads, first answer wins, TRAC-IK's settings (5 ms, 1e-5).
//
//   build/bench_ik [--poses N] [--seed S] [--budget-ms MS] [--skip-nr-jl]

#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_lma.hpp>
#include <kdl/chainiksolverpos_nr_jl.hpp>
#include <kdl/chainiksolvervel_pinv.hpp>

#include <nlopt.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <memory>
#include <numbers>
#include <string>
#include <thread>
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
// A solver started from a seed.
using SeededSolve = std::function<bool(const Eigen::Isometry3d& target, const Eigen::VectorXd& seed,
                                       Eigen::VectorXd& q)>;

double g_budget_s = 0.005;  // wall-time budget per pose (TRAC-IK's published timeout)

// Each revolute joint moved into its limits by whole turns where some turn fits.
void wrapIntoLimits(const KinematicChain& chain, Eigen::VectorXd& q) {
  const double turn = 2.0 * std::numbers::pi;
  for (int j = 0; j < chain.dof(); ++j) {
    const auto& spec = chain.tree().joint(chain.joints()[j]);
    if (spec.type != intent::planner::JointType::kRevolute) continue;
    const double lo = chain.lowerLimits()[j], hi = chain.upperLimits()[j];
    if (q[j] >= lo && q[j] <= hi) continue;
    const double shifted = q[j] + turn * std::ceil((lo - q[j]) / turn);  // smallest >= lo
    if (shifted <= hi) q[j] = shifted;
  }
}

// The success test every solver is judged by (after wrapping q).
bool succeeded(const KinematicChain& chain, const Eigen::Isometry3d& target, Eigen::VectorXd& q) {
  wrapIntoLimits(chain, q);
  const Eigen::Isometry3d reached = chain.tipPose(q);
  return (reached.translation() - target.translation()).norm() < kPositionTolerance &&
         Eigen::AngleAxisd(reached.linear().transpose() * target.linear()).angle() <
             kOrientationTolerance &&
         chain.withinLimits(q);
}

// Random restarts under the time budget: the middle of the ranges first, then uniform
// in-limit seeds, until an answer succeeds, the budget is spent or `stop` is raised.
bool solveWithRestarts(const KinematicChain& chain, const SeededSolve& solve,
                       const Eigen::Isometry3d& target, Eigen::VectorXd& q,
                       intent::planner::Random& rng, Clock::time_point deadline,
                       const std::atomic<bool>* stop = nullptr) {
  Eigen::VectorXd seed = 0.5 * (chain.lowerLimits() + chain.upperLimits());
  Eigen::VectorXd answer(chain.dof());
  bool first = true;
  while (first || (Clock::now() < deadline && !(stop && stop->load()))) {
    first = false;
    solve(target, seed, answer);
    if (succeeded(chain, target, answer)) {
      q = answer;
      return true;
    }
    q = answer;
    for (int j = 0; j < chain.dof(); ++j) {
      seed[j] = rng.uniform(chain.lowerLimits()[j], chain.upperLimits()[j]);
    }
  }
  return false;
}

// Restarted solver under the budget, as a Solve.
Solve restarted(const KinematicChain& chain, SeededSolve solve, std::uint64_t seed) {
  auto rng = std::make_shared<intent::planner::Random>(seed);
  return [&chain, solve = std::move(solve), rng](const Eigen::Isometry3d& t, Eigen::VectorXd& q) {
    const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                             std::chrono::duration<double>(g_budget_s));
    return solveWithRestarts(chain, solve, t, q, *rng, deadline);
  };
}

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
    wrapIntoLimits(chain, q);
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

// The SQP half of TRAC-IK: NLopt's SLSQP over the joint box (limits as bounds), minimising the
// sum of squared Cartesian errors (TRAC-IK's "SumSq"), gradient by forward differences.
class SqpIk {
 public:
  explicit SqpIk(const KinematicChain& chain) : chain_(chain) {}
  // From `seed`, at most until `deadline`; stops early when `stop` is raised.
  bool solve(const Eigen::Isometry3d& target, const Eigen::VectorXd& seed, Eigen::VectorXd& q,
             Clock::time_point deadline, const std::atomic<bool>* stop) const {
    const int n = chain_.dof();
    nlopt::opt opt(nlopt::LD_SLSQP, n);
    std::vector<double> lo(chain_.lowerLimits().data(), chain_.lowerLimits().data() + n);
    std::vector<double> hi(chain_.upperLimits().data(), chain_.upperLimits().data() + n);
    opt.set_lower_bounds(lo);
    opt.set_upper_bounds(hi);
    Data data{this, &target, stop};
    opt.set_min_objective(&SqpIk::objective, &data);
    opt.set_stopval(kPositionTolerance * kPositionTolerance * 1e-2);
    opt.set_xtol_abs(1e-10);
    opt.set_maxtime(std::max(1e-6, std::chrono::duration<double>(deadline - Clock::now()).count()));
    std::vector<double> x(seed.data(), seed.data() + n);
    for (int j = 0; j < n; ++j) x[j] = std::clamp(x[j], lo[j], hi[j]);
    double value = 0;
    try {
      opt.optimize(x, value);
    } catch (const std::exception&) {
      // roundoff-limited or forced stop: keep the last iterate
    }
    q = Eigen::Map<const Eigen::VectorXd>(x.data(), n);
    return true;
  }

 private:
  struct Data {
    const SqpIk* self;
    const Eigen::Isometry3d* target;
    const std::atomic<bool>* stop;
  };
  double error(const Eigen::Isometry3d& target, const double* x) const {
    const Eigen::Isometry3d tip =
        chain_.tipPose(Eigen::Map<const Eigen::VectorXd>(x, chain_.dof()));
    const Eigen::AngleAxisd rotation(target.linear() * tip.linear().transpose());
    return (target.translation() - tip.translation()).squaredNorm() +
           (rotation.angle() * rotation.angle());
  }
  static double objective(unsigned n, const double* x, double* grad, void* raw) {
    const Data& data = *static_cast<const Data*>(raw);
    if (data.stop && data.stop->load()) throw nlopt::forced_stop();
    const double f = data.self->error(*data.target, x);
    if (grad != nullptr) {
      std::vector<double> probe(x, x + n);
      for (unsigned j = 0; j < n; ++j) {
        const double h = 1e-8;
        probe[j] = x[j] + h;
        grad[j] = (data.self->error(*data.target, probe.data()) - f) / h;
        probe[j] = x[j];
      }
    }
    return f;
  }
  const KinematicChain& chain_;
};

// KDL's solvers (LMA; NR_JL = TRAC-IK's KDL-RR) and the TRAC-IK-style race, every one under the
// same budget with random restarts.
void runKdl(const std::string& arm, const KinematicChain& chain,
            const std::vector<Eigen::Isometry3d>& targets, bool nr_jl) {
  const KDL::Chain kdl_chain = toKdlChain(chain);
  const int n = chain.dof();
  KDL::JntArray lower(n), upper(n);
  for (int j = 0; j < n; ++j) {
    lower(j) = chain.lowerLimits()[j];
    upper(j) = chain.upperLimits()[j];
  }
  // A KDL solver as a SeededSolve (KDL leaves its last iterate in `out`).
  const auto kdl = [n](auto& solver) {
    return
        [n, &solver](const Eigen::Isometry3d& t, const Eigen::VectorXd& seed, Eigen::VectorXd& q) {
          KDL::JntArray in(n), out(n);
          for (int j = 0; j < n; ++j) in(j) = seed[j];
          const bool ok = solver.CartToJnt(in, toKdl(t), out) >= 0;
          for (int j = 0; j < n; ++j) q[j] = out(j);
          return ok;
        };
  };
  char extra[96];
  std::snprintf(extra, sizeof extra, ",\"budget_ms\":%.1f,\"restarts\":true", 1e3 * g_budget_s);
  {
    // Unit weights (the default weighs orientation 0.01) so that its stopping test, error
    // norm < 1e-5, implies the success criterion; 500 iterations (default).
    Eigen::Matrix<double, 6, 1> weights = Eigen::Matrix<double, 6, 1>::Ones();
    KDL::ChainIkSolverPos_LMA lma(kdl_chain, weights, 1e-5, 500);
    Result r = run("kdl_lma_rr", arm, chain, targets, restarted(chain, kdl(lma), 11));
    r.extra = extra;
    print(r);
  }
  if (!nr_jl) return;
  KDL::ChainFkSolverPos_recursive fk(kdl_chain);
  KDL::ChainIkSolverVel_pinv vel(kdl_chain);
  KDL::ChainIkSolverPos_NR_JL nr(kdl_chain, lower, upper, fk, vel, 100, 1e-5);  // TRAC-IK eps
  {
    Result r = run("kdl_nr_jl_rr", arm, chain, targets, restarted(chain, kdl(nr), 12));
    r.extra = extra;
    print(r);
  }
  {
    // TRAC-IK as its README describes it: KDL-RR and SQP on two threads, first answer wins.
    // The NR solver object is per thread (KDL solvers keep scratch).
    KDL::ChainFkSolverPos_recursive fk2(kdl_chain);
    KDL::ChainIkSolverVel_pinv vel2(kdl_chain);
    KDL::ChainIkSolverPos_NR_JL nr2(kdl_chain, lower, upper, fk2, vel2, 100, 1e-5);
    const SqpIk sqp(chain);
    intent::planner::Random rng_kdl(13), rng_sqp(14);
    int sqp_wins = 0;
    const SeededSolve kdl_rr = kdl(nr2);
    Result r = run(
        "trac_ik_style", arm, chain, targets, [&](const Eigen::Isometry3d& t, Eigen::VectorXd& q) {
          const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                                   std::chrono::duration<double>(g_budget_s));
          std::atomic<bool> done{false};
          Eigen::VectorXd q_kdl(n), q_sqp(n);
          bool ok_sqp = false;
          std::thread other([&] {
            const SeededSolve solve = [&](const Eigen::Isometry3d& target,
                                          const Eigen::VectorXd& seed, Eigen::VectorXd& out) {
              return sqp.solve(target, seed, out, deadline, &done);
            };
            ok_sqp = solveWithRestarts(chain, solve, t, q_sqp, rng_sqp, deadline, &done);
            if (ok_sqp) done = true;
          });
          const bool ok_kdl = solveWithRestarts(chain, kdl_rr, t, q_kdl, rng_kdl, deadline, &done);
          if (ok_kdl) done = true;
          other.join();
          // First answer wins; when both finished, the KDL answer is taken.
          if (!ok_kdl && ok_sqp) ++sqp_wins;
          q = (!ok_kdl && ok_sqp) ? q_sqp : q_kdl;
          return ok_kdl || ok_sqp;
        });
    r.extra = std::string(extra) + ",\"sqp_answers\":" + std::to_string(sqp_wins);
    print(r);
  }
}

// Our DLS, one attempt per seed, restarted under the same budget as the KDL solvers.
void runDls(const std::string& arm, const KinematicChain& chain,
            const std::vector<Eigen::Isometry3d>& targets) {
  intent::planner::DlsIkOptions options;
  options.max_attempts = 1;
  const intent::planner::DlsIk dls(chain, options);
  Result r = run("intent_dls_rr", arm, chain, targets,
                 restarted(
                     chain,
                     [&](const Eigen::Isometry3d& t, const Eigen::VectorXd& seed,
                         Eigen::VectorXd& q) { return dls.solve(t, seed, q).ok(); },
                     10));
  char extra[96];
  std::snprintf(extra, sizeof extra, ",\"budget_ms\":%.1f,\"restarts\":true", 1e3 * g_budget_s);
  r.extra = extra;
  print(r);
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
  runDls(arm, chain, targets);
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
    } else if (!std::strcmp(argv[i], "--budget-ms") && i + 1 < argc) {
      g_budget_s = 1e-3 * std::atof(argv[++i]);
    } else if (!std::strcmp(argv[i], "--skip-nr-jl")) {
      nr_jl = false;
    } else {
      std::fprintf(stderr,
                   "usage: bench_ik [--poses N] [--seed S] [--budget-ms MS] [--skip-nr-jl]\n");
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
    runDls("human_arm_7dof", chain, targets);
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
