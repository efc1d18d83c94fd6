#include "app/bind.hpp"

#include <stdexcept>

namespace intent::app {

namespace {

Eigen::Affine3f toFloat(const Eigen::Isometry3d& pose) {
  return Eigen::Affine3f(pose.matrix().cast<float>());
}

// The track of (instance, node), created on first use with one sample per frame.
engine::AnimationTrack& trackFor(engine::Animation& animation, int instance, int node) {
  for (engine::AnimationTrack& t : animation.tracks)
    if (t.instance == instance && t.node == node) return t;
  engine::AnimationTrack t;
  t.instance = instance;
  t.node = node;
  t.samples.resize(static_cast<size_t>(animation.frame_count));
  animation.tracks.push_back(std::move(t));
  return animation.tracks.back();
}

int requireInstance(const ShotScene& scene, const std::string& name) {
  const int i = scene.find(name);
  if (i < 0) throw std::invalid_argument("bindMotion: the scene has no instance '" + name + "'");
  return i;
}

}  // namespace

engine::TransformSample toSample(const Eigen::Affine3f& transform) {
  engine::TransformSample s;
  s.translation = transform.translation();
  Eigen::Matrix3f rotation, scaling;
  transform.computeRotationScaling(&rotation, &scaling);
  s.rotation = Eigen::Quaternionf(rotation).normalized();
  s.scale = scaling.diagonal();
  return s;
}

std::vector<HumanBindingEntry> humanBindings(const LoadedShot& loaded) {
  std::vector<HumanBindingEntry> out;
  const Shot& shot = loaded.shot;
  for (size_t a = 0; a < shot.actors.size(); ++a) {
    const ActorSpec& actor = shot.actors[a];
    if (actor.asset.empty() || !loaded.actors[a].model) continue;
    const PropSpec* seat = nullptr;
    const engine::Model* seat_model = nullptr;
    for (size_t p = 0; p < shot.props.size(); ++p)
      if (!actor.seat_prop.empty() && shot.props[p].name == actor.seat_prop) {
        seat = &shot.props[p];
        seat_model = loaded.props[p].model.get();
      }
    out.push_back(
        {actor.name, buildHumanActor(actor, *loaded.actors[a].model, seat, seat_model).rig});
  }
  return out;
}

engine::Animation bindMotion(const ShotScene& scene, const std::vector<HumanBindingEntry>& humans,
                             const planner::ManipulationProblem& problem,
                             const planner::Motion& motion) {
  engine::Animation animation;
  animation.fps = motion.fps;
  animation.frame_count = motion.frameCount();
  const size_t frames = static_cast<size_t>(animation.frame_count);
  for (const planner::PlanWaypoint& w : motion.samples)
    if (w.mechanism_q.size() != problem.actors.size() ||
        w.world_from_object.size() != problem.objects.size())
      throw std::invalid_argument(
          "bindMotion: a sample does not match the problem's actors and objects");

  // Per mechanism: how it is bound. Humans: instance + bone tracks; robots: link visuals.
  struct HumanState {
    const HumanRig* rig = nullptr;
    int instance = -1;
    const engine::Model* model = nullptr;
  };
  std::vector<HumanState> human_of(problem.actors.size());
  std::vector<const RobotInstances*> robot_of(problem.actors.size(), nullptr);
  for (size_t m = 0; m < problem.actors.size(); ++m) {
    const planner::ActorModel& actor = problem.actors[m];
    const std::string& name = actor.info.name;
    if (actor.human) {
      for (const HumanBindingEntry& h : humans)
        if (h.actor == name) human_of[m].rig = &h.rig;
      if (human_of[m].rig == nullptr)
        throw std::invalid_argument("bindMotion: no binding for the human '" + name + "'");
      if (human_of[m].rig->body->tree().dof() != actor.human->tree().dof())
        throw std::invalid_argument("bindMotion: the binding of '" + name +
                                    "' has another joint count than its mechanism");
      human_of[m].instance = requireInstance(scene, name);
      human_of[m].model = &scene.models[static_cast<size_t>(
          scene.instances[static_cast<size_t>(human_of[m].instance)].model)];
    } else {
      for (const RobotInstances& r : scene.robots)
        if (r.actor == name) robot_of[m] = &r;
      if (robot_of[m] == nullptr)
        throw std::invalid_argument("bindMotion: the scene has no robot '" + name + "'");
    }
  }

  for (size_t f = 0; f < frames; ++f) {
    const planner::PlanWaypoint& w = motion.samples[f];
    for (size_t m = 0; m < problem.actors.size(); ++m) {
      const Eigen::VectorXd& q = w.mechanism_q[m];
      if (const HumanRig* rig = human_of[m].rig) {
        if (q.size() != rig->body->tree().dof())
          throw std::invalid_argument("bindMotion: a configuration of '" +
                                      problem.actors[m].info.name + "' has the wrong size");
        trackFor(animation, human_of[m].instance, -1).samples[f] =
            toSample(toFloat(humanWorldFromModel(*rig, q)));
        const std::vector<Eigen::Affine3f> locals = humanBoneLocals(*rig, *human_of[m].model, q);
        for (size_t b = 0; b < rig->bones.size(); ++b)
          trackFor(animation, human_of[m].instance, rig->bones[b].node).samples[f] =
              toSample(locals[b]);
        // The chair turns with the swivel.
        if (rig->seat && problem.actors[m].info.swivel_variable >= 0) {
          const int seat = requireInstance(scene, rig->seat->prop);
          const double swivel = q[rig->body->swivelVariable()];
          const engine::ShotInstance& inst = scene.instances[static_cast<size_t>(seat)];
          if (rig->seat->node >= 0) {
            const engine::Model& model = scene.models[static_cast<size_t>(inst.model)];
            Eigen::Affine3f local = model.nodes[static_cast<size_t>(rig->seat->node)].rest;
            local.rotate(Eigen::AngleAxisf(static_cast<float>(swivel),
                                           rig->seat->axis_in_node.cast<float>().normalized()));
            trackFor(animation, seat, rig->seat->node).samples[f] = toSample(local);
          } else {
            const Eigen::Isometry3d turn = rig->world_from_seat *
                                           planner::HumanBody::seatFromTorso(swivel) *
                                           rig->world_from_seat.inverse();
            trackFor(animation, seat, -1).samples[f] =
                toSample(toFloat(turn) * inst.world_from_model);
          }
        }
      } else if (const RobotInstances* robot = robot_of[m]) {
        if (q.size() != robot->tree.dof())
          throw std::invalid_argument("bindMotion: a configuration of '" + robot->actor +
                                      "' has the wrong size");
        std::vector<Eigen::Isometry3d> world_from_link;
        robot->tree.forwardKinematics(q, world_from_link, robot->world_from_base);
        for (const RobotInstances::Visual& v : robot->visuals)
          trackFor(animation, v.instance, -1).samples[f] =
              toSample(toFloat(world_from_link[static_cast<size_t>(v.link)] * v.link_from_visual));
      }
    }
    // Objects: the instance's model frame sits on the object frame as at rest.
    for (size_t o = 0; o < problem.objects.size(); ++o) {
      const int instance = requireInstance(scene, problem.objects[o].name);
      const Eigen::Isometry3d object_from_model =
          problem.objects[o].world_from_object.inverse() *
          Eigen::Isometry3d(scene.instances[static_cast<size_t>(instance)]
                                .world_from_model.matrix()
                                .cast<double>());
      trackFor(animation, instance, -1).samples[f] =
          toSample(toFloat(w.world_from_object[o] * object_from_model));
    }
  }

  // Events: the holding bone (human hand) or link visual (robot), the object relative to it.
  for (const planner::TimedEvent& te : motion.events) {
    const planner::PlanEvent& e = te.event;
    engine::AnimationEvent ae;
    ae.kind = e.kind == planner::PlanEvent::Kind::kGrasp ? engine::AnimationEvent::Kind::kGrasp
                                                         : engine::AnimationEvent::Kind::kRelease;
    ae.frame = std::clamp(te.frame, 1, std::max(1, animation.frame_count));
    const size_t f = static_cast<size_t>(ae.frame - 1);
    if (e.object < 0 || e.object >= static_cast<int>(problem.objects.size()) ||
        e.arm.mechanism < 0 || e.arm.mechanism >= static_cast<int>(problem.actors.size()))
      throw std::invalid_argument("bindMotion: an event names an unknown object or mechanism");
    ae.object_instance =
        requireInstance(scene, problem.objects[static_cast<size_t>(e.object)].name);
    const planner::ActorModel& actor = problem.actors[static_cast<size_t>(e.arm.mechanism)];
    const planner::PlanArm& arm = actor.info.arms.at(static_cast<size_t>(e.arm.arm));
    ae.effector = arm.effector;
    Eigen::Affine3f world_from_parent = Eigen::Affine3f::Identity();
    if (const HumanRig* rig = human_of[static_cast<size_t>(e.arm.mechanism)].rig) {
      const HumanState& h = human_of[static_cast<size_t>(e.arm.mechanism)];
      ae.parent_instance = h.instance;
      ae.parent_node = rig->hand_node[arm.effector == "left_hand" ? 1 : 0];
      engine::Pose pose(*h.model);
      const Eigen::VectorXd& q =
          motion.samples[f].mechanism_q[static_cast<size_t>(e.arm.mechanism)];
      poseHuman(*rig, *h.model, q, pose);
      world_from_parent = toFloat(humanWorldFromModel(*rig, q)) *
                          pose.worldTransforms()[static_cast<size_t>(ae.parent_node)];
    } else if (const RobotInstances* robot = robot_of[static_cast<size_t>(e.arm.mechanism)]) {
      // The visual on the effector link, or on its nearest ancestor that has one.
      for (int link = arm.effector_link; link >= 0 && ae.parent_instance < 0;) {
        for (const RobotInstances::Visual& v : robot->visuals)
          if (v.link == link) {
            ae.parent_instance = v.instance;
            break;
          }
        const int joint = robot->tree.parentJoint(link);
        link = joint < 0 ? -1 : robot->tree.joint(joint).parent_link;
      }
      if (ae.parent_instance >= 0)
        world_from_parent = trackFor(animation, ae.parent_instance, -1).samples[f].matrix();
    }
    const Eigen::Affine3f world_from_object =
        toFloat(motion.samples[f].world_from_object[static_cast<size_t>(e.object)]);
    ae.parent_from_object = world_from_parent.inverse() * world_from_object;
    animation.events.push_back(ae);
  }
  return animation;
}

}  // namespace intent::app
