#include "tests/validation/plan_validator.hpp"

#include <fcl/fcl.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

namespace intent::validation {

namespace {

using planner::ArmGrasp;
using planner::KinematicTree;
using planner::ManipulationPlan;
using planner::ManipulationProblem;
using planner::PlanSegment;
using planner::PlanWaypoint;
using Bvh = fcl::BVHModel<fcl::OBBRSSd>;

std::shared_ptr<Bvh> makeBvh(const planner::TriangleMesh& mesh) {
  if (mesh.triangles.empty())
    throw std::invalid_argument("plan validator: mesh '" + mesh.name + "' has no triangles");
  auto bvh = std::make_shared<Bvh>();
  std::vector<fcl::Vector3d> points(mesh.vertices.begin(), mesh.vertices.end());
  std::vector<fcl::Triangle> triangles;
  triangles.reserve(mesh.triangles.size());
  for (const Eigen::Vector3i& t : mesh.triangles)
    triangles.emplace_back(static_cast<size_t>(t[0]), static_cast<size_t>(t[1]),
                           static_cast<size_t>(t[2]));
  bvh->beginModel();
  bvh->addSubModel(points, triangles);
  bvh->endModel();
  bvh->computeLocalAABB();
  return bvh;
}

double meshRadius(const planner::TriangleMesh& mesh, const Eigen::Isometry3d& frame_from_mesh) {
  double r = 0;
  for (const Eigen::Vector3d& v : mesh.vertices) r = std::max(r, (frame_from_mesh * v).norm());
  return r;
}

// Largest displacement of any point within `radius_m` of the origin between two poses.
double poseDistance(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, double radius_m) {
  const Eigen::AngleAxisd d(a.rotation().transpose() * b.rotation());
  return (a.translation() - b.translation()).norm() + radius_m * std::abs(d.angle());
}

Eigen::Isometry3d interpolatePose(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b,
                                  double t) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.translation() = (1 - t) * a.translation() + t * b.translation();
  out.linear() = Eigen::Quaterniond(a.rotation())
                     .slerp(t, Eigen::Quaterniond(b.rotation()))
                     .toRotationMatrix();
  return out;
}

// The grasp holder i of a hold uses (holds name one per holder mid-regrasp).
int holderGrasp(const planner::ObjectHold& hold, size_t i) {
  return hold.grasp_ids.size() == hold.holders.size() ? hold.grasp_ids[i] : hold.grasp_id;
}

// A body attached to a link of an actor.
struct LinkBody {
  std::string name;
  int actor = -1;
  int link = -1;
  Eigen::Isometry3d link_from_mesh;
  std::shared_ptr<Bvh> bvh;
};

struct StaticBody {
  std::string name;
  Eigen::Isometry3d world_from_mesh;
  std::shared_ptr<Bvh> bvh;
  std::unique_ptr<fcl::CollisionObjectd> object;  // fixed pose
};

struct ObjectBody {
  std::string name;
  std::shared_ptr<Bvh> bvh;
  double radius_m = 0;
};

struct ActorData {
  const KinematicTree* tree = nullptr;
  Eigen::VectorXd radius_m;              // per variable: displacement bound per unit motion
  std::set<std::pair<int, int>> exempt;  // link pairs not checked against each other
};

}  // namespace

struct PlanValidator::Data {
  ManipulationProblem problem;
  ValidationSettings settings;
  std::vector<StaticBody> statics;
  std::vector<LinkBody> links;
  std::vector<ObjectBody> objects;
  std::vector<ActorData> actors;
};

std::string ValidationReport::summary() const {
  std::ostringstream out;
  for (const std::string& v : violations) out << v << "\n";
  if (violation_count > static_cast<int>(violations.size()))
    out << "... and " << violation_count - static_cast<int>(violations.size()) << " more\n";
  return out.str();
}

