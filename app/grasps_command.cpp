#include "app/grasps_command.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <iomanip>
#include <map>
#include <set>
#include <sstream>

#include "app/diagnostic.hpp"
#include "app/did_you_mean.hpp"
#include "app/grasp_set_reader.hpp"
#include "app/loaded_shot.hpp"
#include "app/model_cache.hpp"
#include "engine/media/atomic_file.hpp"

namespace intent::app {

namespace fs = std::filesystem;
using Eigen::Isometry3d;
using Eigen::Vector3d;

const char* const kGraspsHelp =
    "usage: intent grasps OBJECT_MODEL --for ACTOR_MODEL_OR_URDF [--for ...] -o NAME.grasps.yaml\n"
    "                     [--max-grasps N] [--seed N] [--scale S] [-q] [-v]\n"
    "\n"
    "Generates a grasp set for OBJECT_MODEL (any model format intent reads; its static meshes,\n"
    "in the model frame a task script places the object in) and the effectors of each --for:\n"
    "a humanoid model with its rig file beside it gives both hands, a .urdf its gripper.\n"
    "Families: pinches on thin parts, power wraps round roughly cylindrical parts, two-hand\n"
    "palm squeezes on opposing flat faces (objects too large or heavy for one hand), gripper\n"
    "closures, hands with the gripper. Every grasp passes the physical check and the friction\n"
    "test (docs/grasp-sets.md); the file is in the documented schema and may be edited.\n"
    "\n"
    "  --for MODEL        a humanoid model (.glb with .rig.yaml beside it) or a robot .urdf;\n"
    "                     may be given twice (both hands and a gripper)\n"
    "  -o, --output FILE  the grasp file to write (NAME.grasps.yaml), atomically\n"
    "  --max-grasps N     cap on the set's size (default 300)\n"
    "  --seed N           surface sampling seed (default 1); same input and seed, same file\n"
    "  --scale S          the uniform scale the object is used at (recorded as `scale`)\n"
    "\n"
    "exit status: 0 written, 1 no grasp holds (the reason is printed), 2 invalid input\n";

namespace {

[[noreturn]] void fail(const std::string& file, const std::string& message) {
  throw InputError({file, 0, 0}, message);
}

std::string capital(const std::string& s) {
  std::string out = s;
  if (!out.empty()) out[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(out[0])));
  return out;
}

// A URDF collision shape as a mesh in its link's frame.
planner::TriangleMesh shapeMesh(const UrdfGeometry& g, ModelCache& cache, const std::string& file) {
  planner::TriangleMesh mesh;
  switch (g.kind) {
    case UrdfGeometry::Kind::kMesh:
      mesh = staticMesh(*cache.load(g.mesh_path, {file, 0, 0}), "link", g.scale);
      break;
    case UrdfGeometry::Kind::kBox:
      mesh = planner::makeBoxMesh("link", g.size);
      break;
    case UrdfGeometry::Kind::kCylinder: {
      // A 16-sided prism circumscribing the cylinder, centred on the origin.
      const int n = 16;
      const double r = g.size.x() / std::cos(M_PI / n), h = 0.5 * g.size.y();
      for (int i = 0; i < n; ++i) {
        const double a = 2 * M_PI * i / n;
        mesh.vertices.push_back({r * std::cos(a), r * std::sin(a), -h});
        mesh.vertices.push_back({r * std::cos(a), r * std::sin(a), h});
      }
      mesh.vertices.push_back({0, 0, -h});
      mesh.vertices.push_back({0, 0, h});
      for (int i = 0; i < n; ++i) {
        const int j = (i + 1) % n;
        mesh.triangles.push_back({2 * i, 2 * j, 2 * j + 1});
        mesh.triangles.push_back({2 * i, 2 * j + 1, 2 * i + 1});
        mesh.triangles.push_back({2 * n, 2 * j, 2 * i});
        mesh.triangles.push_back({2 * n + 1, 2 * i + 1, 2 * j + 1});
      }
      break;
    }
    case UrdfGeometry::Kind::kSphere:
      mesh = planner::makeCapsuleMesh("link", g.size.x() / std::cos(M_PI / 8), 0.0, 8);
      break;
  }
  for (Vector3d& v : mesh.vertices) v = g.origin * v;
  return mesh;
}

std::string number(double v, int digits) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << v;
  std::string out = s.str();
  if (out.find('.') != std::string::npos) {
    while (!out.empty() && out.back() == '0') out.pop_back();
    if (!out.empty() && out.back() == '.') out.pop_back();
  }
  if (out == "-0") out = "0";
  return out;
}

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

}  // namespace

