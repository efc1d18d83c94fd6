#include "app/human_model.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <optional>
#include <set>
#include <stdexcept>

#include <Eigen/Eigenvalues>

#include "app/did_you_mean.hpp"
#include "planner/collision/segment_closest_points.hpp"
#include "planner/collision/triangle_mesh.hpp"

namespace intent::app {

namespace {

using Eigen::Isometry3d;
using Eigen::Matrix3d;
using Eigen::Vector3d;
using planner::ArmSide;

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr ArmSide kSides[2] = {ArmSide::kRight, ArmSide::kLeft};

const char* sideName(ArmSide side) {
  return side == ArmSide::kRight ? "right" : "left";
}

// The finger bones in posture order: (finger, segment) VRM parts.
struct FingerBoneName {
  const char* finger;   // "Thumb", "Index", ...
  const char* segment;  // "Metacarpal", "Proximal", ...
};
constexpr FingerBoneName kFingerBones[15] = {
    {"Thumb", "Metacarpal"}, {"Thumb", "Proximal"},      {"Thumb", "Distal"},
    {"Index", "Proximal"},   {"Index", "Intermediate"},  {"Index", "Distal"},
    {"Middle", "Proximal"},  {"Middle", "Intermediate"}, {"Middle", "Distal"},
    {"Ring", "Proximal"},    {"Ring", "Intermediate"},   {"Ring", "Distal"},
    {"Little", "Proximal"},  {"Little", "Intermediate"}, {"Little", "Distal"},
};

// Anatomical ranges for finger DOFs inferred without a rig file [deg] (the shipped rig's).
struct InferredRange {
  double lower, upper;
};
constexpr InferredRange kThumbRanges[3] = {{-15, 75}, {-10, 60}, {-15, 80}};
constexpr InferredRange kSpreadRange = {-20, 20};
constexpr InferredRange kFlexionRanges[3] = {{-20, 90}, {0, 110}, {-5, 80}};

std::string lowerFirst(std::string s) {
  if (!s.empty()) s[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(s[0])));
  return s;
}

// The skeleton of the loaded model at rest, looked up by VRM name through the bones map.
class Skeleton {
 public:
  // Every bone's rest frame carries the model's import scaling (the file's unit and the
  // actor's `scale`, a root scaling: engine::ImportOptions::scale); `bone_scale` is that
  // uniform factor, divided out of the rest frames here (positions stay scaled, in metres).
  Skeleton(const ActorSpec& actor, const engine::Model& model, double bone_scale)
      : actor_(actor), model_(model), bone_scale_(bone_scale) {
    const std::vector<Eigen::Affine3f> world = engine::Pose(model).worldTransforms();
    for (const Eigen::Affine3f& w : world) {
      Isometry3d iso = Isometry3d::Identity();
      const Eigen::Affine3d wd = w.cast<double>();
      iso.linear() = wd.rotation();
      iso.translation() = wd.translation();
      rest_.push_back(iso);
      scale_ok_.push_back(
          (wd.linear().colwise().norm().array() / bone_scale - 1.0).abs().maxCoeff() < 1e-4);
    }
  }
  // The asset's node name of a VRM bone.
  std::string assetName(const std::string& vrm) const {
    const auto it = actor_.bone_names.find(vrm);
    return it != actor_.bone_names.end() ? it->second : vrm;
  }
  std::optional<int> find(const std::string& vrm) const { return model_.findNode(assetName(vrm)); }
  int require(const std::string& vrm) const {
    const auto node = find(vrm);
    if (!node) {
      const std::string asset = assetName(vrm);
      std::vector<std::string> names;
      for (const engine::Node& n : model_.nodes) names.push_back(n.name);
      throw InputError(actor_.where,
                       "the skeleton of '" + actor_.asset.filename().string() + "' (actor '" +
                           actor_.name + "') has no bone '" + asset + "' for the humanoid bone '" +
                           vrm + "'" + didYouMean(asset, names) +
                           "; name it in the actor's `bones` map (" + vrm + ": ASSET_BONE)");
    }
    if (!scale_ok_[static_cast<size_t>(*node)])
      throw InputError(actor_.where, "bone '" + assetName(vrm) + "' of '" +
                                         actor_.asset.filename().string() +
                                         "' is scaled at rest (other than the model's scale " +
                                         formatBoneScale(bone_scale_) +
                                         "); the planner needs unscaled bones");
    return *node;
  }
  const Isometry3d& rest(int node) const { return rest_[static_cast<size_t>(node)]; }
  Vector3d head(int node) const { return rest(node).translation(); }