PlanValidator::PlanValidator(const ManipulationProblem& problem, ValidationSettings settings)
    : data_(std::make_unique<Data>()) {
  Data& d = *data_;
  d.problem = problem;
  d.settings = settings;
  for (const planner::ObstacleModel& o : d.problem.obstacles) {
    StaticBody body;
    body.name = o.name;
    body.world_from_mesh = o.world_from_prop;
    body.bvh = makeBvh(o.mesh);
    body.object = std::make_unique<fcl::CollisionObjectd>(body.bvh, o.world_from_prop);
    body.object->computeAABB();
    d.statics.push_back(std::move(body));
  }
  for (const planner::ObjectModel& o : d.problem.objects)
    d.objects.push_back(
        {o.name, makeBvh(o.mesh), meshRadius(o.mesh, Eigen::Isometry3d::Identity())});

  for (size_t a = 0; a < d.problem.actors.size(); ++a) {
    const planner::ActorModel& actor = d.problem.actors[a];
    ActorData data;
    data.tree = actor.human ? &actor.human->tree() : actor.robot_tree.get();
    if (!data.tree) throw std::invalid_argument("plan validator: actor without a tree");
    const KinematicTree& tree = *data.tree;
    std::vector<double> link_radius(static_cast<size_t>(tree.linkCount()), 0.0);
    std::vector<char> has_geometry(static_cast<size_t>(tree.linkCount()), 0);
    for (const planner::LinkGeometrySpec& g : actor.links) {
      if (g.link < 0 || g.link >= tree.linkCount())
        throw std::invalid_argument("plan validator: geometry '" + g.mesh.name +
                                    "' on a link the tree does not have");
      d.links.push_back(
          {g.mesh.name, static_cast<int>(a), g.link, g.link_from_mesh, makeBvh(g.mesh)});
      link_radius[static_cast<size_t>(g.link)] =
          std::max(link_radius[static_cast<size_t>(g.link)], meshRadius(g.mesh, g.link_from_mesh));
      has_geometry[static_cast<size_t>(g.link)] = 1;
    }
    // Displacement radii (certified for every configuration, by the triangle inequality):
    // a point of link L moved by joint j lies within (sum of the joint offsets from j's child
    // down to L) + (L's geometry radius) of j's axis; downstream prismatic joints add their
    // largest extension.
    data.radius_m = Eigen::VectorXd::Zero(tree.dof());
    for (int v = 0; v < tree.dof(); ++v) {
      const int j = tree.jointOfVariable(v);
      if (tree.joint(j).type == planner::JointType::kPrismatic) {
        data.radius_m[v] = 1.0;
        continue;
      }
      const int child = tree.joint(j).child_link;
      double r = 0;
      for (int link = 0; link < tree.linkCount(); ++link) {
        double reach = link_radius[static_cast<size_t>(link)];
        int at = link;
        bool below = false;
        while (at >= 0) {
          if (at == child) {
            below = true;
            break;
          }
          const int pj = tree.parentJoint(at);
          if (pj < 0) break;
          reach += tree.joint(pj).origin.translation().norm();
          if (tree.joint(pj).type == planner::JointType::kPrismatic)
            reach += std::max(std::abs(tree.joint(pj).lower), std::abs(tree.joint(pj).upper));
          at = tree.joint(pj).parent_link;
        }
        if (below) r = std::max(r, reach);
      }
      data.radius_m[v] = r;
    }
    // Contact rules inside one actor: links joined through no other link with geometry
    // (adjacent bodies share a joint and touch there) are not checked; nor are the links of
    // one hand or gripper against each other (fingers are modelled touching their
    // neighbours).
    auto geometricParent = [&](int link) {
      int at = link;
      while (true) {
        const int pj = tree.parentJoint(at);
        if (pj < 0) return -1;
        at = tree.joint(pj).parent_link;
        if (has_geometry[static_cast<size_t>(at)]) return at;
      }
    };
    for (int link = 0; link < tree.linkCount(); ++link) {
      if (!has_geometry[static_cast<size_t>(link)]) continue;
      const int parent = geometricParent(link);
      if (parent >= 0) {
        data.exempt.insert({link, parent});
        data.exempt.insert({parent, link});
      }
    }
    for (const std::vector<int>& hand : actor.contact_links)
      for (int x : hand)
        for (int y : hand) data.exempt.insert({x, y});
    d.actors.push_back(std::move(data));
  }
}

PlanValidator::~PlanValidator() = default;

double PlanValidator::displacementBound(const PlanWaypoint& a, const PlanWaypoint& b) const {
  const Data& d = *data_;
  double bound = 0;
  for (size_t m = 0; m < d.actors.size() && m < a.mechanism_q.size(); ++m) {
    const Eigen::VectorXd dq = (b.mechanism_q[m] - a.mechanism_q[m]).cwiseAbs();
    bound = std::max(bound, d.actors[m].radius_m.dot(dq));
  }
  for (size_t o = 0; o < d.objects.size() && o < a.world_from_object.size(); ++o)
    bound = std::max(
        bound, poseDistance(a.world_from_object[o], b.world_from_object[o], d.objects[o].radius_m));
  return bound;
}

namespace {

// One check run: the plan, the report, and per-sample scratch.
class Run {
 public:
  Run(const PlanValidator::Data& d, const ManipulationPlan& plan, ValidationReport& report)
      : d_(d), plan_(plan), report_(report) {
    for (const LinkBody& body : d.links)
      link_objects_.push_back(std::make_unique<fcl::CollisionObjectd>(body.bvh));
    for (const ObjectBody& body : d.objects)
      object_objects_.push_back(std::make_unique<fcl::CollisionObjectd>(body.bvh));
  }

