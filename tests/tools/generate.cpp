// doodle_generate: writes a generated doodle as a sketch file, to look at what the tests draw.
// usage: doodle_generate [--kind NAME | --sequence NAME,NAME,...] [--backward] [--profile NAME] [--clean]
//                        [--seed N] [--gestures N] [--explain]
// --clean draws without noise, hesitations or lifts (to look at a gesture's ideal shape); a
// sequence item prefixed with '-' is drawn backwards.
#include <doodle/recognizer.hpp>
#include <doodle/sketch.hpp>
#include <doodle/vocabulary.hpp>

#include <cstdio>
#include <cstring>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>

#include "doodle_generator.hpp"

int main(int argc, char** argv) {
  using namespace doodle;
  std::string kind_name, sequence, profile_name = "tablet";
  bool backward = false, explain = false, clean = false;
  unsigned long long seed = 1;
  size_t gestures = 6;
  for (int i = 1; i < argc; ++i) {
    std::string arg = argv[i];
    auto next = [&]() { return i + 1 < argc ? std::string(argv[++i]) : std::string(); };
    if (arg == "--kind") kind_name = next();
    else if (arg == "--backward") backward = true;
    else if (arg == "--explain") explain = true;
    else if (arg == "--clean") clean = true;
    else if (arg == "--sequence") sequence = next();
    else if (arg == "--profile") profile_name = next();
    else if (arg == "--seed") seed = std::stoull(next());
    else if (arg == "--gestures") gestures = std::stoul(next());
    else {
      std::cerr << "usage: doodle_generate [--kind NAME | --sequence NAME,...] [--backward] [--profile NAME] [--clean]"
                   " [--seed N] [--gestures N] [--explain]\n";
      return 2;
    }
  }
  test::DoodleOptions options;
  bool found_profile = false;
  for (auto p : test::kInputProfiles)
    if (profile_name == test::profile_name(p)) options.profile = p, found_profile = true;
  if (!found_profile) {
    std::cerr << "unknown profile " << profile_name << "\n";
    return 2;
  }
  options.gestures = gestures;
  if (clean) {
    test::InputConditions still;
    still.rate_hz = 100;
    still.hesitation_probability = 0;
    options.conditions = still;
  }
  auto find_kind = [](const std::string& name) -> std::optional<test::GestureKind> {
    for (auto k : test::kGestureKinds)
      if (name == test::gesture_name(k)) return k;
    return std::nullopt;
  };
  std::mt19937_64 rng(seed);
  test::GeneratedDoodle doodle;
  if (!sequence.empty()) {
    std::vector<std::pair<test::GestureKind, Direction>> items;
    std::stringstream list(sequence);
    for (std::string item; std::getline(list, item, ',');) {
      bool back = !item.empty() && item[0] == '-';
      auto kind = find_kind(back ? item.substr(1) : item);
      if (!kind) {
        std::cerr << "unknown gesture kind " << item << "\n";
        return 2;
      }
      items.push_back({*kind, back ? Direction::backward : Direction::forward});
    }
    doodle = test::draw_gestures(rng, items, options);
  } else if (kind_name.empty()) {
    doodle = test::generate_doodle(rng, options);
  } else {
    bool found = false;
    for (auto k : test::kGestureKinds)
      if (kind_name == test::gesture_name(k)) {
        doodle = test::draw_gesture(rng, k, backward ? Direction::backward : Direction::forward, options);
        found = true;
      }
    if (!found) {
      std::cerr << "unknown gesture kind " << kind_name << "\n";
      return 2;
    }
  }
  SketchFile sketch;
  sketch.character.preset = "human";
  sketch.motion = doodle.motion;
  nlohmann::json expected = nlohmann::json::array();
  for (const auto& g : doodle.gestures)
    expected.push_back({{"type", g.type}, {"direction", to_string(g.direction)}, {"t0", g.t0}, {"t1", g.t1},
                        {"word", g.word}, {"height", g.height}, {"rotations", g.rotations}});
  sketch.extra_top["expected"] = expected;
  if (!explain) {
    std::cout << write_sketch(sketch);
    return 0;
  }
  // --explain: what was drawn against what recognition made of it.
  auto vocabulary = load_vocabulary("human");
  if (!vocabulary) return 1;
  Recognition r = recognize(flatten_motion(doodle.motion), **vocabulary, (*vocabulary)->thresholds);
  std::string tokens;
  for (auto& t : r.tokens) tokens.push_back(t.symbol);
  std::cout << "tokens: " << tokens << "\n";
  for (auto& g : doodle.gestures)
    std::printf("expected %-16s %-8s t %.2f-%.2f word %-8s h %.2f\n", g.type.c_str(), to_string(g.direction), g.t0, g.t1, g.word.c_str(), g.height);
  for (size_t i = 0; i < r.motions.size(); ++i)
    std::printf("got      %-16s %-8s t %.2f-%.2f word %-8s %s\n", r.motions[i].type.c_str(), to_string(r.motions[i].direction),
                r.motions[i].t0, r.motions[i].t1, r.traces[i].word.c_str(), r.traces[i].reason.c_str());
  return 0;
}
