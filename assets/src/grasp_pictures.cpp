#include "assets/src/grasp_pictures.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <limits>
#include <set>

#include "assets/src/effectors.hpp"
#include "assets/src/grasps.hpp"
#include "assets/src/skeleton.hpp"

namespace intent::assets {
namespace {

using Eigen::Isometry3d;
using Eigen::Matrix3d;
using Eigen::Vector3d;

struct Tri {
  std::array<Vector3d, 3> p;
  Vector3d colour;
};

// ---- PNG (stored deflate blocks: no compression library needed) ----
std::uint32_t crc32(const std::uint8_t* d, std::size_t n, std::uint32_t c = 0xffffffffu) {
  for (std::size_t i = 0; i < n; ++i) {
    c ^= d[i];
    for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xedb88320u & (0u - (c & 1u)));
  }
  return c;
}
void put32(std::vector<std::uint8_t>& v, std::uint32_t x) {
  for (int s = 24; s >= 0; s -= 8) v.push_back(static_cast<std::uint8_t>(x >> s));
}
void chunk(std::vector<std::uint8_t>& png, const char* type,
           const std::vector<std::uint8_t>& data) {
  put32(png, static_cast<std::uint32_t>(data.size()));
  std::vector<std::uint8_t> body(type, type + 4);
  body.insert(body.end(), data.begin(), data.end());
  png.insert(png.end(), body.begin(), body.end());
  put32(png, crc32(body.data(), body.size()) ^ 0xffffffffu);
}
std::string writePng(const std::string& path, int w, int h, const std::vector<std::uint8_t>& rgb) {
  std::vector<std::uint8_t> raw;
  for (int y = 0; y < h; ++y) {
    raw.push_back(0);
    raw.insert(raw.end(), rgb.begin() + 3 * w * y, rgb.begin() + 3 * w * (y + 1));
  }
  std::vector<std::uint8_t> z = {0x78, 0x01};
  std::uint32_t a = 1, b = 0;
  for (std::uint8_t c : raw) {
    a = (a + c) % 65521;
    b = (b + a) % 65521;
  }
  for (std::size_t i = 0; i < raw.size(); i += 65535) {
    const std::size_t n = std::min<std::size_t>(65535, raw.size() - i);
    z.push_back(i + n == raw.size() ? 1 : 0);
    z.push_back(static_cast<std::uint8_t>(n & 0xff));
    z.push_back(static_cast<std::uint8_t>(n >> 8));
    z.push_back(static_cast<std::uint8_t>(~n & 0xff));
    z.push_back(static_cast<std::uint8_t>((~n >> 8) & 0xff));
    z.insert(z.end(), raw.begin() + static_cast<long>(i), raw.begin() + static_cast<long>(i + n));
  }
  put32(z, (b << 16) | a);
  std::vector<std::uint8_t> png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  std::vector<std::uint8_t> ihdr;
  put32(ihdr, static_cast<std::uint32_t>(w));
  put32(ihdr, static_cast<std::uint32_t>(h));
  ihdr.insert(ihdr.end(), {8, 2, 0, 0, 0});
  chunk(png, "IHDR", ihdr);
  chunk(png, "IDAT", z);
  chunk(png, "IEND", {});
  std::ofstream f(path, std::ios::binary);
  f.write(reinterpret_cast<const char*>(png.data()), static_cast<std::streamsize>(png.size()));
  return f ? std::string() : "cannot write " + path;
}

// ---- Geometry to triangles ----
void addMesh(std::vector<Tri>& out, const planner::TriangleMesh& m, const Isometry3d& x,
             const Vector3d& colour) {
  for (const auto& t : m.triangles)
    out.push_back({{x * m.vertices[static_cast<std::size_t>(t[0])],
                    x * m.vertices[static_cast<std::size_t>(t[1])],
                    x * m.vertices[static_cast<std::size_t>(t[2])]},
                   colour});
}
void addCapsule(std::vector<Tri>& out, const planner::Capsule& c, const Vector3d& colour) {
  const Vector3d d = c.b - c.a;
  const double len = d.norm();
  Isometry3d x = Isometry3d::Identity();
  x.translation() = c.a;
  if (len > 1e-9)
    x.linear() = Eigen::Quaterniond::FromTwoVectors(Vector3d::UnitZ(), d / len).toRotationMatrix();
  addMesh(out, planner::makeCapsuleMesh("c", c.radius_m, len, 16), x, colour);
}

// Orthographic view along `forward`; the image frames `focus` (points) with a margin.
std::vector<std::uint8_t> render(const std::vector<Tri>& tris, const std::vector<Vector3d>& focus,
                                 const Vector3d& forward, int& w, int& h) {
  const Vector3d f = forward.normalized();
  const Vector3d up_hint = std::abs(f.z()) > 0.9 ? Vector3d::UnitY() : Vector3d::UnitZ();
  const Vector3d right = f.cross(up_hint).normalized(), up = right.cross(f);
  double x0 = 1e9, x1 = -1e9, y0 = 1e9, y1 = -1e9;
  for (const Vector3d& p : focus) {
    x0 = std::min(x0, p.dot(right));
    x1 = std::max(x1, p.dot(right));
    y0 = std::min(y0, p.dot(up));
    y1 = std::max(y1, p.dot(up));
  }
  const double margin = 0.15 * std::max(x1 - x0, y1 - y0) + 0.005;
  x0 -= margin, x1 += margin, y0 -= margin, y1 += margin;
  const double scale = 480.0 / std::max(x1 - x0, y1 - y0);
  w = static_cast<int>((x1 - x0) * scale), h = static_cast<int>((y1 - y0) * scale);
  std::vector<std::uint8_t> rgb(static_cast<std::size_t>(3 * w * h), 255);
  std::vector<double> depth(static_cast<std::size_t>(w * h), std::numeric_limits<double>::max());
  for (const Tri& t : tris) {
    std::array<Eigen::Vector2d, 3> s;
    std::array<double, 3> z;
    for (int k = 0; k < 3; ++k) {
      s[k] = {(t.p[k].dot(right) - x0) * scale, (y1 - t.p[k].dot(up)) * scale};
      z[k] = t.p[k].dot(f);
    }
    const Vector3d n = (t.p[1] - t.p[0]).cross(t.p[2] - t.p[0]);
    if (n.norm() < 1e-15) continue;
    const double shade = 0.35 + 0.65 * std::abs(n.normalized().dot(f));
    const double area =
        (s[1] - s[0]).x() * (s[2] - s[0]).y() - (s[1] - s[0]).y() * (s[2] - s[0]).x();
    if (std::abs(area) < 1e-12) continue;
    const int bx0 =
        std::max(0, static_cast<int>(std::floor(std::min({s[0].x(), s[1].x(), s[2].x()}))));
    const int bx1 =
        std::min(w - 1, static_cast<int>(std::ceil(std::max({s[0].x(), s[1].x(), s[2].x()}))));
    const int by0 =
        std::max(0, static_cast<int>(std::floor(std::min({s[0].y(), s[1].y(), s[2].y()}))));
    const int by1 =
        std::min(h - 1, static_cast<int>(std::ceil(std::max({s[0].y(), s[1].y(), s[2].y()}))));
    for (int py = by0; py <= by1; ++py)
      for (int px = bx0; px <= bx1; ++px) {
        const Eigen::Vector2d q(px + 0.5, py + 0.5);
        auto edge = [&](int i, int j) {
          return ((s[j] - s[i]).x() * (q - s[i]).y() - (s[j] - s[i]).y() * (q - s[i]).x()) / area;
        };
        const double l0 = edge(1, 2), l1 = edge(2, 0), l2 = edge(0, 1);
        if (l0 < 0 || l1 < 0 || l2 < 0) continue;
        const double d = l0 * z[0] + l1 * z[1] + l2 * z[2];
        const std::size_t i = static_cast<std::size_t>(py * w + px);
        if (d >= depth[i]) continue;
        depth[i] = d;
        for (int c = 0; c < 3; ++c)
          rgb[3 * i + static_cast<std::size_t>(c)] =
              static_cast<std::uint8_t>(std::clamp(255.0 * shade * t.colour[c], 0.0, 255.0));
      }
  }
  return rgb;
}

}  // namespace

