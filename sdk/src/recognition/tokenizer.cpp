// The streaming tokenizer (paper 4.2, figure 8). Each point is pushed through stages that each keep
// a cursor and decide a point as soon as their bounded look-ahead allows; a token is final once
// every stage has decided everything up to its end. Batch tokenize() streams every point.
//
// [SECTION] Stages, in the order a point passes them
//   resample   arc-length samples (resample_spacing) per pen-down stroke, rate independent
//   speed      pen speed at each sample, averaged over +-speed_window, and its running maximum
//   corners    Chetverikov-Szabo candidates, non-maximum suppression, dropped when fast (step 2, 3)
//   vertical   turns of the vertical direction with hysteresis, at the extreme (step 1)
//   pauses     the pen within pause_radius for pause_min_time; pen-up gaps (step 5)
//   ground     where a long level stretch along the ground begins and ends (ours, not the paper's)
//   segments   split events in index order -> raw segments -> tiny ones absorbed, colinear
//              straight neighbours merged (step 4), symbols assigned (step 6)
#include <doodle/tokenizer.hpp>

#include <doodle/files.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <set>

namespace doodle {
namespace {

constexpr size_t kNever = std::numeric_limits<size_t>::max();

// Why a raw segment ends.
enum class Break : uint8_t { vertical, corner, ground, pause, pen_up, end };

bool is_break(Break b) { return b == Break::pause || b == Break::pen_up || b == Break::end; }

struct Sample {
  double x, y, t;
  double arc;       // along the stroke from its start
  size_t orig;      // nearest input point
  uint32_t stroke;  // pen-down stroke it lies on
};

// A vector indexed by absolute position whose front can be released. The sample stages look
// only a bounded way back, so a long doodle keeps just the samples still in reach: the memory
// (and the pages a fresh allocation faults in) stays that of a window, not of the whole doodle.
template <class T>
class SlidingVector {
 public:
  SlidingVector() = default;
  // A copy holds only the items that may still be read (from the last release_before on): a
  // fork of the tokenizer copies the window, not the doodle. With room for the items a fork
  // adds as it finishes, which would otherwise copy the window again.
  SlidingVector(const SlidingVector& other) : base_(other.live_from()), floor_(other.floor_) {
    items_.reserve(other.size() - base_ + 64);
    items_.assign(other.items_.begin() + static_cast<std::ptrdiff_t>(base_ - other.base_), other.items_.end());
  }
  SlidingVector& operator=(const SlidingVector&) = delete;
  size_t size() const { return base_ + items_.size(); }
  bool empty() const { return size() == 0; }
  T& operator[](size_t i) { return items_[i - base_]; }
  const T& operator[](size_t i) const { return items_[i - base_]; }
  const T& back() const { return items_.back(); }
  // The first item still stored, and a pointer to item i (first_kept() <= i <= size()), for
  // loops that index many times.
  size_t first_kept() const { return base_; }
  const T* from(size_t i) const { return items_.data() + (i - base_); }
  void push_back(const T& item) { items_.push_back(item); }
  void resize(size_t n, const T& fill) { items_.resize(n - base_, fill); }
  // Items before `i` will not be read again. They are dropped in bulk, once they outnumber the
  // live ones (amortized constant per item).
  void release_before(size_t i) {
    floor_ = std::max(floor_, std::min(i, size()));
    size_t dead = floor_ - base_;
    if (dead < 4096 || dead * 2 < items_.size()) return;
    items_.erase(items_.begin(), items_.begin() + static_cast<std::ptrdiff_t>(dead));
    base_ += dead;
  }

 private:
  size_t live_from() const { return std::clamp(floor_, base_, size()); }
  std::vector<T> items_;
  size_t base_ = 0;   // absolute index of items_[0]
  size_t floor_ = 0;  // items before it will not be read again
};

// A member that a copy of its owner does not take: it starts empty there.
template <class T>
struct NotCopied {
  T value;
  NotCopied() = default;
  NotCopied(const NotCopied&) {}
  NotCopied& operator=(const NotCopied&) = delete;
};

struct Event {
  size_t index;      // input point index where the segment ends (pause: where it starts)
  Break kind;
  size_t pause_end;  // pause: the index where the pen moves again
  double seconds;    // pause or pen-up duration
  bool operator<(const Event& o) const { return index != o.index ? index < o.index : kind < o.kind; }
};

struct Segment {
  size_t a, b;  // inclusive input point indices
  Break end;
  double pause_after = 0;
  bool pen_up_after = false;
  double top = -std::numeric_limits<double>::infinity();  // its highest y (raw_segment measures it)
  bool ground_after = false;  // a ground run begins or ends where it ends (with `end` or next to it)
};

struct Shape {
  double length, chord, area;
  Vec2 delta;
  bool straight;
};

}  // namespace

struct StreamingTokenizer::State {
  TokenizerThresholds th;
  size_t corner_span = 1;  // samples searched each way for triangle sides
  double cos_max_angle = 0; // cos(alpha_max)

  // Input, with prefix sums so that any segment's length and area cost O(1). A copy of the
  // state (a fork: provisional_tokens) shares it, and only reads it.
  struct Input {
    std::vector<TimedPoint> points;
    // Per point, kept only from where a segment may still begin or a stage still reads
    // (release_input): a long doodle's memory, and the pages it faults in, were mostly these.
    SlidingVector<uint32_t> point_stroke;
    SlidingVector<double> arclen;  // along the stroke from its first point (small numbers: exact
                                   // enough in a doodle of any length)
    SlidingVector<double> cross;   // prefix over the stroke of cross(p_i - o, p_i+1 - o), o = its first point
    std::vector<size_t> stroke_first;         // first point of each stroke
    std::vector<size_t> stroke_first_sample;  // first sample of each stroke
    std::vector<size_t> held;  // the points this tokenizer put in where a mouse rested (see add_point)
  };
  std::shared_ptr<Input> input = std::make_shared<Input>();
  std::vector<TimedPoint>& points = input->points;
  SlidingVector<uint32_t>& point_stroke = input->point_stroke;
  SlidingVector<double>& arclen = input->arclen;
  SlidingVector<double>& cross = input->cross;
  bool owns_input = true;  // false in a fork (provisional_tokens), which must not release it
  std::vector<size_t>& stroke_first = input->stroke_first;
  std::vector<size_t>& stroke_first_sample = input->stroke_first_sample;
  bool finished = false;

