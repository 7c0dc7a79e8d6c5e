#pragma once
// A headless OpenGL 4.5 core context through EGL: no X server, no window, no surface.
// Every draw must target an FBO (the default framebuffer of a surfaceless context is
// incomplete).

#include <memory>
#include <string>

namespace hds {

class EglContext {
 public:
  // Tries, in order: EGL device platform with a hardware device (no EGL_MESA_device_software),
  // the device platform with Mesa's software device, then EGL_PLATFORM_SURFACELESS_MESA.
  // HDS_EGL_PLATFORM=device|surfaceless restricts the search to one platform.
  // On success the context is current on the calling thread. On failure returns null and
  // `error` lists every platform tried with the failing call and EGL error name.
  static std::unique_ptr<EglContext> Create(std::string* error);
  ~EglContext();

  EglContext(const EglContext&) = delete;
  EglContext& operator=(const EglContext&) = delete;

  // Makes the context current on the calling thread (Create already did so on its thread).
  bool MakeCurrent(std::string* error);
  void ReleaseCurrent();

  // Read once at creation, so they can be asked from any thread.
  std::string Vendor() const { return vendor_; }      // GL_VENDOR
  std::string Renderer() const { return renderer_; }  // GL_RENDERER, e.g. "llvmpipe (...)"
  std::string Version() const { return version_; }    // GL_VERSION
  int MajorVersion() const { return major_; }
  int MinorVersion() const { return minor_; }
  bool IsCoreProfile() const { return core_; }
  // "device (hardware)", "device (software)" or "surfaceless".
  std::string PlatformName() const { return platform_; }
  // True for a software rasterizer (llvmpipe, softpipe, swrast), whatever the platform.
  bool IsSoftware() const;

 private:
  EglContext() = default;

  void* display_ = nullptr;  // EGLDisplay
  void* context_ = nullptr;  // EGLContext
  std::string platform_;
  std::string vendor_;
  std::string renderer_;
  std::string version_;
  int major_ = 0;
  int minor_ = 0;
  bool core_ = false;
  bool softwareDevice_ = false;
};

// The name of an EGL error code ("EGL_BAD_MATCH"), or its hex value when unknown.
std::string EglErrorName(int code);

}  // namespace hds
