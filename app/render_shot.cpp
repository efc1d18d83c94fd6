#include "app/render_shot.hpp"

#include <algorithm>
#include <cstdio>
#include <memory>
#include <optional>
#include <system_error>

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

  // Everything that can fail on input or on this machine happens before a file exists.
  engine::RenderSettings settings = renderSettings(request.quality, request.width, request.height);
  settings.static_layer = request.static_layer;
  engine::Renderer renderer(settings);
  std::vector<engine::ModelHandle> handles;
  for (const engine::ShotInstance& instance : scene.instances)
    handles.push_back(renderer.upload(scene.models[static_cast<size_t>(instance.model)]));
  AnimatedScene animated(scene, animation, handles);

  // Bounds of the whole shot: still instances once, moving ones at every frame (not only the
  // range asked for, so a range frames and lights exactly as the full render does).
  const Eigen::AlignedBox3f shot_bounds = shotBounds(scene, animation);
  animated.scene().light_bounds = shot_bounds;
  const float aspect = static_cast<float>(request.width) / static_cast<float>(request.height);
  const engine::Camera camera = shotCamera(shot, shot_bounds, aspect);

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
  for (int frame = first; frame <= last; ++frame) {
    const std::filesystem::path path = request.output_dir.empty()
                                           ? std::filesystem::path()
                                           : request.output_dir / frameName(shot, frame);
    const bool wanted_on_sheet =
        std::binary_search(sheet_frames.begin(), sheet_frames.end(), frame);
    engine::Image image;
    if (request.resume && !path.empty() &&
        engine::isCompleteImage(path, request.width, request.height)) {
      ++report.skipped;
      if (video || wanted_on_sheet) image = engine::readImage(path);
    } else {
      image = renderer.render(animated.at(frame), camera);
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
