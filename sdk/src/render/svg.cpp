// A DrawList written as SVG: the same world-space shapes the GL renderer draws, for pictures in
// documentation and for tools without OpenGL. Pure text output, no GL.
#include <doodle/render.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace doodle {
namespace {

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f", std::abs(v) < 0.05 ? 0.0 : v);
  return text;
}

std::string color_attributes(const char* what, Rgba c) {
  auto byte = [](float v) { return int(std::lround(std::clamp(v, 0.0f, 1.0f) * 255)); };
  char text[96];
  std::snprintf(text, sizeof text, " %s=\"#%02x%02x%02x\"", what, byte(c.r), byte(c.g), byte(c.b));
  std::string out = text;
  if (c.a < 1) {
    std::snprintf(text, sizeof text, " %s-opacity=\"%.3f\"", what, std::clamp(c.a, 0.0f, 1.0f));
    out += text;
  }
  return out;
}

std::string escaped(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '&') out += "&amp;";
    else if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '"') out += "&quot;";
    else out += c;
  }
  return out;
}

}  // namespace

std::string draw_list_svg(const DrawList& list, const Camera2D& camera, int width, int height, float pixel_ratio,
                          std::span<const SvgText> texts) {
  auto pixel = [&](Vec2 world) { return camera.world_to_pixel(world, width, height); };
  std::string out = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + std::to_string(width) + "\" height=\"" +
                    std::to_string(height) + "\" viewBox=\"0 0 " + std::to_string(width) + " " +
                    std::to_string(height) + "\">\n";
  out += "<rect width=\"100%\" height=\"100%\"" + color_attributes("fill", list.background) + "/>\n";
  for (const DrawFill& fill : list.fills) {
    out += "<polygon data-role=\"" + std::string(to_string(fill.role)) + "\" points=\"";
    for (Vec2 p : list.fill_points(fill)) out += number(pixel(p).x) + "," + number(pixel(p).y) + " ";
    out += "\"" + color_attributes("fill", fill.color) + "/>\n";
  }
  for (const DrawPath& path : list.paths) {
    auto points = list.path_points(path);
    float w = path.width * pixel_ratio;
    std::string role = " data-role=\"" + std::string(to_string(path.role)) + "\"";
    if (points.size() == 1) {  // a dot
      Vec2 c = pixel(points[0]);
      out += "<circle" + role + " cx=\"" + number(c.x) + "\" cy=\"" + number(c.y) + "\" r=\"" + number(w / 2) + "\"" +
             color_attributes("fill", path.color) + "/>\n";
      continue;
    }
    out += "<polyline" + role + " points=\"";
    for (Vec2 p : points) out += number(pixel(p).x) + "," + number(pixel(p).y) + " ";
    out += "\" fill=\"none\"" + color_attributes("stroke", path.color) + " stroke-width=\"" + number(w) +
           "\" stroke-linecap=\"round\" stroke-linejoin=\"round\"";
    if (path.dash > 0)
      out += " stroke-dasharray=\"" + number(path.dash * pixel_ratio) + " " + number(path.gap * pixel_ratio) + "\"";
    out += "/>\n";
  }
  for (const SvgText& text : texts) {
    Vec2 at = pixel(text.at);
    out += "<text x=\"" + number(at.x) + "\" y=\"" + number(at.y) + "\" font-family=\"DejaVu Sans, sans-serif\"" +
           " font-size=\"" + number(text.size * pixel_ratio) + "\" text-anchor=\"middle\"" +
           color_attributes("fill", text.color) + ">" + escaped(text.text) + "</text>\n";
  }
  out += "</svg>\n";
  return out;
}

}  // namespace doodle