  // resample
  double next_sample_at = 0;  // arc length (from the stroke start) of the next sample
  SlidingVector<Sample> samples;

  // speed
  SlidingVector<double> speed;
  size_t speed_done = 0;
  uint32_t speed_stroke = UINT32_MAX;    // the stroke the window's ends are on
  size_t window_begin = 0, window_end = 0;  // input points at or before the window's ends

  // corners
  SlidingVector<double> sharpness;  // 0: not a candidate, else 180 - opening angle; kUnknown until needed
  size_t corners_done = 0;
  // The samples within speed_max_window of the corner being decided: [max_window_lo, max_window_hi).
  size_t max_window_lo = 0, max_window_hi = 0;
  // The window's samples whose speed no later sample in it exceeds, in order (a monotone queue):
  // the front is the window's fastest. A scan of the window made a doodle whose points share one
  // time (every sample in every window) quadratic.
  // Kept in a vector from `head` on (a deque's bookkeeping was a sixteenth of the tokenizer's
  // time); the dropped front is erased in bulk. A copy (a fork's) takes only the live entries,
  // with room to grow: copying the dropped front and regrowing was most of a fork's copying.
  struct Queue {
    std::vector<size_t> items;
    size_t head = 0;
    Queue() = default;
    Queue(const Queue& other) {
      items.reserve(other.items.size() - other.head + 64);
      items.assign(other.items.begin() + static_cast<std::ptrdiff_t>(other.head), other.items.end());
    }
    Queue& operator=(const Queue&) = delete;
  } fastest;
  struct Side { Vec2 d; double d2; };     // a triangle side from the corner sample, |d|^2
  // Scratch, corner_span long (corner_sharpness); a fork makes its own.
  NotCopied<std::vector<Side>> before_sides, after_sides;

  // vertical
  size_t vertical_done = 0;
  int direction = 0;  // -1 falling, 0 not yet known, +1 rising
  size_t extreme = 0; // sample index of the running extreme
  double low = 0, high = 0;

  // pauses
  size_t still_done = 0;
  bool region_open = false;
  size_t region_start = 0, region_end = 0;

  // ground: the open run of samples below ground_band and level within ground_flatness
  size_t ground_done = 0;
  bool run_open = false, run_long = false;  // long: its start split is out
  size_t run_start = 0, run_last = 0;
  double run_low = 0, run_high = 0, run_min_x = 0, run_max_x = 0;

  // segments
  // Decided, not yet consumed, in order. An ordered set, not a sorted vector: one stage can lag
  // behind the others by the whole doodle (no speed is known while time stands still), and
  // inserting its events among the others' one by one was quadratic.
  std::multiset<Event> events;
  size_t segment_start = 0;
  Break segment_start_kind = Break::end;  // what split there (end: a stroke's start)
  std::optional<Segment> pending;
  NotCopied<std::vector<Token>> tokens;  // a fork makes only the tokens after them

  explicit State(const TokenizerThresholds& t) : th(t) {
    th.resample_spacing = std::max(th.resample_spacing, 1e-4);
    corner_span = static_cast<size_t>(
                      std::ceil(std::max(0.0, th.corner_search_span * th.corner_max_distance) / th.resample_spacing)) + 1;
    corner_span = std::min<size_t>(corner_span, 4096);
    cos_max_angle = std::cos(std::clamp(th.corner_max_angle_deg, 0.0, 180.0) * kPi / 180.0);
  }

  // ---- strokes ----------------------------------------------------------------------------
  size_t stroke_count() const { return stroke_first.size(); }
  bool closed(uint32_t s) const { return s + 1 < stroke_count() || finished; }
  size_t stroke_last(uint32_t s) const {
    return s + 1 < stroke_count() ? stroke_first[s + 1] - 1 : points.size() - 1;
  }
  size_t stroke_sample_end(uint32_t s) const {  // one past its last sample, kNever while open
    if (s + 1 < stroke_count()) return stroke_first_sample[s + 1];
    return finished ? samples.size() : kNever;
  }
  Vec2 pos(size_t i) const { return {points[i].x, points[i].y}; }

  void add_sample(double x, double y, double t, double arc, size_t orig) {
    samples.push_back({x, y, t, arc, orig, static_cast<uint32_t>(stroke_count() - 1)});
  }

  // How long before the first move after a rest the held point is put (a 60 Hz mouse's frame).
  static constexpr double kHeldLead = 1.0 / 60;
  // A move across a gap longer than pause_radius was still a rest when the pen went on at the
  // pace of its first move: the gap is at least kRestGapSteps times the next step's time, and
  // the move at most kRestMoveSteps next steps long. A mouse that starts fast (a slide at 60 Hz
  // and 5 mm a pixel moves 2-3 cm a frame) passes; a sparsely sampled stroke (gaps as long as
  // its steps) and a pen that went on moving through a gap in its samples (the move as long as
  // the gap's time at its pace) do not; nor do events held up and then delivered in a burst
  // (the next step comes within kBurstStep: no hand-held device sends events faster than 1 kHz,
  // and events held up by a busy machine arrive microseconds apart).
  static constexpr double kRestGapSteps = 4;
  static constexpr double kRestMoveSteps = 2;
  static constexpr double kBurstStep = 0.0005;
  // The point after such a gap, held back until the one after it shows whether the pen rested.
  std::optional<TimedPoint> after_gap;

  void add_point(TimedPoint p, bool pen_down) {
    const TimedPoint* before = after_gap ? &*after_gap : points.empty() ? nullptr : &points.back();
    if (before) {
      if (!std::isfinite(p.x) || !std::isfinite(p.y)) { p.x = before->x; p.y = before->y; }
      if (!(p.t >= before->t)) p.t = before->t;  // time never goes backwards (NaN included)
    } else {
      if (!std::isfinite(p.x) || !std::isfinite(p.y)) p.x = p.y = 0;
      if (!std::isfinite(p.t)) p.t = 0;
    }
    take_point_after_gap(pen_down ? nullptr : &p);
    // A mouse sends nothing while it rests: its rest shows only as a time gap before the next
    // point, a pixel or two away. A pen that samples on sends the rest as points. So a gap of
    // pause_min_time or more, closed by a move within pause_radius (or by a longer one at the
    // pace the pen then goes on at: rested_before), is the pen held where it was until just
    // before it moved: that point is put in (Input::held), and pauses, stands and the timing of
    // the next gesture come out as for a pen that sampled its rest.
    if (!points.empty() && !pen_down) {
      const TimedPoint prev = points.back();
      double dx = p.x - prev.x, dy = p.y - prev.y, moved2 = dx * dx + dy * dy;
      if (p.t - prev.t >= th.pause_min_time && moved2 > 0) {
        if (moved2 > th.pause_radius * th.pause_radius) {
          after_gap = p;
          return;
        }
        take_held_point(p);
      }
    }
    take_point(p, pen_down);
  }

