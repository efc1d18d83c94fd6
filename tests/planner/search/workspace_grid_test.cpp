// WorkspaceGrid::fromWorld and the object planner's grid: the effector links holding the object
// (the contacts its state allows) are left out, so the holding hand does not block its own
// object's potential; the arm's other links and the static support stay obstacles.

#include "planner/search/workspace_grid.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "planner/search/object_rpp_planner.hpp"
#include "tests/planner/search/planning_fixtures.hpp"

namespace intent::planner {
namespace {

TEST(WorkspaceGrid, HoldingHandIsLeftOutOfItsObjectsGrid) {
  const auto scene = fixtures::makeHumanTableScene();
  const CollisionWorld& world = *scene.world;
  const Eigen::VectorXd q = scene.reach({0.30, 0.45, 0.95});
  const Eigen::Isometry3d hand = scene.arm->handPose(q);
  // Occupancy marks the cells a body's surface meets: take points on the surfaces (the centre
  // of a face of the palm box, a vertex of the forearm's capsule, the table top).
  std::vector<Eigen::Isometry3d> links;
  scene.arm->tree().forwardKinematics(q, links, world.arm(0).world_from_root);
  auto surface_point = [&](const std::string& body, int vertex) {
    const BodyId id = *world.findBody(body);
    const int k =
        static_cast<int>(std::find(world.arm(0).bodies.begin(), world.arm(0).bodies.end(), id) -
                         world.arm(0).bodies.begin());
    return Eigen::Vector3d(links[world.body(id).link] * world.arm(0).link_from_body[k] *
                           world.mesh(id).vertices[vertex]);
  };
  const Eigen::Vector3d palm_centre = hand * Eigen::Vector3d(0, 0.015, -0.09);
  const Eigen::Vector3d forearm = surface_point("forearm", 3);
  const Eigen::Vector3d table_point(0.3, 0.4, fixtures::kTableTop - 1e-4);
  WorldState held = scene.state(q);
  held.world_from_object = hand;
  held.world_from_object.translation() += hand.linear() * Eigen::Vector3d(0, 0.0395, -0.09);
  held.allowed = AllowedContacts::objectHeldBy(world, {*world.findBody("hand")});
  WorldState resting = held;
  resting.allowed = AllowedContacts::objectRestingOn(world, scene.table);

  // Cell faces off the table faces (z = 0.68, 0.72), so its top lies inside one layer of cells.
  const Eigen::Vector3d lower(-0.2, 0.0, 0.505), upper(0.8, 1.0, 1.4);
  const WorkspaceGrid with_hand = WorkspaceGrid::fromWorld(world, resting, lower, upper, 0.02);
  const WorkspaceGrid without = WorkspaceGrid::fromWorld(world, held, lower, upper, 0.02);
  EXPECT_TRUE(with_hand.occupied(with_hand.cellAt(palm_centre)));
  EXPECT_FALSE(without.occupied(without.cellAt(palm_centre)));
  EXPECT_TRUE(without.occupied(without.cellAt(forearm)));
  EXPECT_TRUE(without.occupied(without.cellAt(table_point)));
  EXPECT_LT(without.occupiedCount(), with_hand.occupiedCount());

  // The object planner builds its grid from its space's base state the same way.
  const ObjectPoseSpace space(world, held, {0.0, 0.2, 0.75}, {0.6, 0.8, 1.2});
  const ObjectRpp rpp(space);
  EXPECT_FALSE(rpp.grid().occupied(rpp.grid().cellAt(palm_centre)));
  EXPECT_TRUE(rpp.grid().occupied(rpp.grid().cellAt(forearm)));
}

}  // namespace
}  // namespace intent::planner
