#!/usr/bin/env python3
"""Corpus B of motion doodles for `doodle recognize --json` (issue 11 item 6).

Written from docs/contract.md ("The core gestures", the sketch file format) and
docs/vocabulary.md (the gesture sheet) only; it shares no code, shape family or parameter with
tests/outside/motion_corpus.py or tests/support/doodle_generator.cpp.  Standard library only.

What it draws
-------------
Every doodle is one cursive drawing of 1 to 6 gestures for the preset human (h_walk 0.40 m,
d_maxstep 1.00 m, tiptoe alpha < 0.35, stomp alpha > 0.65), starting on the ground at a random x.
Each gesture is drawn towards +x (forward) or, for motions that have one, towards -x (backward),
and its drawn measures stay clear of every threshold:

* steps (walk / tiptoe / stomp_walk): an arc 0.30-0.85 m long, apex 0.08-0.30 m high, apex ratio
  alpha 0.45-0.55 (walk), <= 0.25 (tiptoe), >= 0.75 (stomp).  Shapes: two halves of one profile
  meeting at the apex (parabola, power 1.6-2.8, sine, quarter ellipse, cubic Bezier with a level
  apex; the two halves may differ a little in roundness), a whole cubic Bezier, an ellipse
  segment or a sine power, the last three skewed by an x-warp.  alpha is measured on the drawn
  geometry and re-drawn until it is in its band.
* stiff_walk / hop: an inverted V of two straight sides (bowed by up to 3 % of their length,
  sides 40-80 degrees from horizontal), the pen slowing at the corner; stiff_walk 0.15-0.30 m
  high, hop 0.55-0.95 m, both 0.25-0.95 m long.
* stomp_in_place / tuck_jump: straight up and down at one place (sides within 12 degrees of
  vertical, travel <= 6 cm), 0.15-0.30 m / 0.60-1.10 m high.
* shuffle / slide: a straight stroke along the ground (wobble <= 6 mm, possibly a little sag or
  hump), 0.25-0.80 m / 1.25-2.40 m.  Two ground strokes in a row are parted by a pen lift or a
  pause of 0.30-0.36 s (word_pause is 0.25 s, stand_pause 0.5 s).
* jump arcs (jump or leap): apex 0.55-1.30 m, 0.50-2.20 m long, or a low long arc (0.15-0.30 m
  high, 1.30-2.20 m long); every arc family above plus asymmetric arcs (rise and fall of
  different families, apex anywhere in 0.3-0.7) and round broad elliptical tops 1.2-2.2 m wide.
  Expected `leap` after a walking step (walk, tiptoe, stomp_walk, stiff_walk, moonwalk: the
  vocabulary's feet_apart_after) or a leap, else `jump`.
* front_flip / back_flip: a jump arc (apex 0.60-1.40 m) with 1 or 2 loops of radius 0.10-0.50 m
  and aspect 0.65-1.45, placed early (0.25-0.38 of the arc), mid (0.42-0.58) or late
  (0.62-0.75), as a coil (two loops at one place) or at two places, each loop drifting forward
  by 0-0.7 of its radius and changing its radius by up to 15 %; clockwise (x right, y up) for a
  front flip and counter-clockwise for a back flip whichever way the arc travels (so a forward
  front flip hangs its loops below the path, a backward one curls them above).  Loops hanging
  below the path keep >= 0.30 m above the ground.
* moonwalk: a low arc (0.12-0.20 m) with one loop of radius 3.5-7 cm at its top, either sense,
  the whole below 0.30 m and the loop above 0.10 m.
* butterfly: rise, a flat top (0.42-0.60 of the length, tilt <= 1.5 degrees), fall;
  front_handspring: an "m" whose dip (15-35 % of the height, never below 0.55 of it) does not
  turn back, round or pointed; flip_twist: a jump arc with a figure of eight (one loop each way).
* stand: the pen held still 0.75-1.5 s with the hand's jitter (<= 1.2 mm), or lifted that long;
  never first and never twice in a row.  Other rests on the ground are <= 0.30 s.

Pen dynamics: the pen slows in curls by the two-thirds power law (v ~ (1 + kappa R0)^-1/3,
R0 0.15-0.40 m), at corners (speed down to 1/4-1/9 over 1.5-3 cm) and at hesitations (a mid-air
slowdown to 20-40 % over 3-8 cm, never a pause), and its speed ramps up after take-off and down
before landing over 0.12-0.35 s (a short gesture is one bell): a minimum-jerk or sin^2 ramp that
stops at the ground, or a cursive one that keeps 30-60 % of its speed.  Tempo 1.0-2.6 m/s per
doodle, +-25 % per gesture, and bigger figures faster (isochrony: speed ~ path length^0.35, at
most x2.5), so a walk takes about 0.6 s and a flip about 1.7 s.  About one junction in seven is
a pen lift of 0.08-0.30 s, one in nine a rest of 0.05-0.30 s on the ground.  Ground contacts land
within -8..+15 mm of y = 0.

Input profiles: `tablet` 200 Hz, 0.2-0.4 mm noise; `touch` 120 Hz, 2.5 ms timing jitter, 3 %
dropped samples, 1-2 mm correlated noise; `mouse-2mm`, `mouse-5mm`, `mouse-9mm` 60 Hz, positions
quantized to pixels of that size on a randomly offset grid, half of them sending events only when
the pointer moves; `shaky` 150 Hz with a 4-9 Hz tremor of 3-8 mm, a drift of up to 2 cm and
0.3 mm noise.  `--profile mouse` takes the three mouse zooms.

Scribbles (separate doodles, default n/5 of them): random zigzags (4-14 corners), tangles
turning sharply both ways (100-165 degrees), hatching (6-16 parallel strokes joined by tight
U-turns, any slant) and one-stroke stars ({5/2} or {7/3}); drawn in the air (starting and ending
0.35 m or more up) or from the ground (starting and ending on it, the body 0.30 m or more up,
touching it nowhere else: a {5/2} star may stand on one point, other stars are reached by a stroke
from the ground).  Scribbles are dashed off at 1.5-3.5 m/s, slowing less at corners (1/1.5-1/3.5).  The expected answer is that no motion
other than `unknown` or `stand` is reported.

Scoring: per doodle the expected and reported type sequences are aligned with difflib's
SequenceMatcher; an aligned pair is right when its type and (where the motion has one) its
direction agree; extra and missing motions count wrong (the denominator is the alignment's
length).  A doodle is entirely right when all of it is.  The recognition delay is
`committed_at - t1` of every reported motion, in sketch seconds.

Usage:
    python3 tests/outside/doodle_corpus_b.py --n 300 --seed S --doodle build/bin/doodle
        [--profile tablet|touch|mouse|mouse-2mm|mouse-5mm|mouse-9mm|shaky] [--scribbles N]
        [--write DIR] [--save-failures DIR] [--timeout S]
--write DIR keeps every sketch (NAME.json) with its expected motions (NAME.expected.json);
--save-failures DIR keeps the failing ones with the recognizer's answer (NAME.got.json) and a
picture (NAME.png: ground, jump line, the strokes coloured by reported motion, grey where none).
"""

import argparse
import collections
import difflib
import json
import math
import os
import random
import statistics
import struct
import subprocess
import sys
import tempfile
import zlib

H_WALK = 0.40
D_MAXSTEP = 1.00
STEP = 0.003  # spacing of the dense true pen path (m)

