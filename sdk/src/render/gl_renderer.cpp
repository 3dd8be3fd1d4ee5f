// The OpenGL 3.3 core renderer of DrawLists: one instanced quad per line segment whose fragment
// shader turns the distance to the segment into anti-aliased coverage (round caps and joins for
// free), and plain triangles for fills. No fixed-function GL.
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>

#include <doodle/gl_renderer.hpp>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include <cmath>
#include <string>

namespace doodle {

namespace {

constexpr const char* kLineVertex = R"(#version 330 core
layout(location = 0) in vec4 a_segment;  // p0.xy, p1.xy: metres relative to the camera centre
layout(location = 1) in vec4 a_color;
layout(location = 2) in vec4 a_style;    // half width px, dash start px, dash px, gap px
uniform float u_pixels_per_metre;
uniform vec2 u_half_viewport;
out vec2 v_local;                         // pixels: x along the segment from p0, y across
flat out vec4 v_color;
flat out vec4 v_style;
flat out float v_length;
void main() {
  vec2 p0 = a_segment.xy * u_pixels_per_metre;
  vec2 p1 = a_segment.zw * u_pixels_per_metre;
  vec2 d = p1 - p0;
  float len = length(d);
  vec2 dir = len > 1e-4 ? d / len : vec2(1.0, 0.0);
  vec2 normal = vec2(-dir.y, dir.x);
  float reach = a_style.x + 1.0;          // one pixel beyond the edge for the anti-aliasing ramp
  vec2 corner = vec2(float(gl_VertexID & 1), float(gl_VertexID >> 1));
  float along = mix(-reach, len + reach, corner.x);
  float across = mix(-reach, reach, corner.y);
  v_local = vec2(along, across);
  v_color = a_color;
  v_style = a_style;
  v_length = len;
  gl_Position = vec4((p0 + dir * along + normal * across) / u_half_viewport, 0.0, 1.0);
}
)";

constexpr const char* kLineFragment = R"(#version 330 core
in vec2 v_local;
flat in vec4 v_color;
flat in vec4 v_style;
flat in float v_length;
out vec4 frag_color;
void main() {
  float along = clamp(v_local.x, 0.0, v_length);
  float dist = length(vec2(v_local.x - along, v_local.y));
  float coverage = clamp(v_style.x - dist + 0.5, 0.0, 1.0);
  float dash = v_style.z, gap = v_style.w;
  if (dash > 0.0) {
    float period = dash + gap;
    float m = mod(v_style.y + along, period);
    float inside = max(min(m, dash - m), m - period);  // signed pixels into the nearest dash
    coverage *= clamp(inside + 0.5, 0.0, 1.0);
  }
  if (coverage <= 0.0) discard;
  frag_color = vec4(v_color.rgb, v_color.a * coverage);
}
)";

constexpr const char* kFillVertex = R"(#version 330 core
layout(location = 0) in vec2 a_position;  // metres relative to the camera centre
layout(location = 1) in vec4 a_color;
uniform float u_pixels_per_metre;
uniform vec2 u_half_viewport;
out vec4 v_color;
void main() {
  v_color = a_color;
  gl_Position = vec4(a_position * u_pixels_per_metre / u_half_viewport, 0.0, 1.0);
}
)";

constexpr const char* kFillFragment = R"(#version 330 core
in vec4 v_color;
out vec4 frag_color;
void main() { frag_color = v_color; }
)";

constexpr int kLineFloats = 12;  // per segment instance
constexpr int kFillFloats = 6;   // per vertex

std::string shader_log(GLuint shader) {
  GLint length = 0;
  glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
  std::string log(size_t(std::max(length, 1)), '\0');
  glGetShaderInfoLog(shader, length, nullptr, log.data());
  return log.c_str();
}