planner::GeneratorEffector urdfGripperEffector(const UrdfRobot& robot, ModelCache& cache) {
  const std::vector<const UrdfJoint*> fingers = robotFingerJoints(robot);
  const bool has_tool = std::any_of(robot.links.begin(), robot.links.end(),
                                    [](const UrdfLink& l) { return l.name == "tool"; });
  if (!has_tool)
    fail(robot.file, "the robot has no link 'tool' (the gripper frame grasp files use, +Z "
                     "approaching): add a fixed link 'tool' at the grasp centre");
  if (fingers.empty())
    fail(robot.file, "the robot's gripper has no finger joints (movable joints off the chain "
                     "from the root to link 'tool'): it cannot grasp");
  auto parentJoint = [&](const std::string& link) -> const UrdfJoint* {
    for (const UrdfJoint& j : robot.joints)
      if (j.child == link) return &j;
    return nullptr;
  };
  // The chain from tool up; the effector's root is the highest chain link a finger hangs from.
  std::vector<std::string> chain{"tool"};
  while (const UrdfJoint* j = parentJoint(chain.back())) chain.push_back(j->parent);
  std::size_t root_at = 0;
  for (const UrdfJoint* f : fingers) {
    const auto it = std::find(chain.begin(), chain.end(), f->parent);
    if (it == chain.end())
      fail(robot.file, "finger joint '" + f->name + "' does not hang from the chain to 'tool'");
    root_at = std::max(root_at, static_cast<std::size_t>(it - chain.begin()));
  }
  const std::string root = chain[root_at];
  planner::GeneratorEffector e;
  e.kind = planner::GeneratorEffector::Kind::kGripper;
  e.model.name = "gripper";
  std::map<std::string, int> link_of;
  auto addLink = [&](const std::string& name, int parent, const Isometry3d& origin,
                     const UrdfJoint* dof_joint) {
    planner::EffectorLink l;
    l.name = name;
    l.parent = parent;
    l.parent_from_link = origin;
    if (dof_joint)
      l.dofs.push_back({dof_joint->name, dof_joint->axis, dof_joint->lower, dof_joint->upper,
                        dof_joint->type == planner::JointType::kPrismatic});
    planner::TriangleMesh mesh;
    mesh.name = name;
    for (const UrdfLink& ul : robot.links)
      if (ul.name == name)
        for (const UrdfGeometry& g : ul.collisions) {
          const planner::TriangleMesh part = shapeMesh(g, cache, robot.file);
          const int base = static_cast<int>(mesh.vertices.size());
          mesh.vertices.insert(mesh.vertices.end(), part.vertices.begin(), part.vertices.end());
          for (const auto& t : part.triangles) mesh.triangles.push_back(t + Eigen::Vector3i::Constant(base));
        }
    if (!mesh.triangles.empty()) l.mesh = std::make_shared<const planner::ContactObject>(mesh);
    link_of[name] = static_cast<int>(e.model.links.size());
    e.model.links.push_back(std::move(l));
  };
  addLink(root, -1, Isometry3d::Identity(), nullptr);
  std::set<std::string> finger_names;
  for (const UrdfJoint* f : fingers) finger_names.insert(f->name);
  // Every link below the root, parents first (joints in file order, repeated until stable).
  for (bool grew = true; grew;) {
    grew = false;
    for (const UrdfJoint& j : robot.joints)
      if (link_of.count(j.parent) && !link_of.count(j.child)) {
        addLink(j.child, link_of.at(j.parent), j.origin, finger_names.count(j.name) ? &j : nullptr);
        grew = true;
      }
  }
  Isometry3d root_from_tool = Isometry3d::Identity();
  for (std::size_t i = root_at; i > 0; --i) root_from_tool = root_from_tool * parentJoint(chain[i - 1])->origin;
  e.model.root_from_effector = root_from_tool;
  // Open and closed: the limit that takes the finger's geometry nearer the tool's Z axis closes.
  const Vector3d axis_o = root_from_tool.translation();
  const Vector3d axis_d = root_from_tool.linear().col(2);
  for (const UrdfJoint* f : fingers) {
    e.gripper.finger_keys.push_back(f->name);
    e.gripper.finger_links.push_back(f->child);
    const int li = e.model.find(f->child);
    auto offAxis = [&](double q) {
      planner::EffectorPosture p{{f->name, q}};
      const auto world = planner::poseEffector(e.model, p, root_from_tool);
      // poseEffector places the effector frame at its argument: with root_from_tool the root
      // sits at the identity.
      const auto& l = e.model.links[static_cast<std::size_t>(li)];
      Vector3d c = world[static_cast<std::size_t>(li)].translation();
      if (l.mesh) {
        c.setZero();
        for (const auto& v : l.mesh->mesh().vertices) c += world[static_cast<std::size_t>(li)] * v;
        c /= static_cast<double>(l.mesh->mesh().vertices.size());
      }
      const Vector3d r = c - axis_o;
      return (r - r.dot(axis_d) * axis_d).norm();
    };
    const bool upper_closes = offAxis(f->upper) < offAxis(f->lower);
    e.gripper.open.push_back(upper_closes ? f->lower : f->upper);
    e.gripper.closed.push_back(upper_closes ? f->upper : f->lower);
  }
  return e;
}

