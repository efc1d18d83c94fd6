#include "app/render_shot.hpp"

#include <algorithm>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <exception>
#include <memory>
#include <mutex>
#include <optional>
#include <system_error>
#include <thread>

#include "engine/media/atomic_file.hpp"
#include "engine/media/contact_sheet.hpp"
#include "engine/media/frame_writer.hpp"
#include "engine/media/video_writer.hpp"

namespace intent::app {
namespace {

std::string frameName(const Shot& shot, int frame) {
  char number[16];
  std::snprintf(number, sizeof number, "%04d", frame);
  return shot.name + "." + number + ".png";
}

// Poses every instance at any frame of the animation.
class AnimatedScene {
 public:
  AnimatedScene(const ShotScene& scene, const engine::Animation& animation,
                std::vector<engine::ModelHandle> handles)
      : scene_(scene), animation_(animation), tracks_(scene.instances.size()) {
    for (size_t t = 0; t < animation.tracks.size(); ++t) {
      const engine::AnimationTrack& track = animation.tracks[t];
      if (track.instance < 0 || track.instance >= static_cast<int>(scene.instances.size()))
        throw std::invalid_argument("animation track " + std::to_string(t) + " names instance " +
                                    std::to_string(track.instance) + " of " +
                                    std::to_string(scene.instances.size()));
      if (static_cast<int>(track.samples.size()) != animation.frame_count)
        throw std::invalid_argument("animation track " + std::to_string(t) + " has " +
                                    std::to_string(track.samples.size()) + " samples, not " +
                                    std::to_string(animation.frame_count));
      tracks_[static_cast<size_t>(track.instance)].push_back(&track);
    }
    for (size_t i = 0; i < scene.instances.size(); ++i) {
      engine::SceneInstance instance;
      instance.model = handles[i];
      instance.world_from_model = scene.instances[i].world_from_model;
      instance.still = tracks_[i].empty();
      if (instance.still)
        instance.node_transforms = engine::Pose(modelOf(i)).worldTransforms();  // computed once
      frame_.instances.push_back(std::move(instance));
    }
  }

  bool moving(size_t instance) const { return !tracks_[instance].empty(); }

  // The scene at frame f (1-based); still instances keep their one pose.
  const engine::Scene& at(int frame) {
    const size_t sample =
        static_cast<size_t>(std::clamp(frame, 1, std::max(1, animation_.frame_count)) - 1);
    for (size_t i = 0; i < frame_.instances.size(); ++i) {
      if (tracks_[i].empty()) continue;
      engine::SceneInstance& instance = frame_.instances[i];
      instance.world_from_model = scene_.instances[i].world_from_model;
      engine::Pose pose(modelOf(i));
      for (const engine::AnimationTrack* track : tracks_[i]) {
        const Eigen::Affine3f value = track->samples[sample].matrix();
        if (track->node < 0)
          instance.world_from_model = value;
        else
          pose.setLocal(track->node, value);
      }
      instance.node_transforms = pose.worldTransforms();
    }
    return frame_;
  }

  engine::Scene& scene() { return frame_; }

 private:
  const engine::Model& modelOf(size_t instance) const {
    return scene_.models[static_cast<size_t>(scene_.instances[instance].model)];
  }