Result<GLuint> compile_program(const char* vertex_source, const char* fragment_source, const char* name) {
  GLuint shaders[2] = {glCreateShader(GL_VERTEX_SHADER), glCreateShader(GL_FRAGMENT_SHADER)};
  const char* sources[2] = {vertex_source, fragment_source};
  for (int i = 0; i < 2; ++i) {
    glShaderSource(shaders[i], 1, &sources[i], nullptr);
    glCompileShader(shaders[i]);
    GLint ok = GL_FALSE;
    glGetShaderiv(shaders[i], GL_COMPILE_STATUS, &ok);
    if (!ok) {
      std::string log = shader_log(shaders[i]);
      glDeleteShader(shaders[0]);
      glDeleteShader(shaders[1]);
      return make_error(std::string("render: ") + name + (i ? " fragment shader" : " vertex shader"), log);
    }
  }
  GLuint program = glCreateProgram();
  glAttachShader(program, shaders[0]);
  glAttachShader(program, shaders[1]);
  glLinkProgram(program);
  glDeleteShader(shaders[0]);
  glDeleteShader(shaders[1]);
  GLint ok = GL_FALSE;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (!ok) {
    GLint length = 0;
    glGetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
    std::string log(size_t(std::max(length, 1)), '\0');
    glGetProgramInfoLog(program, length, nullptr, log.data());
    glDeleteProgram(program);
    return make_error(std::string("render: ") + name + " program", log.c_str());
  }
  return program;
}

// Uploads `data` into `vbo`, growing it (orphaning the old storage) when it does not fit.
void upload(GLuint vbo, const std::vector<float>& data, size_t& capacity_bytes) {
  glBindBuffer(GL_ARRAY_BUFFER, vbo);
  size_t bytes = data.size() * sizeof(float);
  if (bytes > capacity_bytes) {
    capacity_bytes = std::max(bytes, capacity_bytes * 2);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(capacity_bytes), nullptr, GL_STREAM_DRAW);
  }
  if (bytes) glBufferSubData(GL_ARRAY_BUFFER, 0, GLsizeiptr(bytes), data.data());
}

void float_attribute(GLuint index, int size, int stride_floats, int offset_floats, bool per_instance) {
  glEnableVertexAttribArray(index);
  glVertexAttribPointer(index, size, GL_FLOAT, GL_FALSE, stride_floats * int(sizeof(float)),
                        reinterpret_cast<const void*>(size_t(offset_floats) * sizeof(float)));
  glVertexAttribDivisor(index, per_instance ? 1 : 0);
}

}  // namespace