 private:
  const ActorSpec& actor_;
  static std::string formatBoneScale(double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", v);
    return text;
  }
  const engine::Model& model_;
  double bone_scale_ = 1.0;
  std::vector<Isometry3d> rest_;  // model_from_node at rest, rotation part
  std::vector<bool> scale_ok_;
};

Vector3d orthogonalTo(const Vector3d& v, const Vector3d& unit) {
  return v - v.dot(unit) * unit;
}

// The capsule around points along their principal axis (the generator's rule,
// assets/src/human.cpp fitCapsule): every point lies inside.
planner::LinkCapsule fitCapsule(const std::vector<Vector3d>& pts) {
  Vector3d mean = Vector3d::Zero();
  for (const auto& p : pts) mean += p;
  mean /= static_cast<double>(pts.size());
  Matrix3d cov = Matrix3d::Zero();
  for (const auto& p : pts) cov += (p - mean) * (p - mean).transpose();
  const Eigen::SelfAdjointEigenSolver<Matrix3d> eig(cov);
  const Vector3d axis = eig.eigenvectors().col(2);
  double r = 0;
  for (const auto& p : pts) r = std::max(r, orthogonalTo(p - mean, axis).norm());
  double t0 = 1e9, t1 = -1e9;
  for (const auto& p : pts) {
    const Vector3d d = p - mean;
    const double t = d.dot(axis), rho = orthogonalTo(d, axis).norm();
    const double cap = std::sqrt(std::max(r * r - rho * rho, 0.0));
    t0 = std::min(t0, t + cap);
    t1 = std::max(t1, t - cap);
  }
  if (t0 > t1) t0 = t1 = 0.5 * (t0 + t1);
  planner::LinkCapsule c;
  c.a = mean + t0 * axis;
  c.b = mean + t1 * axis;
  c.radius_m = r * 1.0001 + 1e-5;
  return c;
}

// Every skinned vertex at rest (model frame) with the node that weights it most, per mesh.
struct RestVertices {
  std::vector<std::vector<Vector3d>> position;  // [mesh][vertex]
  std::vector<std::vector<int>> owner;          // [mesh][vertex] node index; -1: not skinned
};
RestVertices restVertices(const engine::Model& model) {
  RestVertices out;
  const std::vector<Eigen::Affine3f> world = engine::Pose(model).worldTransforms();
  for (const engine::Mesh& mesh : model.meshes) {
    out.position.emplace_back();
    out.owner.emplace_back();
    if (mesh.skin < 0 || mesh.joints.size() != mesh.positions.size()) continue;
    const engine::Skin& skin = model.skins[static_cast<size_t>(mesh.skin)];
    const std::vector<Eigen::Matrix4f> skinning = engine::skinMatrices(skin, world);
    for (size_t v = 0; v < mesh.positions.size(); ++v) {
      const Eigen::Vector4f p(mesh.positions[v].x(), mesh.positions[v].y(), mesh.positions[v].z(),
                              1.0f);
      Eigen::Vector4f blended = Eigen::Vector4f::Zero();
      int strongest = 0;
      for (int k = 0; k < 4; ++k) {
        const float w = mesh.weights[v][k];
        if (!(w > 0)) continue;
        blended += w * (skinning[mesh.joints[v][k]] * p);
        if (w > mesh.weights[v][strongest]) strongest = k;
      }
      out.position.back().push_back(blended.head<3>().cast<double>());
      out.owner.back().push_back(skin.joints[mesh.joints[v][strongest]]);
    }
  }
  return out;
}

// Per node, the rest-pose (skinned) vertices, model frame, that weight that node most.
std::vector<std::vector<Vector3d>> verticesByStrongestBone(const engine::Model& model) {
  std::vector<std::vector<Vector3d>> owned(model.nodes.size());
  const RestVertices rest = restVertices(model);
  for (size_t m = 0; m < rest.position.size(); ++m)
    for (size_t v = 0; v < rest.position[m].size(); ++v)
      owned[static_cast<size_t>(rest.owner[m][v])].push_back(rest.position[m][v]);
  return owned;
}

// The skin of one bone at rest, model frame: every triangle with a vertex that `node` weights
// most (the seam to the neighbouring bone included, so the surface has no gap there).
planner::TriangleMesh skinTrianglesOf(const engine::Model& model, const RestVertices& rest,
                                      int node) {
  planner::TriangleMesh out;
  for (size_t m = 0; m < model.meshes.size(); ++m) {
    if (rest.owner[m].empty()) continue;
    const std::vector<std::uint32_t>& indices = model.meshes[m].indices;
    std::map<std::uint32_t, int> index_of;
    auto vertex = [&](std::uint32_t v) {
      const auto [it, added] = index_of.emplace(v, static_cast<int>(out.vertices.size()));
      if (added) out.vertices.push_back(rest.position[m][v]);
      return it->second;
    };
    for (size_t t = 0; t + 2 < indices.size(); t += 3) {
      const std::uint32_t a = indices[t], b = indices[t + 1], c = indices[t + 2];
      if (rest.owner[m][a] != node && rest.owner[m][b] != node && rest.owner[m][c] != node)
        continue;
      out.triangles.emplace_back(vertex(a), vertex(b), vertex(c));
    }
  }
  return out;
}

// Joint values of one arm given, in its parent (torso) frame, the upper-arm link's rotation,
// the forearm direction and the hand link's rotation (the inverse of HumanArm's FK; see
// docs/kinematics.md "The human built from its asset").
Eigen::VectorXd armJointsFor(const planner::HumanArm& arm, const Matrix3d& upper_arm,
                             const Vector3d& forearm, const Matrix3d& hand) {
  // Into the right arm's convention, inside the shoulder frame.
  const Matrix3d m = arm.mirror();
  const Matrix3d shoulder = arm.parameters().parent_from_shoulder.linear();
  const Matrix3d r = m * shoulder.transpose() * upper_arm * m;
  const Vector3d f = m * shoulder.transpose() * forearm;
  const Matrix3d h = m * shoulder.transpose() * hand * m;
  // r = Rz(-eta) Rx(theta) Rz(omega).
  const double theta = std::acos(std::clamp(r(2, 2), -1.0, 1.0));
  double alpha = 0, gamma = 0;
  if (std::sin(theta) > 1e-9) {
    alpha = std::atan2(r(0, 2), -r(1, 2));
    gamma = std::atan2(r(2, 0), r(2, 1));
  } else {
    const Matrix3d rz =
        Eigen::AngleAxisd(theta, Vector3d::UnitX()).toRotationMatrix().transpose() * r;
    gamma = std::atan2(rz(1, 0), rz(0, 0));
  }
  // Elbow flexion about the upper arm's x: the forearm is Rx(phi) (0, 0, -1) there.
  const Vector3d fl = r.transpose() * f;
  const double phi = std::atan2(fl.y(), -fl.z());
  // The spherical wrist: W = Rz(pronation) Ry(flexion) Rx(deviation).
  const Matrix3d w =
      (r * Eigen::AngleAxisd(phi, Vector3d::UnitX()).toRotationMatrix()).transpose() * h;
  Eigen::VectorXd q(planner::HumanArm::kDof);
  q << -alpha, theta, gamma, phi, std::atan2(w(1, 0), w(0, 0)),
      std::asin(std::clamp(-w(2, 0), -1.0, 1.0)), std::atan2(w(2, 1), w(2, 2));
  return q;
}

Isometry3d rotationAbout(const Vector3d& z_axis, const Vector3d& origin) {
  Isometry3d t = Isometry3d::Identity();
  t.linear() = Eigen::Quaterniond::FromTwoVectors(Vector3d::UnitZ(), z_axis).toRotationMatrix();
  t.translation() = origin;
  return t;
}

// One collision capsule on the way to a link mesh: bone frame capsule + link_from_bone.
struct PlacedCapsule {
  std::string bone;
  std::string parent_bone;
  int link = -1;
  Vector3d a, b;  // link frame
  double radius_m = 0;
  Isometry3d link_from_model = Isometry3d::Identity();  // the bone's link at rest
};

}  // namespace

