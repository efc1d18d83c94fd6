#include "engine/export/gltf_writer.hpp"

#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>

#include "engine/media/atomic_file.hpp"

namespace intent::engine {
namespace {

using tinygltf::Value;

// One growing binary buffer with typed views and accessors.
class BufferBuilder {
 public:
  explicit BufferBuilder(tinygltf::Model& gltf) : gltf_(gltf) {}

  // Appends `bytes` as a new buffer view (4-byte aligned); target 0 = none.
  int view(const void* bytes, size_t size, int target) {
    while (data_.size() % 4) data_.push_back(0);
    tinygltf::BufferView v;
    v.buffer = 0;
    v.byteOffset = data_.size();
    v.byteLength = size;
    v.target = target;
    const auto* p = static_cast<const unsigned char*>(bytes);
    data_.insert(data_.end(), p, p + size);
    gltf_.bufferViews.push_back(v);
    return static_cast<int>(gltf_.bufferViews.size()) - 1;
  }
  // A float accessor of `count` elements of `components` (1, 3, 4 or 16) floats.
  int floats(const std::vector<float>& values, int components, int type, int target, bool bounds) {
    tinygltf::Accessor a;
    a.bufferView = view(values.data(), values.size() * sizeof(float), target);
    a.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
    a.count = values.size() / static_cast<size_t>(components);
    a.type = type;
    if (bounds) {
      a.minValues.assign(static_cast<size_t>(components), 1e300);
      a.maxValues.assign(static_cast<size_t>(components), -1e300);
      for (size_t i = 0; i < values.size(); ++i) {
        const size_t c = i % static_cast<size_t>(components);
        a.minValues[c] = std::min(a.minValues[c], static_cast<double>(values[i]));
        a.maxValues[c] = std::max(a.maxValues[c], static_cast<double>(values[i]));
      }
    }
    gltf_.accessors.push_back(a);
    return static_cast<int>(gltf_.accessors.size()) - 1;
  }
  int integers(const void* bytes, size_t count, int component_type, size_t component_size,
               int components, int type, int target) {
    tinygltf::Accessor a;
    a.bufferView = view(bytes, count * component_size * static_cast<size_t>(components), target);
    a.componentType = component_type;
    a.count = count;
    a.type = type;
    gltf_.accessors.push_back(a);
    return static_cast<int>(gltf_.accessors.size()) - 1;
  }
  void finish() {
    tinygltf::Buffer buffer;
    buffer.data = std::move(data_);
    gltf_.buffers.push_back(std::move(buffer));
  }

 private:
  tinygltf::Model& gltf_;
  std::vector<unsigned char> data_;
};

std::vector<double> toVector(const Eigen::Vector3f& v) {
  return {v.x(), v.y(), v.z()};
}
// glTF stores quaternions as (x, y, z, w).
std::vector<double> toVector(const Eigen::Quaternionf& q) {
  return {q.x(), q.y(), q.z(), q.w()};
}

void setTransform(tinygltf::Node& node, const TransformSample& s) {
  if (s.translation.norm() > 0) node.translation = toVector(s.translation);
  if (std::abs(s.rotation.w()) < 1.0f - 1e-7f) node.rotation = toVector(s.rotation.normalized());
  if ((s.scale - Eigen::Vector3f::Ones()).norm() > 1e-7f) node.scale = toVector(s.scale);
}

Value matrixValue(const Eigen::Affine3f& m) {
  Value::Array a;  // column-major, as glTF matrices are
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) a.push_back(Value(static_cast<double>(m.matrix()(r, c))));
  return Value(a);
}

// The skin weights of one vertex, as glTF requires them: duplicates merged, unused slots
// pointing at joint 0 with weight 0, normalised so the four floats sum to 1.
void cleanWeights(std::array<std::uint16_t, 4>& joints, Eigen::Vector4f& weights) {
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j)
      if (weights[j] > 0 && joints[j] == joints[i]) {
        weights[i] += weights[j];
        weights[j] = 0;
      }
  for (int i = 0; i < 4; ++i)
    if (!(weights[i] > 0)) {
      weights[i] = 0;
      joints[i] = 0;
    }
  const float sum = weights.sum();
  if (!(sum > 0)) {
    weights = Eigen::Vector4f(1, 0, 0, 0);
    return;
  }
  weights /= sum;
  int last = 0;
  for (int i = 0; i < 4; ++i)
    if (weights[i] > 0) last = i;
  float others = 0;
  for (int i = 0; i < 4; ++i)
    if (i != last) others += weights[i];
  weights[last] = 1.0f - others;
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

}  // namespace