  const ShotScene& scene_;
  const engine::Animation& animation_;
  std::vector<std::vector<const engine::AnimationTrack*>> tracks_;
  engine::Scene frame_;
};

// World bounds of one instance in its pose (engine::Renderer::bounds without a renderer).
Eigen::AlignedBox3f instanceBounds(const engine::Model& model,
                                   const engine::SceneInstance& instance) {
  Eigen::AlignedBox3f box;
  const auto local = engine::modelBounds(model, instance.node_transforms.empty()
                                                    ? engine::Pose(model).worldTransforms()
                                                    : instance.node_transforms);
  if (local.isEmpty()) return box;
  for (int corner = 0; corner < 8; ++corner)
    box.extend(instance.world_from_model *
               local.corner(static_cast<Eigen::AlignedBox3f::CornerType>(corner)));
  return box;
}

// Draws the frames of a shot on `count` threads, each with its own engine::Renderer (its own GL
// context, models and static layer): thread k draws the k-th, (k+count)-th, ... of `frames`, and
// next() hands the images back in the order of `frames`. On llvmpipe a context's vertex work and
// triangle set-up run on the thread that issues the draws, and its read-back waits for the
// rasteriser threads (one set per screen, shared by every context): with two contexts one frame
// is set up while another rasterises (docs/rendering.md has the measured split). Every frame's
// pixels depend only on the frame (the static
// layer is the same pixels as a full redraw; a frame range equals the same frames of a full
// render), so the images are those of one renderer drawing every frame.
class FramePipeline {
 public:
  FramePipeline(int count, const engine::RenderSettings& settings, const ShotScene& scene,
                const engine::Animation& animation, const Eigen::AlignedBox3f& light_bounds,
                const engine::Camera& camera, const std::vector<int>& frames)
      : frames_(frames), workers_(static_cast<size_t>(count)) {
    try {
      for (size_t k = 0; k < workers_.size(); ++k)
        workers_[k].thread =
            std::thread([this, k, settings, &scene, &animation, light_bounds, camera] {
              run(workers_[k], k, settings, scene, animation, light_bounds, camera);
            });
    } catch (...) {  // a thread that could not start: stop and join the ones that did
      stopAndJoin();
      throw;
    }
  }
  FramePipeline(const FramePipeline&) = delete;
  FramePipeline& operator=(const FramePipeline&) = delete;

  ~FramePipeline() { stopAndJoin(); }

  // Waits until every renderer is made and loaded; rethrows the first failure (engine::GpuError).
  void waitUntilReady() {
    std::unique_lock lock(mutex_);
    for (Worker& w : workers_) {
      changed_.wait(lock, [&] { return w.ready || w.error; });
      if (w.error) std::rethrow_exception(w.error);
    }
  }

  // The next frame's image, in the order of `frames`; rethrows a renderer's failure.
  engine::Image next() {
    Worker& w = workers_[taken_ % workers_.size()];
    ++taken_;
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [&] { return !w.done.empty() || w.error; });
    if (w.done.empty()) std::rethrow_exception(w.error);
    engine::Image image = std::move(w.done.front());
    w.done.pop_front();
    lock.unlock();
    changed_.notify_all();
    return image;
  }

 private:
  struct Worker {
    std::thread thread;
    bool ready = false;
    std::exception_ptr error;
    std::deque<engine::Image> done;  // drawn, not yet taken (at most kAhead)
  };
  static constexpr size_t kAhead = 2;

  void stopAndJoin() {
    {
      std::lock_guard lock(mutex_);
      stop_ = true;
    }
    changed_.notify_all();
    for (Worker& w : workers_)
      if (w.thread.joinable()) w.thread.join();
  }

  void run(Worker& w, size_t k, const engine::RenderSettings& settings, const ShotScene& scene,
           const engine::Animation& animation, const Eigen::AlignedBox3f& light_bounds,
           const engine::Camera& camera) {
    try {
      engine::Renderer renderer(settings);
      std::vector<engine::ModelHandle> handles;
      for (const engine::ShotInstance& instance : scene.instances)
        handles.push_back(renderer.upload(scene.models[static_cast<size_t>(instance.model)]));
      AnimatedScene animated(scene, animation, handles);
      animated.scene().light_bounds = light_bounds;
      {
        std::lock_guard lock(mutex_);
        w.ready = true;
      }
      changed_.notify_all();
      for (size_t i = k; i < frames_.size(); i += workers_.size()) {
        {
          std::unique_lock lock(mutex_);
          changed_.wait(lock, [&] { return stop_ || w.done.size() < kAhead; });
          if (stop_) return;
        }
        engine::Image image = renderer.render(animated.at(frames_[i]), camera);
        {
          std::lock_guard lock(mutex_);
          w.done.push_back(std::move(image));
        }
        changed_.notify_all();
      }
    } catch (...) {
      {
        std::lock_guard lock(mutex_);
        w.error = std::current_exception();
      }
      changed_.notify_all();
    }
  }

