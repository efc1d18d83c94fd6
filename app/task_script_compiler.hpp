#pragma once
// The task-script compiler's state, shared by the files that each compile one part of a
// script: task_script.cpp (the top level), task_script_scene.cpp (props, objects, sites, the
// camera, the files they name), task_script_actors.cpp (humans and robots, their rest
// postures) and task_script_tasks.cpp (the tasks, from sentences or maps). Internal to app/.

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "app/asset_check.hpp"
#include "app/grasp_set_reader.hpp"
#include "app/rig_file.hpp"
#include "app/shot.hpp"
#include "app/task_script_names.hpp"
#include "app/task_script_reader.hpp"
#include "app/urdf.hpp"

namespace intent::app::script {

// One entry of a collection: a list item with `name:` or a map entry keyed by its name.
struct Entry {
  std::string name;
  YAML::Node name_node;  // where the name is written
  YAML::Node body;       // the entry's map
};

// A word of a task as written, and where: a word of a sentence (the sentence's node and the
// word's column offset in it) or a map value (its node, offset 0).
struct TaskWord {
  std::string text;
  YAML::Node node;
  size_t offset = 0;
};

// A task as written, in either form (`put glasses on head` or {put: glasses, on: head}),
// before its names are resolved: both forms parse into this, and Compiler::resolveTask is the
// one path from here to a TaskSpec.
struct TaskClause {
  TaskVerb verb = TaskVerb::kHold;
  YAML::Node node;                 // the whole task
  TaskWord object;                 // the object acted on
  std::optional<TaskWord> target;  // put/place `on`, give `to`, move `to` a site
  std::optional<GoalPose> goal;    // move to a literal pose
  std::optional<Eigen::Vector2d> at_xy_m;
  std::optional<double> yaw_rad;
};

// Compiles one script. Holds the Shot under construction and the scene's name table.
class Compiler : public ScriptReader {
 public:
  Compiler(std::filesystem::path display, std::filesystem::path folder)
      : ScriptReader(std::move(display), std::move(folder)) {}

  Shot compile(std::string_view text);

 private:
  // The model of `file` at `scale` through the Shot's cache (read once per run); nullptr when
  // it cannot be imported (the asset check reports why).
  std::shared_ptr<const engine::Model> cachedModel(
      const std::filesystem::path& file, const Eigen::Vector3d& scale = Eigen::Vector3d::Ones());

  // --- scene (task_script_scene.cpp) --------------------------------------------------------
  std::filesystem::path readFile(const YAML::Node& node, const std::string& what,
                                 AssetKind kind) const;
  std::filesystem::path readGraspFile(const YAML::Node& node, const std::string& what,
                                      ObjectSpec& object);
  std::vector<Entry> readCollection(const YAML::Node& node, const std::string& key) const;
  void registerNames(const std::vector<Entry>& entries, NameKind kind);
  void checkEntryName(const Fields& fields, const Entry& entry) const;
  void compileProp(const Entry& entry);
  void compileObject(const Entry& entry);
  void compileSite(const Entry& entry);
  void compileCamera(const YAML::Node& node);

  // --- scale (task_script_scale.cpp) --------------------------------------------------------
  // `scale` and `units` of an entry; `uniform_because` (why it must be one number) for objects
  // and actors, null for props.
  Eigen::Vector3d readScale(const Fields& f, const std::string& what,
                            const char* uniform_because) const;
  // Records the model's scaled size in `size_m`, warns when it is implausible, and returns
  // what modelFacts found (nothing when the model has no vertices).
  std::optional<ModelFacts> reportSize(const std::string& what, const std::filesystem::path& asset,
                  const Eigen::Vector3d& scale, const SourceLocation& where,
                  Eigen::Vector3d& size_m, bool acted_on_object, bool actor);
  // Warns about hand grasp sets used by a scaled human (made for the rig's unscaled hand).
  void warnScaledHands();

  // --- actors (task_script_actors.cpp) ------------------------------------------------------
  void compileActor(const Entry& entry);
  void compileRest(const Fields& f, const Entry& entry, ActorSpec& actor);
  GraspEffectorCatalogue effectorCatalogue() const;
  // Why no grasp set can be generated for this scene's actors (no human with a rig file whose
  // hands have finger bones, no robot with gripper fingers); empty when one can.
  std::string autoGraspProblem() const;
  // Notes for acted-on objects without a `grasps` key (their sets are generated).
  void noteGeneratedGrasps();

  // --- timing (task_script_timing.cpp) ------------------------------------------------------
  // The `timing:` block: the human timing law's coefficients (docs/timing.md) into shot_.timing.
  void compileTiming(const YAML::Node& node);

  // --- tasks (task_script_tasks.cpp) --------------------------------------------------------
  void compileTask(const YAML::Node& node);
  TaskClause parseSentence(const YAML::Node& node) const;
  TaskClause parseTaskMap(const YAML::Node& node) const;
  TaskSpec resolveTask(const TaskClause& clause) const;
  void checkActedOn(const TaskSpec& task, const YAML::Node& node, size_t offset) const;
  const NameInfo& lookUp(const std::string& name, const std::vector<NameKind>& kinds,
                         const std::string& role, const YAML::Node& node, size_t offset) const {
    return names_.lookUp(*this, name, kinds, role, node, offset);
  }

  Shot shot_;
  SceneNames names_;
  std::map<std::string, std::vector<std::string>> urdf_links_;      // robot -> its link names
  std::map<std::string, std::vector<std::string>> skeleton_nodes_;  // human -> skeleton nodes
  std::map<std::string, UrdfRobot> robots_;                         // robot -> its URDF
  std::map<std::string, RigFile> rigs_;  // human -> the rig file its asset ships, if any
};

// The canonical sentence of a task (for reports): "place cup on table at [0.1, 0.2] yaw 30".
std::string canonicalText(const TaskSpec& task);

}  // namespace intent::app::script
