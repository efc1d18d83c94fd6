#pragma once
// The props of the paper's scenes (Koga et al. 1994, Figs. 1 and 6, and the bar-swap
// example of §3.2): table, eye glasses, chess box, long bar, mug, and the swivel chair the
// human sits on. Every object's frame: Z up, X forward, origin at the bottom centre of its
// bounding box, metres. The geometry constants are shared with the grasp-set rules.

#include <Eigen/Core>
#include <string>
#include <vector>

namespace intent::assets {

// Eye glasses: wire centre lines in the object frame (after the origin shift).
struct GlassesGeometry {
  double wire_radius_m = 0.0016;
  std::vector<std::vector<Eigen::Vector3d>> rims;     // two closed loops (left, right lens)
  std::vector<std::vector<Eigen::Vector3d>> temples;  // two open polylines, hinge to tip
  std::vector<Eigen::Vector3d> bridge;                // open polyline between the rims
  Eigen::Vector3d bridge_centre;                      // the point that sits on the nose
  Eigen::Vector3d lens_centre;                        // midway between the two lens centres
};
// The glasses, in their object frame.
GlassesGeometry glassesGeometry();

// Box-like props: half extents of the chess box (object centre at z = half height).
inline const Eigen::Vector3d kChessBoxHalf(0.225, 0.15, 0.045);
// Chess box handles: a U of tube on each end face (+X and -X) at mid height; the grip bar
// runs along Y at kChessHandleOut beyond the face, kChessHandleHalfWidth either side.
inline constexpr double kChessHandleOut = 0.03, kChessHandleHalfWidth = 0.04,
                        kChessHandleTube = 0.006;
// The long bar: along X, length and radius; grips of kBarGripLength at both ends.
inline constexpr double kBarLength = 0.80, kBarRadius = 0.015, kBarGripLength = 0.08;
// The mug: body radius/height, the handle (a half ring on +X) centre-line radius and tube radius.
inline constexpr double kMugRadius = 0.041, kMugHeight = 0.096, kMugHandleRadius = 0.026,
                        kMugHandleTube = 0.006;
// X of the mug's axis in its object frame (the handle makes the bounding box asymmetric).
inline constexpr double kMugAxisX = -(kMugHandleRadius + kMugHandleTube - 0.002) / 2;
// Table: top surface height and half extents of the top.
inline constexpr double kTableHeight = 0.72, kTableHalfX = 0.40, kTableHalfY = 0.60;
// The chair's seat surface height (the human's buttocks rest on it).
inline constexpr double kSeatHeight = 0.46;

// Generates assets/props/*.glb (table, glasses, chess_box, bar, mug, swivel_chair).
std::string generateProps(const std::string& assets_dir, std::string& report);

}  // namespace intent::assets