std::vector<planner::GeneratorEffector> actorEffectors(const fs::path& actor, ModelCache& cache) {
  std::string ext = actor.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (!fs::exists(actor)) fail(actor.string(), "no such file");
  if (ext == ".urdf") return {urdfGripperEffector(parseUrdfFile(actor.string()), cache)};
  const auto rig_path = ext == ".yaml" ? std::optional<fs::path>(actor) : rigFileFor(actor);
  if (!rig_path || !fs::exists(*rig_path))
    fail(actor.string(), "a humanoid needs its rig file beside it (" +
                             actor.stem().string() + ".rig.yaml: finger bones, their DOFs and "
                             "collision capsules; docs/assets.md); give a .urdf for a robot");
  const RigFile rig = readRigFile(*rig_path);
  return {rigHandEffector(rig, "left"), rigHandEffector(rig, "right")};
}

planner::TriangleMesh objectMesh(const fs::path& model, ModelCache& cache, double scale) {
  if (!fs::exists(model)) fail(model.string(), "no such file");
  const auto m = cache.load(model, {model.string(), 0, 0}, Vector3d::Constant(scale));
  planner::TriangleMesh mesh = staticMesh(*m, model.stem().string());
  return mesh;
}

std::string graspSetYaml(const planner::GeneratedGraspSet& g, const std::string& asset,
                         double scale) {
  std::ostringstream y;
  std::map<std::string, int> counts;
  for (const auto& grasp : g.set.grasps) ++counts[planner::toString(grasp.grasp_class)];
  y << "# Generated by 'intent grasps' (planner/manipulation/grasp_generator.cpp). Edit freely: "
       "delete grasps (renumber ids 0, 1, ... and fix counts), or adjust poses and fingers; "
       "'intent check' validates the file. Schema: docs/grasp-sets.md.\n"
    << "object: " << g.set.object << "\n"
    << "asset: " << quoted(asset) << "\n"
    << "frame: object frame = the model's frame as imported (Z up, metres)\n"
    << "poses: object_from_effector; left_hand/right_hand = that hand bone's frame (the rig "
       "file), gripper = link 'tool' of the URDF\n"
    << "rule: " << quoted(g.rule) << "\n";
  if (scale != 1.0) y << "scale: " << number(scale, 9) << "\n";
  y << "counts: {total: " << g.set.grasps.size() << ", one_arm: " << counts["one_arm"]
    << ", two_arm: " << counts["two_arm"] << ", three_arm: " << counts["three_arm"] << "}\n"
    << "grasps:\n";
  for (std::size_t i = 0; i < g.set.grasps.size(); ++i) {
    const planner::Grasp& grasp = g.set.grasps[i];
    y << "  - id: " << i;
    if (i < g.quality.size())
      y << "  # quality " << number(g.quality[i].score(), 3) << " (" << g.quality[i].resisted
        << " of 26 gravity directions resisted, " << g.quality[i].contacts << " contacts)";
    y << "\n    class: " << planner::toString(grasp.grasp_class) << "\n    family: " << grasp.family
      << "\n    effectors:\n";
    for (const auto& e : grasp.effectors) {
      Eigen::Quaterniond q(e.object_from_effector.linear());
      q.normalize();
      if (q.w() < 0) q.coeffs() = -q.coeffs();
      const Vector3d p = e.object_from_effector.translation();
      y << "      - effector: " << e.effector << "\n        position: [" << number(p.x(), 9)
        << ", " << number(p.y(), 9) << ", " << number(p.z(), 9) << "]\n"
        << "        orientation_wxyz: [" << number(q.w(), 9) << ", " << number(q.x(), 9) << ", "
        << number(q.y(), 9) << ", " << number(q.z(), 9) << "]\n"
        << "        posture: " << e.posture << "\n        fingers: {";
      bool first = true;
      for (const auto& [k, v] : e.fingers) {
        y << (first ? "" : ", ") << k << ": " << number(v, 6);
        first = false;
      }
      y << "}\n";
    }
  }
  return y.str();
}

