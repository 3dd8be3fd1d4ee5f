// The mech-bot's gaits (plugins/mechbot, vocabularies/mechbot): each takes the drawing of the human
// motion it stands in for, and every other doodle the mech-bot keeps reads as it does for the human,
// so a user who learned the human's sheet can draw for the mech-bot without learning it again.
#include <doodle/recognizer.hpp>
#include <doodle/vocabulary.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <random>

#include "doodle_generator.hpp"
#include "test_support.hpp"

namespace doodle {
namespace {

// Which human motion's drawing each gait takes (docs/vocabulary.md, "The mech-bot's gaits").
const std::map<std::string, std::string> kGaitFor = {{"tiptoe", "skitter"},
                                                     {"stomp_walk", "march"},
                                                     {"stomp_in_place", "quake_stomp"},
                                                     {"hop", "thruster_hop"},
                                                     {"tuck_jump", "spring_jump"}};

std::shared_ptr<Vocabulary> load(const std::string& name) {
  auto vocabulary = load_vocabulary(name);
  EXPECT_TRUE(vocabulary) << (vocabulary ? "" : vocabulary.error().text());
  return vocabulary ? vocabulary.value() : nullptr;
}

std::string as_mechbot(const std::string& human_type) {
  auto gait = kGaitFor.find(human_type);
  return gait == kGaitFor.end() ? human_type : gait->second;
}

std::string types(const Recognition& r) {
  std::string text;
  for (const auto& m : r.motions) text += m.type + " ";
  return text;
}

TEST(MechbotGaits, EachGaitTakesTheDrawingOfTheHumanMotionItStandsInFor) {
  auto human = load("human"), mechbot = load("mechbot");
  ASSERT_TRUE(human && mechbot);
  for (const auto& [human_motion, gait] : kGaitFor) {
    SCOPED_TRACE(human_motion + " -> " + gait);
    auto example = std::find_if(human->gesture_examples.begin(), human->gesture_examples.end(),
                                [&](const GestureExample& e) { return e.motion == human_motion; });
    ASSERT_NE(example, human->gesture_examples.end());
    const MotionPoints points = flatten_motion(example->strokes);
    Recognition as_human = recognize(points, *human, human->thresholds);
    Recognition as_mech = recognize(points, *mechbot, mechbot->thresholds);
    ASSERT_EQ(as_human.motions.size(), as_mech.motions.size()) << types(as_human) << "/ " << types(as_mech);
    EXPECT_EQ(as_human.motions.back().type, human_motion) << types(as_human);
    EXPECT_EQ(as_mech.motions.back().type, gait) << types(as_mech);
    EXPECT_EQ(as_human.motions.back().direction, as_mech.motions.back().direction);
  }
}

// Generated doodles of every core gesture the mech-bot keeps or gives a gait (not the twist,
// butterfly or handspring, which it has not), over the input profiles: the same motions, with the
// gaits' names, at the same times and places, and the same confidence.
TEST(MechbotGaits, GeneratedDoodlesReadAsForTheHumanWithTheGaitsNames) {
  auto human = load("human"), mechbot = load("mechbot");
  ASSERT_TRUE(human && mechbot);
  std::vector<test::GestureKind> kinds;
  for (test::GestureKind kind : test::kGestureKinds)
    if (kind != test::GestureKind::flip_twist && kind != test::GestureKind::butterfly &&
        kind != test::GestureKind::front_handspring)
      kinds.push_back(kind);
  std::mt19937_64 rng(14);
  size_t motions = 0, gaits = 0;
  for (test::InputProfile profile : test::kInputProfiles) {
    for (int i = 0; i < 8; ++i) {
      test::DoodleOptions options;
      options.profile = profile;
      options.kinds = kinds;
      options.gestures = 5;
      auto doodle = test::generate_doodle(rng, options);
      const MotionPoints points = flatten_motion(doodle.motion);
      Recognition as_human = recognize(points, *human, human->thresholds);
      Recognition as_mech = recognize(points, *mechbot, mechbot->thresholds);
      SCOPED_TRACE(std::string(test::profile_name(profile)) + " doodle " + std::to_string(i) + ": " + doodle.words());
      ASSERT_EQ(as_human.motions.size(), as_mech.motions.size()) << types(as_human) << "/ " << types(as_mech);
      for (size_t k = 0; k < as_human.motions.size(); ++k) {
        const Motion &h = as_human.motions[k], &m = as_mech.motions[k];
        EXPECT_EQ(m.type, as_mechbot(h.type)) << "motion " << k;
        EXPECT_EQ(m.direction, h.direction) << "motion " << k;
        EXPECT_DOUBLE_EQ(m.t0, h.t0) << "motion " << k;
        EXPECT_DOUBLE_EQ(m.t1, h.t1) << "motion " << k;
        EXPECT_DOUBLE_EQ(m.end.x, h.end.x) << "motion " << k;
        EXPECT_DOUBLE_EQ(m.confidence, h.confidence) << "motion " << k;
        gaits += m.type != h.type;
      }
      motions += as_human.motions.size();
    }
  }
  EXPECT_GT(gaits, motions / 5) << "the gaits' drawings are among the doodles";
  std::printf("%zu motions, %zu of them gaits\n", motions, gaits);
}

}  // namespace
}  // namespace doodle
