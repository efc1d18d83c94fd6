#include "planner/manipulation/manipulation_scene.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace intent::planner {
namespace {

// True when `variable` moves `link`.
bool moves(const KinematicTree& tree, int link, int variable) {
  const std::vector<int> variables = tree.variablesToLink(link);
  return std::find(variables.begin(), variables.end(), variable) != variables.end();
}

const KinematicTree& treeOf(const ActorModel& actor) {
  return actor.human ? actor.human->tree() : *actor.robot_tree;
}

std::shared_ptr<const KinematicTree> sharedTree(const ActorModel& actor) {
  if (actor.human) return std::shared_ptr<const KinematicTree>(actor.human, &actor.human->tree());
  return actor.robot_tree;
}

}  // namespace

SceneState SceneState::initial(const ManipulationProblem& problem) {
  SceneState state;
  for (const ActorModel& actor : problem.actors) state.mechanism_q.push_back(actor.rest_q);
  for (const ObjectModel& object : problem.objects) {
    state.world_from_object.push_back(object.world_from_object);
    state.holders.emplace_back();
    state.holder_grasps.emplace_back();
    state.support.push_back(object.support);
  }
  return state;
}

ManipulationScene::ManipulationScene(const ManipulationProblem& problem, int object,
                                     const SceneState& state, SwivelTracking swivel)
    : problem_(problem), object_(object), state_(state), swivel_(swivel) {
  if (object < 0 || object >= static_cast<int>(problem.objects.size()))
    throw std::invalid_argument("ManipulationScene: no object " + std::to_string(object));
  CollisionWorldSpec spec;
  for (const ObstacleModel& obstacle : problem.obstacles) {
    StaticObstacleSpec s{obstacle.mesh, obstacle.world_from_prop};
    s.mesh.name = obstacle.name;
    spec.obstacles.push_back(std::move(s));
  }
  // Objects not acted on are obstacles where they are.
  for (int o = 0; o < static_cast<int>(problem.objects.size()); ++o) {
    if (o == object) continue;
    StaticObstacleSpec s{problem.objects[o].mesh, state.world_from_object[o]};
    s.mesh.name = problem.objects[o].name;
    spec.obstacles.push_back(std::move(s));
  }
  for (int m = 0; m < static_cast<int>(problem.actors.size()); ++m) {
    const ActorModel& actor = problem.actors[m];
    if (!actor.human && !actor.robot_tree)
      throw std::invalid_argument("actor '" + actor.info.name + "' has no kinematic tree");
    const KinematicTree& tree = treeOf(actor);
    if (actor.rest_q.size() != tree.dof() || state.mechanism_q[m].size() != tree.dof())
      throw std::invalid_argument("actor '" + actor.info.name + "': rest has " +
                                  std::to_string(actor.rest_q.size()) + " values, the tree " +
                                  std::to_string(tree.dof()) + " variables");
    ArmSpec arm{actor.info.name, sharedTree(actor), actor.world_from_base, actor.links};
    for (LinkGeometrySpec& link : arm.links)
      link.mesh.name = actor.info.name + "." + link.mesh.name;
    for (const auto& [a, b] : actor.self_contacts)
      spec.always_allowed.emplace_back(actor.info.name + "." + a, actor.info.name + "." + b);
    // The links of one hand (or gripper) never collide with each other: their postures are
    // fixed by the grasp set and checked where grasps are made (docs/grasp-sets.md).
    for (const PlanArm& plan_arm : actor.info.arms) {
      if (plan_arm.arm_variables.empty()) continue;
      const int last = plan_arm.arm_variables.back();
      std::vector<std::string> hand;
      for (const LinkGeometrySpec& link : arm.links)
        if (moves(tree, link.link, last)) hand.push_back(link.mesh.name);
      for (std::size_t i = 0; i < hand.size(); ++i)
        for (std::size_t j = i + 1; j < hand.size(); ++j)
          spec.always_allowed.emplace_back(hand[i], hand[j]);
    }
    spec.arms.push_back(std::move(arm));
  }
  spec.object = problem.objects[object].mesh;
  spec.object->name = problem.objects[object].name;
  world_ = std::make_unique<CollisionWorld>(std::move(spec));
  for (const ObstacleModel& obstacle : problem.obstacles)
    obstacle_bodies_.push_back(world_->findBody(obstacle.name).value_or(-1));

  // Grasping arms: IK solver, contact bodies, moved bodies.
  for (int m = 0; m < static_cast<int>(problem.actors.size()); ++m) {
    const ActorModel& actor = problem.actors[m];
    const KinematicTree& tree = treeOf(actor);
    const ArmModel& world_arm = world_->arm(m);
    for (int a = 0; a < static_cast<int>(actor.info.arms.size()); ++a) {
      const PlanArm& info = actor.info.arms[a];
      SceneArm arm;
      arm.mechanism = m;
      arm.arm = a;
      arm.effector = info.effector;
      arm.arm_variables = info.arm_variables;
      arm.finger_variables = info.finger_variables;
      arm.effector_link = info.effector_link;
      if (info.arm_variables.empty() || info.effector_link < 0 ||
          info.effector_link >= tree.linkCount())
        throw std::invalid_argument("arm '" + info.name + "': no arm variables or effector link");
      for (std::size_t k = 0; k < world_arm.bodies.size(); ++k) {
        const BodyId body = world_arm.bodies[k];
        const int link = world_->body(body).link;
        if (moves(tree, link, info.arm_variables.front())) arm.bodies.push_back(body);
        if (a < static_cast<int>(actor.contact_links.size()) &&
            std::find(actor.contact_links[a].begin(), actor.contact_links[a].end(), link) !=
                actor.contact_links[a].end())
          arm.contact_bodies.push_back(body);
      }
      if (actor.human) {
        for (ArmSide side : {ArmSide::kRight, ArmSide::kLeft})
          if (actor.human->armVariables(side) == info.arm_variables) arm.side = side;
        if (!arm.side)
          throw std::invalid_argument("arm '" + info.name +
                                      "': its variables are neither human arm's");
        arm.human_ik = std::make_unique<HumanArmIk>(actor.human->arm(*arm.side));
        const Eigen::Isometry3d hand =
            tree.linkPose(actor.rest_q, actor.human->handLink(*arm.side));
        arm.tip_from_effector = hand.inverse() * tree.linkPose(actor.rest_q, info.effector_link);
      } else {
        arm.chain = std::make_unique<KinematicChain>(tree, 0, info.effector_link);
        if (arm.chain->variables() != info.arm_variables)
          throw std::invalid_argument("arm '" + info.name +
                                      "': the chain to its effector is not its arm variables");
        arm.robot_ik = std::make_unique<RobotIk>(*arm.chain);
      }
      // An arm that holds another object stays where it is.
      for (int o = 0; o < static_cast<int>(state.holders.size()); ++o)
        for (const ArmGrasp& h : state.holders[o])
          if (o != object && h.mechanism == m && h.arm == a) arm.available = false;
      arms_.push_back(std::move(arm));
    }
  }
}

