#include "app/synthetic_animation.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>

#include "app/bind.hpp"

namespace intent::app {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// A humanoid bone's rotation for cycle value s in [0, 1]: (model-frame axis, angle at s = 1).
// The shipped human's bones keep glTF axes locally: a rig axis a (Z up) is (a.x, a.z, -a.y).
struct BoneMotion {
  std::string bone;
  Eigen::Vector3f rig_axis;
  double peak_rad;
};

// Arms raise and bend, wrists flex, the head nods, fingers curl (more at the middle joint).
std::vector<BoneMotion> humanMotions() {
  std::vector<BoneMotion> motions = {
      {"leftUpperArm", {0, 0, -1}, 60 * kDeg}, {"rightUpperArm", {0, 0, 1}, 60 * kDeg},
      {"leftLowerArm", {0, 0, -1}, 80 * kDeg}, {"rightLowerArm", {0, 0, 1}, 80 * kDeg},
      {"leftHand", {-1, 0, 0}, 25 * kDeg},     {"rightHand", {-1, 0, 0}, 25 * kDeg},
      {"head", {0, 1, 0}, 12 * kDeg},
  };
  for (const char* side : {"left", "right"})
    for (const char* finger : {"Index", "Middle", "Ring", "Little"})
      for (const char* joint : {"Proximal", "Intermediate", "Distal"})
        motions.push_back(
            {std::string(side) + finger + joint, {-1, 0, 0}, (joint[0] == 'I' ? 70 : 55) * kDeg});
  return motions;
}

}  // namespace

