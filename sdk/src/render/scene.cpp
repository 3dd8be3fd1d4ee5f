// The pure scene-building stage: skeleton + pose + doodle + recognition -> DrawList in world
// space. No GL here, so every shape can be tested for where it is.
#include <doodle/render.hpp>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace doodle {

namespace {

Pose pose_or_reference(const Skeleton& skeleton, const Pose* pose) {
  return pose ? *pose : reference_pose(skeleton);
}

// A doodle segment's colour class: which token or motion it belongs to (-1: none).
struct SegmentClass {
  int group = -1;
  bool played = false;
  bool operator==(const SegmentClass&) const = default;
};

class DoodleBuilder {
 public:
  DoodleBuilder(const SceneInput& input, const SceneStyle& style, DrawList& out)
      : in_(input), style_(style), out_(out) {}

  void build() {
    const auto& pts = in_.doodle;
    if (pts.empty()) return;
    assign_groups();
    // Pen-down strokes: [start, next start).
    std::vector<size_t> starts(in_.stroke_starts.begin(), in_.stroke_starts.end());
    std::erase_if(starts, [&](size_t s) { return s >= pts.size(); });
    if (starts.empty() || starts.front() != 0) starts.insert(starts.begin(), 0);
    std::sort(starts.begin(), starts.end());
    starts.erase(std::unique(starts.begin(), starts.end()), starts.end());
    for (size_t s = 0; s < starts.size(); ++s) {
      size_t end = s + 1 < starts.size() ? starts[s + 1] : pts.size();
      build_stroke(starts[s], end);
    }
  }

 private:
  void assign_groups() {
    size_t n = in_.doodle.size();
    segment_group_.assign(n, -1);
    auto paint = [&](size_t first, size_t last, int group) {
      last = std::min(last, n - 1);
      for (size_t i = first; i < last; ++i) segment_group_[i] = group;
    };
    const auto& tokens = in_.tokens;
    if (in_.coloring == DoodleColoring::by_token) {
      for (size_t k = 0; k < tokens.size(); ++k)
        if (tokens[k].first < n) paint(tokens[k].first, tokens[k].last, int(k));
    } else {
      for (size_t m = 0; m < in_.motions.size(); ++m) {
        const Motion& motion = in_.motions[m];
        if (motion.type == "unknown" || motion.first_token >= tokens.size()) continue;
        size_t last_token = std::min(motion.last_token, tokens.size() - 1);
        if (tokens[motion.first_token].first < n)
          paint(tokens[motion.first_token].first, tokens[last_token].last, int(m));
      }
    }
    // A segment between one group's last point and the next group's first keeps the earlier colour.
    for (size_t i = 1; i + 1 < n; ++i)
      if (segment_group_[i] < 0 && segment_group_[i - 1] >= 0 && segment_group_[i + 1] >= 0)
        segment_group_[i] = segment_group_[i - 1];
  }

  Rgba group_color(int group) const {
    if (group < 0) return style_.doodle_neutral;
    if (in_.coloring == DoodleColoring::by_token) return style_.token_color(in_.tokens[size_t(group)].symbol);
    static constexpr char kCycle[] = {'a', 'b', 'e', 'f', 'g', 'h'};
    return style_.token_color(kCycle[size_t(group) % 6]);
  }

  void flush(SegmentClass cls) {
    if (run_.empty()) return;
    Rgba color = group_color(cls.group);
    if (!cls.played) color = mix(color, style_.paper, style_.unplayed_fade);
    float width = cls.played ? style_.doodle_played_width : style_.doodle_width;
    out_.add_path(run_, color, width, cls.played ? DrawRole::doodle_played : DrawRole::doodle, cls.group);
    Vec2 last = run_.back();
    run_.clear();
    run_.push_back(last);
  }