  // The pen rested at the last point taken until just before `moved`, the first point after a
  // gap: it then went on to `next` at the pace of that first move, in events not bunched up
  // (kRestGapSteps, kRestMoveSteps, kBurstStep).
  bool rested_before(const TimedPoint& moved, const TimedPoint& next) const {
    return rested_between(points.back(), moved, next);
  }
  static bool rested_between(const TimedPoint& prev, const TimedPoint& moved, const TimedPoint& next) {
    double step_time = next.t - moved.t;
    double move = glm::length(moved.position() - prev.position()), step = glm::length(next.position() - moved.position());
    return step_time >= kBurstStep && moved.t - prev.t >= kRestGapSteps * step_time && move <= kRestMoveSteps * step;
  }

  // The point held where the pen rested (the last point taken), just before it moved to `moved`.
  void take_held_point(const TimedPoint& moved) {
    const TimedPoint prev = points.back();
    input->held.push_back(points.size());
    take_point({prev.x, prev.y, moved.t - std::min(0.5 * (moved.t - prev.t), kHeldLead)}, false);
  }

  // The point held back after a gap is taken, after a point held at the rest where `next` (the
  // point after it in the same stroke) shows that the pen rested; null: the sketch ended, or the
  // pen lifted.
  void take_point_after_gap(const TimedPoint* next) {
    if (!after_gap) return;
    TimedPoint moved = *after_gap;
    after_gap.reset();
    if (next && rested_before(moved, *next)) take_held_point(moved);
    take_point(moved, false);
  }

  void take_point(TimedPoint p, bool pen_down) {
    bool new_stroke = points.empty() || pen_down;
    if (new_stroke && !points.empty()) close_stroke(p.t - points.back().t, true);
    size_t i = points.size();
    points.push_back(p);
    if (new_stroke) {
      stroke_first.push_back(i);
      stroke_first_sample.push_back(samples.size());
      point_stroke.push_back(static_cast<uint32_t>(stroke_count() - 1));
      arclen.push_back(0.0);
      cross.push_back(0.0);
      add_sample(p.x, p.y, p.t, 0.0, i);
      next_sample_at = th.resample_spacing;
    } else {
      point_stroke.push_back(static_cast<uint32_t>(stroke_count() - 1));
      Vec2 a = pos(i - 1), b = pos(i), o = pos(stroke_first.back());
      double edge = glm::length(b - a);
      double s0 = arclen.back();
      arclen.push_back(arclen.back() + edge);
      Vec2 ra = a - o, rb = b - o;
      cross.push_back(cross.back() + (ra.x * rb.y - ra.y * rb.x));
      // Samples along the new edge; next_sample_at > s0 always holds here.
      double step = th.resample_spacing;
      if (edge > step * th.max_samples_per_edge) step = edge / std::max(1, th.max_samples_per_edge);
      while (edge > 0 && next_sample_at <= s0 + edge) {
        double f = (next_sample_at - s0) / edge;
        add_sample(a.x + f * (b.x - a.x), a.y + f * (b.y - a.y),
                   points[i - 1].t + f * (p.t - points[i - 1].t), next_sample_at, f < 0.5 ? i - 1 : i);
        next_sample_at += step;
      }
      if (step > th.resample_spacing) next_sample_at = std::max(next_sample_at, s0 + edge + 1e-12);
    }
    pump();
  }

  // The stroke ends: its last point becomes a sample, and a pen-up (or end) event closes it.
  // The stages see it closed once the next stroke exists (or the sketch is finished).
  void close_stroke(double gap, bool pen_up) {
    size_t last = points.size() - 1;
    const Sample& s = samples.back();
    if (s.orig != last || s.x != points[last].x || s.y != points[last].y)
      add_sample(points[last].x, points[last].y, points[last].t, arclen[last], last);
    add_event({last, pen_up ? Break::pen_up : Break::end, 0, gap});
  }

  void finish() {
    if (finished) return;
    if (!points.empty()) close_stroke(0, false);
    finished = true;
    pump();
    flush_pending();
  }

  // ---- speed ------------------------------------------------------------------------------
  // Arc length travelled by time tau on the stroke that ends at point `last` (linear in time
  // between input points).
  // `cursor` is the last input point at or before the previous tau asked with it: taus asked
  // in increasing order on one stroke move it forwards only (amortized constant).
  double arclen_at(size_t last, double tau, size_t& cursor) const {
    const TimedPoint* const p = points.data();
    size_t j = cursor;  // a local: the loop's stores to it would otherwise go to memory
    while (j < last && p[j + 1].t <= tau) ++j;
    cursor = j;
    if (p[j].t > tau) return 0.0;  // before the stroke's first point: its arc length starts at 0
    if (j >= last) return arclen[last];
    double dt = p[j + 1].t - p[j].t;
    return arclen[j] + (arclen[j + 1] - arclen[j]) * (tau - p[j].t) / dt;
  }

  void run_speed() {
    while (speed_done < samples.size()) {
      const Sample& sm = samples[speed_done];
      uint32_t s = sm.stroke;
      const size_t first = stroke_first[s], last = stroke_last(s);
      double t_first = points[first].t, t_last = points[last].t;
      if (!closed(s) && t_last < sm.t + th.speed_window) break;
      if (s != speed_stroke) {  // the window's ends start over at the stroke's first point
        speed_stroke = s;
        window_begin = window_end = first;
      }
      double t0 = std::max(t_first, sm.t - th.speed_window), t1 = std::min(t_last, sm.t + th.speed_window);
      double v = t1 - t0 > 1e-9
                     ? (arclen_at(last, t1, window_end) - arclen_at(last, t0, window_begin)) / (t1 - t0)
                     : 0.0;
      speed.push_back(v);
      ++speed_done;
    }
  }

