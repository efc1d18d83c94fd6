#pragma once
// Procedural meshes: boxes, spheres, cylinders, and a two-joint skinned tube. Used for
// reference scenes (tests, benchmarks) and simple props; all Z-up, metres, smooth normals.

#include "engine/assets/model.hpp"

namespace intent::engine {

// An axis-aligned box of `size` centred on the origin (flat-shaded: 24 vertices).
Mesh makeBox(const Eigen::Vector3f& size);
// A UV sphere of `radius` with `segments` around and segments/2 from pole to pole.
Mesh makeSphere(float radius, int segments = 32);
// A capped cylinder along +Z from z = 0 to z = height.
Mesh makeCylinder(float radius, float height, int segments = 32);

// A model of one node holding each mesh (one material per mesh, linear RGB colours).
Model makeModel(std::vector<Mesh> meshes, const std::vector<Eigen::Vector3f>& colors,
                const std::string& name = "procedural");

// A skinned tube along +Z of `length` with two joints ("lower" at z = 0, "upper" at
// z = length / 2): vertices blend between the two smoothly around the middle, so rotating
// "upper" bends the tube like an elbow. Nodes: root, lower, upper.
Model makeSkinnedTube(float radius, float length, int rings = 24, int segments = 24);

}  // namespace intent::engine
