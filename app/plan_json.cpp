#include "app/plan_json.hpp"

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app/diagnostic.hpp"
#include "engine/media/atomic_file.hpp"

namespace intent::app {

namespace {

using Json = nlohmann::ordered_json;
using planner::ArmGrasp;
using planner::ManipulationPlan;

constexpr int kFormatVersion = 1;

const planner::StatusCode kAllCodes[] = {
    planner::StatusCode::kSuccess,          planner::StatusCode::kTimeout,
    planner::StatusCode::kNoSolution,       planner::StatusCode::kInvalidInput,
    planner::StatusCode::kStartInCollision, planner::StatusCode::kGoalInCollision,
    planner::StatusCode::kUnreachable,      planner::StatusCode::kJointLimits};

const planner::SegmentKind kAllKinds[] = {
    planner::SegmentKind::kTransit, planner::SegmentKind::kTransfer, planner::SegmentKind::kRegrasp,
    planner::SegmentKind::kHandOver};

Json vectorJson(const Eigen::VectorXd& v) {
  Json out = Json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) out.push_back(v[i]);
  return out;
}

Json intsJson(const std::vector<int>& v) {
  Json out = Json::array();
  for (int x : v) out.push_back(x);
  return out;
}

// A pose as {position [m], orientation_wxyz} (the grasp files' spelling).
Json poseJson(const Eigen::Isometry3d& pose) {
  Eigen::Quaterniond q(pose.rotation());
  q.normalize();
  if (q.w() < 0) q.coeffs() = -q.coeffs();  // one sign for one rotation
  const Eigen::Vector3d t = pose.translation();
  return Json{{"position", {t.x(), t.y(), t.z()}},
              {"orientation_wxyz", {q.w(), q.x(), q.y(), q.z()}}};
}

// Who an ArmGrasp names, by name: {"mechanism": "human", "arm": "human.left"}.
Json armJson(const ManipulationPlan& plan, const ArmGrasp& arm, bool with_effector) {
  Json out;
  const bool valid = arm.mechanism >= 0 &&
                     arm.mechanism < static_cast<int>(plan.mechanisms.size()) && arm.arm >= 0 &&
                     arm.arm < static_cast<int>(plan.mechanisms[arm.mechanism].arms.size());
  if (!valid)
    throw std::logic_error("plan.json: arm reference (" + std::to_string(arm.mechanism) + ", " +
                           std::to_string(arm.arm) + ") is not in the plan's mechanisms");
  out["mechanism"] = plan.mechanisms[arm.mechanism].name;
  out["arm"] = plan.mechanisms[arm.mechanism].arms[arm.arm].name;
  if (with_effector) out["effector_index"] = arm.effector_index;
  return out;
}

std::string objectName(const ManipulationPlan& plan, int object) {
  if (object < 0 || object >= static_cast<int>(plan.objects.size()))
    throw std::logic_error("plan.json: object index " + std::to_string(object) +
                           " is not in the plan");
  return plan.objects[object];
}

// ---- reading -------------------------------------------------------------------------------

// Reads fields of one JSON value; every error names the file and the field's JSON pointer.
class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const std::string& where, const std::string& what) const {
    throw InputError({file_, 0, 0}, where + ": " + what);
  }

  const Json& field(const Json& object, const std::string& where, const char* key) const {
    if (!object.is_object()) fail(where, "expected an object");
    const auto it = object.find(key);
    if (it == object.end()) fail(where, std::string("missing field '") + key + "'");
    return *it;
  }

  const Json* optionalField(const Json& object, const char* key) const {
    const auto it = object.find(key);
    return it == object.end() ? nullptr : &*it;
  }

  double number(const Json& value, const std::string& where) const {
    if (!value.is_number()) fail(where, "expected a number");
    return value.get<double>();
  }

  long long integer(const Json& value, const std::string& where) const {
    if (!value.is_number_integer()) fail(where, "expected a whole number");
    return value.get<long long>();
  }

  std::string string(const Json& value, const std::string& where) const {
    if (!value.is_string()) fail(where, "expected a string");
    return value.get<std::string>();
  }

  const Json& array(const Json& value, const std::string& where) const {
    if (!value.is_array()) fail(where, "expected an array");
    return value;
  }

  Eigen::VectorXd vector(const Json& value, const std::string& where) const {
    array(value, where);
    Eigen::VectorXd v(static_cast<Eigen::Index>(value.size()));
    for (size_t i = 0; i < value.size(); ++i)
      v[static_cast<Eigen::Index>(i)] = number(value[i], where + "/" + std::to_string(i));
    return v;
  }

  std::vector<int> ints(const Json& value, const std::string& where) const {
    array(value, where);
    std::vector<int> out;
    for (size_t i = 0; i < value.size(); ++i)
      out.push_back(static_cast<int>(integer(value[i], where + "/" + std::to_string(i))));
    return out;
  }

  Eigen::Isometry3d pose(const Json& value, const std::string& where) const {
    const Eigen::VectorXd p = vector(field(value, where, "position"), where + "/position");
    const Eigen::VectorXd q =
        vector(field(value, where, "orientation_wxyz"), where + "/orientation_wxyz");
    if (p.size() != 3) fail(where + "/position", "expected 3 numbers [x, y, z] in metres");
    if (q.size() != 4) fail(where + "/orientation_wxyz", "expected 4 numbers [w, x, y, z]");
    const double norm = q.norm();
    if (std::abs(norm - 1.0) > 1e-6)
      fail(where + "/orientation_wxyz",
           "is not a unit quaternion (norm " + std::to_string(norm) + ")");
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
    pose.translation() = p;
    return pose;
  }

 private:
  std::string file_;
};