  void build_stroke(size_t begin, size_t end) {
    const auto& pts = in_.doodle;
    run_.clear();
    run_.push_back(pts[begin].position());
    if (end - begin == 1) {  // a tap: a dot
      SegmentClass cls{segment_group_[begin], pts[begin].t <= in_.played_until};
      flush(cls);
      return;
    }
    SegmentClass current{segment_group_[begin], pts[begin + 1].t <= in_.played_until};
    for (size_t i = begin; i + 1 < end; ++i) {
      const TimedPoint &a = pts[i], &b = pts[i + 1];
      int group = segment_group_[i];
      bool fully = b.t <= in_.played_until;
      bool partly = !fully && a.t < in_.played_until && b.t > a.t;
      if (partly) {
        SegmentClass played{group, true};
        if (!(played == current)) {
          flush(current);
          current = played;
        }
        double f = (in_.played_until - a.t) / (b.t - a.t);
        run_.push_back(glm::mix(a.position(), b.position(), f));
        flush(current);
        current = SegmentClass{group, false};
        run_.push_back(b.position());
        continue;
      }
      SegmentClass cls{group, fully};
      if (!(cls == current)) {
        flush(current);
        current = cls;
      }
      run_.push_back(b.position());
    }
    flush(current);
  }

 public:
  // Drawn last, over the character, so that it is never hidden.
  void add_playhead() {
    if (in_.doodle.empty()) return;
    const auto& pts = in_.doodle;
    double t = in_.played_until;
    if (!std::isfinite(t) || t < pts.front().t || t > pts.back().t) return;
    auto after = std::upper_bound(pts.begin(), pts.end(), t,
                                  [](double time, const TimedPoint& p) { return time < p.t; });
    Vec2 at = pts.back().position();
    if (after != pts.end()) {
      const TimedPoint& b = *after;
      const TimedPoint& a = *(after - 1);
      size_t b_index = size_t(after - pts.begin());
      bool new_stroke = std::find(in_.stroke_starts.begin(), in_.stroke_starts.end(), b_index) != in_.stroke_starts.end();
      at = (new_stroke || b.t <= a.t) ? a.position() : glm::mix(a.position(), b.position(), (t - a.t) / (b.t - a.t));
    }
    Vec2 dot[1] = {at};
    out_.add_path(dot, style_.playhead, style_.playhead_size, DrawRole::playhead);
    out_.add_path(dot, style_.paper, style_.playhead_size * 0.45f, DrawRole::playhead);
  }

 private:

