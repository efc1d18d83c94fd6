#include "assets/src/props.hpp"

#include <cmath>
#include <numbers>

#include "assets/src/mesh.hpp"
#include "assets/src/scene_writer.hpp"

namespace intent::assets {
namespace {

using Eigen::Isometry3d;
using Eigen::Vector2d;
using Eigen::Vector3d;
constexpr double kPi = std::numbers::pi;

// Rotation taking +Z to +X (for things built along Z that should lie along X).
Eigen::Matrix3d zToX() {
  return Eigen::AngleAxisd(kPi / 2, Vector3d::UnitY()).toRotationMatrix();
}

// A closed lathe surface: `profile` (radius, z) from the axis bottom round to the axis top.
Mesh makeLathe(const std::vector<Vector2d>& profile, int segments, const std::string& material) {
  Mesh m;
  m.material = material;
  for (std::size_t e = 0; e + 1 < profile.size(); ++e) {
    const Vector2d a = profile[e], b = profile[e + 1];
    const Vector2d d = b - a;
    const Vector2d n2 = Vector2d(d.y(), -d.x()).normalized();  // outward for this winding
    const auto base = static_cast<std::uint32_t>(m.positions.size());
    for (int s = 0; s < segments; ++s) {
      const double th = 2 * kPi * s / segments;
      const Vector3d radial(std::cos(th), std::sin(th), 0);
      const Vector3d n = (n2.x() * radial + n2.y() * Vector3d::UnitZ()).normalized();
      m.positions.push_back(a.x() * radial + a.y() * Vector3d::UnitZ());
      m.normals.push_back(n);
      m.positions.push_back(b.x() * radial + b.y() * Vector3d::UnitZ());
      m.normals.push_back(n);
    }
    const auto S = static_cast<std::uint32_t>(segments);
    for (std::uint32_t s = 0; s < S; ++s) {
      const std::uint32_t t = (s + 1) % S;
      const std::uint32_t a0 = base + 2 * s, b0 = base + 2 * s + 1, a1 = base + 2 * t,
                          b1 = base + 2 * t + 1;
      if (a.x() > 1e-9) m.triangles.push_back({a0, a1, b1});
      if (b.x() > 1e-9) m.triangles.push_back({a0, b1, b0});
    }
  }
  return m;
}

// Writes a single-node prop.
std::string writeProp(const std::string& path, const std::string& name, std::vector<Mesh> meshes,
                      std::vector<Material> materials, std::string& report) {
  SceneSpec scene;
  scene.materials = std::move(materials);
  scene.nodes.push_back({name, -1, Vector3d::Zero(), Eigen::Quaterniond::Identity(), {}});
  std::size_t tris = 0;
  for (std::size_t i = 0; i < meshes.size(); ++i) {
    scene.nodes[0].meshes.push_back(static_cast<int>(i));
    tris += meshes[i].triangles.size();
  }
  scene.meshes = std::move(meshes);
  const auto [lo, hi] = bounds(scene.meshes);
  report += name + ".glb: " + std::to_string(tris) + " triangles, size " +
            std::to_string(hi.x() - lo.x()).substr(0, 5) + " x " +
            std::to_string(hi.y() - lo.y()).substr(0, 5) + " x " +
            std::to_string(hi.z() - lo.z()).substr(0, 5) + " m\n";
  return writeGlb(scene, path);
}

// Superellipse outline of a lens (half width a, half height b), counter-clockwise.
std::vector<Vector2d> lensOutline(double a, double b, int n) {
  std::vector<Vector2d> out;
  for (int i = 0; i < n; ++i) {
    const double t = 2 * kPi * i / n, c = std::cos(t), s = std::sin(t);
    const double e = 2.0 / 2.6;
    out.emplace_back(a * std::copysign(std::pow(std::abs(c), e), c),
                     b * std::copysign(std::pow(std::abs(s), e), s));
  }
  return out;
}

constexpr double kLensHalfW = 0.026, kLensHalfH = 0.0195, kLensCentreY = 0.033;

GlassesGeometry glassesBeforeShift() {
  GlassesGeometry g;
  const double r = g.wire_radius_m, zc = kLensHalfH + r;
  for (double side : {1.0, -1.0}) {
    std::vector<Vector3d> rim;
    for (const Vector2d& p : lensOutline(kLensHalfW, kLensHalfH, 48))
      rim.emplace_back(0.0, side * kLensCentreY + p.x(), zc + p.y());
    g.rims.push_back(rim);
    // Temple: from the hinge at the outer top of the rim, back, then down to the table.
    std::vector<Vector3d> temple;
    const double y0 = side * (kLensCentreY + kLensHalfW + 0.002),
                 y1 = side * (kLensCentreY + kLensHalfW + 0.029);
    const double zt = zc + 0.011;
    for (int i = 0; i <= 10; ++i) {
      const double t = i / 10.0;
      temple.emplace_back(-0.004 - 0.110 * t, y0 + (y1 - y0) * t, zt);
    }
    for (int i = 1; i <= 5; ++i) {
      const double a = (kPi / 2) * i / 5.0;  // quarter arc down to z = r
      temple.emplace_back(-0.114 - (zt - r) * 0.6 * std::sin(a), y1, r + (zt - r) * std::cos(a));
    }
    g.temples.push_back(temple);
  }
  // Bridge: an arch between the inner rim edges.
  const double yi = kLensCentreY - kLensHalfW + 0.001;
  for (int i = 0; i <= 8; ++i) {
    const double t = i / 8.0, y = -yi + 2 * yi * t;
    g.bridge.emplace_back(0.001, y, zc + 0.004 + 0.007 * std::sin(kPi * t));
  }
  g.bridge_centre = g.bridge[4];
  g.lens_centre = Vector3d(0, 0, zc);
  return g;
}

// Bounding-box shift that puts the glasses' origin at their bottom centre.
Vector3d glassesShift(const GlassesGeometry& g) {
  Vector3d lo = Vector3d::Constant(1e9), hi = Vector3d::Constant(-1e9);
  auto add = [&](const std::vector<Vector3d>& line) {
    for (const auto& p : line) {
      lo = lo.cwiseMin(p - Vector3d::Constant(g.wire_radius_m));
      hi = hi.cwiseMax(p + Vector3d::Constant(g.wire_radius_m));
    }
  };
  for (const auto& l : g.rims) add(l);
  for (const auto& l : g.temples) add(l);
  add(g.bridge);
  return Vector3d(-(lo.x() + hi.x()) / 2, -(lo.y() + hi.y()) / 2, -lo.z());
}

}  // namespace

GlassesGeometry glassesGeometry() {
  GlassesGeometry g = glassesBeforeShift();
  const Vector3d s = glassesShift(g);
  for (auto& l : g.rims)
    for (auto& p : l) p += s;
  for (auto& l : g.temples)
    for (auto& p : l) p += s;
  for (auto& p : g.bridge) p += s;
  g.bridge_centre += s;
  g.lens_centre += s;
  return g;
}

std::string generateProps(const std::string& dir, std::string& report) {
  const std::string props = dir + "/props/";
  std::filesystem::create_directories(props);
  const Material wood{"wood", {0.45, 0.28, 0.14, 1}, 0.0, 0.55};
  const Material metal{"metal", {0.55, 0.56, 0.58, 1}, 1.0, 0.35};

  // Table: a top on four legs; origin on the floor at the centre.
  {
    std::vector<Mesh> m;
    const double t = 0.04;
    m.push_back(transformed(makeBox({kTableHalfX, kTableHalfY, t / 2}, "wood"),
                            at({0, 0, kTableHeight - t / 2})));
    Mesh legs;
    legs.material = "metal";
    for (double sx : {1.0, -1.0})
      for (double sy : {1.0, -1.0}) {
        const double h = kTableHeight - t;
        append(legs,
               transformed(makeBox({0.025, 0.025, h / 2}, "metal"),
                           at({sx * (kTableHalfX - 0.06), sy * (kTableHalfY - 0.06), h / 2})));
      }
    m.push_back(legs);
    if (auto e = writeProp(props + "table.glb", "table", m, {wood, metal}, report); !e.empty())
      return e;
  }

  // Glasses: wire rims, bridge, temples, hinges and two clear lenses.
  {
    const GlassesGeometry g = glassesGeometry();
    Mesh frame;
    frame.material = "frame";
    for (const auto& rim : g.rims) append(frame, makeTube(rim, g.wire_radius_m, 8, true, "frame"));
    for (const auto& t : g.temples) append(frame, makeTube(t, g.wire_radius_m, 8, false, "frame"));
    append(frame, makeTube(g.bridge, g.wire_radius_m, 8, false, "frame"));
    for (const auto& t : g.temples)
      append(frame, transformed(makeBox({0.004, 0.003, 0.0025}, "frame"),
                                at(t.front() + Vector3d(0.001, 0, 0))));
    Mesh lenses;
    lenses.material = "lens";
    Eigen::Matrix3d r;  // outline (u, v) -> (y, z); extrusion -> x
    r << 0, 0, 1, 1, 0, 0, 0, 1, 0;
    for (const auto& rim : g.rims) {
      Vector3d c = Vector3d::Zero();
      for (const auto& p : rim) c += p;
      c /= static_cast<double>(rim.size());
      append(lenses,
             transformed(makePrism(lensOutline(kLensHalfW - 0.0005, kLensHalfH - 0.0005, 48),
                                   -0.0008, 0.0008, "lens"),
                         at(c, r)));
    }
    const Material frame_mat{"frame", {0.05, 0.05, 0.06, 1}, 0.3, 0.3};
    const Material lens_mat{"lens", {0.75, 0.85, 0.95, 0.3}, 0.0, 0.05};
    if (auto e = writeProp(props + "glasses.glb", "glasses", {frame, lenses}, {frame_mat, lens_mat},
                           report);
        !e.empty())
      return e;
  }

  // Chess box: a wooden box with an 8 x 8 board inlaid in the lid.
  {
    const Vector3d h = kChessBoxHalf;
    Mesh body = transformed(makeBox(h, "wood"), at({0, 0, h.z()}));
    Mesh light, dark;
    light.material = "light_square";
    dark.material = "dark_square";
    const double sq = 0.034, inlay = 0.001;
    for (int i = 0; i < 8; ++i)
      for (int j = 0; j < 8; ++j) {
        const Vector3d c((i - 3.5) * sq, (j - 3.5) * sq, 2 * h.z() + inlay / 2 - 0.0005);
        append((i + j) % 2 ? light : dark,
               transformed(makeBox({sq / 2, sq / 2, inlay / 2}, "x"), at(c)));
      }
    Mesh handles;
    handles.material = "metal";
    for (double sx : {1.0, -1.0}) {
      std::vector<Vector3d> u;
      const double x0 = sx * (h.x() - 0.004), x1 = sx * (h.x() + kChessHandleOut);
      const double w = kChessHandleHalfWidth, zc = h.z();
      for (int i = 0; i <= 4; ++i) u.emplace_back(x0 + (x1 - x0) * i / 4.0, -w, zc);
      for (int i = 1; i <= 8; ++i) u.emplace_back(x1, -w + 2 * w * i / 8.0, zc);
      for (int i = 1; i <= 4; ++i) u.emplace_back(x1 + (x0 - x1) * i / 4.0, w, zc);
      append(handles, makeTube(u, kChessHandleTube, 10, false, "metal"));
    }
    const Material ls{"light_square", {0.85, 0.75, 0.55, 1}, 0.0, 0.5};
    const Material ds{"dark_square", {0.25, 0.13, 0.06, 1}, 0.0, 0.5};
    if (auto e = writeProp(props + "chess_box.glb", "chess_box", {body, light, dark, handles},
                           {wood, ls, ds, metal}, report);
        !e.empty())
      return e;
  }

  // Bar: a metal rod with a red grip at +X and a blue grip at -X (so a swap is visible).
  {
    const double core = kBarLength - 2 * kBarGripLength;
    const Isometry3d lay = at({-core / 2, 0, kBarRadius}, zToX());
    Mesh rod = transformed(makeCylinder(kBarRadius * 0.9, core, 24, "metal"), lay);
    Mesh red = transformed(makeCylinder(kBarRadius, kBarGripLength, 24, "grip_red"),
                           at({core / 2, 0, kBarRadius}, zToX()));
    Mesh blue = transformed(makeCylinder(kBarRadius, kBarGripLength, 24, "grip_blue"),
                            at({-kBarLength / 2, 0, kBarRadius}, zToX()));
    const Material rm{"grip_red", {0.75, 0.08, 0.06, 1}, 0.0, 0.6};
    const Material bm{"grip_blue", {0.08, 0.2, 0.75, 1}, 0.0, 0.6};
    if (auto e = writeProp(props + "bar.glb", "bar", {rod, red, blue}, {metal, rm, bm}, report);
        !e.empty())
      return e;
  }

  // Mug: a lathed cup with a half-ring handle on +X.
  {
    const double w = 0.004, b = 0.006;
    Mesh cup = makeLathe({{0, 0},
                          {kMugRadius, 0},
                          {kMugRadius, kMugHeight},
                          {kMugRadius - w, kMugHeight},
                          {kMugRadius - w, b},
                          {0, b}},
                         40, "ceramic");
    std::vector<Vector3d> arc;
    const Vector3d c(kMugRadius - 0.002, 0, kMugHeight / 2);
    for (int i = 0; i <= 16; ++i) {
      const double a = -kPi / 2 + kPi * i / 16.0;
      arc.push_back(c +
                    Vector3d(kMugHandleRadius * std::cos(a), 0, kMugHandleRadius * std::sin(a)));
    }
    append(cup, makeTube(arc, kMugHandleTube, 10, false, "ceramic"));
    // Shift so the bounding box is centred in X (the handle makes it asymmetric).
    cup = transformed(cup, at({kMugAxisX, 0, 0}));
    const Material cm{"ceramic", {0.92, 0.9, 0.85, 1}, 0.0, 0.3};
    if (auto e = writeProp(props + "mug.glb", "mug", {cup}, {cm}, report); !e.empty()) return e;
  }

  // Swivel chair: a static five-star base and a "swivel" node (seat, back) that turns
  // about the vertical axis through the origin.
  {
    SceneSpec scene;
    const Material fabric{"fabric", {0.12, 0.12, 0.13, 1}, 0.0, 0.9};
    const Material plastic{"plastic", {0.05, 0.05, 0.05, 1}, 0.0, 0.4};
    scene.materials = {fabric, plastic, metal};
    Mesh base;
    base.material = "plastic";
    for (int i = 0; i < 5; ++i) {
      const double a = 2 * kPi * i / 5 + kPi / 5;
      const Eigen::Matrix3d r = Eigen::AngleAxisd(a, Vector3d::UnitZ()).toRotationMatrix();
      append(base, transformed(makeBox({0.15, 0.02, 0.015}, "plastic"),
                               at(r * Vector3d(0.16, 0, 0.075), r)));
      append(base,
             transformed(makeSphere(0.028, 12, 8, "plastic"), at(r * Vector3d(0.30, 0, 0.028))));
    }
    Mesh column = transformed(makeCylinder(0.03, 0.20, 20, "metal"), at({0, 0, 0.06}));
    Mesh seat_column = transformed(makeCylinder(0.022, 0.16, 20, "metal"), at({0, 0, 0.24}));
    Mesh seat =
        transformed(makeBox({0.23, 0.23, 0.03}, "fabric"), at({-0.02, 0, kSeatHeight - 0.03}));
    append(seat, transformed(makeBox({0.02, 0.20, 0.18}, "fabric"), at({-0.215, 0, 0.80})));
    Mesh back_post = transformed(makeBox({0.012, 0.03, 0.18}, "metal"), at({-0.24, 0, 0.58}));
    append(back_post, transformed(makeBox({0.10, 0.03, 0.012}, "metal"), at({-0.15, 0, 0.41})));
    append(seat_column, back_post);
    scene.meshes = {base, column, seat, seat_column};
    scene.nodes.push_back(
        {"swivel_chair", -1, Vector3d::Zero(), Eigen::Quaterniond::Identity(), {}});
    scene.nodes.push_back({"base", 0, Vector3d::Zero(), Eigen::Quaterniond::Identity(), {0, 1}});
    scene.nodes.push_back({"swivel", 0, Vector3d::Zero(), Eigen::Quaterniond::Identity(), {2, 3}});
    std::size_t tris = 0;
    for (const auto& m : scene.meshes) tris += m.triangles.size();
    report += "swivel_chair.glb: " + std::to_string(tris) + " triangles, nodes base + swivel\n";
    if (auto e = writeGlb(scene, props + "swivel_chair.glb"); !e.empty()) return e;
  }
  return {};
}

}  // namespace intent::assets
