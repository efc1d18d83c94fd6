#pragma once
// A synthetic shot for the exporter tests (until app::bind lands): a skinned two-armed
// skeleton with non-trivial rest rotations (its root turns a Y-up file into Z-up, as imported
// models do), a robot link, a table and a carried object. The arms swing smoothly; the
// object rides in the left hand from frame 15 to frame 35 with a grasp and a release event.

#include <Eigen/Geometry>
#include <cmath>
#include <vector>

#include "engine/animation/animation.hpp"
#include "engine/assets/model.hpp"
#include "engine/assets/primitives.hpp"
#include "engine/export/bvh_writer.hpp"

namespace intent::engine::testing {

struct SyntheticShot {
  std::vector<Model> models;
  std::vector<ShotInstance> instances;
  Animation animation;
  int human = 0, robot = 1, table = 2, object = 3;  // instance indices
  int left_hand = -1, right_hand = -1;              // node indices in the human model
  Eigen::Affine3f hand_from_object =
      Eigen::Translation3f(0.0f, 0.06f, 0.02f) * Eigen::AngleAxisf(0.4f, Eigen::Vector3f::UnitY());

  static TransformSample sampleOf(const Eigen::Affine3f& m) {
    TransformSample s;
    Eigen::Matrix3f rotation, scaling;
    m.computeRotationScaling(&rotation, &scaling);
    s.translation = m.translation();
    s.rotation = Eigen::Quaternionf(rotation).normalized();
    s.scale = scaling.diagonal();
    return s;
  }

