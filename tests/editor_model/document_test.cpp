// The editor's document model, headless: every edit undoes and redoes, the dirty flag and title
// follow the saved state, files round-trip, threshold changes re-run recognition, drawing feeds
// the streaming recognizer while the pen is down, and character links build a skeleton.
#include "app/model/document.hpp"

#include <doodle/thresholds.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>

#include "character_generator.hpp"
#include "doodle_generator.hpp"
#include "test_support.hpp"

namespace doodle::editor {
namespace {

namespace fs = std::filesystem;

// An arc from x0 to x1, `height` high, drawn at 120 Hz at about 1.5 m/s starting at time t0.
TimedStroke arc(double x0, double x1, double height, double t0, double seconds = -1) {
  double length = std::abs(x1 - x0) + 2 * height;
  if (seconds < 0) seconds = length / 1.5;
  int n = std::max(8, int(seconds * 120));
  TimedStroke stroke;
  for (int i = 0; i <= n; ++i) {
    double u = double(i) / n;
    stroke.push_back({x0 + (x1 - x0) * u, height * std::sin(kPi * u), t0 + seconds * u});
  }
  return stroke;
}

// Several arcs end to end as one stroke.
TimedStroke arcs(double x0, double step, double height, int count) {
  TimedStroke all;
  double t = 0;
  for (int i = 0; i < count; ++i) {
    TimedStroke one = arc(x0 + i * step, x0 + (i + 1) * step, height, t);
    all.insert(all.end(), one.begin() + (all.empty() ? 0 : 1), one.end());
    t = all.back().t;
  }
  return all;
}

fs::path temp_dir(const std::string& name) {
  fs::path dir = fs::temp_directory_path() / ("doodle_editor_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// A sketched human from the test generator, as character strokes with time.
std::vector<TimedStroke> generated_human_links(uint64_t seed) {
  auto rng = test::seeded_rng(seed);
  test::CharacterGeneratorOptions options;
  options.annotation_probability = 0;
  auto human = test::generate_character(rng, CharacterKind::human, options);
  std::vector<TimedStroke> strokes;
  double t = 0;
  for (int i = 0; i < human.link_stroke_count(); ++i) {
    TimedStroke stroke;
    for (const auto& p : human.strokes[size_t(i)]) stroke.push_back({p.x, p.y, t += 0.01});
    strokes.push_back(stroke);
  }
  return strokes;
}

// A document whose character is a generated sketched human (does not depend on preset files).
void use_sketched_human(Document& document) {
  document.apply(edit::RedrawCharacter{});
  for (const auto& stroke : generated_human_links(5)) document.apply(edit::AddCharacterStroke{stroke});
}

TEST(Document, StartsWithTheHumanPresetReadyForAMotion) {
  Document document;
  EXPECT_EQ(document.content().sketch.vocabulary, "human");
  EXPECT_EQ(document.content().sketch.character.preset, "human");
  EXPECT_TRUE(document.content().sketch.motion.empty());
  EXPECT_EQ(document.mode(), EditMode::motion);
  EXPECT_FALSE(document.dirty());
  EXPECT_FALSE(document.can_undo());
  EXPECT_EQ(document.title(), "untitled - doodle");
  ASSERT_TRUE(document.scene().vocabulary) << document.scene().vocabulary_error;
  EXPECT_FALSE(document.scene().vocabulary->motions.empty());
}

TEST(Document, EveryEditUndoesAndRedoes) {
  std::vector<EditCommand> commands = {
      edit::AddMotionStroke{arc(0, 0.6, 0.2, 0)},
      edit::AddMotionStroke{arc(0.6, 1.2, 0.2, 0)},  // starts "before" the last point: shifted on
      edit::SetThreshold{"h_walk", 0.3},
      edit::SetThreshold{"corner_max_angle_deg", 140},
      edit::SetThreshold{"parallel_axes_deg", 25},
      edit::ResetThresholds{},
      edit::RedrawCharacter{},
      edit::AddCharacterStroke{arc(0, 0.1, 0.3, 0)},
      edit::AddCharacterStroke{arc(0, 0.1, 0.4, 0)},
      edit::RemoveLastCharacterStroke{},
      edit::UsePresetCharacter{"human"},
      edit::SetVocabulary{"mechbot", ""},
      edit::SetVocabulary{"human", ""},
      edit::ClearMotion{},
  };
  Document document;
  std::vector<DocumentContent> states = {document.content()};
  for (const auto& command : commands) {
    ASSERT_TRUE(document.apply(command)) << describe(command);
    EXPECT_NE(document.content(), states.back()) << describe(command);
    EXPECT_TRUE(document.dirty());
    EXPECT_EQ(document.undo_label(), describe(command));
    states.push_back(document.content());
  }
  // The mechbot vocabulary brings its own preset character.
  EXPECT_EQ(states[12].sketch.character.preset, "mechbot");
  for (size_t i = commands.size(); i-- > 0;) {
    ASSERT_TRUE(document.undo());
    EXPECT_EQ(document.content(), states[i]) << "after undoing " << describe(commands[i]);
  }
  EXPECT_FALSE(document.can_undo());
  EXPECT_FALSE(document.dirty()) << "undone back to the opened state";
  for (size_t i = 0; i < commands.size(); ++i) {
    ASSERT_TRUE(document.redo());
    EXPECT_EQ(document.content(), states[i + 1]) << "after redoing " << describe(commands[i]);
  }
  EXPECT_FALSE(document.can_redo());
  // A new edit after an undo drops the redo history.
  document.undo();
  EXPECT_TRUE(document.can_redo());
  document.apply(edit::SetThreshold{"d_maxstep", 1.5});
  EXPECT_FALSE(document.can_redo());
}

TEST(Document, EditsThatChangeNothingRecordNoStep) {
  Document document;
  EXPECT_FALSE(document.apply(edit::ClearMotion{}));
  EXPECT_FALSE(document.apply(edit::ResetThresholds{}));
  EXPECT_FALSE(document.apply(edit::UsePresetCharacter{"human"}));
  EXPECT_FALSE(document.apply(edit::SetThreshold{"no_such_threshold", 1}));
  EXPECT_FALSE(document.apply(edit::AddMotionStroke{{}}));
  EXPECT_FALSE(document.apply(edit::AddMotionStroke{{{0, NAN, 0}}}));
  EXPECT_FALSE(document.can_undo());
  EXPECT_FALSE(document.dirty());
}

TEST(Document, SliderDragIsOneUndoStepAndValuesAreClamped) {
  Document document;
  double before = document.threshold_value("h_walk");
  document.apply(edit::SetThreshold{"h_walk", 0.5}, false);
  document.apply(edit::SetThreshold{"h_walk", 0.6}, true);
  document.apply(edit::SetThreshold{"h_walk", 0.7}, true);
  EXPECT_EQ(document.undo_depth(), 1u);
  EXPECT_NEAR(document.content().thresholds.at("h_walk"), 0.7, 1e-12);
  document.apply(edit::SetThreshold{"h_walk", 99}, false);  // a new drag: a new step, clamped
  EXPECT_EQ(document.undo_depth(), 2u);
  EXPECT_NEAR(document.content().thresholds.at("h_walk"), find_threshold("h_walk")->max, 1e-12);
  document.undo();
  document.undo();
  EXPECT_TRUE(document.content().thresholds.empty());
  EXPECT_NEAR(document.threshold_value("h_walk"), before, 1e-12);
}

TEST(Document, DirtyFlagAndTitleFollowTheSavedState) {
  fs::path dir = temp_dir("dirty");
  Document document;
  document.apply(edit::AddMotionStroke{arc(0, 0.6, 0.2, 0)});
  EXPECT_TRUE(document.dirty());
  EXPECT_EQ(document.title(), "untitled* - doodle");
  EXPECT_FALSE(document.save()) << "no path yet";
  ASSERT_TRUE(document.save_as((dir / "walk.json").string()));
  EXPECT_FALSE(document.dirty());
  EXPECT_EQ(document.title(), "walk.json - doodle");
  document.apply(edit::SetThreshold{"h_walk", 0.3});
  EXPECT_TRUE(document.dirty());
  EXPECT_EQ(document.title(), "walk.json* - doodle");
  document.undo();
  EXPECT_FALSE(document.dirty()) << "back at the saved state";
  document.undo();
  EXPECT_TRUE(document.dirty()) << "before the saved state";
  document.redo();
  EXPECT_FALSE(document.dirty());
  fs::remove_all(dir);
}

TEST(Document, SaveAndOpenRoundTripWithThresholdOverrides) {
  fs::path dir = temp_dir("roundtrip");
  std::string path = (dir / "doodle.json").string();
  Document document;
  document.apply(edit::AddMotionStroke{arc(0, 0.6, 0.2, 0)});
  document.apply(edit::AddMotionStroke{arc(0.6, 1.4, 0.8, 0.9)});
  document.apply(edit::SetThreshold{"h_walk", 0.35});
  ASSERT_TRUE(document.save_as(path));

  auto file = read_sketch_file(path);
  ASSERT_TRUE(file) << file.error().text();
  EXPECT_EQ(file->motion, document.content().sketch.motion);
  EXPECT_EQ(file->character.preset, "human");
  EXPECT_NEAR(file->extra_top["editor"]["thresholds"]["h_walk"].get<double>(), 0.35, 1e-12);

  Document reopened;
  ASSERT_TRUE(reopened.open(path));
  EXPECT_EQ(reopened.content(), document.content());
  EXPECT_FALSE(reopened.dirty());
  EXPECT_FALSE(reopened.can_undo());
  EXPECT_NEAR(reopened.threshold_value("h_walk"), 0.35, 1e-12);
  EXPECT_EQ(reopened.scene().recognition.motions.size(), document.scene().recognition.motions.size());

  Document broken;
  EXPECT_FALSE(broken.open((dir / "missing.json").string()));
  EXPECT_FALSE(broken.last_error().empty());
  EXPECT_EQ(broken.content(), default_content()) << "a failed open keeps the document";
  fs::remove_all(dir);
}

TEST(Document, AThresholdOverrideOutOfItsRangeIsNamedAndNotTaken) {
  fs::path dir = temp_dir("override-range");
  std::string path = (dir / "doodle.json").string();
  std::ofstream(path) << R"({"format": "motion-doodle", "version": 1, "character": {"preset": "human"},
      "motion": [[[0, 0, 0], [0.3, 0.2, 0.3], [0.6, 0, 0.6]]],
      "editor": {"thresholds": {"h_walk": 1e300, "d_maxstep": 1e-320, "stand_pause": 0.8}}})";
  Document document;
  ASSERT_TRUE(document.open(path));
  std::string warnings;
  for (const auto& entry : document.log.entries())
    if (entry.level == LogLevel::warning) warnings += entry.text + "\n";
  EXPECT_NE(warnings.find(path + ": editor.thresholds.h_walk: 1e+300 is outside ["), std::string::npos) << warnings;
  EXPECT_NE(warnings.find(path + ": editor.thresholds.d_maxstep: 1e-320 is outside ["), std::string::npos) << warnings;
  EXPECT_NEAR(document.threshold_value("h_walk"), 0.40, 1e-12) << "not clamped to the slider's end: not taken";
  EXPECT_NEAR(document.threshold_value("d_maxstep"), 1.00, 1e-12);
  EXPECT_NEAR(document.threshold_value("stand_pause"), 0.8, 1e-12) << "the override in range is taken";
  fs::remove_all(dir);
}

TEST(Document, ThresholdChangeRerunsRecognitionAtOnce) {
  Document document;
  use_sketched_human(document);
  ASSERT_TRUE(document.scene().character.skeleton) << document.scene().character.status;
  document.set_mode(EditMode::motion);
  // A step half as high as the jump line and half the longest step: a walking step.
  const RecognitionThresholds& scaled = document.scene().thresholds;
  document.apply(edit::AddMotionStroke{arc(0, 0.5 * scaled.d_maxstep, 0.5 * scaled.h_walk, 0, 0.6)});
  const auto& before = document.scene().recognition;
  ASSERT_FALSE(before.motions.empty());
  std::string type_before = before.motions[0].type;
  EXPECT_NE(type_before, "jump") << "with h_walk at its default";
  size_t tokens_before = before.tokens.size();
  ASSERT_TRUE(document.apply(edit::SetThreshold{"h_walk", find_threshold("h_walk")->min}));
  const auto& after = document.scene().recognition;
  ASSERT_FALSE(after.motions.empty());
  EXPECT_NE(after.motions[0].type, type_before) << "the arc now reaches over the jump line";
  EXPECT_EQ(after.tokens.size(), tokens_before);
  EXPECT_TRUE(document.scene().animation) << document.scene().animation_error;
  document.undo();
  EXPECT_EQ(document.scene().recognition.motions[0].type, type_before);
}

TEST(Document, DrawingFeedsTheStreamingRecognizerWhileThePenIsDown) {
  Document document;
  use_sketched_human(document);
  ASSERT_TRUE(document.scene().character.skeleton) << document.scene().character.status;
  document.set_mode(EditMode::motion);
  TimedStroke doodle = arcs(0, 0.6, 0.2, 4);
  double wall0 = 1000;
  document.pen_down(doodle[0].position(), wall0);
  size_t committed_while_drawing = 0;
  for (size_t i = 1; i < doodle.size(); ++i) {
    document.pen_move(doodle[i].position(), wall0 + doodle[i].t);
    EXPECT_TRUE(document.tick(1.0 / 120, wall0 + doodle[i].t));
    committed_while_drawing = document.live().recognition().motions.size();
  }
  EXPECT_GE(committed_while_drawing, 2u) << "motions commit before the pen is lifted";
  // Each step plays as soon as the pen reaches its end (the live reading), not when the
  // tokenizer is sure of it a few tenths of a second later.
  ASSERT_GE(document.live().start_delays().size(), 3u);
  for (size_t i = 0; i + 1 < document.live().start_delays().size(); ++i)
    EXPECT_LE(document.live().start_delays()[i], 0.1) << "step " << i;
  ASSERT_TRUE(document.live().animation()) << "the live animation exists while drawing";
  EXPECT_GT(document.live().synthesis_count(), 1);
  Pose pose;
  EXPECT_TRUE(document.current_pose(pose));
  EXPECT_GT(pose.hip.x, 0.2) << "the character has moved on while drawing";
  EXPECT_FALSE(document.live().tokens().empty());

  double end_wall = wall0 + doodle.back().t + 0.01;
  document.pen_up(end_wall);
  ASSERT_EQ(document.content().sketch.motion.size(), 1u);
  EXPECT_GE(document.content().sketch.motion[0].size(), doodle.size());
  EXPECT_TRUE(document.dirty());
  EXPECT_EQ(document.undo_label(), "draw a motion stroke");
  EXPECT_GE(document.scene().recognition.motions.size(), 4u);
  EXPECT_TRUE(document.playing_live()) << "the character finishes its motions after pen-up";
  for (int i = 0; i < 2000 && document.playing_live(); ++i) document.tick(1.0 / 60, end_wall + i / 60.0);
  EXPECT_FALSE(document.playing_live());
  EXPECT_FALSE(document.animating()) << "idle once the animation is over";
  EXPECT_NEAR(document.playback.time, document.current_duration(), 1e-9);

  // The second stroke continues the sketch clock after the (capped) pen-up gap.
  TimedStroke more = arc(2.4, 3.0, 0.2, 0);
  document.pen_down(more[0].position(), end_wall + 30);
  for (size_t i = 1; i < more.size(); ++i) document.pen_move(more[i].position(), end_wall + 30 + more[i].t);
  document.pen_up(end_wall + 30 + more.back().t);
  ASSERT_EQ(document.content().sketch.motion.size(), 2u);
  double gap = document.content().sketch.motion[1].front().t - document.content().sketch.motion[0].back().t;
  EXPECT_NEAR(gap, document.drawing_settings.max_pen_up_seconds, 1e-9);

  // Replay, pause and seek switch from the live animation to the replay one.
  EXPECT_TRUE(document.playing_live());
  document.replay();
  EXPECT_FALSE(document.playing_live());
  ASSERT_TRUE(document.scene().animation);
  EXPECT_EQ(document.current_animation(), &*document.scene().animation);
  EXPECT_TRUE(document.animating());
  document.tick(0.5, 0);
  EXPECT_NEAR(document.playback.time, 0.5, 1e-9);
  document.toggle_play();
  EXPECT_FALSE(document.tick(0.5, 0));
  document.seek(1e9);
  EXPECT_NEAR(document.playback.time, document.current_duration(), 1e-9);
  document.toggle_play();  // at the end: starts again
  EXPECT_NEAR(document.playback.time, 0, 1e-9);
  EXPECT_TRUE(document.playback.playing);
}

TEST(Playback, SpeedStepsLoopAndStopAtTheEnd) {
  Playback playback;
  playback.slower();
  EXPECT_DOUBLE_EQ(playback.speed, 0.75);
  for (int i = 0; i < 20; ++i) playback.slower();
  EXPECT_DOUBLE_EQ(playback.speed, 0.1) << "never below the slowest step";
  for (int i = 0; i < 20; ++i) playback.faster();
  EXPECT_DOUBLE_EQ(playback.speed, 4.0) << "never above the fastest step";
  playback.speed = 1.2;  // from the slider, between steps
  playback.faster();
  EXPECT_DOUBLE_EQ(playback.speed, 1.5);
  playback.speed = 1.2;
  playback.slower();
  EXPECT_DOUBLE_EQ(playback.speed, 1.0);

  playback.speed = 2.0;
  playback.play(3.0);
  EXPECT_TRUE(playback.advance(1.0, 3.0));
  EXPECT_DOUBLE_EQ(playback.time, 2.0) << "2x speed: one wall second is two seconds of animation";
  playback.advance(1.0, 3.0);
  EXPECT_DOUBLE_EQ(playback.time, 3.0);
  EXPECT_FALSE(playback.playing) << "stops at the end without loop";
  playback.loop = true;
  playback.play(3.0);
  EXPECT_DOUBLE_EQ(playback.time, 0.0) << "play from the end starts again";
  playback.advance(2.0, 3.0);
  EXPECT_NEAR(playback.time, 1.0, 1e-12) << "loop wraps around";
  EXPECT_TRUE(playback.playing);
}

TEST(Document, PenHeldStillBecomesAStand) {
  Document document;
  use_sketched_human(document);
  document.set_mode(EditMode::motion);
  TimedStroke first = arc(0, 0.6, 0.2, 0);
  double wall = 50;
  document.pen_down(first[0].position(), wall);
  for (size_t i = 1; i < first.size(); ++i) document.pen_move(first[i].position(), wall + first[i].t);
  // No mouse events for a second: the editor samples the resting pen.
  double rest_start = wall + first.back().t;
  for (int i = 1; i <= 60; ++i) document.tick(1.0 / 60, rest_start + i / 60.0);
  TimedStroke second = arc(0.6, 1.2, 0.2, 0);
  for (size_t i = 1; i < second.size(); ++i) document.pen_move(second[i].position(), rest_start + 1.0 + second[i].t);
  document.pen_up(rest_start + 1.0 + second.back().t);
  bool has_stand = false;
  for (const auto& m : document.scene().recognition.motions) has_stand |= m.type == "stand";
  EXPECT_TRUE(has_stand);
}

TEST(Document, SeventhLinkBuildsTheSkeletonAndUndoTakesItBack) {
  Document document;
  document.apply(edit::RedrawCharacter{});
  EXPECT_EQ(document.mode(), EditMode::character);
  EXPECT_FALSE(document.scene().character.skeleton);
  EXPECT_NE(document.scene().character.status.find("7 more links"), std::string::npos)
      << document.scene().character.status;
  auto links = generated_human_links(9);
  ASSERT_EQ(links.size(), 7u);
  double wall = 10;
  for (size_t i = 0; i < links.size(); ++i) {
    document.pen_down(links[i][0].position(), wall);
    for (size_t k = 1; k < links[i].size(); ++k) document.pen_move(links[i][k].position(), wall += 0.01);
    document.pen_up(wall += 0.01);
    EXPECT_EQ(document.content().sketch.character.strokes.size(), i + 1);
    EXPECT_EQ(document.scene().character.skeleton.has_value(), i == 6) << document.scene().character.status;
    EXPECT_EQ(document.scene().character.axes.size(), i + 1);
  }
  EXPECT_EQ(document.scene().character.labels.size(), 7u);
  EXPECT_NE(document.scene().character.status.find("ready"), std::string::npos);
  EXPECT_TRUE(document.content().sketch.character.preset.empty());
  // An annotation after the links keeps the skeleton.
  document.apply(edit::AddCharacterStroke{arc(0, 0.05, 0.02, 0)});
  EXPECT_TRUE(document.scene().character.skeleton);
  document.undo();
  document.undo();
  EXPECT_FALSE(document.scene().character.skeleton);
  EXPECT_NE(document.scene().character.status.find("1 more link"), std::string::npos);
}

TEST(Document, UnidentifiableCharacterSaysWhatToRedraw) {
  Document document;
  document.apply(edit::RedrawCharacter{});
  // Seven parallel sticks: no torso can be told.
  for (int i = 0; i < 7; ++i) {
    TimedStroke stick;
    for (int k = 0; k <= 10; ++k) stick.push_back({i * 0.5, 0.1 * k, 0.01 * k});
    document.apply(edit::AddCharacterStroke{stick});
  }
  EXPECT_FALSE(document.scene().character.skeleton);
  EXPECT_TRUE(document.scene().character.failed);
  EXPECT_NE(document.scene().character.status.find("Redraw"), std::string::npos) << document.scene().character.status;
}

// A human whose stroke 4 of 7 was drawn 0.6 m to the side: the failure names it, counted from 1,
// for the canvas to highlight, and offers to draw that one again rather than the last one.
TEST(Document, AFailedCharacterNamesTheCulpritStrokeAndItCanBeRedrawnInPlace) {
  Document document;
  document.apply(edit::RedrawCharacter{});
  auto links = generated_human_links(5);
  TimedStroke stray = links[3];
  for (auto& p : stray) p.x += 0.6;
  for (size_t i = 0; i < links.size(); ++i) document.apply(edit::AddCharacterStroke{i == 3 ? stray : links[i]});
  const CharacterStages& character = document.scene().character;
  ASSERT_TRUE(character.failed) << character.status;
  EXPECT_EQ(character.culprits, std::vector<int>{3}) << character.status;
  EXPECT_NE(character.status.find("stroke 4 is not joined"), std::string::npos) << character.status;
  EXPECT_NE(character.status.find("Redraw stroke 4"), std::string::npos) << character.status;
  EXPECT_EQ(character.status.find("Undo the last link"), std::string::npos) << character.status;
  EXPECT_EQ(character.status.find("strokes["), std::string::npos) << character.status;

  document.redraw_character_stroke(3);
  EXPECT_EQ(document.stroke_to_redraw(), 3);
  EXPECT_EQ(document.mode(), EditMode::character);
  double wall = 50;
  document.pen_down(links[3][0].position(), wall);
  for (size_t k = 1; k < links[3].size(); ++k) document.pen_move(links[3][k].position(), wall += 0.01);
  document.pen_up(wall += 0.01);
  EXPECT_EQ(document.stroke_to_redraw(), -1);
  ASSERT_EQ(document.content().sketch.character.strokes.size(), 7u) << "the stroke is replaced, not added";
  EXPECT_TRUE(document.scene().character.skeleton) << document.scene().character.status;
  EXPECT_EQ(document.undo_label(), "redraw character stroke 4");
  document.undo();
  EXPECT_EQ(document.content().sketch.character.strokes[3], stray);
  EXPECT_TRUE(document.scene().character.failed);
}

TEST(Document, RedrawingAStrokeIsOnlyOfferedForAStrokeThatIsThere) {
  Document document;  // the preset human: no strokes of its own
  document.redraw_character_stroke(0);
  EXPECT_EQ(document.stroke_to_redraw(), -1);
  document.apply(edit::RedrawCharacter{});
  document.apply(edit::AddCharacterStroke{arc(0, 0.5, 0.1, 0)});
  document.redraw_character_stroke(1);
  EXPECT_EQ(document.stroke_to_redraw(), -1);
  document.redraw_character_stroke(0);
  EXPECT_EQ(document.stroke_to_redraw(), 0);
  document.apply(edit::AddCharacterStroke{arc(0, 0.5, 0.1, 1)});  // any other edit cancels it
  EXPECT_EQ(document.stroke_to_redraw(), -1);
}

TEST(Document, NewDocumentForgetsEverything) {
  Document document;
  document.apply(edit::AddMotionStroke{arc(0, 0.6, 0.2, 0)});
  document.new_document();
  EXPECT_EQ(document.content(), default_content());
  EXPECT_FALSE(document.dirty());
  EXPECT_FALSE(document.can_undo());
  EXPECT_TRUE(document.path().empty());
}

TEST(Document, WhatAVocabularysPluginsLogReachesTheLogPanel) {
  // A user's vocabulary whose plugin (tests/vocabulary/broken_plugins/lifecycle.c) logs as it
  // loads, approved as the editor would after "Trust and load".
  fs::path dir = temp_dir("plugin_log");
  fs::create_directories(dir / "vocabularies/logs/programs");
  std::ofstream(dir / "vocabularies/logs/vocabulary.json") << R"({"plugins": ["lifecycle"]})";
  ::setenv("DOODLE_VOCABULARY_PATH", (dir / "vocabularies").c_str(), 1);
  ::setenv("DOODLE_PLUGIN_PATH", test::binary_path("test-plugins").c_str(), 1);
  ::setenv("XDG_CONFIG_HOME", (dir / "config").c_str(), 1);
  ASSERT_TRUE(approve_plugin(test::binary_path("test-plugins/lifecycle.so")));
  {
    Document document;
    document.apply(edit::SetVocabulary{"logs", "human"});
    auto logged = [&](LogLevel level, const std::string& text) {
      return std::any_of(document.log.entries().begin(), document.log.entries().end(),
                         [&](const LogEntry& e) { return e.level == level && e.text == text; });
    };
    EXPECT_TRUE(logged(LogLevel::info, "plugin lifecycle: hello from init"));
    EXPECT_TRUE(logged(LogLevel::warning, "plugin lifecycle: warning: a warning from init"));
    document.apply(edit::SetThreshold{"h_walk", 0.3});
    size_t hellos = std::count_if(document.log.entries().begin(), document.log.entries().end(),
                                  [](const LogEntry& e) { return e.text == "plugin lifecycle: hello from init"; });
    EXPECT_EQ(hellos, 1u) << "logged once, when the vocabulary was read, not at each recompute";
  }
  ::unsetenv("DOODLE_VOCABULARY_PATH");
  ::unsetenv("DOODLE_PLUGIN_PATH");
  ::unsetenv("XDG_CONFIG_HOME");
  fs::remove_all(dir);
}

TEST(VocabularyThresholds, SavedIntoACopyOfTheVocabulary) {
  fs::path dir = temp_dir("vocab");
  fs::copy(test::source_path("vocabularies/human/vocabulary.json"), dir / "vocabulary.json");
  auto written = write_vocabulary_thresholds(dir.string(), {{"h_walk", 0.33}, {"pause_min_time", 0.2}});
  ASSERT_TRUE(written) << written.error().text();
  std::ifstream in(dir / "vocabulary.json");
  auto root = nlohmann::json::parse(in);
  EXPECT_NEAR(root["thresholds"]["h_walk"].template get<double>(), 0.33, 1e-12);
  EXPECT_NEAR(root["thresholds"]["pause_min_time"].template get<double>(), 0.2, 1e-12);
  EXPECT_EQ(root["name"], "human") << "the rest of the file is kept";
  EXPECT_FALSE(fs::exists(dir / "vocabulary.json.tmp"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace doodle::editor

namespace doodle::editor {
namespace {

// A slider change re-runs recognition and synthesis synchronously: it must stay well within a
// frame or two even for a long doodle (the inspector shows the figure; docs/editor.md).
// Prints how long a slider change takes on a long doodle (a figure for docs/benchmarks.md, not
// an assertion: these machines are shared) and checks the change reaches the recognition.
TEST(DocumentPerformance, ThresholdChangeOnALongDoodleRerunsTheRecognition) {
  auto rng = test::seeded_rng(77);
  test::DoodleOptions options;
  options.gestures = 80;
  options.profile = test::InputProfile::tablet;
  test::GeneratedDoodle doodle = test::generate_doodle(rng, options);
  Document document;
  for (const auto& stroke : doodle.motion) document.apply(edit::AddMotionStroke{stroke});
  size_t points = document.scene().motion.points.size();
  ASSERT_GT(points, 5000u);
  double worst = 0, total = 0;
  const int runs = 5;
  for (int i = 0; i < runs; ++i) {
    auto start = std::chrono::steady_clock::now();
    document.apply(edit::SetThreshold{"h_walk", 0.38 + 0.01 * i});
    double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    worst = std::max(worst, ms);
    total += ms;
  }
  std::printf("slider change on %zu points, %zu motions: mean %.1f ms, worst %.1f ms (recognition %.1f, synthesis %.1f)\n",
              points, document.scene().recognition.motions.size(), total / runs, worst, document.scene().recognition_ms,
              document.scene().synthesis_ms);
  EXPECT_GE(document.scene().recognition.motions.size(), 40u);
  EXPECT_DOUBLE_EQ(document.scene().vocabulary->thresholds.h_walk, 0.38 + 0.01 * (runs - 1));
}

}  // namespace
}  // namespace doodle::editor
