// Motion synthesis (paper 4.3): each recognized motion runs its staged keyframe program
// (vocabulary data) with Catmull-Rom keyframes, leg IK on ground contact and centre-of-mass
// parabolas in flight, timed by the drawing. The result is an Animation sampled at any time.
#pragma once
#include <doodle/character.hpp>
#include <doodle/diagnostics.hpp>
#include <doodle/motion.hpp>

#include <array>
#include <memory>
#include <nlohmann/json.hpp>
#include <span>
#include <vector>

namespace doodle {

enum class Timing {
  replay,  // exactly the drawing's timing
  live,    // motions start when they were committed while drawing; the character waits when the queue runs dry
};

struct SynthesisOptions {
  Timing timing = Timing::replay;
  std::vector<double> commit_times;  // live: per motion, the sketch time it was committed
  double end_time = -1;              // the doodle's end (sketch time); < 0: the last motion's end
};

// A synthesized animation: evaluate a pose at any time without allocation.
class Animation {
 public:
  Animation();
  double duration() const;                 // seconds, from t = 0 (the first motion point)
  double start_time() const;               // sketch time that t = 0 corresponds to
  Pose sample(double t) const;             // t in [0, duration]; clamped outside
  void sample_into(double t, Pose& pose) const;  // same, reusing pose's storage
  int motion_at(double t) const;           // index into the motions, -1 between motions
  const Skeleton& skeleton() const;
  struct Data;
  std::shared_ptr<const Data> data;
};

// Builds the animation. Fails with a located message when a motion names a program the
// vocabulary lacks or the program data is malformed ("programs.walk.stages[2]: missing duration").
Result<Animation> synthesize(const Skeleton& skeleton, std::span<const Motion> motions,
                             const nlohmann::json& programs, const SynthesisOptions& options = {});

// Frames at t = 0, 1/fps, ... up to the duration (CONTRACT.md `bake`).
struct BakedFrame {
  double t = 0;
  int motion = -1;
  std::array<Vec2, size_t(JointId::count)> joints{};
};
std::vector<BakedFrame> bake(const Animation& animation, double fps);

// The joints `bake --json` reports, in order: hip, neck, head_top, right/left knee, ankle, toe,
// right/left wrist (humans), then the rest.
std::vector<JointId> baked_joint_ids(const Skeleton& skeleton);
nlohmann::json bake_to_json(const Animation& animation, const std::vector<BakedFrame>& frames, double fps);

}  // namespace doodle
