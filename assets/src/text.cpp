#include "assets/src/text.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

namespace intent::assets {

std::string num(double value, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, value);
  std::string s = buf;
  if (s.find('.') != std::string::npos) {
    while (!s.empty() && s.back() == '0') s.pop_back();
    if (!s.empty() && s.back() == '.') s.pop_back();
  }
  if (s == "-0") s = "0";
  return s;
}

std::string vec(const Eigen::Vector3d& v, int digits) {
  return "[" + num(v.x(), digits) + ", " + num(v.y(), digits) + ", " + num(v.z(), digits) + "]";
}

std::string quatWxyz(const Eigen::Quaterniond& q_in) {
  Eigen::Quaterniond q = q_in.normalized();
  if (q.w() < 0) q.coeffs() *= -1.0;
  return "[" + num(q.w(), 9) + ", " + num(q.x(), 9) + ", " + num(q.y(), 9) + ", " + num(q.z(), 9) +
         "]";
}

std::string writeText(const std::string& path, const std::string& text) {
  std::filesystem::create_directories(std::filesystem::path(path).parent_path());
  std::ofstream out(path, std::ios::binary);
  out << text;
  return out ? std::string() : "cannot write " + path;
}

}  // namespace intent::assets