ArmGrasp readArm(const Reader& r, const ManipulationPlan& plan, const Json& value,
                 const std::string& where, bool with_effector) {
  const std::string mechanism = r.string(r.field(value, where, "mechanism"), where + "/mechanism");
  const std::string arm = r.string(r.field(value, where, "arm"), where + "/arm");
  ArmGrasp out;
  for (size_t m = 0; m < plan.mechanisms.size(); ++m) {
    if (plan.mechanisms[m].name != mechanism) continue;
    out.mechanism = static_cast<int>(m);
    for (size_t a = 0; a < plan.mechanisms[m].arms.size(); ++a)
      if (plan.mechanisms[m].arms[a].name == arm) out.arm = static_cast<int>(a);
  }
  if (out.mechanism < 0) r.fail(where + "/mechanism", "no mechanism '" + mechanism + "'");
  if (out.arm < 0) r.fail(where + "/arm", "mechanism '" + mechanism + "' has no arm '" + arm + "'");
  if (with_effector)
    out.effector_index = static_cast<int>(
        r.integer(r.field(value, where, "effector_index"), where + "/effector_index"));
  return out;
}

int readObject(const Reader& r, const ManipulationPlan& plan, const Json& value,
               const std::string& where) {
  const std::string name = r.string(value, where);
  for (size_t i = 0; i < plan.objects.size(); ++i)
    if (plan.objects[i] == name) return static_cast<int>(i);
  r.fail(where, "no object '" + name + "' in 'objects'");
}

}  // namespace

std::optional<planner::StatusCode> statusCodeFromString(const std::string& name) {
  for (planner::StatusCode code : kAllCodes)
    if (name == planner::toString(code)) return code;
  return std::nullopt;
}