  explicit SyntheticShot(int frames = 48, double fps = 24) {
    // The skeleton, authored Y-up under a root that turns it Z-up.
    Model skeleton;
    auto node = [&](const char* name, int parent, Eigen::Vector3f t, Eigen::Quaternionf r) {
      Node n;
      n.name = name;
      n.parent = parent;
      n.rest = Eigen::Translation3f(t) * r;
      skeleton.nodes.push_back(n);
      return static_cast<int>(skeleton.nodes.size()) - 1;
    };
    const Eigen::Quaternionf none = Eigen::Quaternionf::Identity();
    const int root =
        node("Armature", -1, {0, 0, 0},
             Eigen::Quaternionf(Eigen::AngleAxisf(float(M_PI / 2), Eigen::Vector3f::UnitX())));
    const int hips = node("hips", root, {0, 0.5f, 0}, none);
    const int chest = node("chest", hips, {0, 0.3f, 0},
                           Eigen::Quaternionf(Eigen::AngleAxisf(0.1f, Eigen::Vector3f::UnitY())));
    int previous = chest;
    for (int side = 0; side < 2; ++side) {
      const float s = side == 0 ? 1.0f : -1.0f;
      const int upper =
          node(side == 0 ? "leftUpperArm" : "rightUpperArm", chest, {s * 0.18f, 0.15f, 0},
               Eigen::Quaternionf(Eigen::AngleAxisf(s * 1.2f, Eigen::Vector3f::UnitZ())));
      const int lower =
          node(side == 0 ? "leftLowerArm" : "rightLowerArm", upper, {0, 0.3f, 0}, none);
      const int hand = node(side == 0 ? "leftHand" : "rightHand", lower, {0, 0.26f, 0},
                            Eigen::Quaternionf(Eigen::AngleAxisf(0.3f, Eigen::Vector3f::UnitX())));
      (side == 0 ? left_hand : right_hand) = hand;
      previous = hand;
    }
    (void)previous;
    const std::vector<Eigen::Affine3f> rest = Pose(skeleton).worldTransforms();
    Skin skin;
    for (int j = 1; j < static_cast<int>(skeleton.nodes.size()); ++j) {
      skin.joints.push_back(j);
      skin.inverse_bind.push_back(rest[static_cast<size_t>(j)].inverse().matrix());
    }
    skeleton.skins.push_back(skin);
    // One box per joint, weighted to it and (half) to its parent, placed at the joint.
    Mesh body;
    body.name = "body";
    body.skin = 0;
    body.node = 0;
    for (size_t j = 0; j < skin.joints.size(); ++j) {
      Mesh box = makeBox({0.06f, 0.06f, 0.06f});
      const uint32_t base = static_cast<uint32_t>(body.positions.size());
      const int parent = skeleton.nodes[static_cast<size_t>(skin.joints[j])].parent;
      for (size_t v = 0; v < box.positions.size(); ++v) {
        body.positions.push_back(rest[static_cast<size_t>(skin.joints[j])] * box.positions[v]);
        body.normals.push_back(rest[static_cast<size_t>(skin.joints[j])].rotation() *
                               box.normals[v]);
        const bool shared = v % 2 == 0 && parent > 0;
        body.joints.push_back({static_cast<std::uint16_t>(j),
                               static_cast<std::uint16_t>(shared ? parent - 1 : 0), 0, 0});
        body.weights.push_back(shared ? Eigen::Vector4f(0.7f, 0.3f, 0, 0)
                                      : Eigen::Vector4f(1, 0, 0, 0));
      }
      for (uint32_t i : box.indices) body.indices.push_back(base + i);
    }
    body.material = 0;
    skeleton.meshes.push_back(body);
    skeleton.materials.push_back(Material{});
    models.push_back(skeleton);
    models.push_back(makeModel({makeBox({0.1f, 0.1f, 0.3f})}, {{0.9f, 0.5f, 0.1f}}, "link"));
    models.push_back(makeModel({makeBox({1.2f, 0.8f, 0.05f})}, {{0.5f, 0.4f, 0.3f}}, "table"));
    models.push_back(makeModel({makeBox({0.14f, 0.05f, 0.04f})}, {{0.1f, 0.1f, 0.1f}}, "glasses"));

    instances = {{"human", 0, Eigen::Affine3f(Eigen::Translation3f(0, 0, 0.1f))},
                 {"robot/link3", 1, Eigen::Affine3f(Eigen::Translation3f(0.9f, 0.4f, 0.9f))},
                 {"table", 2, Eigen::Affine3f(Eigen::Translation3f(0.55f, 0, 0.72f))},
                 {"glasses", 3, Eigen::Affine3f(Eigen::Translation3f(0.5f, 0.1f, 0.77f))}};

    animation.fps = fps;
    animation.frame_count = frames;
    auto track = [&](int instance, int n) {
      animation.tracks.push_back({instance, n, {}});
      return &animation.tracks.back();
    };
    for (const char* name :
         {"leftUpperArm", "leftLowerArm", "rightUpperArm", "rightLowerArm", "chest"}) {
      const int n = *skeleton.findNode(name);
      AnimationTrack* t = track(0, n);
      for (int f = 0; f < frames; ++f) {
        const float phase = static_cast<float>(f) / static_cast<float>(frames - 1);
        const float angle = 0.8f * std::sin(float(M_PI) * phase) * (name[0] == 'c' ? 0.3f : 1.0f);
        TransformSample s = sampleOf(skeleton.nodes[static_cast<size_t>(n)].rest);
        s.rotation =
            (s.rotation * Eigen::AngleAxisf(angle, Eigen::Vector3f(0.3f, 0.2f, 1.0f).normalized()))
                .normalized();
        t->samples.push_back(s);
      }
    }
    AnimationTrack* link = track(1, -1);
    for (int f = 0; f < frames; ++f) {
      const float phase = static_cast<float>(f) / static_cast<float>(frames - 1);
      link->samples.push_back(
          sampleOf(Eigen::Translation3f(0.9f, 0.4f, 0.9f) *
                   Eigen::AngleAxisf(1.5f * phase * phase, Eigen::Vector3f::UnitZ())));
    }
    // The object: resting, then in the left hand (frames 15..35, 1-based), then resting there.
    AnimationTrack* carried = track(3, -1);
    const int grasp_frame = 15, release_frame = 35;
    auto handWorld = [&](int f) {
      return Eigen::Affine3f(animatedNodeWorld(models, instances, human, animation,
                                               f)[static_cast<size_t>(left_hand)]);
    };
    const Eigen::Affine3f picked = handWorld(grasp_frame - 1) * hand_from_object;
    const Eigen::Affine3f dropped = handWorld(release_frame - 1) * hand_from_object;
    for (int f = 0; f < frames; ++f) {
      const Eigen::Affine3f pose = f < grasp_frame - 1 ? picked
                                   : f > release_frame - 1
                                       ? dropped
                                       : Eigen::Affine3f(handWorld(f) * hand_from_object);
      carried->samples.push_back(sampleOf(pose));
    }
    instances[3].world_from_model = picked;
    AnimationEvent grasp;
    grasp.kind = AnimationEvent::Kind::kGrasp;
    grasp.frame = grasp_frame;
    grasp.object_instance = object;
    grasp.parent_instance = human;
    grasp.parent_node = left_hand;
    grasp.effector = "left_hand";
    grasp.parent_from_object = hand_from_object;
    AnimationEvent release = grasp;
    release.kind = AnimationEvent::Kind::kRelease;
    release.frame = release_frame;
    animation.events = {grasp, release};
  }

  // World positions (Z-up) of the named probes at 0-based frame f: both hands, the object.
  Eigen::Vector3f leftHand(int f) const {
    return animatedNodeWorld(models, instances, human, animation, f)[static_cast<size_t>(left_hand)]
        .translation();
  }
  Eigen::Vector3f rightHand(int f) const {
    return animatedNodeWorld(models, instances, human, animation,
                             f)[static_cast<size_t>(right_hand)]
        .translation();
  }
  Eigen::Vector3f objectPosition(int f) const {
    return animatedPlacement(instances, object, animation, f).translation();
  }
};

}  // namespace intent::engine::testing