  const std::vector<int> frames_;
  std::vector<Worker> workers_;
  size_t taken_ = 0;
  std::mutex mutex_;
  std::condition_variable changed_;
  bool stop_ = false;
};

}  // namespace

Eigen::AlignedBox3f shotBounds(const ShotScene& scene, const engine::Animation& animation) {
  std::vector<engine::ModelHandle> models;
  for (const engine::ShotInstance& instance : scene.instances) models.push_back(instance.model);
  AnimatedScene animated(scene, animation, models);
  const auto modelOf = [&](size_t i) -> const engine::Model& {
    return scene.models[static_cast<size_t>(scene.instances[i].model)];
  };
  Eigen::AlignedBox3f bounds;
  for (size_t i = 0; i < scene.instances.size(); ++i)
    if (!animated.moving(i))
      bounds.extend(instanceBounds(modelOf(i), animated.scene().instances[i]));
  const int frames = animation.tracks.empty() ? 1 : std::max(1, animation.frame_count);
  for (int f = 1; f <= frames; ++f) {
    const engine::Scene& frame = animated.at(f);
    for (size_t i = 0; i < frame.instances.size(); ++i)
      if (animated.moving(i)) bounds.extend(instanceBounds(modelOf(i), frame.instances[i]));
  }
  return bounds;
}

engine::Camera shotCamera(const Shot& shot, const Eigen::AlignedBox3f& bounds, float aspect) {
  engine::Camera camera;
  if (shot.camera) {
    camera.position = shot.camera->position.cast<float>();
    camera.look_at = shot.camera->look_at.cast<float>();
    camera.vertical_fov_rad = static_cast<float>(shot.camera->vertical_fov_rad);
    const float distance = (camera.position - camera.look_at).norm();
    const float radius = 0.5f * bounds.diagonal().norm();
    camera.near_m = std::max(0.01f, std::min(0.1f, 0.1f * distance));
    camera.far_m = distance + 40 * std::max(radius, 1.0f);
  } else {
    camera = engine::frameBounds(bounds, aspect, Eigen::Vector3f(1.0f, -1.3f, 0.75f));
  }
  return camera;
}

engine::RenderSettings renderSettings(RenderQuality quality, int width, int height) {
  engine::RenderSettings settings;
  settings.width = width;
  settings.height = height;
  if (quality == RenderQuality::kPreview) {
    settings.msaa_samples = 1;
    settings.shadow_map_size = 1024;
    settings.cull_open_meshes = true;
    settings.shadow_taps = 1;
  }
  return settings;
}

engine::Animation stillAnimation(double fps) {
  engine::Animation animation;
  animation.fps = fps;
  animation.frame_count = 1;
  return animation;
}

