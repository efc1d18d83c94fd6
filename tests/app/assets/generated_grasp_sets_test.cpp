// Generated grasp sets (issue 14) checked independently of the generator's own acceptance code.
// For each shipped prop the set for the shipped human's two hands and the arm6 gripper is
// generated through app (actorEffectors, objectMesh, generateGraspSet), written as a grasp
// file (graspSetYaml) and read back through app/grasp_set_reader against the rig's and the
// URDF's finger joints. Then every grasp read back is posed by this test's own code - the hand
// from human.rig.yaml read with yaml-cpp (bones, DOF axes, the 19 finger values, the rig's
// capsules), the gripper from arm6.urdf read with urdfdom - on the prop's mesh read by assimp
// here, and must pass:
// - the physical check (planner::checkGraspContacts + judgeGraspContacts at the 1 mm):
//   no non-pad body deeper than 1 mm, every pad within 1 mm of the surface, opposing pads apart;
// - the friction test: contact points found here under the pads (surface points within 1 mm,
//   normals from the exact signed distance), mu = 0.5 cones (8 edges) plus soft-finger
//   torsion mu * 2/3 * 5 mm for the hand's capsules, must balance the object's weight at its
//   centroid for at least one of the 26 cube directions - non-negative least squares solved
//   here by FNNLS on the Gram matrix (the generator runs Lawson-Hanson on the wrench matrix).
// Models nobody here made (Debian's assimp-testmodels) get a non-empty checked set or a reason.
#include <gtest/gtest.h>
#include <urdf_parser/urdf_parser.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <numbers>

#include "app/diagnostic.hpp"
#include "app/grasp_set_reader.hpp"
#include "app/grasps_command.hpp"
#include "app/model_cache.hpp"
#include "planner/manipulation/grasp_contact_check.hpp"
#include "tests/app/assets/asset_test_util.hpp"

