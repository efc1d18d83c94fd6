#pragma once
// Small helpers for writing generated YAML text with fixed, reproducible number formats.

#include <Eigen/Geometry>
#include <string>

namespace intent::assets {

// A number with up to `digits` decimals, trailing zeros trimmed ("0.125", "-1", "0").
std::string num(double value, int digits = 6);
// "[x, y, z]" with num().
std::string vec(const Eigen::Vector3d& v, int digits = 6);
// "[w, x, y, z]" of a unit quaternion (normalised, sign fixed so w >= 0), 9 decimals.
std::string quatWxyz(const Eigen::Quaterniond& q);
// Writes `text` to `path` (creating parent folders). Returns an empty string or the error.
std::string writeText(const std::string& path, const std::string& text);

}  // namespace intent::assets
