#pragma once
// engine::Animation: the one animation of a shot that both rendering and export consume
// (DESIGN.md "The flow of one shot"), so what Blender shows is what the frames show. It is
// sampled: one transform per frame for each animated thing - an instance's placement in the
// world, or one node's local (parent-from-node) transform inside an instance's model. Frame
// f (numbered from 1) is at t = (f - 1) / fps. Plain data; app::bind is its producer.

#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace intent::engine {

// A local transform as glTF and BVH store it: translation, rotation, scale.
struct TransformSample {
  Eigen::Vector3f translation = Eigen::Vector3f::Zero();
  Eigen::Quaternionf rotation = Eigen::Quaternionf::Identity();
  Eigen::Vector3f scale = Eigen::Vector3f::Ones();

  // The same transform as a matrix (T * R * S).
  Eigen::Affine3f matrix() const;
};

// One thing placed in a shot - a prop, an actor's skinned model, one robot link, an object -
// as the animation, the renderer and the exporters all index it.
struct ShotInstance {
  std::string name;  // "table", "human", "robot/link3", "glasses": unique in the shot
  int model = -1;    // index into the shot's list of engine::Model
  Eigen::Affine3f world_from_model = Eigen::Affine3f::Identity();  // placement when not animated
};

// One animated channel set: what moves and its value at every frame.
struct AnimationTrack {
  int instance = -1;  // index into the shot's ShotInstance list
  int node = -1;      // node of that instance's model; -1 = the instance's world_from_model
  std::vector<TransformSample> samples;  // one per frame; samples[0] is frame 1
};

// A grasp or release, so an animator can rebuild editable constraints in a DCC
// (Blender "Child Of" with animated influence; REFERENCE §8).
struct AnimationEvent {
  enum class Kind { kGrasp, kRelease };
  Kind kind = Kind::kGrasp;
  int frame = 1;             // first frame at which the event holds (1-based)
  int object_instance = -1;  // the object
  int parent_instance = -1;  // the actor that grasps or releases
  int parent_node = -1;      // its hand bone or robot link node
  std::string effector;      // "left_hand", "right_hand", "gripper"
  Eigen::Affine3f parent_from_object = Eigen::Affine3f::Identity();  // at the event
};

// The sampled animation of a whole shot.
struct Animation {
  double fps = 24;                     // frames per second
  int frame_count = 0;                 // frames; every track has this many samples
  std::vector<AnimationTrack> tracks;  // at most one per (instance, node)
  std::vector<AnimationEvent> events;  // in frame order

  // Seconds covered: (frame_count - 1) / fps.
  double durationSeconds() const { return frame_count > 1 ? (frame_count - 1) / fps : 0.0; }
};

}  // namespace intent::engine
