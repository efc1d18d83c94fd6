// The tasks of a script, in either form: a sentence (`put glasses on head`, `place cup on
// table at [0.1, 0.2] yaw 30`) or a map ({put: glasses, on: head}). Each form is parsed into a
// TaskClause; resolveTask then checks its names (the one path both forms share) and makes the
// TaskSpec.
#include <algorithm>
#include <cctype>
#include <cmath>

#include "app/did_you_mean.hpp"
#include "app/task_script_compiler.hpp"

namespace intent::app::script {

void Compiler::checkActedOn(const TaskSpec& task, const YAML::Node& node, size_t offset) const {
  const NameInfo& object =
      lookUp(task.object, {NameKind::kObject}, "the object to act on", node, offset);
  const ObjectSpec& spec = shot_.objects.at(object.index);
  if (spec.grasps.empty() && !spec.grasps_auto)
    failAt(node, offset,
           "object '" + task.object + "' has no grasp set: give it 'grasps: FILE' (line " +
               std::to_string(spec.where.line) + ")");
  if (spec.grasps_auto)
    if (const std::string problem = autoGraspProblem(); !problem.empty())
      failAt(node, offset,
             "object '" + task.object + "' has no grasp file (line " +
                 std::to_string(spec.where.line) + "), and none can be generated: " + problem +
                 "; give it 'grasps: NAME.grasps.yaml'");
}

void Compiler::noteGeneratedGrasps() {
  for (const ObjectSpec& object : shot_.objects) {
    if (!object.grasps_unstated) continue;  // a file, or an explicit `grasps: auto`
    const bool acted_on = std::any_of(shot_.tasks.begin(), shot_.tasks.end(),
                                      [&](const TaskSpec& t) { return t.object == object.name; });
    if (acted_on)
      shot_.notes.push_back(
          {object.where, "object '" + object.name +
                             "' has no 'grasps': its grasp set is generated for this scene's "
                             "hands and grippers, as 'grasps: auto' (cached: docs/grasp-sets.md)"});
  }
}

namespace {

// A token of a task sentence, with its offset in the sentence.
struct Token {
  std::string text;
  size_t offset = 0;
};

const char* const kSentenceHelp =
    "tasks are: put X on SITE, move X to SITE|[x, y, z], give X to ACTOR, pick up X, "
    "place X on SURFACE [at [x, y]] [yaw DEG], hold X";

// Splits a sentence into words; a bracketed list "[0.4, 0.1]" is one token.
std::vector<Token> tokenize(const std::string& text, const ScriptReader& compiler,
                            const YAML::Node& node, size_t base) {
  std::vector<Token> tokens;
  size_t i = 0;
  while (i < text.size()) {
    if (std::isspace(static_cast<unsigned char>(text[i]))) {
      ++i;
      continue;
    }
    const size_t start = i;
    if (text[i] == '[') {
      const size_t close = text.find(']', i);
      if (close == std::string::npos) compiler.failAt(node, base + i, "unclosed '[' in the task");
      i = close + 1;
    } else {
      while (i < text.size() && !std::isspace(static_cast<unsigned char>(text[i])) &&
             text[i] != '[')
        ++i;
    }
    tokens.push_back({text.substr(start, i - start), start});
  }
  return tokens;
}

// Parses "[a, b, ...]" (a sentence token) into `count` lengths [m].
std::vector<double> parseLengthList(const Token& token, size_t count, Quantity q,
                                    const ScriptReader& compiler, const YAML::Node& node, size_t base,
                                    const std::string& what) {
  const std::string& t = token.text;
  if (t.size() < 2 || t.front() != '[' || t.back() != ']')
    compiler.failAt(node, base + token.offset,
                    what + " must be a list like [" + std::string(count == 2 ? "x, y" : "x, y, z") +
                        "], got '" + t + "'");
  std::vector<double> values;
  size_t start = 1;
  while (start <= t.size() - 1) {
    size_t comma = t.find(',', start);
    if (comma == std::string::npos) comma = t.size() - 1;
    const std::string item = t.substr(start, comma - start);
    std::string error;
    const auto value = parseQuantity(item, q, error);
    const size_t item_offset =
        base + token.offset + start +
        (item.find_first_not_of(' ') == std::string::npos ? 0 : item.find_first_not_of(' '));
    if (!value) compiler.failAt(node, item_offset, what + ": " + error);
    const double bound = q == Quantity::kLength ? kMaxSceneExtentM : kMaxAngleRad + 1e-9;
    if (std::abs(*value) > bound)
      compiler.failAt(node, item_offset,
                      what + ": " + trim(item) + " is out of range (" +
                          (q == Quantity::kLength ? "lengths are in metres, at most 100 m"
                                                  : "angles are in degrees, at most 360") +
                          ")");
    values.push_back(*value);
    start = comma + 1;
    if (comma == t.size() - 1) break;
  }
  if (values.size() != count)
    compiler.failAt(node, base + token.offset,
                    what + " must be " + std::to_string(count) + " numbers, got " +
                        std::to_string(values.size()));
  return values;
}

}  // namespace

TaskClause Compiler::parseSentence(const YAML::Node& node) const {
  const std::string& text = node.Scalar();
  // Column offsets are exact for plain and single-line quoted scalars.
  const size_t base = node.Tag() == "!" && text.find('\n') == std::string::npos ? 1 : 0;
  std::vector<Token> all = tokenize(text, *this, node, base);
  if (all.empty()) fail(node, "empty task; " + std::string(kSentenceHelp));
  // Articles are allowed and ignored: "put the glasses on the head".
  std::vector<Token> words;
  for (const Token& t : all) {
    const std::string lowered = lowerCase(t.text);
    if (lowered != "the" && lowered != "a" && lowered != "an") words.push_back(t);
  }
  if (words.empty()) fail(node, "empty task; " + std::string(kSentenceHelp));
  auto word = [&](size_t i) { return i < words.size() ? lowerCase(words[i].text) : std::string(); };
  auto offsetOf = [&](size_t i) {
    return base + (i < words.size() ? words[i].offset : text.size());
  };
  auto expect = [&](size_t i, const std::string& keyword, const std::string& after) {
    if (word(i) != keyword)
      failAt(
          node, offsetOf(i),
          "expected '" + keyword + "' after '" + after + "'" +
              (i < words.size() ? ", got '" + words[i].text + "'" : std::string(", got the end")) +
              "; " + kSentenceHelp);
  };
  auto nameAt = [&](size_t i, const std::string& role) -> std::string {
    if (i >= words.size()) failAt(node, offsetOf(i), "the task ends before " + role);
    return words[i].text;
  };
  auto noMore = [&](size_t i) {
    if (i < words.size())
      failAt(node, offsetOf(i), "unexpected '" + words[i].text + "' at the end of the task");
  };

  auto wordAt = [&](size_t i, const std::string& role) {
    return TaskWord{nameAt(i, role), node, offsetOf(i)};
  };

  TaskClause task;
  task.node = node;
  const std::string verb = word(0);
  size_t next = 0;
  if (verb == "put") {
    task.verb = TaskVerb::kPut;
    task.object = wordAt(1, "the object");
    expect(2, "on", "put " + task.object.text);
    task.target = wordAt(3, "the site");
    next = 4;
  } else if (verb == "move") {
    task.verb = TaskVerb::kMove;
    task.object = wordAt(1, "the object");
    expect(2, "to", "move " + task.object.text);
    if (3 < words.size() && words[3].text.front() == '[') {
      const auto p =
          parseLengthList(words[3], 3, Quantity::kLength, *this, node, base, "the goal position");
      GoalPose goal;
      goal.position_m = {p[0], p[1], p[2]};
      next = 4;
      if (word(4) == "rpy") {
        if (5 >= words.size())
          failAt(node, offsetOf(5), "'rpy' needs [roll, pitch, yaw] in degrees");
        const auto r =
            parseLengthList(words[5], 3, Quantity::kAngle, *this, node, base, "the goal rpy");
        goal.rotation = rotationFromRpy(r[0], r[1], r[2]);
        next = 6;
      }
      task.goal = goal;
    } else {
      task.target = wordAt(3, "the goal (a site or [x, y, z])");
      next = 4;
    }
  } else if (verb == "give") {
    task.verb = TaskVerb::kGive;
    task.object = wordAt(1, "the object");
    expect(2, "to", "give " + task.object.text);
    task.target = wordAt(3, "the actor");
    next = 4;
  } else if (verb == "pick") {
    task.verb = TaskVerb::kPickUp;
    expect(1, "up", "pick");
    task.object = wordAt(2, "the object");
    next = 3;
  } else if (verb == "place") {
    task.verb = TaskVerb::kPlace;
    task.object = wordAt(1, "the object");
    expect(2, "on", "place " + task.object.text);
    task.target = wordAt(3, "the surface");
    next = 4;
    if (word(next) == "at") {
      if (next + 1 >= words.size()) failAt(node, offsetOf(next + 1), "'at' needs [x, y] in metres");
      const auto xy =
          parseLengthList(words[next + 1], 2, Quantity::kLength, *this, node, base, "'at'");
      task.at_xy_m = Eigen::Vector2d(xy[0], xy[1]);
      next += 2;
    }
    if (word(next) == "yaw") {
      if (next + 1 >= words.size())
        failAt(node, offsetOf(next + 1), "'yaw' needs an angle in degrees");
      std::string error;
      const auto yaw = parseQuantity(words[next + 1].text, Quantity::kAngle, error);
      if (!yaw) failAt(node, offsetOf(next + 1), "yaw: " + error);
      if (std::abs(*yaw) > kMaxAngleRad + 1e-9)
        failAt(node, offsetOf(next + 1),
               "yaw " + words[next + 1].text + " is outside [-360, 360] degrees");
      task.yaw_rad = *yaw;
      next += 2;
    }
  } else if (verb == "hold") {
    task.verb = TaskVerb::kHold;
    task.object = wordAt(1, "the object");
    next = 2;
  } else {
    failAt(node, offsetOf(0),
           "unknown verb '" + words[0].text + "'" +
               didYouMean(words[0].text, {"put", "move", "give", "pick", "place", "hold"}) + "; " +
               kSentenceHelp);
  }
  noMore(next);
  return task;
}

TaskClause Compiler::parseTaskMap(const YAML::Node& node) const {
  static const std::vector<std::string> verbs = {"put",     "move",  "give", "pick up",
                                                 "pick_up", "place", "hold"};
  // Find the one verb key first; it decides which other keys are allowed.
  std::string verb;
  YAML::Node verb_key;
  for (auto it = node.begin(); it != node.end(); ++it) {
    if (!it->first.IsScalar()) fail(it->first, "a key in a task must be a plain word");
    const std::string& key = it->first.Scalar();
    if (std::find(verbs.begin(), verbs.end(), key) == verbs.end()) continue;
    if (!verb.empty())
      fail(it->first, "a task has one verb; this one has '" + verb + "' and '" + key + "'");
    verb = key;
    verb_key = it->first;
  }
  if (verb.empty()) {
    // Name the first key as the likely misspelt verb.
    std::string first = node.begin() != node.end() && node.begin()->first.IsScalar()
                            ? node.begin()->first.Scalar()
                            : std::string();
    fail(node.begin() != node.end() ? node.begin()->first : node,
         "this task has no verb" +
             (first.empty() ? std::string()
                            : " ('" + first + "' is not one" + didYouMean(first, verbs) + ")") +
             "; a task map starts with put, move, give, pick up, place or hold");
  }
  std::vector<std::string> allowed = {verb};
  if (verb == "put") allowed.push_back("on");
  if (verb == "move" || verb == "give") allowed.push_back("to");
  if (verb == "place") allowed.insert(allowed.end(), {"on", "at", "yaw"});
  const std::string what = "the '" + verb + "' task";
  const Fields f(*this, node, what, allowed);

  TaskClause task;
  task.node = node;
  const YAML::Node object = f.require(verb);
  task.object = {readString(object, "the object of " + what), object, 0};
  if (verb == "put") {
    task.verb = TaskVerb::kPut;
    const YAML::Node on = f.require("on");
    task.target = TaskWord{readString(on, "'on' of " + what), on, 0};
  } else if (verb == "move") {
    task.verb = TaskVerb::kMove;
    const YAML::Node to = f.require("to");
    if (to.IsScalar()) {
      task.target = TaskWord{to.Scalar(), to, 0};
    } else if (to.IsSequence()) {
      task.goal = GoalPose{readPosition(to, "the goal position"), std::nullopt};
    } else {
      const Fields pose(*this, to, "the goal pose", {"position", "rpy", "yaw"});
      GoalPose goal;
      goal.position_m = readPosition(pose.require("position"), "the goal position");
      if (pose.has("rpy") || pose.has("yaw")) goal.rotation = readRotation(pose);
      task.goal = goal;
    }
  } else if (verb == "give") {
    task.verb = TaskVerb::kGive;
    const YAML::Node to = f.require("to");
    task.target = TaskWord{readString(to, "'to' of " + what), to, 0};
  } else if (verb == "pick up" || verb == "pick_up") {
    task.verb = TaskVerb::kPickUp;
  } else if (verb == "place") {
    task.verb = TaskVerb::kPlace;
    const YAML::Node on = f.require("on");
    task.target = TaskWord{readString(on, "'on' of " + what), on, 0};
    if (f.has("at")) {
      const auto xy = readNumbers(f.get("at"), 2, Quantity::kLength, "'at' of " + what,
                                  "[x, y] in metres on the surface");
      task.at_xy_m = Eigen::Vector2d(xy[0], xy[1]);
    }
    if (f.has("yaw")) task.yaw_rad = readAngle(f.get("yaw"), "yaw of " + what);
  } else {
    task.verb = TaskVerb::kHold;
  }
  return task;
}

std::string canonicalText(const TaskSpec& task) {
  std::string text;
  switch (task.verb) {
    case TaskVerb::kPut:
      return "put " + task.object + " on " + task.target;
    case TaskVerb::kGive:
      return "give " + task.object + " to " + task.target;
    case TaskVerb::kPickUp:
      return "pick up " + task.object;
    case TaskVerb::kHold:
      return "hold " + task.object;
    case TaskVerb::kMove:
      if (!task.goal) return "move " + task.object + " to " + task.target;
      text = "move " + task.object + " to [" + formatNumber(task.goal->position_m.x()) + ", " +
             formatNumber(task.goal->position_m.y()) + ", " +
             formatNumber(task.goal->position_m.z()) + "]";
      if (task.goal->rotation) {
        const Eigen::Vector3d ypr = task.goal->rotation->eulerAngles(2, 1, 0) / kDegree;
        text += " rpy [" + formatNumber(ypr.z()) + ", " + formatNumber(ypr.y()) + ", " +
                formatNumber(ypr.x()) + "]";
      }
      return text;
    case TaskVerb::kPlace:
      text = "place " + task.object + " on " + task.target;
      if (task.at_xy_m)
        text += " at [" + formatNumber(task.at_xy_m->x()) + ", " + formatNumber(task.at_xy_m->y()) +
                "]";
      if (task.yaw_rad) text += " yaw " + formatNumber(*task.yaw_rad / kDegree);
      return text;
  }
  return text;
}

namespace {

// What the target of each verb must be, and its role in messages: the one place where both
// forms' names are resolved.
struct TargetRule {
  std::vector<NameKind> kinds;
  const char* role;
};
TargetRule targetRule(TaskVerb verb) {
  switch (verb) {
    case TaskVerb::kPut:
      return {{NameKind::kSite, NameKind::kProp}, "where to put it"};
    case TaskVerb::kMove:
      return {{NameKind::kSite}, "the goal"};
    case TaskVerb::kGive:
      return {{NameKind::kActor}, "who to give it to"};
    case TaskVerb::kPlace:
      return {{NameKind::kProp}, "the surface"};
    case TaskVerb::kPickUp:
    case TaskVerb::kHold:
      break;
  }
  return {{}, "nothing"};
}

}  // namespace

TaskSpec Compiler::resolveTask(const TaskClause& clause) const {
  TaskSpec task;
  task.verb = clause.verb;
  task.where = locate(clause.node);
  task.object = clause.object.text;
  checkActedOn(task, clause.object.node, clause.object.offset);
  if (clause.target) {
    const TargetRule rule = targetRule(clause.verb);
    lookUp(clause.target->text, rule.kinds, rule.role, clause.target->node, clause.target->offset);
    task.target = clause.target->text;
  }
  task.goal = clause.goal;
  task.at_xy_m = clause.at_xy_m;
  task.yaw_rad = clause.yaw_rad;
  return task;
}

void Compiler::compileTask(const YAML::Node& node) {
  TaskClause clause;
  if (node.IsScalar()) {
    clause = parseSentence(node);
  } else if (node.IsMap()) {
    clause = parseTaskMap(node);
  } else {
    fail(node, "a task is a sentence ('put glasses on head') or a map ({put: glasses, on: head})");
  }
  TaskSpec task = resolveTask(clause);
  task.text = canonicalText(task);
  shot_.tasks.push_back(std::move(task));
}

}  // namespace intent::app::script
