#include "app/cli.hpp"

#include <unistd.h>

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <sstream>
#include <system_error>

#include "app/diagnostic.hpp"
#include "app/did_you_mean.hpp"
#include "app/export_command.hpp"
#include "app/grasps_command.hpp"
#include "app/plan_command.hpp"
#include "app/render_shot.hpp"
#include "app/shot_motion.hpp"
#include "app/synthetic_animation.hpp"
#include "app/task_script.hpp"
#include "engine/assets/data_directory.hpp"

namespace intent::app {

namespace fs = std::filesystem;

namespace {

const char* const kVersion = INTENT_VERSION;

const char* const kMainHelp =
    "usage: intent COMMAND TASK.yaml [options]\n"
    "\n"
    "Plans and renders arm and hand motions from a YAML task script.\n"
    "\n"
    "commands:\n"
    "  check   validate a task script completely (syntax, names, files, types, units)\n"
    "  plan    plan the script's tasks and write plan.json\n"
    "  export  write the shot as glTF 2.0 (.glb/.gltf) or the skeleton as BVH\n"
    "  render  render the script's scene to PNG frames\n"
    "  grasps  generate a grasp set for an object model and a hand or gripper\n"
    "\n"
    "options for every command:\n"
    "  -h, --help     show help (intent COMMAND --help for a command's options)\n"
    "  -V, --version  print the version\n"
    "  -q, --quiet    print errors only\n"
    "  -v, --verbose  print what each stage does\n"
    "\n"
    "exit status: 0 success, 1 no solution, 2 invalid input (nothing written),\n"
    "             3 cannot run here (e.g. no OpenGL), 4 internal error\n"
    "See docs/cli.md and docs/task-scripts.md.\n";

const char* const kCheckHelp =
    "usage: intent check TASK.yaml [-q] [-v]\n"
    "\n"
    "Validates TASK.yaml completely - YAML syntax, keys, names, files, types, units and\n"
    "ranges - and reports the first problem as FILE:LINE:COL: error: ... (exit 2).\n"
    "On success prints a one-line summary (exit 0); --verbose lists every entry and task.\n";

const char* const kRenderHelp =
    "usage: intent render TASK.yaml -o DIR [--plan plan.json] [--frames A-B] [--size WxH]\n"
    "                     [--fps N] [--quality preview|final] [--resume] [--video FILE.mp4]\n"
    "                     [--contact-sheet FILE.png] [--seed N] [--time-limit SECONDS]\n"
    "                     [--rest | --synthetic SECONDS] [-q] [-v]\n"
    "\n"
    "Plans TASK.yaml (or reads --plan), times the motion at the script's fps, binds it to\n"
    "the rigs - the same animation 'intent export' writes - and renders every frame of the\n"
    "shot to DIR/<name>.####.png (each file written atomically). On invalid input nothing is\n"
    "created (exit 2); when the task has no solution nothing is created (exit 1).\n"
    "\n"
    "  -o, --output DIR        the folder for the frames (created if missing); may be left\n"
    "                          out when --video or --contact-sheet is given\n"
    "  --frames A-B            render frames A to B (1-based, inclusive; N = one frame);\n"
    "                          default every frame of the shot\n"
    "  --size WxH              image size in pixels; default 1280x720\n"
    "  --fps N                 override the script's frame rate (1-240)\n"
    "  --quality Q             final (4x MSAA, 2048 shadow map; default) or preview\n"
    "                          (no MSAA, 1024 shadow map sampled once, open meshes\n"
    "                          one-sided)\n"
    "  --resume                keep frames already complete in DIR, render the rest\n"
    "  --video FILE.mp4        also encode the frames as H.264 (ffmpeg, yuv420p, the fps)\n"
    "  --contact-sheet FILE    also write a grid of 12 evenly spaced, numbered frames\n"
    "  --plan FILE             a plan.json from 'intent plan' of this script, instead of\n"
    "                          planning (what a render farm's chunks share)\n"
    "  --seed N                planning seed (default 1)\n"
    "  --time-limit S          planning time limit in seconds (default 60)\n"
    "  --rest                  render the scene at rest, without planning (one frame)\n"
    "  --synthetic SECONDS     render a synthetic rehearsal motion of that length (arms,\n"
    "                          fingers, chair, robot joints, objects) instead of the plan:\n"
    "                          tests the render path on scenes that do not plan\n";

// A usage error: "intent: error: ..." plus the command's help pointer, exit 2.
[[noreturn]] void usageError(const std::string& message) {
  throw InputError({}, message);
}

// The parsed command line of one command.
struct Arguments {
  std::vector<std::string> positional;
  std::map<std::string, std::string> values;  // option -> value (long name)
  bool help = false;
};

// Splits `args` into positionals and options. `valued` maps each option spelling (long and
// short) to its long name; flags are handled by the caller before this is called.
Arguments parseArguments(const std::string& command, const std::vector<std::string>& args,
                         const std::map<std::string, std::string>& valued) {
  Arguments parsed;
  std::vector<std::string> spellings = {"--help", "--quiet", "--verbose", "--version"};
  for (const auto& entry : valued) spellings.push_back(entry.first);
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    if (arg == "-h" || arg == "--help") {
      parsed.help = true;
      continue;
    }
    if (arg == "-q" || arg == "--quiet" || arg == "-v" || arg == "--verbose") continue;
    if (arg.size() > 1 && arg[0] == '-') {
      std::string name = arg, value;
      bool inline_value = false;
      if (const size_t eq = arg.find('='); eq != std::string::npos && arg.rfind("--", 0) == 0) {
        name = arg.substr(0, eq);
        value = arg.substr(eq + 1);
        inline_value = true;
      }
      const auto it = valued.find(name);
      if (it == valued.end())
        usageError("unknown option '" + name + "' for 'intent " + command + "'" +
                   didYouMean(name, spellings) + "; see 'intent " + command + " --help'");
      if (!inline_value) {
        if (i + 1 >= args.size()) usageError("option '" + name + "' needs a value");
        value = args[++i];
      }
      if (parsed.values.count(it->second)) usageError("option '" + it->second + "' is given twice");
      parsed.values[it->second] = value;
      continue;
    }
    parsed.positional.push_back(arg);
  }
  return parsed;
}

bool parseInt(const std::string& text, int& value) {
  if (text.empty()) return false;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  return ec == std::errc() && end == text.data() + text.size();
}

std::string plural(size_t n, const std::string& word) {
  return std::to_string(n) + " " + word + (n == 1 ? "" : "s");
}

// The one task script a command takes.
fs::path scriptArgument(const std::string& command, const Arguments& args) {
  if (args.positional.empty())
    usageError("'intent " + command + "' needs a task script; see 'intent " + command + " --help'");
  if (args.positional.size() > 1)
    usageError("'intent " + command + "' takes one task script, got '" + args.positional[1] +
               "' as well");
  return args.positional[0];
}

// " (0.12 x 0.08 x 0.1 m, scale 0.01)": a model's bounding-box size after its file's unit and
// the script's scale, so a user sees at once that a cup is 1.2 m tall.
std::string sizeText(const Eigen::Vector3d& size_m, const Eigen::Vector3d& scale) {
  if (size_m.isZero()) return "";
  auto number = [](double v) {
    std::ostringstream out;
    out.precision(3);
    out << v;
    return out.str();
  };
  std::string text = " (" + number(size_m.x()) + " x " + number(size_m.y()) + " x " +
                     number(size_m.z()) + " m";
  if (!scale.isOnes())
    text += scale.x() == scale.y() && scale.y() == scale.z()
                ? ", scale " + number(scale.x())
                : ", scale [" + number(scale.x()) + ", " + number(scale.y()) + ", " +
                      number(scale.z()) + "]";
  return text + ")";
}

void describeShot(const Shot& shot, Console& console) {
  for (const auto& prop : shot.props)
    console.detail("  prop " + prop.name + ": " + prop.asset.string() +
                   sizeText(prop.size_m, prop.scale));
  for (const auto& actor : shot.actors)
    console.detail("  actor " + actor.name + ": " +
                   (actor.urdf.empty() ? actor.asset.string() : actor.urdf.string()) +
                   sizeText(actor.size_m, Eigen::Vector3d::Constant(actor.scale)));
  for (const auto& object : shot.objects)
    console.detail("  object " + object.name + ": " + object.asset.string() +
                   sizeText(object.size_m, Eigen::Vector3d::Constant(object.scale)) +
                   (object.support.empty() ? "" : " on " + object.support));
  for (const auto& warning : shot.warnings)
    console.detail(warning.where.file + ":" + std::to_string(warning.where.line) + ":" +
                   std::to_string(warning.where.column) + ": warning: " + warning.message);
  for (const auto& site : shot.sites)
    console.detail("  site " + site.name + (site.actor.empty() ? "" : ": " + site.actor) +
                   (site.bone.empty() ? "" : "." + site.bone) +
                   (site.prop.empty() ? "" : ": " + site.prop));
  for (size_t i = 0; i < shot.tasks.size(); ++i)
    console.detail("  task " + std::to_string(i + 1) + ": " + shot.tasks[i].text);
}

Shot compileAndReport(const fs::path& script, Console& console) {
  console.detail("intent: compiling " + script.string());
  Shot shot = compileTaskScript(script);
  describeShot(shot, console);
  for (const auto& note : shot.notes)
    console.error(note.where.file + ":" + std::to_string(note.where.line) + ":" +
                  std::to_string(note.where.column) + ": note: " + note.message);
  return shot;
}

ExitCode runCheck(const std::vector<std::string>& rest, Console& console) {
  const Arguments args = parseArguments("check", rest, {});
  if (args.help) {
    console.result(kCheckHelp);
    return ExitCode::kSuccess;
  }
  const fs::path script = scriptArgument("check", args);
  const Shot shot = compileAndReport(script, console);
  console.result(script.string() + ": ok: " + plural(shot.props.size(), "prop") + ", " +
                 plural(shot.actors.size(), "actor") + ", " +
                 plural(shot.objects.size(), "object") + ", " + plural(shot.sites.size(), "site") +
                 ", " + plural(shot.tasks.size(), "task"));
  return ExitCode::kSuccess;
}

// The output folder must be creatable: an existing folder, or a path under a writable one.
void checkOutputFolder(const fs::path& output) {
  std::error_code ec;
  if (fs::exists(output, ec)) {
    if (!fs::is_directory(output, ec))
      usageError("output '" + output.string() + "' exists and is not a folder");
    if (access(output.c_str(), W_OK) != 0)
      usageError("output folder '" + output.string() + "' is not writable");
    return;
  }
  fs::path ancestor = fs::absolute(output, ec).parent_path();
  while (!ancestor.empty() && !fs::exists(ancestor, ec) && ancestor != ancestor.root_path())
    ancestor = ancestor.parent_path();
  if (!fs::is_directory(ancestor, ec))
    usageError("output '" + output.string() + "' cannot be created: '" + ancestor.string() +
               "' is not a folder");
  if (access(ancestor.c_str(), W_OK) != 0)
    usageError("output '" + output.string() + "' cannot be created: '" + ancestor.string() +
               "' is not writable");
}

ExitCode runRender(const std::vector<std::string>& all_args, Console& console) {
  // --resume is the render command's one flag; the rest take values.
  std::vector<std::string> rest;
  bool resume = false, at_rest = false;
  for (const std::string& arg : all_args) {
    if (arg == "--resume")
      resume = true;
    else if (arg == "--rest")
      at_rest = true;
    else
      rest.push_back(arg);
  }
  const Arguments args = parseArguments("render", rest,
                                        {{"-o", "--output"},
                                         {"--output", "--output"},
                                         {"--frames", "--frames"},
                                         {"--size", "--size"},
                                         {"--fps", "--fps"},
                                         {"--quality", "--quality"},
                                         {"--video", "--video"},
                                         {"--contact-sheet", "--contact-sheet"},
                                         {"--synthetic", "--synthetic"},
                                         {"--plan", "--plan"},
                                         {"--seed", "--seed"},
                                         {"--time-limit", "--time-limit"}});
  if (args.help) {
    console.result(kRenderHelp);
    return ExitCode::kSuccess;
  }
  const fs::path script = scriptArgument("render", args);

  // Every option is checked before the script, and the script before anything is created.
  RenderRequest request;
  request.resume = resume;
  if (args.values.count("--video")) {
    request.video = args.values.at("--video");
    if (request.video.extension() != ".mp4")
      usageError("--video '" + request.video.string() + "' must name an .mp4 file");
  }
  if (args.values.count("--contact-sheet")) {
    request.contact_sheet = args.values.at("--contact-sheet");
    if (request.contact_sheet.extension() != ".png")
      usageError("--contact-sheet '" + request.contact_sheet.string() + "' must name a .png file");
  }
  if (args.values.count("--output")) {
    request.output_dir = args.values.at("--output");
    if (request.output_dir.empty()) usageError("the output folder (-o) is empty");
  } else if (request.video.empty() && request.contact_sheet.empty()) {
    usageError("'intent render' needs an output folder: -o DIR");
  }
  if (resume && request.output_dir.empty()) usageError("--resume needs the output folder (-o)");
  if (args.values.count("--frames")) {
    const auto range = parseFrameRange(args.values.at("--frames"));
    if (!range)
      usageError("--frames '" + args.values.at("--frames") +
                 "' is not a frame range: A-B with 1 <= A <= B, or one frame N");
    request.first_frame = range->first;
    request.last_frame = range->last;
  }
  if (args.values.count("--size")) {
    const auto size = parseImageSize(args.values.at("--size"));
    if (!size)
      usageError("--size '" + args.values.at("--size") +
                 "' is not an image size: WxH, each 16 to 16384 pixels");
    request.width = size->first;
    request.height = size->second;
  }
  std::optional<double> fps;
  if (args.values.count("--fps")) {
    int value = 0;
    if (!parseInt(args.values.at("--fps"), value) || value < 1 || value > 240)
      usageError("--fps '" + args.values.at("--fps") + "' must be a whole number from 1 to 240");
    fps = value;
  }
  if (args.values.count("--quality")) {
    const std::string& quality = args.values.at("--quality");
    if (quality == "preview")
      request.quality = RenderQuality::kPreview;
    else if (quality == "final")
      request.quality = RenderQuality::kFinal;
    else
      usageError("--quality '" + quality + "' must be preview or final" +
                 didYouMean(quality, {"preview", "final"}));
  }
  std::optional<double> synthetic_s;
  if (args.values.count("--synthetic")) {
    const std::string& text = args.values.at("--synthetic");
    char* end = nullptr;
    const double seconds = std::strtod(text.c_str(), &end);
    if (text.empty() || end != text.c_str() + text.size() || !(seconds > 0) || seconds > 3600)
      usageError("--synthetic '" + text +
                 "' must be a duration in seconds, above 0 and at most 3600");
    synthetic_s = seconds;
  }
  ShotMotionRequest motion_request;
  motion_request.script = script;
  motion_request.fps = fps;
  if (args.values.count("--plan")) {
    motion_request.plan_file = args.values.at("--plan");
    std::error_code ec;
    if (!fs::is_regular_file(motion_request.plan_file, ec))
      usageError("--plan '" + motion_request.plan_file.string() + "' is not a file");
  }
  if (args.values.count("--seed")) {
    const std::string& text = args.values.at("--seed");
    const auto [end, ec] =
        std::from_chars(text.data(), text.data() + text.size(), motion_request.seed);
    if (text.empty() || ec != std::errc() || end != text.data() + text.size())
      usageError("--seed '" + text + "' must be a whole number from 0 to 2^64-1");
  }
  if (args.values.count("--time-limit")) {
    const std::string& text = args.values.at("--time-limit");
    char* end = nullptr;
    const double limit = std::strtod(text.c_str(), &end);
    if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(limit) ||
        limit <= 0 || limit > 86400)
      usageError("--time-limit '" + text +
                 "' must be a number of seconds above 0 and at most 86400");
    motion_request.time_limit_s = limit;
  }
  if (int(at_rest) + int(synthetic_s.has_value()) + int(args.values.count("--plan")) > 1)
    usageError("--rest, --synthetic and --plan each choose the motion: give one of them");
  for (const fs::path& file : {request.video, request.contact_sheet}) {
    std::error_code ec;
    const fs::path folder = fs::absolute(file, ec).parent_path();
    if (!file.empty() && (!fs::is_directory(folder, ec) || access(folder.c_str(), W_OK) != 0))
      usageError("'" + file.string() + "' cannot be written: '" + folder.string() +
                 "' is not a writable folder");
  }
  if (!request.output_dir.empty()) checkOutputFolder(request.output_dir);

