// Shared by the synthesis tests: the human vocabulary's programs read from the source tree, and
// hand-built motions with plausible sketch-derived parameters (scaled to a character's legs).
#pragma once
#include <doodle/motion.hpp>
#include <doodle/synthesis.hpp>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "test_support.hpp"

namespace doodle::test {

// The programs of a bundled vocabulary (the folder or folders its vocabulary.json names, *.json
// by file stem, the first folder holding a program giving it), as the vocabulary loader hands
// them over.
inline nlohmann::json vocabulary_programs(const std::string& vocabulary) {
  const std::filesystem::path folder = source_path("vocabularies/" + vocabulary);
  std::ifstream description(folder / "vocabulary.json");
  nlohmann::json folders = nlohmann::json::parse(description).value("programs", nlohmann::json("programs"));
  if (folders.is_string()) folders = nlohmann::json::array({folders});
  nlohmann::json programs = nlohmann::json::object();
  for (const auto& programs_folder : folders)
    for (const auto& entry : std::filesystem::directory_iterator(folder / programs_folder.get<std::string>())) {
      if (entry.path().extension() != ".json" || programs.contains(entry.path().stem().string())) continue;
      std::ifstream in(entry.path());
      programs[entry.path().stem().string()] = nlohmann::json::parse(in);
    }
  return programs;
}
inline nlohmann::json human_programs() { return vocabulary_programs("human"); }

// A gesture from x0 to x1 over [t0, t1] whose apex (height above the ground) comes at alpha of
// the way through in time and space.
inline Motion make_motion(const std::string& type, double x0, double x1, double t0, double t1, double height,
                          double alpha = 0.5, int rotations = 0) {
  Motion m;
  m.type = type;
  m.direction = x1 > x0 + 1e-9 ? Direction::forward : x1 < x0 - 1e-9 ? Direction::backward : Direction::none;
  m.t0 = t0;
  m.t1 = t1;
  m.start = {x0, 0};
  m.end = {x1, 0};
  m.apex = {x0 + alpha * (x1 - x0), height};
  m.t_apex = t0 + alpha * (t1 - t0);
  m.height = height;
  m.rotations = rotations;
  m.feet_together = type != "leap";
  return m;
}

// One motion of each kind as a user would draw it for the preset human (leg 0.84 m, standing
// COM 0.97 m); other characters get lengths scaled by their legs and jump heights kept as far
// above their own standing COM (scaled the same way).
struct MotionRecipe {
  std::string type;
  double distance, duration, height, alpha;
  int rotations;
};
inline std::vector<MotionRecipe> motion_recipes() {
  return {
      {"walk", 0.6, 0.5, 0.15, 0.5, 0},        {"tiptoe", 0.4, 0.45, 0.10, 0.25, 0},
      {"stomp_walk", 0.5, 0.6, 0.25, 0.75, 0}, {"stiff_walk", 0.5, 0.5, 0.12, 0.5, 0},
      {"moonwalk", -0.4, 0.7, 0.10, 0.5, 0},   {"shuffle", 0.35, 0.4, 0.0, 0.5, 0},
      {"slide", 1.5, 0.9, 0.0, 0.5, 0},        {"stomp_in_place", 0.0, 0.6, 0.30, 0.5, 0},
      {"tuck_jump", 0.0, 1.0, 1.50, 0.5, 0},   {"hop", 0.5, 0.8, 1.30, 0.5, 0},
      {"jump", 1.5, 0.9, 1.50, 0.5, 0},        {"leap", 1.4, 0.8, 1.30, 0.5, 0},
      {"front_flip", 1.2, 1.2, 1.90, 0.5, 1},  {"back_flip", 1.0, 1.2, 1.90, 0.5, 1},
      {"flip_twist", 1.0, 1.2, 1.90, 0.5, 2},  {"butterfly", 1.0, 1.0, 1.50, 0.5, 0},
      {"front_handspring", 1.2, 1.0, 1.60, 0.5, 1}, {"stand", 0.0, 0.8, 0.0, 0.5, 0},
      {"unknown", 0.0, 0.5, 0.0, 0.5, 0},
      // The mech-bot's gaits (vocabularies/mechbot), drawn as the human motions whose drawing
      // they take: march as stomp_walk, skitter as tiptoe, quake_stomp as stomp_in_place,
      // thruster_hop as hop, spring_jump as tuck_jump.
      {"march", 0.5, 0.6, 0.25, 0.75, 0},      {"skitter", 0.4, 0.45, 0.10, 0.25, 0},
      {"quake_stomp", 0.0, 0.6, 0.30, 0.5, 0}, {"thruster_hop", 0.5, 0.8, 1.30, 0.5, 0},
      {"spring_jump", 0.0, 1.0, 1.50, 0.5, 0},
  };
}

constexpr double kPresetStandingCom = 0.97;
inline Motion motion_from(const MotionRecipe& r, double x0, double t0, double scale, bool backward = false,
                          double standing_com = kPresetStandingCom) {
  double distance = r.distance * scale * (backward ? -1 : 1);
  double height = r.height > 0.6 ? standing_com + (r.height - kPresetStandingCom) * scale : r.height * scale;
  Motion m = make_motion(r.type, x0, x0 + distance, t0, t0 + r.duration, height, r.alpha, r.rotations);
  if (r.type == "stand" || r.type == "unknown" || r.type == "stomp_in_place" || r.type == "tuck_jump" ||
      r.type == "quake_stomp" || r.type == "spring_jump")
    m.direction = Direction::none;
  return m;
}

}  // namespace doodle::test