  // Speeds are known for every sample up to time t (or to the end of the sketch).
  bool speed_known_until(double t) const {
    if (speed_done < samples.size()) return samples[speed_done].t > t;
    return finished || (!samples.empty() && samples.back().t > t);
  }

  // Step 3's test: the pen at sample k is slower than corner_speed_fraction of the largest speed
  // within speed_max_window of it (k in increasing order). The window's largest speed is the
  // front of the monotone queue `fastest`, kept as the window slides: no scan of the window.
  bool slow_at(size_t k) {
    // On locals: a store into the queue (size_t) may alias any size_t member for the compiler,
    // which then reloaded the cursors and the windows' bases at every step.
    const size_t sample_base = samples.first_kept(), speed_base = speed.first_kept();
    const Sample* const sample = samples.from(sample_base);
    const double* const speeds = speed.from(speed_base);
    auto time_of = [&](size_t i) { return sample[i - sample_base].t; };
    auto speed_of = [&](size_t i) { return speeds[i - speed_base]; };
    std::vector<size_t>& queue = fastest.items;
    const double t = time_of(k), window = th.speed_max_window;
    size_t lo = max_window_lo;
    while (time_of(lo) < t - window) ++lo;
    size_t hi = std::max(max_window_hi, lo), head = fastest.head;
    for (const size_t done = speed_done; hi < done && time_of(hi) <= t + window; ++hi) {
      double v = speed_of(hi);
      if (std::isnan(v)) continue;  // as std::max would skip it
      while (queue.size() > head && speed_of(queue.back()) <= v) queue.pop_back();
      queue.push_back(hi);
    }
    while (queue.size() > head && queue[head] < lo) ++head;
    if (head >= 1024 && 2 * head >= queue.size()) {
      queue.erase(queue.begin(), queue.begin() + static_cast<std::ptrdiff_t>(head));
      head = 0;
    }
    max_window_lo = lo, max_window_hi = hi, fastest.head = head;
    double best = queue.size() == head ? 0.0 : std::max(0.0, speed_of(queue[head]));
    return speed_of(k) <= th.corner_speed_fraction * best;
  }

  // ---- corners (IPAN99) -------------------------------------------------------------------
  // Sharpness of sample k: 180 - the smallest opening angle of an admissible triangle
  // (d_min <= |p - p-|, |p - p+| <= d_max, angle <= alpha_max), or 0.
  double corner_sharpness(size_t k) {
    // Samples through a local pointer and sides into plain arrays: a vector's push_back stores a
    // pointer, which (for the compiler) may alias the samples' storage, reloaded at every step.
    const Sample* const at = samples.from(k);  // at[m] is samples[k + m]
    const Sample& c = *at;
    const double dmin2 = th.corner_min_distance * th.corner_min_distance;
    const double dmax2 = th.corner_max_distance * th.corner_max_distance;
    const size_t stride = static_cast<size_t>(std::max(1, th.corner_side_stride));
    // The stroke's samples within corner_span of k: no per-step stroke or bounds checks below.
    const size_t first = stroke_first_sample[c.stroke];
    const size_t end = std::min(stroke_sample_end(c.stroke), samples.size());
    const size_t before_span = std::min(corner_span, k - first);
    const size_t after_span = std::min(corner_span, end - 1 - k);
    if (before_sides.value.size() < corner_span)
      before_sides.value.resize(corner_span), after_sides.value.resize(corner_span);
    // Sides end on every stride-th sample (m a multiple of stride); a counter, not m % stride,
    // because an integer division per step was most of this function's time.
    auto collect = [&](Side* sides, size_t span, std::ptrdiff_t direction) {
      size_t count = 0;
      // A chord is never longer than its arc: samples nearer than d_min along the curve can be
      // neither a side nor too far, so the walk starts past them.
      const double near_arc = th.corner_min_distance - 1e-9;
      size_t m = 1;
      while (m <= span && std::abs(at[direction * static_cast<std::ptrdiff_t>(m)].arc - c.arc) < near_arc) ++m;
      size_t phase = m % stride;
      for (; m <= span; ++m, phase = phase + 1 == stride ? 0 : phase + 1) {
        const Sample& o = at[direction * static_cast<std::ptrdiff_t>(m)];
        double dx = o.x - c.x, dy = o.y - c.y, d2 = dx * dx + dy * dy;
        if (d2 > dmax2) break;  // IPAN: the search stops at the first point too far
        if (phase == 0 && d2 >= dmin2) sides[count++] = {{dx, dy}, d2};
      }
      return count;
    };
    Side* const before = before_sides.value.data();
    Side* const after = after_sides.value.data();
    const size_t before_count = collect(before, before_span, -1);
    if (before_count == 0) return 0;
    const size_t after_count = collect(after, after_span, +1);
    if (after_count == 0) return 0;
    // Most samples lie on smooth stretches where every triangle is too open. Decide that without
    // square roots: cos >= c  <=>  compare dot^2 with c^2 |u|^2 |v|^2 by the signs. The bound is
    // loosened by 1e-9 so that no triangle the exact test below would take is missed.
    const double loose = cos_max_angle - 1e-9, loose2 = loose * loose;
    bool any = false;
    for (size_t i = 0; i < before_count && !any; ++i) {
      const Side u = before[i];
      const double scale = loose2 * u.d2;  // (loose2 |u|^2) |v|^2, as evaluated before
      for (size_t j = 0; j < after_count; ++j) {
        const Side& v = after[j];
        double dot = u.d.x * v.d.x + u.d.y * v.d.y, scaled = scale * v.d2;
        any = loose < 0 ? (dot >= 0 || dot * dot <= scaled) : (dot >= 0 && dot * dot >= scaled);
        if (any) break;
      }
    }
    if (!any) return 0;
    for (Side* sides : {before, after})
      for (size_t i = 0, n = sides == before ? before_count : after_count; i < n; ++i)
        sides[i].d *= 1.0 / std::sqrt(sides[i].d2);
    double best = -2;  // largest cosine = smallest opening angle
    for (size_t i = 0; i < before_count; ++i)
      for (size_t j = 0; j < after_count; ++j)
        best = std::max(best, before[i].d.x * after[j].d.x + before[i].d.y * after[j].d.y);
    if (best < cos_max_angle) return 0;  // every admissible triangle is too open
    return 180.0 - std::acos(std::min(best, 1.0)) * 180.0 / kPi;
  }