  void fail(const std::string& what) {
    ++report_.violation_count;
    if (static_cast<int>(report_.violations.size()) < d_.settings.max_reported)
      report_.violations.push_back(what);
  }

  void run();

 private:
  std::string segmentName(int s) const {
    return "segment " + std::to_string(s) + " (" + planner::toString(plan_.segments[s].kind) + ")";
  }
  std::string armName(const ArmGrasp& arm) const {
    return plan_.mechanisms[arm.mechanism].arms[arm.arm].name;
  }
  bool validArm(const ArmGrasp& arm) const {
    return arm.mechanism >= 0 && arm.mechanism < static_cast<int>(plan_.mechanisms.size()) &&
           arm.arm >= 0 && arm.arm < static_cast<int>(plan_.mechanisms[arm.mechanism].arms.size());
  }

  // World link poses of every actor at a configuration.
  void forward(const PlanWaypoint& w) {
    poses_.resize(d_.actors.size());
    for (size_t a = 0; a < d_.actors.size(); ++a)
      d_.actors[a].tree->forwardKinematics(w.mechanism_q[a], poses_[a],
                                           d_.problem.actors[a].world_from_base);
  }

  Eigen::Isometry3d sitePose(int site) const {
    const planner::SiteModel& s = d_.problem.sites[static_cast<size_t>(site)];
    if (s.actor < 0) return s.parent_from_site;
    return poses_[static_cast<size_t>(s.actor)][static_cast<size_t>(s.link)] * s.parent_from_site;
  }

  double lowestZ(int object, const Eigen::Isometry3d& pose) const {
    double z = std::numeric_limits<double>::infinity();
    for (const Eigen::Vector3d& v : d_.problem.objects[static_cast<size_t>(object)].mesh.vertices)
      z = std::min(z, (pose * v).z());
    return z;
  }

  int obstacleIndex(const std::string& name) const {
    for (size_t i = 0; i < d_.problem.obstacles.size(); ++i)
      if (d_.problem.obstacles[i].name == name) return static_cast<int>(i);
    return -1;
  }
  int siteIndex(const std::string& name) const {
    for (size_t i = 0; i < d_.problem.sites.size(); ++i)
      if (d_.problem.sites[i].name == name) return static_cast<int>(i);
    return -1;
  }

  bool checkStructure();
  void checkSegment(int s);
  void checkSample(int s, const PlanWaypoint& w, const std::string& where);
  void checkTasks();