WALKING = {"walk", "tiptoe", "stomp_walk", "stiff_walk", "moonwalk"}
FEET_APART = WALKING | {"leap"}
NO_DIRECTION = {"stand", "stomp_in_place", "tuck_jump"}
HAS_BACKWARD = {"walk", "tiptoe", "stomp_walk", "stiff_walk", "moonwalk", "shuffle", "slide",
                "hop", "jump", "leap", "front_flip", "back_flip", "front_handspring"}
GROUND = {"shuffle", "slide"}
PROFILES = ["tablet", "touch", "mouse-2mm", "mouse-5mm", "mouse-9mm", "shaky"]

# gesture kinds drawn, with weights ("jumparc" becomes jump or leap by what came before)
KINDS = [("walk", 10), ("tiptoe", 6), ("stomp_walk", 6), ("stiff_walk", 5), ("moonwalk", 3),
         ("shuffle", 5), ("slide", 3), ("stomp_in_place", 3), ("hop", 4), ("jumparc", 14),
         ("front_flip", 7), ("back_flip", 7), ("stand", 6), ("tuck_jump", 2), ("butterfly", 2),
         ("flip_twist", 2), ("front_handspring", 2)]


# ------------------------------------------------------------------------------ dense paths
def path_length(pts):
    return sum(math.hypot(b[0] - a[0], b[1] - a[1]) for a, b in zip(pts, pts[1:]))


def resample(pts, step=STEP):
    """Points every `step` metres along the polyline (first and last kept)."""
    out = [pts[0]]
    carry = 0.0
    for a, b in zip(pts, pts[1:]):
        seg = math.hypot(b[0] - a[0], b[1] - a[1])
        if seg <= 0:
            continue
        pos = step - carry
        while pos <= seg:
            f = pos / seg
            out.append((a[0] + (b[0] - a[0]) * f, a[1] + (b[1] - a[1]) * f))
            pos += step
        carry = seg - (pos - step)
    if math.hypot(out[-1][0] - pts[-1][0], out[-1][1] - pts[-1][1]) > 1e-9:
        out.append(pts[-1])
    return out


def cum_lengths(pts):
    s = [0.0]
    for a, b in zip(pts, pts[1:]):
        s.append(s[-1] + math.hypot(b[0] - a[0], b[1] - a[1]))
    return s


def bezier(p0, p1, p2, p3, n=300):
    out = []
    for i in range(n + 1):
        u = i / n
        a, b, c, d = (1 - u) ** 3, 3 * u * (1 - u) ** 2, 3 * u * u * (1 - u), u ** 3
        out.append((a * p0[0] + b * p1[0] + c * p2[0] + d * p3[0],
                    a * p0[1] + b * p1[1] + c * p2[1] + d * p3[1]))
    return out


# ----------------------------------------------------------------------------- arc families
def half_curve(rng, kind):
    """A half arc from its apex (0, 1) to the ground (1, 0), in units of its width and height."""
    n = 240
    if kind == "parabola":
        return [(i / n, 1 - (i / n) ** 2) for i in range(n + 1)]
    if kind == "power":
        p = rng.uniform(1.6, 2.8)
        return [(i / n, 1 - (i / n) ** p) for i in range(n + 1)]
    if kind == "sine":
        return [(i / n, math.cos(math.pi * i / n / 2)) for i in range(n + 1)]
    if kind == "ellipse":
        return [(math.sin(math.pi / 2 * i / n), math.cos(math.pi / 2 * i / n)) for i in range(n + 1)]
    if kind == "bezier":
        a = rng.uniform(0.2, 0.6)
        e = rng.uniform(0.0, 0.3)
        f = rng.uniform(0.25, 0.8)
        return bezier((0, 1), (a, 1), (1 - e, f), (1, 0), n)
    raise ValueError(kind)


HALF_KINDS = ["parabola", "power", "sine", "ellipse", "bezier"]


def arc_from_halves(rng, length, height, alpha, rise_kind, fall_kind):
    xa = alpha * length
    rise = half_curve(rng, rise_kind)
    fall = half_curve(rng, fall_kind)
    pts = [(xa - xa * d, height * y) for d, y in reversed(rise)]
    pts += [(xa + (length - xa) * d, height * y) for d, y in fall[1:]]
    return pts


def warp_x(pts, length, s):
    """x-warp u -> u + s u (1 - u): keeps the ends, moves the apex (skew)."""
    out = []
    for x, y in pts:
        u = x / length
        out.append((length * (u + s * u * (1 - u)), y))
    return out


def whole_arc(rng, kind, length, height, skew):
    n = 400
    if kind == "bezier3":
        c1 = rng.uniform(-0.1, 0.45)
        c2 = rng.uniform(0.55, 1.1)
        pts = bezier((0, 0), (c1 * length, rng.uniform(0.8, 1.6)), (c2 * length, rng.uniform(0.8, 1.6)),
                     (length, 0), n)
    elif kind == "ellipse_segment":
        q = rng.uniform(1.0, 1.35)  # semi-axis a = q L/2; centre below the ground when q > 1
        a = q * length / 2
        k = math.sqrt(max(0.0, 1 - 1 / q ** 2))
        b = 1.0 / (1 - k) if k < 0.999 else 1.0
        c = b * k
        th0 = math.acos(min(1.0, (length / 2) / a))
        pts = []
        for i in range(n + 1):
            th = math.pi - th0 - (math.pi - 2 * th0) * i / n
            pts.append((length / 2 + a * math.cos(th), max(0.0, b * math.sin(th) - c)))
        pts[0], pts[-1] = (0.0, 0.0), (length, 0.0)
    elif kind == "sinepow":
        q = rng.uniform(0.7, 1.4)
        pts = [(length * i / n, math.sin(math.pi * i / n) ** q) for i in range(n + 1)]
    else:
        raise ValueError(kind)
    top = max(y for _, y in pts)
    pts = [(x, y / top * height) for x, y in pts]
    if skew:
        pts = warp_x(pts, length, skew)
    return pts


def arc_measures(pts):
    x0, x1 = pts[0][0], pts[-1][0]
    i = max(range(len(pts)), key=lambda k: pts[k][1])
    length = abs(x1 - x0)
    alpha = (pts[i][0] - x0) / (x1 - x0) if length > 1e-9 else 0.5
    return {"length": length, "height": pts[i][1], "alpha": alpha}


def make_arc(rng, length, height, alpha_band=None, families=None):
    """An arc from (0,0) to (length, 0) of that height; alpha inside alpha_band if given."""
    for _ in range(60):
        fam = rng.choice(families or ["halves", "halves", "halves", "bezier3", "ellipse_segment",
                                      "sinepow"])
        if fam == "halves":
            if alpha_band:
                alpha = rng.uniform(*alpha_band)
                rk = rng.choice(HALF_KINDS)
                fk = rk if rng.random() < 0.7 else rng.choice(HALF_KINDS)
            else:
                alpha = rng.uniform(0.3, 0.7)
                rk, fk = rng.choice(HALF_KINDS), rng.choice(HALF_KINDS)
            pts = arc_from_halves(rng, length, height, alpha, rk, fk)
            fam = "halves:%s/%s" % (rk, fk)
        else:
            if alpha_band:
                target = rng.uniform(*alpha_band)
                skew = max(-0.9, min(0.9, (target - 0.5) * 4))
            else:
                skew = rng.uniform(-0.6, 0.6)
            pts = whole_arc(rng, fam, length, height, skew)
            fam = "%s(skew %.2f)" % (fam, skew)
        m = arc_measures(pts)
        if alpha_band is None or alpha_band[0] <= m["alpha"] <= alpha_band[1]:
            return pts, fam
    raise RuntimeError("no arc in band")