  const SceneInput& in_;
  const SceneStyle& style_;
  DrawList& out_;
  std::vector<int> segment_group_;
  std::vector<Vec2> run_;
};

Bounds default_visible(const SceneInput& input) {
  Bounds bounds = scene_bounds(input);
  Vec2 pad = bounds.size() * 0.5 + Vec2{2, 2};
  bounds.min -= pad;
  bounds.max += pad;
  return bounds;
}

void add_ground_and_jump_line(const SceneInput& input, const SceneStyle& style, DrawList& out) {
  Bounds visible = input.visible.empty() ? default_visible(input) : input.visible;
  double pad = 0.1 * std::max(1.0, visible.size().x);
  double x0 = visible.min.x - pad, x1 = visible.max.x + pad;
  if (input.show_ground) {
    if (visible.min.y < 0) {
      double bottom = visible.min.y - pad;
      Vec2 fill[4] = {{x0, 0}, {x1, 0}, {x1, bottom}, {x0, bottom}};
      out.add_fill(fill, style.ground_fill, DrawRole::ground_fill);
    }
    Vec2 line[2] = {{x0, 0}, {x1, 0}};
    out.add_path(line, style.ground, style.ground_width, DrawRole::ground);
  }
  if (input.jump_line_height > 0) {
    Vec2 line[2] = {{x0, input.jump_line_height}, {x1, input.jump_line_height}};
    int index = out.add_path(line, style.jump_line, style.jump_line_width, DrawRole::jump_line);
    out.paths[size_t(index)].dash = style.jump_dash;
    out.paths[size_t(index)].gap = style.jump_gap;
  }
}

void add_motion_markers(const SceneInput& input, const SceneStyle& style, DrawList& out) {
  Rgba color = mix(style.ground, style.paper, 0.35f);
  for (size_t m = 0; m < input.motions.size(); ++m) {
    const Motion& motion = input.motions[m];
    if (motion.type == "stand" || motion.type == "unknown") continue;
    for (Vec2 at : {motion.start, motion.end}) {
      Vec2 dot[1] = {{at.x, 0}};
      out.add_path(dot, color, 6.0f, DrawRole::motion_marker, int(m));
    }
  }
}

// How one figure of the character is inked: the solid character, or an onion-skin ghost.
struct FigureInk {
  Rgba link, link_far, annotation, annotation_far;
  float link_width = 1, annotation_width = 1;
  DrawRole link_role = DrawRole::character, link_far_role = DrawRole::character_far;
  DrawRole annotation_role = DrawRole::annotation, annotation_far_role = DrawRole::annotation_far;
  int source = -1;  // every path's source; -1: its stroke index
};

// The character's strokes in a pose: the far (left) limbs first, behind, then the near ones.
// A following annotation is turned by the pose's lag (Pose::stroke_turns); the far copy of one on
// a limb takes the near one's lag.
void add_figure(const Skeleton& skeleton, const Pose& pose, bool show_far_limbs, const FigureInk& ink,
                DrawList& out) {
  const std::vector<BoneFrame> frames = bone_frames(skeleton, pose);
  std::vector<Vec2> world;
  auto add_stroke = [&](const BoundStroke& stroke, int bone, bool far) {
    world.clear();
    const double turn = stroke_turn(pose, size_t(&stroke - skeleton.strokes.data()));
    for (Vec2 local : stroke.local_points) world.push_back(frames[size_t(bone)].to_world(turned_point(stroke, local, turn)));
    Rgba color = stroke.is_link ? (far ? ink.link_far : ink.link) : (far ? ink.annotation_far : ink.annotation);
    DrawRole role = stroke.is_link ? (far ? ink.link_far_role : ink.link_role)
                                   : (far ? ink.annotation_far_role : ink.annotation_role);
    out.add_path(world, color, stroke.is_link ? ink.link_width : ink.annotation_width, role,
                 ink.source >= 0 ? ink.source : stroke.stroke);
  };
  if (show_far_limbs) {
    for (const auto& stroke : skeleton.strokes) {
      if (stroke.bone < 0 || size_t(stroke.bone) >= skeleton.bones.size()) continue;
      JointId twin = left_twin(skeleton.bones[size_t(stroke.bone)].end);
      int far_bone = twin == JointId::count ? -1 : skeleton.bone_of(twin);
      if (far_bone >= 0) add_stroke(stroke, far_bone, true);
    }
  }
  for (const auto& stroke : skeleton.strokes)
    if (stroke.bone >= 0 && size_t(stroke.bone) < skeleton.bones.size()) add_stroke(stroke, stroke.bone, false);
}

// Onion-skin ghosts, oldest first, each a little less faded than the one before, so that the
// eye reads the motion's direction from faint to strong.
void add_ghosts(const SceneInput& input, const SceneStyle& style, DrawList& out) {
  const size_t n = input.ghosts.size();
  for (size_t i = 0; i < n; ++i) {
    float age = n > 1 ? float(i) / float(n - 1) : 1.0f;  // 0: the oldest, 1: the newest
    FigureInk ink;
    ink.link = ink.annotation =
        mix(style.ghost_ink, style.paper, style.ghost_fade_oldest + (style.ghost_fade_newest - style.ghost_fade_oldest) * age);
    ink.link_far = ink.annotation_far = mix(ink.link, style.paper, style.ghost_far_fade);
    ink.link_width = style.ghost_width;
    ink.annotation_width = style.ghost_width * 0.8f;
    ink.link_role = ink.annotation_role = DrawRole::ghost;
    ink.link_far_role = ink.annotation_far_role = DrawRole::ghost_far;
    ink.source = int(i);
    add_figure(*input.skeleton, input.ghosts[i], input.show_far_limbs, ink, out);
  }
}

void add_character(const SceneInput& input, const SceneStyle& style, DrawList& out) {
  const Skeleton& skeleton = *input.skeleton;
  Pose pose = pose_or_reference(skeleton, input.pose);
  std::vector<BoneFrame> frames = bone_frames(skeleton, pose);
  FigureInk ink;
  ink.link = style.ink;
  ink.link_far = style.ink_far;
  ink.annotation = style.annotation_ink;
  ink.annotation_far = mix(style.annotation_ink, style.paper, 0.55f);
  ink.link_width = style.character_width;
  ink.annotation_width = style.annotation_width;
  add_figure(skeleton, pose, input.show_far_limbs, ink, out);
  if (input.show_skeleton) {
    for (size_t b = 0; b < frames.size(); ++b) {
      Vec2 bone[2] = {frames[b].start, frames[b].end};
      out.add_path(bone, style.skeleton, style.skeleton_width, DrawRole::skeleton_bone, int(b));
    }
    Vec2 hip[1] = {pose.hip};
    out.add_path(hip, style.skeleton, style.skeleton_joint_size, DrawRole::skeleton_joint, -1);
    for (size_t b = 0; b < frames.size(); ++b) {
      Vec2 joint[1] = {frames[b].end};
      out.add_path(joint, style.skeleton, style.skeleton_joint_size, DrawRole::skeleton_joint, int(b));
    }
  }
}

}  // namespace

