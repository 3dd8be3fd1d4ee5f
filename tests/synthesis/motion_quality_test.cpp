// The qualities a viewer notices, measured on every motion type (forward and backward) and on
// mixed sequences, for the preset human, the mech-bot and characters of unusual proportions:
// planted feet do not slide, feet stay out of the ground, land where the gesture ends, the COM
// apex matches the drawn height, each motion lasts as long as its drawing, and nothing pops.
// Prints one row of figures per motion: build-syn/bin/synthesis_tests --gtest_filter='*MotionQuality*'
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <set>

#include "skeleton_fixtures.hpp"
#include "synthesis_fixtures.hpp"

namespace doodle::test {
namespace {

constexpr double kFrame = 1.0 / 60;
constexpr double kStep = 1.0 / 500;  // fine sampling for contacts, speeds and COM

const std::set<std::string> kFlightTypes = {"tuck_jump", "hop", "jump", "leap", "front_flip", "back_flip",
                                            "flip_twist", "butterfly", "front_handspring"};
// Motions after which both feet are at the end of the gesture (the others: at least one).
const std::set<std::string> kBothFeetLand = {"tuck_jump", "hop", "jump", "leap", "front_flip", "back_flip",
                                             "flip_twist", "butterfly", "front_handspring"};
const std::set<std::string> kNoLanding = {"stand", "unknown"};
const std::set<std::string> kBackward = {"walk", "tiptoe", "stomp_walk", "stiff_walk", "moonwalk", "shuffle", "slide",
                                         "hop", "jump", "leap", "front_flip", "back_flip", "front_handspring"};

struct Figures {
  double slide = 0;        // metres, planted ball of foot
  double penetration = 0;  // metres below the ground, feet measured from their soles
  double body_below = 0;   // metres below the ground, any other joint
  double landing = -1;     // metres from Motion::end.x
  double apex_error = -1;  // fraction of the drawn height
  double duration_error = 0;  // seconds
  double frame_jump = 0;   // metres, largest joint displacement between 60 fps frames
  double speed = 0;        // m/s, fastest joint
  JointId fastest = JointId::hip;
  double fastest_at = 0;   // seconds into the motion
};

const JointId kFootJoints[] = {JointId::right_ankle, JointId::right_ball, JointId::right_toe,
                               JointId::left_ankle,  JointId::left_ball,  JointId::left_toe};

bool is_foot(size_t joint) {
  for (JointId id : kFootJoints)
    if (size_t(id) == joint) return true;
  return false;
}

// Measures every motion of an animation; one Figures per motion.
std::vector<Figures> measure(const Skeleton& skeleton, const Animation& animation, const std::vector<Motion>& motions) {
  std::vector<Figures> figures(motions.size());
  const double sole = skeleton.hip_height - skeleton.leg_length;
  const std::vector<JointId> joints_baked = baked_joint_ids(skeleton);
  const JointId balls[2] = {JointId::right_ball, JointId::left_ball};
  const JointId ankles[2] = {JointId::right_ankle, JointId::left_ankle};
  Pose pose;
  std::array<Vec2, size_t(JointId::count)> joints, previous;
  std::array<Vec2, 2> anchor{};
  std::array<bool, 2> was_planted{false, false};
  std::vector<double> first_seen(motions.size(), -1), last_seen(motions.size(), -1), top_com(motions.size(), -1e9);
  const double duration = animation.duration();
  const size_t steps = size_t(std::ceil(duration / kStep));
  for (size_t k = 0; k <= steps; ++k) {
    double t = std::min(duration, double(k) * kStep);
    animation.joints_into(t, pose, joints);
    int motion = animation.motion_at(t);
    Figures* f = motion >= 0 ? &figures[size_t(motion)] : nullptr;
    if (motion >= 0) {
      if (first_seen[size_t(motion)] < 0) first_seen[size_t(motion)] = t;
      last_seen[size_t(motion)] = t;
      animation.sample_into(t, pose);
      top_com[size_t(motion)] = std::max(top_com[size_t(motion)], center_of_mass(skeleton, pose).y);
    }
    for (int leg = 0; leg < 2; ++leg) {
      bool planted = animation.foot_state(t, leg) == FootState::planted;
      Vec2 ball = joints[size_t(balls[leg])];
      if (planted && !was_planted[size_t(leg)]) anchor[size_t(leg)] = ball;
      if (planted && f) f->slide = std::max(f->slide, glm::length(ball - anchor[size_t(leg)]));
      was_planted[size_t(leg)] = planted;
    }
    if (f) {
      for (JointId id : joints_baked) {
        size_t j = size_t(id);
        if (is_foot(j)) f->penetration = std::max(f->penetration, sole - joints[j].y);
        else f->body_below = std::max(f->body_below, -joints[j].y);
        double speed = k > 0 ? glm::length(joints[j] - previous[j]) / kStep : 0;
        if (speed > f->speed) f->speed = speed, f->fastest = id, f->fastest_at = t - (motions[size_t(motion)].t0 - animation.start_time());
      }
    }
    previous = joints;
  }
  // Per-frame displacement on the 60 fps grid, as `bake` would give it.
  auto frames = bake(animation, 60);
  for (size_t i = 1; i < frames.size(); ++i) {
    int motion = frames[i].motion >= 0 ? frames[i].motion : frames[i - 1].motion;
    if (motion < 0) continue;
    for (JointId id : joints_baked)
      figures[size_t(motion)].frame_jump = std::max(figures[size_t(motion)].frame_jump,
                                                    glm::length(frames[i].joints[size_t(id)] - frames[i - 1].joints[size_t(id)]));
  }
  for (size_t i = 0; i < motions.size(); ++i) {
    const Motion& m = motions[i];
    Figures& f = figures[i];
    double measured = last_seen[i] - first_seen[i] + kStep;
    f.duration_error = std::abs(measured - m.duration());
    double end = m.t1 - animation.start_time();
    if (!kNoLanding.count(m.type)) {
      animation.joints_into(end, pose, joints);
      double right = std::abs(joints[size_t(ankles[0])].x - m.end.x), left = std::abs(joints[size_t(ankles[1])].x - m.end.x);
      f.landing = kBothFeetLand.count(m.type) ? std::max(right, left) : std::min(right, left);
    }
    if (kFlightTypes.count(m.type)) f.apex_error = std::abs(top_com[i] - m.height) / m.height;
  }
  return figures;
}

void print_header() {
  std::printf("%-11s %-17s %-4s %8s %8s %8s %8s %8s %8s %8s %8s  %s\n", "character", "motion", "dir", "slide_mm", "pen_mm",
              "body_mm", "land_mm", "apex_%", "dur_ms", "frame_cm", "max_m/s", "fastest");
}

void print_row(const std::string& character, const Motion& m, const Figures& f) {
  auto opt = [](double v, double scale) {
    char text[32];
    if (v < 0) std::snprintf(text, sizeof text, "-");
    else std::snprintf(text, sizeof text, "%.1f", v * scale);
    return std::string(text);
  };
  std::printf("%-11s %-17s %-4s %8.2f %8.2f %8.2f %8s %8s %8.2f %8.1f %8.1f  %s@%.2fs\n", character.c_str(), m.type.c_str(),
              m.direction == Direction::backward ? "back" : m.direction == Direction::forward ? "fwd" : "-",
              f.slide * 1000, std::max(0.0, f.penetration) * 1000, std::max(0.0, f.body_below) * 1000,
              opt(f.landing, 1000).c_str(), opt(f.apex_error, 100).c_str(), f.duration_error * 1000, f.frame_jump * 100,
              f.speed, to_string(f.fastest), f.fastest_at);
}

void check(const std::string& character, const Motion& m, const Figures& f) {
  SCOPED_TRACE(character + " " + m.type + (m.direction == Direction::backward ? " backward" : ""));
  EXPECT_LT(f.slide, 0.005) << "a planted foot slides";
  EXPECT_LT(f.penetration, 0.01) << "a foot goes into the ground";
  if (m.type != "front_handspring") {
    EXPECT_LT(f.body_below, 0.01) << "the body goes into the ground";
  }
  if (f.landing >= 0) {
    EXPECT_LT(f.landing, 0.03) << "the feet do not land where the gesture ends";
  }
  if (f.apex_error >= 0) {
    EXPECT_LT(f.apex_error, 0.10) << "the COM apex misses the drawn height";
  }
  EXPECT_LE(f.duration_error, kFrame + 1e-9) << "the motion does not last as long as its drawing";
  EXPECT_LT(f.speed, 60.0) << "a joint pops (moves faster than 60 m/s)";
  EXPECT_LT(f.frame_jump, 1.0) << "a joint jumps more than 1 m between frames";
}

void run_sequence(const NamedSkeleton& character, const std::vector<Motion>& motions, size_t first_reported,
                  double tail = 0.3) {
  SynthesisOptions options;
  options.end_time = motions.back().t1 + tail;
  auto animation = synthesize(character.skeleton, motions, human_programs(), options);
  ASSERT_TRUE(animation.ok()) << animation.error().text();
  EXPECT_NEAR(animation->duration(), options.end_time - motions.front().t0, 1e-9);
  auto figures = measure(character.skeleton, *animation, motions);
  for (size_t i = first_reported; i < motions.size(); ++i) {
    print_row(character.name, motions[i], figures[i]);
    check(character.name, motions[i], figures[i]);
  }
}

void every_motion_alone(const NamedSkeleton& character) {
  const double scale = character.skeleton.leg_length / 0.84;
  const double com = center_of_mass(character.skeleton, reference_pose(character.skeleton)).y;
  print_header();
  for (const MotionRecipe& recipe : motion_recipes()) {
    for (bool backward : {false, true}) {
      if (backward && !kBackward.count(recipe.type)) continue;
      std::vector<Motion> motions;
      size_t reported = 0;
      double x = 0.2, t = 1.0;
      if (recipe.type == "leap") {  // a leap comes after a walking step
        motions.push_back(motion_from(motion_recipes()[0], x, t, scale, backward, com));
        x = motions.back().end.x, t = motions.back().t1, reported = 1;
      }
      motions.push_back(motion_from(recipe, x, t, scale, backward != (recipe.distance < 0), com));
      run_sequence(character, motions, reported);
    }
  }
}

void mixed_sequence(const NamedSkeleton& character) {
  const double scale = character.skeleton.leg_length / 0.84;
  const double com = center_of_mass(character.skeleton, reference_pose(character.skeleton)).y;
  const char* order[] = {"walk", "walk", "jump", "walk", "leap", "front_flip", "stand", "back_flip", "moonwalk",
                         "moonwalk", "shuffle", "slide", "stomp_in_place", "hop", "tiptoe", "stomp_walk", "tuck_jump",
                         "butterfly", "walk", "stiff_walk", "front_handspring", "unknown", "flip_twist", "walk"};
  std::vector<Motion> motions;
  double x = 0, t = 0.25;
  for (const char* type : order) {
    for (const MotionRecipe& recipe : motion_recipes())
      if (recipe.type == type) {
        Motion m = motion_from(recipe, x, t, scale, false, com);
        if (std::string(type) == "front_flip") {  // a double flip, drawn with two loops: taller and longer
          m = motion_from({"front_flip", 1.2, 1.5, 2.2, 0.5, 2}, x, t, scale, false, com);
        }
        motions.push_back(m);
      }
    x = motions.back().end.x;
    t = motions.back().t1 + (motions.size() % 3 == 0 ? 0.12 : 0.0);  // some pauses between gestures
  }
  print_header();
  run_sequence(character, motions, 0, 0.6);
}

// The preset characters as character inference builds them from vocabularies/<name>/character.json.
NamedSkeleton inferred_preset(const std::string& name, CharacterKind kind) {
  std::ifstream in(source_path("vocabularies/" + name + "/character.json"));
  nlohmann::json data = nlohmann::json::parse(in);
  std::vector<Polyline> strokes;
  for (const auto& stroke : data["strokes"]) {
    Polyline line;
    for (const auto& point : stroke) line.push_back({point[0].get<double>(), point[1].get<double>()});
    strokes.push_back(std::move(line));
  }
  auto skeleton = infer_skeleton(kind, strokes);
  if (!skeleton) ADD_FAILURE() << name << ": " << skeleton.error().text();
  return {"inferred_" + name, skeleton ? *skeleton : Skeleton{}};
}

class MotionQuality : public ::testing::TestWithParam<int> {};
TEST_P(MotionQuality, EveryMotionAloneForwardAndBackward) { every_motion_alone(all_test_skeletons()[size_t(GetParam())]); }
TEST_P(MotionQuality, MixedSequence) { mixed_sequence(all_test_skeletons()[size_t(GetParam())]); }

TEST(MotionQualityInferred, PresetHumanAndMechbot) {
  for (auto [name, kind] : {std::pair{"human", CharacterKind::human}, std::pair{"mechbot", CharacterKind::mechbot}}) {
    NamedSkeleton character = inferred_preset(name, kind);
    ASSERT_FALSE(character.skeleton.bones.empty());
    every_motion_alone(character);
    mixed_sequence(character);
  }
}

INSTANTIATE_TEST_SUITE_P(Characters, MotionQuality, ::testing::Range(0, 4), [](const auto& info) {
  return all_test_skeletons()[size_t(info.param)].name;
});

}  // namespace
}  // namespace doodle::test