# ----------------------------------------------------------------------------------- loops
def insert_loops(pts, specs):
    """Insert loops into a dense path.  spec: frac (of arc length), r, aspect, sense (+1 ccw,
    -1 cw), count, drift (fraction of r per loop), grow (radius change over the loop)."""
    pts = resample(pts)
    s = cum_lengths(pts)
    total = s[-1]
    out = []
    shift = 0.0
    idx = 0
    loop_ranges = []
    for sp in sorted(specs, key=lambda q: q["frac"]):
        target = sp["frac"] * total
        while idx < len(pts) and s[idx] < target:
            out.append((pts[idx][0] + shift, pts[idx][1]))
            idx += 1
        i = min(max(idx, 1), len(pts) - 2)
        tx, ty = pts[i + 1][0] - pts[i - 1][0], pts[i + 1][1] - pts[i - 1][1]
        tn = math.hypot(tx, ty)
        tx, ty = tx / tn, ty / tn
        nx, ny = -ty, tx  # left normal
        px, py = pts[i][0] + shift, pts[i][1]
        rt, rn = sp["r"] * sp["aspect"], sp["r"]
        dx_total = sp["drift"] * sp["r"] * sp["count"]
        m = int(sp["count"] * 2 * math.pi * max(rt, rn) / STEP * 1.2) + 16
        start = len(out)
        for k in range(1, m + 1):
            phi = 2 * math.pi * sp["count"] * k / m
            g = 1 + sp["grow"] * math.sin(phi / (2 * sp["count"]))
            u = rt * g * math.sin(phi)
            v = sp["sense"] * rn * g * (1 - math.cos(phi))
            dx = dx_total * k / m
            out.append((px + u * tx + v * nx + dx, py + u * ty + v * ny))
        loop_ranges.append((start, len(out)))
        shift += dx_total
        idx = i + 1
    while idx < len(pts):
        out.append((pts[idx][0] + shift, pts[idx][1]))
        idx += 1
    return out, loop_ranges


# ------------------------------------------------------------------------- gesture drawing
def draw_gesture(rng, kind, direction):
    """Local geometry drawn forward from (0, 0).  Returns dict(points, corners (arc-length
    positions), measures).  Backward gestures are mirrored later, so loop senses are given here
    as they must look after mirroring."""
    mirror = -1 if direction == "backward" else 1
    corners = []
    meas = {}
    if kind in ("walk", "tiptoe", "stomp_walk"):
        band = {"walk": (0.45, 0.55), "tiptoe": (0.10, 0.25), "stomp_walk": (0.75, 0.90)}[kind]
        length = rng.uniform(0.30, 0.85)
        height = rng.uniform(0.08, 0.30)
        pts, fam = make_arc(rng, length, height, band)
        meas = dict(arc_measures(pts), family=fam)
    elif kind in ("stiff_walk", "hop"):
        for _ in range(100):
            height = rng.uniform(0.15, 0.30) if kind == "stiff_walk" else rng.uniform(0.55, 0.95)
            length = rng.uniform(0.25, 0.85) if kind == "stiff_walk" else rng.uniform(0.30, 0.95)
            xa = length * rng.uniform(0.30, 0.70)
            a1 = math.degrees(math.atan2(height, xa))
            a2 = math.degrees(math.atan2(height, length - xa))
            if 40 <= a1 <= 80 and 40 <= a2 <= 80:
                break
        pts = [(0.0, 0.0)]
        bows = (rng.uniform(-0.03, 0.03), rng.uniform(-0.03, 0.03))
        for (p, q), bow in zip((((0.0, 0.0), (xa, height)), ((xa, height), (length, 0.0))), bows):
            seg = math.hypot(q[0] - p[0], q[1] - p[1])
            nx, ny = -(q[1] - p[1]) / seg, (q[0] - p[0]) / seg
            n = 120
            for k in range(1, n + 1):
                f = k / n
                b = bow * seg * math.sin(math.pi * f)
                pts.append((p[0] + (q[0] - p[0]) * f + b * nx, p[1] + (q[1] - p[1]) * f + b * ny))
        corners.append(math.hypot(xa, height))
        meas = {"length": length, "height": height, "corner_alpha": xa / length,
                "side_angles_deg": [round(a1, 1), round(a2, 1)], "bows": [round(b, 3) for b in bows]}
    elif kind in ("stomp_in_place", "tuck_jump"):
        height = rng.uniform(0.15, 0.30) if kind == "stomp_in_place" else rng.uniform(0.60, 1.10)
        lean1 = math.radians(rng.uniform(-12, 12))
        top = (height * math.tan(lean1), height)
        end_x = rng.uniform(-0.06, 0.06)
        if abs(end_x - top[0]) > height * math.tan(math.radians(12)):
            end_x = top[0] + math.copysign(height * math.tan(math.radians(11)), end_x - top[0])
        end_x = max(-0.06, min(0.06, end_x))
        pts = [(top[0] * k / 100, height * k / 100) for k in range(101)]
        pts += [(top[0] + (end_x - top[0]) * k / 100, height * (1 - k / 100)) for k in range(1, 101)]
        corners.append(height)
        meas = {"height": height, "travel": abs(end_x)}
        direction = None
    elif kind in ("shuffle", "slide"):
        length = rng.uniform(0.25, 0.80) if kind == "shuffle" else rng.uniform(1.25, 2.40)
        sag = rng.uniform(-0.008, 0.008)
        wob_a, wob_f = rng.uniform(0, 0.003), rng.uniform(0.5, 3.0)
        ph = rng.uniform(0, 6.3)
        n = max(50, int(length / STEP))
        pts = []
        for k in range(n + 1):
            u = k / n
            pts.append((length * u, 4 * sag * u * (1 - u) + wob_a * math.sin(2 * math.pi * wob_f * u * length + ph)
                        * math.sin(math.pi * u)))
        meas = {"length": length}
    elif kind in ("jump", "leap"):
        r = rng.random()
        if r < 0.15:
            length, height = rng.uniform(1.30, 2.20), rng.uniform(0.15, 0.30)
            pts, fam = make_arc(rng, length, height)
        elif r < 0.40:  # round broad elliptical tops
            length, height = rng.uniform(1.20, 2.20), rng.uniform(0.55, 1.10)
            if rng.random() < 0.5:
                pts = arc_from_halves(rng, length, height, rng.uniform(0.4, 0.6), "ellipse", "ellipse")
                fam = "broad half-ellipse"
            else:
                pts = whole_arc(rng, "ellipse_segment", length, height, rng.uniform(-0.3, 0.3))
                fam = "broad ellipse segment"
        else:
            length, height = rng.uniform(0.50, 2.00), rng.uniform(0.55, 1.30)
            pts, fam = make_arc(rng, length, height)
        meas = dict(arc_measures(pts), family=fam)
    elif kind in ("front_flip", "back_flip", "flip_twist", "moonwalk"):
        for _ in range(200):
            if kind == "moonwalk":
                length, height = rng.uniform(0.35, 0.85), rng.uniform(0.12, 0.20)
            else:
                length, height = rng.uniform(0.60, 2.00), rng.uniform(0.60, 1.40)
            base, fam = make_arc(rng, length, height)
            if kind == "moonwalk":
                count, where = 1, "mid"
                r = rng.uniform(0.035, 0.07)
                senses = [rng.choice((1, -1))]
            else:
                count = 2 if (kind != "flip_twist" and rng.random() < 0.35) else 1
                where = rng.choice(("early", "mid", "late"))
                r = rng.uniform(0.10, 0.50)
                world = -1 if kind == "front_flip" else 1
                senses = [world * mirror] if kind != "flip_twist" else [rng.choice((1, -1))]
            fr = {"early": (0.25, 0.38), "mid": (0.42, 0.58), "late": (0.62, 0.75)}[where]
            f0 = rng.uniform(*fr)
            aspect = rng.uniform(0.65, 1.45) if kind != "moonwalk" else rng.uniform(0.8, 1.25)
            common = dict(r=r, aspect=aspect, drift=rng.uniform(0.0, 0.7), grow=rng.uniform(-0.15, 0.15))
            if kind == "flip_twist":
                specs = [dict(common, frac=f0, sense=senses[0], count=1),
                         dict(common, frac=min(0.95, f0 + 0.02), sense=-senses[0], count=1)]
                layout = "figure of eight"
            elif count == 2 and rng.random() < 0.5:
                f1 = min(0.85, f0 + rng.uniform(0.10, 0.22))
                specs = [dict(common, frac=f0, sense=senses[0], count=1),
                         dict(common, frac=f1, sense=senses[0], count=1)]
                layout = "two places"
            else:
                specs = [dict(common, frac=f0, sense=senses[0], count=count)]
                layout = "coil" if count == 2 else "single"
            pts, ranges = insert_loops(base, specs)
            ok = True
            for (a, b), sp in zip(ranges, specs):
                lo = min(y for _, y in pts[a:b])
                need = 0.10 if kind == "moonwalk" else 0.30
                if lo < need:
                    ok = False
            top = max(y for _, y in pts)
            if kind == "moonwalk" and top > 0.30:
                ok = False
            if ok:
                break
        loops = []
        for (a, b), sp in zip(ranges, specs):
            loops.append({"sense_world": "cw" if sp["sense"] * mirror < 0 else "ccw",
                          "r": round(sp["r"], 3), "aspect": round(sp["aspect"], 2),
                          "turns": sp["count"], "frac": round(sp["frac"], 2)})
        meas = dict(arc_measures(base), family=fam, where=where, layout=layout, loops=loops,
                    top=max(y for _, y in pts))
    elif kind == "butterfly":
        length, height = rng.uniform(0.90, 2.00), rng.uniform(0.55, 1.00)
        flat = rng.uniform(0.42, 0.60) * length
        w1 = (length - flat) * rng.uniform(0.35, 0.65)
        w2 = length - flat - w1
        tilt = math.tan(math.radians(rng.uniform(-1.5, 1.5)))
        rk, fk = rng.choice(HALF_KINDS), rng.choice(HALF_KINDS)
        rise = half_curve(rng, rk)
        fall = half_curve(rng, fk)
        h2 = height + tilt * flat
        pts = [(w1 - w1 * d, height * y) for d, y in reversed(rise)]
        n = int(flat / STEP)
        pts += [(w1 + flat * k / n, height + tilt * flat * k / n) for k in range(1, n)]
        pts += [(w1 + flat + w2 * d, h2 * y) for d, y in fall]
        meas = {"length": length, "height": max(height, h2), "flat_fraction": flat / length,
                "family": "%s/%s" % (rk, fk)}
    elif kind == "front_handspring":
        for _ in range(100):
            length, height = rng.uniform(0.90, 2.00), rng.uniform(0.60, 1.20)
            h2 = height * rng.uniform(0.85, 1.15)
            dip = rng.uniform(0.15, 0.35) * min(height, h2)
            low = min(height, h2) - dip
            if low >= 0.55 * min(height, h2) and low >= 0.35:
                break
        fr = rng.uniform(0.25, 0.40)
        fd = rng.uniform(0.45, 0.55)
        f2 = rng.uniform(0.60, 0.75)
        x1, xd, x2 = fr * length, fd * length, f2 * length
        pointed = rng.random() < 0.4
        if pointed:
            ctl = [(0, 0), (x1, height), (xd, low), (x2, h2), (length, 0)]
            pts = []
            for p, q in zip(ctl, ctl[1:]):
                pts += [(p[0] + (q[0] - p[0]) * k / 80, p[1] + (q[1] - p[1]) * k / 80) for k in range(80)]
            pts.append((length, 0.0))
            pts = resample(pts)
            s = cum_lengths(pts)
            for c in ctl[1:4]:
                i = min(range(len(pts)), key=lambda k: math.hypot(pts[k][0] - c[0], pts[k][1] - c[1]))
                corners.append(s[i])
        else:
            k1, k2, k3, k4 = (rng.choice(HALF_KINDS) for _ in range(4))
            pts = [(x1 - x1 * d, height * y) for d, y in reversed(half_curve(rng, k1))]
            pts += [(x1 + (xd - x1) * d, low + (height - low) * y) for d, y in half_curve(rng, k2)[1:]]
            pts += [(xd + (x2 - xd) * (1 - d), low + (h2 - low) * y)
                    for d, y in reversed(half_curve(rng, k3)[:-1])]
            pts += [(x2 + (length - x2) * d, h2 * y) for d, y in half_curve(rng, k4)[1:]]
        meas = {"length": length, "height": max(height, h2), "dip_low": low, "pointed": pointed}
    else:
        raise ValueError(kind)
    pts = resample(pts)
    return {"points": pts, "corners": corners, "measures": meas, "direction": direction}


