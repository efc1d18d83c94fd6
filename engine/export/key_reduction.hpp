#pragma once
// Keyframes for export (docs/export.md): every frame ("baked"), or the fewest LINEAR keys
// ("sparse") that keep every animated node's world transform within a position and an angle
// tolerance of the sampled Animation. Per channel a greedy reduction keeps the longest runs
// that linear interpolation (slerp for rotations, as glTF's LINEAR sampler does) reproduces
// within a local tolerance; then the composed world transforms of every node of the instance
// are checked at every frame, and an instance that misses is reduced again with half the
// local tolerances (in the end, baked).

#include <vector>

#include "engine/animation/animation.hpp"
#include "engine/assets/model.hpp"

namespace intent::engine {

// How keys are chosen.
enum class KeyMode { kBaked, kSparse };

// Tolerances of sparse keys, on composed world transforms.
struct KeyTolerance {
  float position_m = 0.0005f;                        // 0.5 mm
  float rotation_rad = 0.1f * 3.14159265f / 180.0f;  // 0.1 degree
};

// The kept frames (0-based sample indices) of one track's channels. An empty channel is not
// written: the node keeps its static transform (the track's values equal it at every frame).
struct TrackKeys {
  std::vector<int> translation, rotation, scale;
};

// Keys for every track of `animation` (same order as animation.tracks).
std::vector<TrackKeys> chooseKeys(const std::vector<Model>& models,
                                  const std::vector<ShotInstance>& instances,
                                  const Animation& animation, KeyMode mode,
                                  const KeyTolerance& tolerance = {});

// The static transform a node has when no channel animates it: the instance placement for
// node -1, else the model node's rest transform, as translation/rotation/scale.
TransformSample staticTransform(const std::vector<Model>& models,
                                const std::vector<ShotInstance>& instances, int instance, int node);

// A track's value at frame index `frame` reconstructed from its kept keys (linear/slerp
// between keys, the static transform for unwritten channels).
TransformSample evaluateKeys(const AnimationTrack& track, const TrackKeys& keys,
                             const TransformSample& fixed, int frame);

// Total number of keys written (one per kept frame per channel).
int keyCount(const std::vector<TrackKeys>& keys);

}  // namespace intent::engine
