#include "delegate/egl_context.h"

#include <epoxy/egl.h>
#include <epoxy/gl.h>

#include <cstdlib>
#include <cstring>
#include <map>
#include <sstream>
#include <vector>

#if defined(__SANITIZE_ADDRESS__)
#define HDS_ADDRESS_SANITIZER 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define HDS_ADDRESS_SANITIZER 1
#endif
#endif
#ifdef HDS_ADDRESS_SANITIZER
#include <dlfcn.h>
#include <link.h>
#endif

namespace hds {
namespace {

// Live contexts per display: EGL returns one display per device, shared by every renderer of
// the process, so only its last user may terminate it.
std::map<EGLDisplay, int>& DisplayUsers() {
  static std::map<EGLDisplay, int> users;
  return users;
}

void TerminateIfUnused(EGLDisplay display) {
  if (!DisplayUsers().count(display)) eglTerminate(display);
}

#ifdef HDS_ADDRESS_SANITIZER
// Sanitizer builds only. LeakSanitizer scans memory at exit, after eglTerminate (or Mesa's own
// atexit handler) has dlclose()d the GL driver: whatever the driver's globals still pointed to
// then looks leaked, allocated from code that no longer has a name (2 x 56 bytes in every
// process that drew on llvmpipe, Mesa 22.3). Marking the loaded driver RTLD_NODELETE keeps its
// globals mapped and scanned, so the leak check stays exact without suppressing anything.
void KeepGlDriverLoaded() {
  std::vector<std::string> drivers;
  dl_iterate_phdr(
      [](dl_phdr_info* info, size_t, void* out) {
        const char* name = info->dlpi_name;
        if (name && (std::strstr(name, "_dri.so") || std::strstr(name, "libgallium")))
          static_cast<std::vector<std::string>*>(out)->push_back(name);
        return 0;
      },
      &drivers);
  // The handles stay open on purpose: RTLD_NOLOAD only takes a reference to what is loaded.
  for (const std::string& d : drivers) dlopen(d.c_str(), RTLD_NOW | RTLD_NOLOAD | RTLD_NODELETE);
}
#else
void KeepGlDriverLoaded() {}
#endif

bool HasExtension(const char* extensions, const char* name) {
  if (!extensions) return false;
  const size_t length = std::strlen(name);
  for (const char* p = extensions; (p = std::strstr(p, name)); p += length) {
    const bool startsWord = p == extensions || p[-1] == ' ';
    const bool endsWord = p[length] == ' ' || p[length] == '\0';
    if (startsWord && endsWord) return true;
  }
  return false;
}

std::string GlString(GLenum name) {
  const GLubyte* s = glGetString(name);
  return s ? reinterpret_cast<const char*>(s) : "";
}

struct Candidate {
  EGLenum platform = 0;
  void* native = nullptr;  // EGLDeviceEXT for the device platform
  std::string platformName;
  std::string description;  // for error messages: device index and DRM file
  bool software = false;
};

// The device platform's devices, hardware ones first: on a GPU machine the NVIDIA (or Mesa
// hardware) device wins over llvmpipe without any configuration.
void AddDeviceCandidates(const char* clientExtensions, std::vector<Candidate>* out,
                         std::ostringstream* log) {
  const bool enumerates = HasExtension(clientExtensions, "EGL_EXT_device_enumeration") ||
                          HasExtension(clientExtensions, "EGL_EXT_device_base");
  if (!enumerates || !HasExtension(clientExtensions, "EGL_EXT_platform_device")) {
    *log << "  device platform: EGL_EXT_device_enumeration/EGL_EXT_platform_device missing\n";
    return;
  }
  EGLint count = 0;
  if (!eglQueryDevicesEXT(0, nullptr, &count) || count <= 0) {
    *log << "  device platform: eglQueryDevicesEXT found no device (" << EglErrorName(eglGetError())
         << ")\n";
    return;
  }
  std::vector<EGLDeviceEXT> devices(count);
  eglQueryDevicesEXT(count, devices.data(), &count);
  std::vector<Candidate> hardware, software;
  for (EGLint i = 0; i < count; ++i) {
    const char* extensions = eglQueryDeviceStringEXT(devices[i], EGL_EXTENSIONS);
    Candidate c;
    c.platform = EGL_PLATFORM_DEVICE_EXT;
    c.native = devices[i];
    c.software = HasExtension(extensions, "EGL_MESA_device_software");
    c.platformName = c.software ? "device (software)" : "device (hardware)";
    c.description = "device " + std::to_string(i);
    if (HasExtension(extensions, "EGL_EXT_device_drm")) {
      if (const char* file = eglQueryDeviceStringEXT(devices[i], EGL_DRM_DEVICE_FILE_EXT))
        c.description += std::string(" ") + file;
    }
    (c.software ? software : hardware).push_back(c);
  }
  out->insert(out->end(), hardware.begin(), hardware.end());
  out->insert(out->end(), software.begin(), software.end());
}

void AddSurfacelessCandidate(const char* clientExtensions, std::vector<Candidate>* out,
                             std::ostringstream* log) {
  if (!HasExtension(clientExtensions, "EGL_MESA_platform_surfaceless")) {
    *log << "  surfaceless: EGL_MESA_platform_surfaceless missing\n";
    return;
  }
  Candidate c;
  c.platform = EGL_PLATFORM_SURFACELESS_MESA;
  c.platformName = "surfaceless";
  c.description = "surfaceless";
  out->push_back(c);
}

}  // namespace

std::string EglErrorName(int code) {
  switch (code) {
    case EGL_SUCCESS:
      return "EGL_SUCCESS";
    case EGL_NOT_INITIALIZED:
      return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS:
      return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC:
      return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE:
      return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG:
      return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT:
      return "EGL_BAD_CONTEXT";
    case EGL_BAD_CURRENT_SURFACE:
      return "EGL_BAD_CURRENT_SURFACE";
    case EGL_BAD_DISPLAY:
      return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH:
      return "EGL_BAD_MATCH";
    case EGL_BAD_NATIVE_PIXMAP:
      return "EGL_BAD_NATIVE_PIXMAP";
    case EGL_BAD_NATIVE_WINDOW:
      return "EGL_BAD_NATIVE_WINDOW";
    case EGL_BAD_PARAMETER:
      return "EGL_BAD_PARAMETER";
    case EGL_BAD_SURFACE:
      return "EGL_BAD_SURFACE";
    case EGL_CONTEXT_LOST:
      return "EGL_CONTEXT_LOST";
    case EGL_BAD_DEVICE_EXT:
      return "EGL_BAD_DEVICE_EXT";
  }
  std::ostringstream s;
  s << "EGL error 0x" << std::hex << code;
  return s.str();
}

std::unique_ptr<EglContext> EglContext::Create(std::string* error) {
  std::ostringstream log;
  const char* requested = std::getenv("HDS_EGL_PLATFORM");
  const std::string mode = requested ? requested : "";
  if (!mode.empty() && mode != "device" && mode != "surfaceless") {
    if (error) *error = "HDS_EGL_PLATFORM='" + mode + "' is not one of: device, surfaceless";
    return nullptr;
  }
  const char* clientExtensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (!HasExtension(clientExtensions, "EGL_EXT_platform_base")) {
    if (error)
      *error = "EGL has no EGL_EXT_platform_base client extension (" + EglErrorName(eglGetError()) +
               "); is libEGL (glvnd + Mesa) installed?";
    return nullptr;
  }

  std::vector<Candidate> candidates;
  if (mode.empty() || mode == "device") AddDeviceCandidates(clientExtensions, &candidates, &log);
  if (mode.empty() || mode == "surfaceless")
    AddSurfacelessCandidate(clientExtensions, &candidates, &log);

  for (const Candidate& c : candidates) {
    // Reports which call failed on this candidate and moves on to the next one.
    auto fail = [&](EGLDisplay display, const char* what) {
      log << "  " << c.platformName << " [" << c.description << "]: " << what << " failed ("
          << EglErrorName(eglGetError()) << ")\n";
      if (display != EGL_NO_DISPLAY) TerminateIfUnused(display);
    };
    EGLDisplay display = eglGetPlatformDisplayEXT(c.platform, c.native, nullptr);
    if (display == EGL_NO_DISPLAY) {
      fail(display, "eglGetPlatformDisplayEXT");
      continue;
    }
    EGLint eglMajor = 0, eglMinor = 0;
    if (!eglInitialize(display, &eglMajor, &eglMinor)) {
      fail(EGL_NO_DISPLAY, "eglInitialize");
      continue;
    }
    KeepGlDriverLoaded();
    if (!eglBindAPI(EGL_OPENGL_API)) {
      fail(display, "eglBindAPI(EGL_OPENGL_API)");
      continue;
    }
    const char* displayExtensions = eglQueryString(display, EGL_EXTENSIONS);
    if (!HasExtension(displayExtensions, "EGL_KHR_surfaceless_context")) {
      log << "  " << c.platformName << " [" << c.description
          << "]: EGL_KHR_surfaceless_context missing\n";
      TerminateIfUnused(display);
      continue;
    }
    EGLConfig config = EGL_NO_CONFIG_KHR;
    if (!HasExtension(displayExtensions, "EGL_KHR_no_config_context")) {
      const EGLint configAttributes[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE,
                                         EGL_DONT_CARE, EGL_NONE};
      EGLint found = 0;
      if (!eglChooseConfig(display, configAttributes, &config, 1, &found) || found < 1) {
        fail(display, "eglChooseConfig (no EGL_KHR_no_config_context)");
        continue;
      }
    }
    const EGLint contextAttributes[] = {EGL_CONTEXT_MAJOR_VERSION,
                                        4,
                                        EGL_CONTEXT_MINOR_VERSION,
                                        5,
                                        EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                        EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                        EGL_NONE};
    EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, contextAttributes);
    if (context == EGL_NO_CONTEXT) {
      fail(display, "eglCreateContext(OpenGL 4.5 core)");
      continue;
    }
    if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context)) {
      eglDestroyContext(display, context);
      fail(display, "eglMakeCurrent(EGL_NO_SURFACE)");
      continue;
    }

    std::unique_ptr<EglContext> result(new EglContext());
    result->display_ = display;
    result->context_ = context;
    ++DisplayUsers()[display];
    result->platform_ = c.platformName;
    result->softwareDevice_ = c.software;
    GLint major = 0, minor = 0, profile = 0;
    glGetIntegerv(GL_MAJOR_VERSION, &major);
    glGetIntegerv(GL_MINOR_VERSION, &minor);
    glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &profile);
    result->major_ = major;
    result->minor_ = minor;
    result->core_ = (profile & GL_CONTEXT_CORE_PROFILE_BIT) != 0;
    result->vendor_ = GlString(GL_VENDOR);
    result->renderer_ = GlString(GL_RENDERER);
    result->version_ = GlString(GL_VERSION);
    if (major * 10 + minor < 45) {
      log << "  " << c.platformName << " [" << c.description << "]: got OpenGL " << major << "."
          << minor << " (" << result->renderer_ << "), need 4.5 core\n";
      continue;  // the destructor releases this display
    }
    return result;
  }
  if (error) {
    *error = "no headless OpenGL 4.5 core context could be created";
    if (!mode.empty()) *error += " (HDS_EGL_PLATFORM=" + mode + ")";
    *error += "; tried:\n" + log.str();
    if (candidates.empty()) *error += "  (no EGL platform available)\n";
  }
  return nullptr;
}

EglContext::~EglContext() {
  if (!display_) return;
  if (eglGetCurrentContext() == context_)
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  if (context_) eglDestroyContext(display_, context_);
  // EGL hands every context of a device the same display: terminating it while another
  // renderer of this process still uses it would pull that renderer's context away.
  if (--DisplayUsers()[display_] <= 0) {
    DisplayUsers().erase(display_);
    eglTerminate(display_);
    if (eglGetCurrentContext() == EGL_NO_CONTEXT) eglReleaseThread();
  }
}

bool EglContext::MakeCurrent(std::string* error) {
  if (eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_)) return true;
  if (error) *error = "eglMakeCurrent failed (" + EglErrorName(eglGetError()) + ")";
  return false;
}

void EglContext::ReleaseCurrent() {
  eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
}

bool EglContext::IsSoftware() const {
  if (softwareDevice_) return true;
  for (const char* name : {"llvmpipe", "softpipe", "swrast", "SWR"}) {
    if (renderer_.find(name) != std::string::npos) return true;
  }
  return false;
}

}  // namespace hds