# ----------------------------------------------------------------------------------- timing
def timing(rng, pts, corners, tempo, envelope, airborne, hesitate, corner_slow=(3, 8)):
    """Times (from 0) for every dense point: effort weights (two-thirds power law, corner and
    hesitation slowdowns) spread over the envelope profile."""
    n = len(pts)
    s = cum_lengths(pts)
    r0 = rng.uniform(0.15, 0.40)
    k = 3  # about 1 cm each side
    w = [0.0] * n
    bumps = []
    for c in corners:
        bumps.append((c, rng.uniform(0.015, 0.03), rng.uniform(*corner_slow)))
    hes = None
    if hesitate and airborne:
        cand = [i for i in range(n) if pts[i][1] > 0.2]
        if cand:
            i = rng.choice(cand)
            hes = s[i]
            bumps.append((s[i], rng.uniform(0.03, 0.08) / 2, rng.uniform(1.5, 4.0)))
    for i in range(1, n):
        ds = s[i] - s[i - 1]
        a, b = max(0, i - k), min(n - 1, i + k)
        ang = 0.0
        if 0 < i < n - 1 and b - i > 0 and i - a > 0:
            h1 = math.atan2(pts[i][1] - pts[a][1], pts[i][0] - pts[a][0])
            h2 = math.atan2(pts[b][1] - pts[i][1], pts[b][0] - pts[i][0])
            ang = abs((h2 - h1 + math.pi) % (2 * math.pi) - math.pi)
        kappa = ang / max(1e-6, s[b] - s[a])
        g = (1 + kappa * r0) ** (-1 / 3)
        extra = sum(amp * math.exp(-((s[i] - c) / sd) ** 2) for c, sd, amp in bumps)
        w[i] = ds / g * (1 + extra)
    u = [0.0]
    for i in range(1, n):
        u.append(u[-1] + w[i])
    total_u = u[-1] if u[-1] > 0 else 1.0
    # the pen's mean speed is the tempo; corners and hesitations add their own time
    t0 = max(0.1, (s[-1] + sum(amp * sd * math.sqrt(math.pi) for _, sd, amp in bumps)) / tempo)
    # speed envelope: ramps up at the start and down at the end over ramp seconds (a short
    # gesture is one bell); "cursive" keeps some speed at the ends
    v0 = rng.uniform(0.3, 0.6) if envelope == "cursive" else 0.0
    if envelope == "minjerk":
        shape = lambda x: (30 * (x / 2) ** 2 * (1 - x / 2) ** 2) / 1.875  # noqa: E731
    elif envelope == "bell":
        shape = lambda x: math.sin(math.pi * x / 2) ** 2  # noqa: E731
    else:
        shape = lambda x: v0 + (1 - v0) * (3 * x * x - 2 * x ** 3)  # noqa: E731
    mean_ramp = sum(shape((j + 0.5) / 200) for j in range(200)) / 200
    ramp = rng.uniform(0.12, 0.35)
    duration = t0 + 2 * (1 - mean_ramp) * ramp
    if duration < 2 * ramp:
        duration = t0 / mean_ramp
        ramp = duration / 2
    tab_n = 2000
    tab = [0.0]
    for j in range(tab_n):
        t = (j + 0.5) / tab_n * duration
        x = min(t, duration - t) / ramp
        tab.append(tab[-1] + (shape(x) if x < 1 else 1.0))
    tab = [v / tab[-1] for v in tab]
    times = []
    j = 0
    for i in range(n):
        target = u[i] / total_u
        while j < tab_n - 1 and tab[j + 1] < target:
            j += 1
        lo, hi = tab[j], tab[j + 1]
        f = 0.0 if hi <= lo else (target - lo) / (hi - lo)
        times.append(duration * (j + min(1.0, max(0.0, f))) / tab_n)
    return times, hes