GltfExportReport writeGltf(const std::filesystem::path& file, const std::vector<Model>& models,
                           const std::vector<ShotInstance>& instances, const Animation& animation,
                           const GltfExportSettings& settings) {
  const std::string extension = lower(file.extension().string());
  if (extension != ".glb" && extension != ".gltf")
    throw std::invalid_argument("glTF export: '" + file.string() + "' must end in .glb or .gltf");
  for (const AnimationTrack& track : animation.tracks) {
    if (track.instance < 0 || static_cast<size_t>(track.instance) >= instances.size())
      throw std::invalid_argument("glTF export: a track names instance " +
                                  std::to_string(track.instance) + " of " +
                                  std::to_string(instances.size()));
    const Model& model =
        models.at(static_cast<size_t>(instances[static_cast<size_t>(track.instance)].model));
    if (track.node >= static_cast<int>(model.nodes.size()))
      throw std::invalid_argument("glTF export: a track names node " + std::to_string(track.node) +
                                  " of a model with " + std::to_string(model.nodes.size()));
    if (static_cast<int>(track.samples.size()) != animation.frame_count)
      throw std::invalid_argument("glTF export: a track has " +
                                  std::to_string(track.samples.size()) + " samples for " +
                                  std::to_string(animation.frame_count) + " frames");
  }

  tinygltf::Model gltf;
  gltf.asset.version = "2.0";
  gltf.asset.generator = "Intent " INTENT_VERSION " (tinygltf)";
  BufferBuilder buffer(gltf);
  auto addNode = [&](tinygltf::Node node) {
    gltf.nodes.push_back(std::move(node));
    return static_cast<int>(gltf.nodes.size()) - 1;
  };

  // Names: a node's own name where it is unique in the file, else "instance/name".
  std::map<std::string, int> name_count;
  for (const ShotInstance& instance : instances) {
    ++name_count[instance.name];
    for (const Node& node : models.at(static_cast<size_t>(instance.model)).nodes)
      ++name_count[node.name];
  }

  tinygltf::Node world;
  world.name = "intent_world";
  world.rotation = {-std::sqrt(0.5), 0.0, 0.0, std::sqrt(0.5)};  // Z-up -> Y-up
  const int world_node = addNode(world);
  tinygltf::Scene scene;
  scene.name = settings.scene_name;
  scene.nodes.push_back(world_node);

  // Per instance: a root node (its placement), the model's nodes, meshes and skins.
  std::vector<int> instance_root(instances.size());
  std::vector<std::vector<int>> node_index(instances.size());
  for (size_t i = 0; i < instances.size(); ++i) {
    const ShotInstance& instance = instances[i];
    const Model& model = models.at(static_cast<size_t>(instance.model));
    tinygltf::Node root;
    root.name = instance.name;
    setTransform(root, staticTransform(models, instances, static_cast<int>(i), -1));
    instance_root[i] = addNode(root);
    gltf.nodes[static_cast<size_t>(world_node)].children.push_back(instance_root[i]);

    for (size_t n = 0; n < model.nodes.size(); ++n) {
      tinygltf::Node node;
      const std::string& name = model.nodes[n].name;
      node.name = name_count[name] == 1 && !name.empty() ? name : instance.name + "/" + name;
      setTransform(node,
                   staticTransform(models, instances, static_cast<int>(i), static_cast<int>(n)));
      const int index = addNode(node);
      node_index[i].push_back(index);
      const int parent = model.nodes[n].parent;
      const int parent_index =
          parent < 0 ? instance_root[i] : node_index[i][static_cast<size_t>(parent)];
      gltf.nodes[static_cast<size_t>(parent_index)].children.push_back(index);
    }

    const int material_base = static_cast<int>(gltf.materials.size());
    for (const Material& m : model.materials) {
      tinygltf::Material material;
      material.name = m.name;
      material.pbrMetallicRoughness.baseColorFactor = {m.base_color[0], m.base_color[1],
                                                       m.base_color[2], m.base_color[3]};
      material.pbrMetallicRoughness.metallicFactor = 0.0;
      material.pbrMetallicRoughness.roughnessFactor = m.roughness;
      if (m.base_color[3] < 1.0f) material.alphaMode = "BLEND";
      gltf.materials.push_back(material);
    }
    const int skin_base = static_cast<int>(gltf.skins.size());
    for (const Skin& s : model.skins) {
      tinygltf::Skin skin;
      for (int j : s.joints) skin.joints.push_back(node_index[i].at(static_cast<size_t>(j)));
      std::vector<float> ibm;
      for (const Eigen::Matrix4f& m : s.inverse_bind) {
        Eigen::Matrix4f exact = m;
        exact.row(3) << 0, 0, 0, 1;  // affine, as the validator requires
        for (int k = 0; k < 16; ++k) ibm.push_back(exact.data()[k]);
      }
      skin.inverseBindMatrices = buffer.floats(ibm, 16, TINYGLTF_TYPE_MAT4, 0, false);
      gltf.skins.push_back(skin);
    }

    for (const Mesh& m : model.meshes) {
      if (m.positions.empty() || m.indices.empty()) continue;
      tinygltf::Primitive primitive;
      primitive.mode = TINYGLTF_MODE_TRIANGLES;
      std::vector<float> values;
      for (const Eigen::Vector3f& p : m.positions)
        values.insert(values.end(), {p.x(), p.y(), p.z()});
      primitive.attributes["POSITION"] =
          buffer.floats(values, 3, TINYGLTF_TYPE_VEC3, TINYGLTF_TARGET_ARRAY_BUFFER, true);
      if (m.normals.size() == m.positions.size()) {
        values.clear();
        for (const Eigen::Vector3f& n : m.normals) {
          const Eigen::Vector3f u = n.norm() > 0 ? n.normalized() : Eigen::Vector3f::UnitZ();
          values.insert(values.end(), {u.x(), u.y(), u.z()});
        }
        primitive.attributes["NORMAL"] =
            buffer.floats(values, 3, TINYGLTF_TYPE_VEC3, TINYGLTF_TARGET_ARRAY_BUFFER, false);
      }
      if (m.uvs.size() == m.positions.size()) {
        values.clear();
        for (const Eigen::Vector2f& uv : m.uvs) values.insert(values.end(), {uv.x(), uv.y()});
        primitive.attributes["TEXCOORD_0"] =
            buffer.floats(values, 2, TINYGLTF_TYPE_VEC2, TINYGLTF_TARGET_ARRAY_BUFFER, false);
      }
      const bool skinned = m.skin >= 0 && m.joints.size() == m.positions.size() &&
                           m.weights.size() == m.positions.size();
      if (skinned) {
        std::vector<std::uint16_t> joints;
        values.clear();
        for (size_t v = 0; v < m.positions.size(); ++v) {
          std::array<std::uint16_t, 4> j = m.joints[v];
          Eigen::Vector4f w = m.weights[v];
          cleanWeights(j, w);
          joints.insert(joints.end(), j.begin(), j.end());
          values.insert(values.end(), {w[0], w[1], w[2], w[3]});
        }
        primitive.attributes["JOINTS_0"] = buffer.integers(
            joints.data(), m.positions.size(), TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, 2, 4,
            TINYGLTF_TYPE_VEC4, TINYGLTF_TARGET_ARRAY_BUFFER);
        primitive.attributes["WEIGHTS_0"] =
            buffer.floats(values, 4, TINYGLTF_TYPE_VEC4, TINYGLTF_TARGET_ARRAY_BUFFER, false);
      }
      primitive.indices =
          buffer.integers(m.indices.data(), m.indices.size(), TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT,
                          4, 1, TINYGLTF_TYPE_SCALAR, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
      if (m.material >= 0) primitive.material = material_base + m.material;
      tinygltf::Mesh mesh;
      mesh.name = m.name;
      mesh.primitives.push_back(primitive);
      gltf.meshes.push_back(mesh);

      // A skinned mesh's node transform is ignored (glTF 2.0 §3.7.3): it sits at the scene's
      // root. A static mesh hangs under the node it is attached to.
      tinygltf::Node holder;
      holder.name = instance.name + "/" + (m.name.empty() ? "mesh" : m.name);
      holder.mesh = static_cast<int>(gltf.meshes.size()) - 1;
      if (skinned) {
        holder.skin = skin_base + m.skin;
        scene.nodes.push_back(addNode(holder));
      } else {
        const int parent =
            m.node >= 0 ? node_index[i][static_cast<size_t>(m.node)] : instance_root[i];
        const int index = addNode(holder);
        gltf.nodes[static_cast<size_t>(parent)].children.push_back(index);
      }
    }
  }

  // The camera: glTF cameras look down their local -Z with +Y up.
  if (settings.camera) {
    const Camera& c = *settings.camera;
    tinygltf::Camera camera;
    camera.type = "perspective";
    camera.name = "camera";
    camera.perspective.yfov = c.vertical_fov_rad;
    camera.perspective.aspectRatio = settings.aspect;
    camera.perspective.znear = c.near_m;
    camera.perspective.zfar = c.far_m;
    gltf.cameras.push_back(camera);
    const Eigen::Vector3f back = (c.position - c.look_at).normalized();
    Eigen::Vector3f right = Eigen::Vector3f::UnitZ().cross(back);
    if (right.norm() < 1e-6f) right = Eigen::Vector3f::UnitX();
    right.normalize();
    Eigen::Matrix3f rotation;
    rotation.col(0) = right;
    rotation.col(1) = back.cross(right);
    rotation.col(2) = back;
    tinygltf::Node node;
    node.name = "camera";
    node.camera = 0;
    TransformSample s;
    s.translation = c.position;
    s.rotation = Eigen::Quaternionf(rotation);
    setTransform(node, s);
    gltf.nodes[static_cast<size_t>(world_node)].children.push_back(addNode(node));
  }

  // The animation: one sampler and channel per animated path of each track.
  GltfExportReport report;
  const std::vector<TrackKeys> keys =
      chooseKeys(models, instances, animation, settings.keys, settings.tolerance);
  tinygltf::Animation anim;
  anim.name = settings.scene_name;
  std::map<std::vector<int>, int> time_accessor;  // shared input accessors by key frames
  auto times = [&](const std::vector<int>& frames) {
    const auto it = time_accessor.find(frames);
    if (it != time_accessor.end()) return it->second;
    std::vector<float> t;
    for (int f : frames) t.push_back(static_cast<float>(f / animation.fps));
    const int accessor = buffer.floats(t, 1, TINYGLTF_TYPE_SCALAR, 0, true);
    time_accessor[frames] = accessor;
    return accessor;
  };
  for (size_t k = 0; k < animation.tracks.size(); ++k) {
    const AnimationTrack& track = animation.tracks[k];
    const int target =
        track.node < 0
            ? instance_root[static_cast<size_t>(track.instance)]
            : node_index[static_cast<size_t>(track.instance)][static_cast<size_t>(track.node)];
    auto channel = [&](const std::vector<int>& frames, const char* path, int components) {
      report.baked_keys += animation.frame_count;
      if (frames.empty()) return;
      std::vector<float> v;
      for (int f : frames) {
        const TransformSample& s = track.samples[static_cast<size_t>(f)];
        if (components == 4) {
          Eigen::Quaternionf q = s.rotation.normalized();
          v.insert(v.end(), {q.x(), q.y(), q.z(), q.w()});
        } else {
          const Eigen::Vector3f& x = std::strcmp(path, "scale") == 0 ? s.scale : s.translation;
          v.insert(v.end(), {x.x(), x.y(), x.z()});
        }
      }
      tinygltf::AnimationSampler sampler;
      sampler.input = times(frames);
      sampler.output = buffer.floats(
          v, components, components == 4 ? TINYGLTF_TYPE_VEC4 : TINYGLTF_TYPE_VEC3, 0, false);
      sampler.interpolation = "LINEAR";
      anim.samplers.push_back(sampler);
      tinygltf::AnimationChannel c;
      c.sampler = static_cast<int>(anim.samplers.size()) - 1;
      c.target_node = target;
      c.target_path = path;
      anim.channels.push_back(c);
      report.written_keys += static_cast<int>(frames.size());
      ++report.channels;
    };
    channel(keys[k].translation, "translation", 3);
    channel(keys[k].rotation, "rotation", 4);
    channel(keys[k].scale, "scale", 3);
  }
  if (!anim.channels.empty()) gltf.animations.push_back(anim);

  // Events on the object nodes (Blender custom properties) and the clock on the scene.
  std::map<int, int> events_on;  // instance -> count so far
  for (const AnimationEvent& event : animation.events) {
    if (event.object_instance < 0 || static_cast<size_t>(event.object_instance) >= instances.size())
      throw std::invalid_argument("glTF export: an event names instance " +
                                  std::to_string(event.object_instance));
    tinygltf::Node& node =
        gltf.nodes[static_cast<size_t>(instance_root[static_cast<size_t>(event.object_instance)])];
    Value::Object e;
    e["kind"] =
        Value(std::string(event.kind == AnimationEvent::Kind::kGrasp ? "grasp" : "release"));
    e["frame"] = Value(event.frame);
    e["time_s"] = Value((event.frame - 1) / animation.fps);
    e["effector"] = Value(event.effector);
    std::string parent;
    if (event.parent_instance >= 0 &&
        static_cast<size_t>(event.parent_instance) < instances.size()) {
      const int parent_node = event.parent_node < 0
                                  ? instance_root[static_cast<size_t>(event.parent_instance)]
                                  : node_index[static_cast<size_t>(event.parent_instance)].at(
                                        static_cast<size_t>(event.parent_node));
      parent = gltf.nodes[static_cast<size_t>(parent_node)].name;
      e["actor"] = Value(instances[static_cast<size_t>(event.parent_instance)].name);
    }
    e["parent"] = Value(parent);
    e["parent_from_object"] = matrixValue(event.parent_from_object);
    Value::Object extras =
        node.extras.IsObject() ? node.extras.Get<Value::Object>() : Value::Object{};
    const int n = ++events_on[event.object_instance];
    char key[32];
    std::snprintf(key, sizeof key, "intent_event_%02d", n);
    extras[key] = Value(e);
    extras["intent_event_count"] = Value(n);
    node.extras = Value(extras);
  }
  Value::Object clock;
  clock["fps"] = Value(animation.fps);
  clock["frame_start"] = Value(1);
  clock["frame_end"] = Value(std::max(1, animation.frame_count));
  clock["events"] = Value(static_cast<int>(animation.events.size()));
  clock["keys"] = Value(std::string(settings.keys == KeyMode::kBaked ? "baked" : "sparse"));
  Value::Object scene_extras;
  scene_extras["intent"] = Value(clock);
  scene.extras = Value(scene_extras);
  gltf.scenes.push_back(scene);
  gltf.defaultScene = 0;
  buffer.finish();

  std::ostringstream out;
  tinygltf::TinyGLTF writer;
  const bool binary = extension == ".glb";
  if (!writer.WriteGltfSceneToStream(&gltf, out, !binary, binary))
    throw std::runtime_error("glTF export: tinygltf could not serialise " + file.string());
  const std::string bytes = out.str();
  writeFileAtomically(file, bytes);
  report.bytes = bytes.size();
  return report;
}

}  // namespace intent::engine
