#pragma once
// Motion validation that proves a segment collision-free (REFERENCE §5; FCL's continuous
// collision is not used: it misses head-on mesh-mesh contacts, fcl#120/#555). A segment a -> b is
// valid only when every piece of it is proven, in one of two ways:
// - sampled: consecutive checked samples are so close that no point of any moving body moves
//   more than `resolution_m` (at most 1 mm) between them;
// - conservative advancement (`use_clearance`): from each end, a step is certified free when the
//   certified displacement bound of the step is below the clearance measured where it starts;
//   near contact, where the clearance falls under the resolution, steps of one resolution are
//   taken and checked, down to the contact. The two fronts meet when the bound of the gap between
//   them is below the sum of their clearances.
// No piece is ever accepted unchecked. Allowed contacts (world_state.hpp) are excluded from the
// clearance, so a segment whose allowed-contact bodies move relative to each other (an object
// lowered onto its support) is sampled at the resolution in both modes.

#include <Eigen/Core>

#include "planner/collision/configuration_space.hpp"

namespace intent::planner {

// Parameters of motion validation.
struct MotionValidatorSettings {
  double resolution_m = 0.001;  // max displacement (m) of any body point between samples (<= 1 mm)
  bool use_clearance = false;   // conservative advancement by distance queries
};

// Validates straight segments of a ConfigurationSpace. Ownership: borrows the space.
// Threading: const; callers pass their own CollisionContext.
class MotionValidator {
 public:
  // Largest resolution a validator accepts (m).
  static constexpr double kMaxResolutionM = 0.001;
  // Throws std::invalid_argument unless 0 < resolution_m <= kMaxResolutionM.
  explicit MotionValidator(const ConfigurationSpace& space, MotionValidatorSettings settings = {});

  // True when b, and every point of the segment from a (assumed valid) to b, is proven valid.
  bool checkMotion(CollisionContext& context, const Eigen::VectorXd& a,
                   const Eigen::VectorXd& b) const;
  // The space validated.
  const ConfigurationSpace& space() const { return space_; }
  // The settings in force.
  const MotionValidatorSettings& settings() const { return settings_; }

 private:
  bool checkSampled(CollisionContext& context, const Eigen::VectorXd& a,
                    const Eigen::VectorXd& b) const;
  bool checkAdvancing(CollisionContext& context, const Eigen::VectorXd& a,
                      const Eigen::VectorXd& b) const;
  // True when an allowed contact of the state at q has bodies moving relative to each other.
  bool allowedContactsMove(CollisionContext& context, const Eigen::VectorXd& q) const;

  const ConfigurationSpace& space_;
  MotionValidatorSettings settings_;
};

}  // namespace intent::planner
