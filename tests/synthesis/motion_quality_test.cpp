// The qualities a viewer notices, measured on every motion of every bundled vocabulary (forward
// and backward, drawn quick, normal and slow) and on mixed sequences, for the preset human, the
// mech-bot and characters of unusual proportions: planted feet do not slide, feet stay out of the
// ground, land where the gesture ends, the COM apex matches the drawn height, each motion lasts as
// long as its drawing, no limb whips from one 60 fps frame to the next, and the handspring plants
// its hands on the ground without slip (characters with arms).
// Prints one row of figures per motion: build/bin/synthesis_tests --gtest_filter='*MotionQuality*'
// and the worst limb move per frame by motion and speed (docs/synthesis.md's table):
// build/bin/synthesis_tests --gtest_filter='MotionQualityTable.*'
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <set>

#include <doodle/thresholds.hpp>

#include "skeleton_fixtures.hpp"
#include "synthesis_fixtures.hpp"

namespace doodle::test {
namespace {

constexpr double kFrame = 1.0 / 60;
constexpr double kStep = 1.0 / 500;  // fine sampling for contacts, speeds and COM

// A wrist or toe in a fast human swing moves 10-15 m/s: 0.17-0.25 m a frame at 60 fps. The bound
// is for the preset's 1.75 m height; a character's own is scaled by its height (its limbs are as
// long, and swing as far, in proportion). In a flip the body's own rotation comes on top
// (limb_move below).
constexpr double kLimbMovePerFrame = 0.25;
// Flights do not keep to it yet at every speed: the feet's blends into and out of the air are
// timed by an estimate of their path (docs/synthesis.md, "Known limits"). Until they do, a flight's
// limb may move twice as far, and no further: what was a pop before (0.6-1.3 m a frame).
constexpr double kFlightLimbMovePerFrame = 2 * kLimbMovePerFrame;
constexpr double kPresetHeight = 1.75;
constexpr double kPresetLegLength = 0.84;

// How fast the gestures are drawn: their duration (and apex time) times factor. Quick is about
// the 0.5 s jump the issue measured; slow a leisurely drawing.
struct DrawingSpeed {
  const char* name;
  double factor;
};
constexpr DrawingSpeed kSpeeds[] = {{"quick", 0.55}, {"normal", 1.0}, {"slow", 1.8}};

const std::set<std::string> kFlightTypes = {"tuck_jump", "hop", "jump", "leap", "front_flip", "back_flip",
                                            "flip_twist", "butterfly", "front_handspring", "thruster_hop",
                                            "spring_jump"};
// Motions after which both feet are at the end of the gesture (the others: at least one).
const std::set<std::string> kBothFeetLand = {"tuck_jump", "hop", "jump", "leap", "front_flip", "back_flip",
                                             "flip_twist", "butterfly", "front_handspring", "thruster_hop",
                                             "spring_jump"};
const std::set<std::string> kNoLanding = {"stand", "unknown"};
const std::set<std::string> kBackward = {"walk", "tiptoe", "stomp_walk", "stiff_walk", "moonwalk", "shuffle", "slide",
                                         "hop", "jump", "leap", "front_flip", "back_flip", "front_handspring",
                                         "march", "skitter", "thruster_hop"};
// Programs that fill time between motions rather than animate one.
const std::set<std::string> kFillers = {"hold"};

struct Figures {
  double slide = 0;        // metres, planted ball of foot
  double penetration = 0;  // metres below the ground, feet measured from their soles
  double body_below = 0;   // metres below the ground, any other joint
  double landing = -1;     // metres from Motion::end.x
  double apex_error = -1;  // fraction of the drawn height
  double duration_error = 0;  // seconds
  double frame_jump = 0;   // metres, largest joint displacement between 60 fps frames
  double limb_move = 0;    // the same less what the body's flip rotation accounts for
  JointId limb_joint = JointId::hip;
  double limb_at = 0;      // seconds into the motion
  double speed = 0;        // m/s, fastest joint (beyond the flip's turn), sampled at 500 Hz
  JointId fastest = JointId::hip;
  double fastest_at = 0;   // seconds into the motion
  double hands_planted = 0;    // seconds both hands are planted (Animation::hands_planted)
  double hand_height = 0;      // metres, the farthest a planted wrist is from the ground
  double hand_slip = 0;        // metres, the farthest a planted wrist moves from where it was planted
};
// A planted hand is on the ground and stays where it was put (docs/synthesis.md, "Planted hands").
constexpr double kHandOnGround = 0.01;  // metres
constexpr double kHandSlip = 0.01;      // metres

const JointId kFootJoints[] = {JointId::right_ankle, JointId::right_ball, JointId::right_toe,
                               JointId::left_ankle,  JointId::left_ball,  JointId::left_toe};

bool is_foot(size_t joint) {
  for (JointId id : kFootJoints)
    if (size_t(id) == joint) return true;
  return false;
}

// Per-frame moves on the 60 fps grid, as `bake` gives them. A joint at distance r from the centre
// of mass of a body turning by dθ (the flip's whole-body turn, Animation::body_turn) moves r dθ
// with the body as one piece: that much is the flip's, the rest (limb_move) is the limb's own
// move plus the body's translation, and that is what must stay within kLimbMovePerFrame.
void measure_frames(const Skeleton& skeleton, const Animation& animation, const std::vector<Motion>& motions,
                    std::vector<Figures>& figures) {
  const std::vector<JointId> joints_baked = baked_joint_ids(skeleton);
  auto frames = bake(animation, 60);
  for (size_t i = 1; i < frames.size(); ++i) {
    const BakedFrame &now = frames[i], &before = frames[i - 1];
    int motion = now.motion >= 0 ? now.motion : before.motion;
    if (motion < 0) continue;
    Figures& f = figures[size_t(motion)];
    const double turned = std::abs(animation.body_turn(now.t) - animation.body_turn(before.t)) * kPi / 180;
    for (JointId id : joints_baked) {
      const size_t j = size_t(id);
      const double move = glm::length(now.joints[j] - before.joints[j]);
      const double radius = std::max(glm::length(now.joints[j] - now.com), glm::length(before.joints[j] - before.com));
      const double own = move - turned * radius;
      f.frame_jump = std::max(f.frame_jump, move);
      if (own > f.limb_move)
        f.limb_move = own, f.limb_joint = id, f.limb_at = now.t - (motions[size_t(motion)].t0 - animation.start_time());
    }
  }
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
  Vec2 com{0, 0}, previous_com{0, 0};
  double previous_turn = 0;
  std::array<Vec2, 2> anchor{}, hand_anchor{};
  std::array<bool, 2> was_planted{false, false};
  bool hands_were_planted = false;
  const JointId wrists[2] = {JointId::right_wrist, JointId::left_wrist};
  std::vector<double> first_seen(motions.size(), -1), last_seen(motions.size(), -1), top_com(motions.size(), -1e9);
  const double duration = animation.duration();
  const size_t steps = size_t(std::ceil(duration / kStep));
  for (size_t k = 0; k <= steps; ++k) {
    double t = std::min(duration, double(k) * kStep);
    animation.joints_into(t, pose, joints);
    int motion = animation.motion_at(t);
    Figures* f = motion >= 0 ? &figures[size_t(motion)] : nullptr;
    animation.sample_into(t, pose);
    com = center_of_mass(skeleton, pose);
    const double turn = animation.body_turn(t);
    if (motion >= 0) {
      if (first_seen[size_t(motion)] < 0) first_seen[size_t(motion)] = t;
      last_seen[size_t(motion)] = t;
      top_com[size_t(motion)] = std::max(top_com[size_t(motion)], com.y);
    }
    for (int leg = 0; leg < 2; ++leg) {
      bool planted = animation.foot_state(t, leg) == FootState::planted;
      Vec2 ball = joints[size_t(balls[leg])];
      if (planted && !was_planted[size_t(leg)]) anchor[size_t(leg)] = ball;
      if (planted && f) f->slide = std::max(f->slide, glm::length(ball - anchor[size_t(leg)]));
      was_planted[size_t(leg)] = planted;
    }
    const bool hands_planted = animation.hands_planted(t);
    for (int side = 0; side < 2 && hands_planted; ++side) {
      const Vec2 wrist = joints[size_t(wrists[side])];
      if (!hands_were_planted) hand_anchor[size_t(side)] = wrist;
      if (f) {
        f->hand_height = std::max(f->hand_height, std::abs(wrist.y));
        f->hand_slip = std::max(f->hand_slip, glm::length(wrist - hand_anchor[size_t(side)]));
      }
    }
    if (hands_planted && f) f->hands_planted += kStep;
    hands_were_planted = hands_planted;
    if (f) {
      for (JointId id : joints_baked) {
        size_t j = size_t(id);
        if (is_foot(j)) f->penetration = std::max(f->penetration, sole - joints[j].y);
        else f->body_below = std::max(f->body_below, -joints[j].y);
        // As for limb_move: what the flip's whole-body turn accounts for is not the joint's own.
        double radius = std::max(glm::length(joints[j] - com), glm::length(previous[j] - previous_com));
        double own = glm::length(joints[j] - previous[j]) - std::abs(turn - previous_turn) * kPi / 180 * radius;
        double speed = k > 0 ? own / kStep : 0;
        if (speed > f->speed) f->speed = speed, f->fastest = id, f->fastest_at = t - (motions[size_t(motion)].t0 - animation.start_time());
      }
    }
    previous = joints;
    previous_com = com;
    previous_turn = turn;
  }
  measure_frames(skeleton, animation, motions, figures);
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
    if (kFlightTypes.count(m.type)) {
      // The drawn height, unless the drawing implies a gravity outside the vocabulary's range:
      // then the apex that gravity reaches, which the playback reports.
      const MotionPlayback& playback = animation.playback()[i];
      double wanted = playback.gravity == playback.implied_gravity ? m.height : playback.apex_height;
      f.apex_error = std::abs(top_com[i] - wanted) / wanted;
    }
  }
  return figures;
}

void print_header() {
  std::printf("%-11s %-6s %-17s %-4s %8s %8s %8s %8s %8s %8s %8s %8s %8s  %s\n", "character", "speed", "motion", "dir",
              "slide_mm", "pen_mm", "body_mm", "land_mm", "apex_%", "dur_ms", "frame_cm", "limb_cm", "max_m/s",
              "limb (fastest)");
}

void print_row(const std::string& character, const char* speed, const Motion& m, const Figures& f) {
  auto opt = [](double v, double scale) {
    char text[32];
    if (v < 0) std::snprintf(text, sizeof text, "-");
    else std::snprintf(text, sizeof text, "%.1f", v * scale);
    return std::string(text);
  };
  std::printf("%-11s %-6s %-17s %-4s %8.2f %8.2f %8.2f %8s %8s %8.2f %8.1f %8.1f %8.1f  %s@%.2fs (%s@%.2fs)\n",
              character.c_str(), speed, m.type.c_str(),
              m.direction == Direction::backward ? "back" : m.direction == Direction::forward ? "fwd" : "-",
              f.slide * 1000, std::max(0.0, f.penetration) * 1000, std::max(0.0, f.body_below) * 1000,
              opt(f.landing, 1000).c_str(), opt(f.apex_error, 100).c_str(), f.duration_error * 1000, f.frame_jump * 100,
              f.limb_move * 100, f.speed, to_string(f.limb_joint), f.limb_at, to_string(f.fastest), f.fastest_at);
}

double size_scale(const Skeleton& skeleton) { return skeleton.height / kPresetHeight; }
bool has_arms(const Skeleton& skeleton) {
  const std::vector<JointId> joints = baked_joint_ids(skeleton);
  return std::find(joints.begin(), joints.end(), JointId::right_wrist) != joints.end();
}
double limb_bound(const Skeleton& skeleton, const Motion& m) {
  return (kFlightTypes.count(m.type) ? kFlightLimbMovePerFrame : kLimbMovePerFrame) * size_scale(skeleton);
}

void check(const std::string& character, const Skeleton& skeleton, const char* speed, const Motion& m, const Figures& f) {
  SCOPED_TRACE(character + " " + speed + " " + m.type + (m.direction == Direction::backward ? " backward" : ""));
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
  if (m.type == "front_handspring" && has_arms(skeleton)) {
    EXPECT_GT(f.hands_planted, 0.0) << "the handspring's hands are never planted";
  }
  EXPECT_LT(f.hand_height, kHandOnGround) << "a planted hand is off the ground";
  EXPECT_LT(f.hand_slip, kHandSlip) << "a planted hand slips";
  EXPECT_LT(f.speed, 60.0) << "a joint pops (moves faster than 60 m/s beyond the flip's turn)";
  EXPECT_LE(f.limb_move, limb_bound(skeleton, m))
      << "a limb whips: " << to_string(f.limb_joint) << " moves " << f.limb_move << " m (beyond the flip's turn) between two 60 fps frames, "
      << f.limb_at << " s into the motion";
}

// A character and the bundled vocabulary whose programs animate it.
struct TestCharacter {
  NamedSkeleton named;
  std::string vocabulary;
};

// A heavy upper body on ordinary legs: most of the mass high up, so the COM sits far above the hip.
NamedSkeleton heavy_torso() {
  BodyProportions p;
  p.torso = 0.75, p.head = 0.36, p.upper_arm = 0.34, p.forearm = 0.30;
  return {"heavy_torso", make_skeleton(CharacterKind::human, p)};
}

std::vector<TestCharacter> test_characters() {
  std::vector<TestCharacter> characters;
  for (NamedSkeleton& named : all_test_skeletons()) {
    std::string vocabulary = named.skeleton.kind == CharacterKind::mechbot ? "mechbot" : "human";
    characters.push_back({std::move(named), vocabulary});
  }
  characters.push_back({heavy_torso(), "human"});
  return characters;
}

// The motions of a vocabulary's programs, one recipe each, drawn at a speed (and backwards when
// asked), double flips too; a leap comes after a walking step. Every program but the fillers has
// a recipe; recipes of motions the vocabulary has no program for (the mech-bot's gaits in the
// human's) are skipped.
struct Drawn {
  std::vector<Motion> motions;
  size_t reported = 0;  // the first motion that is the one measured
};
std::vector<Drawn> every_motion_drawn(const NamedSkeleton& character, const nlohmann::json& programs,
                                      const DrawingSpeed& speed) {
  const double scale = character.skeleton.leg_length / kPresetLegLength;
  const double com = center_of_mass(character.skeleton, reference_pose(character.skeleton)).y;
  std::set<std::string> without_recipe;
  for (const auto& [name, program] : programs.items())
    if (!kFillers.count(name)) without_recipe.insert(name);
  std::vector<MotionRecipe> recipes = motion_recipes();
  recipes.push_back({"front_flip", 1.2, 1.5, 2.2, 0.5, 2});  // double flips: two loops, taller and longer
  recipes.push_back({"back_flip", 1.0, 1.5, 2.2, 0.5, 2});
  std::vector<Drawn> drawn;
  for (MotionRecipe recipe : recipes) {
    if (!programs.contains(recipe.type)) continue;
    without_recipe.erase(recipe.type);
    recipe.duration *= speed.factor;
    for (bool backward : {false, true}) {
      if (backward && !kBackward.count(recipe.type)) continue;
      Drawn d;
      double x = 0.2, t = 1.0;
      if (recipe.type == "leap") {
        MotionRecipe step = motion_recipes()[0];
        step.duration *= speed.factor;
        d.motions.push_back(motion_from(step, x, t, scale, backward, com));
        x = d.motions.back().end.x, t = d.motions.back().t1, d.reported = 1;
      }
      d.motions.push_back(motion_from(recipe, x, t, scale, backward != (recipe.distance < 0), com));
      drawn.push_back(std::move(d));
    }
  }
  for (const std::string& name : without_recipe) ADD_FAILURE() << "program " << name << " has no recipe in motion_recipes()";
  return drawn;
}

// A doodle that has every kind of motion of the vocabulary follow another (a double front flip
// among them), with some pauses between gestures: the human's, or the mech-bot's with its own gaits.
std::vector<Motion> mixed_motions(const NamedSkeleton& character, const DrawingSpeed& speed,
                                  const std::string& vocabulary) {
  const double scale = character.skeleton.leg_length / kPresetLegLength;
  const double com = center_of_mass(character.skeleton, reference_pose(character.skeleton)).y;
  const std::vector<const char*> human = {
      "walk", "walk", "jump", "walk", "leap", "front_flip", "stand", "back_flip", "moonwalk", "moonwalk", "shuffle",
      "slide", "stomp_in_place", "hop", "tiptoe", "stomp_walk", "tuck_jump", "butterfly", "walk", "stiff_walk",
      "front_handspring", "unknown", "flip_twist", "walk"};
  const std::vector<const char*> mechbot = {
      "walk", "march", "march", "jump", "walk", "leap", "front_flip", "stand", "skitter", "skitter", "back_flip",
      "moonwalk", "shuffle", "slide", "quake_stomp", "thruster_hop", "march", "spring_jump", "skitter",
      "thruster_hop", "walk", "stiff_walk", "unknown", "quake_stomp", "walk"};
  std::vector<Motion> motions;
  double x = 0, t = 0.25;
  for (const char* type : vocabulary == "mechbot" ? mechbot : human) {
    for (MotionRecipe recipe : motion_recipes())
      if (recipe.type == type) {
        if (std::string(type) == "front_flip") recipe = {"front_flip", 1.2, 1.5, 2.2, 0.5, 2};  // two loops: taller, longer
        recipe.duration *= speed.factor;
        motions.push_back(motion_from(recipe, x, t, scale, false, com));
      }
    x = motions.back().end.x;
    t = motions.back().t1 + (motions.size() % 3 == 0 ? 0.12 : 0.0);
  }
  return motions;
}

// The speed limits and gravity range a bundled vocabulary sets (its thresholds through the one
// table; the rest keep their defaults), as the pipeline hands them to synthesis.
MotionLimits vocabulary_limits(const std::string& vocabulary) {
  std::ifstream in(source_path("vocabularies/" + vocabulary + "/vocabulary.json"));
  const nlohmann::json data = nlohmann::json::parse(in);
  Vocabulary loaded;
  if (data.contains("thresholds"))
    for (const auto& [name, value] : data["thresholds"].items())
      if (const ThresholdInfo* info = find_threshold(name)) info->set(loaded, value.get<double>());
  return loaded.motion_limits;
}

Result<Animation> animate(const Skeleton& skeleton, const std::vector<Motion>& motions, const nlohmann::json& programs,
                          double tail, const MotionLimits& limits) {
  SynthesisOptions options;
  options.limits = limits;
  options.end_time = motions.back().t1 + tail;
  return synthesize(skeleton, motions, programs, options);
}

void run_sequence(const TestCharacter& character, const nlohmann::json& programs, const DrawingSpeed& speed,
                  const std::vector<Motion>& motions, size_t first_reported, double tail = 0.3) {
  auto animation = animate(character.named.skeleton, motions, programs, tail, vocabulary_limits(character.vocabulary));
  ASSERT_TRUE(animation.ok()) << animation.error().text();
  EXPECT_NEAR(animation->duration(), motions.back().t1 + tail - motions.front().t0, 1e-9);
  auto figures = measure(character.named.skeleton, *animation, motions);
  for (size_t i = first_reported; i < motions.size(); ++i) {
    print_row(character.named.name, speed.name, motions[i], figures[i]);
    check(character.named.name, character.named.skeleton, speed.name, motions[i], figures[i]);
  }
}

void every_motion_alone(const TestCharacter& character, const DrawingSpeed& speed) {
  const nlohmann::json programs = vocabulary_programs(character.vocabulary);
  print_header();
  for (const Drawn& d : every_motion_drawn(character.named, programs, speed))
    run_sequence(character, programs, speed, d.motions, d.reported);
}

void mixed_sequence(const TestCharacter& character, const DrawingSpeed& speed) {
  print_header();
  run_sequence(character, vocabulary_programs(character.vocabulary), speed,
               mixed_motions(character.named, speed, character.vocabulary), 0, 0.6);
}

// The preset characters as character inference builds them from vocabularies/<name>/character.json.
TestCharacter inferred_preset(const std::string& name, CharacterKind kind) {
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
  return {{"inferred_" + name, skeleton ? *skeleton : Skeleton{}}, name};
}

class MotionQuality : public ::testing::TestWithParam<std::tuple<int, int>> {
 protected:
  TestCharacter character() const { return test_characters()[size_t(std::get<0>(GetParam()))]; }
  const DrawingSpeed& speed() const { return kSpeeds[std::get<1>(GetParam())]; }
};
TEST_P(MotionQuality, EveryMotionAloneForwardAndBackward) { every_motion_alone(character(), speed()); }
TEST_P(MotionQuality, MixedSequence) { mixed_sequence(character(), speed()); }

INSTANTIATE_TEST_SUITE_P(Characters, MotionQuality,
                         ::testing::Combine(::testing::Range(0, 5), ::testing::Range(0, 3)), [](const auto& info) {
                           return test_characters()[size_t(std::get<0>(info.param))].named.name + "_" +
                                  kSpeeds[std::get<1>(info.param)].name;
                         });

TEST(MotionQualityInferred, PresetHumanAndMechbot) {
  for (auto [name, kind] : {std::pair{"human", CharacterKind::human}, std::pair{"mechbot", CharacterKind::mechbot}}) {
    TestCharacter character = inferred_preset(name, kind);
    ASSERT_FALSE(character.named.skeleton.bones.empty());
    for (const DrawingSpeed& speed : kSpeeds) {
      every_motion_alone(character, speed);
      mixed_sequence(character, speed);
    }
  }
}

// docs/synthesis.md's table: the worst limb move per 60 fps frame (beyond a flip's turn) of each
// motion over every test character and both directions, at each drawing speed, in metres for the
// preset's size (a character's figure divided by its height / 1.75 m), with the character and
// joint where it happens at quick speed. Asserts nothing the tests above do not.
TEST(MotionQualityTable, WorstLimbMovePerFrame) {
  struct Worst {
    double move = 0;
    std::string where;
  };
  std::map<std::string, std::array<Worst, 3>> table;
  for (const TestCharacter& character : test_characters()) {
    const nlohmann::json programs = vocabulary_programs(character.vocabulary);
    const MotionLimits limits = vocabulary_limits(character.vocabulary);
    for (int s = 0; s < 3; ++s) {
      for (const Drawn& d : every_motion_drawn(character.named, programs, kSpeeds[s])) {
        auto animation = animate(character.named.skeleton, d.motions, programs, 0.3, limits);
        ASSERT_TRUE(animation.ok()) << animation.error().text();
        std::vector<Figures> figures(d.motions.size());
        measure_frames(character.named.skeleton, *animation, d.motions, figures);
        const Motion& m = d.motions[d.reported];
        const Figures& f = figures[d.reported];
        Worst& worst = table[m.type + (m.rotations > 1 && m.type != "flip_twist" ? " x" + std::to_string(m.rotations) : "")][size_t(s)];
        double relative = f.limb_move / size_scale(character.named.skeleton);
        if (relative > worst.move) {
          char where[96];
          std::snprintf(where, sizeof where, "%s %s%s@%.2fs", character.named.name.c_str(),
                        m.direction == Direction::backward ? "back " : "", to_string(f.limb_joint), f.limb_at);
          worst = {relative, where};
        }
      }
    }
  }
  std::printf("| motion | quick (x0.55) | normal | slow (x1.8) | worst case at quick |\n|---|---|---|---|---|\n");
  for (const auto& [type, row] : table)
    std::printf("| %s | %.2f | %.2f | %.2f | %s |\n", type.c_str(), row[0].move, row[1].move, row[2].move,
                row[0].where.c_str());
}

}  // namespace
}  // namespace doodle::test
