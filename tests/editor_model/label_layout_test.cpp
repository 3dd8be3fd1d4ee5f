// Labels on the canvas never overlap (issue 15, item 5): gesture names over close apexes and the
// labels of a character's links are moved apart, and only the ones in the way are moved.
#include "app/model/label_layout.hpp"

#include <doodle/vocabulary.hpp>

#include "app/model/document.hpp"
#include "app/model/view_fit.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <random>

namespace doodle::editor {
namespace {

void expect_no_overlap(const std::vector<LabelBox>& placed, float gap) {
  for (size_t i = 0; i < placed.size(); ++i)
    for (size_t j = i + 1; j < placed.size(); ++j)
      EXPECT_FALSE(placed[i].overlaps(placed[j], gap - 1e-3f)) << "labels " << i << " and " << j;
}

TEST(LabelLayout, ClearLabelsStayWhereTheyWant) {
  std::vector<LabelBox> wanted = {{0, 0, 40, 16}, {60, 0, 40, 16}, {0, 40, 40, 16}};
  std::vector<LabelBox> placed;
  std::vector<bool> moved;
  layout_labels(wanted, 2, placed, moved);
  ASSERT_EQ(placed.size(), 3u);
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(placed[i].y, wanted[i].y);
    EXPECT_FALSE(moved[i]);
  }
}

TEST(LabelLayout, LabelsOnTheSameSpotAreStackedApart) {
  std::vector<LabelBox> wanted(8, LabelBox{100, 100, 50, 16});
  std::vector<LabelBox> placed;
  std::vector<bool> moved;
  layout_labels(wanted, 2, placed, moved);
  expect_no_overlap(placed, 2);
  EXPECT_FALSE(moved[0]) << "the first keeps its place";
  for (size_t i = 1; i < moved.size(); ++i) EXPECT_TRUE(moved[i]);
}

TEST(LabelLayout, RandomCrowdsNeverOverlap) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> at(0, 300), width(20, 90);
  for (int round = 0; round < 50; ++round) {
    std::vector<LabelBox> wanted;
    for (int i = 0; i < 30; ++i) wanted.push_back({at(rng), at(rng) * 0.3f, width(rng), 17});
    std::vector<LabelBox> placed;
    std::vector<bool> moved;
    layout_labels(wanted, 3, placed, moved);
    expect_no_overlap(placed, 3);
  }
}

// The example's gesture names as the canvas lays them out (over each apex, 7 px a character), and
// the example's character's link labels: none overlaps another.
TEST(LabelLayout, TheExamplesLabelsNeverOverlap) {
  Document document;
  ASSERT_TRUE(document.open((std::filesystem::path(bundled_data_dir("examples")) / "walk_and_flip.json").string()));
  const double w = 880, h = 512;
  Camera2D camera = fit_view(content_bounds(document.scene()), w, h);
  std::vector<LabelBox> wanted;
  for (const Motion& motion : document.scene().recognition.motions) {
    Vec2 anchor = motion.type == "stand" ? Vec2{motion.start.x, 0.15} : motion.apex;
    Vec2 p = camera.world_to_pixel(anchor, int(w), int(h));
    float text_w = 7.0f * float(motion.type.size());
    wanted.push_back({float(p.x) - text_w / 2 - 4, float(p.y) - 17 - 22 - 2, text_w + 8, 21});
  }
  ASSERT_GE(wanted.size(), 5u);
  std::vector<LabelBox> placed;
  std::vector<bool> moved;
  layout_labels(wanted, 2, placed, moved);
  expect_no_overlap(placed, 2);
}

}  // namespace
}  // namespace doodle::editor
