// The sketch file's "character.follow" (annotations that lag): read with defaults, refused with
// its place, and written back as it was read.
#include <doodle/sketch.hpp>
#include <gtest/gtest.h>

#include <string>

namespace doodle {
namespace {

// A drawn character of nine one-point strokes (the reader does not infer the skeleton) and `follow`.
std::string sketch_with_follow(const std::string& follow) {
  std::string strokes;
  for (int i = 0; i < 9; ++i) strokes += std::string(i ? ", " : "") + "[[" + std::to_string(i) + ", 1]]";
  return R"({"format": "motion-doodle", "version": 1, "character": {"strokes": [)" + strokes + "], " + R"("follow": )" +
         follow + R"(}, "motion": [[[0, 0, 0], [1, 0, 1]]]})";
}

std::string error_of(const std::string& text) {
  auto result = parse_sketch(text);
  return result ? std::string("(no error)") : result.error().text();
}

TEST(SketchFollow, ReadsSpringsAndFillsInTheDefaults) {
  auto sketch = parse_sketch(sketch_with_follow(R"([{"stroke": 8, "stiffness": 90, "damping": 3.5}, {"stroke": 7}])"));
  ASSERT_TRUE(sketch) << sketch.error().text();
  const auto& follow = sketch->character.follow;
  ASSERT_EQ(follow.size(), 2u);
  EXPECT_EQ(follow[0].stroke, 8u);
  EXPECT_EQ(follow[0].stiffness, 90);
  EXPECT_EQ(follow[0].damping, 3.5);
  EXPECT_EQ(follow[1].stroke, 7u);
  EXPECT_EQ(follow[1].stiffness, kDefaultFollowStiffness);
  EXPECT_EQ(follow[1].damping, kDefaultFollowDamping);
  EXPECT_TRUE(kFollowStiffnessRange.holds(kDefaultFollowStiffness));
  EXPECT_TRUE(kFollowDampingRange.holds(kDefaultFollowDamping));
}

TEST(SketchFollow, WithoutTheKeyNothingFollows) {
  auto sketch = parse_sketch(sketch_with_follow("[]"));
  ASSERT_TRUE(sketch) << sketch.error().text();
  EXPECT_TRUE(sketch->character.follow.empty());
  EXPECT_EQ(write_sketch(*sketch).find("follow"), std::string::npos);
}

TEST(SketchFollow, RoundTripKeepsFollow) {
  auto sketch =
      parse_sketch(sketch_with_follow(R"([{"stroke": 8, "stiffness": 12.25, "damping": 0.75, "note": "tail"}])"));
  ASSERT_TRUE(sketch) << sketch.error().text();
  const std::string written = write_sketch(*sketch);
  EXPECT_NE(written.find("\"follow\""), std::string::npos) << written;
  auto back = parse_sketch(written);
  ASSERT_TRUE(back) << back.error().text();
  EXPECT_EQ(*back, *sketch);
  ASSERT_EQ(back->character.follow.size(), 1u);
  EXPECT_EQ(back->character.follow[0].stiffness, 12.25);
  EXPECT_EQ(write_sketch(*back), written);
}

TEST(SketchFollow, RefusesBadEntriesWithTheirPlace) {
  const std::pair<const char*, const char*> cases[] = {
      {R"({"stroke": 8})", "character.follow: must be an array"},
      {R"([8])", "character.follow[0]: must be an object"},
      {R"([{"stiffness": 40}])", "character.follow[0].stroke: missing"},
      {R"([{"stroke": -1}])", "character.follow[0].stroke: -1 is not a stroke index"},
      {R"([{"stroke": 2.5}])", "character.follow[0].stroke: 2.5 is not a stroke index"},
      {R"([{"stroke": "8"}])", "character.follow[0].stroke: \"8\" is not a stroke index"},
      {R"([{"stroke": 9}])", "character.follow[0].stroke: no stroke 9: the character has 9 strokes"},
      {R"([{"stroke": 8}, {"stroke": 8}])",
       "character.follow[1].stroke: stroke 8 already follows (character.follow[0])"},
      {R"([{"stroke": 8, "stiffness": 0}])", "character.follow[0].stiffness: 0 is outside [1, 2000] 1/s^2"},
      {R"([{"stroke": 8, "stiffness": 1e300}])", "character.follow[0].stiffness: 1e+300 is outside"},
      {R"([{"stroke": 8, "stiffness": "stiff"}])", "character.follow[0].stiffness: not a number"},
      {R"([{"stroke": 8, "damping": -2}])", "character.follow[0].damping: -2 is outside [0.5, 200] 1/s"},
      {R"([{"stroke": 8, "damping": null}])", "character.follow[0].damping: not a number"},
      {R"([{"stroke": 8, "stroke": 7}])", "character.follow[0].stroke: key given twice"},
  };
  for (const auto& [follow, expected] : cases)
    EXPECT_NE(error_of(sketch_with_follow(follow)).find(expected), std::string::npos)
        << follow << " gave: " << error_of(sketch_with_follow(follow));
}

TEST(SketchFollow, APresetHasNoAnnotationsToFollow) {
  EXPECT_NE(error_of(R"({"format": "motion-doodle", "version": 1,
                         "character": {"preset": "human", "follow": [{"stroke": 7}]}})")
                .find("character.follow: a preset has no annotation strokes"),
            std::string::npos);
}

TEST(SketchFollow, AtMostSoManyAnnotationsFollow) {
  std::string strokes, follow;
  for (size_t i = 0; i <= kMaxFollowingAnnotations; ++i) {
    strokes += std::string(i ? ", " : "") + "[[0, 0]]";
    follow += std::string(i ? ", " : "") + "{\"stroke\": " + std::to_string(i) + "}";
  }
  const std::string text = R"({"format": "motion-doodle", "version": 1, "character": {"strokes": [)" + strokes +
                           "], \"follow\": [" + follow + "]}}";
  EXPECT_NE(error_of(text).find("character.follow: " + std::to_string(kMaxFollowingAnnotations + 1) +
                                " annotations follow, more than the"),
            std::string::npos)
      << error_of(text);
}

}  // namespace
}  // namespace doodle
