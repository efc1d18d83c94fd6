// WorkspaceGrid::fromWorld and the object planner's grid: the effector links holding the object
// (the contacts its state allows) are left out, so the holding hand does not block its own
// object's potential; the arm's other links and the static support stay obstacles.

#include "planner/search/workspace_grid.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "planner/collision/triangle_mesh.hpp"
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

TEST(WorkspaceGrid, TheInsideOfAClosedBodyIsOccupied) {
  // A closed cube of side 0.2 m (two triangles a face) in a 0.4 m grid of 0.02 m cells: its
  // faces mark a shell of cells, and the 9^3 cells inside the shell (cells 6..14 of each axis; the faces lie in cells 5 and 15) are sealed off from the
  // boundary, so fillEnclosed occupies them; the cells between the cube and the grid's
  // boundary stay free.
  WorkspaceGrid grid(Eigen::Vector3d::Zero(), 0.02, {20, 20, 20});
  const TriangleMesh cube = makeBoxMesh("cube", Eigen::Vector3d::Constant(0.2));
  const Eigen::Vector3d centre(0.201, 0.201, 0.201);  // off the cell faces
  for (const Eigen::Vector3i& t : cube.triangles)
    grid.addTriangle(centre + cube.vertices[t[0]], centre + cube.vertices[t[1]],
                     centre + cube.vertices[t[2]]);
  const Cell middle = grid.cellAt(centre);
  EXPECT_FALSE(grid.occupied(middle));  // the surface alone leaves the inside free
  const int shell = grid.occupiedCount();
  EXPECT_EQ(grid.fillEnclosed(), 9 * 9 * 9);
  EXPECT_TRUE(grid.occupied(middle));
  EXPECT_EQ(grid.occupiedCount(), shell + 9 * 9 * 9);
  EXPECT_FALSE(grid.occupied(grid.cellAt(Eigen::Vector3d(0.03, 0.2, 0.2))));
  // Open the cube (drop one face's two triangles): nothing is sealed any more.
  WorkspaceGrid open(Eigen::Vector3d::Zero(), 0.02, {20, 20, 20});
  for (std::size_t k = 0; k < cube.triangles.size(); ++k) {
    const Eigen::Vector3i& t = cube.triangles[k];
    const Eigen::Vector3d a = cube.vertices[t[0]], b = cube.vertices[t[1]], c = cube.vertices[t[2]];
    if (a.z() > 0.09 && b.z() > 0.09 && c.z() > 0.09) continue;  // the top face
    open.addTriangle(centre + a, centre + b, centre + c);
  }
  EXPECT_EQ(open.fillEnclosed(), 0);
  EXPECT_FALSE(open.occupied(middle));
}

}  // namespace
}  // namespace intent::planner