  static constexpr double kUnknown = -1;

  double sharpness_of(size_t k) {
    if (sharpness[k] == kUnknown) sharpness[k] = corner_sharpness(k);
    return sharpness[k];
  }

  // A corner is a slow sample (step 3: one the pen passed quickly is a sparse sampling of a
  // curve) that is a candidate and the sharpest within d_max. Sharpness, the costly part, is
  // computed only for slow samples and the neighbours they are compared with.
  void run_corners() {
    // Grown ahead of the samples: a resize at every point was a fiftieth of the tokenizer's time.
    if (sharpness.size() < samples.size()) sharpness.resize(samples.size() + 256, kUnknown);
    const double dmax2 = th.corner_max_distance * th.corner_max_distance;
    while (corners_done < samples.size()) {
      size_t k = corners_done;
      uint32_t s = samples[k].stroke;
      const size_t stroke_end = stroke_sample_end(s);
      // Every sample compared with k (up to corner_span after it) must have its triangle sides.
      size_t need = std::min(k + corner_span + 1, stroke_end);
      size_t sides_need = need == stroke_end ? need : std::min(k + 2 * corner_span + 1, stroke_end);
      if (sides_need > samples.size() || !speed_known_until(samples[k].t + th.speed_max_window)) break;
      bool slow = slow_at(k);
      double sharp = slow ? sharpness_of(k) : 0;
      if (sharp > 0) {
        bool best = true;
        Vec2 p{samples[k].x, samples[k].y};
        size_t lo = k > corner_span ? k - corner_span : 0;
        for (size_t j = lo; j < need && best; ++j) {
          if (j == k || samples[j].stroke != s) continue;
          double dx = samples[j].x - p.x, dy = samples[j].y - p.y;
          if (dx * dx + dy * dy >= dmax2) continue;
          double other = sharpness_of(j);
          if (other < sharp || (other == sharp && j > k)) continue;
          best = false;
        }
        if (best) add_event({samples[k].orig, Break::corner, 0, 0});
      }
      ++corners_done;
    }
  }

  // ---- vertical direction -----------------------------------------------------------------
  void run_vertical() {
    for (; vertical_done < samples.size(); ++vertical_done) {
      size_t k = vertical_done;
      const Sample& sm = samples[k];
      if (k == stroke_first_sample[sm.stroke]) {
        direction = 0;
        low = high = sm.y;
        extreme = k;
        continue;
      }
      double y = sm.y, h = th.vertical_hysteresis;
      if (direction == 0) {
        low = std::min(low, y);
        high = std::max(high, y);
        if (y - low >= h) { direction = +1; extreme = k; }
        else if (high - y >= h) { direction = -1; extreme = k; }
      } else if (direction > 0) {
        if (y > samples[extreme].y) extreme = k;
        else if (samples[extreme].y - y >= h) {
          add_event({samples[extreme].orig, Break::vertical, 0, 0});
          direction = -1;
          extreme = k;
        }
      } else {
        if (y < samples[extreme].y) extreme = k;
        else if (y - samples[extreme].y >= h) {
          add_event({samples[extreme].orig, Break::vertical, 0, 0});
          direction = +1;
          extreme = k;
        }
      }
    }
  }

  // ---- ground runs ------------------------------------------------------------------------
  // A shuffle or slide drawn straight into a jump (or landed on from one) shares a vertical
  // direction with it, and the turn at full speed is no corner (step 3), so nothing else
  // separates the two: split where a long level run along the ground begins and where it ends.
  void end_run() {
    if (run_open && run_long) {
      // Turns of the vertical direction inside a level run are noise (the hysteresis is about
      // the run's flatness): its two ends are the splits. They are all still unconsumed, as
      // the horizon stays at the run's start while it is open.
      size_t a = samples[run_start].orig, b = samples[run_last].orig;
      for (auto it = events.lower_bound(Event{a + 1, Break::vertical, 0, 0}); it != events.end() && it->index <= b;)
        it = it->kind == Break::vertical ? events.erase(it) : std::next(it);
      // No split at the stroke's end: the pen-up or end event is there. Else split where the pen
      // lifts off: the last sample near the floor of the run's final stretch (the run itself
      // ends up to ground_flatness into the rise). The floor follows the run's trend: a shuffle
      // drawn sloping a little uphill leaves its own line where it lifts off, not its low start.
      if (run_last + 1 < samples.size() && samples[run_last + 1].stroke == samples[run_last].stroke) {
        double slope = run_slope(), x0 = samples[run_start].x;
        auto above_trend = [&](size_t j) { return samples[j].y - slope * (samples[j].x - x0); };
        double floor = above_trend(run_last);
        for (size_t j = run_last; j > run_start && samples[run_last].arc - samples[j].arc <= th.ground_run_length; --j)
          floor = std::min(floor, above_trend(j - 1));
        size_t lift = run_last;
        while (lift > run_start && above_trend(lift) > floor + th.ground_liftoff_rise) --lift;
        add_event({samples[lift].orig, Break::ground, 0, 0});
      }
    }
    run_open = run_long = false;
  }

  // The open run's slope: least squares of y over x (0 for a run with no extent in x), from its
  // sums, kept as the run grows (x from the run's first sample).
  struct RunSums {
    double n = 0, x = 0, y = 0, xx = 0, xy = 0;
    void add(double dx, double y_) { n += 1, x += dx, y += y_, xx += dx * dx, xy += dx * y_; }
  } run_sums;
  double run_slope() const {
    const RunSums& s = run_sums;
    double spread = s.n * s.xx - s.x * s.x;
    return spread > 1e-12 * s.n * s.n ? (s.n * s.xy - s.x * s.y) / spread : 0.0;
  }

