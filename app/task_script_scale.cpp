// How big a model is: a prop's, object's or actor's `scale` (one factor, or [sx, sy, sz] for
// props) and `units` (the readable way to say the same: m, cm, mm, in, ft), on top of the
// unit the model file itself declares (Collada <unit meter>, FBX UnitScaleFactor; applied at
// import). Bad scales are errors at the value; odd sizes are warnings.
#include <cmath>
#include <sstream>

#include "app/did_you_mean.hpp"
#include "app/task_script_compiler.hpp"

namespace intent::app::script {

namespace {

constexpr double kMinScale = 1e-4, kMaxScale = 1e4;

struct NamedUnit {
  const char* name;
  double metres;
};
constexpr NamedUnit kModelUnits[] = {
    {"m", 1.0}, {"cm", 0.01}, {"mm", 0.001}, {"in", 0.0254}, {"ft", 0.3048}};

std::string formatScale(const Eigen::Vector3d& s) {
  if (s.x() == s.y() && s.y() == s.z()) return formatNumber(s.x());
  return "[" + formatNumber(s.x()) + ", " + formatNumber(s.y()) + ", " + formatNumber(s.z()) + "]";
}

}  // namespace

Eigen::Vector3d Compiler::readScale(const Fields& f, const std::string& what,
                                    const char* uniform_because) const {
  std::optional<Eigen::Vector3d> scale;
  if (f.has("scale")) {
    const YAML::Node node = f.get("scale");
    std::vector<YAML::Node> values;
    if (node.IsSequence()) {
      if (uniform_because != nullptr)
        fail(node, "scale of " + what + " must be one number: " + uniform_because);
      if (node.size() != 3)
        fail(node, "scale of " + what + " must be one number or [sx, sy, sz], got " +
                       std::to_string(node.size()) + " numbers");
      for (size_t i = 0; i < 3; ++i) values.push_back(node[i]);
    } else if (node.IsScalar()) {
      values.assign(3, node);
    } else {
      fail(node, "scale of " + what + " must be one number" +
                     (uniform_because ? std::string() : std::string(" or [sx, sy, sz]")));
    }
    Eigen::Vector3d s;
    for (int i = 0; i < 3; ++i) {
      const YAML::Node& v = values[static_cast<size_t>(i)];
      s[i] = readQuantity(v, Quantity::kPlain, "scale of " + what);
      const std::string text = trim(v.Scalar());
      if (s[i] <= 0)
        fail(v, "scale of " + what + " is " + text +
                    "; a scale is a positive factor (" + formatNumber(kMinScale) + " to " +
                    formatNumber(kMaxScale) + ")");
      if (s[i] < kMinScale || s[i] > kMaxScale)
        fail(v, "scale of " + what + " is " + text + ", outside " + formatNumber(kMinScale) +
                    " to " + formatNumber(kMaxScale) +
                    " (for a model in other units say units: m, cm, mm, in or ft)");
    }
    scale = s;
  }
  if (f.has("units")) {
    const YAML::Node node = f.get("units");
    const std::string name = readString(node, "units of " + what);
    std::vector<std::string> names;
    const NamedUnit* unit = nullptr;
    for (const NamedUnit& u : kModelUnits) {
      names.push_back(u.name);
      if (name == u.name) unit = &u;
    }
    if (unit == nullptr)
      fail(node, "unknown units '" + name + "' of " + what + didYouMean(name, names) +
                     "; a model's units are m, cm, mm, in or ft");
    const Eigen::Vector3d from_units = Eigen::Vector3d::Constant(unit->metres);
    if (scale && ((*scale - from_units).array().abs() > 1e-9 * from_units.array()).any())
      fail(f.keyNode("scale"), "scale " + formatScale(*scale) + " of " + what +
                                   " disagrees with its units: " + name + " (scale " +
                                   formatNumber(unit->metres) + "); give one of the two");
    scale = from_units;
  }
  return scale.value_or(Eigen::Vector3d::Ones());
}

std::optional<ModelFacts> Compiler::reportSize(const std::string& what,
                                              const std::filesystem::path& asset,
                                              const Eigen::Vector3d& scale,
                                              const SourceLocation& where, Eigen::Vector3d& size_m,
                                              bool acted_on_object, bool actor) {
  const auto model = cachedModel(asset, scale);
  if (!model) return std::nullopt;
  const auto facts = modelFacts(*model);
  if (!facts) return facts;
  size_m = facts->size_m;
  // An arm span (fingertip to fingertip, arms out) is about a person's height, 1.5-1.9 m; a
  // fingertip pad is about 1 cm across: objects outside that cannot be grasped by a hand.
  const double largest = size_m.maxCoeff();
  auto metres = [](double v) { return formatNumber(v) + " m"; };
  if (acted_on_object && largest > 1.8)
    shot_.warnings.push_back({where, what + " is " + metres(largest) +
                                         " across, larger than an arm span (1.8 m): check its "
                                         "scale or units"});
  if (acted_on_object && largest < 0.01)
    shot_.warnings.push_back({where, what + " is " + metres(largest) +
                                         " across, smaller than a fingertip (1 cm): check its "
                                         "scale or units"});
  if (actor && (size_m.z() < 0.5 || size_m.z() > 3.0))
    shot_.warnings.push_back({where, what + " is " + metres(size_m.z()) +
                                         " tall, outside 0.5 to 3 m for a person: check its "
                                         "scale or units"});
  return facts;
}

void Compiler::warnScaledHands() {
  // A grasp set's hand poses are made for the rig's hand as the rig file gives it: a scaled
  // human's hand is bigger or smaller about its bone, so its pads land (scale - 1) x their
  // distance from the hand bone off the poses (about 4 mm at 1.05 for a pinch). Not refused -
  // a few percent may still hold - but said (intent check -v).
  for (const ActorSpec& actor : shot_.actors) {
    if (!actor.urdf.empty() || std::abs(actor.scale - 1.0) < 1e-9) continue;
    for (const ObjectSpec& object : shot_.objects) {
      int hand_grasps = 0;
      for (const planner::Grasp& grasp : object.grasp_set.grasps)
        for (const planner::GraspEffector& e : grasp.effectors)
          if (e.effector == "left_hand" || e.effector == "right_hand") {
            ++hand_grasps;
            break;
          }
      if (hand_grasps == 0) continue;
      shot_.warnings.push_back(
          {actor.where, "actor '" + actor.name + "' is scaled by " + formatNumber(actor.scale) +
                            ", but the " + std::to_string(hand_grasps) + " hand grasps of '" +
                            object.grasps.filename().string() +
                            "' are made for its unscaled hand: their finger pads are off by " +
                            formatNumber(std::abs(actor.scale - 1.0) * 100) +
                            "% of their distance from the hand bone, so grasps may miss or press "
                            "into the object; make the grasp set for the scaled hand"});
    }
  }
}

}  // namespace intent::app::script