Vec2 BoneFrame::to_world(Vec2 local) const {
  double c = std::cos(angle), s = std::sin(angle);
  return start + Vec2{c * local.x - s * local.y, s * local.x + c * local.y};
}

std::vector<BoneFrame> bone_frames(const Skeleton& skeleton, const Pose& pose) {
  std::vector<BoneFrame> frames(skeleton.bones.size());
  for (size_t b = 0; b < skeleton.bones.size(); ++b) {
    const Bone& bone = skeleton.bones[b];
    BoneFrame& frame = frames[b];
    frame.angle = b < pose.world_angles.size() ? pose.world_angles[b] : bone.reference_angle;
    if (bone.parent >= 0 && size_t(bone.parent) < b) {
      const BoneFrame& parent = frames[size_t(bone.parent)];
      frame.start = glm::mix(parent.start, parent.end, bone.attach_fraction);
    } else {
      frame.start = pose.hip;
    }
    frame.end = frame.start + bone.length * Vec2{std::cos(frame.angle), std::sin(frame.angle)};
  }
  return frames;
}

Rgba SceneStyle::token_color(char symbol) const {
  switch (symbol) {
    case 'a': return token_a;
    case 'b': return token_b;
    case 'e': return token_e;
    case 'f': return token_f;
    case 'g': return token_g;
    case 'h': return token_h;
    default: return doodle_neutral;
  }
}

void build_scene(const SceneInput& input, const SceneStyle& style, DrawList& out) {
  out.clear();
  out.background = style.paper;
  add_ground_and_jump_line(input, style, out);
  if (input.show_motion_markers) add_motion_markers(input, style, out);
  if (input.skeleton) add_ghosts(input, style, out);
  DoodleBuilder doodle(input, style, out);
  doodle.build();
  if (input.skeleton) add_character(input, style, out);
  doodle.add_playhead();
}

DrawList build_scene(const SceneInput& input, const SceneStyle& style) {
  DrawList list;
  build_scene(input, style, list);
  return list;
}

void sample_onion_ghosts(const std::function<void(double t, Pose& pose)>& sample_pose, double until, int count,
                         std::vector<Pose>& ghosts) {
  ghosts.resize(sample_pose ? size_t(std::max(count, 0)) : 0);
  const double span = std::isfinite(until) ? std::max(until, 0.0) : 0.0;
  for (size_t i = 0; i < ghosts.size(); ++i) sample_pose(span * double(i) / double(ghosts.size()), ghosts[i]);
}

Bounds scene_bounds(const SceneInput& input, std::span<const Pose> poses) {
  Bounds bounds;
  for (const auto& p : input.doodle) bounds.add(p.position());
  if (input.skeleton) {
    const Skeleton& skeleton = *input.skeleton;
    auto add_pose = [&](const Pose& pose) {
      std::vector<BoneFrame> frames = bone_frames(skeleton, pose);
      for (size_t i = 0; i < skeleton.strokes.size(); ++i) {
        const BoundStroke& stroke = skeleton.strokes[i];
        if (stroke.bone < 0 || size_t(stroke.bone) >= frames.size()) continue;
        for (Vec2 local : stroke.local_points)
          bounds.add(frames[size_t(stroke.bone)].to_world(turned_point(stroke, local, stroke_turn(pose, i))));
      }
      for (const auto& frame : frames) bounds.add(frame.end);
      bounds.add(pose.hip);
    };
    if (poses.empty()) add_pose(pose_or_reference(skeleton, input.pose));
    for (const Pose& pose : poses) add_pose(pose);
  }
  if (bounds.empty()) bounds.add(Vec2{0, 0});
  bounds.add(Vec2{bounds.min.x, 0});  // the ground
  if (input.jump_line_height > 0) bounds.add(Vec2{bounds.min.x, input.jump_line_height});
  return bounds;
}

}  // namespace doodle
