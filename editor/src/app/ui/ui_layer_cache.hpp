// The still parts of the window (menu bar, toolbar, the right column's panels), rasterized once
// into a framebuffer of their own and copied into each frame while their ImGui draw lists stay the
// same. On a software GL (llvmpipe, the only one under Xvfb) rasterizing the right column's
// widgets cost about a third of a frame while drawing, though nothing in them moved.
#pragma once
#include <imgui.h>

#include <cstdint>
#include <string>
#include <vector>

namespace doodle::editor {

// A window whose pixels may be kept: its name (its child windows' draw lists go with it) and the
// rectangle it covers, in ImGui's display coordinates.
struct StillWindow {
  std::string name;
  ImVec2 min, max;
};

class UiLayerCache {
 public:
  ~UiLayerCache();
  // Renders `draw_data` into the bound (default) framebuffer as ImGui_ImplOpenGL3_RenderDrawData
  // would, the `still` windows from the cache (drawn anew when their draw lists changed). `clear`
  // is the colour under them (the frame's clear colour). Falls back to drawing all of it when the
  // still windows are not one run of the z-order or a popup is open.
  void render(ImDrawData* draw_data, const std::vector<StillWindow>& still, const float clear[4], bool popup_open);
  uint64_t rerenders() const { return rerenders_; }  // how often the cache was drawn anew

 private:
  unsigned framebuffer_ = 0, texture_ = 0;
  int width_ = 0, height_ = 0;
  uint64_t hash_ = 0, rerenders_ = 0;
  bool valid_ = false;
};

}  // namespace doodle::editor