int ManipulationScene::findArm(int mechanism, int arm) const {
  for (int i = 0; i < static_cast<int>(arms_.size()); ++i)
    if (arms_[i].mechanism == mechanism && arms_[i].arm == arm) return i;
  return -1;
}

BodyId ManipulationScene::findBody(const std::string& name) const {
  return world_->findBody(name).value_or(-1);
}

double ManipulationScene::swivelFor(int mechanism,
                                    const Eigen::Isometry3d& world_from_object) const {
  const ActorModel& actor = problem_.actors[mechanism];
  const int v = actor.info.swivel_variable;
  if (!actor.human || v < 0) return 0.0;
  // An arm holding another object keeps the chair where it is.
  for (const SceneArm& arm : arms_)
    if (arm.mechanism == mechanism && !arm.available) return state_.mechanism_q[mechanism][v];
  const Eigen::Vector3d p = actor.world_from_base.inverse() * world_from_object.translation();
  const double radius = std::hypot(p.x(), p.y());
  // Facing +y of the seat at swivel 0; a turn by s about z faces (-sin s, cos s).
  const double azimuth = std::atan2(-p.x(), p.y());
  const double span = swivel_.outer_radius_m - swivel_.inner_radius_m;
  double t = span > 0 ? std::clamp((radius - swivel_.inner_radius_m) / span, 0.0, 1.0)
                      : (radius >= swivel_.outer_radius_m ? 1.0 : 0.0);
  t = t * t * (3 - 2 * t);  // smoothstep
  const KinematicTree& tree = treeOf(actor);
  return std::clamp(t * azimuth, tree.lowerLimits()[v], tree.upperLimits()[v]);
}

std::vector<Eigen::VectorXd> ManipulationScene::idleConfiguration(
    const Eigen::Isometry3d& world_from_object) const {
  std::vector<Eigen::VectorXd> q = state_.mechanism_q;
  for (int i = 0; i < static_cast<int>(arms_.size()); ++i)
    if (arms_[i].available) setRest(i, q[arms_[i].mechanism]);
  for (int m = 0; m < static_cast<int>(q.size()); ++m) {
    const int v = problem_.actors[m].info.swivel_variable;
    if (v >= 0) q[m][v] = swivelFor(m, world_from_object);
  }
  return q;
}

Eigen::Isometry3d ManipulationScene::linkPose(int mechanism, const Eigen::VectorXd& q,
                                              int link) const {
  const ActorModel& actor = problem_.actors[mechanism];
  return treeOf(actor).linkPose(q, link, actor.world_from_base);
}

void ManipulationScene::setRest(int scene_arm, Eigen::VectorXd& q) const {
  const SceneArm& arm = arms_[scene_arm];
  const Eigen::VectorXd& rest = problem_.actors[arm.mechanism].rest_q;
  for (int v : arm.arm_variables) q[v] = rest[v];
  for (int v : arm.finger_variables) q[v] = rest[v];
}

WorldState ManipulationScene::worldState(const std::vector<Eigen::VectorXd>& q,
                                         const Eigen::Isometry3d& world_from_object) const {
  WorldState state;
  state.arm_q = q;
  state.world_from_object = world_from_object;
  return state;
}

AllowedContacts ManipulationScene::allowedFor(const std::vector<int>& scene_arms,
                                              BodyId support) const {
  AllowedContacts allowed;
  const BodyId object = world_->objectBody();
  for (int a : scene_arms)
    for (BodyId b : arms_[a].contact_bodies) allowed.pairs.emplace_back(object, b);
  if (support >= 0) allowed.pairs.emplace_back(object, support);
  return allowed;
}

}  // namespace intent::planner
