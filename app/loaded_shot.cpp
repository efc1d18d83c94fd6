#include "app/loaded_shot.hpp"

#include "app/auto_grasps.hpp"
#include "app/model_cache.hpp"

#include <algorithm>
#include <limits>
#include <sstream>

#include "app/diagnostic.hpp"

namespace intent::app {

namespace {


// A closed prism of `sides` faces around the z axis, centred on the origin (URDF cylinder).
planner::TriangleMesh cylinderMesh(const std::string& name, double radius_m, double length_m) {
  constexpr int kSides = 16;
  planner::TriangleMesh mesh;
  mesh.name = name;
  const double half = 0.5 * length_m;
  // Circumscribed polygon, so the prism contains the cylinder.
  const double r = radius_m / std::cos(M_PI / kSides);
  for (int i = 0; i < kSides; ++i) {
    const double a = 2 * M_PI * i / kSides;
    mesh.vertices.push_back({r * std::cos(a), r * std::sin(a), -half});
    mesh.vertices.push_back({r * std::cos(a), r * std::sin(a), half});
  }
  const int bottom = static_cast<int>(mesh.vertices.size());
  mesh.vertices.push_back({0, 0, -half});
  mesh.vertices.push_back({0, 0, half});
  for (int i = 0; i < kSides; ++i) {
    const int j = (i + 1) % kSides;
    mesh.triangles.push_back({2 * i, 2 * j, 2 * j + 1});
    mesh.triangles.push_back({2 * i, 2 * j + 1, 2 * i + 1});
    mesh.triangles.push_back({bottom, 2 * j, 2 * i});
    mesh.triangles.push_back({bottom + 1, 2 * i + 1, 2 * j + 1});
  }
  return mesh;
}

// A URDF collision shape as a mesh in its link's frame.
planner::TriangleMesh collisionMesh(const UrdfGeometry& geometry, const std::string& name,
                                    ModelCache& cache, const SourceLocation& where) {
  planner::TriangleMesh mesh;
  switch (geometry.kind) {
    case UrdfGeometry::Kind::kMesh:
      mesh = staticMesh(*cache.load(geometry.mesh_path, where), name, geometry.scale);
      break;
    case UrdfGeometry::Kind::kBox:
      mesh = planner::makeBoxMesh(name, geometry.size);
      break;
    case UrdfGeometry::Kind::kCylinder:
      mesh = cylinderMesh(name, geometry.size.x(), geometry.size.y());
      break;
    case UrdfGeometry::Kind::kSphere: {
      // A capsule of zero length is a polyhedron around the sphere.
      mesh = planner::makeCapsuleMesh(name, geometry.size.x() / std::cos(M_PI / 8), 0.0, 8);
      break;
    }
  }
  for (Eigen::Vector3d& v : mesh.vertices) v = geometry.origin * v;
  return mesh;
}

double lowestZ(const planner::TriangleMesh& mesh, const Eigen::Isometry3d& world_from_mesh) {
  double z = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3d& v : mesh.vertices) z = std::min(z, (world_from_mesh * v).z());
  return z;
}

double highestZ(const planner::TriangleMesh& mesh, const Eigen::Isometry3d& world_from_mesh) {
  double z = -std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3d& v : mesh.vertices) z = std::max(z, (world_from_mesh * v).z());
  return z;
}

}  // namespace

planner::TriangleMesh staticMesh(const engine::Model& model, const std::string& name,
                                 const Eigen::Vector3d& scale) {
  planner::TriangleMesh out;
  out.name = name;
  const std::vector<Eigen::Affine3f> node_world = engine::Pose(model).worldTransforms();
  for (const engine::Mesh& mesh : model.meshes) {
    if (mesh.skin >= 0) continue;  // skinned meshes deform; their owners model collisions
    const Eigen::Affine3f placement =
        mesh.node >= 0 ? node_world[static_cast<size_t>(mesh.node)] : Eigen::Affine3f::Identity();
    const int base = static_cast<int>(out.vertices.size());
    for (const Eigen::Vector3f& p : mesh.positions)
      out.vertices.push_back(scale.cwiseProduct((placement * p).cast<double>()));
    for (size_t i = 0; i + 2 < mesh.indices.size(); i += 3)
      out.triangles.push_back({base + static_cast<int>(mesh.indices[i]),
                               base + static_cast<int>(mesh.indices[i + 1]),
                               base + static_cast<int>(mesh.indices[i + 2])});
  }
  return out;
}

std::vector<std::string> terminalNotes(const LoadedShot& loaded) {
  std::vector<std::string> lines;
  for (const ShotWarning& n : loaded.shot.notes)
    lines.push_back(n.where.file + ":" + std::to_string(n.where.line) + ":" +
                    std::to_string(n.where.column) + ": note: " + n.message);
  lines.insert(lines.end(), loaded.notes.begin(), loaded.notes.end());
  return lines;
}

