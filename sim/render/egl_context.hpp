#pragma once
// An off-screen OpenGL 3.3 core context through EGL, with no window, no X server and no
// surface (EGL_KHR_surfaceless_context): all drawing goes into framebuffer objects.
//
// Platforms, tried in this order for Platform::kAuto:
//   1. EGL device platform (EGL_EXT_platform_device) on a hardware device (a GPU);
//   2. Mesa's surfaceless platform (EGL_MESA_platform_surfaceless) — llvmpipe on a machine
//      without a GPU;
//   3. the default display (eglGetDisplay(EGL_DEFAULT_DISPLAY)).
// If none gives an OpenGL 3.3 core context, the constructor throws EglError with one message
// that names what failed and which Debian packages provide EGL + Mesa.
//
// The context is made current on the constructing thread; the renderer uses it from that
// thread only (makeCurrent() moves it to another thread).
#include <stdexcept>
#include <string>

namespace ppsbed::sim::render {

class EglError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class Platform { kAuto, kDevice, kSurfaceless, kDefault };

// "auto", "device", "surfaceless", "default" → Platform; throws std::invalid_argument.
Platform platformFromName(const std::string& name);

class EglContext {
 public:
  explicit EglContext(Platform platform = Platform::kAuto);
  ~EglContext();
  EglContext(const EglContext&) = delete;
  EglContext& operator=(const EglContext&) = delete;

  void makeCurrent() const;
  // "surfaceless", "device" or "default", and GL_RENDERER / GL_VERSION of the context.
  const std::string& platformName() const { return platform_name_; }
  const std::string& glRenderer() const { return gl_renderer_; }
  const std::string& glVersion() const { return gl_version_; }

 private:
  void* display_ = nullptr;  // EGLDisplay
  void* context_ = nullptr;  // EGLContext
  std::string platform_name_, gl_renderer_, gl_version_;
};

// The text appended to every EGL failure: what to install.
extern const char* const kEglPackagesHint;

}  // namespace ppsbed::sim::render