std::string writeGraspPictures(const std::string& assets_dir, const std::string& out_dir,
                               std::string& report) {
  const Skeleton sk = makeSkeleton();
  const planner::EffectorModel left = handEffector(sk, Side::kLeft),
                               right = handEffector(sk, Side::kRight), gripper = gripperEffector();
  for (const std::string object : {"glasses", "chess_box", "bar", "mug"}) {
    const planner::TriangleMesh mesh = readPropMesh(assets_dir + "/props/" + object + ".glb");
    const std::vector<Grasp> grasps = makeGraspSet(object, assets_dir);
    std::set<std::string> done;
    for (const Grasp& g : grasps) {
      if (!done.insert(g.family).second) continue;
      std::vector<Tri> tris;
      addMesh(tris, mesh, Isometry3d::Identity(), {0.75, 0.75, 0.78});
      std::vector<Vector3d> focus;
      Vector3d forward = Vector3d::Zero();
      for (const EffectorGrasp& e : g.effectors) {
        const planner::EffectorModel& m = e.effector == "left_hand"    ? left
                                          : e.effector == "right_hand" ? right
                                                                       : gripper;
        const std::set<std::string> pads = graspPads(e);
        for (const planner::GraspBody& b :
             planner::effectorBodies(m, e.fingers, e.object_from_effector, pads)) {
          const Vector3d colour = e.effector == "gripper" ? (b.is_pad ? Vector3d(0.25, 0.3, 0.5)
                                                                      : Vector3d(0.35, 0.35, 0.4))
                                  : b.is_pad              ? Vector3d(0.8, 0.35, 0.25)
                                                          : Vector3d(0.95, 0.72, 0.58);
          for (const planner::Capsule& c : b.capsules) {
            addCapsule(tris, c, colour);
            focus.push_back(c.a);
            focus.push_back(c.b);
          }
          if (!b.mesh.triangles.empty()) {
            addMesh(tris, b.mesh, b.object_from_mesh, colour);
            for (const Vector3d& v : b.mesh.vertices) focus.push_back(b.object_from_mesh * v);
          }
        }
        // Look across the hand from its thumb side and a little from behind its back, or at
        // the gripper from the side.
        const Matrix3d r = e.object_from_effector.linear();
        forward += e.effector == "gripper" ? Vector3d(r * Vector3d(1, 0.4, 0.3))
                                           : Vector3d(r * Vector3d(1, 0, 0.6));
      }
      if (g.effectors.size() > 1) {  // several effectors: the whole object from above the front
        forward = Vector3d(-0.45, -0.6, -0.65);
        for (const Vector3d& v : mesh.vertices) focus.push_back(v);
      }
      int w = 0, h = 0;
      const auto rgb = render(tris, focus, forward, w, h);
      const std::string path = out_dir + "/" + object + "_" + g.family + ".png";
      if (auto e = writePng(path, w, h, rgb); !e.empty()) return e;
      report += path + "\n";
    }
  }
  return {};
}

}  // namespace intent::assets