Eigen::Matrix3d modelFromTorsoRotation() {
  Matrix3d r;
  r.col(0) = -Vector3d::UnitY();  // torso x (right)
  r.col(1) = Vector3d::UnitX();   // torso y (forward)
  r.col(2) = Vector3d::UnitZ();   // up
  return r;
}

const std::vector<std::string>& humanRestNames() {
  static const std::vector<std::string> names = {"arms_out", "arms_down"};
  return names;
}

HumanActor buildHumanActor(const ActorSpec& actor, const engine::Model& model, const PropSpec* seat,
                           const engine::Model* seat_model, const HumanActorOptions& options) {
  // The actor's scale (issue 15) is applied once, as the model's was at import: the model
  // arrives scaled (ModelCache::load with ActorSpec::scale), and its rig file is scaled by the
  // same factor here; everything below - segment lengths, the IK's reach, capsules, hand
  // geometry, the binding - is measured from these two. The model must have been imported at
  // that scale.
  const Eigen::Vector3f user_scale = model.user_scale;
  if ((user_scale.array() - static_cast<float>(actor.scale)).abs().maxCoeff() >
      1e-6f * static_cast<float>(actor.scale))
    throw std::logic_error("buildHumanActor: the model of '" + actor.name +
                           "' was imported at another scale than the actor's");
  // The bones' world scale at rest: the model's root scaling (file unit times the actor's
  // scale), measured on the hips so a file whose root carries its unit is handled alike.
  double bone_scale = 1.0;
  if (const auto hips_node = model.findNode(
          actor.bone_names.count("hips") ? actor.bone_names.at("hips") : std::string("hips"))) {
    const Eigen::Vector3d norms = engine::Pose(model)
                                      .worldTransforms()[static_cast<size_t>(*hips_node)]
                                      .linear()
                                      .colwise()
                                      .norm()
                                      .cast<double>();
    bone_scale = norms.mean();
  }
  const Skeleton skeleton(actor, model, bone_scale);
  std::optional<RigFile> rig;
  if (options.use_rig_file) {
    if (const auto file = rigFileFor(actor.asset))
      rig = scaledRigFile(readRigFile(*file), actor.scale);
  }
  HumanActor out;
  HumanRig& bind = out.rig;
  bind.from_rig_file = rig.has_value();
  bind.bone_scale = bone_scale;

  // 1. The torso frame in the model: on the swivel axis at seat height, facing the model's +X.
  const Isometry3d world_from_model = actor.world_from_base;
  Vector3d axis_point = Vector3d::Zero(), axis = Vector3d::UnitZ();  // model frame
  if (rig && rig->chair) axis = rig->chair->swivel_axis.normalized();
  if (seat != nullptr) {
    Isometry3d prop_from_node = Isometry3d::Identity();
    SeatBinding seat_binding;
    seat_binding.prop = seat->name;
    if (seat_model != nullptr) {
      if (const auto node = seat_model->findNode("swivel")) {
        const Eigen::Affine3d w =
            engine::Pose(*seat_model).worldTransforms()[static_cast<size_t>(*node)].cast<double>();
        prop_from_node.linear() = w.rotation();
        prop_from_node.translation() = w.translation();
        seat_binding.node = *node;
      }
    }
    // The chair turns about its prop frame's Z (Z-up model space) through the turning node's
    // origin; node frames keep the file's axes, so the axis is expressed in the node too.
    const Isometry3d model_from_prop = world_from_model.inverse() * seat->world_from_prop;
    axis_point = model_from_prop * prop_from_node.translation();
    axis = (model_from_prop.linear() * Vector3d::UnitZ()).normalized();
    seat_binding.axis_in_node = prop_from_node.linear().transpose() * Vector3d::UnitZ();
    bind.seat = seat_binding;
  }
  const int hips = skeleton.require("hips");
  double seat_height =
      rig && rig->chair ? rig->chair->seat_height_m : (skeleton.head(hips) - axis_point).dot(axis);
  Isometry3d model_from_torso = Isometry3d::Identity();
  {
    const Vector3d y = orthogonalTo(Vector3d::UnitX(), axis).normalized();
    model_from_torso.linear().col(2) = axis;
    model_from_torso.linear().col(1) = y;
    model_from_torso.linear().col(0) = y.cross(axis);
    model_from_torso.translation() = axis_point + seat_height * axis;
  }
  bind.torso_from_model = model_from_torso.inverse();
  bind.world_from_seat = world_from_model * model_from_torso;
  const Isometry3d& torso_from_model = bind.torso_from_model;
  const Matrix3d torso_from_model_r = torso_from_model.linear();
  auto toTorso = [&](const Vector3d& p) { return Vector3d(torso_from_model * p); };

  // 2. Per side: arm parameters from the joint centres, the hand's frame, the bind posture.
  struct Side {
    planner::HumanArmParameters arm;
    planner::HandGeometry hand;
    Matrix3d upper_arm_r, hand_r;  // link rotations at the bind pose (torso frame)
    Vector3d forearm;              // direction (torso frame)
    int nodes[3];                  // upper arm, lower arm, hand
    int finger_nodes[15];
  };
  Side sides[2];
  for (int s = 0; s < 2; ++s) {
    const ArmSide side = kSides[s];
    const std::string p = sideName(side);
    Side& sd = sides[s];
    sd.nodes[0] = skeleton.require(p + "UpperArm");
    sd.nodes[1] = skeleton.require(p + "LowerArm");
    sd.nodes[2] = skeleton.require(p + "Hand");
    for (int f = 0; f < 15; ++f)
      sd.finger_nodes[f] = skeleton.require(p + kFingerBones[f].finger + kFingerBones[f].segment);
    const Vector3d shoulder = skeleton.head(sd.nodes[0]), elbow = skeleton.head(sd.nodes[1]),
                   wrist = skeleton.head(sd.nodes[2]);
    const auto fh = [&](int f) { return skeleton.head(sd.finger_nodes[f]); };
    // The hand's end: the middle finger's tip (rig: the distal bone's tail; otherwise the
    // distal bone extended by 3/4 of the intermediate one, Buchholz et al.'s ratio 0.108/0.170
    // rounded up).
    const RigBone* middle_distal = rig ? rig->findBone(p + "MiddleDistal") : nullptr;
    const Vector3d hand_end =
        middle_distal != nullptr ? middle_distal->tail : Vector3d(fh(8) + 0.75 * (fh(8) - fh(7)));
    sd.arm = planner::HumanArmParameters::fromRestPose(side, toTorso(shoulder), toTorso(elbow),
                                                       toTorso(wrist), toTorso(hand_end),
                                                       Vector3d::UnitZ(), Vector3d::UnitY());

    // The hand at rest (model frame): fingers d, palm normal n, thumb side t.
    Vector3d d = (fh(6) - wrist).normalized(), n, t;
    const RigHand* rig_hand = rig ? rig->findHand(p) : nullptr;
    if (rig_hand != nullptr) {
      d = rig_hand->finger_dir.normalized();
      n = orthogonalTo(rig_hand->palm_normal, d).normalized();
      t = side == ArmSide::kRight ? d.cross(n) : n.cross(d);
    } else {
      t = orthogonalTo(fh(3) - fh(12), d).normalized();
      n = side == ArmSide::kRight ? t.cross(d) : d.cross(t);
    }
    // Hand link: fingers along -z, palm towards -x (right) / +x (left), thumb +y.
    const Vector3d z = -(torso_from_model_r * d);
    const Vector3d x = (side == ArmSide::kRight ? -1.0 : 1.0) * (torso_from_model_r * n);
    sd.hand_r.col(2) = z;
    sd.hand_r.col(0) = orthogonalTo(x, z).normalized();
    sd.hand_r.col(1) = z.cross(sd.hand_r.col(0));

    // Upper-arm link: x = the elbow's hinge (+ flexion brings the forearm forward), z = -u.
    const Vector3d u = toTorso(elbow) - toTorso(shoulder);
    const Vector3d un = u.normalized();
    sd.forearm = (toTorso(wrist) - toTorso(elbow)).normalized();
    Vector3d hinge_ref = un.cross(Vector3d::UnitY());
    if (hinge_ref.norm() < 0.1) hinge_ref = un.cross(Vector3d::UnitZ());
    if (rig) {
      if (const RigBone* lower = rig->findBone(p + "LowerArm")) {
        for (const RigDof& dof : lower->dofs)
          if (dof.name.find("flexion") != std::string::npos) {
            hinge_ref = torso_from_model_r * dof.axis;
            break;
          }
      }
    }
    Vector3d hinge;
    const Vector3d bend = un.cross(sd.forearm);
    if (std::asin(std::min(1.0, bend.norm())) > 5 * kDeg) {
      hinge = bend.normalized() * (bend.dot(hinge_ref) >= 0 ? 1.0 : -1.0);
    } else {
      hinge = orthogonalTo(hinge_ref, un).normalized();
    }
    sd.upper_arm_r.col(0) = hinge;
    sd.upper_arm_r.col(2) = -un;
    sd.upper_arm_r.col(1) = (-un).cross(hinge);

    // The hand's geometry: the bone frame has the model's axes at rest.
    planner::HandGeometry& hg = sd.hand;
    hg.side = side;
    hg.prefix = p;
    hg.bone_link = p + "HandBone";
    hg.hand_length_m = sd.arm.hand_length_m;
    hg.hand_from_bone = Isometry3d::Identity();
    hg.hand_from_bone.linear() = sd.hand_r.transpose() * torso_from_model_r;
    const Vector3d palm_centre_side = fh(6);
    for (int f = 0; f < 15; ++f) {
      planner::FingerBoneSpec bone;
      const std::string vrm = p + kFingerBones[f].finger + kFingerBones[f].segment;
      bone.name = vrm;
      const bool first = f == 0 || f == 3 || f == 6 || f == 9 || f == 12;
      bone.parent = first ? "" : p + kFingerBones[f - 1].finger + kFingerBones[f - 1].segment;
      const Vector3d parent_head = first ? wrist : fh(f - 1);
      bone.parent_from_bone = Isometry3d::Identity();
      bone.parent_from_bone.translation() = fh(f) - parent_head;
      const RigBone* rb = rig ? rig->findBone(vrm) : nullptr;
      if (rb != nullptr) {
        for (const RigDof& dof : rb->dofs) {
          if (dof.posture_key.empty()) continue;
          bone.dofs.push_back({dof.name, planner::HandModel::postureIndex(dof.posture_key),
                               dof.axis, dof.min_rad, dof.max_rad});
        }
      } else {
        // Inferred DOFs (docs/kinematics.md): flexion curls towards the palm, spread turns
        // towards the thumb, the thumb's first joint swings it in front of the palm.
        const std::string finger = lowerFirst(kFingerBones[f].finger);
        const int segment = f < 3 ? f : (f - 3) % 3;
        const Vector3d next = segment < 2 ? fh(f + 1) : Vector3d(fh(f) + (fh(f) - fh(f - 1)));
        const Vector3d dir = (next - fh(f)).normalized();
        if (f < 3) {
          const InferredRange r = kThumbRanges[f];
          Vector3d a;
          if (f == 0) {
            a = t.cross(n).normalized();
          } else {
            a = dir.cross(orthogonalTo(palm_centre_side - fh(f), dir)).normalized();
          }
          bone.dofs.push_back(
              {f == 0 ? "opposition" : "flexion", f, a, r.lower * kDeg, r.upper * kDeg});
        } else {
          const int base = planner::HandModel::postureIndex(finger + "Spread");
          if (segment == 0)
            bone.dofs.push_back({"spread", base, dir.cross(t).normalized(),
                                 kSpreadRange.lower * kDeg, kSpreadRange.upper * kDeg});
          const InferredRange r = kFlexionRanges[segment];
          bone.dofs.push_back({"flexion", base + 1 + segment, dir.cross(n).normalized(),
                               r.lower * kDeg, r.upper * kDeg});
        }
      }
      hg.bones.push_back(std::move(bone));
    }
  }

  // 3. The body.
  planner::HumanBodyParameters parameters;
  parameters.stature_m = rig ? rig->stature_m : parameters.stature_m;
  if (!actor.swivel_seat) parameters.swivel_lower = parameters.swivel_upper = 0.0;
  auto body = std::make_shared<planner::HumanBody>(parameters, sides[0].arm, sides[1].arm,
                                                   sides[0].hand, sides[1].hand);
  bind.body = body;
  const planner::KinematicTree& tree = body->tree();

  // 4. The bind posture: the configuration whose links sit where the rest pose's bones are.
  bind.bind_q = Eigen::VectorXd::Zero(tree.dof());
  for (int s = 0; s < 2; ++s) {
    const Eigen::VectorXd q =
        armJointsFor(body->arm(kSides[s]), sides[s].upper_arm_r, sides[s].forearm, sides[s].hand_r);
    const std::vector<int>& vars = body->armVariables(kSides[s]);
    for (int j = 0; j < planner::HumanArm::kDof; ++j) bind.bind_q[vars[j]] = q[j];
  }
  std::vector<Isometry3d> seat_from_link;
  tree.forwardKinematics(bind.bind_q, seat_from_link);
  // The swivel is 0 at the bind pose, so seat = torso.
  for (int s = 0; s < 2; ++s) {
    const ArmSide side = kSides[s];
    const std::string p = sideName(side);
    const std::string arm_links[3] = {p + "UpperArm", p + "LowerArm", p + "HandBone"};
    std::vector<std::pair<int, std::string>> pairs;
    for (int i = 0; i < 3; ++i) pairs.push_back({sides[s].nodes[i], arm_links[i]});
    for (int f = 0; f < 15; ++f)
      pairs.push_back(
          {sides[s].finger_nodes[f], p + kFingerBones[f].finger + kFingerBones[f].segment});
    for (const auto& [node, link_name] : pairs) {
      BoundBone b;
      b.node = node;
      b.link = tree.findLink(link_name);
      b.bone = link_name == p + "HandBone" ? p + "Hand" : link_name;
      b.link_from_node = seat_from_link[static_cast<size_t>(b.link)].inverse() * torso_from_model *
                         skeleton.rest(node);
      if (b.link_from_node.translation().norm() > 1e-5)
        throw std::logic_error("buildHumanActor: link '" + link_name + "' misses bone '" + b.bone +
                               "' by " + std::to_string(b.link_from_node.translation().norm()) +
                               " m");
      bind.bones.push_back(b);
    }
    bind.hand_node[s] = sides[s].nodes[2];
  }
  std::sort(bind.bones.begin(), bind.bones.end(),
            [](const BoundBone& a, const BoundBone& b) { return a.node < b.node; });

  // 5. Collision capsules: the rig file's, else fitted to the vertices each bone weights most;
  // on the bound bone's link, or on the torso for bones that do not move.
  std::map<int, const BoundBone*> bound_by_node;
  for (const BoundBone& b : bind.bones) bound_by_node[b.node] = &b;
  std::vector<PlacedCapsule> capsules;
  auto place = [&](int node, const std::string& bone, const std::string& parent_bone,
                   const planner::LinkCapsule& c) {
    PlacedCapsule pc;
    pc.bone = bone;
    pc.parent_bone = parent_bone;
    Isometry3d link_from_bone = Isometry3d::Identity();
    Isometry3d node_from_bone = skeleton.rest(node).inverse();
    node_from_bone = node_from_bone * Eigen::Translation3d(skeleton.head(node));
    if (const auto it = bound_by_node.find(node); it != bound_by_node.end()) {
      pc.link = it->second->link;
      link_from_bone = it->second->link_from_node * node_from_bone;
    } else {
      pc.link = body->torsoLink();
      link_from_bone = torso_from_model * Eigen::Translation3d(skeleton.head(node));
    }
    pc.a = link_from_bone * c.a;
    pc.b = link_from_bone * c.b;
    pc.radius_m = c.radius_m;
    pc.link_from_model = link_from_bone * Eigen::Translation3d(-skeleton.head(node));
    capsules.push_back(pc);
  };
  // Bones that collide as their own skin (rig `skin: true`): triangle meshes, link frame.
  std::vector<std::pair<std::string, planner::LinkGeometrySpec>> skins;
  if (rig) {
    std::optional<RestVertices> rest;
    for (const RigBone& rb : rig->bones) {
      if (!rb.collision) continue;
      const auto node = skeleton.find(rb.name);
      if (!node) continue;
      if (rb.collision_skin) {
        if (!rest) rest = restVertices(model);
        planner::LinkGeometrySpec skin;
        skin.mesh = skinTrianglesOf(model, *rest, *node);
        if (skin.mesh.triangles.empty())
          throw InputError(actor.where, "bone '" + rb.name + "' of " + actor.asset.string() +
                                            " collides as its skin (rig file, skin: true) but "
                                            "no skin vertex weights it most");
        // Its capsule still decides which bodies touch it at rest (the pairs below).
        place(*node, rb.name, rb.parent,
              {0, rb.collision->a, rb.collision->b, rb.collision->radius_m});
        const PlacedCapsule& pc = capsules.back();
        skin.link = pc.link;
        for (Vector3d& v : skin.mesh.vertices) v = pc.link_from_model * v;
        skin.mesh.name = actor.name + "/" + rb.name;
        skins.push_back({rb.name, std::move(skin)});
        continue;
      }
      // Hand bones: the hand's own capsules (several for the palm) where the rig gives them.
      if (!rb.collision_parts.empty()) {
        for (const RigCapsule& c : rb.collision_parts)
          place(*node, rb.name, rb.parent, {0, c.a, c.b, c.radius_m});
        continue;
      }
      place(*node, rb.name, rb.parent,
            {0, rb.collision->a, rb.collision->b, rb.collision->radius_m});
    }
  } else {
    const auto owned = verticesByStrongestBone(model);
    for (size_t node = 0; node < model.nodes.size(); ++node) {
      if (owned[node].size() < 4) continue;
      std::vector<Vector3d> pts;
      for (const Vector3d& v : owned[node])
        pts.push_back(v - skeleton.head(static_cast<int>(node)));
      const int parent = model.nodes[node].parent;
      place(static_cast<int>(node), model.nodes[node].name,
            parent >= 0 ? model.nodes[static_cast<size_t>(parent)].name : "", fitCapsule(pts));
    }
  }
  out.capsules.clear();
  std::set<std::string> skin_bones;
  for (const auto& [bone, skin] : skins) skin_bones.insert(bone);
  std::map<int, planner::TriangleMesh> link_meshes;
  for (const PlacedCapsule& c : capsules) {
    planner::LinkCapsule lc{c.link, c.a, c.b, c.radius_m};
    out.capsules.push_back({c.bone, lc});
    if (skin_bones.count(c.bone)) continue;  // collides as its skin instead
    planner::TriangleMesh& mesh = link_meshes[c.link];
    const Vector3d ab = c.b - c.a;
    const double length = std::max(ab.norm(), 1e-6);
    const Isometry3d frame =
        rotationAbout(ab.norm() > 1e-9 ? Vector3d(ab.normalized()) : Vector3d::UnitZ(), c.a);
    const planner::TriangleMesh piece = planner::makeCapsuleMesh("", c.radius_m, length, 12);
    const int offset = static_cast<int>(mesh.vertices.size());
    for (const Vector3d& v : piece.vertices) mesh.vertices.push_back(frame * v);
    for (const Eigen::Vector3i& tri : piece.triangles)
      mesh.triangles.push_back(tri + Eigen::Vector3i::Constant(offset));
  }
  planner::ActorModel& am = out.model;
  for (auto& [link, mesh] : link_meshes) {
    mesh.name = actor.name + "/" + tree.linkName(link);
    am.links.push_back({link, std::move(mesh), Isometry3d::Identity()});
  }
  for (auto& [bone, skin] : skins) am.links.push_back(std::move(skin));
  // Pairs of link bodies that touch at the rest pose, or whose bones are parent and child:
  // never checked against each other (the usual "adjacent or in contact by default" rule). A
  // skin body is its own body on its link; its capsule decides its pairs.
  auto bodyName = [&](const PlacedCapsule& c) {
    return actor.name + "/" + (skin_bones.count(c.bone) ? c.bone : tree.linkName(c.link));
  };
  std::set<std::pair<std::string, std::string>> allowed;
  for (size_t i = 0; i < capsules.size(); ++i)
    for (size_t j = i + 1; j < capsules.size(); ++j) {
      const PlacedCapsule &a = capsules[i], &b = capsules[j];
      if (a.link == b.link) continue;
      const Vector3d a0 = seat_from_link[static_cast<size_t>(a.link)] * a.a,
                     a1 = seat_from_link[static_cast<size_t>(a.link)] * a.b,
                     b0 = seat_from_link[static_cast<size_t>(b.link)] * b.a,
                     b1 = seat_from_link[static_cast<size_t>(b.link)] * b.b;
      const bool related = a.parent_bone == b.bone || b.parent_bone == a.bone;
      if (related || planner::segmentDistance(a0, a1, b0, b1) < a.radius_m + b.radius_m)
      {
        std::string first = bodyName(a), second = bodyName(b);
        if (second < first) std::swap(first, second);
        allowed.insert({first, second});
      }
    }
  out.allowed_self_contacts.assign(allowed.begin(), allowed.end());

  // 6. The mechanism, its rest configuration and contact links.
  am.human = body;
  am.world_from_base = bind.world_from_seat;
  am.info.name = actor.name;
  am.info.kind = planner::MechanismKind::kHuman;
  for (int v = 0; v < tree.dof(); ++v)
    am.info.variable_names.push_back(tree.joint(tree.jointOfVariable(v)).name);
  am.info.swivel_variable = actor.swivel_seat ? body->swivelVariable() : -1;
  for (const std::string& arm_name : actor.arms) {
    const ArmSide side = arm_name == "left" ? ArmSide::kLeft : ArmSide::kRight;
    planner::PlanArm arm;
    arm.name = actor.name + "." + arm_name;
    arm.effector = arm_name + "_hand";
    arm.arm_variables = body->armVariables(side);
    arm.finger_variables = body->handVariables(side);
    arm.effector_link = body->effectorLink(side);
    am.info.arms.push_back(arm);
    std::vector<int> contact;
    for (const auto& [link, mesh] : link_meshes) {
      const std::string& name = tree.linkName(link);
      if (link == arm.effector_link ||
          (name.rfind(arm_name, 0) == 0 && body->hand(side).tree().findLink(name) > 0))
        contact.push_back(link);
    }
    am.contact_links.push_back(contact);
  }
  Eigen::VectorXd rest = Eigen::VectorXd::Zero(tree.dof());
  if (!actor.rest_joints_rad.empty()) {
    // Explicit angles: the rig's 7 arm DOFs (upper arm 3, lower arm 2, hand 2, each bone's in
    // the rig file's order) per arm of `arms`. Each bone turns from its rest frame by the
    // product of its DOF rotations, first DOF outermost (R = R(dof0) R(dof1) ...), and children
    // inherit their parent's turn; the planner's 7 arm joints are then read off the posed
    // upper arm, forearm direction and hand (armJointsFor). Arms not listed keep the rest pose.
    const size_t expected = 7 * actor.arms.size();
    if (actor.rest_joints_rad.size() != expected)
      throw InputError(actor.where, "rest of '" + actor.name + "' lists " +
                                        std::to_string(actor.rest_joints_rad.size()) +
                                        " joint angles; expected 7 per arm of `arms` (" +
                                        std::to_string(expected) + "; docs/task-scripts.md)");
    if (!rig)
      throw InputError(actor.where, "rest of '" + actor.name +
                                        "' gives joint angles, which need the DOF axes of a rig "
                                        "file beside the asset (docs/rigs.md); use a named rest");
    rest = bind.bind_q;
    size_t k = 0;
    for (const std::string& arm_name : actor.arms) {
      const int s = arm_name == "left" ? 1 : 0;
      Matrix3d turn = Matrix3d::Identity();  // model frame, accumulated down the arm
      Matrix3d turned[3];
      for (int b = 0; b < 3; ++b) {
        const std::string bone = arm_name + (b == 0 ? "UpperArm" : b == 1 ? "LowerArm" : "Hand");
        const RigBone* rb = rig->findBone(bone);
        const size_t count = b == 0 ? 3 : 2;
        if (rb == nullptr || rb->dofs.size() != count)
          throw InputError(actor.where, "rest of '" + actor.name + "': the rig's bone '" + bone +
                                            "' needs " + std::to_string(count) + " DOFs");
        for (const RigDof& dof : rb->dofs)
          turn = turn * Eigen::AngleAxisd(actor.rest_joints_rad[k++], dof.axis.normalized())
                            .toRotationMatrix();
        turned[b] = torso_from_model_r * turn * torso_from_model_r.transpose();
      }
      const Eigen::VectorXd q = armJointsFor(body->arm(kSides[s]), turned[0] * sides[s].upper_arm_r,
                                             turned[1] * sides[s].forearm,
                                             turned[2] * sides[s].hand_r);
      const std::vector<int>& vars = body->armVariables(kSides[s]);
      for (int j = 0; j < planner::HumanArm::kDof; ++j) rest[vars[j]] = q[j];
    }
  } else if (actor.rest == "arms_out") {
    rest = bind.bind_q;
  } else if (actor.rest != "arms_down") {
    throw InputError(actor.where, "unknown rest posture '" + actor.rest + "' of '" + actor.name +
                                      "'" + didYouMean(actor.rest, humanRestNames()) +
                                      " (humans know arms_out, arms_down)");
  }
  am.rest_q = tree.clampToLimits(rest);
  return out;
}

