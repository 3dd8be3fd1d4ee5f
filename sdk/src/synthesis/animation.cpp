// Animation: sampling a compiled animation (allocation-free once the pose is sized) and baking
// it into frames of world-space joint positions (docs/contract.md, "bake --json").
#include "synthesis/timeline.hpp"

#include <doodle/json_text.hpp>
#include <doodle/synthesis.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace doodle {

namespace {
const Animation::Data& empty_data() {
  static const Animation::Data data = [] {
    Animation::Data d;
    d.segments.push_back({});
    d.keys.push_back({0, synthesis::rest_channels()});
    d.key_times.push_back(0);
    for (auto& foot : d.feet) foot.push_back({});
    return d;
  }();
  return data;
}
// One evaluation at t: the pose (hip and world angles) and the angles the rig's joints need.
void evaluate_pose(const synthesis::Data& data, double t, Pose& pose, synthesis::BoneAngles& angles) {
  synthesis::evaluate(data, t, pose.hip, angles);
  const size_t n = data.rig.bone_count;
  if (pose.world_angles.size() != n) pose.world_angles.resize(n);
  std::copy(angles.begin(), angles.begin() + long(n), pose.world_angles.begin());
}

}  // namespace

Animation::Animation() = default;

double Animation::duration() const { return data ? data->duration : 0; }
double Animation::start_time() const { return data ? data->start_time : 0; }

const Skeleton& Animation::skeleton() const { return (data ? *data : empty_data()).skeleton; }
const std::vector<MotionPlayback>& Animation::playback() const { return (data ? *data : empty_data()).playback; }

Pose Animation::sample(double t) const {
  Pose pose;
  sample_into(t, pose);
  return pose;
}

void Animation::sample_into(double t, Pose& pose) const {
  if (!data) {
    pose.hip = {0, 0};
    pose.world_angles.clear();
    pose.stroke_turns.clear();
    return;
  }
  synthesis::BoneAngles angles;
  evaluate_pose(*data, t, pose, angles);
  synthesis::sample_follow(*data, t, pose.stroke_turns);
}

void Animation::joints_into(double t, Pose& scratch, std::array<Vec2, size_t(JointId::count)>& joints) const {
  if (!data) return joints.fill({0, 0});
  synthesis::BoneAngles angles;
  synthesis::evaluate(*data, t, scratch.hip, angles);
  synthesis::joint_positions(data->rig, scratch.hip, angles, joints);
}

int Animation::motion_at(double t) const {
  if (!data) return -1;
  return data->segments[synthesis::segment_index(*data, std::clamp(t, 0.0, data->duration))].motion;
}

double Animation::body_turn(double t) const {
  if (!data) return 0;
  const synthesis::Segment& segment = data->segments[synthesis::segment_index(*data, std::clamp(t, 0.0, data->duration))];
  return segment.flight >= 0 ? synthesis::flight_turn(data->flights[size_t(segment.flight)], t) : segment.turn_base;
}

FootState Animation::foot_state(double t, int leg) const {
  if (!data || leg < 0 || leg > 1) return FootState::planted;
  const auto& intervals = data->feet[size_t(leg)];
  auto it = std::upper_bound(intervals.begin(), intervals.end(), t,
                             [](double v, const synthesis::FootInterval& f) { return v < f.t0; });
  return (it == intervals.begin() ? intervals.front() : *(it - 1)).state;
}

bool Animation::hands_planted(double t) const {
  if (!data || data->rig.arms[0].upper < 0) return false;
  double weight = 0;
  return synthesis::hand_contact(*data, t, weight) && weight >= 1;
}

std::vector<BakedFrame> bake(const Animation& animation, double fps) {
  std::vector<BakedFrame> frames;
  if (!(fps > 0) || !std::isfinite(fps)) return frames;
  const size_t count = baked_frame_count(animation.duration(), fps);
  frames.resize(count);
  Pose scratch;
  for (size_t i = 0; i < count; ++i) {
    BakedFrame& frame = frames[i];
    frame.t = double(i) / fps;
    frame.motion = animation.motion_at(frame.t);
    if (!animation.data) continue;  // no animation: joints at the origin
    synthesis::BoneAngles angles;  // one evaluation gives both the joints and the centre of mass
    evaluate_pose(*animation.data, frame.t, scratch, angles);
    synthesis::joint_positions(animation.data->rig, scratch.hip, angles, frame.joints);
    frame.com = synthesis::center_of_mass(animation.data->rig, scratch);
  }
  return frames;
}

namespace {
// bake's frame count in a double, which no rate wraps around.
double frames_in(double duration, double fps) { return std::floor(duration * fps + 1e-6) + 1; }
}  // namespace

