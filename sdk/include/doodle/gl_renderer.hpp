// Drawing the scene, its device part: the OpenGL 3.3 renderer of DrawLists and a headless EGL
// context with a framebuffer. What is drawn (draw lists, cameras, frames) is doodle/render.hpp.
#pragma once
#include <doodle/diagnostics.hpp>
#include <doodle/render.hpp>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace doodle {

// ---------------------------------------------------------------------------------------------
// [SECTION] OpenGL 3.3 core renderer (needs a current context; the editor's canvas shares it)
// ---------------------------------------------------------------------------------------------

// The pixel rectangle to draw into, in GL's convention (origin bottom-left of the framebuffer).
// pixel_ratio scales every width and dash (e.g. height / 720 so that videos look alike at any
// size, or the window's content scale).
struct View {
  int x = 0, y = 0, width = 0, height = 0;
  float pixel_ratio = 1;
  bool clear = true;  // fill the rectangle with the draw list's background first
};

// Draws DrawLists: thick anti-aliased round-capped lines as one instanced triangle-strip quad per
// segment (the coverage comes from the distance to the segment in the fragment shader), fills as
// triangles. Sets the blend, viewport and scissor state it needs; leaves program and VAO unbound.
class GlRenderer {
 public:
  // Compiles the shaders; fails with the GL info log. Needs a current GL 3.3 core context.
  static Result<std::unique_ptr<GlRenderer>> create();
  ~GlRenderer();  // the context that created it must be current
  GlRenderer(const GlRenderer&) = delete;
  GlRenderer& operator=(const GlRenderer&) = delete;

  void draw(const DrawList& list, const Camera2D& camera, const View& view);
  size_t last_segment_count() const { return segment_count_; }

 private:
  GlRenderer() = default;
  unsigned line_program_ = 0, fill_program_ = 0;
  unsigned line_vao_ = 0, line_vbo_ = 0, fill_vao_ = 0, fill_vbo_ = 0;
  int line_uniforms_[3] = {-1, -1, -1}, fill_uniforms_[2] = {-1, -1};
  std::vector<float> line_data_, fill_data_;  // reused every frame
  size_t line_capacity_ = 0, fill_capacity_ = 0, segment_count_ = 0;
};

// ---------------------------------------------------------------------------------------------
// [SECTION] Headless EGL context with a framebuffer (no display needed)
// ---------------------------------------------------------------------------------------------

// An OpenGL 3.3 core context on EGL: Mesa's surfaceless platform first, then EGL_EXT_platform_device,
// rendering into its own RGBA8 framebuffer object. Current on the creating thread after create().
class OffscreenContext {
 public:
  // Fails with a Diagnostic that says which EGL step failed and what to install or try.
  static Result<std::unique_ptr<OffscreenContext>> create(int width, int height);
  ~OffscreenContext();
  OffscreenContext(const OffscreenContext&) = delete;
  OffscreenContext& operator=(const OffscreenContext&) = delete;

  bool make_current();
  void bind_framebuffer();  // binds the FBO and sets the viewport to the whole of it
  int width() const { return width_; }
  int height() const { return height_; }
  View full_view(float pixel_ratio = 1) const { return View{0, 0, width_, height_, pixel_ratio, true}; }
  // Waits for rendering and reads the framebuffer as width*height*4 bytes RGBA, rows top to
  // bottom (image order). `rgba` is resized as needed and reused.
  void read_rgba(std::vector<uint8_t>& rgba);
  std::string platform() const { return platform_; }  // "surfaceless" or "device"
  std::string renderer() const;                       // GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"

 private:
  OffscreenContext() = default;
  void* display_ = nullptr;
  void* context_ = nullptr;
  unsigned fbo_ = 0, color_rb_ = 0;
  int width_ = 0, height_ = 0;
  std::string platform_;
  std::vector<uint8_t> bottom_up_;
};

}  // namespace doodle
