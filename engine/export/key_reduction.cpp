#include "engine/export/key_reduction.hpp"

#include <algorithm>
#include <cmath>
#include <map>

namespace intent::engine {
namespace {

constexpr float kSameValue = 1e-7f;  // a channel this close to its static value is not written

TransformSample decompose(const Eigen::Affine3f& m) {
  TransformSample s;
  Eigen::Matrix3f rotation, scaling;
  m.computeRotationScaling(&rotation, &scaling);
  s.translation = m.translation();
  s.rotation = Eigen::Quaternionf(rotation).normalized();
  s.scale = scaling.diagonal();
  return s;
}

// The angle of the rotation between two unit quaternions, accurate near zero (acos of the
// dot product is not: in float it cannot resolve angles below ~7e-4 rad).
float angleBetween(const Eigen::Quaternionf& a, const Eigen::Quaternionf& b) {
  const Eigen::Quaternionf d = a.normalized().conjugate() * b.normalized();
  return 2.0f * std::atan2(d.vec().norm(), std::abs(d.w()));
}

// The greedy reduction of one channel: from each key, extend to the farthest frame whose
// interpolation reproduces every frame in between within `within(a, b, f)`.
template <typename Within>
std::vector<int> reduceChannel(int frames, Within within) {
  std::vector<int> keys = {0};
  int a = 0;
  while (a < frames - 1) {
    int b = a + 1;
    while (b + 1 < frames) {
      bool ok = true;
      for (int f = a + 1; f <= b && ok; ++f) ok = within(a, b + 1, f);
      if (!ok) break;
      ++b;
    }
    keys.push_back(b);
    a = b;
  }
  return keys;
}

std::vector<int> allFrames(int frames) {
  std::vector<int> out(static_cast<size_t>(frames));
  for (int f = 0; f < frames; ++f) out[static_cast<size_t>(f)] = f;
  return out;
}

// Interpolation parameter of frame f between kept frames a < b, and the bracketing keys.
template <typename Value, typename Lerp>
Value interpolateKeys(const std::vector<int>& keys, int frame, Value fixed, Lerp lerp,
                      const std::vector<TransformSample>& samples,
                      Value (*get)(const TransformSample&)) {
  if (keys.empty()) return fixed;
  const auto it = std::upper_bound(keys.begin(), keys.end(), frame);
  if (it == keys.begin()) return get(samples[static_cast<size_t>(keys.front())]);
  if (it == keys.end()) return get(samples[static_cast<size_t>(keys.back())]);
  const int b = *it, a = *(it - 1);
  const float t = static_cast<float>(frame - a) / static_cast<float>(b - a);
  return lerp(get(samples[static_cast<size_t>(a)]), get(samples[static_cast<size_t>(b)]), t);
}

Eigen::Vector3f getTranslation(const TransformSample& s) {
  return s.translation;
}
Eigen::Quaternionf getRotation(const TransformSample& s) {
  return s.rotation;
}
Eigen::Vector3f getScale(const TransformSample& s) {
  return s.scale;
}

// Sparse keys of one track with local tolerances.
TrackKeys reduceTrack(const AnimationTrack& track, const TransformSample& fixed, float position_m,
                      float rotation_rad) {
  const int frames = static_cast<int>(track.samples.size());
  const auto& s = track.samples;
  TrackKeys keys;
  bool moves_t = false, moves_r = false, moves_s = false;
  for (const TransformSample& sample : s) {
    moves_t |= (sample.translation - fixed.translation).norm() > kSameValue;
    moves_r |= angleBetween(sample.rotation, fixed.rotation) > kSameValue * 10;
    moves_s |= (sample.scale - fixed.scale).norm() > kSameValue;
  }
  if (moves_t)
    keys.translation = reduceChannel(frames, [&](int a, int b, int f) {
      const float t = static_cast<float>(f - a) / static_cast<float>(b - a);
      const Eigen::Vector3f v = (1 - t) * s[static_cast<size_t>(a)].translation +
                                t * s[static_cast<size_t>(b)].translation;
      return (v - s[static_cast<size_t>(f)].translation).norm() <= position_m;
    });
  if (moves_r)
    keys.rotation = reduceChannel(frames, [&](int a, int b, int f) {
      const float t = static_cast<float>(f - a) / static_cast<float>(b - a);
      const Eigen::Quaternionf q =
          s[static_cast<size_t>(a)].rotation.slerp(t, s[static_cast<size_t>(b)].rotation);
      return angleBetween(q, s[static_cast<size_t>(f)].rotation) <= rotation_rad;
    });
  if (moves_s)
    keys.scale = reduceChannel(frames, [&](int a, int b, int f) {
      const float t = static_cast<float>(f - a) / static_cast<float>(b - a);
      const Eigen::Vector3f v =
          (1 - t) * s[static_cast<size_t>(a)].scale + t * s[static_cast<size_t>(b)].scale;
      return (v - s[static_cast<size_t>(f)].scale).cwiseAbs().maxCoeff() <= 1e-5f;
    });
  return keys;
}

// World transforms of an instance's placement (index 0) and every model node (1 + n) at
// `frame`, with each track's local transform from `local(track_index, frame)`.
template <typename Local>
std::vector<Eigen::Affine3f> instanceWorld(const Model& model, const ShotInstance& instance,
                                           const std::map<int, int>& node_track, Local local,
                                           int frame) {
  std::vector<Eigen::Affine3f> out(model.nodes.size() + 1);
  const auto root = node_track.find(-1);
  out[0] =
      root == node_track.end() ? instance.world_from_model : local(root->second, frame).matrix();
  for (size_t n = 0; n < model.nodes.size(); ++n) {
    const auto it = node_track.find(static_cast<int>(n));
    const Eigen::Affine3f l =
        it == node_track.end() ? model.nodes[n].rest : local(it->second, frame).matrix();
    const int parent = model.nodes[n].parent;
    out[n + 1] = (parent < 0 ? out[0] : out[static_cast<size_t>(parent) + 1]) * l;
  }
  return out;
}

}  // namespace

TransformSample staticTransform(const std::vector<Model>& models,
                                const std::vector<ShotInstance>& instances, int instance,
                                int node) {
  const ShotInstance& i = instances[static_cast<size_t>(instance)];
  if (node < 0) return decompose(i.world_from_model);
  return decompose(models[static_cast<size_t>(i.model)].nodes[static_cast<size_t>(node)].rest);
}

TransformSample evaluateKeys(const AnimationTrack& track, const TrackKeys& keys,
                             const TransformSample& fixed, int frame) {
  TransformSample out;
  out.translation = interpolateKeys<Eigen::Vector3f>(
      keys.translation, frame, fixed.translation,
      [](const Eigen::Vector3f& a, const Eigen::Vector3f& b, float t) {
        return Eigen::Vector3f((1 - t) * a + t * b);
      },
      track.samples, &getTranslation);
  out.rotation = interpolateKeys<Eigen::Quaternionf>(
      keys.rotation, frame, fixed.rotation,
      [](const Eigen::Quaternionf& a, const Eigen::Quaternionf& b, float t) {
        return a.slerp(t, b);
      },
      track.samples, &getRotation);
  out.scale = interpolateKeys<Eigen::Vector3f>(
      keys.scale, frame, fixed.scale,
      [](const Eigen::Vector3f& a, const Eigen::Vector3f& b, float t) {
        return Eigen::Vector3f((1 - t) * a + t * b);
      },
      track.samples, &getScale);
  return out;
}

int keyCount(const std::vector<TrackKeys>& keys) {
  int n = 0;
  for (const TrackKeys& k : keys)
    n += static_cast<int>(k.translation.size() + k.rotation.size() + k.scale.size());
  return n;
}

std::vector<TrackKeys> chooseKeys(const std::vector<Model>& models,
                                  const std::vector<ShotInstance>& instances,
                                  const Animation& animation, KeyMode mode,
                                  const KeyTolerance& tolerance) {
  std::vector<TrackKeys> keys(animation.tracks.size());
  if (mode == KeyMode::kBaked) {
    for (TrackKeys& k : keys)
      k.translation = k.rotation = k.scale = allFrames(animation.frame_count);
    return keys;
  }
  // Tracks grouped by instance: the world check composes each instance's node graph.
  std::map<int, std::map<int, int>> tracks_of;  // instance -> node -> track
  for (size_t t = 0; t < animation.tracks.size(); ++t)
    tracks_of[animation.tracks[t].instance][animation.tracks[t].node] = static_cast<int>(t);
  for (const auto& [instance_index, node_track] : tracks_of) {
    const ShotInstance& instance = instances[static_cast<size_t>(instance_index)];
    const Model& model = models[static_cast<size_t>(instance.model)];
    std::map<int, TransformSample> fixed;
    for (const auto& [node, track] : node_track)
      fixed[track] = staticTransform(models, instances, instance_index, node);
    auto baked = [&](int track, int frame) {
      return animation.tracks[static_cast<size_t>(track)].samples[static_cast<size_t>(frame)];
    };
    float position = 0.5f * tolerance.position_m, rotation = 0.5f * tolerance.rotation_rad;
    bool done = false;
    for (int attempt = 0; attempt < 12 && !done; ++attempt) {
      for (const auto& [node, track] : node_track)
        keys[static_cast<size_t>(track)] = reduceTrack(animation.tracks[static_cast<size_t>(track)],
                                                       fixed[track], position, rotation);
      auto reduced = [&](int track, int frame) {
        return evaluateKeys(animation.tracks[static_cast<size_t>(track)],
                            keys[static_cast<size_t>(track)], fixed[track], frame);
      };
      done = true;
      for (int f = 0; f < animation.frame_count && done; ++f) {
        const auto want = instanceWorld(model, instance, node_track, baked, f);
        const auto got = instanceWorld(model, instance, node_track, reduced, f);
        for (size_t n = 0; n < want.size() && done; ++n) {
          const Eigen::Quaternionf qa(want[n].rotation()), qb(got[n].rotation());
          if ((want[n].translation() - got[n].translation()).norm() > tolerance.position_m ||
              angleBetween(qa, qb) > tolerance.rotation_rad)
            done = false;
        }
      }
      position *= 0.5f;
      rotation *= 0.5f;
    }
    if (!done)
      for (const auto& [node, track] : node_track) {
        TrackKeys& k = keys[static_cast<size_t>(track)];
        k.translation = k.rotation = k.scale = allFrames(animation.frame_count);
      }
  }
  return keys;
}

}  // namespace intent::engine
