#include "app/export_command.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <map>

#include "app/diagnostic.hpp"
#include "app/did_you_mean.hpp"
#include "app/render_shot.hpp"
#include "app/shot_motion.hpp"
#include "engine/export/bvh_writer.hpp"
#include "engine/export/gltf_writer.hpp"

namespace intent::app {

namespace fs = std::filesystem;

const char* const kExportHelp =
    "usage: intent export TASK.yaml -o FILE.glb|FILE.gltf|FILE.bvh [--plan plan.json]\n"
    "                    [--keys baked|sparse] [--seed N] [--time-limit SECONDS] [-q] [-v]\n"
    "\n"
    "Plans TASK.yaml (or reads --plan), times the motion at the script's fps and writes\n"
    "the whole shot as glTF 2.0 (.glb binary, .gltf JSON) with one animation, or the\n"
    "human skeleton's motion as BVH. The file appears atomically; nothing is written on\n"
    "invalid input (exit 2) or when the task has no solution (exit 1). See docs/export.md.\n"
    "\n"
    "  -o, --output FILE   .glb, .gltf or .bvh\n"
    "  --plan FILE         a plan.json from 'intent plan' instead of planning\n"
    "  --keys MODE         baked (every frame, default) or sparse (fewest LINEAR keys within\n"
    "                      0.5 mm and 0.1 degree of the motion)\n"
    "  --seed N            planning seed (default 1)\n"
    "  --time-limit S      planning time limit in seconds (default 60)\n";

namespace {

[[noreturn]] void usageError(const std::string& message) {
  throw InputError({}, message);
}

struct ExportRequest {
  fs::path script, output, plan;
  engine::KeyMode keys = engine::KeyMode::kBaked;
  std::uint64_t seed = 1;
  double time_limit_s = 60;
  bool help = false;
};

ExportRequest parseExportArguments(const std::vector<std::string>& args) {
  ExportRequest request;
  const std::vector<std::string> options = {"--output",     "--plan", "--keys",  "--seed",
                                            "--time-limit", "--help", "--quiet", "--verbose"};
  std::map<std::string, bool> seen;
  bool have_script = false;
  for (size_t i = 0; i < args.size(); ++i) {
    std::string arg = args[i], value;
    if (arg == "-h" || arg == "--help") {
      request.help = true;
      continue;
    }
    if (arg == "-q" || arg == "--quiet" || arg == "-v" || arg == "--verbose") continue;
    if (arg.size() > 1 && arg[0] == '-') {
      bool inline_value = false;
      if (const size_t eq = arg.find('='); eq != std::string::npos && arg.rfind("--", 0) == 0) {
        value = arg.substr(eq + 1);
        arg = arg.substr(0, eq);
        inline_value = true;
      }
      if (arg == "-o") arg = "--output";
      if (arg != "--output" && arg != "--plan" && arg != "--keys" && arg != "--seed" &&
          arg != "--time-limit")
        usageError("unknown option '" + arg + "' for 'intent export'" + didYouMean(arg, options) +
                   "; see 'intent export --help'");
      if (!inline_value) {
        if (i + 1 >= args.size()) usageError("option '" + arg + "' needs a value");
        value = args[++i];
      }
      if (seen[arg]) usageError("option '" + arg + "' is given twice");
      seen[arg] = true;
      if (arg == "--output") {
        request.output = value;
      } else if (arg == "--plan") {
        request.plan = value;
      } else if (arg == "--keys") {
        if (value != "baked" && value != "sparse")
          usageError("--keys '" + value + "' must be baked or sparse");
        request.keys = value == "baked" ? engine::KeyMode::kBaked : engine::KeyMode::kSparse;
      } else if (arg == "--seed") {
        const auto [end, ec] =
            std::from_chars(value.data(), value.data() + value.size(), request.seed);
        if (value.empty() || ec != std::errc() || end != value.data() + value.size())
          usageError("--seed '" + value + "' must be a whole number from 0 to 2^64-1");
      } else {
        char* end = nullptr;
        const double limit = std::strtod(value.c_str(), &end);
        if (value.empty() || end != value.c_str() + value.size() || !std::isfinite(limit) ||
            limit <= 0 || limit > 86400)
          usageError("--time-limit '" + value +
                     "' must be a number of seconds above 0 and at most 86400");
        request.time_limit_s = limit;
      }
      continue;
    }
    if (have_script) usageError("'intent export' takes one task script, got '" + arg + "' as well");
    request.script = arg;
    have_script = true;
  }
  if (request.help) return request;
  if (!have_script) usageError("'intent export' needs a task script; see 'intent export --help'");
  if (request.output.empty())
    usageError("'intent export' needs an output file: -o FILE.glb, FILE.gltf or FILE.bvh");
  std::string extension = request.output.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  if (extension != ".glb" && extension != ".gltf" && extension != ".bvh")
    usageError("output '" + request.output.string() +
               "' must end in .glb (binary glTF), .gltf (JSON glTF) or .bvh (skeleton motion)");
  std::error_code ec;
  if (fs::is_directory(request.output, ec))
    usageError("output '" + request.output.string() + "' is a folder; give a file name");
  const fs::path folder = fs::absolute(request.output, ec).parent_path();
  if (!fs::is_directory(folder, ec))
    usageError("output '" + request.output.string() + "': the folder '" + folder.string() +
               "' does not exist");
  if (!request.plan.empty() && !fs::is_regular_file(request.plan, ec))
    usageError("--plan '" + request.plan.string() + "' is not a file");
  return request;
}

}  // namespace

ExitCode runExportCommand(const std::vector<std::string>& args, Console& console) {
  const ExportRequest request = parseExportArguments(args);
  if (request.help) {
    console.result(kExportHelp);
    return ExitCode::kSuccess;
  }
  // The plan (read back, or planned now), timed and bound: the Animation `intent render`
  // draws. Every input error surfaces before anything is written.
  ShotMotionRequest motion_request;
  motion_request.script = request.script;
  motion_request.plan_file = request.plan;
  motion_request.seed = request.seed;
  motion_request.time_limit_s = request.time_limit_s;
  const ShotMotion shot_motion = buildShotMotion(
      motion_request, [&](const std::string& stage) { console.detail("intent: " + stage); });
  const Shot& shot = shot_motion.loaded.shot;
  for (const std::string& line : terminalNotes(shot_motion.loaded)) console.error(line);
  if (!shot_motion.plan.status.ok()) {
    console.error(request.script.string() + ": error: no solution: " +
                  shot_motion.plan.status.message);
    return exitCodeFor(shot_motion.plan.status.code);
  }
  const ShotScene& scene = shot_motion.scene;
  const engine::Animation& animation = shot_motion.animation;
  console.detail("intent: " + std::to_string(animation.frame_count) + " frames at " +
                 std::to_string(static_cast<int>(shot.fps)) + " fps, " +
                 std::to_string(animation.tracks.size()) + " tracks, " +
                 std::to_string(animation.events.size()) + " grasp/release events");

  std::string extension = request.output.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  if (extension == ".bvh") {
    int human = -1;
    for (size_t i = 0; i < scene.instances.size(); ++i)
      if (human < 0 && !scene.models[i].skins.empty()) human = static_cast<int>(i);
    if (human < 0)
      usageError("'" + request.script.string() + "' has no skinned actor to write as BVH");
    engine::writeBvh(request.output, scene.models, scene.instances, human, animation);
    console.result("intent: wrote " + request.output.string() + " (" +
                   std::to_string(animation.frame_count) + " frames of " +
                   scene.instances[static_cast<size_t>(human)].name + ")");
    return ExitCode::kSuccess;
  }
  engine::GltfExportSettings settings;
  settings.keys = request.keys;
  settings.scene_name = shot.name;
  // The camera `intent render` draws through: the script's, else the default framing of the
  // whole motion (app/render_shot.hpp), at the render's default 1280x720 aspect.
  settings.aspect = 1280.0f / 720.0f;
  settings.camera = shotCamera(shot, shotBounds(scene, animation), settings.aspect);
  const engine::GltfExportReport report =
      engine::writeGltf(request.output, scene.models, scene.instances, animation, settings);
  console.result("intent: wrote " + request.output.string() + " (" + std::to_string(report.bytes) +
                 " bytes, " + std::to_string(animation.frame_count) + " frames, " +
                 std::to_string(report.written_keys) + " keys of " +
                 std::to_string(report.baked_keys) + " baked)");
  return ExitCode::kSuccess;
}

}  // namespace intent::app
