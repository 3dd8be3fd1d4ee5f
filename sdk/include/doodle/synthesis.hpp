// Motion synthesis (paper 4.3): each recognized motion runs its staged keyframe program
// (vocabulary data) with Catmull-Rom keyframes, leg IK on ground contact and centre-of-mass
// parabolas in flight, timed by the drawing. The result is an Animation sampled at any time.
#pragma once
#include <doodle/character.hpp>
#include <doodle/diagnostics.hpp>
#include <doodle/json_text.hpp>
#include <doodle/motion.hpp>
#include <doodle/motion_limits.hpp>

#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace doodle {

enum class Timing {
  replay,  // exactly the drawing's timing
  live,    // motions start when they were committed while drawing; the character waits when the queue runs dry
};

// The longest animation doodle makes (an hour): every output is sampled at up to 1000 fps, so a
// doodle with a stray point days later must be an error, not a billion frames.
constexpr double kMaxAnimationSeconds = 3600;

struct SynthesisOptions {
  Timing timing = Timing::replay;
  std::vector<double> commit_times;  // live: per motion, the sketch time it was committed
  double end_time = -1;              // the doodle's end (sketch time); < 0: the last motion's end
  // Sketch time of t = 0, the first motion point; NaN (default): the first motion's t0.
  double start_time = std::numeric_limits<double>::quiet_NaN();
  MotionLimits limits;  // the vocabulary's (Vocabulary::motion_limits)
};

// How synthesis played one motion in its drawn time (docs/synthesis.md, "Stages that adapt to
// the drawn time"): what `recognize --json` and the inspector show about it.
struct MotionPlayback {
  // Drawn faster than its program plays within the speed limits even with its stages retimed:
  // optional keys were dropped and moves made smaller so that the drawn timing holds.
  bool compressed = false;
  std::vector<std::string> dropped_keys;  // the stages whose keys were left out, in order
  double implied_gravity = 0;             // m/s^2 the drawn flight time and apex imply; 0 without a flight
  double gravity = 0;                     // m/s^2 the flight uses (implied_gravity within the limits)
  double apex_height = 0;                 // m, the COM apex it reaches: the drawn one unless gravity was clamped
};

// Ground contact of one foot at a moment: planted (fixed on the ground, IK holds it), sliding
// along the ground (shuffle, slide, moonwalk), or in the air.
enum class FootState { planted, slide, air };
const char* to_string(FootState state);  // "planted", "slide", "air"

// A synthesized animation: evaluate a pose at any time without allocation.
class Animation {
 public:
  Animation();
  double duration() const;                 // seconds, from t = 0 (the first motion point)
  double start_time() const;               // sketch time that t = 0 corresponds to
  Pose sample(double t) const;             // t in [0, duration]; clamped outside
  void sample_into(double t, Pose& pose) const;  // same, reusing pose's storage
  int motion_at(double t) const;           // index into the motions, -1 between motions
  FootState foot_state(double t, int leg) const;  // leg 0: right (sketched), 1: left
  // Both hands on the ground (a program's "hands": "planted" stages, the handspring's vault):
  // each wrist held at its contact point. Always false for a character without arms.
  bool hands_planted(double t) const;
  // Whole-body turn of flips at t, degrees, clockwise positive, accumulated over the doodle (the
  // keyframed lean, `pitch`, comes on top): how far the body has rotated as one piece.
  double body_turn(double t) const;
  // Joint positions of the pose at t (world space, metres); joints the skeleton lacks stay at the hip.
  void joints_into(double t, Pose& scratch, std::array<Vec2, size_t(JointId::count)>& joints) const;
  const Skeleton& skeleton() const;
  // One per motion given to synthesize, in order.
  const std::vector<MotionPlayback>& playback() const;
  struct Data;
  std::shared_ptr<const Data> data;
};

// Builds the animation. Fails with a located message when a motion names a program the
// vocabulary lacks or the program data is malformed ("programs.walk.stages[2]: missing duration").
Result<Animation> synthesize(const Skeleton& skeleton, std::span<const Motion> motions,
                             const nlohmann::json& programs, const SynthesisOptions& options = {});

// Frames at t = 0, 1/fps, ... up to the duration (docs/contract.md, "bake --json").
struct BakedFrame {
  double t = 0;
  int motion = -1;
  std::array<Vec2, size_t(JointId::count)> joints{};
  Vec2 com{0, 0};  // centre of mass (center_of_mass of the pose), what a jump's height is drawn for
};
std::vector<BakedFrame> bake(const Animation& animation, double fps);
// How many frames bake gives for `duration` seconds at `fps`.
size_t baked_frame_count(double duration, double fps);

// The most joint positions (frames x joints) one bake, export or render may produce: an hour (all
// that animates) at the default 60 frames a second of the human's 19 joints is 4.1 million. An
// hour's bake at --fps 1000 was 19 GB of JSON.
constexpr size_t kMaxOutputJointPositions = 5'000'000;
// An error when `animation` at `fps` is more frames x joints than kMaxOutputJointPositions, saying
// how many frames that is and how many the limit allows.
Result<bool> check_output_size(const Animation& animation, double fps);
// The farthest from the origin, on any axis, that a result (a joint, a placed root) may lie, in
// metres: ten times what a sketch may hold (SketchLimits::max_abs_coordinate), so only a plugin or
// program gone wrong passes it. Bake, placement, render and export all hold results to it.
constexpr double kFarthestPosition = 1e7;
// Whether `v` is a finite number within kFarthestPosition of 0.
inline bool within_farthest(double v) { return std::isfinite(v) && std::abs(v) <= kFarthestPosition; }
// An error naming the first frame (its time and motion) with a joint that is not a finite number
// within kFarthestPosition: what a plugin or program gone wrong gives must never be written as a result.
Result<bool> check_frames_finite(const std::vector<BakedFrame>& frames);