LoadedShot loadShot(Shot shot) {
  LoadedShot loaded;
  // The compiler's cache: the models it measured are not read again.
  if (!shot.models) shot.models = std::make_shared<ModelCache>();
  ModelCache& cache = *shot.models;
  for (const PropSpec& prop : shot.props) {
    LoadedProp p;
    p.model = cache.load(prop.asset, prop.where, prop.scale);
    p.mesh = staticMesh(*p.model, prop.name);
    if (p.mesh.triangles.empty())
      throw InputError(prop.where, "prop '" + prop.name + "': its model '" + prop.asset.string() +
                                       "' has no static triangles to collide with");
    p.top_z_m = prop.top_height_m ? prop.world_from_prop.translation().z() + *prop.top_height_m
                                  : highestZ(p.mesh, prop.world_from_prop);
    loaded.props.push_back(std::move(p));
  }
  for (const ActorSpec& actor : shot.actors) {
    LoadedActor a;
    if (!actor.asset.empty())
      a.model = cache.load(actor.asset, actor.where, Eigen::Vector3d::Constant(actor.scale));
    if (!actor.urdf.empty()) {
      a.robot = actor.robot ? *actor.robot : parseUrdfFile(actor.urdf.string());
      for (const UrdfLink& link : a.robot->links)
        for (size_t i = 0; i < link.collisions.size(); ++i)
          a.collision.push_back(
              {link.name, collisionMesh(link.collisions[i],
                                        actor.name + "." + link.name +
                                            (i ? "." + std::to_string(i) : std::string()),
                                        cache, actor.where)});
    }
    loaded.actors.push_back(std::move(a));
  }
  for (const ObjectSpec& object : shot.objects) {
    LoadedObject o;
    o.model = cache.load(object.asset, object.where, Eigen::Vector3d::Constant(object.scale));
    o.mesh = staticMesh(*o.model, object.name);
    if (o.mesh.triangles.empty())
      throw InputError(object.where, "object '" + object.name + "': its model has no triangles");
    o.world_from_object = object.world_from_object;
    if (!object.support_height_known) {
      const auto prop = std::find_if(shot.props.begin(), shot.props.end(),
                                     [&](const PropSpec& p) { return p.name == object.support; });
      if (prop == shot.props.end())
        throw InputError(object.where, "object '" + object.name + "' rests on '" + object.support +
                                           "', which is not a prop of this scene");
      const double top = loaded.props[static_cast<size_t>(prop - shot.props.begin())].top_z_m;
      o.world_from_object.translation().z() += top - lowestZ(o.mesh, o.world_from_object);
    }
    o.grasps = object.grasp_set;  // read and validated by the compiler
    loaded.objects.push_back(std::move(o));
  }
  // Generated grasp sets, for the objects a task acts on (the others are never grasped).
  std::optional<std::vector<planner::GeneratorEffector>> effectors;
  for (size_t i = 0; i < shot.objects.size(); ++i) {
    const ObjectSpec& object = shot.objects[i];
    const bool acted_on = std::any_of(shot.tasks.begin(), shot.tasks.end(),
                                      [&](const TaskSpec& t) { return t.object == object.name; });
    if (!object.grasps_auto || !acted_on) continue;
    if (!effectors) effectors = shotEffectors(shot, cache);
    LoadedObject& o = loaded.objects[i];
    const AutoGraspSet set =
        autoGraspSet(o.mesh, object.name, object.asset.filename().string(), object.scale,
                     *effectors, graspCacheFolder(), object.grasps_where);
    o.grasps = set.set;
    o.grasps_from = set.source == AutoGraspSource::kCache ? "cache" : "generated";
    o.grasps_cache_file = set.cache_file;
    auto at = [&](const SourceLocation& w) {
      return w.file + ":" + std::to_string(w.line) + ":" + std::to_string(w.column) + ": ";
    };
    for (const std::string& w : set.warnings)
      loaded.notes.push_back(at(object.grasps_where) + "warning: " + w);
    if (set.source == AutoGraspSource::kGenerated)
      loaded.notes.push_back(at(object.grasps_where) + "note: generated " +
                             std::to_string(set.set.grasps.size()) + " grasps for object '" +
                             object.name + "' (kept/tried: " + set.summary + ")" +
                             (set.cache_file.empty() ? "" : "; cached as " + set.cache_file.string()));
  }
  loaded.models_read = cache.count();
  loaded.shot = std::move(shot);
  return loaded;
}

}  // namespace intent::app