# ---------------------------------------------------------------------------- doodle plans
def pick_kind(rng, prev_kind, i, n):
    items = []
    for kind, wgt in KINDS:
        if kind == "stand" and (i == 0 or i == n - 1 or prev_kind == "stand"):
            continue
        if kind == "jumparc" and prev_kind in FEET_APART:
            wgt *= 2
        items.append((kind, wgt))
    total = sum(w for _, w in items)
    r = rng.uniform(0, total)
    for kind, wgt in items:
        r -= wgt
        if r <= 0:
            return kind
    return items[-1][0]


def plan_gestures(rng):
    n = rng.choices([1, 2, 3, 4, 5, 6], weights=[3, 5, 6, 5, 3, 2])[0]
    seq = []
    prev = None  # last motion type (None: the character starts standing, feet together)
    for i in range(n):
        kind = pick_kind(rng, prev, i, n)
        if kind == "jumparc":
            kind = "leap" if prev in FEET_APART else "jump"
        seq.append(kind)
        prev = kind
    return seq


class Pen:
    """The true pen trajectory: strokes of dense (x, y, t)."""

    def __init__(self, x0):
        self.strokes = [[]]
        self.x, self.y, self.t = x0, rng_ground_y(None), 0.0

    def point(self, x, y, t):
        self.strokes[-1].append((x, y, t))
        self.x, self.y, self.t = x, y, t

    def hold(self, rng, duration):
        n = max(2, int(duration / 0.01))
        jx = jy = 0.0
        x, y, t0 = self.x, self.y, self.t
        for k in range(1, n + 1):
            jx = max(-0.0012, min(0.0012, jx + rng.gauss(0, 0.0003)))
            jy = max(-0.0012, min(0.0012, jy + rng.gauss(0, 0.0003)))
            self.strokes[-1].append((x + jx, y + jy, t0 + duration * k / n))
        self.x, self.y, self.t = x, y, t0 + duration

    def lift(self, rng, duration, move=0.0):
        self.t += duration
        self.x += move
        self.strokes.append([])


def rng_ground_y(rng):
    return 0.0 if rng is None else rng.uniform(-0.008, 0.015)


def add_gesture(rng, pen, geo, direction, tempo, env, hesitate):
    pts = geo["points"]
    sign = -1 if direction == "backward" else 1
    times, hes = timing(rng, pts, geo["corners"], tempo, env, max(y for _, y in pts) > 0.2, hesitate)
    y_start, y_end = pen.y, rng_ground_y(rng)
    s = cum_lengths(pts)
    total = s[-1] if s[-1] > 0 else 1.0
    x0, t0 = pen.x, pen.t
    if not pen.strokes[-1]:
        pen.strokes[-1].append((x0, y_start, t0))
    for i in range(1, len(pts)):
        f = s[i] / total
        pen.point(x0 + sign * pts[i][0], pts[i][1] + y_start + (y_end - y_start) * f, t0 + times[i])
    return t0, pen.t, hes


def build_doodle(rng):
    seq = plan_gestures(rng)
    pen = Pen(rng.uniform(-1.0, 1.0))
    tempo = rng.uniform(1.0, 2.6)
    expected = []
    prev = None
    for i, kind in enumerate(seq):
        if kind == "stand":
            dur = rng.uniform(0.75, 1.5)
            lifted = rng.random() < 0.3
            t0 = pen.t
            if lifted:
                pen.lift(rng, dur, rng.uniform(-0.02, 0.02))
            else:
                pen.hold(rng, dur)
            expected.append({"type": "stand", "direction": None, "t0": round(t0, 3),
                             "t1": round(pen.t, 3), "measures": {"seconds": dur, "lifted": lifted}})
            prev = kind
            continue
        if i > 0 and prev != "stand":
            if prev in GROUND and kind in GROUND:
                if rng.random() < 0.5:
                    pen.lift(rng, rng.uniform(0.08, 0.30), rng.uniform(-0.02, 0.02))
                else:
                    pen.hold(rng, rng.uniform(0.30, 0.36))
            elif rng.random() < 0.14:
                pen.lift(rng, rng.uniform(0.08, 0.30), rng.uniform(-0.02, 0.02))
            elif rng.random() < 0.12:
                pen.hold(rng, rng.uniform(0.05, 0.30))
        direction = "forward"
        if kind in HAS_BACKWARD and rng.random() < 0.28:
            direction = "backward"
        geo = draw_gesture(rng, kind, direction)
        env = rng.choice(["minjerk", "bell", "cursive", "cursive"])
        # isochrony: bigger figures are drawn faster
        size = path_length(geo["points"])
        g_tempo = tempo * rng.uniform(0.8, 1.25) * min(2.5, max(0.7, size ** 0.35))
        t0, t1, hes = add_gesture(rng, pen, geo, direction, g_tempo, env, rng.random() < 0.25)
        meas = {k: (round(v, 3) if isinstance(v, float) else v) for k, v in geo["measures"].items()}
        meas["envelope"] = env
        if hes is not None:
            meas["hesitation_at_m"] = round(hes, 3)
        expected.append({"type": kind, "direction": None if kind in NO_DIRECTION else direction,
                         "t0": round(t0, 3), "t1": round(t1, 3), "measures": meas})
        prev = kind
    return pen, expected


# -------------------------------------------------------------------------------- scribbles
def polyline_dense(ctl):
    pts = []
    for p, q in zip(ctl, ctl[1:]):
        pts += [(p[0] + (q[0] - p[0]) * k / 40, p[1] + (q[1] - p[1]) * k / 40) for k in range(40)]
    pts.append(ctl[-1])
    return resample(pts)


def corner_positions(pts, ctl):
    s = cum_lengths(pts)
    out = []
    j = 0
    for c in ctl[1:-1]:
        best = min(range(j, len(pts)), key=lambda k: (pts[k][0] - c[0]) ** 2 + (pts[k][1] - c[1]) ** 2)
        out.append(s[best])
        j = best
    return out


