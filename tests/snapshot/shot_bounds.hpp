#pragma once
// World-space bounds of one instance of a shot scene at its rest pose, for tests that check
// where and how large a model is drawn.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <string>

#include "app/shot_scene.hpp"
#include "engine/assets/model.hpp"

namespace intent::testing {

inline Eigen::AlignedBox3f worldBounds(const app::ShotScene& scene, const std::string& name) {
  const int i = scene.find(name);
  EXPECT_GE(i, 0) << name;
  const engine::ShotInstance& instance = scene.instances.at(static_cast<size_t>(i));
  const engine::Model& model = scene.models.at(static_cast<size_t>(instance.model));
  const Eigen::AlignedBox3f local = engine::modelBounds(model, engine::Pose(model).worldTransforms());
  Eigen::AlignedBox3f world;
  for (int c = 0; c < 8; ++c)
    world.extend(instance.world_from_model *
                 local.corner(static_cast<Eigen::AlignedBox3f::CornerType>(c)));
  return world;
}

}  // namespace intent::testing