  // The motion: planned (or read), timed and bound - what 'intent export' writes - unless a
  // rehearsal motion or the rest pose is asked for.
  Shot shot;
  ShotScene scene;
  engine::Animation animation;
  if (at_rest || synthetic_s) {
    shot = compileAndReport(script, console);
    if (fps) shot.fps = *fps;
    scene = loadShotScene(shot);
    animation = synthetic_s ? syntheticAnimation(shot, scene, *synthetic_s, shot.fps)
                            : stillAnimation(shot.fps);
  } else {
    ShotMotion shot_motion = buildShotMotion(
        motion_request, [&](const std::string& stage) { console.detail("intent: " + stage); });
    for (const std::string& line : terminalNotes(shot_motion.loaded)) console.error(line);
    if (!shot_motion.plan.status.ok()) {
      console.error(script.string() + ": error: no solution: " + shot_motion.plan.status.message);
      return exitCodeFor(shot_motion.plan.status.code);
    }
    shot = std::move(shot_motion.loaded.shot);
    scene = std::move(shot_motion.scene);
    animation = std::move(shot_motion.animation);
    console.detail("intent: " + std::to_string(animation.frame_count) + " frames (" +
                   std::to_string(shot_motion.motion.duration_s) + " s of motion at " +
                   std::to_string(static_cast<int>(shot.fps)) + " fps)");
  }
  const int last = request.last_frame == 0
                       ? (animation.tracks.empty() ? request.first_frame : animation.frame_count)
                       : request.last_frame;
  const int total = std::max(0, last - request.first_frame + 1);
  console.detail("intent: rendering " + plural(static_cast<size_t>(total), "frame") + " at " +
                 std::to_string(request.width) + "x" + std::to_string(request.height) + " into " +
                 request.output_dir.string());
  Progress progress(console, "render", total);
  progress.showRate("frames");
  progress.update(0);
  const RenderReport report =
      renderShot(shot, scene, animation, request, [&](int done, int) { progress.update(done); });
  progress.finish();
  std::string wrote = "intent: wrote " + plural(static_cast<size_t>(report.rendered), "frame");
  if (report.skipped > 0)
    wrote += " (kept " + plural(static_cast<size_t>(report.skipped), "complete frame") + ")";
  if (!request.output_dir.empty())
    wrote += " to " + (request.output_dir / (shot.name + ".####.png")).string();
  if (!request.video.empty()) wrote += "; video " + request.video.string();
  if (!request.contact_sheet.empty()) wrote += "; contact sheet " + request.contact_sheet.string();
  console.result(wrote);
  return ExitCode::kSuccess;
}