def build_scribble(rng):
    family = rng.choice(["zigzag", "tangle", "hatching", "star"])
    grounded = rng.random() < 0.5
    x0 = rng.uniform(-1.0, 1.0)
    lo = 0.30 if grounded else 0.35
    ctl = []
    if family == "zigzag":
        nc = rng.randint(5, 14) if grounded else rng.randint(4, 14)
        y = rng.uniform(0.45, 1.0)
        x = x0
        ctl = [(x, 0.0)] if grounded else [(x, rng.uniform(lo + 0.05, 1.2))]
        up = True
        heading = rng.choice((1, -1))
        for _ in range(nc):
            dy = rng.uniform(0.10, 0.50)
            x += heading * rng.uniform(0.02, 0.25)
            if rng.random() < 0.15:
                heading = -heading
            y = ctl[-1][1] + (dy if up else -dy)
            y = max(lo, min(1.5, y))
            if abs(y - ctl[-1][1]) < 0.08:
                y = ctl[-1][1] + (0.12 if up else -0.12)
                if y < lo:
                    y = lo + 0.12
            ctl.append((x, y))
            up = not up
        ctl.append((x + heading * rng.uniform(0.05, 0.25), 0.0 if grounded else max(lo, ctl[-1][1] + rng.uniform(-0.3, 0.3))))
    elif family == "tangle":
        nseg = rng.randint(5, 12)
        cx, cy = x0, rng.uniform(0.55, 1.0)
        head = rng.uniform(0, 2 * math.pi)
        ctl = [(cx, 0.0)] if grounded else [(cx, cy)]
        p = (cx + rng.uniform(-0.1, 0.1), cy)
        ctl.append(p)
        for _ in range(nseg):
            head += rng.choice((1, -1)) * math.radians(rng.uniform(100, 165))
            seg = rng.uniform(0.06, 0.30)
            q = (p[0] + seg * math.cos(head), p[1] + seg * math.sin(head))
            if q[1] < lo or q[1] > 1.5 or abs(q[0] - cx) > 0.5:
                head += math.pi
                q = (p[0] + seg * math.cos(head), p[1] + seg * math.sin(head))
                q = (max(cx - 0.5, min(cx + 0.5, q[0])), max(lo, min(1.5, q[1])))
            ctl.append(q)
            p = q
        if grounded:
            ctl.append((p[0] + rng.uniform(-0.2, 0.2), 0.0))
    elif family == "hatching":
        nst = rng.randint(6, 16)
        ln = rng.uniform(0.15, 0.50)
        gap = rng.uniform(0.015, 0.05)
        ang = rng.uniform(0, math.pi)
        ux, uy = math.cos(ang), math.sin(ang)
        vx, vy = -uy, ux
        cx, cy = x0, rng.uniform(lo + 0.35, 1.1)
        pts_h = []
        for k in range(nst):
            a = -ln / 2 if k % 2 == 0 else ln / 2
            b = -a
            off = (k - nst / 2) * gap
            pts_h.append((cx + a * ux + off * vx, cy + a * uy + off * vy))
            pts_h.append((cx + b * ux + off * vx, cy + b * uy + off * vy))
        # keep it in the air
        miny = min(p[1] for p in pts_h)
        if miny < lo:
            pts_h = [(x, y + lo - miny + 0.02) for x, y in pts_h]
        ctl = ([(pts_h[0][0] - 0.1, 0.0)] if grounded else []) + pts_h + \
              ([(pts_h[-1][0] + 0.1, 0.0)] if grounded else [])
    else:  # star
        pts_n, step = rng.choice([(5, 2), (7, 3)])
        r = rng.uniform(0.20, 0.60)
        standing = grounded and pts_n == 5 and rng.random() < 0.5
        if standing:  # a point down, standing on the ground; its neighbours 0.69 r >= 0.31 m up
            r = rng.uniform(0.45, 0.65)
            rot, cx, cy = -math.pi / 2, x0, r
        else:
            rot = rng.uniform(0, 2 * math.pi)
            cx, cy = x0, rng.uniform(lo + r, lo + r + 0.5)
        for k in range(pts_n + 1):
            a = rot + 2 * math.pi * step * k / pts_n
            ctl.append((cx + r * math.cos(a), cy + r * math.sin(a)))
        if standing:
            ctl[0] = (ctl[0][0], 0.0)
            ctl[-1] = (ctl[-1][0], 0.0)
        elif grounded:  # from the ground up to the star and back down
            ctl = [(ctl[0][0] + rng.uniform(-0.15, 0.15), 0.0)] + ctl + \
                  [(ctl[-1][0] + rng.uniform(-0.15, 0.15), 0.0)]
    pts = polyline_dense(ctl)
    corners = corner_positions(pts, ctl)
    pen = Pen(pts[0][0])
    pen.y = pts[0][1]
    geo = {"points": [(x - pts[0][0], y) for x, y in pts], "corners": corners}
    # a scribble is dashed off: fast, slowing less at its many corners than a gesture's
    times, _ = timing(rng, geo["points"], corners, rng.uniform(1.5, 3.5),
                      rng.choice(["minjerk", "bell", "cursive"]), True, False, corner_slow=(0.5, 2.5))
    pen.strokes[-1].append((pts[0][0], pts[0][1], 0.0))
    for i in range(1, len(pts)):
        pen.point(pts[i][0], pts[i][1], times[i])
    info = {"family": family, "grounded": grounded, "corners": len(ctl) - 2}
    return pen, info


