#include "app/task_script_units.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <sstream>
#include <system_error>

namespace intent::app::script {

const char* describe(Quantity q) {
  switch (q) {
    case Quantity::kLength:
      return "a length (m, cm or mm; default m)";
    case Quantity::kAngle:
      return "an angle (deg or rad; default deg)";
    case Quantity::kFrameRate:
      return "a frame rate (fps)";
    case Quantity::kPlain:
      return "a plain number";
  }
  return "a number";
}

namespace {

// Unit suffix -> (quantity, factor to SI). An empty suffix takes the quantity's default unit.
struct Unit {
  std::string_view name;
  Quantity quantity;
  double factor;
};
constexpr Unit kUnits[] = {{"m", Quantity::kLength, 1.0},     {"cm", Quantity::kLength, 0.01},
                           {"mm", Quantity::kLength, 0.001},  {"deg", Quantity::kAngle, kDegree},
                           {"°", Quantity::kAngle, kDegree},  {"rad", Quantity::kAngle, 1.0},
                           {"fps", Quantity::kFrameRate, 1.0}};

}  // namespace

std::string trim(std::string_view s) {
  const size_t begin = s.find_first_not_of(" \t\r\n");
  if (begin == std::string_view::npos) return {};
  const size_t end = s.find_last_not_of(" \t\r\n");
  return std::string(s.substr(begin, end - begin + 1));
}

std::string lowerCase(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

std::optional<double> parseQuantity(std::string_view text_in, Quantity q, std::string& error) {
  const std::string text = trim(text_in);
  const std::string lowered = lowerCase(text);
  for (const char* word :
       {".inf", "+.inf", "-.inf", ".nan", "inf", "-inf", "+inf", "nan", "infinity", "-infinity"}) {
    if (lowered == word) {
      error = "'" + text + "' is not a finite number; expected " + describe(q);
      return std::nullopt;
    }
  }
  const char* begin = text.data();
  const char* end = text.data() + text.size();
  if (begin != end && *begin == '+') ++begin;
  double value = 0.0;
  const auto [stop, ec] = std::from_chars(begin, end, value, std::chars_format::general);
  if (ec == std::errc::result_out_of_range) {
    error = "'" + text + "' is out of range; expected " + describe(q);
    return std::nullopt;
  }
  if (ec != std::errc() || text.empty()) {
    error = "expected " + std::string(describe(q)) + ", got '" + text + "'";
    return std::nullopt;
  }
  if (!std::isfinite(value)) {
    error = "'" + text + "' is not a finite number; expected " + describe(q);
    return std::nullopt;
  }
  const std::string suffix = trim(std::string_view(stop, static_cast<size_t>(end - stop)));
  if (suffix.empty()) return value * (q == Quantity::kAngle ? kDegree : 1.0);
  for (const Unit& unit : kUnits) {
    if (suffix != unit.name) continue;
    if (unit.quantity != q) {
      error = "'" + text + "' is " + describe(unit.quantity) + ", but " + describe(q) +
              " is expected here";
      return std::nullopt;
    }
    return value * unit.factor;
  }
  error = "unknown unit '" + suffix + "' in '" + text + "'; expected " + describe(q);
  return std::nullopt;
}

Eigen::Matrix3d rotationFromRpy(double roll, double pitch, double yaw) {
  return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

std::string formatNumber(double value) {
  std::ostringstream out;
  out.precision(6);
  out << (std::abs(value) < 1e-9 ? 0.0 : value);  // no "-0"
  return out.str();
}

}  // namespace intent::app::script