namespace intent::asset_test {
namespace {

using Eigen::Isometry3d;
using Eigen::Vector3d;
constexpr double kTolerance_m = 0.001;  // the 1 mm
constexpr double kMu = 0.5;             // the friction coefficient

Vector3d vec3(const YAML::Node& n) { return {n[0].as<double>(), n[1].as<double>(), n[2].as<double>()}; }

struct RigBone {
  std::string name;
  int parent = -1;
  Vector3d head;
  std::vector<std::pair<Vector3d, std::string>> dofs;
  std::vector<planner::Capsule> capsules;
};

std::vector<RigBone> loadRig() {
  const YAML::Node rig = YAML::LoadFile(assetPath("human/human.rig.yaml"));
  std::vector<RigBone> bones;
  std::map<std::string, int> index;
  for (const auto& b : rig["bones"]) {
    RigBone r;
    r.name = b["name"].as<std::string>();
    if (!b["parent"].IsNull()) r.parent = index.at(b["parent"].as<std::string>());
    r.head = vec3(b["head"]);
    for (const auto& d : b["dofs"])
      r.dofs.emplace_back(vec3(d["axis"]), d["posture_key"] ? d["posture_key"].as<std::string>() : "");
    if (b["collision"]) {
      auto capsule = [](const YAML::Node& c) {
        return planner::Capsule{vec3(c["a"]), vec3(c["b"]), c["radius"].as<double>()};
      };
      if (b["collision"]["capsules"])
        for (const auto& c : b["collision"]["capsules"]) r.capsules.push_back(capsule(c));
      else
        r.capsules.push_back(capsule(b["collision"]["capsule"]));
    }
    index[r.name] = static_cast<int>(bones.size());
    bones.push_back(r);
  }
  return bones;
}

std::vector<Isometry3d> poseRig(const std::vector<RigBone>& bones,
                                const std::map<std::string, double>& fingers, const std::string& side) {
  std::vector<Isometry3d> world(bones.size());
  for (std::size_t i = 0; i < bones.size(); ++i) {
    const RigBone& b = bones[i];
    Isometry3d local = Isometry3d::Identity();
    local.translation() = b.head - (b.parent < 0 ? Vector3d::Zero() : bones[static_cast<std::size_t>(b.parent)].head);
    if (b.name.rfind(side, 0) == 0)
      for (const auto& [axis, key] : b.dofs)
        if (!key.empty()) local.linear() = local.linear() * Eigen::AngleAxisd(fingers.at(key), axis).toRotationMatrix();
    world[i] = b.parent < 0 ? local : world[static_cast<std::size_t>(b.parent)] * local;
  }
  return world;
}

bool descendsFrom(const std::vector<RigBone>& bones, int bone, int ancestor) {
  for (int b = bone; b >= 0; b = bones[static_cast<std::size_t>(b)].parent)
    if (b == ancestor) return true;
  return false;
}

struct Gripper {
  Isometry3d palm_from_tool;
  std::vector<Isometry3d> palm_from_pivot;
  std::vector<Vector3d> axes;
  planner::TriangleMesh palm, finger;
};

Isometry3d toIsometry(const urdf::Pose& p) {
  Isometry3d x = Isometry3d::Identity();
  x.translation() = Vector3d(p.position.x, p.position.y, p.position.z);
  double qx, qy, qz, qw;
  p.rotation.getQuaternion(qx, qy, qz, qw);
  x.linear() = Eigen::Quaterniond(qw, qx, qy, qz).toRotationMatrix();
  return x;
}

planner::TriangleMesh linkMesh(const urdf::ModelInterface& model, const std::string& link) {
  const auto l = model.getLink(link);
  const auto m = std::dynamic_pointer_cast<urdf::Mesh>(l->collision->geometry);
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(assetPath("robots/arm6/" + m->filename),
                                           aiProcess_Triangulate | aiProcess_JoinIdenticalVertices);
  planner::TriangleMesh out;
  const Isometry3d origin = toIsometry(l->collision->origin);
  for (unsigned i = 0; scene && i < scene->mNumMeshes; ++i) {
    const aiMesh* mesh = scene->mMeshes[i];
    const int base = static_cast<int>(out.vertices.size());
    for (unsigned v = 0; v < mesh->mNumVertices; ++v)
      out.vertices.push_back(origin * Vector3d(mesh->mVertices[v].x, mesh->mVertices[v].y, mesh->mVertices[v].z));
    for (unsigned f = 0; f < mesh->mNumFaces; ++f)
      out.triangles.emplace_back(base + static_cast<int>(mesh->mFaces[f].mIndices[0]),
                                 base + static_cast<int>(mesh->mFaces[f].mIndices[1]),
                                 base + static_cast<int>(mesh->mFaces[f].mIndices[2]));
  }
  return out;
}

Gripper loadGripper() {
  const auto model = urdf::parseURDFFile(assetPath("robots/arm6/arm6.urdf"));
  Gripper g;
  g.palm_from_tool = toIsometry(model->getJoint("tool_frame")->parent_to_joint_origin_transform);
  for (int i = 1; i <= 3; ++i) {
    const auto j = model->getJoint("finger" + std::to_string(i) + "_joint");
    g.palm_from_pivot.push_back(toIsometry(j->parent_to_joint_origin_transform));
    g.axes.emplace_back(j->axis.x, j->axis.y, j->axis.z);
  }
  g.palm = linkMesh(*model, "gripper_palm");
  g.finger = linkMesh(*model, "finger1");
  return g;
}

planner::TriangleMesh propMesh(const std::string& object) {
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(assetPath("props/" + object + ".glb"), aiProcess_Triangulate);
  planner::TriangleMesh m;
  for (const auto& t : worldTriangles(scene)) {
    const int base = static_cast<int>(m.vertices.size());
    for (const auto& p : t) m.vertices.push_back(p);
    m.triangles.emplace_back(base, base + 1, base + 2);
  }
  return m;
}

// The bodies of a grasp, posed by this test, with the opposing pad pairs.
struct Posed {
  std::vector<planner::GraspBody> bodies;
  std::vector<std::pair<int, int>> opposing;
};

Posed pose(const planner::Grasp& g, const std::vector<RigBone>& rig, const Gripper& gripper) {
  Posed out;
  std::vector<int> palms;
  for (const auto& e : g.effectors) {
    if (e.effector == "gripper") {
      const Isometry3d palm = e.object_from_effector * gripper.palm_from_tool.inverse();
      const int first = static_cast<int>(out.bodies.size());
      out.bodies.push_back({"gripper_palm", false, {}, gripper.palm, palm});
      for (int i = 0; i < 3; ++i) {
        const std::string joint = "finger" + std::to_string(i + 1) + "_joint";
        Isometry3d x = palm * gripper.palm_from_pivot[static_cast<std::size_t>(i)];
        x.rotate(Eigen::AngleAxisd(e.fingers.at(joint), gripper.axes[static_cast<std::size_t>(i)]));
        out.bodies.push_back({"finger" + std::to_string(i + 1), true, {}, gripper.finger, x});
      }
      out.opposing.insert(out.opposing.end(), {{first + 1, first + 2}, {first + 1, first + 3}, {first + 2, first + 3}});
      continue;
    }
    const std::string side = e.effector == "left_hand" ? "left" : "right";
    const auto world = poseRig(rig, e.fingers, side);
    int hand = -1;
    for (std::size_t i = 0; i < rig.size(); ++i)
      if (rig[i].name == side + "Hand") hand = static_cast<int>(i);
    const Isometry3d object_from_world = e.object_from_effector * world[static_cast<std::size_t>(hand)].inverse();
    int thumb_tip = -1, index_tip = -1;
    for (std::size_t i = 0; i < rig.size(); ++i) {
      if (rig[i].capsules.empty() || !descendsFrom(rig, static_cast<int>(i), hand)) continue;
      const Isometry3d x = object_from_world * world[i];
      const std::string part = rig[i].name.substr(side.size());
      const bool phalanx = part.find("Proximal") != std::string::npos ||
                           part.find("Intermediate") != std::string::npos ||
                           part.find("Distal") != std::string::npos;
      bool pad = false;
      if (e.posture.rfind("pinch", 0) == 0)
        pad = part == "ThumbDistal" || part == "IndexDistal";
      else if (e.posture == "palm")
        pad = part == "Hand";
      else if (e.posture.rfind("wrap", 0) == 0)
        pad = phalanx && part.rfind("Thumb", 0) != 0;
      else
        ADD_FAILURE() << "unknown hand posture " << e.posture;
      if (part == "ThumbDistal") thumb_tip = static_cast<int>(out.bodies.size());
      if (part == "IndexDistal") index_tip = static_cast<int>(out.bodies.size());
      if (part == "Hand") palms.push_back(static_cast<int>(out.bodies.size()));
      std::vector<planner::Capsule> posed;
      for (const auto& c : rig[i].capsules) posed.push_back({x * c.a, x * c.b, c.radius_m});
      out.bodies.push_back({rig[i].name, pad, posed, {}, {}});
    }
    if (e.posture.rfind("pinch", 0) == 0) out.opposing.push_back({thumb_tip, index_tip});
  }
  if (palms.size() == 2) out.opposing.push_back({palms[0], palms[1]});
  return out;
}

// Non-negative least squares, FNNLS of Bro and De Jong (1997): the active-set method on the
// Gram matrix A^T A (the generator runs Lawson-Hanson on A itself). Returns |A x - b| / |b|.
double nnlsResidualGram(const Eigen::MatrixXd& A, const Eigen::VectorXd& b) {
  const Eigen::Index n = A.cols();
  const Eigen::MatrixXd G = A.transpose() * A;
  const Eigen::VectorXd h = A.transpose() * b;
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
  std::vector<char> in(static_cast<std::size_t>(n), 0);
  auto solveOn = [&](Eigen::VectorXd& z) {
    std::vector<Eigen::Index> p;
    for (Eigen::Index j = 0; j < n; ++j)
      if (in[static_cast<std::size_t>(j)]) p.push_back(j);
    Eigen::MatrixXd Gp(static_cast<Eigen::Index>(p.size()), static_cast<Eigen::Index>(p.size()));
    Eigen::VectorXd hp(static_cast<Eigen::Index>(p.size()));
    for (std::size_t r = 0; r < p.size(); ++r) {
      hp[static_cast<Eigen::Index>(r)] = h[p[r]];
      for (std::size_t c = 0; c < p.size(); ++c) Gp(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) = G(p[r], p[c]);
    }
    const Eigen::VectorXd zp = Gp.completeOrthogonalDecomposition().solve(hp);
    z = Eigen::VectorXd::Zero(n);
    for (std::size_t r = 0; r < p.size(); ++r) z[p[r]] = zp[static_cast<Eigen::Index>(r)];
  };
  for (int outer = 0; outer < 4 * n + 20; ++outer) {
    const Eigen::VectorXd w = h - G * x;
    Eigen::Index t = -1;
    for (Eigen::Index j = 0; j < n; ++j)
      if (!in[static_cast<std::size_t>(j)] && w[j] > 1e-12 * (1 + b.norm()) && (t < 0 || w[j] > w[t])) t = j;
    if (t < 0) break;
    in[static_cast<std::size_t>(t)] = 1;
    Eigen::VectorXd z;
    solveOn(z);
    for (int inner = 0; inner < 4 * n + 20; ++inner) {
      double alpha = 2;
      for (Eigen::Index j = 0; j < n; ++j)
        if (in[static_cast<std::size_t>(j)] && z[j] <= 0) alpha = std::min(alpha, x[j] / (x[j] - z[j]));
      if (alpha > 1) break;
      x += alpha * (z - x);
      for (Eigen::Index j = 0; j < n; ++j)
        if (in[static_cast<std::size_t>(j)] && x[j] <= 1e-14) in[static_cast<std::size_t>(j)] = 0, x[j] = 0;
      solveOn(z);
    }
    x = z;
  }
  return (A * x - b).norm() / b.norm();
}

Vector3d gradient(const planner::ContactObject& o, const Vector3d& p) {
  Vector3d g;
  for (int k = 0; k < 3; ++k) {
    Vector3d e = Vector3d::Zero();
    e[k] = 1e-4;
    g[k] = (o.signedDistance(p + e) - o.signedDistance(p - e)) / 2e-4;
  }
  return g;
}

// How many of the 26 cube directions of gravity the pads' contacts can resist.
int resistedDirections(const planner::ContactObject& object, const Posed& posed, const Vector3d& centroid,
                       double scale_m) {
  struct Contact {
    Vector3d p, inward;
    bool soft;
  };
  std::vector<Contact> contacts;
  for (const auto& b : posed.bodies) {
    if (!b.is_pad) continue;
    std::vector<Vector3d> samples;  // points of the pad's core, with the radius to its skin
    std::vector<double> radius;
    for (const auto& c : b.capsules)
      for (int k = 0; k <= 16; ++k) {
        samples.push_back(c.a + (c.b - c.a) * (k / 16.0));
        radius.push_back(c.radius_m);
      }
    for (const auto& t : b.mesh.triangles) {  // a mesh pad: points of its triangles near the
      const Vector3d a = b.object_from_mesh * b.mesh.vertices[static_cast<std::size_t>(t[0])];
      const Vector3d u = b.object_from_mesh * b.mesh.vertices[static_cast<std::size_t>(t[1])] - a;
      const Vector3d v = b.object_from_mesh * b.mesh.vertices[static_cast<std::size_t>(t[2])] - a;
      const double reach = std::max({u.norm(), v.norm(), (u - v).norm()});
      if (object.surfaceDistance(a) > reach + kTolerance_m) continue;  // object, 1 mm apart
      const int n = std::clamp(static_cast<int>(reach / 0.001) + 1, 1, 80);
      for (int i = 0; i <= n; ++i)
        for (int j = 0; i + j <= n; ++j) {
          samples.push_back(a + u * (double(i) / n) + v * (double(j) / n));
          radius.push_back(0);
        }
    }
    std::vector<Contact> mine;
    for (std::size_t i = 0; i < samples.size(); ++i) {
      const double d = object.signedDistance(samples[i]) - radius[i];
      if (std::abs(d) > kTolerance_m) continue;
      const Vector3d n = gradient(object, samples[i]);
      if (n.norm() < 0.5) continue;
      const Vector3d p = samples[i] - (d + radius[i]) * n.normalized();
      bool near = false;
      for (const auto& c : mine) near = near || (c.p - p).norm() < 0.0015;
      if (!near) mine.push_back({p, -n.normalized(), !b.capsules.empty()});
    }
    contacts.insert(contacts.end(), mine.begin(), mine.end());
  }
  if (contacts.empty()) return 0;
  std::vector<Eigen::Matrix<double, 6, 1>> cols;
  for (const auto& c : contacts) {
    const Vector3d t1 = c.inward.unitOrthogonal(), t2 = c.inward.cross(t1), r = c.p - centroid;
    for (int k = 0; k < 8; ++k) {
      const double a = k * std::numbers::pi / 4;
      const Vector3d f = c.inward + kMu * (std::cos(a) * t1 + std::sin(a) * t2);
      Eigen::Matrix<double, 6, 1> w;
      w << f, r.cross(f) / scale_m;
      cols.push_back(w);
    }
    if (c.soft)
      for (double s : {1.0, -1.0}) {
        Eigen::Matrix<double, 6, 1> w;
        w << c.inward, (r.cross(c.inward) + s * kMu * (2.0 / 3.0) * 0.005 * c.inward) / scale_m;
        cols.push_back(w);
      }
  }
  Eigen::MatrixXd A(6, static_cast<Eigen::Index>(cols.size()));
  for (std::size_t i = 0; i < cols.size(); ++i) A.col(static_cast<Eigen::Index>(i)) = cols[i];
  int resisted = 0;
  for (int x = -1; x <= 1; ++x)
    for (int y = -1; y <= 1; ++y)
      for (int z = -1; z <= 1; ++z) {
        if (!x && !y && !z) continue;
        Eigen::VectorXd b(6);
        b << -Vector3d(x, y, z).normalized(), Vector3d::Zero();
        if (nnlsResidualGram(A, b) < 1e-6) return ++resisted;  // one is enough for the test
      }
  return resisted;
}

// Volume centroid of a closed mesh (divergence theorem), computed here.
Vector3d centroidOf(const planner::TriangleMesh& m) {
  double v = 0;
  Vector3d c = Vector3d::Zero();
  for (const auto& t : m.triangles) {
    const Vector3d &a = m.vertices[static_cast<std::size_t>(t[0])], &b = m.vertices[static_cast<std::size_t>(t[1])],
                   &d = m.vertices[static_cast<std::size_t>(t[2])];
    const double vol = a.dot(b.cross(d)) / 6.0;
    v += vol;
    c += vol * (a + b + d) / 4.0;
  }
  return c / v;
}

app::GraspEffectorCatalogue catalogue(const app::RigFile& rig, const app::UrdfRobot& robot) {
  app::GraspEffectorCatalogue c;
  c.arms["left_hand"].push_back(app::humanHandArm("human", "left", &rig));
  c.arms["right_hand"].push_back(app::humanHandArm("human", "right", &rig));
  c.arms["gripper"].push_back(app::robotGripperArm("robot", robot));
  return c;
}

// Generates for the human's hands and the gripper, writes, reads back, and checks every grasp.
// Returns the families seen.
std::map<std::string, int> generateAndCheck(const std::string& name, const planner::TriangleMesh& generator_mesh,
                                            const planner::TriangleMesh& check_mesh, std::string* reason) {
  app::ModelCache cache;
  auto effectors = app::actorEffectors(assetPath("human/human.glb"), cache);
  auto gripper = app::actorEffectors(assetPath("robots/arm6/arm6.urdf"), cache);
  effectors.push_back(std::move(gripper[0]));
  planner::GraspGeneratorOptions options;
  options.budget_scale = 0.6;  // fewer candidates than `intent grasps` tries: keeps each case < 10 s
  const auto generated = planner::generateGraspSet(generator_mesh, name, effectors, options);
  if (reason) *reason = generated.reason;
  std::map<std::string, int> families;
  if (generated.set.grasps.empty()) return families;
  const std::string text = app::graspSetYaml(generated, name + ".glb");
  const app::RigFile rig = app::readRigFile(assetPath("human/human.rig.yaml"));
  const app::UrdfRobot robot = app::parseUrdfFile(assetPath("robots/arm6/arm6.urdf"));
  const app::GraspSetReading reading = app::parseGraspSet(text, name + ".grasps.yaml", catalogue(rig, robot));
  EXPECT_EQ(reading.set.grasps.size(), generated.set.grasps.size());
  const std::vector<RigBone> bones = loadRig();
  const Gripper g = loadGripper();
  const planner::ContactObject object(check_mesh);
  const Vector3d centroid = centroidOf(check_mesh);
  Vector3d lo = check_mesh.vertices[0], hi = lo;
  for (const auto& v : check_mesh.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  const double scale = 0.5 * (hi - lo).norm();
  int physical_failures = 0, quality_failures = 0;
  for (const auto& grasp : reading.set.grasps) {
    ++families[grasp.family];
    const Posed posed = pose(grasp, bones, g);
    const auto verdict = planner::judgeGraspContacts(
        planner::checkGraspContacts(object, posed.bodies, posed.opposing), kTolerance_m);
    if (!verdict.ok && ++physical_failures <= 5) {
      std::string why;
      for (const auto& p : verdict.problems) why += "\n    " + p;
      ADD_FAILURE() << name << " grasp " << grasp.id << " (" << grasp.family << "):" << why;
    }
    if (resistedDirections(object, posed, centroid, scale) < 1 && ++quality_failures <= 5)
      ADD_FAILURE() << name << " grasp " << grasp.id << " (" << grasp.family
                    << ") resists gravity in no direction";
  }
  EXPECT_EQ(physical_failures, 0) << name;
  EXPECT_EQ(quality_failures, 0) << name;
  return families;
}

class GeneratedForProps : public ::testing::TestWithParam<std::string> {};

TEST_P(GeneratedForProps, EveryGraspHoldsAndResistsGravity) {
  const std::string object = GetParam();
  app::ModelCache cache;
  const planner::TriangleMesh mesh = app::objectMesh(assetPath("props/" + object + ".glb"), cache);
  std::string reason;
  const auto families = generateAndCheck(object, mesh, propMesh(object), &reason);
  int total = 0;
  for (const auto& [f, n] : families) total += n;
  EXPECT_GE(total, 5) << object << ": " << reason;
  // The families the prop's geometry calls for.
  if (object == "chess_box") {
    EXPECT_GT(families.count("palm_squeeze") + families.count("hands_and_gripper"), 0u);
  } else {
    EXPECT_GT(families.count("gripper"), 0u) << object;
    EXPECT_GT(families.count("pinch") + families.count("wrap"), 0u) << object;
  }
  if (object == "bar") {
    EXPECT_GT(families.count("wrap"), 0u);
  }
  if (object == "glasses") {
    EXPECT_GT(families.count("pinch"), 0u);
  }
}

INSTANTIATE_TEST_SUITE_P(Props, GeneratedForProps, ::testing::Values("glasses", "chess_box", "bar", "mug"));

// Models nobody here made (Debian's assimp-testmodels, never tuned on): the unit cubes of three
// formats, used at 5 cm (--scale 0.05), get non-empty checked sets; the Wuson figures and the
// spider are open surfaces and get the reason instead.
TEST(GeneratedForOtherModels, CheckedSetsOrTheReason) {
  const std::string models = "/usr/share/assimp/models/";
  for (const std::string file : {"OFF/Cube.off", "PLY/cube.ply", "OBJ/box.obj"}) {
    app::ModelCache cache;
    const planner::TriangleMesh mesh = app::objectMesh(models + file, cache, 0.05);
    std::string reason;
    const auto families = generateAndCheck("model", mesh, mesh, &reason);
    int total = 0;
    for (const auto& [f, n] : families) total += n;
    EXPECT_GT(total, 0) << file << ": " << reason;
  }
  for (const std::string file : {"OFF/Wuson.off", "OBJ/spider.obj", "STL/sphereWithHole.stl"}) {
    app::ModelCache cache;
    const std::string problem = planner::graspableMeshProblem(app::objectMesh(models + file, cache));
    EXPECT_NE(problem.find("not closed"), std::string::npos) << file << ": " << problem;
  }
}

}  // namespace
}  // namespace intent::asset_test
