// A headless OpenGL 3.3 core context: EGL on Mesa's surfaceless platform (or an EGL device when
// that is missing), rendering into a framebuffer object that is read back as RGBA rows.
#define GL_GLEXT_PROTOTYPES 1
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/gl.h>
#include <GL/glext.h>

#include <doodle/gl_renderer.hpp>

#include <cstring>

#if defined(__SANITIZE_ADDRESS__)
#include <sanitizer/lsan_interface.h>
#define DOODLE_LSAN_IGNORE_BEGIN() __lsan_disable()
#define DOODLE_LSAN_IGNORE_END() __lsan_enable()
#else
#define DOODLE_LSAN_IGNORE_BEGIN() (void)0
#define DOODLE_LSAN_IGNORE_END() (void)0
#endif
#include <mutex>

namespace doodle {

namespace {

// The EGL display is process-wide and stays initialized once opened: eglTerminate would unload the
// driver (Mesa leaks what it allocated in eglInitialize then), and the next context would pay for
// loading it again. Contexts are created and destroyed as usual.
std::mutex display_mutex;

std::string egl_error_name(EGLint error) {
  switch (error) {
    case EGL_SUCCESS: return "EGL_SUCCESS";
    case EGL_NOT_INITIALIZED: return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS: return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC: return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE: return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG: return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT: return "EGL_BAD_CONTEXT";
    case EGL_BAD_DISPLAY: return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH: return "EGL_BAD_MATCH";
    case EGL_BAD_PARAMETER: return "EGL_BAD_PARAMETER";
    default: return "EGL error " + std::to_string(error);
  }
}

bool has_extension(const char* list, const char* name) {
  if (!list) return false;
  size_t n = std::strlen(name);
  for (const char* p = list; (p = std::strstr(p, name)); p += n)
    if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
  return false;
}

struct OpenedDisplay {
  EGLDisplay display = EGL_NO_DISPLAY;
  std::string platform;
};

// Surfaceless Mesa first, then the first EGL device. `tried` collects why each one failed.
OpenedDisplay open_display(std::string& tried) {
  const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (!client) {
    tried = "EGL has no client extensions (is libEGL from libglvnd with Mesa installed? apt-get install libegl1 libegl-mesa0)";
    return {};
  }
  auto initialize = [&](EGLDisplay display, const char* name) -> bool {
    if (display == EGL_NO_DISPLAY) {
      tried += std::string(tried.empty() ? "" : "; ") + name + ": no display (" + egl_error_name(eglGetError()) + ")";
      return false;
    }
    EGLint major = 0, minor = 0;
    if (!eglInitialize(display, &major, &minor)) {
      tried += std::string(tried.empty() ? "" : "; ") + name + ": eglInitialize failed (" + egl_error_name(eglGetError()) + ")";
      return false;
    }
    return true;
  };
  if (has_extension(client, "EGL_MESA_platform_surfaceless")) {
    EGLDisplay display = eglGetPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (initialize(display, "surfaceless")) return {display, "surfaceless"};
  } else {
    tried = "surfaceless: EGL_MESA_platform_surfaceless not offered";
  }
  if (has_extension(client, "EGL_EXT_platform_device")) {
    auto query_devices = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
    EGLDeviceEXT devices[8];
    EGLint count = 0;
    if (query_devices && query_devices(8, devices, &count) && count > 0) {
      for (EGLint i = 0; i < count; ++i) {
        EGLDisplay display = eglGetPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr);
        if (initialize(display, "device")) return {display, "device"};
      }
    } else {
      tried += "; device: no EGL devices";
    }
  } else {
    tried += "; device: EGL_EXT_platform_device not offered";
  }
  return {};
}

}  // namespace

