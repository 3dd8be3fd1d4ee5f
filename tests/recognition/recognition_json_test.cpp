// `recognize --json` is written as it goes, without a document: it must be the very text that
// nlohmann's dump of the same document gives (scripts and the contract's examples compare it),
// with what later stages add merged in where their keys sort.
#include <doodle/json_text.hpp>
#include <doodle/recognizer.hpp>
#include <doodle/vocabulary.hpp>
#include <gtest/gtest.h>

#include "doodle_generator.hpp"
#include "identification_fixture.hpp"
#include "test_support.hpp"

namespace doodle {
namespace {

using RecognitionJson = test::Identification;

// The text, parsed and dumped again by nlohmann: equal only if every key came in sorted order and
// every number, string, empty array and indent is written as nlohmann writes it.
void expect_dumped_as_nlohmann_would(const std::string& text) {
  auto parsed = parse_json_text(text);
  ASSERT_TRUE(parsed) << parsed.error().text();
  EXPECT_EQ(dump_json(parsed.value(), 2) + "\n", text);
}

TEST_F(RecognitionJson, IsTheTextOfTheDocumentItDescribes) {
  auto rng = test::seeded_rng(41);
  size_t motions = 0, tokens = 0;
  for (int round = 0; round < 7; ++round) {
    Recognition recognition = recognize_drawn(rng, round);
    const std::string text = recognition_json_text(recognition, "human");
    expect_dumped_as_nlohmann_would(text);
    auto parsed = nlohmann::json::parse(text);
    ASSERT_EQ(parsed["motions"].size(), recognition.motions.size());
    ASSERT_EQ(parsed["tokens"].size(), recognition.tokens.size());
    for (size_t i = 0; i < recognition.motions.size(); ++i) {
      EXPECT_EQ(parsed["motions"][i]["type"], recognition.motions[i].type);
      EXPECT_EQ(parsed["motions"][i]["t1"].get<double>(), recognition.motions[i].t1) << "numbers round-trip exactly";
    }
    for (size_t i = 0; i < recognition.tokens.size(); ++i)
      EXPECT_EQ(parsed["tokens"][i]["token"], std::string(1, recognition.tokens[i].symbol));
    motions += recognition.motions.size(), tokens += recognition.tokens.size();
  }
  EXPECT_GT(motions, 20u);
  EXPECT_GT(tokens, 50u);
}

TEST_F(RecognitionJson, AddedFieldsAreMergedInSortedOrderAndEscaped) {
  auto rng = test::seeded_rng(5);
  auto doodle = test::generate_doodle(rng, {});
  Recognition recognition = recognize(flatten_motion(doodle.motion), *vocabulary, vocabulary->thresholds);
  ASSERT_GE(recognition.motions.size(), 2u);
  RecognitionJsonExtras extras;
  extras.motions.resize(1);  // fewer than the motions: the others get none
  extras.motions[0]["notes"] = nlohmann::json::array({"compressed"});
  extras.motions[0]["gravity"] = 9.81;
  extras.motions[0]["scene"] = {{"start", {1.5, 0.0, -2.25}}, {"nested", {{"empty", nlohmann::json::array()}}}};
  extras.motions[0]["zz_last"] = "quote \" backslash \\ tab \t and \xff";
  extras.motions[0]["type"] = "not recognition's";  // one of its own keys: left out
  extras.motions[0]["\xC3\xA9t\xC3\xA9"] = 1;                // sorts after every ASCII key
  extras.top["scene"] = {{"planes", nlohmann::json::array({{{"first", 0}, {"in_place", false}}})}};
  extras.top["aa_first"] = nullptr;
  const std::string text = recognition_json_text(recognition, "human \"quoted\"", extras);
  expect_dumped_as_nlohmann_would(text);
  auto parsed = nlohmann::json::parse(text);
  EXPECT_EQ(parsed["motions"][0]["gravity"], 9.81);
  EXPECT_EQ(parsed["motions"][0]["scene"]["start"][2], -2.25);
  EXPECT_EQ(parsed["motions"][0]["zz_last"], "quote \" backslash \\ tab \t and \xEF\xBF\xBD");
  EXPECT_EQ(parsed["motions"][0]["type"], recognition.motions[0].type);
  EXPECT_EQ(parsed["motions"][0]["\xC3\xA9t\xC3\xA9"], 1);
  EXPECT_FALSE(parsed["motions"][1].contains("gravity"));
  EXPECT_EQ(parsed["scene"]["planes"][0]["first"], 0);
  EXPECT_TRUE(parsed.contains("aa_first"));
  EXPECT_EQ(parsed["vocabulary"], "human \"quoted\"");
}

TEST_F(RecognitionJson, NothingRecognizedIsEmptyLists) {
  const std::string text = recognition_json_text(Recognition{}, "human");
  expect_dumped_as_nlohmann_would(text);
  EXPECT_EQ(text, "{\n  \"motions\": [],\n  \"tokens\": [],\n  \"vocabulary\": \"human\"\n}\n");
}

}  // namespace
}  // namespace doodle