  void run_ground() {
    for (; ground_done < samples.size(); ++ground_done) {
      size_t k = ground_done;
      const Sample& sm = samples[k];
      if (k == stroke_first_sample[sm.stroke]) end_run();
      bool in_band = sm.y <= th.ground_band;
      bool level = std::max(run_high, sm.y) - std::min(run_low, sm.y) <= th.ground_flatness;
      // A long run that sinks is still the same stroke along the ground (drawn sloping, or
      // sagging): it takes the new level. Rising out of it is lifting off.
      bool sinking = run_open && run_long && in_band && sm.y < run_low;
      if (sinking && !level) run_low = run_high = sm.y;
      if (run_open && in_band && (level || sinking)) {
        run_last = k;
        run_sums.add(sm.x - samples[run_start].x, sm.y);
        run_low = std::min(run_low, sm.y);
        run_high = std::max(run_high, sm.y);
        run_min_x = std::min(run_min_x, sm.x);
        run_max_x = std::max(run_max_x, sm.x);
      } else {
        end_run();
        if (in_band) {
          run_open = true;
          run_start = run_last = k;
          run_sums = {};
          run_sums.add(0, sm.y);
          run_low = run_high = sm.y;
          run_min_x = run_max_x = sm.x;
        }
      }
      if (run_open && !run_long && run_max_x - run_min_x >= th.ground_run_length) {
        run_long = true;
        if (run_start != stroke_first_sample[sm.stroke]) add_event({samples[run_start].orig, Break::ground, 0, 0});
      }
    }
    if (finished) end_run();
  }

  // ---- pauses -----------------------------------------------------------------------------
  void close_region() {
    region_open = false;
    add_event({region_start, Break::pause, region_end, points[region_end].t - points[region_start].t});
  }

  // Whether the pen, seen within pause_radius of `centre` up to point `in` and beyond it at the
  // next point `out`, past the window's end `until`, stayed within it until `until`. Where the
  // points are dense (apart by less than kDenseGapOfPause of pause_min_time), or the pen rested
  // at `in` and then set off at the pace of the stroke after (rested_between: a mouse sends
  // nothing while it rests), the gap is the pen still; across a longer gap it went at an even
  // pace from `in`, and was still if it crossed the radius after `until`.
  static constexpr double kDenseGapOfPause = 0.5;
  bool still_until(size_t in, size_t out, Vec2 centre, double until) const {
    if (points[out].t - points[in].t < kDenseGapOfPause * th.pause_min_time) return true;
    if (out + 1 < points.size() && point_stroke[out + 1] == point_stroke[out] &&
        rested_between(points[in], points[out], points[out + 1]))
      return true;
    Vec2 q = pos(in) - centre, v = pos(out) - pos(in);
    double vv = glm::dot(v, v), qv = glm::dot(q, v);
    double r2 = th.pause_radius * th.pause_radius;
    double f = vv > 0 ? (-qv + std::sqrt(std::max(0.0, qv * qv - vv * (glm::dot(q, q) - r2)))) / vv : 1.0;
    return points[in].t + std::clamp(f, 0.0, 1.0) * (points[out].t - points[in].t) > until;
  }

  void run_pauses() {
    while (still_done < points.size()) {
      size_t i = still_done;
      uint32_t s = point_stroke[i];
      if (region_open && point_stroke[region_start] != s) close_region();
      size_t last = stroke_last(s);
      double until = points[i].t + th.pause_min_time;
      if (!closed(s) && points[last].t <= until) break;
      // Still: every point up to t_i + pause_min_time stays within pause_radius of p_i, and the
      // stroke goes on past that time (stillness before a pen-up is the pen-up's pause).
      bool still = false, wait = false;
      size_t window_end = i;
      Vec2 p = pos(i);
      double r2 = th.pause_radius * th.pause_radius;
      int budget = th.pause_max_points;
      for (size_t j = i + 1; j <= last && budget-- > 0; ++j) {
        Vec2 d = pos(j) - p;
        bool within = d.x * d.x + d.y * d.y <= r2;
        if (points[j].t > until) {
          // A point past the window that has left the radius says the pen moved somewhere in
          // the gap before it (still_until, which reads the point after it). A sketch sampled
          // every 0.15 s is then no string of pauses, and a mouse's rest is still a rest.
          wait = !within && j == last && !closed(s);
          still = within || (!wait && still_until(j - 1, j, p, until));
          // A point held where a mouse rested (add_point) is the rest's end: the pause lasts
          // until it, and the next stroke begins there.
          if (within && std::binary_search(input->held.begin(), input->held.end(), j)) window_end = j;
          break;
        }
        if (!within) break;
        window_end = j;
      }
      if (wait) break;
      if (still) {
        if (!region_open) { region_open = true; region_start = i; region_end = window_end; }
        else region_end = std::max(region_end, window_end);
      } else if (region_open && i > region_end) {
        close_region();
      }
      ++still_done;
    }
    if (finished && region_open && still_done == points.size()) close_region();
  }

  // ---- segmentation -----------------------------------------------------------------------
  void add_event(const Event& e) {
    events.insert(e);  // after any equal one, as the insertion sort it replaces did
  }

  // Events at input indices below this are all known.
  size_t horizon() const {
    if (points.empty()) return 0;
    if (finished) return kNever;
    size_t h = kNever;
    // vertical: a split can still come at the running extreme (or later)
    if (vertical_done < samples.size()) h = std::min(h, samples[vertical_done].orig);
    else if (!samples.empty()) {
      const Sample& last = samples.back();
      h = std::min(h, direction == 0 ? last.orig : samples[extreme].orig);
    }
    // corners
    if (corners_done < samples.size()) h = std::min(h, samples[corners_done].orig);
    else if (!samples.empty()) h = std::min(h, samples.back().orig);
    // ground: a split can still come at the open run's start (until it is long), and the
    // vertical turns inside it may still be dropped
    if (ground_done < samples.size()) h = std::min(h, samples[ground_done].orig);
    if (run_open) h = std::min(h, samples[run_start].orig + (run_long ? 1 : 0));
    // pauses
    h = std::min(h, region_open ? region_start : still_done);
    return h;
  }

  void pump_stages() {
    run_speed();
    run_corners();
    run_vertical();
    run_ground();
    run_pauses();
    release_samples();
  }

  // The earliest sample any stage may still read: corners compare up to corner_span back, with
  // sides reaching as far again; the speed window's start; the vertical extreme; the open
  // ground run; each stage's cursor.
  size_t released_before = 0;
  void release_samples() {
    size_t keep = std::min({speed_done, vertical_done, ground_done, extreme});
    keep = std::min(keep, corners_done > 2 * corner_span ? corners_done - 2 * corner_span : 0);
    keep = std::min(keep, max_window_lo);
    if (run_open) keep = std::min(keep, run_start);
    // The same bound again frees nothing more (it moves at one point in several).
    if (keep == released_before) return;
    released_before = keep;
    samples.release_before(keep);
    speed.release_before(keep);
    sharpness.release_before(keep);
  }

