// The gesture sheet's data: every motion of the bundled vocabularies has an example drawing in
// gestures.json, and each example is recognized as its motion by that vocabulary, so the sheet
// and docs/vocabulary.md never teach a gesture the recognizer would not take.
#include <doodle/recognizer.hpp>
#include <doodle/vocabulary.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "test_support.hpp"

namespace doodle {
namespace {
namespace fs = std::filesystem;

std::string recognized_types(const Recognition& r) {
  std::string text;
  for (const auto& m : r.motions) text += m.type + " ";
  return text;
}

class GestureExamples : public ::testing::TestWithParam<const char*> {};

TEST_P(GestureExamples, EveryMotionHasOneAndItIsRecognizedAsThatMotion) {
  auto vocabulary = load_vocabulary(GetParam());
  ASSERT_TRUE(vocabulary) << vocabulary.error().text();
  const Vocabulary& v = **vocabulary;
  for (const auto& error : v.errors) ADD_FAILURE() << error.text();
  for (const auto& motion : v.motions) {
    SCOPED_TRACE(motion->name);
    auto example = std::find_if(v.gesture_examples.begin(), v.gesture_examples.end(),
                                [&](const GestureExample& e) { return e.motion == motion->name; });
    ASSERT_NE(example, v.gesture_examples.end()) << "no example drawing in gestures.json";
    EXPECT_FALSE(example->caption.empty());
    Recognition r = recognize(flatten_motion(example->strokes), v, v.thresholds);
    ASSERT_FALSE(r.motions.empty());
    bool shown =
        std::any_of(r.motions.begin(), r.motions.end(), [&](const Motion& m) { return m.type == motion->name; });
    EXPECT_TRUE(shown) << "recognized as: " << recognized_types(r);
    for (const auto& m : r.motions) EXPECT_NE(m.type, "unknown") << "recognized as: " << recognized_types(r);
  }
}

INSTANTIATE_TEST_SUITE_P(Bundled, GestureExamples, ::testing::Values("human", "mechbot"));

TEST(GestureExamples, ABrokenEntryIsNamedAndTheOthersLoad) {
  fs::path dir = fs::temp_directory_path() / ("doodle-gestures-" + std::to_string(::getpid()));
  fs::create_directories(dir / "programs");
  std::ofstream(dir / "vocabulary.json") << R"({"name": "g", "plugins": []})";
  std::ofstream(dir / "gestures.json") << R"({"gestures": [
      {"motion": "walk", "caption": "ok", "strokes": [[[0, 0, 0], [0.3, 0.2, 0.3], [0.6, 0, 0.6]]]},
      {"motion": "hop", "strokes": [[[0, 0, 1], [0.3, 0.9, 0.5]]]},
      {"caption": "no motion", "strokes": []}]})";
  auto vocabulary = load_vocabulary_directory(dir.string());
  fs::remove_all(dir);
  ASSERT_TRUE(vocabulary) << vocabulary.error().text();
  ASSERT_EQ((*vocabulary)->gesture_examples.size(), 1u);
  EXPECT_EQ((*vocabulary)->gesture_examples[0].motion, "walk");
  std::string errors;
  for (const auto& e : (*vocabulary)->errors) errors += e.text() + "\n";
  EXPECT_NE(errors.find("gestures.json: gestures[1].strokes[0][1]: t goes backwards"), std::string::npos) << errors;
  EXPECT_NE(errors.find("gestures[2]: needs \"motion\""), std::string::npos) << errors;
}

TEST(GestureExamples, SheetCommandWritesOnePicturePerMotion) {
  fs::path dir = fs::temp_directory_path() / ("doodle-sheet-" + std::to_string(::getpid()));
  std::string out, err;
  int code = test::run_command(test::doodle_executable() + " vocab sheet human -o " + dir.string(), &out, &err);
  ASSERT_EQ(code, 0) << err;
  EXPECT_EQ(out.find("warning"), std::string::npos) << out;
  size_t pictures = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    std::ifstream in(entry.path());
    std::string svg((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_EQ(svg.rfind("<svg xmlns=\"http://www.w3.org/2000/svg\"", 0), 0u) << entry.path();
    EXPECT_NE(svg.find("data-role=\"ground\""), std::string::npos) << entry.path();
    EXPECT_NE(svg.find(">" + entry.path().stem().string() + "</text>"), std::string::npos)
        << "unnamed " << entry.path();
    ++pictures;
  }
  fs::remove_all(dir);
  EXPECT_EQ(pictures, 18u);
}

}  // namespace
}  // namespace doodle
