#pragma once
// The Soechting-Flanders sensorimotor transformation (J. Neurophysiol. 62, 1989), Koga
// et al. §4.1 Eq. 2: arm posture as a linear map of the target's spherical coordinates
// relative to the shoulder. Coefficients and conventions: REFERENCE §1.

#include <Eigen/Core>

#include "planner/kinematics/human_arm.hpp"

namespace intent::planner {

// Which published coefficient set.
enum class SoechtingFlandersSet {
  kPointingInTheDark,  // the paper's Eq. 2 (default)
  kAccuratePointing,   // the second published set
};

// theta, eta, beta, alpha [rad] for a wrist target [m] in the right-arm shoulder frame
// (x outward, y forward, z up). Callers mirror left-arm targets (x -> -x) first.
ArmAngles soechtingFlanders(const Eigen::Vector3d& target_in_shoulder_m,
                            SoechtingFlandersSet set = SoechtingFlandersSet::kPointingInTheDark);

}  // namespace intent::planner
