#pragma once
// Renders a compiled shot's frames to PNG files (the `intent render` command's work).

#include <filesystem>
#include <functional>

#include "app/shot.hpp"

namespace intent::app {

// Which frames to render, where, and how large.
struct RenderRequest {
  std::filesystem::path output_dir;  // frames go to output_dir/<shot.name>.####.png
  int first_frame = 1;               // 1-based, inclusive
  int last_frame = 1;                // inclusive
  int width = 1280;                  // [px]
  int height = 720;                  // [px]
};

// Called after each frame is rendered and handed to the PNG writer: (frames done, total).
using FrameProgress = std::function<void(int done, int total)>;

// Loads every asset first (throwing InputError naming the file and assimp's reason, before
// anything is written), then creates output_dir and writes each frame atomically.
// Throws engine::GpuError when no OpenGL context can be made.
void renderShot(const Shot& shot, const RenderRequest& request, const FrameProgress& progress = {});

}  // namespace intent::app
