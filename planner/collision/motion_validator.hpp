#pragma once
// Discrete motion validation with a certified bound (REFERENCE §5; FCL's continuous collision is
// not used: it misses head-on mesh-mesh contacts, fcl#120/#555). A segment a -> b is subdivided
// until no point of any moving body moves more than `resolution_m` between checked samples, or,
// in clearance mode, until the displacement bound of every piece is below the clearance measured
// at its ends, which certifies the whole piece collision-free.

#include <Eigen/Core>

#include "planner/collision/configuration_space.hpp"

namespace intent::planner {

// Parameters of motion validation.
struct MotionValidatorSettings {
  double resolution_m = 0.005;  // max displacement (m) of any body point between samples (<= 5 mm)
  bool use_clearance = false;   // certify pieces by distance queries instead of sampling only
};

// Validates straight segments of a ConfigurationSpace. Ownership: borrows the space.
// Threading: const; callers pass their own CollisionContext.
class MotionValidator {
 public:
  // Throws std::invalid_argument unless 0 < resolution_m <= 0.005.
  explicit MotionValidator(const ConfigurationSpace& space, MotionValidatorSettings settings = {});

  // True when b and every sample of the segment from a (assumed valid) to b are valid.
  bool checkMotion(CollisionContext& context, const Eigen::VectorXd& a,
                   const Eigen::VectorXd& b) const;
  // The space validated.
  const ConfigurationSpace& space() const { return space_; }
  // The settings in force.
  const MotionValidatorSettings& settings() const { return settings_; }

 private:
  bool checkSampled(CollisionContext& context, const Eigen::VectorXd& a,
                    const Eigen::VectorXd& b) const;
  bool checkCertified(CollisionContext& context, const Eigen::VectorXd& a, double clearance_a,
                      const Eigen::VectorXd& b, double clearance_b, int depth) const;

  const ConfigurationSpace& space_;
  MotionValidatorSettings settings_;
};

}  // namespace intent::planner
