#include "engine/export/bvh_writer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "tests/engine/export/synthetic_shot.hpp"

namespace intent::engine {
namespace {

using testing::SyntheticShot;

// A minimal BVH reader and forward kinematics, written from the format's definition
// (REFERENCE §8): global = parent global * T(offset) * Rz Rx Ry (degrees), root translated.
struct Bvh {
  std::vector<std::string> names;
  std::vector<int> parent;
  std::vector<Eigen::Vector3d> offset;
  std::vector<int> channels;
  std::vector<std::vector<double>> frames;
  double frame_time = 0;

  explicit Bvh(const std::string& path) {
    std::ifstream in(path);
    std::string word;
    std::vector<int> stack;
    bool end_site = false;
    while (in >> word) {
      if (word == "ROOT" || word == "JOINT") {
        std::string name;
        in >> name;
        names.push_back(name);
        parent.push_back(stack.empty() ? -1 : stack.back());
        offset.emplace_back();
        channels.push_back(0);
      } else if (word == "End") {
        in >> word;  // Site
        end_site = true;
      } else if (word == "{") {
        if (!end_site) stack.push_back(static_cast<int>(names.size()) - 1);
      } else if (word == "}") {
        if (end_site)
          end_site = false;
        else
          stack.pop_back();
      } else if (word == "OFFSET") {
        Eigen::Vector3d o;
        in >> o.x() >> o.y() >> o.z();
        if (!end_site) offset.back() = o;
      } else if (word == "CHANNELS") {
        int n;
        in >> n;
        channels.back() = n;
        for (int i = 0; i < n; ++i) in >> word;
      } else if (word == "Frames:") {
        int n;
        in >> n >> word >> word >> frame_time;  // "Frame Time:"
        int columns = 0;
        for (int c : channels) columns += c;
        frames.assign(static_cast<size_t>(n), std::vector<double>(static_cast<size_t>(columns)));
        for (auto& row : frames)
          for (double& v : row) in >> v;
      }
    }
  }
  // Y-up global positions at frame f.
  std::vector<Eigen::Vector3d> positions(int f) const {
    std::vector<Eigen::Isometry3d> global(names.size());
    size_t column = 0;
    const auto& row = frames[static_cast<size_t>(f)];
    for (size_t j = 0; j < names.size(); ++j) {
      Eigen::Isometry3d local = Eigen::Isometry3d::Identity();
      local.translation() = offset[j];
      if (channels[j] == 6) {
        local.translation() = Eigen::Vector3d(row[column], row[column + 1], row[column + 2]);
        column += 3;
      }
      const double d = M_PI / 180;
      local.linear() = (Eigen::AngleAxisd(row[column] * d, Eigen::Vector3d::UnitZ()) *
                        Eigen::AngleAxisd(row[column + 1] * d, Eigen::Vector3d::UnitX()) *
                        Eigen::AngleAxisd(row[column + 2] * d, Eigen::Vector3d::UnitY()))
                           .toRotationMatrix();
      column += 3;
      global[j] = parent[j] < 0 ? local : global[static_cast<size_t>(parent[j])] * local;
    }
    std::vector<Eigen::Vector3d> out;
    for (const auto& g : global) out.push_back(g.translation());
    return out;
  }
};

// The BVH's joints, read back and posed by the format's own rules, land where the Animation
// puts the bones (converted Y-up), at every frame.
TEST(BvhWriter, JointsLandOnTheAnimatedBones) {
  const SyntheticShot shot;
  const std::string path = ::testing::TempDir() + "/synthetic.bvh";
  writeBvh(path, shot.models, shot.instances, shot.human, shot.animation);
  const Bvh bvh(path);
  ASSERT_EQ(bvh.frames.size(), 48u);
  EXPECT_NEAR(bvh.frame_time, 1.0 / 24, 1e-8);
  EXPECT_EQ(bvh.names.front(), "Armature");
  const Model& model = shot.models[0];
  double worst = 0;
  for (int f = 0; f < 48; ++f) {
    const auto world =
        animatedNodeWorld(shot.models, shot.instances, shot.human, shot.animation, f);
    const auto got = bvh.positions(f);
    for (size_t j = 0; j < bvh.names.size(); ++j) {
      const Eigen::Vector3f z =
          world[static_cast<size_t>(*model.findNode(bvh.names[j]))].translation();
      const Eigen::Vector3d want(z.x(), z.z(), -z.y());
      worst = std::max(worst, (want - got[j]).norm());
    }
  }
  EXPECT_LT(worst, 1e-4);  // the file's 6 decimals (1 um, 1e-6 degree) and float maths
}

TEST(BvhWriter, RefusesAModelWithoutSkeleton) {
  const SyntheticShot shot;
  EXPECT_THROW(writeBvh(::testing::TempDir() + "/x.bvh", shot.models, shot.instances, shot.table,
                        shot.animation),
               std::invalid_argument);
}

}  // namespace
}  // namespace intent::engine
