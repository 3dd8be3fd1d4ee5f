// The still windows' pixels, kept in a framebuffer while their draw lists do not change
// (ui_layer_cache.hpp).
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui_internal.h>

#include "app/ui/ui_layer_cache.hpp"

#include <algorithm>
#include <string_view>

namespace doodle::editor {

namespace {

// Whether a draw list belongs to one of the still windows ("##panels" and "##panels/child...").
bool is_still(const ImDrawList* list, const std::vector<StillWindow>& still) {
  if (!list->_OwnerName) return false;
  std::string_view owner = list->_OwnerName;
  for (const StillWindow& window : still) {
    const std::string& name = window.name;
    if (owner == name || (owner.size() > name.size() && owner.compare(0, name.size(), name) == 0 && owner[name.size()] == '/'))
      return true;
  }
  return false;
}

// Whether a draw list's window lies clear of every still window (so that drawing it after the
// copy, out of its z-order, changes no pixel). A list of no known window does not.
bool clear_of(const ImDrawList* list, const std::vector<StillWindow>& still) {
  ImGuiWindow* window = list->_OwnerName ? ImGui::FindWindowByName(list->_OwnerName) : nullptr;
  if (!window) return false;
  ImRect rect = window->Rect();
  for (const StillWindow& s : still)
    if (rect.Overlaps(ImRect(s.min, s.max))) return false;
  return true;
}

uint64_t fnv1a(uint64_t hash, const void* data, size_t bytes) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (size_t i = 0; i < bytes; ++i) hash = (hash ^ p[i]) * 1099511628211ull;
  return hash;
}

// What a draw list makes on screen: its vertices, indices and commands (clip rects, textures).
uint64_t hash_list(uint64_t hash, const ImDrawList* list) {
  hash = fnv1a(hash, list->VtxBuffer.Data, size_t(list->VtxBuffer.Size) * sizeof(ImDrawVert));
  hash = fnv1a(hash, list->IdxBuffer.Data, size_t(list->IdxBuffer.Size) * sizeof(ImDrawIdx));
  for (const ImDrawCmd& cmd : list->CmdBuffer) {
    hash = fnv1a(hash, &cmd.ClipRect, sizeof cmd.ClipRect);
    hash = fnv1a(hash, &cmd.TextureId, sizeof cmd.TextureId);
    hash = fnv1a(hash, &cmd.VtxOffset, sizeof cmd.VtxOffset);
    hash = fnv1a(hash, &cmd.IdxOffset, sizeof cmd.IdxOffset);
    hash = fnv1a(hash, &cmd.ElemCount, sizeof cmd.ElemCount);
    hash = fnv1a(hash, &cmd.UserCallback, sizeof cmd.UserCallback);
  }
  return hash;
}

// An ImDrawData of some of another's lists, for ImGui_ImplOpenGL3_RenderDrawData.
ImDrawData part_of(const ImDrawData& whole, std::vector<ImDrawList*>& lists) {
  ImDrawData part = whole;
  part.CmdLists = lists.data();
  part.CmdListsCount = int(lists.size());
  part.TotalVtxCount = part.TotalIdxCount = 0;
  for (const ImDrawList* list : lists) {
    part.TotalVtxCount += list->VtxBuffer.Size;
    part.TotalIdxCount += list->IdxBuffer.Size;
  }
  return part;
}

}  // namespace

UiLayerCache::~UiLayerCache() {
  if (framebuffer_) glDeleteFramebuffers(1, &framebuffer_);
  if (texture_) glDeleteTextures(1, &texture_);
}

void UiLayerCache::render(ImDrawData* draw_data, const std::vector<StillWindow>& still, const float clear[4],
                          bool popup_open) {
  int width = int(draw_data->DisplaySize.x * draw_data->FramebufferScale.x);
  int height = int(draw_data->DisplaySize.y * draw_data->FramebufferScale.y);
  // The draw lists before, of, and after the still windows. A list between two still ones is drawn
  // after the copy, which is right only when it lies clear of them (the timeline beside them);
  // one that overlaps them (a floating window under a panel) has the whole frame drawn live.
  std::vector<ImDrawList*> before, cached, after;
  bool one_run = true;
  for (int i = 0; i < draw_data->CmdListsCount; ++i) {
    ImDrawList* list = draw_data->CmdLists[i];
    if (is_still(list, still)) {
      cached.push_back(list);
    } else if (cached.empty()) {
      before.push_back(list);
    } else {
      after.push_back(list);
      bool still_after = false;
      for (int j = i + 1; j < draw_data->CmdListsCount && !still_after; ++j) still_after = is_still(draw_data->CmdLists[j], still);
      if (still_after && !clear_of(list, still)) one_run = false;
    }
  }
  if (popup_open || !one_run || cached.empty() || width <= 0 || height <= 0) {
    valid_ = false;
    ImGui_ImplOpenGL3_RenderDrawData(draw_data);
    return;
  }
  if (!framebuffer_ || width != width_ || height != height_) {
    if (!texture_) glGenTextures(1, &texture_);
    glBindTexture(GL_TEXTURE_2D, texture_);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glBindTexture(GL_TEXTURE_2D, 0);
    if (!framebuffer_) glGenFramebuffers(1, &framebuffer_);
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture_, 0);
    bool complete = glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    width_ = width, height_ = height;
    valid_ = false;
    if (!complete) {  // no cache on this GL: draw everything, every frame
      glDeleteFramebuffers(1, &framebuffer_);
      framebuffer_ = 0;
      ImGui_ImplOpenGL3_RenderDrawData(draw_data);
      return;
    }
  }
  uint64_t hash = 1469598103934665603ull;
  for (const ImDrawList* list : cached) hash = hash_list(hash, list);
  hash = fnv1a(hash, clear, 4 * sizeof(float));

  ImDrawData first = part_of(*draw_data, before), still_part = part_of(*draw_data, cached),
             rest = part_of(*draw_data, after);
  if (first.CmdListsCount) ImGui_ImplOpenGL3_RenderDrawData(&first);
  if (!valid_ || hash != hash_) {
    // Over the frame's clear colour, as they would be drawn on the window.
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
    glDisable(GL_SCISSOR_TEST);
    glViewport(0, 0, width, height);
    glClearColor(clear[0], clear[1], clear[2], clear[3]);
    glClear(GL_COLOR_BUFFER_BIT);
    ImGui_ImplOpenGL3_RenderDrawData(&still_part);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    hash_ = hash;
    valid_ = true;
    ++rerenders_;
  }
  // Each still window's rectangle, copied (GL's rows count from the bottom).
  glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer_);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
  glDisable(GL_SCISSOR_TEST);
  const ImVec2 origin = draw_data->DisplayPos, scale = draw_data->FramebufferScale;
  for (const StillWindow& window : still) {
    ImVec4 r(window.min.x, window.min.y, window.max.x, window.max.y);
    int x0 = std::max(0, int((r.x - origin.x) * scale.x)), x1 = std::min(width, int((r.z - origin.x) * scale.x + 0.999f));
    int y0 = std::max(0, int((r.y - origin.y) * scale.y)), y1 = std::min(height, int((r.w - origin.y) * scale.y + 0.999f));
    if (x1 <= x0 || y1 <= y0) continue;
    glBlitFramebuffer(x0, height - y1, x1, height - y0, x0, height - y1, x1, height - y0, GL_COLOR_BUFFER_BIT,
                      GL_NEAREST);
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (rest.CmdListsCount) ImGui_ImplOpenGL3_RenderDrawData(&rest);
}

}  // namespace doodle::editor