std::string planToJson(const ManipulationPlan& plan, const PlanJsonOptions& options) {
  Json root;
  root["format"] = "intent-plan";
  root["version"] = kFormatVersion;
  root["shot"] = options.shot;
  root["seed"] = plan.seed;
  root["status"] = {{"code", planner::toString(plan.status.code)},
                    {"message", plan.status.message}};

  Json mechanisms = Json::array();
  for (const planner::PlanMechanism& m : plan.mechanisms) {
    Json arms = Json::array();
    for (const planner::PlanArm& arm : m.arms)
      arms.push_back({{"name", arm.name},
                      {"effector", arm.effector},
                      {"arm_variables", intsJson(arm.arm_variables)},
                      {"finger_variables", intsJson(arm.finger_variables)},
                      {"effector_link", arm.effector_link}});
    Json variables = Json::array();
    for (const std::string& v : m.variable_names) variables.push_back(v);
    mechanisms.push_back({{"name", m.name},
                          {"kind", m.kind == planner::MechanismKind::kHuman ? "human" : "robot"},
                          {"variables", variables},
                          {"swivel_variable", m.swivel_variable},
                          {"arms", arms}});
  }
  root["mechanisms"] = mechanisms;
  Json objects = Json::array();
  for (const std::string& o : plan.objects) objects.push_back(o);
  root["objects"] = objects;

  Json segments = Json::array();
  for (size_t s = 0; s < plan.segments.size(); ++s) {
    const planner::PlanSegment& seg = plan.segments[s];
    Json segment;
    segment["index"] = s;
    segment["kind"] = planner::toString(seg.kind);
    segment["task"] = seg.task;
    for (const planner::TimedSegment& t : options.timing)
      if (t.segment == static_cast<int>(s)) {
        segment["start_s"] = t.start_s;
        segment["duration_s"] = t.duration_s;
      }
    Json moving = Json::array();
    for (const ArmGrasp& arm : seg.moving_arms) moving.push_back(armJson(plan, arm, false));
    segment["moving_arms"] = moving;
    Json assignment_arms = Json::array();
    for (const ArmGrasp& arm : seg.assignment.arms)
      assignment_arms.push_back(armJson(plan, arm, true));
    segment["assignment"] = {{"grasp_id", seg.assignment.grasp_id},
                             {"arms", assignment_arms},
                             {"ik_branches", intsJson(seg.assignment.ik_branches)}};
    Json holds = Json::array();
    for (const planner::ObjectHold& hold : seg.holds) {
      Json holders = Json::array();
      for (const ArmGrasp& arm : hold.holders) holders.push_back(armJson(plan, arm, true));
      holds.push_back({{"object", objectName(plan, hold.object)},
                       {"grasp_id", hold.grasp_id},
                       {"grasp_ids", intsJson(hold.grasp_ids)},
                       {"holders", holders},
                       {"support", hold.support}});
    }
    segment["holds"] = holds;
    Json path = Json::array();
    for (const planner::PlanWaypoint& w : seg.path) {
      if (w.mechanism_q.size() != plan.mechanisms.size() ||
          w.world_from_object.size() != plan.objects.size())
        throw std::logic_error("plan.json: segment " + std::to_string(s) +
                               " has a waypoint of the wrong size");
      Json q, poses;
      for (size_t m = 0; m < plan.mechanisms.size(); ++m)
        q[plan.mechanisms[m].name] = vectorJson(w.mechanism_q[m]);
      for (size_t o = 0; o < plan.objects.size(); ++o)
        poses[plan.objects[o]] = poseJson(w.world_from_object[o]);
      path.push_back({{"q", q.is_null() ? Json::object() : q},
                      {"objects", poses.is_null() ? Json::object() : poses}});
    }
    segment["path"] = path;
    segments.push_back(segment);
  }
  root["segments"] = segments;

  Json events = Json::array();
  for (const planner::PlanEvent& e : plan.events) {
    Json event;
    event["kind"] = e.kind == planner::PlanEvent::Kind::kGrasp ? "grasp" : "release";
    event["segment"] = e.segment;
    event["object"] = objectName(plan, e.object);
    const Json arm = armJson(plan, e.arm, true);
    event["mechanism"] = arm["mechanism"];
    event["arm"] = arm["arm"];
    event["effector_index"] = arm["effector_index"];
    event["grasp_id"] = e.grasp_id;
    event["effector_from_object"] = poseJson(e.effector_from_object);
    for (const planner::TimedEvent& t : options.events)
      if (t.event.segment == e.segment && t.event.object == e.object &&
          t.event.kind == e.kind && t.event.arm.mechanism == e.arm.mechanism &&
          t.event.arm.arm == e.arm.arm) {
        event["time_s"] = t.time_s;
        event["frame"] = t.frame;
      }
    events.push_back(event);
  }
  root["events"] = events;

  Json totals;
  totals["segments"] = plan.segments.size();
  totals["regrasps"] = plan.stats.regrasps;
  totals["collision_checks"] = plan.stats.collision_checks;
  totals["ik_calls"] = plan.stats.ik_calls;
  totals["layers"] = plan.stats.layers;
  totals["transit_plans"] = plan.stats.transit_plans;
  if (options.planning_times)
    totals["planning_time_s"] = {{"object_path", plan.stats.object_path_s},
                                 {"layer_search", plan.stats.layer_search_s},
                                 {"transit", plan.stats.transit_s},
                                 {"total", plan.stats.total_s}};
  root["totals"] = totals;
  return root.dump(1, ' ') + "\n";
}