Eigen::Isometry3d humanWorldFromModel(const HumanRig& rig, const Eigen::VectorXd& q) {
  return rig.world_from_seat * planner::HumanBody::seatFromTorso(q[rig.body->swivelVariable()]) *
         rig.torso_from_model;
}

std::vector<Eigen::Affine3f> humanBoneLocals(const HumanRig& rig, const engine::Model& model,
                                             const Eigen::VectorXd& q) {
  const planner::KinematicTree& tree = rig.body->tree();
  std::vector<Isometry3d> seat_from_link;
  tree.forwardKinematics(q, seat_from_link);
  const Isometry3d model_from_seat =
      (planner::HumanBody::seatFromTorso(q[rig.body->swivelVariable()]) * rig.torso_from_model)
          .inverse();
  // Posed model_from_node of every node, parents first (bound nodes from the links).
  std::vector<Eigen::Affine3d> world(model.nodes.size());
  size_t next = 0;
  std::vector<Eigen::Affine3f> locals;
  locals.reserve(rig.bones.size());
  for (size_t i = 0; i < model.nodes.size(); ++i) {
    const int parent = model.nodes[i].parent;
    const Eigen::Affine3d rest = model.nodes[i].rest.cast<double>();
    world[i] = parent < 0 ? rest : world[static_cast<size_t>(parent)] * rest;
    if (next < rig.bones.size() && rig.bones[next].node == static_cast<int>(i)) {
      const BoundBone& b = rig.bones[next++];
      const Isometry3d target =
          model_from_seat * seat_from_link[static_cast<size_t>(b.link)] * b.link_from_node;
      // The bone keeps the model's import scaling, so its skin is scaled as the rest is.
      world[i] = Eigen::Affine3d(target.matrix()) * Eigen::Scaling(rig.bone_scale);
      const Eigen::Affine3d parent_world =
          parent < 0 ? Eigen::Affine3d::Identity() : world[static_cast<size_t>(parent)];
      locals.push_back(Eigen::Affine3f((parent_world.inverse() * world[i]).matrix().cast<float>()));
    }
  }
  return locals;
}

void poseHuman(const HumanRig& rig, const engine::Model& model, const Eigen::VectorXd& q,
               engine::Pose& pose) {
  const std::vector<Eigen::Affine3f> locals = humanBoneLocals(rig, model, q);
  for (size_t i = 0; i < rig.bones.size(); ++i) pose.setLocal(rig.bones[i].node, locals[i]);
}

}  // namespace intent::app
