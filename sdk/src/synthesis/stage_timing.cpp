// Stage timing that adapts to the drawn time: natural move times at the vocabulary's speed
// limits, time moved between stages of one time group by `shrink` priority, optional keys dropped,
// and moves made smaller where nothing else fits (the motion is then "compressed").
#include "synthesis/stage_timing.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace doodle::synthesis {
namespace {

constexpr int kPathPieces = 8;  // a move's joint paths are measured over this many straight pieces
constexpr int kShrinkPasses = 3;  // making a move smaller is refined this often (joint paths are not linear in it)

bool is_leg_joint(size_t joint) {
  switch (JointId(joint)) {
    case JointId::right_knee: case JointId::left_knee: case JointId::right_ankle: case JointId::left_ankle:
    case JointId::right_ball: case JointId::left_ball: case JointId::right_toe: case JointId::left_toe: return true;
    default: return false;
  }
}

// Leg angles that only free (flight) legs use: on the ground, IK places the legs.
bool is_free_leg_angle(int channel) {
  if (channel < kBodyChannelCount) return false;
  int c = (channel - kBodyChannelCount) % kLimbChannelCount;
  return c == kHip || c == kKnee || c == kAnkle;
}

Channels lerp(const Channels& from, const Channels& to, double u) {
  Channels out;
  for (int c = 0; c < kChannelCount; ++c) out[c] = from[c] + (to[c] - from[c]) * u;
  return out;
}

struct Unit {
  size_t first = 0, last = 0;  // stages; the key of `last` is kept, those before it in the unit dropped
  double have = 0, need = 0, shrink = 0, duration = 0;
  RootMode root = RootMode::stance;
};

// natural_time of the moves plan_stages weighs, each measured once: the same move is weighed
// again as units merge and once more as its key is fitted to its time.
class NaturalTimes {
 public:
  NaturalTimes(const Rig& rig, double travel, const MotionLimits& limits) : rig_(rig), travel_(travel), limits_(limits) {}
  double operator()(const Channels& from, const Channels& to, RootMode root) {
    for (const Move& move : moves_)
      if (move.root == root && move.from == from && move.to == to) return move.time;
    moves_.push_back({from, to, root, natural_time(rig_, from, to, root, travel_, limits_)});
    return moves_.back().time;
  }

 private:
  struct Move {
    Channels from, to;
    RootMode root;
    double time;
  };
  const Rig& rig_;
  double travel_;
  const MotionLimits& limits_;
  std::vector<Move> moves_;
};

}  // namespace

double natural_time(const Rig& rig, const Channels& from, const Channels& to, RootMode root, double travel,
                    const MotionLimits& limits) {
  const bool stance = root == RootMode::stance;
  double turn = 0;
  for (int c = 0; c < kChannelCount; ++c) {
    if (c == kHipHeight || c == kHipForward || (stance && is_free_leg_angle(c))) continue;
    turn = std::max(turn, std::abs(to[c] - from[c]));
  }
  std::array<double, size_t(JointId::count)> path{};
  JointArray joints, previous;
  BoneAngles angles;
  for (int i = 0; i <= kPathPieces; ++i) {
    Channels ch = lerp(from, to, double(i) / kPathPieces);
    keyframe_angles(rig, ch, ch[kPitch], angles);
    Vec2 hip = stance ? Vec2{travel * ch[kHipForward] * rig.leg_length, ch[kHipHeight] * rig.hip_height} : Vec2{0, 0};
    joint_positions(rig, hip, angles, joints);
    if (i > 0)
      for (size_t j = 0; j < joints.size(); ++j)
        if (rig.present[j] && !(stance && is_leg_joint(j))) path[j] += glm::length(joints[j] - previous[j]);
    previous = joints;
  }
  const double longest = *std::max_element(path.begin(), path.end());
  return kPeakToMean * std::max(turn / limits.joint_speed, longest / limits.limb_speed);
}

