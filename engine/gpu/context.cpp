#include "engine/gpu/context.hpp"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/glcorearb.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <utility>
#include <vector>

#include "engine/gpu/context_checks.hpp"
#include "engine/gpu/gl_error.hpp"

namespace intent::engine {
namespace {

std::string eglErrorName(EGLint code) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "EGL error 0x%04X", code);
  return buffer;
}

// Live contexts per EGL display: EGL returns the same display to every lookup of a platform and
// device, and eglTerminate ends every context on it, so only the last context terminates it.
gpu_checks::DisplayReferences& displayReferences() {
  static gpu_checks::DisplayReferences references;
  return references;
}

// Terminates `display` unless another live context still uses it.
void terminateUnlessShared(EGLDisplay display) {
  if (displayReferences().count(display) == 0) eglTerminate(display);
}

bool hasExtension(const char* list, const char* name) {
  if (list == nullptr) return false;
  const size_t n = std::strlen(name);
  for (const char* p = list; (p = std::strstr(p, name)) != nullptr; p += n) {
    if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
  }
  return false;
}

// Initialises `display` and creates a 4.5 core context on it; returns "" or why it failed.
std::string createOn(EGLDisplay display, EGLContext& context) {
  if (display == EGL_NO_DISPLAY) return "no display";
  EGLint major = 0, minor = 0;
  if (!eglInitialize(display, &major, &minor))
    return "eglInitialize: " + eglErrorName(eglGetError());
  if (!eglBindAPI(EGL_OPENGL_API)) return "eglBindAPI(OpenGL): " + eglErrorName(eglGetError());
  const EGLint attributes[] = {EGL_CONTEXT_MAJOR_VERSION,
                               4,
                               EGL_CONTEXT_MINOR_VERSION,
                               5,
                               EGL_CONTEXT_OPENGL_PROFILE_MASK,
                               EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                               EGL_NONE};
  context = eglCreateContext(display, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attributes);
  if (context == EGL_NO_CONTEXT) {
    const EGLint error = eglGetError();
    terminateUnlessShared(display);
    return "eglCreateContext(OpenGL 4.5 core): " + eglErrorName(error);
  }
  if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context)) {
    const EGLint error = eglGetError();
    eglDestroyContext(display, context);
    terminateUnlessShared(display);
    context = EGL_NO_CONTEXT;
    return "eglMakeCurrent(surfaceless): " + eglErrorName(error);
  }
  // The context is current: it must answer GL_VERSION with 4.5 or later.
  const char* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  const auto parsed = gpu_checks::parseGlVersion(version);
  if (!parsed || !gpu_checks::atLeast45(*parsed)) {
    const std::string shown = version ? std::string("'") + version + "'" : "NULL";
    eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(display, context);
    terminateUnlessShared(display);
    context = EGL_NO_CONTEXT;
    return "GL_VERSION is " + shown + ", need OpenGL 4.5 or later";
  }
  return "";
}

// The first EGL device that is not a software rasteriser, or EGL_NO_DISPLAY.
EGLDisplay hardwareDeviceDisplay(std::string& why) {
  const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (!hasExtension(client, "EGL_EXT_platform_device")) {
    why = "EGL_EXT_platform_device not offered";
    return EGL_NO_DISPLAY;
  }
  auto query_devices =
      reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
  auto query_string = reinterpret_cast<PFNEGLQUERYDEVICESTRINGEXTPROC>(
      eglGetProcAddress("eglQueryDeviceStringEXT"));
  auto get_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
      eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (!query_devices || !query_string || !get_display) {
    why = "device query entry points missing";
    return EGL_NO_DISPLAY;
  }
  EGLint count = 0;
  if (!query_devices(0, nullptr, &count) || count == 0) {
    why = "no EGL devices";
    return EGL_NO_DISPLAY;
  }
  std::vector<EGLDeviceEXT> devices(count);
  query_devices(count, devices.data(), &count);
  for (EGLDeviceEXT device : devices) {
    // Mesa marks its CPU rasteriser with EGL_MESA_device_software: that one is reached
    // through the surfaceless platform instead.
    if (hasExtension(query_string(device, EGL_EXTENSIONS), "EGL_MESA_device_software")) continue;
    return get_display(EGL_PLATFORM_DEVICE_EXT, device, nullptr);
  }
  why = std::to_string(count) + " EGL device(s), all software";
  return EGL_NO_DISPLAY;
}

EGLDisplay surfacelessDisplay(std::string& why) {
  const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (!hasExtension(client, "EGL_MESA_platform_surfaceless")) {
    why = "EGL_MESA_platform_surfaceless not offered";
    return EGL_NO_DISPLAY;
  }
  auto get_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
      eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (!get_display) {
    why = "eglGetPlatformDisplayEXT missing";
    return EGL_NO_DISPLAY;
  }
  return get_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
}

}  // namespace

GlContext::GlContext() {
  const char* forced = std::getenv("INTENT_EGL_PLATFORM");
  const std::string only = forced ? forced : "";
  if (!only.empty() && only != "device" && only != "surfaceless") {
    throw GpuError("INTENT_EGL_PLATFORM must be 'device' or 'surfaceless', not '" + only + "'");
  }
  std::string report;
  for (const char* platform : {"device", "surfaceless"}) {
    if (!only.empty() && only != platform) continue;
    std::string why;
    EGLDisplay display =
        std::strcmp(platform, "device") == 0 ? hardwareDeviceDisplay(why) : surfacelessDisplay(why);
    EGLContext context = EGL_NO_CONTEXT;
    // A lookup may fail without saying why: a null display is a failure all the same.
    why = gpu_checks::displayFailure(display, why, eglErrorName(eglGetError()));
    if (why.empty()) why = createOn(display, context);
    if (why.empty()) {
      displayReferences().acquire(display);
      display_ = display;
      context_ = context;
      platform_ = platform;
      const char* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
      renderer_ = renderer ? renderer : "unknown renderer";
      version_ = reinterpret_cast<const char*>(glGetString(GL_VERSION));  // checked by createOn
      return;
    }
    report += std::string(report.empty() ? "" : "; ") + platform + ": " + why;
  }
  throw GpuError("cannot create a headless OpenGL 4.5 core context (tried " + report +
                 "); on Debian install libegl-mesa0 and libgl1-mesa-dri");
}

GlContext::~GlContext() {
  release();
}

GlContext::GlContext(GlContext&& other) noexcept
    : display_(std::exchange(other.display_, nullptr)),
      context_(std::exchange(other.context_, nullptr)),
      platform_(std::move(other.platform_)),
      renderer_(std::move(other.renderer_)),
      version_(std::move(other.version_)) {}

GlContext& GlContext::operator=(GlContext&& other) noexcept {
  if (this != &other) {
    release();
    display_ = std::exchange(other.display_, nullptr);
    context_ = std::exchange(other.context_, nullptr);
    platform_ = std::move(other.platform_);
    renderer_ = std::move(other.renderer_);
    version_ = std::move(other.version_);
  }
  return *this;
}

void GlContext::makeCurrent() const {
  if (display_ == nullptr || context_ == nullptr)
    throw GpuError("makeCurrent on a moved-from GlContext");
  if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_))
    throw GpuError("eglMakeCurrent: " + eglErrorName(eglGetError()));
}

void GlContext::release() noexcept {
  if (display_ == nullptr) return;
  eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  if (context_ != nullptr) eglDestroyContext(display_, context_);
  if (displayReferences().release(display_)) eglTerminate(display_);
  display_ = context_ = nullptr;
}

}  // namespace intent::engine
