#include "planner/manipulation/grasp_assignments.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "planner/kinematics/hand_model.hpp"

namespace intent::planner {
namespace {

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// The finger variable (an index into `variables`) a grasp file's finger key drives, or -1.
// Human hands: the keys are the hand's posture keys ("thumbMetacarpal", "indexSpread", ...,
// HandModel::postureKeys) and a hand's 19 variables come in that order (HumanBody::
// handVariables). Joint names cannot be matched there: a finger joint is named after its bone
// and DOF ("leftIndexProximalFlexion" is driven by "indexProximal", "leftIndexProximalSpread"
// by "indexSpread"). Robots: the URDF joint named `key` ("finger1_joint"), case-insensitively.
int fingerVariable(const ActorModel& actor, const KinematicTree& tree,
                   const std::vector<int>& variables, const std::string& key) {
  if (actor.human) {
    const int k = HandModel::postureIndex(key);
    return k >= 0 && k < static_cast<int>(variables.size()) ? k : -1;
  }
  const std::string k = lower(key);
  for (int i = 0; i < static_cast<int>(variables.size()); ++i)
    if (lower(tree.joint(tree.jointOfVariable(variables[i])).name) == k) return i;
  return -1;
}

const KinematicTree& treeOf(const ActorModel& actor) {
  return actor.human ? actor.human->tree() : *actor.robot_tree;
}

}  // namespace

const char* toString(Infeasibility reason) {
  switch (reason) {
    case Infeasibility::kFeasible:
      return "feasible";
    case Infeasibility::kOutOfReach:
      return "out_of_reach";
    case Infeasibility::kJointLimits:
      return "joint_limits";
    case Infeasibility::kCollision:
      return "collision";
    case Infeasibility::kArmsCollide:
      return "arms_collide";
    case Infeasibility::kDiscontinuous:
      return "discontinuous";
  }
  return "unknown";
}

std::string AssignmentCounts::describe() const {
  std::string text = std::to_string(grasps) + " grasps x " + std::to_string(arms) + " arms: ";
  std::vector<std::string> parts;
  if (out_of_reach > 0) parts.push_back(std::to_string(out_of_reach) + " out of reach");
  if (joint_limits > 0) parts.push_back(std::to_string(joint_limits) + " beyond joint limits");
  if (in_collision > 0) {
    std::string part = std::to_string(in_collision) + " in collision";
    if (!collision_with.empty()) {
      std::vector<std::pair<int, std::string>> by_count;
      for (const auto& [name, n] : collision_with) by_count.emplace_back(-n, name);
      std::sort(by_count.begin(), by_count.end());
      part += " (";
      for (std::size_t i = 0; i < by_count.size(); ++i)
        part += (i ? ", " : "") + by_count[i].second + " " + std::to_string(-by_count[i].first);
      part += ")";
    }
    parts.push_back(part);
  }
  if (arms_collide > 0) parts.push_back(std::to_string(arms_collide) + " with the arms touching");
  if (feasible > 0)
    parts.push_back(std::to_string(feasible) + " feasible" +
                    (swivel_alternatives > 0 ? " (" + std::to_string(swivel_alternatives) +
                                                   " with the elbows off their natural swivel)"
                                             : std::string()));
  if (parts.empty()) parts.push_back("no candidate");
  for (std::size_t i = 0; i < parts.size(); ++i) text += (i ? ", " : "") + parts[i];
  return text;
}

GraspAssigner::GraspAssigner(const ManipulationScene& scene, std::vector<bool> usable)
    : scene_(scene) {
  const GraspSet& set = scene.grasps();
  const std::vector<SceneArm>& arms = scene.arms();
  arms_for_.resize(set.grasps.size());
  fingers_.resize(set.grasps.size());
  two_hand_.assign(set.grasps.size(), 0);
  for (std::size_t g = 0; g < set.grasps.size(); ++g) {
    const Grasp& grasp = set.grasps[g];
    arms_for_[g].resize(grasp.effectors.size());
    fingers_[g].resize(grasp.effectors.size());
    for (std::size_t e = 0; e < grasp.effectors.size(); ++e) {
      const GraspEffector& effector = grasp.effectors[e];
      fingers_[g][e].resize(arms.size());
      for (int a = 0; a < static_cast<int>(arms.size()); ++a) {
        const SceneArm& arm = arms[a];
        const ActorModel& actor = scene.problem().actors[arm.mechanism];
        Eigen::VectorXd values(arm.finger_variables.size());
        for (std::size_t k = 0; k < arm.finger_variables.size(); ++k)
          values[k] = actor.rest_q[arm.finger_variables[k]];
        for (const auto& [key, value] : effector.fingers) {
          const int k = fingerVariable(actor, treeOf(actor), arm.finger_variables, key);
          if (k < 0) continue;
          // Grasp files round angles (80 degrees is written 1.3963 > 1.396263): the value goes
          // to the joint's limit when it lies just past it (app/ checks files with a slack).
          const KinematicTree& tree = treeOf(actor);
          const JointSpec& joint = tree.joint(tree.jointOfVariable(arm.finger_variables[k]));
          values[k] = std::clamp(value, joint.lower, joint.upper);
        }
        fingers_[g][e][a] = values;
        if (arm.available && arm.effector == effector.effector && (usable.empty() || usable[a]))
          arms_for_[g][e].push_back(a);
      }
    }
    int hands = 0;
    for (std::size_t e = 0; e < grasp.effectors.size(); ++e) {
      bool human = false;
      for (int a : arms_for_[g][e]) human = human || arms[a].human_ik != nullptr;
      hands += human ? 1 : 0;
    }
    two_hand_[g] = hands >= 2 ? 1 : 0;
    any_two_hand_ = any_two_hand_ || two_hand_[g];
  }
}

const Eigen::VectorXd& GraspAssigner::fingers(int grasp, int effector, int scene_arm) const {
  return fingers_[grasp][effector][scene_arm];
}

Eigen::Isometry3d GraspAssigner::effectorTarget(int grasp, int effector,
                                                const Eigen::Isometry3d& world_from_object) const {
  return world_from_object * scene_.grasps().grasps[grasp].effectors[effector].object_from_effector;
}

Status GraspAssigner::solveArm(int scene_arm, int grasp, int effector,
                               const Eigen::Isometry3d& world_from_object,
                               const Eigen::VectorXd& reference,
                               std::vector<Eigen::VectorXd>& solutions) const {
  const SceneArm& arm = scene_.arms()[scene_arm];
  if (arm.human_ik && two_hand_[grasp]) {
    // A grasp of two human hands: the natural posture and each alternative swivel, in that
    // fixed order whatever the reference (callers take the answer nearest their own posture).
    solutions.clear();
    const Eigen::Isometry3d torso_from_hand =
        torsoFromHand(scene_arm, effectorTarget(grasp, effector, world_from_object),
                      world_from_object);
    HumanArmIkSolution natural;
    const Status status = arm.human_ik->solve(torso_from_hand, natural);
    if (!status.ok()) return status;
    solutions.push_back(natural.q);
    for (double offset : kSwivelAlternatives_rad) {
      HumanArmIkSolution other;
      if (arm.human_ik->solveAtSwivel(torso_from_hand, natural.swivel_rad + offset, other).ok())
        solutions.push_back(other.q);
    }
    return status;
  }
  return solveEffector(scene_arm, effectorTarget(grasp, effector, world_from_object),
                       world_from_object, reference, solutions);
}

Eigen::Isometry3d GraspAssigner::torsoFromHand(int scene_arm, const Eigen::Isometry3d& target,
                                               const Eigen::Isometry3d& world_from_object) const {
  const SceneArm& arm = scene_.arms()[scene_arm];
  const ActorModel& actor = scene_.problem().actors[arm.mechanism];
  // The arm's IK works in the torso frame, which the swivel turns.
  Eigen::VectorXd q = actor.rest_q;
  const int swivel = actor.info.swivel_variable;
  if (swivel >= 0) q[swivel] = scene_.swivelFor(arm.mechanism, world_from_object);
  const Eigen::Isometry3d world_from_torso =
      scene_.linkPose(arm.mechanism, q, actor.human->torsoLink());
  return world_from_torso.inverse() * target * arm.tip_from_effector.inverse();
}

Status GraspAssigner::solveEffector(int scene_arm, const Eigen::Isometry3d& target,
                                    const Eigen::Isometry3d& world_from_object,
                                    const Eigen::VectorXd& reference,
                                    std::vector<Eigen::VectorXd>& solutions) const {
  solutions.clear();
  const SceneArm& arm = scene_.arms()[scene_arm];
  const ActorModel& actor = scene_.problem().actors[arm.mechanism];
  if (arm.human_ik) {
    const Eigen::Isometry3d torso_from_hand = torsoFromHand(scene_arm, target, world_from_object);
    HumanArmIkSolution solution;
    const Status status = arm.human_ik->solve(torso_from_hand, solution);
    if (!status.ok()) return status;
    solutions.push_back(solution.q);
    // A reference off the natural swivel (a posture of enumerate()'s alternatives, or one
    // continued from it): its continuation too, the answer at the reference's own swivel angle,
    // nearest the reference first. Within kContinueSwivel_rad of the natural answer the natural
    // one is its continuation (the model's phi0 moves continuously with the target). Only where
    // there are alternatives (a set with a grasp of two human hands): elsewhere every posture is
    // a natural one, and they plan as before, bit for bit.
    if (any_two_hand_ && reference.size() == HumanArm::kDof) {
      const double phi = arm.human_ik->swivelOf(reference, torso_from_hand);
      if (std::abs(std::remainder(phi - solution.swivel_rad, 2 * M_PI)) > kContinueSwivel_rad) {
        HumanArmIkSolution other;
        if (arm.human_ik->solveAtSwivel(torso_from_hand, phi, other).ok()) {
          solutions.push_back(other.q);
          if ((other.q - reference).cwiseAbs().maxCoeff() <
              (solution.q - reference).cwiseAbs().maxCoeff())
            std::swap(solutions[0], solutions[1]);
        }
      }
    }
    return status;
  }
  const Eigen::Isometry3d base_from_tip = actor.world_from_base.inverse() * target;
  return arm.robot_ik->solveAll(base_from_tip, reference, solutions);
}

std::vector<Eigen::VectorXd> GraspAssigner::configuration(
    const PosedAssignment& posed, const Eigen::Isometry3d& world_from_object) const {
  std::vector<Eigen::VectorXd> q = scene_.idleConfiguration(world_from_object);
  for (std::size_t e = 0; e < posed.scene_arms.size(); ++e) {
    const int a = posed.scene_arms[e];
    const SceneArm& arm = scene_.arms()[a];
    Eigen::VectorXd& mq = q[arm.mechanism];
    for (std::size_t k = 0; k < arm.arm_variables.size(); ++k)
      mq[arm.arm_variables[k]] = posed.arm_q[e][k];
    const Eigen::VectorXd& f = fingers(posed.assignment.grasp_id, static_cast<int>(e), a);
    for (std::size_t k = 0; k < arm.finger_variables.size(); ++k)
      mq[arm.finger_variables[k]] = f[k];
  }
  return q;
}

bool GraspAssigner::holdTogether(CollisionContext& context, const PosedAssignment& held,
                                 const PosedAssignment& next,
                                 const Eigen::Isometry3d& world_from_object) const {
  for (int a : next.scene_arms)
    if (std::find(held.scene_arms.begin(), held.scene_arms.end(), a) != held.scene_arms.end())
      return false;
  std::vector<Eigen::VectorXd> q = configuration(held, world_from_object);
  const std::vector<Eigen::VectorXd> q_next = configuration(next, world_from_object);
  std::vector<int> arms = held.scene_arms;
  for (int a : next.scene_arms) {
    const SceneArm& arm = scene_.arms()[a];
    for (int v : arm.arm_variables) q[arm.mechanism][v] = q_next[arm.mechanism][v];
    for (int v : arm.finger_variables) q[arm.mechanism][v] = q_next[arm.mechanism][v];
    arms.push_back(a);
  }
  WorldState& state = context.scratchState();
  state.arm_q = std::move(q);
  state.world_from_object = world_from_object;
  state.allowed = scene_.allowedFor(arms);
  return !context.inCollision(state);
}

Infeasibility GraspAssigner::checkCollision(CollisionContext& context, const PosedAssignment& posed,
                                            const Eigen::Isometry3d& world_from_object,
                                            AssignmentCounts* counts, BodyId support) const {
  WorldState& state = context.scratchState();
  state.arm_q = configuration(posed, world_from_object);
  state.world_from_object = world_from_object;
  state.allowed = scene_.allowedFor(posed.scene_arms, support);
  if (!counts)
    return context.inCollision(state) ? Infeasibility::kCollision : Infeasibility::kFeasible;
  const CollisionReport report = context.collisionReport(state);
  if (!report.inCollision()) return Infeasibility::kFeasible;
  // Attribute: a contact between two grasping arms, else the body the arms touch.
  const CollisionWorld& world = scene_.world();
  auto owner = [&](BodyId b) {
    for (std::size_t e = 0; e < posed.scene_arms.size(); ++e) {
      const auto& bodies = scene_.arms()[posed.scene_arms[e]].bodies;
      if (std::find(bodies.begin(), bodies.end(), b) != bodies.end()) return static_cast<int>(e);
    }
    return -1;
  };
  for (const Contact& c : report.contacts) {
    const int oa = owner(c.a), ob = owner(c.b);
    if (oa >= 0 && ob >= 0 && oa != ob) {
      ++counts->arms_collide;
      return Infeasibility::kArmsCollide;
    }
  }
  const Contact& c = report.contacts.front();
  const BodyId other = owner(c.a) >= 0 ? c.b : c.a;
  ++counts->in_collision;
  ++counts->collision_with[world.body(other).name];
  return Infeasibility::kCollision;
}

void GraspAssigner::enumerateGrasp(CollisionContext& context,
                                   const Eigen::Isometry3d& world_from_object, int grasp,
                                   const std::vector<int>& scene_arms,
                                   std::vector<PosedAssignment>& out, AssignmentCounts* counts,
                                   std::int64_t* ik_calls, BodyId support) const {
  const int n = static_cast<int>(scene_arms.size());
  // IK first: every posture of every arm (a human arm: its natural one; the robot: each
  // closed-form answer, nearest its rest first).
  std::vector<std::vector<Eigen::VectorXd>> postures(n);
  std::vector<double> natural_swivel(n, 0.0);
  std::vector<Eigen::Isometry3d> torso_from_hand(n, Eigen::Isometry3d::Identity());
  for (int e = 0; e < n; ++e) {
    const SceneArm& arm = scene_.arms()[scene_arms[e]];
    if (ik_calls) ++*ik_calls;
    Status status;
    if (arm.human_ik) {
      torso_from_hand[e] = torsoFromHand(scene_arms[e], effectorTarget(grasp, e, world_from_object),
                                         world_from_object);
      HumanArmIkSolution solution;
      status = arm.human_ik->solve(torso_from_hand[e], solution);
      if (status.ok()) {
        postures[e] = {solution.q};
        natural_swivel[e] = solution.swivel_rad;
      }
    } else {
      const Eigen::VectorXd& rest = scene_.problem().actors[arm.mechanism].rest_q;
      Eigen::VectorXd reference(arm.arm_variables.size());
      for (std::size_t k = 0; k < arm.arm_variables.size(); ++k)
        reference[k] = rest[arm.arm_variables[k]];
      status = solveArm(scene_arms[e], grasp, e, world_from_object, reference, postures[e]);
    }
    if (!status.ok() || postures[e].empty()) {
      if (counts) {
        if (status.code == StatusCode::kJointLimits)
          ++counts->joint_limits;
        else
          ++counts->out_of_reach;
      }
      return;
    }
  }
  // Every combination of postures, in order; `alternative` > 0: the human arms' elbows moved
  // off their natural swivel by kSwivelAlternatives_rad[alternative - 1] (ik branch).
  auto combine = [&](int alternative, bool count_collisions) {
    int found = 0;
    std::vector<int> index(n, 0);
    while (true) {
      PosedAssignment posed;
      posed.assignment.grasp_id = grasp;
      posed.scene_arms = scene_arms;
      for (int e = 0; e < n; ++e) {
        const SceneArm& arm = scene_.arms()[scene_arms[e]];
        posed.assignment.arms.push_back({arm.mechanism, arm.arm, e});
        posed.assignment.ik_branches.push_back(arm.human_ik ? alternative : index[e]);
        posed.arm_q.push_back(postures[e][index[e]]);
      }
      if (counts) ++counts->candidates;
      if (checkCollision(context, posed, world_from_object, count_collisions ? counts : nullptr,
                         support) == Infeasibility::kFeasible) {
        if (counts) {
          ++counts->feasible;
          if (alternative > 0) ++counts->swivel_alternatives;
        }
        out.push_back(std::move(posed));
        ++found;
      }
      int e = n - 1;
      while (e >= 0 && ++index[e] == static_cast<int>(postures[e].size())) index[e--] = 0;
      if (e < 0) break;
    }
    return found;
  };
  const bool two_hand = two_hand_[grasp];
  const std::size_t first = out.size();
  combine(0, true);
  if (!two_hand) return;
  // Koga et al. §6: the model does not avoid obstacles. A grasp of two human hands (a box held
  // between them) gets every clear posture with the elbows moved round their swivel circles
  // beside the natural posture: both forearms lie along the object's faces, and a natural
  // posture that clears them at one pose grazes them a step further on, where an elbows-out
  // posture still clears (chess_box: the natural posture of every three-arm grasp at
  // (0.55, 0, 0.91) collides 2 cm further from the human). Every human arm of the grasp moves
  // by the same angle (mirrored between the arms: a symmetric hold). One-hand grasps keep their
  // natural posture alone (the shipped one-hand scenes plan as before, bit for bit).
  for (std::size_t k = 0; k < kSwivelAlternatives_rad.size(); ++k) {
    bool solved = true;
    for (int e = 0; e < n && solved; ++e) {
      const SceneArm& arm = scene_.arms()[scene_arms[e]];
      if (!arm.human_ik) continue;
      if (ik_calls) ++*ik_calls;
      HumanArmIkSolution solution;
      solved = arm.human_ik
                   ->solveAtSwivel(torso_from_hand[e],
                                   natural_swivel[e] + kSwivelAlternatives_rad[k], solution)
                   .ok();
      if (solved) postures[e] = {solution.q};
    }
    if (solved) combine(static_cast<int>(k) + 1, false);
  }
  // A two-hand grasp's postures, the clearest first (the clearance from everything they may not
  // touch, up to kTwoHandClearanceCap_m; ties keep the natural one first): callers that keep
  // one posture per grasp (the object path's lists) keep the one least likely to graze the
  // object between poses (chess_box: lifting the box 1 cm off the table, the squeeze with the
  // elbows 30 degrees out grazes it with a forearm, 60 degrees out clears it).
  if (out.size() - first > 1) {
    std::vector<std::pair<double, std::size_t>> order;
    for (std::size_t i = first; i < out.size(); ++i) {
      WorldState& state = context.scratchState();
      state.arm_q = configuration(out[i], world_from_object);
      state.world_from_object = world_from_object;
      state.allowed = scene_.allowedFor(out[i].scene_arms, support);
      order.push_back({-std::min(context.clearance(state, kTwoHandClearanceCap_m),
                                 kTwoHandClearanceCap_m),
                       i});
    }
    std::stable_sort(order.begin(), order.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    std::vector<PosedAssignment> sorted;
    for (const auto& [c, i] : order) sorted.push_back(std::move(out[i]));
    out.resize(first);
    for (PosedAssignment& p : sorted) out.push_back(std::move(p));
  }
}

std::vector<PosedAssignment> GraspAssigner::enumerate(CollisionContext& context,
                                                      const Eigen::Isometry3d& world_from_object,
                                                      AssignmentCounts* counts,
                                                      std::int64_t* ik_calls,
                                                      BodyId support) const {
  std::vector<PosedAssignment> out;
  const GraspSet& set = scene_.grasps();
  if (counts) {
    counts->grasps = static_cast<int>(set.grasps.size());
    counts->arms = 0;
    for (const SceneArm& arm : scene_.arms()) counts->arms += arm.available ? 1 : 0;
  }
  for (int g = 0; g < static_cast<int>(set.grasps.size()); ++g) {
    const int n = static_cast<int>(set.grasps[g].effectors.size());
    // Every choice of distinct arms, one per effector.
    std::vector<int> index(n, 0), chosen(n);
    bool any = true;
    for (int e = 0; e < n; ++e) any = any && !arms_for_[g][e].empty();
    if (!any) continue;
    while (true) {
      bool distinct = true;
      for (int e = 0; e < n; ++e) {
        chosen[e] = arms_for_[g][e][index[e]];
        for (int f = 0; f < e; ++f) distinct = distinct && chosen[f] != chosen[e];
      }
      if (distinct)
        enumerateGrasp(context, world_from_object, g, chosen, out, counts, ik_calls, support);
      int e = n - 1;
      while (e >= 0 && ++index[e] == static_cast<int>(arms_for_[g][e].size())) index[e--] = 0;
      if (e < 0) break;
    }
  }
  return out;
}

Infeasibility GraspAssigner::track(const PosedAssignment& from,
                                   const Eigen::Isometry3d& world_from_object,
                                   double continuity_rad, PosedAssignment& to,
                                   std::int64_t* ik_calls) const {
  to.assignment = from.assignment;
  to.scene_arms = from.scene_arms;
  to.arm_q.resize(from.arm_q.size());
  std::vector<Eigen::VectorXd> solutions;
  for (std::size_t e = 0; e < from.scene_arms.size(); ++e) {
    if (ik_calls) ++*ik_calls;
    const Status status =
        solveArm(from.scene_arms[e], from.assignment.grasp_id, static_cast<int>(e),
                 world_from_object, from.arm_q[e], solutions);
    if (!status.ok() || solutions.empty())
      return status.code == StatusCode::kJointLimits ? Infeasibility::kJointLimits
                                                     : Infeasibility::kOutOfReach;
    // The answer nearest the previous posture (robot answers come sorted that way).
    std::size_t best = 0;
    for (std::size_t k = 1; k < solutions.size(); ++k)
      if ((solutions[k] - from.arm_q[e]).cwiseAbs().maxCoeff() <
          (solutions[best] - from.arm_q[e]).cwiseAbs().maxCoeff())
        best = k;
    if ((solutions[best] - from.arm_q[e]).cwiseAbs().maxCoeff() > continuity_rad)
      return Infeasibility::kDiscontinuous;
    to.arm_q[e] = solutions[best];
  }
  return Infeasibility::kFeasible;
}

std::vector<int> GraspAssigner::slidingNeighbours(int grasp, double distance_m,
                                                  double angle_rad) const {
  std::vector<int> out;
  if (distance_m <= 0) return out;
  const std::vector<Grasp>& grasps = scene_.grasps().grasps;
  const Grasp& g = grasps[grasp];
  for (int h = 0; h < static_cast<int>(grasps.size()); ++h) {
    if (h == grasp || grasps[h].effectors.size() != g.effectors.size() ||
        grasps[h].family != g.family)
      continue;
    bool near = true;
    for (std::size_t e = 0; e < g.effectors.size() && near; ++e) {
      const GraspEffector& a = g.effectors[e];
      const GraspEffector& b = grasps[h].effectors[e];
      if (a.effector != b.effector || a.posture != b.posture) near = false;
      const Eigen::Isometry3d delta = a.object_from_effector.inverse() * b.object_from_effector;
      if (delta.translation().norm() > distance_m ||
          Eigen::AngleAxisd(delta.linear()).angle() > angle_rad)
        near = false;
    }
    if (near) out.push_back(h);
  }
  return out;
}

}  // namespace intent::planner