  void pump() {
    pump_stages();
    size_t h = horizon();
    auto decided = events.begin();
    for (; decided != events.end() && decided->index < h; ++decided) consume(*decided);
    events.erase(events.begin(), decided);
    flush_decided_pending(h);
    release_input();
  }

  // The per-point prefix arrays before the earliest index still read: the pending segment's or
  // the next one's start (measure, tiny, the splits' distances), the speed window's cursors, the
  // pause stage's cursor and open region. Not in a fork: it shares them with its original.
  size_t input_released = 0;
  void release_input() {
    if (!owns_input) return;
    size_t keep = std::min({segment_start, window_begin, window_end, still_done});
    if (pending) keep = std::min(keep, pending->a);
    if (region_open) keep = std::min(keep, region_start);
    if (keep == input_released) return;  // as release_samples
    input_released = keep;
    point_stroke.release_before(keep);
    arclen.release_before(keep);
    cross.release_before(keep);
  }

  // A pending curved segment that ended on a turn of the vertical direction can only still take
  // in a tiny next segment (curved neighbours merge only across corners, and a curved segment
  // never merges as colinear). Once every stage has decided the pen went min_segment_length past
  // it, the next segment cannot be tiny, so it is final now rather than when the next segment
  // ends: this takes about half a gesture off the recognition delay, with the same tokens.
  // The same holds after a pause or a pen lift whatever the segment's shape: only a tiny stroke
  // followed by more rest could still join it.
  void flush_decided_pending(size_t horizon) {
    if (!pending || horizon == 0 || points.empty()) return;
    bool after_rest = is_break(pending->end);
    if (!after_rest && pending->end != Break::vertical) return;
    size_t decided = std::min(horizon, points.size()) - 1;
    if (decided <= segment_start || (!after_rest && pending->b != segment_start)) return;
    if (point_stroke[decided] != point_stroke[segment_start]) return;
    if (arclen[decided] - arclen[segment_start] < th.min_segment_length) return;
    if (!after_rest && (tiny(*pending) || shape(pending->a, pending->b).straight)) return;
    flush_pending();
  }

  void consume(const Event& e) {
    switch (e.kind) {
      case Break::vertical:
      case Break::corner:
      case Break::ground:
        // A ground run's end next to a corner or a turn (the pen slowing where it leaves the
        // ground) is one split, not two with a sliver between them; the split still parts a
        // stroke along the ground from one off it (mergeable).
        if (e.index <= segment_start ||
            ((e.kind == Break::ground || segment_start_kind == Break::ground) && segment_start_kind != Break::end &&
             arclen[e.index] - arclen[segment_start] < th.ground_snap)) {
          if (e.kind == Break::ground && segment_start_kind != Break::end && pending && pending->b == segment_start &&
              e.index >= segment_start)
            pending->ground_after = true;
          return;  // (else a duplicate, or inside a pause)
        }
        raw_segment({segment_start, e.index, e.kind});
        segment_start = e.index;
        segment_start_kind = e.kind;
        return;
      case Break::pause: {
        size_t end = std::max(segment_start, e.index);
        Segment seg{segment_start, end, Break::pause, e.seconds, false};
        segment_start = std::max(segment_start, e.pause_end);
        segment_start_kind = Break::pause;
        raw_segment(seg);
        return;
      }
      case Break::pen_up:
      case Break::end: {
        size_t end = std::max(segment_start, e.index);
        raw_segment({segment_start, end, e.kind, e.seconds, e.kind == Break::pen_up});
        segment_start = e.index + 1;
        segment_start_kind = Break::end;
        return;
      }
    }
  }

  // Length, chord and signed area (between the path and its chord) of points a..b, O(1).
  Shape measure(size_t a, size_t b) const {
    Shape sh;
    Vec2 pa = pos(a), pb = pos(b), o = pos(stroke_first[point_stroke[a]]);
    sh.delta = pb - pa;
    sh.length = arclen[b] - arclen[a];
    sh.chord = glm::length(sh.delta);
    Vec2 ra = pa - o, rb = pb - o;
    sh.area = 0.5 * (cross[b] - cross[a] + (rb.x * ra.y - rb.y * ra.x));
    sh.straight = true;
    return sh;
  }

  // Bows to one side clearly: relative to its chord, and by more than noise in absolute terms.
  bool bows(const Shape& sh) const {
    double area = std::abs(sh.area);
    return area >= th.curved_min_bow * sh.chord * sh.chord && area >= th.curved_min_deviation * sh.chord;
  }

  Shape shape(size_t a, size_t b) const {
    Shape sh = measure(a, b);
    // Step 4: straight when arc/chord < straightness_ratio; a segment that bows consistently to
    // one side is curved even when the ratio is small (a quarter of any ellipse has ratio < 1.11),
    // and so is an S whose halves each bow (their areas cancel over the whole).
    bool curved = sh.chord <= 1e-9 || sh.length >= th.straightness_ratio * sh.chord || bows(sh);
    if (!curved && b > a + 2) {
      double half = 0.5 * (arclen[a] + arclen[b]);
      const double* from = arclen.from(a);
      size_t m = a + static_cast<size_t>(std::lower_bound(from, from + (b - a), half) - from);
      m = std::clamp(m, a + 1, b - 1);
      curved = bows(measure(a, m)) || bows(measure(m, b));
    }
    sh.straight = !curved;
    return sh;
  }

  bool tiny(const Segment& s) const { return arclen[s.b] - arclen[s.a] < th.min_segment_length; }

  bool mergeable(const Segment& first, const Segment& second) const {
    // A ground split keeps a stroke along the ground apart from one that leaves the ground band,
    // however nearly in line with it that runs (a tip-toe's long low fall into a shuffle, a slide
    // into a low rise). A shuffle's own approach from a couple of centimetres up stays in it.
    if ((first.end == Break::ground || first.ground_after) && std::max(first.top, second.top) > th.ground_band)
      return false;
    Shape f = shape(first.a, first.b), g = shape(second.a, second.b);
    if (f.straight && g.straight) {
      double cosine = glm::dot(f.delta, g.delta) / (f.chord * g.chord);
      return cosine >= std::cos(th.colinear_angle_deg * kPi / 180.0);
    }
    if (!f.straight && !g.straight && th.merge_curved_across_corners && first.end == Break::corner)
      return (f.delta.y > 0) == (g.delta.y > 0);
    return false;
  }