Result<std::unique_ptr<GlRenderer>> GlRenderer::create() {
  const GLubyte* version = glGetString(GL_VERSION);
  if (!version) return make_error("render", "no current OpenGL context (create an OffscreenContext or a window first)");
  std::unique_ptr<GlRenderer> renderer(new GlRenderer());
  auto line = compile_program(kLineVertex, kLineFragment, "line");
  if (!line) return line.error();
  renderer->line_program_ = *line;
  auto fill = compile_program(kFillVertex, kFillFragment, "fill");
  if (!fill) return fill.error();
  renderer->fill_program_ = *fill;
  renderer->line_uniforms_[0] = glGetUniformLocation(*line, "u_pixels_per_metre");
  renderer->line_uniforms_[1] = glGetUniformLocation(*line, "u_half_viewport");
  renderer->fill_uniforms_[0] = glGetUniformLocation(*fill, "u_pixels_per_metre");
  renderer->fill_uniforms_[1] = glGetUniformLocation(*fill, "u_half_viewport");

  glGenVertexArrays(1, &renderer->line_vao_);
  glGenBuffers(1, &renderer->line_vbo_);
  glBindVertexArray(renderer->line_vao_);
  glBindBuffer(GL_ARRAY_BUFFER, renderer->line_vbo_);
  float_attribute(0, 4, kLineFloats, 0, true);
  float_attribute(1, 4, kLineFloats, 4, true);
  float_attribute(2, 4, kLineFloats, 8, true);

  glGenVertexArrays(1, &renderer->fill_vao_);
  glGenBuffers(1, &renderer->fill_vbo_);
  glBindVertexArray(renderer->fill_vao_);
  glBindBuffer(GL_ARRAY_BUFFER, renderer->fill_vbo_);
  float_attribute(0, 2, kFillFloats, 0, false);
  float_attribute(1, 4, kFillFloats, 2, false);
  glBindVertexArray(0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  if (GLenum error = glGetError(); error != GL_NO_ERROR)
    return make_error("render", "OpenGL error " + std::to_string(error) + " while setting up the renderer");
  return renderer;
}

GlRenderer::~GlRenderer() {
  if (line_vbo_) glDeleteBuffers(1, &line_vbo_);
  if (fill_vbo_) glDeleteBuffers(1, &fill_vbo_);
  if (line_vao_) glDeleteVertexArrays(1, &line_vao_);
  if (fill_vao_) glDeleteVertexArrays(1, &fill_vao_);
  if (line_program_) glDeleteProgram(line_program_);
  if (fill_program_) glDeleteProgram(fill_program_);
}

void GlRenderer::draw(const DrawList& list, const Camera2D& camera, const View& view) {
  if (view.width <= 0 || view.height <= 0) return;
  const double ppm = camera.pixels_per_metre;
  const float ratio = view.pixel_ratio > 0 ? view.pixel_ratio : 1.0f;
  auto relative = [&](Vec2 p) { return glm::vec2(p - camera.center); };

  // Segments: every path becomes count-1 segments (one zero-length segment for a dot).
  line_data_.clear();
  for (const DrawPath& path : list.paths) {
    auto pts = list.path_points(path);
    if (pts.empty()) continue;
    float half = 0.5f * path.width * ratio;
    float dash = path.dash * ratio, gap = path.gap * ratio;
    double along_px = pts[0].x * ppm;  // the dash pattern is anchored at world x = 0
    size_t segments = pts.size() == 1 ? 1 : pts.size() - 1;
    for (size_t i = 0; i < segments; ++i) {
      Vec2 a = pts[i], b = pts[std::min(i + 1, pts.size() - 1)];
      glm::vec2 ra = relative(a), rb = relative(b);
      float dash_start = dash > 0 ? float(std::fmod(along_px, double(dash + gap))) : 0.0f;
      if (dash_start < 0) dash_start += dash + gap;
      const float instance[kLineFloats] = {ra.x,         ra.y,         rb.x, rb.y,       path.color.r, path.color.g,
                                           path.color.b, path.color.a, half, dash_start, dash,         gap};
      line_data_.insert(line_data_.end(), instance, instance + kLineFloats);
      along_px += glm::length(b - a) * ppm;
    }
  }
  segment_count_ = line_data_.size() / kLineFloats;

  fill_data_.clear();
  for (const DrawFill& fill : list.fills) {
    auto pts = list.fill_points(fill);
    for (size_t i = 1; i + 1 < pts.size(); ++i) {
      for (Vec2 p : {pts[0], pts[i], pts[i + 1]}) {
        glm::vec2 r = relative(p);
        const float vertex[kFillFloats] = {r.x, r.y, fill.color.r, fill.color.g, fill.color.b, fill.color.a};
        fill_data_.insert(fill_data_.end(), vertex, vertex + kFillFloats);
      }
    }
  }

  glViewport(view.x, view.y, view.width, view.height);
  glEnable(GL_SCISSOR_TEST);
  glScissor(view.x, view.y, view.width, view.height);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  if (view.clear) {
    glClearColor(list.background.r, list.background.g, list.background.b, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
  }
  glEnable(GL_BLEND);
  glBlendEquation(GL_FUNC_ADD);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  const float half_viewport[2] = {0.5f * float(view.width), 0.5f * float(view.height)};

  if (!fill_data_.empty()) {
    upload(fill_vbo_, fill_data_, fill_capacity_);
    glUseProgram(fill_program_);
    glUniform1f(fill_uniforms_[0], float(ppm));
    glUniform2fv(fill_uniforms_[1], 1, half_viewport);
    glBindVertexArray(fill_vao_);
    glDrawArrays(GL_TRIANGLES, 0, GLsizei(fill_data_.size() / kFillFloats));
  }
  if (segment_count_) {
    upload(line_vbo_, line_data_, line_capacity_);
    glUseProgram(line_program_);
    glUniform1f(line_uniforms_[0], float(ppm));
    glUniform2fv(line_uniforms_[1], 1, half_viewport);
    glBindVertexArray(line_vao_);
    glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, GLsizei(segment_count_));
  }
  glBindVertexArray(0);
  glUseProgram(0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  glDisable(GL_SCISSOR_TEST);
}

}  // namespace doodle
