#include "app/render_shot.hpp"

#include "engine/gpu/gl_error.hpp"

namespace intent::app {

void renderShot(const Shot&, const RenderRequest&, const FrameProgress&) {
  // Filled in by the renderer work that is in progress in this change series.
  throw engine::GpuError("the renderer is not built yet");
}

}  // namespace intent::app
