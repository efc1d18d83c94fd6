#include "app/shot_scene.hpp"

#include "app/model_cache.hpp"

#include <algorithm>
#include <functional>
#include <map>
#include <optional>
#include <stdexcept>

#include "app/urdf.hpp"
#include "engine/assets/primitives.hpp"

namespace intent::app {
namespace {

// Appends a model and its instance; returns the instance's index.
int add(ShotScene& scene, const std::string& name, engine::Model model,
        const Eigen::Affine3f& world_from_model) {
  engine::ShotInstance instance;
  instance.name = name;
  instance.model = static_cast<int>(scene.models.size());
  instance.world_from_model = world_from_model;
  scene.models.push_back(std::move(model));
  scene.instances.push_back(std::move(instance));
  return static_cast<int>(scene.instances.size() - 1);
}

engine::Model loadOrReport(const std::filesystem::path& file, const SourceLocation& where,
                           const Eigen::Vector3d& scale = Eigen::Vector3d::Ones()) {
  try {
    engine::ImportOptions options;
    options.scale = scale.cast<float>();  // the script's scale/units (issue 15)
    return engine::loadModel(file, options);
  } catch (const engine::AssetError& e) {
    throw InputError(where, e.what());
  }
}

Eigen::Affine3f toFloat(const Eigen::Isometry3d& pose) {
  return Eigen::Affine3f(pose.matrix().cast<float>());
}

// A URDF visual shape as a model in its link's frame (meshes from file, primitives built).
// `cache`: the run's models (nullptr: read the file here).
engine::Model visualModel(const UrdfGeometry& geometry, const ActorSpec& actor,
                          ModelCache* cache) {
  const Eigen::Vector3f size = geometry.size.cast<float>();
  switch (geometry.kind) {
    case UrdfGeometry::Kind::kMesh: {
      engine::Model model = cache ? *cache->load(geometry.mesh_path, actor.where)
                                  : loadOrReport(geometry.mesh_path, actor.where);
      // The mesh's scale applies in the link frame, under the visual's origin.
      model.nodes[0].rest =
          Eigen::Affine3f(Eigen::Scaling(Eigen::Vector3f(geometry.scale.cast<float>()))) *
          model.nodes[0].rest;
      return model;
    }
    case UrdfGeometry::Kind::kBox:
      return engine::makeModel({engine::makeBox(size)}, {{0.7f, 0.7f, 0.72f}}, "box");
    case UrdfGeometry::Kind::kCylinder: {  // URDF cylinders are centred on the origin along z
      engine::Mesh mesh = engine::makeCylinder(size.x(), size.y());
      for (auto& p : mesh.positions) p.z() -= 0.5f * size.y();
      return engine::makeModel({mesh}, {{0.7f, 0.7f, 0.72f}}, "cylinder");
    }
    case UrdfGeometry::Kind::kSphere:
      return engine::makeModel({engine::makeSphere(size.x())}, {{0.7f, 0.7f, 0.72f}}, "sphere");
  }
  return {};
}

// Every visual of a URDF robot, placed by forward kinematics at its rest configuration:
// the script's explicit joint values, else the zero configuration (the shipped arm's
// "vertical" non-obstructive pose), clamped into the joint limits.
void appendRobotLinks(const ActorSpec& actor, ShotScene& scene, const UrdfRobot* parsed = nullptr,
                      ModelCache* cache = nullptr) {
  const UrdfRobot robot = parsed ? *parsed : parseUrdfFile(actor.urdf.string());
  RobotInstances links{actor.name, toKinematicTree(robot), {}, actor.world_from_base, {}};
  const planner::KinematicTree& tree = links.tree;
  Eigen::VectorXd q = Eigen::VectorXd::Zero(tree.dof());
  if (static_cast<int>(actor.rest_joints_rad.size()) == tree.dof())
    q = Eigen::Map<const Eigen::VectorXd>(actor.rest_joints_rad.data(), tree.dof());
  q = tree.clampToLimits(q);
  links.rest_q = q;
  std::vector<Eigen::Isometry3d> world_from_link;
  tree.forwardKinematics(q, world_from_link, actor.world_from_base);
  for (const UrdfLink& link : robot.links) {
    const int index = tree.findLink(link.name);
    if (index < 0) continue;
    for (size_t v = 0; v < link.visuals.size(); ++v) {
      const UrdfGeometry& visual = link.visuals[v];
      engine::Model model = visualModel(visual, actor, cache);
      for (engine::Material& material : model.materials)
        material.base_color = visual.color.cast<float>();
      if (model.materials.empty()) {
        engine::Material material;
        material.base_color = visual.color.cast<float>();
        model.materials.push_back(material);
        for (engine::Mesh& mesh : model.meshes) mesh.material = 0;
      }
      std::string name = actor.name + "/" + link.name;
      if (v > 0) name += "#" + std::to_string(v + 1);
      links.visuals.push_back(
          {add(scene, name, std::move(model),
               toFloat(world_from_link[static_cast<size_t>(index)] * visual.origin)),
           index, visual.origin});
    }
  }
  scene.robots.push_back(std::move(links));
}

}  // namespace

int ShotScene::find(const std::string& name) const {
  for (size_t i = 0; i < instances.size(); ++i)
    if (instances[i].name == name) return static_cast<int>(i);
  return -1;
}

namespace {

// Where the scene's models and object placements come from: files (read here) or a LoadedShot.
struct SceneSources {
  std::function<engine::Model(size_t)> prop, actor, object;       // by index into the Shot's lists
  ModelCache* cache = nullptr;  // the run's models, for the robots' visual meshes
  std::function<std::optional<Eigen::Affine3f>(size_t)> resolved;  // an object's resolved pose
  std::function<const UrdfRobot*(size_t)> robot;                   // an actor's parsed URDF
};

ShotScene buildScene(const Shot& shot, const SceneSources& sources) {
  ShotScene scene;
  std::map<std::string, float> prop_top_world;  // prop name -> world z of its top
  for (size_t i = 0; i < shot.props.size(); ++i) {
    const PropSpec& prop = shot.props[i];
    struct {
      engine::Model model;
      Eigen::Affine3f world_from_model;
    } p{sources.prop(i), toFloat(prop.world_from_prop)};
    const auto bounds = engine::modelBounds(p.model, engine::Pose(p.model).worldTransforms());
    float top = -1e30f;
    for (int c = 0; c < 8; ++c)
      top = std::max(
          top, (p.world_from_model * bounds.corner(static_cast<Eigen::AlignedBox3f::CornerType>(c)))
                   .z());
    prop_top_world[prop.name] = top;
    add(scene, prop.name, std::move(p.model), p.world_from_model);
  }
  for (size_t i = 0; i < shot.actors.size(); ++i) {
    const ActorSpec& actor = shot.actors[i];
    // Humanoids stand in their asset's rest pose, robots in their rest configuration, until
    // an animation poses them.
    if (!actor.asset.empty()) add(scene, actor.name, sources.actor(i), toFloat(actor.world_from_base));
    if (!actor.urdf.empty()) appendRobotLinks(actor, scene, sources.robot(i), sources.cache);
  }
  for (size_t i = 0; i < shot.objects.size(); ++i) {
    const ObjectSpec& object = shot.objects[i];
    struct {
      engine::Model model;
      Eigen::Affine3f world_from_model;
    } p{sources.object(i), toFloat(object.world_from_object)};
    if (const std::optional<Eigen::Affine3f> resolved = sources.resolved(i)) {
      p.world_from_model = *resolved;
    } else if (!object.support_height_known) {
      // Rest the object's lowest point on the support's top.
      const auto it = prop_top_world.find(object.support);
      if (it == prop_top_world.end())
        throw InputError(object.where, "object '" + object.name + "' rests on '" + object.support +
                                           "', which is not a prop of this scene");
      const auto bounds = engine::modelBounds(p.model, engine::Pose(p.model).worldTransforms());
      float bottom = 1e30f;
      for (int c = 0; c < 8; ++c)
        bottom = std::min(bottom, (p.world_from_model *
                                   bounds.corner(static_cast<Eigen::AlignedBox3f::CornerType>(c)))
                                      .z());
      p.world_from_model.pretranslate(Eigen::Vector3f(0, 0, it->second - bottom));
    }
    add(scene, object.name, std::move(p.model), p.world_from_model);
  }
  return scene;
}

}  // namespace

ShotScene loadShotScene(const Shot& shot) {
  SceneSources sources;
  sources.prop = [&](size_t i) {
    return loadOrReport(shot.props[i].asset, shot.props[i].where, shot.props[i].scale);
  };
  sources.actor = [&](size_t i) {
    return loadOrReport(shot.actors[i].asset, shot.actors[i].where,
                        Eigen::Vector3d::Constant(shot.actors[i].scale));
  };
  sources.object = [&](size_t i) {
    return loadOrReport(shot.objects[i].asset, shot.objects[i].where,
                        Eigen::Vector3d::Constant(shot.objects[i].scale));
  };
  sources.resolved = [](size_t) { return std::optional<Eigen::Affine3f>(); };
  sources.robot = [](size_t) -> const UrdfRobot* { return nullptr; };
  return buildScene(shot, sources);
}

ShotScene loadShotScene(const LoadedShot& loaded) {
  const auto copy = [](const std::shared_ptr<const engine::Model>& model, const std::string& what) {
    if (!model) throw std::logic_error("loadShotScene: the loaded shot has no model for " + what);
    return *model;
  };
  SceneSources sources;
  sources.prop = [&](size_t i) { return copy(loaded.props.at(i).model, loaded.shot.props[i].name); };
  sources.actor = [&](size_t i) {
    return copy(loaded.actors.at(i).model, loaded.shot.actors[i].name);
  };
  sources.object = [&](size_t i) {
    return copy(loaded.objects.at(i).model, loaded.shot.objects[i].name);
  };
  // The pose the planner starts from (the LoadedShot lifted it onto its support).
  sources.resolved = [&](size_t i) {
    return std::optional<Eigen::Affine3f>(toFloat(loaded.objects.at(i).world_from_object));
  };
  sources.robot = [&](size_t i) -> const UrdfRobot* {
    return loaded.actors.at(i).robot ? &*loaded.actors.at(i).robot : nullptr;
  };
  sources.cache = loaded.shot.models.get();
  return buildScene(loaded.shot, sources);
}

}  // namespace intent::app