StagePlan plan_stages(const Rig& rig, const ProgramSpec& program, const std::vector<Channels>& keys_by_side,
                      const Channels& previous, double start, double ascent, double descent, double travel,
                      const MotionLimits& limits) {
  const auto& stages = program.stages;
  const size_t n = stages.size();
  StagePlan plan;
  plan.keys = keys_by_side;
  plan.kept.assign(n, true);
  std::vector<double> duration(n, 0), nominal(n, 0);
  NaturalTimes natural_times(rig, travel, limits);
  Channels from = previous;
  for (size_t g0 = 0; g0 < n;) {
    size_t g1 = g0;
    while (g1 + 1 < n && stages[g1 + 1].basis == stages[g0].basis) ++g1;
    const TimeBasis basis = stages[g0].basis;
    const double total = basis == TimeBasis::motion ? ascent + descent : basis == TimeBasis::ascent ? ascent : descent;
    double sum = 0;
    for (size_t s = g0; s <= g1; ++s) sum += stages[s].fraction;
    for (size_t s = g0; s <= g1; ++s) nominal[s] = sum > 0 ? total * stages[s].fraction / sum : 0;

    std::vector<Unit> units;
    for (size_t s = g0; s <= g1; ++s) units.push_back({s, s});
    for (;;) {
      double deficit = 0, slack = 0;
      Channels at = from;
      for (Unit& u : units) {
        u.have = 0, u.shrink = 0, u.root = RootMode::stance;
        for (size_t s = u.first; s <= u.last; ++s) {
          u.have += nominal[s];
          u.shrink = std::max(u.shrink, stages[s].shrink);
          if (stages[s].root == RootMode::flight) u.root = RootMode::flight;
        }
        u.need = natural_times(at, plan.keys[u.last], u.root);
        at = plan.keys[u.last];
        deficit += std::max(0.0, u.need - u.have);
        if (u.shrink > 0) slack += std::max(0.0, u.have - u.need);
      }
      if (deficit <= slack + 1e-12) {
        // Short units get what they need, taken from the spare time of the most shrinkable first.
        double remaining = deficit;
        for (Unit& u : units) u.duration = std::max(u.have, u.need);
        while (remaining > 1e-12) {
          double level = 0, level_slack = 0;
          for (const Unit& u : units)
            if (u.duration > u.need && u.shrink > level) level = u.shrink;
          if (level <= 0) break;
          for (const Unit& u : units)
            if (u.shrink == level) level_slack += std::max(0.0, u.duration - u.need);
          const double take = std::min(remaining, level_slack);
          for (Unit& u : units)
            if (u.shrink == level && u.duration > u.need) u.duration -= take * (u.duration - u.need) / level_slack;
          remaining -= take;
          if (take >= level_slack)  // this level is spent: below it next
            for (Unit& u : units)
              if (u.shrink == level) u.shrink = 0;
        }
        break;
      }
      // Not enough spare time: drop an optional key next to a move that is short of time.
      bool dropped = false;
      for (size_t u = 0; u + 1 < units.size() && !dropped; ++u) {
        const size_t s = units[u].last;
        if (!stages[s].optional || (units[u].need <= units[u].have && units[u + 1].need <= units[u + 1].have)) continue;
        units[u + 1].first = units[u].first;
        units.erase(units.begin() + long(u));
        plan.kept[s] = false;
        plan.dropped.push_back(stages[s].name);
        plan.compressed = dropped = true;
      }
      if (dropped) continue;
      // Timing wins: every spare second goes to the short moves, which share it by need.
      double short_need = 0, left = total;
      for (Unit& u : units) {
        if (u.need > u.have) {
          short_need += u.need;
          continue;
        }
        u.duration = u.shrink > 0 ? u.need : u.have;
        left -= u.duration;
      }
      for (Unit& u : units)
        if (u.need > u.have) u.duration = short_need > 0 ? std::max(0.0, left) * u.need / short_need : 0;
      break;
    }
    // Stages of a unit share its time as their fractions do; then each kept key is made as much
    // smaller (towards the key before it) as its move must be to fit its time.
    for (const Unit& u : units) {
      for (size_t s = u.first; s <= u.last; ++s)
        duration[s] = u.have > 0 ? u.duration * nominal[s] / u.have : u.duration / double(u.last - u.first + 1);
      Channels& key = plan.keys[u.last];
      double need = natural_times(from, key, u.root);
      for (int pass = 0; pass < kShrinkPasses && need > u.duration * (1 + 1e-3); ++pass) {
        key = lerp(from, key, u.duration / need);
        need = natural_times(from, key, u.root);
        plan.compressed = true;
      }
      from = key;
    }
    g0 = g1 + 1;
  }
  plan.ends.resize(n);
  double t = start;
  for (size_t s = 0; s < n; ++s) plan.ends[s] = t += duration[s];
  if (n > 0) plan.ends.back() = start + ascent + descent;
  return plan;
}

}  // namespace doodle::synthesis
