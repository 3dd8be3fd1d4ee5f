// Labels on the canvas laid out so that none covers another (gesture names over close apexes, the
// upper- and lower-arm labels of a character): each is placed where it wants to be unless that
// overlaps a label placed before it; then it moves up or down in steps of its height until it is
// clear, and the canvas draws a leader line from its anchor to it. Pixels; no ImGui.
#pragma once
#include <span>
#include <vector>

namespace doodle::editor {

struct LabelBox {
  float x = 0, y = 0, w = 0, h = 0;  // top-left and size
  bool overlaps(const LabelBox& other, float gap) const {
    return x < other.x + other.w + gap && other.x < x + w + gap && y < other.y + other.h + gap && other.y < y + h + gap;
  }
};

// Where each label goes (same order and sizes as `wanted`), at least `gap` pixels from every
// other. A label keeps its place when it is clear; `moved` says which were moved (and want a
// leader line). `placed` and `moved` are the caller's, reused (an animating frame allocates nothing).
void layout_labels(std::span<const LabelBox> wanted, float gap, std::vector<LabelBox>& placed,
                   std::vector<bool>& moved);

}  // namespace doodle::editor
