#include "app/render_shot.hpp"

#include <algorithm>
#include <cstdio>
#include <map>
#include <system_error>

#include "app/urdf.hpp"
#include "engine/assets/model.hpp"
#include "engine/assets/primitives.hpp"
#include "engine/media/frame_writer.hpp"
#include "engine/render/renderer.hpp"

namespace intent::app {
namespace {

engine::Model loadOrReport(const std::filesystem::path& file, const SourceLocation& where) {
  try {
    return engine::loadModel(file);
  } catch (const engine::AssetError& e) {
    throw InputError(where, e.what());
  }
}

Eigen::Affine3f toFloat(const Eigen::Isometry3d& pose) {
  return Eigen::Affine3f(pose.matrix().cast<float>());
}

// One loaded model and where it stands.
struct Placed {
  engine::Model model;
  Eigen::Affine3f world_from_model;
};

// A URDF visual shape as a model in its link's frame (meshes from file, primitives built).
engine::Model visualModel(const UrdfGeometry& geometry, const ActorSpec& actor) {
  const Eigen::Vector3f size = geometry.size.cast<float>();
  switch (geometry.kind) {
    case UrdfGeometry::Kind::kMesh: {
      engine::Model model = loadOrReport(geometry.mesh_path, actor.where);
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
void appendRobotLinks(const ActorSpec& actor, std::vector<Placed>& placed) {
  const UrdfRobot robot = parseUrdfFile(actor.urdf.string());
  const planner::KinematicTree tree = toKinematicTree(robot);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(tree.dof());
  if (static_cast<int>(actor.rest_joints_rad.size()) == tree.dof())
    q = Eigen::Map<const Eigen::VectorXd>(actor.rest_joints_rad.data(), tree.dof());
  q = tree.clampToLimits(q);
  std::vector<Eigen::Isometry3d> world_from_link;
  tree.forwardKinematics(q, world_from_link, actor.world_from_base);
  for (const UrdfLink& link : robot.links) {
    const int index = tree.findLink(link.name);
    if (index < 0) continue;
    for (const UrdfGeometry& visual : link.visuals) {
      engine::Model model = visualModel(visual, actor);
      for (engine::Material& material : model.materials)
        material.base_color = visual.color.cast<float>();
      if (model.materials.empty()) {
        engine::Material material;
        material.base_color = visual.color.cast<float>();
        model.materials.push_back(material);
        for (engine::Mesh& mesh : model.meshes) mesh.material = 0;
      }
      placed.push_back(
          {std::move(model), toFloat(world_from_link[static_cast<size_t>(index)] * visual.origin)});
    }
  }
}

// Loads every model of the shot (props, humanoid actors, objects) before anything is
// written. Objects placed on a surface whose height the script left open are lifted onto
// the top of that prop's bounds.
std::vector<Placed> loadShotModels(const Shot& shot) {
  std::vector<Placed> placed;
  std::map<std::string, float> prop_top_world;  // prop name -> world z of its top
  for (const PropSpec& prop : shot.props) {
    Placed p{loadOrReport(prop.asset, prop.where), toFloat(prop.world_from_prop)};
    const auto bounds = engine::modelBounds(p.model, engine::Pose(p.model).worldTransforms());
    float top = -1e30f;
    for (int c = 0; c < 8; ++c)
      top = std::max(
          top, (p.world_from_model * bounds.corner(static_cast<Eigen::AlignedBox3f::CornerType>(c)))
                   .z());
    prop_top_world[prop.name] = top;
    placed.push_back(std::move(p));
  }
  for (const ActorSpec& actor : shot.actors) {
    // Humanoids stand in their asset's rest pose, robots in their rest configuration, until
    // a plan poses them.
    if (!actor.asset.empty())
      placed.push_back({loadOrReport(actor.asset, actor.where), toFloat(actor.world_from_base)});
    if (!actor.urdf.empty()) appendRobotLinks(actor, placed);
  }
  for (const ObjectSpec& object : shot.objects) {
    Placed p{loadOrReport(object.asset, object.where), toFloat(object.world_from_object)};
    if (!object.support_height_known) {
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
    placed.push_back(std::move(p));
  }
  return placed;
}

std::string frameName(const Shot& shot, int frame) {
  char number[16];
  std::snprintf(number, sizeof number, "%04d", frame);
  return shot.name + "." + number + ".png";
}

}  // namespace

void renderShot(const Shot& shot, const RenderRequest& request, const FrameProgress& progress) {
  if (request.first_frame < 1 || request.last_frame < request.first_frame)
    throw InputError({}, "--frames must be A-B with 1 <= A <= B, not " +
                             std::to_string(request.first_frame) + "-" +
                             std::to_string(request.last_frame));
  // Everything that can fail on input or on this machine happens before the folder exists.
  std::vector<Placed> placed = loadShotModels(shot);
  engine::RenderSettings settings;
  settings.width = request.width;
  settings.height = request.height;
  engine::Renderer renderer(settings);
  engine::Scene scene;
  for (const Placed& p : placed)
    scene.instances.push_back({renderer.upload(p.model), p.world_from_model, {}});

  engine::Camera camera;
  const float aspect = static_cast<float>(request.width) / static_cast<float>(request.height);
  if (shot.camera) {
    camera.position = shot.camera->position.cast<float>();
    camera.look_at = shot.camera->look_at.cast<float>();
    camera.vertical_fov_rad = static_cast<float>(shot.camera->vertical_fov_rad);
    const float distance = (camera.position - camera.look_at).norm();
    const float radius = 0.5f * renderer.bounds(scene).diagonal().norm();
    camera.near_m = std::max(0.01f, std::min(0.1f, 0.1f * distance));
    camera.far_m = distance + 40 * std::max(radius, 1.0f);
  } else {
    camera =
        engine::frameBounds(renderer.bounds(scene), aspect, Eigen::Vector3f(1.0f, -1.3f, 0.75f));
  }

  std::error_code ec;
  std::filesystem::create_directories(request.output_dir, ec);
  if (ec)
    throw InputError(
        {}, "cannot create output folder " + request.output_dir.string() + ": " + ec.message());
  engine::FrameWriter writer;
  const int total = request.last_frame - request.first_frame + 1;
  for (int frame = request.first_frame; frame <= request.last_frame; ++frame) {
    // Frame f is at t = (f - 1) / fps; with no plan yet the scene is still.
    writer.push(request.output_dir / frameName(shot, frame), renderer.render(scene, camera));
    if (progress) progress(frame - request.first_frame + 1, total);
  }
  writer.finish();
}

}  // namespace intent::app