ExitCode dispatch(const std::vector<std::string>& args, Console& console) {
  // Global flags may appear anywhere; the first non-option word is the command.
  bool help = false, version = false;
  std::string command;
  size_t command_at = args.size();
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    if (arg == "-q" || arg == "--quiet") console.setVerbosity(Verbosity::kQuiet);
    if (arg == "-v" || arg == "--verbose") console.setVerbosity(Verbosity::kVerbose);
    if (command.empty()) {
      if (arg == "-h" || arg == "--help")
        help = true;
      else if (arg == "-V" || arg == "--version")
        version = true;
      else if (!arg.empty() && arg[0] != '-') {
        command = arg;
        command_at = i;
      } else if (arg != "-q" && arg != "--quiet" && arg != "-v" && arg != "--verbose")
        usageError("unknown option '" + arg + "'" +
                   didYouMean(arg, {"--help", "--version", "--quiet", "--verbose"}) +
                   "; see 'intent --help'");
    }
  }
  if (version && command.empty()) {
    console.result(std::string("intent ") + kVersion);
    console.detail("data: " +
                   engine::dataDirectory().string());  // with -v: where shaders/ and assets/ are
    return ExitCode::kSuccess;
  }
  if (help && command.empty()) {
    console.result(kMainHelp);
    return ExitCode::kSuccess;
  }
  if (command.empty()) {
    console.error(std::string("intent: error: no command given\n") + kMainHelp);
    return ExitCode::kInvalidInput;
  }
  const std::vector<std::string> rest(args.begin() + static_cast<long>(command_at) + 1, args.end());
  if (command == "check") return runCheck(rest, console);
  if (command == "render") return runRender(rest, console);
  if (command == "plan") return runPlanCommand(rest, console);
  if (command == "help") {
    const std::string topic = rest.empty() ? "" : rest[0];
    console.result(topic == "check"    ? kCheckHelp
                   : topic == "render" ? kRenderHelp
                   : topic == "plan"   ? kPlanHelp
                   : topic == "export" ? kExportHelp
                   : topic == "grasps" ? kGraspsHelp
                                       : kMainHelp);
    return ExitCode::kSuccess;
  }
  if (command == "export") return runExportCommand(rest, console);
  if (command == "grasps") return runGraspsCommand(rest, console);
  usageError("unknown command '" + command + "'" +
             didYouMean(command, {"check", "plan", "render", "export", "grasps", "help"}) +
             "; commands: check, plan, render, export, grasps (see 'intent --help')");
}

}  // namespace

std::optional<FrameRange> parseFrameRange(const std::string& text) {
  constexpr int kMaxFrame = 1000000;
  FrameRange range;
  const size_t dash = text.find('-');
  if (dash == std::string::npos) {
    if (!parseInt(text, range.first)) return std::nullopt;
    range.last = range.first;
  } else if (!parseInt(text.substr(0, dash), range.first) ||
             !parseInt(text.substr(dash + 1), range.last)) {
    return std::nullopt;
  }
  if (range.first < 1 || range.last < range.first || range.last > kMaxFrame) return std::nullopt;
  return range;
}

std::optional<std::pair<int, int>> parseImageSize(const std::string& text) {
  const size_t x = text.find_first_of("xX");
  if (x == std::string::npos) return std::nullopt;
  int width = 0, height = 0;
  if (!parseInt(text.substr(0, x), width) || !parseInt(text.substr(x + 1), height))
    return std::nullopt;
  if (width < 16 || height < 16 || width > 16384 || height > 16384) return std::nullopt;
  return std::pair{width, height};
}

ExitCode runCli(const std::vector<std::string>& args, Console& console) {
  try {
    return dispatch(args, console);
  } catch (...) {
    return reportFailure(std::current_exception(), console);
  }
}

}  // namespace intent::app
