#include "app/task_script.hpp"

#include "app/model_cache.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <sstream>
#include <system_error>

#include "app/task_script_compiler.hpp"

// The compiler is split by concept (app/task_script_compiler.hpp lists the files); this file
// reads the top level of a script and is the public entry point.

namespace intent::app {

namespace fs = std::filesystem;

namespace script {

std::shared_ptr<const engine::Model> Compiler::cachedModel(const std::filesystem::path& file,
                                                           const Eigen::Vector3d& scale) {
  try {
    return shot_.models->load(file, {display_.string(), 1, 1}, scale);
  } catch (const InputError&) {
    return nullptr;
  }
}

Shot Compiler::compile(std::string_view text_view) {
  shot_.models = std::make_shared<ModelCache>();  // each model read once per run
  const YAML::Node root = loadDocument(text_view);
  if (root.IsNull())
    throw InputError(
        {display_.string(), 1, 1},
        "the task script is empty; it needs at least a scene (see docs/task-scripts.md)");

  const Fields top(
      *this, root, "the task script",
      {"name", "description", "fps", "camera", "props", "actors", "objects", "sites", "tasks",
       "timing"});

  shot_.script = fs::absolute(display_).lexically_normal();
  shot_.name = display_.stem().string();
  if (top.has("name")) {
    const YAML::Node name = top.get("name");
    shot_.name = readString(name, "name");
    const bool file_safe = !shot_.name.empty() && shot_.name.size() <= kMaxNameLength &&
                           shot_.name[0] != '.' && shot_.name[0] != '-' &&
                           std::all_of(shot_.name.begin(), shot_.name.end(), [](unsigned char c) {
                             return std::isalnum(c) || c == '_' || c == '-' || c == '.';
                           });
    if (!file_safe)
      fail(name,
           "name '" + shot_.name +
               "' must be usable as a file name: letters, digits, '_', '-' and '.', at most 64");
  }
  if (top.has("description")) readString(top.get("description"), "description");
  if (top.has("fps")) {
    const YAML::Node fps = top.get("fps");
    shot_.fps = readQuantity(fps, Quantity::kFrameRate, "fps");
    if (shot_.fps < 1 || shot_.fps > 240)
      fail(fps, "fps is " + trim(fps.Scalar()) + "; frame rates are between 1 and 240");
  }

  // Names first, so that entries may refer to each other in any order.
  const auto props = readCollection(top.get("props"), "props");
  const auto actors = readCollection(top.get("actors"), "actors");
  const auto objects = readCollection(top.get("objects"), "objects");
  const auto sites = readCollection(top.get("sites"), "sites");
  registerNames(props, NameKind::kProp);
  registerNames(actors, NameKind::kActor);
  registerNames(objects, NameKind::kObject);
  registerNames(sites, NameKind::kSite);

  for (const Entry& e : props) compileProp(e);
  for (const Entry& e : actors) compileActor(e);
  for (const Entry& e : objects) compileObject(e);
  warnScaledHands();
  for (const Entry& e : sites) compileSite(e);
  if (top.has("camera")) compileCamera(top.get("camera"));
  if (top.has("timing")) compileTiming(top.get("timing"));

  if (top.has("tasks")) {
    const YAML::Node tasks = top.get("tasks");
    if (tasks.IsScalar()) {
      compileTask(tasks);  // a single sentence
    } else if (tasks.IsSequence()) {
      for (const auto& task : tasks) compileTask(task);
    } else {
      fail(tasks, "'tasks' must be a list of task sentences");
    }
  }
  noteGeneratedGrasps();
  return std::move(shot_);
}

}  // namespace script

const char* toString(TaskVerb verb) {
  switch (verb) {
    case TaskVerb::kPut:
      return "put";
    case TaskVerb::kMove:
      return "move";
    case TaskVerb::kGive:
      return "give";
    case TaskVerb::kPickUp:
      return "pick up";
    case TaskVerb::kPlace:
      return "place";
    case TaskVerb::kHold:
      return "hold";
  }
  return "?";
}

Shot compileTaskScriptText(std::string_view yaml_text, const fs::path& script) {
  script::Compiler compiler(script, script.parent_path());
  return compiler.compile(yaml_text);
}

Shot compileTaskScript(const fs::path& script) {
  std::error_code ec;
  if (!fs::exists(script, ec)) throw InputError({script.string(), 0, 0}, "no such task script");
  if (fs::is_directory(script, ec))
    throw InputError({script.string(), 0, 0}, "is a folder, not a task script");
  std::ifstream in(script, std::ios::binary);
  if (!in) throw InputError({script.string(), 0, 0}, "cannot be read (permission denied?)");
  std::ostringstream text;
  text << in.rdbuf();
  return compileTaskScriptText(text.str(), script);
}

}  // namespace intent::app