Result<std::unique_ptr<OffscreenContext>> OffscreenContext::create(int width, int height) {
  if (width <= 0 || height <= 0 || width > 16384 || height > 16384)
    return make_error("render", "frame size " + std::to_string(width) + "x" + std::to_string(height) +
                                    " is outside 1x1 .. 16384x16384");
  static OpenedDisplay opened;
  static std::string tried;
  {
    std::lock_guard lock(display_mutex);
    if (opened.display == EGL_NO_DISPLAY && tried.empty()) {
      // Mesa's driver keeps once-per-process state from eglInitialize that it never frees (seen by
      // LeakSanitizer as a leak with a stack it cannot unwind); it is not ours to free.
      DOODLE_LSAN_IGNORE_BEGIN();
      opened = open_display(tried);
      DOODLE_LSAN_IGNORE_END();
    }
    if (opened.display == EGL_NO_DISPLAY) {
      if (tried.empty()) tried = "no EGL display";
      return make_error("render", "no headless OpenGL: " + tried);
    }
  }
  EGLDisplay display = opened.display;
  std::unique_ptr<OffscreenContext> self(new OffscreenContext());
  self->display_ = display;
  self->platform_ = opened.platform;
  auto fail = [&](const std::string& step) -> Diagnostic {
    return make_error("render", "headless OpenGL (" + opened.platform + "): " + step + " (" +
                                    egl_error_name(eglGetError()) + ")");
  };
  if (!eglBindAPI(EGL_OPENGL_API)) return fail("desktop OpenGL is not available through EGL");
  // Surfaceless contexts need no surface type; ask with none first, then the usual pbuffer one.
  const EGLint surface_types[2] = {0, EGL_PBUFFER_BIT};
  EGLConfig config = nullptr;
  EGLint found = 0;
  for (EGLint surface_type : surface_types) {
    const EGLint attributes[] = {EGL_SURFACE_TYPE, surface_type, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
                                 EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_NONE};
    if (eglChooseConfig(display, attributes, &config, 1, &found) && found > 0) break;
  }
  if (found <= 0) return fail("no EGL config renders desktop OpenGL");
  const EGLint context_attributes[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
                                       EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                       EGL_NONE};
  EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, context_attributes);
  if (context == EGL_NO_CONTEXT) return fail("no OpenGL 3.3 core context");
  self->context_ = context;
  if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context))
    return fail("the context cannot be made current without a surface");

  self->width_ = width;
  self->height_ = height;
  glGenFramebuffers(1, &self->fbo_);
  glGenRenderbuffers(1, &self->color_rb_);
  glBindRenderbuffer(GL_RENDERBUFFER, self->color_rb_);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
  glBindFramebuffer(GL_FRAMEBUFFER, self->fbo_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, self->color_rb_);
  GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE)
    return make_error("render", "the offscreen framebuffer is incomplete (status " + std::to_string(status) + ")");
  self->bind_framebuffer();
  return self;
}

OffscreenContext::~OffscreenContext() {
  EGLDisplay display = display_;
  if (!display) return;
  if (context_) {
    if (eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context_)) {
      if (color_rb_) glDeleteRenderbuffers(1, &color_rb_);
      if (fbo_) glDeleteFramebuffers(1, &fbo_);
    }
    eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(display, context_);
  }
}

bool OffscreenContext::make_current() {
  return eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_) == EGL_TRUE;
}

void OffscreenContext::bind_framebuffer() {
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glViewport(0, 0, width_, height_);
}

void OffscreenContext::read_rgba(std::vector<uint8_t>& rgba) {
  const size_t row = size_t(width_) * 4;
  rgba.resize(row * size_t(height_));
  bottom_up_.resize(rgba.size());
  glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, bottom_up_.data());
  for (int y = 0; y < height_; ++y)
    std::memcpy(rgba.data() + size_t(y) * row, bottom_up_.data() + size_t(height_ - 1 - y) * row, row);
}

std::string OffscreenContext::renderer() const {
  const GLubyte* name = glGetString(GL_RENDERER);
  return name ? reinterpret_cast<const char*>(name) : "";
}

}  // namespace doodle
