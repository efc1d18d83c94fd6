// The `timing:` block of a task script (issue 11, docs/timing.md "Overriding the
// coefficients"): the human timing law's coefficients for the whole shot - Fitts' law, the
// shortest movement, the fingers' closing and opening times, staggered joints, the progress
// metric's joint weight. Every key is optional (default: docs/timing.md's value); each value is
// a plain number in the unit its name ends with, checked against a documented range.
#include <optional>
#include <string>
#include <vector>

#include "app/task_script_compiler.hpp"

namespace intent::app::script {

namespace {

// One coefficient: its key, where it goes, and the values accepted (inclusive; `lower_open`
// excludes the lower bound).
struct TimingKey {
  const char* key;
  double planner::TimingSettings::*field;
  double lower, upper;
  bool lower_open;
  const char* unit;
  const char* why;  // what the range is
};

// Ranges: Fitts' a and b cover the published 0-100 ms and 100-150 ms/bit (REFERENCE §3) with
// room for slow or deliberate movers; the rest keep a movement physically sensible (a finger
// closes in at least 20 ms, a reach lasts at most 10 s).
const TimingKey kTimingKeys[] = {
    {"fitts_intercept_s", &planner::TimingSettings::fitts_intercept_s, 0.0, 1.0, false, "s",
     "Fitts' law intercept a"},
    {"fitts_slope_s_per_bit", &planner::TimingSettings::fitts_slope_s_per_bit, 0.0, 1.0, true,
     "s/bit", "Fitts' law slope b"},
    {"default_target_width_m", &planner::TimingSettings::default_target_width_m, 0.001, 1.0,
     false, "m", "the Fitts target width W of an object of unknown size"},
    {"min_human_duration_s", &planner::TimingSettings::min_human_duration_s, 0.05, 10.0, false,
     "s", "the shortest arm movement"},
    {"finger_close_s", &planner::TimingSettings::finger_close_s, 0.02, 5.0, false, "s",
     "the time the fingers take to close on an object"},
    {"finger_open_s", &planner::TimingSettings::finger_open_s, 0.02, 5.0, false, "s",
     "the time the fingers take to open"},
    {"stagger_s", &planner::TimingSettings::stagger_s, 0.0, 1.0, false, "s",
     "the staggered joints' lag (0: off)"},
    {"joint_metric_m_per_rad", &planner::TimingSettings::joint_metric_m_per_rad, 1e-4, 1.0,
     false, "m/rad", "the progress metric's weight on joint travel"},
};

}  // namespace

void Compiler::compileTiming(const YAML::Node& node) {
  std::vector<std::string> keys;
  for (const TimingKey& k : kTimingKeys) keys.push_back(k.key);
  const Fields f(*this, node, "timing", keys);
  planner::TimingSettings& timing = shot_.timing;
  for (const TimingKey& k : kTimingKeys) {
    if (!f.has(k.key)) continue;
    const YAML::Node value = f.get(k.key);
    const std::string what = std::string("timing ") + k.key;
    if (!value.IsScalar()) fail(value, what + " must be a plain number of " + k.unit);
    std::string error;
    const std::optional<double> parsed = parseQuantity(value.Scalar(), Quantity::kPlain, error);
    if (!parsed)
      fail(value, what + ": " + error + " of " + k.unit + " (the unit is in the key's name)");
    const double v = *parsed;
    const bool below = k.lower_open ? !(v > k.lower) : !(v >= k.lower);
    if (below || !(v <= k.upper))
      fail(value, what + " is " + trim(value.Scalar()) + " " + k.unit + ", outside " +
                      (k.lower_open ? "(" : "[") + formatNumber(k.lower) + ", " +
                      formatNumber(k.upper) + "] " + k.unit + " for " + k.why);
    timing.*(k.field) = v;
  }
}

}  // namespace intent::app::script