// The joints `bake --json` reports, in order: hip, neck, head_top, right/left knee, ankle, toe,
// right/left wrist (humans), then the rest.
std::vector<JointId> baked_joint_ids(const Skeleton& skeleton);
nlohmann::json bake_to_json(const Animation& animation, const std::vector<BakedFrame>& frames, double fps);

namespace detail {
// baked_joint_ids with their names, in the order of the names (a JSON object's order).
std::vector<std::pair<std::string, JointId>> baked_joints_by_name(const Skeleton& skeleton);
// bake's "fps": an integer when it is a whole number (below 1e9), else the number as given.
bool bake_fps_is_whole(double fps);
void write_bake_fps(JsonWriter& out, double fps);
template <glm::length_t N>
void write_point(JsonWriter& out, const glm::vec<N, double>& p) {
  out.begin_array();
  for (glm::length_t i = 0; i < N; ++i) out.value(p[i]);
  out.end_array();
}
}  // namespace detail

// `bake --json` written as it goes: the bytes of dump_json(bake_to_json(...)) (with PlacedFrame,
// of placed_bake_to_json), handed to `sink` some frames at a time, so that a long doodle's
// document is never built (53 minutes at 60 fps took 1.1 GB as one).
template <class Frame, class Sink>
void write_bake_json(const Animation& animation, const std::vector<Frame>& frames, double fps, Sink&& sink) {
  constexpr size_t kPieceBytes = size_t(1) << 20;
  std::string text;
  JsonWriter out(text, JsonWriter::Layout::compact);
  out.begin_object();  // keys in sorted order, as the document has them
  out.field("duration", animation.duration());
  out.key("fps");
  detail::write_bake_fps(out, fps);
  out.key("frames");
  out.begin_array();
  const auto joints = detail::baked_joints_by_name(animation.skeleton());
  for (const Frame& frame : frames) {
    out.begin_object();
    out.key("com");
    detail::write_point(out, frame.com);
    out.key("joints");
    out.begin_object();
    for (const auto& [name, id] : joints) {
      out.key(name);
      detail::write_point(out, frame.joints[size_t(id)]);
    }
    out.end_object();
    out.field("motion", frame.motion);
    out.field("t", frame.t);
    out.end_object();
    if (text.size() >= kPieceBytes) {
      sink(std::string_view(text));
      text.clear();
    }
  }
  out.end_array();
  out.end_object();
  sink(std::string_view(text));
}

// Checks every program of a vocabulary (the "programs" object) without synthesizing anything:
// one Diagnostic per problem, located ("programs.walk.stages[2]: missing duration").
std::vector<Diagnostic> validate_programs(const nlohmann::json& programs);

// Centre of mass of a pose (segment masses by link: torso, head, thighs, shins, feet, arms).
Vec2 center_of_mass(const Skeleton& skeleton, const Pose& pose);

// The pure tools of synthesis, usable alone.
namespace synthesis {

// Two-link analytic IK: root -> middle -> end reaching for target (clamped to the reachable
// annulus). bend_side +1 puts the middle joint left (counter-clockwise) of root->target: knees
// forward for a human facing +x; -1 bends it the other way (mech-bot knees).
struct TwoLinkSolution {
  double upper_angle = 0, lower_angle = 0;  // world angles, radians
  Vec2 middle{0, 0}, end{0, 0};
  bool reached = true;  // false when the target was out of reach and the end falls short/long
};
TwoLinkSolution solve_two_link_ik(Vec2 root, Vec2 target, double upper_length, double lower_length,
                                  int bend_side);

// Catmull-Rom interpolation of one keyframe track with non-uniform key times (tangents from the
// neighbouring keys, zero-slope ends): continuous value and slope, exact at the keys.
double catmull_rom(std::span<const double> times, std::span<const double> values, double t);

// Centre-of-mass flight: two parabolas (ascent, descent) meeting with zero vertical velocity at the
// apex, fitted to take-off, apex and touch-down; x moves at constant speed.
struct ComFlight {
  double t0 = 0, t_apex = 0, t1 = 0;
  Vec2 start{0, 0}, end{0, 0};
  double apex_height = 0;
  Vec2 position(double t) const;
  Vec2 velocity(double t) const;
};
ComFlight fit_com_flight(Vec2 start, double t0, double apex_height, double t_apex, Vec2 end, double t1);

// A ballistic flight (one gravity) of flight_time from height y0 to y1 over apex_height: the
// gravity that implies, that gravity clamped to [gravity_min, gravity_max], the apex the clamped
// gravity reaches in that time (apex_height when it was not clamped) and when, after take-off.
struct BallisticFit {
  double implied_gravity = 0, gravity = 0, apex_height = 0, t_apex = 0;
};
BallisticFit fit_ballistic(double y0, double y1, double apex_height, double flight_time, double gravity_min,
                           double gravity_max);

}  // namespace synthesis

}  // namespace doodle