# ------------------------------------------------------------------------------- sampling
def sample(rng, pen, profile):
    """The true pen path as an input device reports it."""
    rate = {"tablet": 200, "touch": 120, "shaky": 150}.get(profile, 60)
    quantum = {"mouse-2mm": 0.002, "mouse-5mm": 0.005, "mouse-9mm": 0.009}.get(profile)
    noise = {"tablet": rng.uniform(0.0002, 0.0004), "touch": rng.uniform(0.001, 0.002),
             "shaky": 0.0003}.get(profile, 0.0003)
    info = {"profile": profile, "rate_hz": rate, "noise_m": round(noise, 5)}
    trem = None
    if profile == "shaky":
        amp = rng.uniform(0.003, 0.008)
        f = rng.uniform(4, 9)
        trem = (amp, f, rng.uniform(0, 6.3), rng.uniform(0, 6.3), rng.uniform(0, 6.3))
        drift = [(rng.uniform(0.05, 0.3), rng.uniform(0, 6.3), rng.uniform(0.005, 0.02) / 2) for _ in range(2)]
        info.update(tremor_m=round(amp, 4), tremor_hz=round(f, 2),
                    drift_m=round(sum(d[2] for d in drift), 4))
    on_move = quantum is not None and rng.random() < 0.5
    if quantum:
        grid = (rng.uniform(0, quantum), rng.uniform(0, quantum))
        info.update(quantum_m=quantum, events="on-move" if on_move else "polled")
    jitter = 0.0025 if profile == "touch" else (0.001 if quantum else 0.0)
    drop = 0.03 if profile == "touch" else 0.0
    nx = ny = 0.0
    strokes = []
    for stroke in pen.strokes:
        if len(stroke) < 2:
            continue
        ts = [p[2] for p in stroke]
        ta, tb = ts[0], ts[-1]
        times = []
        t = ta
        while t < tb:
            tt = t + (rng.gauss(0, jitter) if jitter else 0.0)
            if times or tt >= ta:
                times.append(min(tb, max(ta, tt)))
            t += 1.0 / rate
        times = [tt for k, tt in enumerate(times) if k == 0 or rng.random() >= drop]
        times.append(tb)
        times.sort()
        out = []
        j = 0
        for tt in times:
            while j < len(ts) - 2 and ts[j + 1] < tt:
                j += 1
            a, b = stroke[j], stroke[j + 1]
            f = 0.0 if b[2] <= a[2] else min(1.0, max(0.0, (tt - a[2]) / (b[2] - a[2])))
            x, y = a[0] + (b[0] - a[0]) * f, a[1] + (b[1] - a[1]) * f
            if profile == "touch":
                nx = 0.6 * nx + 0.8 * rng.gauss(0, noise)
                ny = 0.6 * ny + 0.8 * rng.gauss(0, noise)
                x, y = x + nx, y + ny
            else:
                x, y = x + rng.gauss(0, noise), y + rng.gauss(0, noise)
            if trem:
                amp, f0, p1, p2, p3 = trem
                fm = f0 + 0.6 * math.sin(0.7 * tt + p3)
                ph = 2 * math.pi * fm * tt
                x += amp * math.sin(ph + p1) + 0.3 * amp * math.sin(2.1 * ph + p2)
                y += amp * math.sin(ph + p2) + 0.3 * amp * math.sin(1.7 * ph + p1)
                for fr, phd, a_d in drift:
                    x += a_d * math.sin(2 * math.pi * fr * tt + phd)
                    y += a_d * math.sin(2 * math.pi * fr * tt + phd + 1.3)
            if quantum:
                x = grid[0] + round((x - grid[0]) / quantum) * quantum
                y = grid[1] + round((y - grid[1]) / quantum) * quantum
            out.append([round(x, 5), round(y, 5), round(tt, 4)])
        if on_move:
            kept = [out[0]]
            for k, p in enumerate(out[1:], 1):
                if p[:2] != kept[-1][:2] or k == len(out) - 1:
                    kept.append(p)
            out = kept
        # t never goes backwards across the whole sketch
        if strokes:
            last = strokes[-1][-1][2]
            for p in out:
                p[2] = max(p[2], last)
        for k in range(1, len(out)):
            out[k][2] = max(out[k][2], out[k - 1][2])
        strokes.append(out)
    return strokes, info


def sketch_json(strokes):
    return {"format": "motion-doodle", "version": 1, "vocabulary": "human",
            "character": {"preset": "human"}, "motion": strokes}


# -------------------------------------------------------------------------------- scoring
def label(m):
    return m["type"] if m.get("direction") is None else "%s/%s" % (m["type"], m["direction"])


def score(expected, got):
    """(right, alignment length, confusions [(expected label, got label)])."""
    et = [m["type"] for m in expected]
    gt = [m["type"] for m in got]
    right, length, conf = 0, 0, []
    sm = difflib.SequenceMatcher(None, et, gt, autojunk=False)
    for op, i1, i2, j1, j2 in sm.get_opcodes():
        length += max(i2 - i1, j2 - j1)
        if op == "equal":
            for e, g in zip(expected[i1:i2], got[j1:j2]):
                if e["direction"] is None or e["direction"] == g.get("direction"):
                    right += 1
                else:
                    conf.append((label(e), label(g)))
            continue
        es, gs = expected[i1:i2], got[j1:j2]
        for k in range(max(len(es), len(gs))):
            conf.append((label(es[k]) if k < len(es) else "(extra)",
                         label(gs[k]) if k < len(gs) else "(missing)"))
    return right, length, conf


def percentile(vals, q):
    if not vals:
        return float("nan")
    v = sorted(vals)
    k = (len(v) - 1) * q
    lo = int(math.floor(k))
    hi = min(lo + 1, len(v) - 1)
    return v[lo] + (v[hi] - v[lo]) * (k - lo)


# ------------------------------------------------------------------------------ png plots
def write_png(path, width, height, pixels):
    raw = b"".join(b"\x00" + bytes(pixels[y * width * 3:(y + 1) * width * 3]) for y in range(height))

    def chunk(tag, data):
        c = struct.pack(">I", len(data)) + tag + data
        return c + struct.pack(">I", zlib.crc32(tag + data) & 0xFFFFFFFF)

    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n")
        f.write(chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)))
        f.write(chunk(b"IDAT", zlib.compress(raw, 6)))
        f.write(chunk(b"IEND", b""))


PALETTE = [(220, 40, 40), (30, 120, 220), (30, 160, 60), (200, 120, 0), (150, 50, 190),
           (0, 160, 160), (200, 60, 140), (110, 110, 0)]