PlanJsonFile planFromJson(const std::string& text, const std::string& file) {
  Json root;
  try {
    root = Json::parse(text);
  } catch (const Json::parse_error& e) {
    // Turn the byte offset into a line and column.
    int line = 1, column = 1;
    const size_t end = std::min(text.size(), e.byte > 0 ? e.byte - 1 : size_t{0});
    for (size_t i = 0; i < end; ++i) {
      if (text[i] == '\n') {
        ++line;
        column = 1;
      } else {
        ++column;
      }
    }
    std::string why = e.what();
    if (const size_t colon = why.rfind(": "); colon != std::string::npos)
      why = why.substr(colon + 2);
    throw InputError({file, line, column}, "not valid JSON: " + why);
  }
  const Reader r(file);
  PlanJsonFile out;
  ManipulationPlan& plan = out.plan;
  if (!root.is_object()) r.fail("/", "expected a JSON object (a plan.json file)");
  if (r.string(r.field(root, "", "format"), "/format") != "intent-plan")
    r.fail("/format", "expected \"intent-plan\" (is this a plan.json from 'intent plan'?)");
  if (r.integer(r.field(root, "", "version"), "/version") != kFormatVersion)
    r.fail("/version", "this intent reads plan.json version " + std::to_string(kFormatVersion));
  out.options.shot = r.string(r.field(root, "", "shot"), "/shot");
  const Json& seed = r.field(root, "", "seed");
  if (!seed.is_number_unsigned()) r.fail("/seed", "expected a whole number >= 0");
  plan.seed = seed.get<std::uint64_t>();
  const Json& status = r.field(root, "", "status");
  const std::string code = r.string(r.field(status, "/status", "code"), "/status/code");
  const auto parsed_code = statusCodeFromString(code);
  if (!parsed_code) r.fail("/status/code", "unknown status '" + code + "'");
  plan.status.code = *parsed_code;
  plan.status.message = r.string(r.field(status, "/status", "message"), "/status/message");

  const Json& mechanisms = r.array(r.field(root, "", "mechanisms"), "/mechanisms");
  for (size_t m = 0; m < mechanisms.size(); ++m) {
    const std::string where = "/mechanisms/" + std::to_string(m);
    const Json& value = mechanisms[m];
    planner::PlanMechanism mech;
    mech.name = r.string(r.field(value, where, "name"), where + "/name");
    const std::string kind = r.string(r.field(value, where, "kind"), where + "/kind");
    if (kind != "human" && kind != "robot") r.fail(where + "/kind", "expected human or robot");
    mech.kind = kind == "human" ? planner::MechanismKind::kHuman : planner::MechanismKind::kRobot;
    const Json& variables = r.array(r.field(value, where, "variables"), where + "/variables");
    for (size_t v = 0; v < variables.size(); ++v)
      mech.variable_names.push_back(
          r.string(variables[v], where + "/variables/" + std::to_string(v)));
    mech.swivel_variable = static_cast<int>(
        r.integer(r.field(value, where, "swivel_variable"), where + "/swivel_variable"));
    const Json& arms = r.array(r.field(value, where, "arms"), where + "/arms");
    for (size_t a = 0; a < arms.size(); ++a) {
      const std::string aw = where + "/arms/" + std::to_string(a);
      planner::PlanArm arm;
      arm.name = r.string(r.field(arms[a], aw, "name"), aw + "/name");
      arm.effector = r.string(r.field(arms[a], aw, "effector"), aw + "/effector");
      arm.arm_variables = r.ints(r.field(arms[a], aw, "arm_variables"), aw + "/arm_variables");
      arm.finger_variables =
          r.ints(r.field(arms[a], aw, "finger_variables"), aw + "/finger_variables");
      arm.effector_link =
          static_cast<int>(r.integer(r.field(arms[a], aw, "effector_link"), aw + "/effector_link"));
      const int n = static_cast<int>(mech.variable_names.size());
      for (const std::vector<int>* list : {&arm.arm_variables, &arm.finger_variables})
        for (int index : *list)
          if (index < 0 || index >= n)
            r.fail(aw, "variable index " + std::to_string(index) + " is outside 0.." +
                           std::to_string(n - 1));
      mech.arms.push_back(std::move(arm));
    }
    plan.mechanisms.push_back(std::move(mech));
  }
  const Json& objects = r.array(r.field(root, "", "objects"), "/objects");
  for (size_t o = 0; o < objects.size(); ++o)
    plan.objects.push_back(r.string(objects[o], "/objects/" + std::to_string(o)));

  const Json& segments = r.array(r.field(root, "", "segments"), "/segments");
  for (size_t s = 0; s < segments.size(); ++s) {
    const std::string where = "/segments/" + std::to_string(s);
    const Json& value = segments[s];
    planner::PlanSegment seg;
    const std::string kind = r.string(r.field(value, where, "kind"), where + "/kind");
    bool known = false;
    for (planner::SegmentKind k : kAllKinds)
      if (kind == planner::toString(k)) {
        seg.kind = k;
        known = true;
      }
    if (!known) r.fail(where + "/kind", "expected transit, transfer, regrasp or hand_over");
    seg.task = static_cast<int>(r.integer(r.field(value, where, "task"), where + "/task"));
    if (const Json* start = r.optionalField(value, "start_s")) {
      planner::TimedSegment t;
      t.segment = static_cast<int>(s);
      t.start_s = r.number(*start, where + "/start_s");
      t.duration_s = r.number(r.field(value, where, "duration_s"), where + "/duration_s");
      out.options.timing.push_back(t);
    }
    const Json& moving = r.array(r.field(value, where, "moving_arms"), where + "/moving_arms");
    for (size_t i = 0; i < moving.size(); ++i)
      seg.moving_arms.push_back(
          readArm(r, plan, moving[i], where + "/moving_arms/" + std::to_string(i), false));
    const Json& assignment = r.field(value, where, "assignment");
    const std::string aw = where + "/assignment";
    seg.assignment.grasp_id =
        static_cast<int>(r.integer(r.field(assignment, aw, "grasp_id"), aw + "/grasp_id"));
    const Json& assignment_arms = r.array(r.field(assignment, aw, "arms"), aw + "/arms");
    for (size_t i = 0; i < assignment_arms.size(); ++i)
      seg.assignment.arms.push_back(
          readArm(r, plan, assignment_arms[i], aw + "/arms/" + std::to_string(i), true));
    seg.assignment.ik_branches =
        r.ints(r.field(assignment, aw, "ik_branches"), aw + "/ik_branches");
    const Json& holds = r.array(r.field(value, where, "holds"), where + "/holds");
    for (size_t h = 0; h < holds.size(); ++h) {
      const std::string hw = where + "/holds/" + std::to_string(h);
      planner::ObjectHold hold;
      hold.object = readObject(r, plan, r.field(holds[h], hw, "object"), hw + "/object");
      hold.grasp_id =
          static_cast<int>(r.integer(r.field(holds[h], hw, "grasp_id"), hw + "/grasp_id"));
      if (const Json* ids = r.optionalField(holds[h], "grasp_ids"))
        hold.grasp_ids = r.ints(*ids, hw + "/grasp_ids");
      const Json& holders = r.array(r.field(holds[h], hw, "holders"), hw + "/holders");
      for (size_t i = 0; i < holders.size(); ++i)
        hold.holders.push_back(
            readArm(r, plan, holders[i], hw + "/holders/" + std::to_string(i), true));
      hold.support = r.string(r.field(holds[h], hw, "support"), hw + "/support");
      seg.holds.push_back(std::move(hold));
    }
    const Json& path = r.array(r.field(value, where, "path"), where + "/path");
    for (size_t w = 0; w < path.size(); ++w) {
      const std::string ww = where + "/path/" + std::to_string(w);
      planner::PlanWaypoint waypoint;
      const Json& q = r.field(path[w], ww, "q");
      const Json& poses = r.field(path[w], ww, "objects");
      for (const planner::PlanMechanism& m : plan.mechanisms) {
        Eigen::VectorXd qm = r.vector(r.field(q, ww + "/q", m.name.c_str()), ww + "/q/" + m.name);
        if (qm.size() != static_cast<Eigen::Index>(m.variable_names.size()))
          r.fail(ww + "/q/" + m.name, "expected " + std::to_string(m.variable_names.size()) +
                                          " joint values, one per variable");
        waypoint.mechanism_q.push_back(std::move(qm));
      }
      for (const std::string& o : plan.objects)
        waypoint.world_from_object.push_back(
            r.pose(r.field(poses, ww + "/objects", o.c_str()), ww + "/objects/" + o));
      seg.path.push_back(std::move(waypoint));
    }
    plan.segments.push_back(std::move(seg));
  }

  const Json& events = r.array(r.field(root, "", "events"), "/events");
  for (size_t e = 0; e < events.size(); ++e) {
    const std::string where = "/events/" + std::to_string(e);
    const Json& value = events[e];
    planner::PlanEvent event;
    const std::string kind = r.string(r.field(value, where, "kind"), where + "/kind");
    if (kind != "grasp" && kind != "release") r.fail(where + "/kind", "expected grasp or release");
    event.kind =
        kind == "grasp" ? planner::PlanEvent::Kind::kGrasp : planner::PlanEvent::Kind::kRelease;
    event.segment =
        static_cast<int>(r.integer(r.field(value, where, "segment"), where + "/segment"));
    if (event.segment < 0 || event.segment >= static_cast<int>(plan.segments.size()))
      r.fail(where + "/segment", "is not the index of a segment");
    event.object = readObject(r, plan, r.field(value, where, "object"), where + "/object");
    event.arm = readArm(r, plan, value, where, true);
    event.grasp_id =
        static_cast<int>(r.integer(r.field(value, where, "grasp_id"), where + "/grasp_id"));
    event.effector_from_object =
        r.pose(r.field(value, where, "effector_from_object"), where + "/effector_from_object");
    if (const Json* time = r.optionalField(value, "time_s")) {
      planner::TimedEvent timed;
      timed.event = event;
      timed.time_s = r.number(*time, where + "/time_s");
      timed.frame = static_cast<int>(r.integer(r.field(value, where, "frame"), where + "/frame"));
      out.options.events.push_back(timed);
    }
    plan.events.push_back(event);
  }

  const Json& totals = r.field(root, "", "totals");
  plan.stats.regrasps =
      static_cast<int>(r.integer(r.field(totals, "/totals", "regrasps"), "/totals/regrasps"));
  plan.stats.collision_checks =
      r.integer(r.field(totals, "/totals", "collision_checks"), "/totals/collision_checks");
  plan.stats.ik_calls = r.integer(r.field(totals, "/totals", "ik_calls"), "/totals/ik_calls");
  if (const Json* layers = r.optionalField(totals, "layers"))
    plan.stats.layers = static_cast<int>(r.integer(*layers, "/totals/layers"));
  if (const Json* transits = r.optionalField(totals, "transit_plans"))
    plan.stats.transit_plans = r.integer(*transits, "/totals/transit_plans");
  if (const Json* times = r.optionalField(totals, "planning_time_s")) {
    out.options.planning_times = true;
    const std::string tw = "/totals/planning_time_s";
    plan.stats.object_path_s = r.number(r.field(*times, tw, "object_path"), tw + "/object_path");
    plan.stats.layer_search_s = r.number(r.field(*times, tw, "layer_search"), tw + "/layer_search");
    plan.stats.transit_s = r.number(r.field(*times, tw, "transit"), tw + "/transit");
    plan.stats.total_s = r.number(r.field(*times, tw, "total"), tw + "/total");
  }
  return out;
}

void writePlanJson(const std::filesystem::path& file, const ManipulationPlan& plan,
                   const PlanJsonOptions& options) {
  engine::writeFileAtomically(file, planToJson(plan, options));
}

PlanJsonFile readPlanJson(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError({file.string(), 0, 0}, "cannot read the plan file (does it exist?)");
  std::stringstream text;
  text << in.rdbuf();
  return planFromJson(text.str(), file.string());
}

}  // namespace intent::app