engine::Animation syntheticAnimation(const Shot& shot, const ShotScene& scene, double duration_s,
                                     double fps) {
  engine::Animation animation;
  animation.fps = fps;
  animation.frame_count = std::max(1, static_cast<int>(std::lround(duration_s * fps)));
  const int n = animation.frame_count;
  // Cycle value per frame: 0 at the start and the end, 1 halfway (a raised cosine).
  std::vector<double> s(static_cast<size_t>(n)), phase(static_cast<size_t>(n));
  for (int f = 0; f < n; ++f) {
    phase[static_cast<size_t>(f)] = duration_s > 0 ? (f / fps) / duration_s : 0.0;
    s[static_cast<size_t>(f)] =
        0.5 - 0.5 * std::cos(2 * std::numbers::pi * phase[static_cast<size_t>(f)]);
  }
  auto track = [&](int instance, int node) -> engine::AnimationTrack& {
    animation.tracks.push_back(
        {instance, node, std::vector<engine::TransformSample>(static_cast<size_t>(n))});
    return animation.tracks.back();
  };

  // Swivel chairs turn +-25 degrees; whoever sits on one turns with it about its axis.
  std::map<std::string, std::vector<Eigen::Affine3f>> chair_turn;  // prop -> world turn per frame
  for (const ActorSpec& actor : shot.actors) {
    if (!actor.swivel_seat || actor.seat_prop.empty()) continue;
    const int chair = scene.find(actor.seat_prop);
    if (chair < 0) continue;
    const engine::Model& model =
        scene.models[static_cast<size_t>(scene.instances[static_cast<size_t>(chair)].model)];
    const auto swivel = model.findNode("swivel");
    const Eigen::Affine3f world_from_chair =
        scene.instances[static_cast<size_t>(chair)].world_from_model;
    std::vector<Eigen::Affine3f> turns(static_cast<size_t>(n));
    for (int f = 0; f < n; ++f) {
      const float angle = static_cast<float>(
          25 * kDeg * std::sin(2 * std::numbers::pi * phase[static_cast<size_t>(f)]));
      // The chair's axis is its origin's z axis, in the world.
      turns[static_cast<size_t>(f)] = world_from_chair *
                                      Eigen::AngleAxisf(angle, Eigen::Vector3f::UnitZ()) *
                                      world_from_chair.inverse();
    }
    if (swivel && !chair_turn.count(actor.seat_prop)) {
      engine::AnimationTrack& t = track(chair, *swivel);
      const Eigen::Affine3f rest = model.nodes[static_cast<size_t>(*swivel)].rest;
      for (int f = 0; f < n; ++f) {
        const float angle = static_cast<float>(
            25 * kDeg * std::sin(2 * std::numbers::pi * phase[static_cast<size_t>(f)]));
        // The swivel node turns about the chair's up axis, expressed in the node's parent frame.
        Eigen::Affine3f parent_from_model = Eigen::Affine3f::Identity();
        for (int p = model.nodes[static_cast<size_t>(*swivel)].parent; p >= 0;
             p = model.nodes[static_cast<size_t>(p)].parent)
          parent_from_model = model.nodes[static_cast<size_t>(p)].rest * parent_from_model;
        const Eigen::Vector3f up = parent_from_model.linear().inverse() * Eigen::Vector3f::UnitZ();
        t.samples[static_cast<size_t>(f)] =
            toSample(Eigen::Affine3f(Eigen::AngleAxisf(angle, up.normalized())) * rest);
      }
    }
    chair_turn[actor.seat_prop] = turns;
    const int person = scene.find(actor.name);
    if (person >= 0) {
      engine::AnimationTrack& t = track(person, -1);
      for (int f = 0; f < n; ++f)
        t.samples[static_cast<size_t>(f)] =
            toSample(turns[static_cast<size_t>(f)] *
                     scene.instances[static_cast<size_t>(person)].world_from_model);
    }
  }

  // Humanoid arms, hands, fingers and head.
  for (const ActorSpec& actor : shot.actors) {
    if (actor.asset.empty()) continue;
    const int person = scene.find(actor.name);
    if (person < 0) continue;
    const engine::Model& model =
        scene.models[static_cast<size_t>(scene.instances[static_cast<size_t>(person)].model)];
    for (const BoneMotion& motion : humanMotions()) {
      std::string bone = motion.bone;
      // The script's bone-name map, for rigs with other names.
      if (const auto it = actor.bone_names.find(bone); it != actor.bone_names.end())
        bone = it->second;
      const auto node = model.findNode(bone);
      if (!node) continue;
      const Eigen::Vector3f local_axis(motion.rig_axis.x(), motion.rig_axis.z(),
                                       -motion.rig_axis.y());
      const Eigen::Affine3f rest = model.nodes[static_cast<size_t>(*node)].rest;
      engine::AnimationTrack& t = track(person, *node);
      for (int f = 0; f < n; ++f) {
        const float angle = static_cast<float>(motion.peak_rad * s[static_cast<size_t>(f)]);
        t.samples[static_cast<size_t>(f)] =
            toSample(rest * Eigen::AngleAxisf(angle, local_axis.normalized()));
      }
    }
  }

  // Robot joints sweep about their rest configuration, each with its own phase.
  for (const RobotInstances& robot : scene.robots) {
    std::vector<std::vector<Eigen::Isometry3d>> world_from_link(static_cast<size_t>(n));
    for (int f = 0; f < n; ++f) {
      Eigen::VectorXd q = robot.rest_q;
      for (int j = 0; j < q.size(); ++j)
        q[j] += 0.5 * std::sin(2 * std::numbers::pi * phase[static_cast<size_t>(f)] + 0.7 * j);
      q = robot.tree.clampToLimits(q);
      robot.tree.forwardKinematics(q, world_from_link[static_cast<size_t>(f)],
                                   robot.world_from_base);
    }
    for (const RobotInstances::Visual& visual : robot.visuals) {
      engine::AnimationTrack& t = track(visual.instance, -1);
      for (int f = 0; f < n; ++f)
        t.samples[static_cast<size_t>(f)] = toSample(Eigen::Affine3f(
            (world_from_link[static_cast<size_t>(f)][static_cast<size_t>(visual.link)] *
             visual.link_from_visual)
                .matrix()
                .cast<float>()));
    }
  }

  // Objects lift 25 cm, slide 20 cm towards the origin (where actors sit) and turn 30 degrees.
  for (const ObjectSpec& object : shot.objects) {
    const int index = scene.find(object.name);
    if (index < 0) continue;
    const Eigen::Affine3f start = scene.instances[static_cast<size_t>(index)].world_from_model;
    Eigen::Vector3f towards = -start.translation();
    towards.z() = 0;
    if (towards.norm() > 1e-6f) towards.normalize();
    engine::AnimationTrack& t = track(index, -1);
    for (int f = 0; f < n; ++f) {
      const float v = static_cast<float>(s[static_cast<size_t>(f)]);
      Eigen::Affine3f moved =
          Eigen::Translation3f(towards * 0.20f * v + Eigen::Vector3f(0, 0, 0.25f * v)) * start;
      moved.rotate(Eigen::AngleAxisf(static_cast<float>(30 * kDeg) * v, Eigen::Vector3f::UnitZ()));
      t.samples[static_cast<size_t>(f)] = toSample(moved);
    }
  }
  return animation;
}

}  // namespace intent::app