def plot(path, strokes, got_motions, width=1000):
    pts = [p for s in strokes for p in s]
    if not pts:
        return
    x0 = min(p[0] for p in pts) - 0.1
    x1 = max(p[0] for p in pts) + 0.1
    y0 = min(min(p[1] for p in pts), 0.0) - 0.1
    y1 = max(max(p[1] for p in pts), H_WALK) + 0.1
    scale = min(width / (x1 - x0), 700 / (y1 - y0))
    w, h = int((x1 - x0) * scale) + 1, int((y1 - y0) * scale) + 1
    px = bytearray([255] * (w * h * 3))

    def put(x, y, c):
        if 0 <= x < w and 0 <= y < h:
            o = (y * w + x) * 3
            px[o:o + 3] = bytes(c)

    def to(p):
        return int((p[0] - x0) * scale), int((y1 - p[1]) * scale)

    for X in range(w):
        put(X, to((0, 0))[1], (0, 0, 0))
        if (X // 6) % 2 == 0:
            put(X, to((0, H_WALK))[1], (150, 150, 150))
    m = math.floor(x0)
    while m <= x1:
        X, Y = to((m, 0))
        for d in range(-6, 7):
            put(X, Y + d, (0, 0, 0))
        m += 1

    def colour(t):
        for k, mo in enumerate(got_motions):
            if mo.get("t0", 1e9) <= t <= mo.get("t1", -1e9):
                return PALETTE[k % len(PALETTE)]
        return (170, 170, 170)

    for s in strokes:
        for a, b in zip(s, s[1:]):
            c = colour((a[2] + b[2]) / 2)
            (ax, ay), (bx, by) = to(a), to(b)
            n = max(abs(bx - ax), abs(by - ay), 1)
            for k in range(n + 1):
                X = ax + (bx - ax) * k // n
                Y = ay + (by - ay) * k // n
                put(X, Y, c)
                put(X + 1, Y, c)
                put(X, Y + 1, c)
        for p in s:
            X, Y = to(p)
            put(X, Y, (0, 0, 0))
        if s:
            X, Y = to(s[0])
            for d in range(-3, 4):
                put(X + d, Y, (0, 0, 0))
                put(X, Y + d, (0, 0, 0))
    write_png(path, w, h, px)


# ----------------------------------------------------------------------------------- main
def recognize(doodle, path, timeout):
    try:
        r = subprocess.run([doodle, "recognize", "--json", path], capture_output=True, text=True,
                           timeout=timeout)
    except subprocess.TimeoutExpired:
        return None, "timeout after %ss" % timeout
    if r.returncode != 0:
        return None, "exit %d: %s" % (r.returncode, r.stderr.strip()[:300])
    try:
        return json.loads(r.stdout), None
    except ValueError as e:
        return None, "bad json: %s" % e


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--n", type=int, default=300)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--doodle", default=os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(
        os.path.abspath(__file__)))), "build", "bin", "doodle"))
    ap.add_argument("--profile", default=None,
                    choices=PROFILES + ["mouse"])
    ap.add_argument("--scribbles", type=int, default=None, help="default n/5")
    ap.add_argument("--write", default=None)
    ap.add_argument("--save-failures", default=None)
    ap.add_argument("--timeout", type=float, default=60)
    ap.add_argument("--min-correct", type=float, default=0.0, metavar="PCT",
                    help="exit 1 when fewer motions than this percentage come out right, over all profiles (a ctest floor)")
    ap.add_argument("--min-doodles", type=float, default=0.0, metavar="PCT",
                    help="exit 1 when fewer doodles than this percentage come out entirely right")
    ap.add_argument("--max-scribbles-named", type=int, default=None, metavar="N",
                    help="exit 1 when more scribbles than this are named as motions")
    args = ap.parse_args()
    profiles = PROFILES if args.profile is None else (
        [p for p in PROFILES if p.startswith("mouse")] if args.profile == "mouse" else [args.profile])
    n_scrib = args.n // 5 if args.scribbles is None else args.scribbles
    for d in (args.write, args.save_failures):
        if d:
            os.makedirs(d, exist_ok=True)
    tmp = tempfile.mkdtemp(prefix="doodle_corpus_b_")

    stats = {p: collections.Counter() for p in profiles}
    conf = {p: collections.Counter() for p in profiles}
    scrib_named = {p: collections.Counter() for p in profiles}
    delays = {p: [] for p in profiles}
    errors = []

    jobs = [("d", i) for i in range(args.n)] + [("s", i) for i in range(n_scrib)]
    for kind, i in jobs:
        profile = profiles[i % len(profiles)]
        rng = random.Random("corpus-b/%d/%s/%d" % (args.seed, kind, i))
        if kind == "d":
            pen, expected = build_doodle(rng)
            extra = {}
        else:
            pen, extra = build_scribble(rng)
            expected = []
        strokes, dev = sample(rng, pen, profile)
        name = "s%d_%s%04d_%s" % (args.seed, "doodle" if kind == "d" else "scribble", i, profile)
        sk = sketch_json(strokes)
        path = os.path.join(tmp, name + ".json")
        with open(path, "w") as f:
            json.dump(sk, f, separators=(",", ":"))
        exp_doc = {"name": name, "kind": "doodle" if kind == "d" else "scribble", "device": dev,
                   "expected": [{"type": m["type"], "direction": m["direction"]} for m in expected],
                   "drawn": expected, "scribble": extra or None}
        if args.write:
            with open(os.path.join(args.write, name + ".json"), "w") as f:
                json.dump(sk, f, separators=(",", ":"))
            with open(os.path.join(args.write, name + ".expected.json"), "w") as f:
                json.dump(exp_doc, f, indent=1)
        out, err = recognize(args.doodle, path, args.timeout)
        os.unlink(path)
        st = stats[profile]
        failed = False
        got = []
        if err:
            errors.append((name, err))
            failed = True
        else:
            got = out.get("motions", [])
            for m in got:
                if "committed_at" in m and "t1" in m:
                    delays[profile].append(m["committed_at"] - m["t1"])
        if kind == "d":
            st["doodles"] += 1
            st["expected"] += len(expected)
            if err:
                st["length"] += len(expected)
                for m in expected:
                    conf[profile][(label(m), "(error)")] += 1
            else:
                right, length, cf = score(expected, got)
                st["right"] += right
                st["length"] += length
                for c in cf:
                    conf[profile][c] += 1
                if right == len(expected) == len(got):
                    st["doodles_right"] += 1
                else:
                    failed = True
        else:
            st["scribbles"] += 1
            named = [m for m in got if m["type"] not in ("unknown", "stand")]
            if named:
                st["scribbles_named"] += 1
                failed = True
                for m in named:
                    scrib_named[profile][m["type"]] += 1
        if failed and args.save_failures:
            base = os.path.join(args.save_failures, name)
            with open(base + ".json", "w") as f:
                json.dump(sk, f, separators=(",", ":"))
            with open(base + ".expected.json", "w") as f:
                json.dump(exp_doc, f, indent=1)
            with open(base + ".got.json", "w") as f:
                json.dump(out if out is not None else {"error": err}, f, indent=1)
            try:
                plot(base + ".png", strokes, got)
            except Exception as e:  # a picture is a courtesy, never a reason to stop
                print("plot %s: %s" % (name, e), file=sys.stderr)
    try:
        os.rmdir(tmp)
    except OSError:
        pass

    # ------------------------------------------------------------------ report
    print("doodle corpus B: seed %d, %d doodles, %d scribbles, %s" % (args.seed, args.n, n_scrib, args.doodle))
    hdr = "%-10s %7s %8s %9s %9s %12s   %s" % ("profile", "doodles", "motions", "right%", "doodles%",
                                            "scrib-named", "delay s (median / p90 / max)")
    print(hdr)
    tot = collections.Counter()
    all_delays = []
    rows = list(profiles) + ["all"]
    for p in rows:
        if p == "all":
            st = tot
            dl = all_delays
        else:
            st = stats[p]
            dl = delays[p]
            tot.update(st)
            all_delays.extend(dl)
        mr = 100.0 * st["right"] / st["length"] if st["length"] else float("nan")
        dr = 100.0 * st["doodles_right"] / st["doodles"] if st["doodles"] else float("nan")
        print("%-10s %7d %8d %8.1f%% %8.1f%% %6d/%-5d   %s" % (
            p, st["doodles"], st["expected"], mr, dr, st["scribbles_named"], st["scribbles"],
            "%.3f / %.3f / %.3f" % (statistics.median(dl), percentile(dl, 0.9), max(dl)) if dl else "-"))
    total_conf = collections.Counter()
    total_scrib = collections.Counter()
    for p in profiles:
        total_conf.update(conf[p])
        total_scrib.update(scrib_named[p])
    for p in rows:
        c = total_conf if p == "all" else conf[p]
        print("\nconfusions, %s (expected -> got, top 15; (extra): reported, not drawn):" % p)
        for (e, g), k in c.most_common(15):
            print("  %4d  %-28s -> %s" % (k, e, g))
        sc = total_scrib if p == "all" else scrib_named[p]
        if sc:
            print("  scribbles named as: " + ", ".join("%s %d" % kv for kv in sc.most_common()))
    if errors:
        print("\nerrors (%d):" % len(errors))
        for name, e in errors[:20]:
            print("  %s: %s" % (name, e))
    # The floors: what this corpus held when they were set, which may only rise.
    motions_right = 100.0 * tot["right"] / tot["length"] if tot["length"] else 0.0
    doodles_right = 100.0 * tot["doodles_right"] / tot["doodles"] if tot["doodles"] else 0.0
    below = []
    if motions_right < args.min_correct:
        below.append("motions right %.1f%% < floor %.1f%%" % (motions_right, args.min_correct))
    if doodles_right < args.min_doodles:
        below.append("doodles entirely right %.1f%% < floor %.1f%%" % (doodles_right, args.min_doodles))
    if args.max_scribbles_named is not None and tot["scribbles_named"] > args.max_scribbles_named:
        below.append("scribbles named %d > most %d" % (tot["scribbles_named"], args.max_scribbles_named))
    floors_set = args.min_correct > 0 or args.min_doodles > 0 or args.max_scribbles_named is not None
    if errors and floors_set:
        below.append("%d doodles gave no answer" % len(errors))
    for line in below:
        print("FLOOR: " + line, file=sys.stderr)
    return 1 if below else 0


if __name__ == "__main__":
    sys.exit(main())