size_t baked_frame_count(double duration, double fps) { return size_t(frames_in(duration, fps)); }

Result<bool> check_output_size(const Animation& animation, double fps) {
  const size_t joints = std::max<size_t>(1, baked_joint_ids(animation.skeleton()).size());
  const double frames = frames_in(animation.duration(), fps);
  if (frames * double(joints) <= double(kMaxOutputJointPositions)) return true;
  std::ostringstream message;
  message << "--fps " << fps << " over " << animation.duration() << " s is ";
  if (frames < 1e15) message << size_t(frames);
  else message << frames;
  message << " frames of " << joints << " joints, more than the " << kMaxOutputJointPositions
          << " joint positions an output may hold (at most " << kMaxOutputJointPositions / joints
          << " frames): lower --fps";
  return make_error("", message.str());
}

Result<bool> check_frames_finite(const std::vector<BakedFrame>& frames) {
  auto fine = [](Vec2 p) { return within_farthest(p.x) && within_farthest(p.y); };
  for (const BakedFrame& frame : frames) {
    bool ok = fine(frame.com);
    for (const Vec2& joint : frame.joints) ok = ok && fine(joint);
    if (!ok) {
      std::ostringstream message;
      message << "the animation has a non-finite or far-off joint at t = " << frame.t << " (motion " << frame.motion
              << "): a plugin or keyframe program gave an impossible value";
      return make_error("animation", message.str());
    }
  }
  return true;
}

std::vector<JointId> baked_joint_ids(const Skeleton& skeleton) {
  std::vector<bool> present(size_t(JointId::count), false);
  present[size_t(JointId::hip)] = true;
  for (const Bone& bone : skeleton.bones) present[size_t(bone.end)] = true;
  // Shoulders end no bone: they are there when the upper arm is.
  if (present[size_t(JointId::right_elbow)]) present[size_t(JointId::right_shoulder)] = true;
  if (present[size_t(JointId::left_elbow)]) present[size_t(JointId::left_shoulder)] = true;
  std::vector<JointId> ids;
  const JointId contract_order[] = {JointId::hip,        JointId::neck,        JointId::head_top,  JointId::right_knee,
                                    JointId::right_ankle, JointId::right_toe,  JointId::left_knee,  JointId::left_ankle,
                                    JointId::left_toe,    JointId::right_wrist, JointId::left_wrist};
  std::vector<bool> listed(size_t(JointId::count), false);
  for (JointId id : contract_order)
    if (present[size_t(id)]) ids.push_back(id), listed[size_t(id)] = true;
  for (size_t id = 0; id < size_t(JointId::count); ++id)
    if (present[id] && !listed[id]) ids.push_back(JointId(id));
  return ids;
}

namespace detail {

std::vector<std::pair<std::string, JointId>> baked_joints_by_name(const Skeleton& skeleton) {
  std::vector<std::pair<std::string, JointId>> joints;
  for (JointId id : baked_joint_ids(skeleton)) joints.emplace_back(to_string(id), id);
  std::sort(joints.begin(), joints.end());
  return joints;
}

bool bake_fps_is_whole(double fps) { return fps == std::floor(fps) && fps < 1e9; }

void write_bake_fps(JsonWriter& out, double fps) {
  if (bake_fps_is_whole(fps))
    out.value(static_cast<long long>(fps));
  else
    out.value(fps);
}

}  // namespace detail

nlohmann::json bake_to_json(const Animation& animation, const std::vector<BakedFrame>& frames, double fps) {
  const std::vector<JointId> ids = baked_joint_ids(animation.skeleton());
  std::vector<std::string> names;
  for (JointId id : ids) names.emplace_back(to_string(id));
  nlohmann::json out_frames = nlohmann::json::array();
  FreeJsonOnExit freed(out_frames);  // out of memory is an error (std::bad_alloc), not an abort
  for (const BakedFrame& frame : frames) {
    nlohmann::json joints = nlohmann::json::object();
    for (size_t k = 0; k < ids.size(); ++k) {
      Vec2 p = frame.joints[size_t(ids[k])];
      joints[names[k]] = {p.x, p.y};
    }
    out_frames.push_back(
        {{"t", frame.t}, {"motion", frame.motion}, {"joints", std::move(joints)}, {"com", {frame.com.x, frame.com.y}}});
  }
  nlohmann::json rate = detail::bake_fps_is_whole(fps) ? nlohmann::json(static_cast<long long>(fps)) : nlohmann::json(fps);
  return {{"fps", std::move(rate)}, {"duration", animation.duration()}, {"frames", std::move(out_frames)}};
}

}  // namespace doodle
