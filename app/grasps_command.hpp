#pragma once
// `intent grasps OBJECT_MODEL --for ACTOR_MODEL_OR_URDF [--for ...] -o NAME.grasps.yaml
// [--max-grasps N] [--seed N]` (issue 14; docs/cli.md, docs/grasp-sets.md "Generated sets"):
// reads the object's model (any format engine::loadModel reads; its static meshes at rest, in
// the model frame - the frame a task script places the object in), builds the effectors - a
// humanoid's two hands from the rig file beside its model (finger bones, their DOFs and
// collision capsules), a robot's gripper from its URDF (the finger joints off the chain to
// link `tool`, the links' collision geometry) - generates the set (planner/manipulation/
// grasp_generator.hpp) and writes it in the documented schema, atomically. Bad input is
// InputError (exit 2, nothing written); a usable input for which no grasp holds prints the
// reason and exits 1, nothing written.

#include <filesystem>
#include <string>
#include <vector>

#include "app/console.hpp"
#include "app/exit_codes.hpp"
#include "app/rig_file.hpp"
#include "app/urdf.hpp"
#include "app/rig_effector.hpp"
#include "planner/manipulation/grasp_generator.hpp"

namespace intent::app {

class ModelCache;

extern const char* const kGraspsHelp;

// Runs `intent grasps` with the arguments after the command word. Throws InputError.
ExitCode runGraspsCommand(const std::vector<std::string>& args, Console& console);


// A robot's gripper as a generator effector ("gripper"): effector frame = link `tool` (+Z
// approaches), the finger joints of robotFingerJoints with their collision geometry, each
// finger's open and closed limit (closed = the one that brings the finger nearer the tool
// axis). Throws InputError when the robot has no `tool` link or no finger joints.
planner::GeneratorEffector urdfGripperEffector(const UrdfRobot& robot, ModelCache& cache);

// The effectors of an actor model: a .urdf gives its gripper, anything else is a humanoid
// model with a rig file beside it (both hands). Throws InputError.
std::vector<planner::GeneratorEffector> actorEffectors(const std::filesystem::path& actor,
                                                       ModelCache& cache);

// The object's static meshes as one triangle mesh in its model frame. Throws InputError.
// (`scale`: the uniform scale it is used at.)
planner::TriangleMesh objectMesh(const std::filesystem::path& model, ModelCache& cache,
                                 double scale = 1.0);

// The grasp file text for a generated set (docs/grasp-sets.md "Schema"), with the quality of
// each grasp as a comment after its id. `asset` is the object's file name as the file records it.
// `scale` != 1 is written as the file's `scale` (GraspSet::made_for_scale).
std::string graspSetYaml(const planner::GeneratedGraspSet& generated, const std::string& asset,
                         double scale = 1.0);

}  // namespace intent::app