  static void append(Segment& into, const Segment& next) {
    into.b = next.b;
    into.end = next.end;
    into.ground_after = next.ground_after;
    into.pause_after += next.pause_after;
    into.pen_up_after = into.pen_up_after || next.pen_up_after;
    into.top = std::max(into.top, next.top);
  }

  void raw_segment(Segment s) {
    for (size_t i = s.a; i <= s.b && i < points.size(); ++i) s.top = std::max(s.top, pos(i).y);
    if (pending && is_break(pending->end)) {
      // The pen rested or was lifted after the pending token: a tiny stroke that is itself
      // followed by rest counts as more rest; anything else starts anew.
      if (tiny(s) && is_break(s.end)) {
        pending->pause_after += s.pause_after + (points[s.b].t - points[s.a].t);
        pending->pen_up_after = pending->pen_up_after || s.pen_up_after;
        return;
      }
      flush_pending();
    }
    if (pending) {  // connected: s starts where pending ends
      if (tiny(s)) {
        bool ground_after = pending->ground_after;  // a sliver past a ground split keeps it
        append(*pending, s);
        pending->ground_after = pending->ground_after || ground_after;
        return;
      }
      if (tiny(*pending)) {
        s.a = pending->a;
        s.top = std::max(s.top, pending->top);
        pending.reset();
      } else if (mergeable(*pending, s)) {
        append(*pending, s);
        return;
      } else {
        flush_pending();
      }
    }
    pending = s;
  }

  void flush_pending() {
    if (!pending) return;
    Segment s = *pending;
    pending.reset();
    if (tiny(s)) return;  // a dot or a wiggle with nothing to join
    tokens.value.push_back(make_token(s));
  }

  Token make_token(const Segment& s) const {
    Shape sh = shape(s.a, s.b);
    Token t;
    if (!sh.straight) {
      t.symbol = sh.delta.y > 0 ? 'a' : 'b';
    } else {
      // Step 6: the angle of the chord against the axes.
      double angle = std::atan2(std::abs(sh.delta.y), std::abs(sh.delta.x)) * 180.0 / kPi;
      if (angle >= 90.0 - th.angle_rule_deg) t.symbol = 'g';
      else if (angle <= th.angle_rule_deg) t.symbol = 'h';
      else t.symbol = sh.delta.x * sh.delta.y > 0 ? 'e' : 'f';
    }
    t.first = s.a;
    t.last = s.b;
    t.t0 = points[s.a].t;
    t.t1 = points[s.b].t;
    t.start = pos(s.a);
    t.end = pos(s.b);
    t.pause_after = s.pause_after;
    t.corner_after = s.end == Break::corner;
    t.pen_up_after = s.pen_up_after;
    t.arc_length = sh.length;
    t.signed_area = sh.area;
    t.apex = s.a;
    for (size_t i = s.a + 1; i <= s.b; ++i)
      if (points[i].y > points[t.apex].y) t.apex = i;
    t.max_y = points[t.apex].y;
    return t;
  }
};

StreamingTokenizer::StreamingTokenizer(const TokenizerThresholds& thresholds)
    : state_(std::make_shared<State>(thresholds)) {}

void StreamingTokenizer::reserve(size_t count) {
  State& s = *state_;
  s.points.reserve(count);
  prefer_huge_pages(s.points.data(), count * sizeof(TimedPoint));
  // The per-point prefixes, samples, speeds and sharpness are not reserved: they keep only a
  // window (release_input, release_samples).
}

void StreamingTokenizer::add_point(const TimedPoint& point, bool pen_down) {
  if (state_->finished) return;  // the sketch is over
  state_->add_point(point, pen_down);
}

void StreamingTokenizer::finish() {
  if (state_->finished) return;
  // Only here: a fork (provisional_tokens) shares the input and must not add to it.
  state_->take_point_after_gap(nullptr);
  state_->finish();
}

const std::vector<Token>& StreamingTokenizer::final_tokens() const { return state_->tokens.value; }

size_t StreamingTokenizer::input_index(size_t point) const {
  const auto& held = state_->input->held;
  // A held point stands for the input point before it: both are where the pen rested.
  return point - static_cast<size_t>(std::upper_bound(held.begin(), held.end(), point) - held.begin());
}

Token StreamingTokenizer::in_input_indices(Token token) const {
  token.first = input_index(token.first);
  token.last = input_index(token.last);
  token.apex = input_index(token.apex);
  return token;
}

std::vector<Token> StreamingTokenizer::provisional_tokens() const {
  if (state_->finished) return {};
  // The tail as if the sketch ended now, from a fork that shares the input and copies only what
  // the stages may still read (and no tokens): its cost is that of the undecided tail.
  State fork = *state_;
  fork.owns_input = false;
  fork.finish();
  return std::move(fork.tokens.value);
}

double StreamingTokenizer::final_time() const {
  const State& s = *state_;
  if (s.points.empty()) return 0;
  if (s.finished) return s.points.back().t;
  if (s.tokens.value.empty()) return s.points.front().t;
  return s.points[s.tokens.value.back().last].t;
}

const std::vector<TimedPoint>& StreamingTokenizer::points() const { return state_->points; }

std::vector<Token> tokenize(std::span<const TimedPoint> points, std::span<const size_t> stroke_starts,
                            const TokenizerThresholds& thresholds) {
  StreamingTokenizer tokenizer(thresholds);
  tokenizer.reserve(points.size());
  size_t next_start = 0;
  for (size_t i = 0; i < points.size(); ++i) {
    bool pen_down = false;
    while (next_start < stroke_starts.size() && stroke_starts[next_start] <= i) {
      if (stroke_starts[next_start] == i) pen_down = true;
      ++next_start;
    }
    tokenizer.add_point(points[i], pen_down);
  }
  tokenizer.finish();
  return tokenizer.final_tokens();
}

}  // namespace doodle