  const PlanValidator::Data& d_;
  const ManipulationPlan& plan_;
  ValidationReport& report_;
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> link_objects_, object_objects_;
  std::vector<std::vector<Eigen::Isometry3d>> poses_;
  // Per segment: per object, the (actor, link) pairs it may touch; collisions already reported.
  std::vector<std::set<std::pair<int, int>>> allowed_;
  std::set<std::string> reported_pairs_;
  std::vector<Eigen::Isometry3d> segment_start_object_;
};

bool Run::checkStructure() {
  const size_t n_mech = d_.problem.actors.size(), n_obj = d_.problem.objects.size();
  if (!plan_.status.ok()) fail("the plan did not succeed: " + plan_.status.message);
  if (plan_.mechanisms.size() != n_mech || plan_.objects.size() != n_obj) {
    fail("the plan has " + std::to_string(plan_.mechanisms.size()) + " mechanisms and " +
         std::to_string(plan_.objects.size()) + " objects; the problem " + std::to_string(n_mech) +
         " and " + std::to_string(n_obj));
    return false;
  }
  for (size_t m = 0; m < n_mech; ++m)
    if (plan_.mechanisms[m].name != d_.problem.actors[m].info.name)
      fail("mechanism " + std::to_string(m) + " is '" + plan_.mechanisms[m].name +
           "', the problem's actor is '" + d_.problem.actors[m].info.name + "'");
  if (plan_.segments.empty()) {
    fail("the plan has no segments");
    return false;
  }
  bool ok = true;
  for (size_t s = 0; s < plan_.segments.size(); ++s) {
    const PlanSegment& seg = plan_.segments[s];
    if (seg.path.size() < 2) fail(segmentName(static_cast<int>(s)) + " has fewer than 2 waypoints");
    for (size_t w = 0; w < seg.path.size(); ++w) {
      const PlanWaypoint& p = seg.path[w];
      if (p.mechanism_q.size() != n_mech || p.world_from_object.size() != n_obj) {
        fail(segmentName(static_cast<int>(s)) + " waypoint " + std::to_string(w) +
             " has the wrong number of mechanisms or objects");
        ok = false;
        continue;
      }
      for (size_t m = 0; m < n_mech; ++m) {
        const KinematicTree& tree = *d_.actors[m].tree;
        if (p.mechanism_q[m].size() != tree.dof()) {
          fail(segmentName(static_cast<int>(s)) + " waypoint " + std::to_string(w) + ": " +
               plan_.mechanisms[m].name + " has " + std::to_string(p.mechanism_q[m].size()) +
               " joint values, its tree " + std::to_string(tree.dof()));
          ok = false;
        } else if (!tree.withinLimits(p.mechanism_q[m], d_.settings.joint_limit_tolerance)) {
          for (int v = 0; v < tree.dof(); ++v)
            if (p.mechanism_q[m][v] < tree.lowerLimits()[v] - d_.settings.joint_limit_tolerance ||
                p.mechanism_q[m][v] > tree.upperLimits()[v] + d_.settings.joint_limit_tolerance) {
              fail(segmentName(static_cast<int>(s)) + " waypoint " + std::to_string(w) + ": " +
                   plan_.mechanisms[m].name + " joint " + tree.joint(tree.jointOfVariable(v)).name +
                   " = " + std::to_string(p.mechanism_q[m][v]) + " is outside [" +
                   std::to_string(tree.lowerLimits()[v]) + ", " +
                   std::to_string(tree.upperLimits()[v]) + "]");
              break;
            }
        }
      }
    }
    for (const planner::ObjectHold& hold : seg.holds)
      for (const ArmGrasp& arm : hold.holders)
        if (!validArm(arm)) {
          fail(segmentName(static_cast<int>(s)) + ": a holder names no arm of the plan");
          ok = false;
        }
  }
  if (!ok) return false;
  // Continuity and the start state.
  for (size_t s = 1; s < plan_.segments.size(); ++s) {
    const PlanWaypoint& a = plan_.segments[s - 1].path.back();
    const PlanWaypoint& b = plan_.segments[s].path.front();
    double jump = 0;
    for (size_t m = 0; m < n_mech; ++m)
      jump = std::max(jump, (a.mechanism_q[m] - b.mechanism_q[m]).cwiseAbs().maxCoeff());
    for (size_t o = 0; o < n_obj; ++o)
      jump = std::max(jump, poseDistance(a.world_from_object[o], b.world_from_object[o],
                                         d_.objects[o].radius_m));
    if (jump > 1e-9)
      fail(segmentName(static_cast<int>(s)) + " does not start where segment " +
           std::to_string(s - 1) + " ends (jump " + std::to_string(jump) + ")");
  }
  for (size_t o = 0; o < n_obj; ++o) {
    const double off =
        poseDistance(plan_.segments[0].path[0].world_from_object[o],
                     d_.problem.objects[o].world_from_object, d_.objects[o].radius_m);
    if (off > d_.settings.goal_tolerance_m)
      fail("object " + d_.objects[o].name + " does not start at its initial pose (off by " +
           std::to_string(off * 1e3) + " mm)");
  }
  return true;
}

void Run::run() {
  if (!checkStructure()) return;
  const int n_obj = static_cast<int>(d_.problem.objects.size());
  // Holds against events: each change of holders between segments is a grasp or release.
  using Holder = std::tuple<int, int, int>;  // mechanism, arm, grasp id
  auto holders = [&](int s, int object) {
    std::set<Holder> out;
    for (const planner::ObjectHold& h : plan_.segments[static_cast<size_t>(s)].holds)
      if (h.object == object)
        for (size_t i = 0; i < h.holders.size(); ++i)
          out.insert({h.holders[i].mechanism, h.holders[i].arm, holderGrasp(h, i)});
    return out;
  };
  for (int o = 0; o < n_obj; ++o) {
    if (!holders(0, o).empty())
      fail("object " + d_.objects[o].name + " is held in segment 0 without a grasp event");
    for (size_t s = 0; s < plan_.segments.size(); ++s) {
      const std::set<Holder> now = holders(static_cast<int>(s), o);
      std::set<Holder> next = now;
      for (const planner::PlanEvent& e : plan_.events) {
        if (e.segment != static_cast<int>(s) || e.object != o) continue;
        const Holder h{e.arm.mechanism, e.arm.arm, e.grasp_id};
        if (e.kind == planner::PlanEvent::Kind::kGrasp) {
          if (now.count(h))
            fail(segmentName(static_cast<int>(s)) + ": grasp event for an arm already holding " +
                 d_.objects[o].name);
          next.insert(h);
        } else {
          if (!now.count(h))
            fail(segmentName(static_cast<int>(s)) + ": " + d_.objects[o].name +
                 " is released by an arm that does not hold it (grasp " +
                 std::to_string(e.grasp_id) + ")");
          next.erase(h);
        }
      }
      if (s + 1 < plan_.segments.size() && next != holders(static_cast<int>(s + 1), o))
        fail(segmentName(static_cast<int>(s + 1)) + ": who holds " + d_.objects[o].name +
             " changed without a grasp or release event at the end of segment " +
             std::to_string(s));
    }
  }
  // Allowed object contacts per segment: holders, and arms grasping at its end or released at
  // the end of the one before.
  allowed_.assign(static_cast<size_t>(n_obj), {});
  for (size_t s = 0; s < plan_.segments.size(); ++s) checkSegment(static_cast<int>(s));
  checkTasks();
}

void Run::checkSegment(int s) {
  const PlanSegment& seg = plan_.segments[static_cast<size_t>(s)];
  const int n_obj = static_cast<int>(d_.problem.objects.size());
  for (int o = 0; o < n_obj; ++o) {
    std::set<std::pair<int, int>> allowed;
    auto allowArm = [&](const ArmGrasp& arm) {
      if (!validArm(arm)) return;
      for (int link : d_.problem.actors[arm.mechanism].contact_links[arm.arm])
        allowed.insert({arm.mechanism, link});
    };
    for (const planner::ObjectHold& h : seg.holds)
      if (h.object == o)
        for (const ArmGrasp& arm : h.holders) allowArm(arm);
    for (const planner::PlanEvent& e : plan_.events)
      if (e.object == o && ((e.segment == s && e.kind == planner::PlanEvent::Kind::kGrasp) ||
                            (e.segment == s - 1 && e.kind == planner::PlanEvent::Kind::kRelease)))
        allowArm(e.arm);
    allowed_[static_cast<size_t>(o)] = allowed;
  }
  // A regrasp or hand-over keeps the object held throughout.
  if (seg.kind == planner::SegmentKind::kRegrasp || seg.kind == planner::SegmentKind::kHandOver) {
    bool held = false;
    for (const planner::ObjectHold& h : seg.holds) held = held || !h.holders.empty();
    if (!held)
      fail(segmentName(s) + ": no arm holds the object during the " + planner::toString(seg.kind));
  }
  // Arms that move must be listed as moving.
  for (size_t m = 0; m < plan_.mechanisms.size(); ++m)
    for (size_t a = 0; a < plan_.mechanisms[m].arms.size(); ++a) {
      bool moves = false;
      for (size_t w = 1; w < seg.path.size(); ++w)
        for (int v : plan_.mechanisms[m].arms[a].arm_variables)
          moves = moves || seg.path[w].mechanism_q[m][v] != seg.path[0].mechanism_q[m][v];
      bool listed = false;
      for (const ArmGrasp& arm : seg.moving_arms)
        listed = listed || (arm.mechanism == static_cast<int>(m) && arm.arm == static_cast<int>(a));
      if (moves && !listed)
        fail(segmentName(s) + ": arm " + plan_.mechanisms[m].arms[a].name +
             " moves but is not among its moving arms");
    }
  // Resting objects: on their support, with the support's rules.
  segment_start_object_ = seg.path[0].world_from_object;
  for (const planner::ObjectHold& h : seg.holds) {
    if (!h.holders.empty()) continue;
    if (h.support.empty()) {
      fail(segmentName(s) + ": " + d_.objects[static_cast<size_t>(h.object)].name +
           " is neither held nor resting on a support");
      continue;
    }
    const int obstacle = obstacleIndex(h.support);
    if (obstacle >= 0) {
      const double top = d_.problem.obstacles[static_cast<size_t>(obstacle)].top_z_m.value_or(
          std::numeric_limits<double>::quiet_NaN());
      const double gap =
          lowestZ(h.object, seg.path[0].world_from_object[static_cast<size_t>(h.object)]) - top;
      if (!(std::abs(gap) <= d_.settings.goal_tolerance_m))
        fail(segmentName(s) + ": " + d_.objects[static_cast<size_t>(h.object)].name + " rests on " +
             h.support + " but its lowest point is " + std::to_string(gap * 1e3) +
             " mm from the top surface");
    } else if (siteIndex(h.support) < 0) {
      fail(segmentName(s) + ": " + d_.objects[static_cast<size_t>(h.object)].name + " rests on '" +
           h.support + "', which is neither a prop nor a site");
    }
  }
  // Re-sample every piece so that no body point moves more than max_step_m between samples.
  for (size_t w = 0; w + 1 < seg.path.size(); ++w) {
    const PlanWaypoint& a = seg.path[w];
    const PlanWaypoint& b = seg.path[w + 1];
    double bound = 0;
    for (size_t m = 0; m < d_.actors.size(); ++m)
      bound = std::max(bound,
                       d_.actors[m].radius_m.dot((b.mechanism_q[m] - a.mechanism_q[m]).cwiseAbs()));
    for (size_t o = 0; o < d_.objects.size(); ++o)
      bound = std::max(bound, poseDistance(a.world_from_object[o], b.world_from_object[o],
                                           d_.objects[o].radius_m));
    const int steps = std::max(1, static_cast<int>(std::ceil(bound / d_.settings.max_step_m)));
    for (int k = (w == 0 ? 0 : 1); k <= steps; ++k) {
      const double t = static_cast<double>(k) / steps;
      PlanWaypoint sample;
      for (size_t m = 0; m < d_.actors.size(); ++m)
        sample.mechanism_q.push_back(
            KinematicTree::interpolate(a.mechanism_q[m], b.mechanism_q[m], t));
      for (size_t o = 0; o < d_.objects.size(); ++o)
        sample.world_from_object.push_back(
            interpolatePose(a.world_from_object[o], b.world_from_object[o], t));
      checkSample(s, sample,
                  segmentName(s) + " waypoint " + std::to_string(w) + "->" + std::to_string(w + 1) +
                      " at " + std::to_string(static_cast<int>(std::lround(100 * t))) + "%");
    }
  }
}

void Run::checkSample(int s, const PlanWaypoint& w, const std::string& where) {
  ++report_.samples;
  forward(w);
  const PlanSegment& seg = plan_.segments[static_cast<size_t>(s)];
  // Objects: held rigidly in their grasp's pose, or resting still.
  for (const planner::ObjectHold& h : seg.holds) {
    const size_t o = static_cast<size_t>(h.object);
    const Eigen::Isometry3d& pose = w.world_from_object[o];
    if (h.holders.empty()) {
      const int site = siteIndex(h.support);
      const double moved = poseDistance(pose, segment_start_object_[o], d_.objects[o].radius_m);
      if (site >= 0 && d_.problem.sites[static_cast<size_t>(site)].actor >= 0) {
        // Resting on a site of an actor: it rides on that link.
        const double off = poseDistance(pose, sitePose(site), d_.objects[o].radius_m);
        if (off > d_.settings.goal_tolerance_m) {
          fail(where + ": " + d_.objects[o].name + " rests on site " + h.support + " but is " +
               std::to_string(off * 1e3) + " mm off it");
          return;
        }
      } else if (moved > d_.settings.max_drift_m) {
        fail(where + ": " + d_.objects[o].name + " moves " + std::to_string(moved * 1e3) +
             " mm while no arm holds it");
        return;
      }
      continue;
    }
    const std::vector<planner::Grasp>& grasps = d_.problem.objects[o].grasps.grasps;
    for (size_t i = 0; i < h.holders.size(); ++i) {
      const ArmGrasp& arm = h.holders[i];
      const int grasp_id = holderGrasp(h, i);
      if (grasp_id < 0 || grasp_id >= static_cast<int>(grasps.size())) {
        fail(where + ": " + d_.objects[o].name + " is held with grasp " + std::to_string(grasp_id) +
             ", which its grasp set does not have");
        return;
      }
      const planner::Grasp& grasp = grasps[static_cast<size_t>(grasp_id)];
      if (arm.effector_index < 0 ||
          arm.effector_index >= static_cast<int>(grasp.effectors.size())) {
        fail(where + ": " + armName(arm) + " holds effector " + std::to_string(arm.effector_index) +
             " of grasp " + std::to_string(grasp_id) + ", which has " +
             std::to_string(grasp.effectors.size()));
        return;
      }
      const planner::GraspEffector& effector =
          grasp.effectors[static_cast<size_t>(arm.effector_index)];
      const planner::PlanArm& plan_arm = plan_.mechanisms[arm.mechanism].arms[arm.arm];
      if (effector.effector != plan_arm.effector) {
        fail(where + ": grasp " + std::to_string(grasp_id) + " wants a " + effector.effector +
             " where " + plan_arm.name + " has a " + plan_arm.effector);
        return;
      }
      const Eigen::Isometry3d world_from_effector =
          poses_[static_cast<size_t>(arm.mechanism)][static_cast<size_t>(plan_arm.effector_link)];
      const Eigen::Isometry3d expected =
          world_from_effector * effector.object_from_effector.inverse();
      const double drift = poseDistance(pose, expected, d_.objects[o].radius_m);
      report_.max_drift_m = std::max(report_.max_drift_m, drift);
      if (drift > d_.settings.max_drift_m) {
        fail(where + ": " + d_.objects[o].name + " drifts " + std::to_string(drift * 1e3) +
             " mm from grasp " + std::to_string(grasp_id) + " of " + plan_arm.name);
        return;
      }
    }
  }

  // Collisions, with the AABBs as a first filter.
  fcl::CollisionRequestd request;
  auto collide = [&](fcl::CollisionObjectd& x, fcl::CollisionObjectd& y, const std::string& name) {
    if (!x.getAABB().overlap(y.getAABB())) return;
    ++report_.collision_queries;
    fcl::CollisionResultd result;
    if (fcl::collide(&x, &y, request, result) > 0 || result.isCollision()) {
      if (reported_pairs_.insert(std::to_string(s) + ":" + name).second)
        fail(where + ": " + name + " collide");
    }
  };
  for (size_t i = 0; i < d_.links.size(); ++i) {
    const LinkBody& body = d_.links[i];
    fcl::CollisionObjectd& obj = *link_objects_[i];
    const Eigen::Isometry3d pose =
        poses_[static_cast<size_t>(body.actor)][static_cast<size_t>(body.link)] *
        body.link_from_mesh;
    obj.setTransform(pose);
    obj.computeAABB();
  }
  for (size_t o = 0; o < d_.objects.size(); ++o) {
    object_objects_[o]->setTransform(w.world_from_object[o]);
    object_objects_[o]->computeAABB();
  }
  for (size_t i = 0; i < d_.links.size(); ++i) {
    const LinkBody& bi = d_.links[i];
    for (const StaticBody& st : d_.statics)
      collide(*link_objects_[i], *st.object, bi.name + " / " + st.name);
    for (size_t j = i + 1; j < d_.links.size(); ++j) {
      const LinkBody& bj = d_.links[j];
      if (bi.actor == bj.actor &&
          (bi.link == bj.link ||
           d_.actors[static_cast<size_t>(bi.actor)].exempt.count({bi.link, bj.link})))
        continue;
      collide(*link_objects_[i], *link_objects_[j], bi.name + " / " + bj.name);
    }
  }
  for (size_t o = 0; o < d_.objects.size(); ++o) {
    std::string support;
    for (const planner::ObjectHold& h : seg.holds)
      if (h.object == static_cast<int>(o) && h.holders.empty()) support = h.support;
    // The support it rests on in the segments before and after may be touched from above
    // (lift-off, set-down), never entered: its lowest point stays on or above the top.
    std::set<std::string> touch;
    for (int t : {s - 1, s + 1}) {
      if (t < 0 || t >= static_cast<int>(plan_.segments.size())) continue;
      for (const planner::ObjectHold& h : plan_.segments[static_cast<size_t>(t)].holds)
        if (h.object == static_cast<int>(o) && h.holders.empty()) touch.insert(h.support);
    }
    for (size_t k = 0; k < d_.statics.size(); ++k) {
      const StaticBody& st = d_.statics[k];
      if (st.name == support) continue;
      const auto& top = d_.problem.obstacles[k].top_z_m;
      if (touch.count(st.name) && top &&
          lowestZ(static_cast<int>(o), w.world_from_object[o]) >= *top - d_.settings.max_step_m)
        continue;
      collide(*object_objects_[o], *st.object, d_.objects[o].name + " / " + st.name);
    }
    for (size_t i = 0; i < d_.links.size(); ++i)
      if (!allowed_[o].count({d_.links[i].actor, d_.links[i].link}))
        collide(*object_objects_[o], *link_objects_[i],
                d_.objects[o].name + " / " + d_.links[i].name);
    for (size_t p = o + 1; p < d_.objects.size(); ++p)
      collide(*object_objects_[o], *object_objects_[p],
              d_.objects[o].name + " / " + d_.objects[p].name);
  }
}

void Run::checkTasks() {
  const double tol = d_.settings.goal_tolerance_m;
  for (size_t t = 0; t < d_.problem.tasks.size(); ++t) {
    const planner::TaskGoal& goal = d_.problem.tasks[t];
    int last = -1;
    for (size_t s = 0; s < plan_.segments.size(); ++s)
      if (plan_.segments[s].task == static_cast<int>(t)) last = static_cast<int>(s);
    const std::string task = "task " + std::to_string(t + 1) + " '" + goal.text + "'";
    if (last < 0) {
      fail(task + ": no segment serves it");
      continue;
    }
    const PlanSegment& seg = plan_.segments[static_cast<size_t>(last)];
    const PlanWaypoint& end = seg.path.back();
    forward(end);
    const size_t o = static_cast<size_t>(goal.object);
    const Eigen::Isometry3d& pose = end.world_from_object[o];
    const double r = d_.objects[o].radius_m;
    // Holders after the events at the end of the task's last segment.
    std::set<std::pair<int, int>> holders;
    for (const planner::ObjectHold& h : seg.holds)
      if (h.object == goal.object)
        for (const ArmGrasp& arm : h.holders) holders.insert({arm.mechanism, arm.arm});
    for (const planner::PlanEvent& e : plan_.events)
      if (e.segment == last && e.object == goal.object) {
        if (e.kind == planner::PlanEvent::Kind::kGrasp)
          holders.insert({e.arm.mechanism, e.arm.arm});
        else
          holders.erase({e.arm.mechanism, e.arm.arm});
      }
    using Verb = planner::TaskGoal::Verb;
    if (goal.site >= 0 && (goal.verb == Verb::kPut || goal.verb == Verb::kMove)) {
      const double off = poseDistance(pose, sitePose(goal.site), r);
      if (off > tol)
        fail(task + ": " + d_.objects[o].name + " ends " + std::to_string(off * 1e3) +
             " mm (farthest point) from site " +
             d_.problem.sites[static_cast<size_t>(goal.site)].name);
    }
    if (goal.position_m) {
      Eigen::Isometry3d target = pose;
      target.translation() = *goal.position_m;
      if (goal.rotation) target.linear() = *goal.rotation;
      const double off = poseDistance(pose, target, goal.rotation ? r : 0.0);
      if (off > tol)
        fail(task + ": " + d_.objects[o].name + " ends " + std::to_string(off * 1e3) +
             " mm from the goal pose");
    }
    if (goal.support >= 0 && (goal.verb == Verb::kPut || goal.verb == Verb::kPlace)) {
      const planner::ObstacleModel& support =
          d_.problem.obstacles[static_cast<size_t>(goal.support)];
      if (!holders.empty()) fail(task + ": " + d_.objects[o].name + " is still held at the end");
      const double gap = lowestZ(goal.object, pose) -
                         support.top_z_m.value_or(std::numeric_limits<double>::quiet_NaN());
      if (!(std::abs(gap) <= tol))
        fail(task + ": " + d_.objects[o].name + " ends " + std::to_string(gap * 1e3) +
             " mm above the top of " + support.name);
      const Eigen::Vector3d in_prop = support.world_from_prop.inverse() * pose.translation();
      if (goal.at_xy_m && (in_prop.head<2>() - *goal.at_xy_m).norm() > tol)
        fail(task + ": " + d_.objects[o].name + " ends " +
             std::to_string((in_prop.head<2>() - *goal.at_xy_m).norm() * 1e3) +
             " mm from the requested spot on " + support.name);
      if (!goal.at_xy_m) {
        // Somewhere on the top: the object's origin over the support's footprint.
        Eigen::AlignedBox2d footprint;
        for (const Eigen::Vector3d& v : support.mesh.vertices) footprint.extend(v.head<2>());
        if (!footprint.contains(in_prop.head<2>()))
          fail(task + ": " + d_.objects[o].name + " does not end over " + support.name);
      }
      if (goal.yaw_rad) {
        const Eigen::Matrix3d prop_from_object =
            support.world_from_prop.rotation().transpose() * pose.rotation();
        const double yaw = std::atan2(prop_from_object(1, 0), prop_from_object(0, 0));
        const double dyaw = std::remainder(yaw - *goal.yaw_rad, 2 * M_PI);
        if (std::abs(dyaw) * r > tol)
          fail(task + ": " + d_.objects[o].name + " ends turned " +
               std::to_string(dyaw * 180 / M_PI) + " deg from the requested yaw");
      }
    }
    if ((goal.verb == Verb::kPickUp || goal.verb == Verb::kHold) && holders.empty())
      fail(task + ": " + d_.objects[o].name + " is not held at the end");
    if (goal.verb == Verb::kPickUp && !d_.problem.objects[o].support.empty()) {
      const int support = obstacleIndex(d_.problem.objects[o].support);
      if (support >= 0 &&
          lowestZ(goal.object, pose) <=
              d_.problem.obstacles[static_cast<size_t>(support)].top_z_m.value_or(0) + tol)
        fail(task + ": " + d_.objects[o].name + " is not lifted off " +
             d_.problem.objects[o].support);
    }
    if (goal.verb == Verb::kGive) {
      if (holders.empty()) fail(task + ": nobody holds " + d_.objects[o].name + " at the end");
      for (const auto& [mechanism, arm] : holders)
        if (mechanism != goal.receiver)
          fail(task + ": " + plan_.mechanisms[mechanism].arms[arm].name + " still holds " +
               d_.objects[o].name + " after giving it");
    }
  }
}

}  // namespace

ValidationReport PlanValidator::validate(const ManipulationPlan& plan) const {
  ValidationReport report;
  Run run(*data_, plan, report);
  run.run();
  return report;
}

}  // namespace intent::validation
