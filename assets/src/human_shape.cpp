#include "assets/src/human_shape.hpp"

#include "assets/src/human_layout.hpp"

namespace intent::assets {

using namespace human_layout;

Shape bodyShape() {
  Shape s;
  auto& P = s.prims;
  const std::string skin = "skin", shirt = "shirt", trousers = "trousers", shoes = "shoes",
                    hair = "hair", eye = "eye";
  P.push_back(ellipsoid({-0.03, 0, 0.56}, {0.13, 0.165, 0.10}, "hips", trousers));
  P.push_back(ellipsoid({-0.03, 0, 0.71}, {0.115, 0.145, 0.13}, "spine", shirt, 0.05));
  P.push_back(ellipsoid({-0.03, 0, 0.87}, {0.12, 0.16, 0.14}, "chest", shirt, 0.05));
  P.push_back(ellipsoid({-0.035, 0, 0.98}, {0.11, 0.17, 0.09}, "upperChest", shirt, 0.04));
  P.push_back(cone({-0.025, 0, 1.03}, {-0.012, 0, 1.20}, 0.056, 0.05, "neck", skin, 0.03));
  P.push_back(ellipsoid({0.005, 0, 1.265}, {0.098, 0.078, 0.11}, "head", skin, 0.03));
  P.push_back(ellipsoid({0.035, 0, 1.195}, {0.06, 0.057, 0.045}, "head", skin, 0.03));
  P.push_back(ellipsoid({-0.012, 0, 1.29}, {0.10, 0.083, 0.09}, "head", hair, 0.01));
  P.push_back(cone({0.094, 0, 1.272}, {0.108, 0, 1.245}, 0.010, 0.013, "head", skin, 0.012));
  for (double y : {1.0, -1.0}) {
    const std::string s_ = y > 0 ? "left" : "right";
    auto Y = [&](Vector3d v) { return Vector3d(v.x(), y * v.y(), v.z()); };
    P.push_back(ellipsoid(Y({-0.005, 0.077, 1.262}), {0.016, 0.009, 0.028}, "head", skin, 0.006));
    // Shoulders, sleeves (the shirt ends short of the wrist; the hand mesh starts inside it).
    P.push_back(cone(Y({-0.03, 0.07, 1.03}), Y({-0.028, 0.175, 1.045}), 0.06, 0.055,
                     s_ + "Shoulder", shirt, 0.05));
    const Vector3d sh = Y(kShoulderJoint), el = Y(elbowJoint());
    P.push_back(cone(sh, el, 0.050, 0.039, s_ + "UpperArm", shirt, 0.03));
    P.push_back(cone(el, Y(wristJoint() - Vector3d(0, 0.056, 0)), 0.038, 0.032, s_ + "LowerArm",
                     shirt, 0.02));
    // Legs.
    const Vector3d hip = Y({0.02, 0.09, 0.555}), knee = Y({0.455, 0.10, 0.51}),
                   ankle = Y({0.455, 0.10, 0.095});
    P.push_back(cone(hip, knee, 0.082, 0.054, s_ + "UpperLeg", trousers, 0.05));
    P.push_back(cone(knee, ankle, 0.051, 0.036, s_ + "LowerLeg", trousers, 0.02));
    P.push_back(
        ellipsoid(Y({0.44, 0.10, 0.35}), {0.05, 0.046, 0.09}, s_ + "LowerLeg", trousers, 0.03));
    P.push_back(
        roundBox(Y({0.48, 0.10, 0.045}), {0.085, 0.046, 0.045}, 0.025, s_ + "Foot", shoes, 0.02));
    P.push_back(
        roundBox(Y({0.605, 0.10, 0.030}), {0.055, 0.045, 0.030}, 0.022, s_ + "Toes", shoes, 0.02));
  }
  // Eyes: hard union, so they stay distinct dark beads.
  for (double y : {0.032, -0.032}) {
    Prim e = ellipsoid({0.084, y, 1.288}, {0.0125, 0.0125, 0.0125}, "head", eye, 0.0);
    P.push_back(e);
  }
  return s;
}

Shape handShape(Side side) {
  const bool left = side == Side::kLeft;
  const std::string s = sideName(side);
  auto P = [&](const Vector3d& v) { return left ? v : mirror(v); };
  const Vector3d wr = wristJoint();
  Shape shape;
  shape.prims.push_back(cone(P(wr - Vector3d(0, 0.075, 0)), P(wr + Vector3d(0, 0.01, 0)), 0.026,
                             0.0235, s + "LowerArm", "skin", 0.0));
  shape.prims.push_back(roundBox(P(wr + kPalmCentre), kPalmHalf, 0.011, s + "Hand", "skin", 0.018));
  Vector3d j = wr + kThumbBase;
  const char* thumb_bones[3] = {"ThumbMetacarpal", "ThumbProximal", "ThumbDistal"};
  for (int k = 0; k < 3; ++k) {
    const Vector3d next = j + kThumbLength[k] * kThumbDir;
    shape.prims.push_back(cone(P(j), P(next), kThumbRadius[k], kThumbRadius[k + 1],
                               s + thumb_bones[k], "skin", k == 0 ? 0.014 : 0.004));
    j = next;
  }
  for (const auto& f : kFingers) {
    const Vector3d dir = fingerDir(f.splay_deg);
    Vector3d p = wr + f.knuckle;
    std::vector<Prim> chain;
    const char* segs[3] = {"Proximal", "Intermediate", "Distal"};
    for (int k = 0; k < 3; ++k) {
      const Vector3d next = p + f.length[k] * dir;
      chain.push_back(cone(P(p), P(next), f.radius[k], f.radius[k + 1],
                           s + capitalised(f.name) + segs[k], "skin", 0.003));
      p = next;
    }
    shape.fingers.push_back(chain);
  }
  shape.finger_blend = 0.008;
  return shape;
}

}  // namespace intent::assets
