#pragma once
// Task-script numbers and their units: "0.45", "45 cm", "90deg" -> SI (m, rad), the limits
// that catch a wrong unit (a 100 m scene, 360 degrees), and how numbers are printed back.

#include <Eigen/Geometry>
#include <numbers>
#include <optional>
#include <string>
#include <string_view>

namespace intent::app::script {

constexpr double kDegree = std::numbers::pi / 180.0;
constexpr double kMaxSceneExtentM = 100.0;  // |coordinate| bound: catches millimetres
constexpr double kMaxAngleRad = 360.0 * kDegree;

// The physical quantity a number stands for; decides its default and accepted units.
enum class Quantity { kLength, kAngle, kFrameRate, kPlain };

// "a length (m, cm or mm; default m)", for messages.
const char* describe(Quantity q);

// Parses "0.45", "45 cm", "90deg", "-1.2e-3 m" as `q`, in SI units (m, rad). On failure
// returns nothing and sets `error` to the message body.
std::optional<double> parseQuantity(std::string_view text, Quantity q, std::string& error);

// Roll-pitch-yaw (about fixed X, then Y, then Z, as URDF does): R = Rz(yaw) Ry(pitch) Rx(roll).
Eigen::Matrix3d rotationFromRpy(double roll, double pitch, double yaw);

// A number as messages and canonical task texts print it: 6 significant digits, never "-0".
std::string formatNumber(double value);

std::string trim(std::string_view s);
std::string lowerCase(std::string s);

}  // namespace intent::app::script
