#include "engine/export/bvh_writer.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "engine/media/atomic_file.hpp"

namespace intent::engine {
namespace {

// Z-up world -> BVH's Y-up: (x, y, z) -> (x, z, -y).
Eigen::Matrix3f zUpToYUp() {
  Eigen::Matrix3f c;
  c << 1, 0, 0, 0, 0, 1, 0, -1, 0;
  return c;
}

// Angles (z, x, y) with R = Rz(z) Rx(x) Ry(y), the "Zrotation Xrotation Yrotation" order,
// each unwrapped to within pi of `previous`.
Eigen::Vector3f eulerZxy(const Eigen::Matrix3f& r, const Eigen::Vector3f& previous) {
  const float x = std::asin(std::clamp(r(2, 1), -1.0f, 1.0f));
  float z, y;
  if (std::abs(r(2, 1)) < 0.999999f) {
    z = std::atan2(-r(0, 1), r(1, 1));
    y = std::atan2(-r(2, 0), r(2, 2));
  } else {  // gimbal lock: put everything in z
    z = std::atan2(r(1, 0), r(0, 0));
    y = 0;
  }
  Eigen::Vector3f out(z, x, y);
  for (int i = 0; i < 3; i += 2) {  // z and y wrap; x is within +-90 degrees
    while (out[i] - previous[i] > static_cast<float>(M_PI)) out[i] -= static_cast<float>(2 * M_PI);
    while (out[i] - previous[i] < -static_cast<float>(M_PI)) out[i] += static_cast<float>(2 * M_PI);
  }
  return out;
}

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6f", std::abs(v) < 5e-7 ? 0.0 : v);
  return text;
}

}  // namespace

Eigen::Affine3f animatedPlacement(const std::vector<ShotInstance>& instances, int instance,
                                  const Animation& animation, int frame) {
  for (const AnimationTrack& track : animation.tracks)
    if (track.instance == instance && track.node < 0)
      return track.samples.at(static_cast<size_t>(frame)).matrix();
  return instances.at(static_cast<size_t>(instance)).world_from_model;
}

std::vector<Eigen::Affine3f> animatedNodeWorld(const std::vector<Model>& models,
                                               const std::vector<ShotInstance>& instances,
                                               int instance, const Animation& animation,
                                               int frame) {
  const Model& model =
      models.at(static_cast<size_t>(instances.at(static_cast<size_t>(instance)).model));
  Pose pose(model);
  for (const AnimationTrack& track : animation.tracks)
    if (track.instance == instance && track.node >= 0)
      pose.setLocal(track.node, track.samples.at(static_cast<size_t>(frame)).matrix());
  std::vector<Eigen::Affine3f> world = pose.worldTransforms();
  const Eigen::Affine3f placement = animatedPlacement(instances, instance, animation, frame);
  for (Eigen::Affine3f& w : world) w = placement * w;
  return world;
}