RenderReport renderShot(const Shot& shot, const ShotScene& scene,
                        const engine::Animation& animation, const RenderRequest& request,
                        const FrameProgress& progress) {
  const bool still = animation.tracks.empty();
  const int shot_frames = std::max(1, animation.frame_count);
  const int first = request.first_frame;
  const int last =
      request.last_frame == 0 ? std::max(first, still ? first : shot_frames) : request.last_frame;
  if (first < 1 || last < first)
    throw InputError({}, "--frames must be A-B with 1 <= A <= B, not " + std::to_string(first) +
                             "-" + std::to_string(last));
  if (!still && last > shot_frames)
    throw InputError({}, "--frames " + std::to_string(first) + "-" + std::to_string(last) +
                             " is outside the shot, which has frames 1-" +
                             std::to_string(shot_frames));
  if (request.output_dir.empty() && request.video.empty() && request.contact_sheet.empty())
    throw InputError({}, "nothing to write: give an output folder, a video or a contact sheet");

  // Frames to draw, in order (with --resume, the complete ones are kept).
  std::vector<int> to_draw;
  for (int frame = first; frame <= last; ++frame)
    if (!(request.resume && !request.output_dir.empty() &&
          engine::isCompleteImage(request.output_dir / frameName(shot, frame), request.width,
                                  request.height)))
      to_draw.push_back(frame);

  // Everything that can fail on input or on this machine happens before a file exists: the
  // renderers (each its own GL context, on its own thread) are made and loaded first.
  engine::RenderSettings settings = renderSettings(request.quality, request.width, request.height);
  settings.static_layer = request.static_layer;
  // Bounds of the whole shot: still instances once, moving ones at every frame (not only the
  // range asked for, so a range frames and lights exactly as the full render does).
  const Eigen::AlignedBox3f shot_bounds = shotBounds(scene, animation);
  const float aspect = static_cast<float>(request.width) / static_cast<float>(request.height);
  const engine::Camera camera = shotCamera(shot, shot_bounds, aspect);
  const int renderers =
      std::clamp(request.renderers, 1, std::max(1, static_cast<int>(to_draw.size())));
  FramePipeline pipeline(renderers, settings, scene, animation, shot_bounds, camera, to_draw);
  pipeline.waitUntilReady();

  if (!request.output_dir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(request.output_dir, ec);
    if (ec)
      throw InputError(
          {}, "cannot create output folder " + request.output_dir.string() + ": " + ec.message());
  }
  std::unique_ptr<engine::VideoWriter> video;
  if (!request.video.empty())
    video = std::make_unique<engine::VideoWriter>(request.video, request.width, request.height,
                                                  animation.fps);
  std::vector<int> sheet_frames;
  if (!request.contact_sheet.empty())
    sheet_frames = engine::contactSheetFrames(first, last, request.contact_sheet_frames);
  std::vector<engine::ContactSheetEntry> sheet;

  RenderReport report;
  report.first_frame = first;
  report.last_frame = last;
  report.camera = camera;
  report.shot_bounds = shot_bounds;
  std::optional<engine::FrameWriter> writer;
  if (!request.output_dir.empty()) writer.emplace();
  const int total = last - first + 1;
  size_t next_drawn = 0;
  for (int frame = first; frame <= last; ++frame) {
    const std::filesystem::path path = request.output_dir.empty()
                                           ? std::filesystem::path()
                                           : request.output_dir / frameName(shot, frame);
    const bool wanted_on_sheet =
        std::binary_search(sheet_frames.begin(), sheet_frames.end(), frame);
    engine::Image image;
    if (next_drawn >= to_draw.size() || to_draw[next_drawn] != frame) {
      ++report.skipped;
      if (video || wanted_on_sheet) image = engine::readImage(path);
    } else {
      image = pipeline.next();
      ++next_drawn;
      ++report.rendered;
      if (writer) {
        if (video || wanted_on_sheet)
          writer->push(path, image);
        else
          writer->push(path, std::move(image));
      }
    }
    if (video) video->push(image);
    if (wanted_on_sheet) sheet.push_back({frame, std::move(image)});
    if (progress) progress(frame - first + 1, total);
  }
  if (writer) writer->finish();
  if (video) video->finish();
  if (!sheet.empty()) engine::writePng(request.contact_sheet, engine::composeContactSheet(sheet));
  return report;
}

RenderReport renderShot(const Shot& shot, const RenderRequest& request,
                        const FrameProgress& progress) {
  const ShotScene scene = loadShotScene(shot);
  return renderShot(shot, scene, stillAnimation(shot.fps), request, progress);
}

}  // namespace intent::app
