#include "planner/ik/soechting_flanders.hpp"

#include <cmath>

namespace intent::planner {

ArmAngles soechtingFlanders(const Eigen::Vector3d& target, SoechtingFlandersSet set) {
  constexpr double kDeg = M_PI / 180.0;
  // Spherical coordinates: R in cm, azimuth chi and elevation psi in degrees.
  const double r_cm = 100.0 * target.norm();
  const double chi = std::atan2(target.x(), target.y()) / kDeg;
  const double psi = std::atan2(target.z(), std::hypot(target.x(), target.y())) / kDeg;
  ArmAngles a;
  if (set == SoechtingFlandersSet::kPointingInTheDark) {
    a.theta = -4.0 + 1.10 * r_cm + 0.90 * psi;
    a.beta = 39.4 + 0.54 * r_cm - 1.06 * psi;
    a.eta = 13.2 + 0.86 * chi + 0.11 * psi;
    a.alpha = -10.0 + 1.08 * chi - 0.35 * psi;
  } else {
    a.theta = -6.7 + 1.09 * r_cm + 1.10 * psi;
    a.beta = 47.6 + 0.33 * r_cm - 0.95 * psi;
    a.eta = 67.7 + 1.00 * chi - 0.68 * r_cm;
    a.alpha = -11.5 + 1.27 * chi - 0.54 * psi;
  }
  a.theta *= kDeg;
  a.beta *= kDeg;
  a.eta *= kDeg;
  a.alpha *= kDeg;
  return a;
}

}  // namespace intent::planner