void writeBvh(const std::filesystem::path& file, const std::vector<Model>& models,
              const std::vector<ShotInstance>& instances, int instance,
              const Animation& animation) {
  if (instance < 0 || static_cast<size_t>(instance) >= instances.size())
    throw std::invalid_argument("BVH export: no instance " + std::to_string(instance));
  const Model& model =
      models.at(static_cast<size_t>(instances[static_cast<size_t>(instance)].model));
  if (model.skins.empty())
    throw std::invalid_argument("BVH export: '" + instances[static_cast<size_t>(instance)].name +
                                "' has no skeleton (no skin)");
  for (const AnimationTrack& track : animation.tracks)
    if (track.instance == instance &&
        (track.node >= static_cast<int>(model.nodes.size()) ||
         static_cast<int>(track.samples.size()) != animation.frame_count))
      throw std::invalid_argument("BVH export: a track does not fit '" +
                                  instances[static_cast<size_t>(instance)].name + "'");

  // The joints: every skin joint and its ancestors; the root is their topmost ancestor.
  const size_t n = model.nodes.size();
  std::vector<bool> joint(n, false);
  for (const Skin& skin : model.skins)
    for (int j : skin.joints)
      for (int k = j; k >= 0 && !joint[static_cast<size_t>(k)];
           k = model.nodes[static_cast<size_t>(k)].parent)
        joint[static_cast<size_t>(k)] = true;
  int root = -1;
  for (size_t k = 0; k < n; ++k)
    if (joint[k] &&
        (model.nodes[k].parent < 0 || !joint[static_cast<size_t>(model.nodes[k].parent)])) {
      if (root >= 0) throw std::invalid_argument("BVH export: the skeleton has more than one root");
      root = static_cast<int>(k);
    }
  std::vector<std::vector<int>> children(n);
  for (size_t k = 0; k < n; ++k)
    if (joint[k] && static_cast<int>(k) != root)
      children[static_cast<size_t>(model.nodes[k].parent)].push_back(static_cast<int>(k));

  const Eigen::Matrix3f c = zUpToYUp();
  const std::vector<Eigen::Affine3f> rest = Pose(model).worldTransforms();  // model space
  std::vector<int> order;  // depth-first, as the MOTION columns run
  std::string text = "HIERARCHY\n";
  auto writeJoint = [&](auto&& self, int k, int depth) -> void {
    const std::string indent(static_cast<size_t>(2 * depth), ' ');
    const int parent = model.nodes[static_cast<size_t>(k)].parent;
    const Eigen::Vector3f offset =
        k == root ? Eigen::Vector3f::Zero()
                  : Eigen::Vector3f(c * (rest[static_cast<size_t>(k)].translation() -
                                         rest[static_cast<size_t>(parent)].translation()));
    text +=
        indent + (k == root ? "ROOT " : "JOINT ") + model.nodes[static_cast<size_t>(k)].name + "\n";
    text += indent + "{\n";
    text += indent + "  OFFSET " + number(offset.x()) + " " + number(offset.y()) + " " +
            number(offset.z()) + "\n";
    text +=
        indent + (k == root
                      ? "  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
                      : "  CHANNELS 3 Zrotation Xrotation Yrotation\n");
    order.push_back(k);
    if (children[static_cast<size_t>(k)].empty()) {
      // An end site continuing the bone's direction, so the leaf bone has a length.
      Eigen::Vector3f tip = 0.3f * offset;
      if (tip.norm() < 0.01f) tip = Eigen::Vector3f(0, 0.05f, 0);
      text += indent + "  End Site\n" + indent + "  {\n" + indent + "    OFFSET " +
              number(tip.x()) + " " + number(tip.y()) + " " + number(tip.z()) + "\n" + indent +
              "  }\n";
    }
    for (int child : children[static_cast<size_t>(k)]) self(self, child, depth + 1);
    text += indent + "}\n";
  };
  writeJoint(writeJoint, root, 0);

  const int frames = std::max(1, animation.frame_count);
  text += "MOTION\nFrames: " + std::to_string(frames) + "\n";
  char frame_time[32];
  std::snprintf(frame_time, sizeof frame_time, "%.8f", 1.0 / animation.fps);
  text += std::string("Frame Time: ") + frame_time + "\n";
  std::vector<Eigen::Vector3f> previous(n, Eigen::Vector3f::Zero());
  for (int f = 0; f < frames; ++f) {
    const std::vector<Eigen::Affine3f> world =
        animation.frame_count > 0 ? animatedNodeWorld(models, instances, instance, animation, f)
                                  : std::vector<Eigen::Affine3f>{};
    // Each joint's rotation relative to its rest, in world axes, then relative to its parent's.
    std::vector<Eigen::Matrix3f> delta(n, Eigen::Matrix3f::Identity());
    std::string line;
    for (int k : order) {
      const Eigen::Matrix3f now =
          world.empty() ? instances[static_cast<size_t>(instance)].world_from_model.rotation() *
                              rest[static_cast<size_t>(k)].rotation()
                        : Eigen::Matrix3f(world[static_cast<size_t>(k)].rotation());
      delta[static_cast<size_t>(k)] = now * rest[static_cast<size_t>(k)].rotation().transpose();
      const Eigen::Matrix3f parent_delta =
          k == root ? Eigen::Matrix3f::Identity()
                    : delta[static_cast<size_t>(model.nodes[static_cast<size_t>(k)].parent)];
      const Eigen::Matrix3f local =
          c * (parent_delta.transpose() * delta[static_cast<size_t>(k)]) * c.transpose();
      if (k == root) {
        const Eigen::Vector3f p =
            c * (world.empty()
                     ? Eigen::Vector3f(instances[static_cast<size_t>(instance)].world_from_model *
                                       rest[static_cast<size_t>(k)].translation())
                     : Eigen::Vector3f(world[static_cast<size_t>(k)].translation()));
        line += number(p.x()) + " " + number(p.y()) + " " + number(p.z()) + " ";
      }
      const Eigen::Vector3f e = eulerZxy(local, previous[static_cast<size_t>(k)]);
      previous[static_cast<size_t>(k)] = e;
      const float degrees = static_cast<float>(180.0 / M_PI);
      line += number(e[0] * degrees) + " " + number(e[1] * degrees) + " " + number(e[2] * degrees) +
              " ";
    }
    line.back() = '\n';
    text += line;
  }
  writeFileAtomically(file, text);
}

}  // namespace intent::engine
