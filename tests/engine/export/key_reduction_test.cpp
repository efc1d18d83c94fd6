#include "engine/export/key_reduction.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/engine/export/synthetic_shot.hpp"

namespace intent::engine {
namespace {

using testing::SyntheticShot;

// World transforms of every node of every animated instance, rebuilt from the kept keys.
std::vector<Eigen::Affine3f> reducedWorld(const SyntheticShot& shot,
                                          const std::vector<TrackKeys>& keys, int instance,
                                          int frame) {
  Animation reduced = shot.animation;
  for (size_t t = 0; t < reduced.tracks.size(); ++t) {
    const AnimationTrack& track = shot.animation.tracks[t];
    const TransformSample fixed =
        staticTransform(shot.models, shot.instances, track.instance, track.node);
    for (int f = 0; f < reduced.frame_count; ++f)
      reduced.tracks[t].samples[static_cast<size_t>(f)] = evaluateKeys(track, keys[t], fixed, f);
  }
  std::vector<Eigen::Affine3f> out =
      animatedNodeWorld(shot.models, shot.instances, instance, reduced, frame);
  out.push_back(animatedPlacement(shot.instances, instance, reduced, frame));
  return out;
}

// Sparse keys keep every node of every instance within 0.5 mm and 0.1 degree of the baked
// animation at every frame, with far fewer keys.
TEST(KeyReduction, SparseKeysStayWithinTolerance) {
  const SyntheticShot shot(96);
  const std::vector<TrackKeys> baked =
      chooseKeys(shot.models, shot.instances, shot.animation, KeyMode::kBaked);
  const std::vector<TrackKeys> sparse =
      chooseKeys(shot.models, shot.instances, shot.animation, KeyMode::kSparse);
  EXPECT_EQ(keyCount(baked), 3 * 96 * static_cast<int>(shot.animation.tracks.size()));
  EXPECT_LT(keyCount(sparse), keyCount(baked) / 3);
  double worst_m = 0, worst_rad = 0;
  for (int instance : {shot.human, shot.robot, shot.object})
    for (int f = 0; f < 96; ++f) {
      std::vector<Eigen::Affine3f> want =
          animatedNodeWorld(shot.models, shot.instances, instance, shot.animation, f);
      want.push_back(animatedPlacement(shot.instances, instance, shot.animation, f));
      const std::vector<Eigen::Affine3f> got = reducedWorld(shot, sparse, instance, f);
      for (size_t n = 0; n < want.size(); ++n) {
        worst_m = std::max(worst_m, double((want[n].translation() - got[n].translation()).norm()));
        worst_rad = std::max(
            worst_rad,
            double(Eigen::AngleAxisf(want[n].rotation().transpose() * got[n].rotation()).angle()));
      }
    }
  EXPECT_LE(worst_m, 0.0005);
  EXPECT_LE(worst_rad, 0.1 * M_PI / 180 + 1e-6);
  EXPECT_GT(worst_m, 0.0);  // it did reduce
}

// A channel that moves linearly needs its two end keys; an unchanged channel none.
TEST(KeyReduction, LinearMotionNeedsTwoKeys) {
  SyntheticShot shot(48);
  AnimationTrack& link = shot.animation.tracks[5];  // robot/link3 placement
  ASSERT_EQ(link.instance, shot.robot);
  for (int f = 0; f < 48; ++f) {
    link.samples[static_cast<size_t>(f)] =
        SyntheticShot::sampleOf(shot.instances[1].world_from_model);
    link.samples[static_cast<size_t>(f)].translation += Eigen::Vector3f(0.01f * f, 0, 0);
  }
  const std::vector<TrackKeys> keys =
      chooseKeys(shot.models, shot.instances, shot.animation, KeyMode::kSparse);
  EXPECT_EQ(keys[5].translation, (std::vector<int>{0, 47}));
  EXPECT_TRUE(keys[5].rotation.empty());
  EXPECT_TRUE(keys[5].scale.empty());
}

}  // namespace
}  // namespace intent::engine
