// Labels that never overlap: first come, first placed; later ones step up or down until clear.
#include "app/model/label_layout.hpp"

#include <algorithm>

namespace doodle::editor {

void layout_labels(std::span<const LabelBox> wanted, float gap, std::vector<LabelBox>& placed,
                   std::vector<bool>& moved) {
  placed.clear();
  moved.clear();
  for (const LabelBox& label : wanted) {
    auto clear = [&](const LabelBox& box) {
      return std::none_of(placed.begin(), placed.end(),
                          [&](const LabelBox& other) { return box.overlaps(other, gap); });
    };
    LabelBox box = label;
    float step = std::max(1.0f, label.h + gap);
    // 0, up 1, down 1, up 2, down 2, ... then up only: finitely many labels are in the way, so a
    // clear place is found.
    for (int k = 1; !clear(box); ++k) {
      int ring = (k + 1) / 2;
      bool up = k % 2 == 1 || k > 12;
      box.y = label.y + (up ? -1.0f : 1.0f) * step * float(k > 12 ? k - 6 : ring);
    }
    moved.push_back(box.y != label.y);
    placed.push_back(box);
  }
}

}  // namespace doodle::editor