ExitCode runGraspsCommand(const std::vector<std::string>& args, Console& console) {
  std::vector<std::string> positional, fors;
  std::string output;
  int max_grasps = 300;
  std::uint64_t seed = 1;
  double scale = 1.0;
  const std::vector<std::string> options = {"--for",   "--output", "--max-grasps", "--seed",
                                            "--scale", "--help",   "--quiet",      "--verbose"};
  std::set<std::string> seen;
  for (std::size_t i = 0; i < args.size(); ++i) {
    std::string arg = args[i], value;
    if (arg == "-h" || arg == "--help") {
      console.result(kGraspsHelp);
      return ExitCode::kSuccess;
    }
    if (arg == "-q" || arg == "--quiet" || arg == "-v" || arg == "--verbose") continue;
    if (arg.size() > 1 && arg[0] == '-') {
      bool inline_value = false;
      if (const size_t eq = arg.find('='); eq != std::string::npos && arg.rfind("--", 0) == 0) {
        value = arg.substr(eq + 1);
        arg = arg.substr(0, eq);
        inline_value = true;
      }
      if (arg == "-o") arg = "--output";
      if (std::find(options.begin(), options.begin() + 5, arg) == options.begin() + 5)
        throw InputError({}, "unknown option '" + arg + "' for 'intent grasps'" +
                                 didYouMean(arg, options) + "; see 'intent grasps --help'");
      if (!inline_value) {
        if (i + 1 >= args.size()) throw InputError({}, "option '" + arg + "' needs a value");
        value = args[++i];
      }
      if (arg != "--for" && !seen.insert(arg).second)
        throw InputError({}, "option '" + arg + "' is given twice");
      if (arg == "--for") {
        fors.push_back(value);
      } else if (arg == "--output") {
        output = value;
      } else if (arg == "--max-grasps") {
        const auto [end, ec] = std::from_chars(value.data(), value.data() + value.size(), max_grasps);
        if (ec != std::errc() || end != value.data() + value.size() || max_grasps < 1)
          throw InputError({}, "--max-grasps needs a whole number of at least 1, got '" + value + "'");
      } else if (arg == "--seed") {
        const auto [end, ec] = std::from_chars(value.data(), value.data() + value.size(), seed);
        if (ec != std::errc() || end != value.data() + value.size())
          throw InputError({}, "--seed needs a non-negative whole number, got '" + value + "'");
      } else if (arg == "--scale") {
        const auto [end, ec] = std::from_chars(value.data(), value.data() + value.size(), scale);
        if (ec != std::errc() || end != value.data() + value.size() || !(scale > 0) ||
            !std::isfinite(scale))
          throw InputError({}, "--scale needs a positive number, got '" + value + "'");
      }
      continue;
    }
    positional.push_back(arg);
  }
  if (positional.size() != 1)
    throw InputError({}, positional.empty()
                             ? "'intent grasps' needs an object model; see 'intent grasps --help'"
                             : "'intent grasps' takes one object model, got '" + positional[1] +
                                   "' as well");
  if (fors.empty())
    throw InputError({}, "'intent grasps' needs --for ACTOR_MODEL_OR_URDF (a humanoid with its rig "
                         "file, or a robot URDF)");
  if (output.empty()) throw InputError({}, "'intent grasps' needs -o NAME.grasps.yaml");
  ModelCache cache;
  const fs::path object_path = positional[0];
  planner::TriangleMesh mesh = objectMesh(object_path, cache, scale);
  std::vector<planner::GeneratorEffector> effectors;
  std::set<std::string> names;
  for (const auto& f : fors)
    for (auto& e : actorEffectors(f, cache)) {
      if (!names.insert(e.model.name).second)
        throw InputError({f, 0, 0}, "a second '" + e.model.name + "': give each kind of effector once");
      effectors.push_back(std::move(e));
    }
  if (const std::string problem = planner::graspableMeshProblem(mesh); !problem.empty())
    throw InputError({object_path.string(), 0, 0}, problem);
  planner::GraspGeneratorOptions opt;
  opt.seed = seed;
  opt.max_grasps = max_grasps;
  const planner::GeneratedGraspSet generated =
      planner::generateGraspSet(mesh, object_path.stem().string(), effectors, opt);
  std::ostringstream summary;
  for (const auto& [family, n] : generated.candidates)
    summary << " " << family << " "
            << (generated.kept.count(family) ? generated.kept.at(family) : 0) << "/" << n;
  console.detail("intent grasps: kept/tried per family:" + summary.str());
  if (generated.set.grasps.empty()) {
    console.error(object_path.string() + ": no grasp: " + generated.reason);
    return ExitCode::kNoSolution;
  }
  engine::writeFileAtomically(output, graspSetYaml(generated, object_path.filename().string(), scale));
  std::vector<double> q;
  for (const auto& x : generated.quality) q.push_back(x.score());
  std::sort(q.begin(), q.end());
  std::ostringstream line;
  line << "wrote " << output << ": " << generated.set.grasps.size() << " grasps;" << summary.str()
       << " (kept/tried); quality min " << number(q.front(), 2) << ", median "
       << number(q[q.size() / 2], 2) << ", max " << number(q.back(), 2);
  if (!generated.reason.empty()) line << "; note: " << generated.reason;
  console.result(line.str());
  return ExitCode::kSuccess;
}

}  // namespace intent::app
