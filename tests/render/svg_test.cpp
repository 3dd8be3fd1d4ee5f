// draw_list_svg: the pictures in the docs and the gesture sheet are the same shapes the GL
// renderer draws, placed by the same camera.
#include <doodle/render.hpp>
#include <gtest/gtest.h>

#include <regex>
#include <string>

namespace doodle {
namespace {

size_t count(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(Svg, EveryPathFillAndLabelIsWrittenWhereTheCameraPutsIt) {
  DrawList list;
  std::vector<Vec2> line = {{0, 0}, {1, 0}}, dot = {{0.5, 0.5}}, fill = {{0, 0}, {1, 0}, {1, -1}};
  list.add_path(line, rgb_hex(0xff0000), 2, DrawRole::ground);
  list.add_path(dot, rgb_hex(0x00ff00, 0.5f), 6, DrawRole::playhead);
  int dashed = list.add_path(line, rgb_hex(0x0000ff), 2, DrawRole::jump_line);
  list.paths[size_t(dashed)].dash = 10, list.paths[size_t(dashed)].gap = 5;
  list.add_fill(fill, rgb_hex(0x101010), DrawRole::ground_fill);
  Camera2D camera{{0.5, 0}, 100};
  SvgText label{{0.5, 0.5}, "a < b & \"c\""};
  std::string svg = draw_list_svg(list, camera, 200, 100, 2.0f, std::span<const SvgText>(&label, 1));

  EXPECT_EQ(svg.rfind("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"200\" height=\"100\"", 0), 0u);
  EXPECT_EQ(count(svg, "<polyline"), 2u);
  EXPECT_EQ(count(svg, "<circle"), 1u);
  EXPECT_EQ(count(svg, "<polygon"), 1u);
  // World (0, 0) is the pixel centre (100, 50); (1, 0) is 100 px right; widths double.
  EXPECT_NE(svg.find("data-role=\"ground\" points=\"50.0,50.0 150.0,50.0 \""), std::string::npos) << svg;
  EXPECT_NE(svg.find("stroke=\"#ff0000\" stroke-width=\"4.0\""), std::string::npos) << svg;
  EXPECT_NE(svg.find("cx=\"100.0\" cy=\"0.0\" r=\"6.0\" fill=\"#00ff00\" fill-opacity=\"0.500\""), std::string::npos)
      << svg;
  EXPECT_NE(svg.find("stroke-dasharray=\"20.0 10.0\""), std::string::npos) << svg;
  EXPECT_NE(svg.find(">a &lt; b &amp; &quot;c&quot;</text>"), std::string::npos) << svg;
  EXPECT_EQ(svg.substr(svg.size() - 7), "</svg>\n");
}

}  // namespace
}  // namespace doodle
