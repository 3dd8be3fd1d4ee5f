#!/usr/bin/env python3
"""Outside test corpus D for `doodle recognize --json` (independent generator).

Written only from /work/shared/CONTRACT.md, the paper (Thorne, Burke, van de Panne 2004) and the
user-facing docs (docs/vocabulary.md); it shares no code or data with the project's own generators.

    python3 tests/outside/doodle_corpus_d.py --seed 1 --n 120 --doodle build/bin/doodle \
        [--jobs 1] [--save-failures /tmp/corpus_d_fail_1] [--profile shaky] [--scribbles 40]

Each doodle is 3-8 of the core gestures of CONTRACT.md drawn as one cursive doodle (with some pen
lifts), sampled through one input-device model, written as a sketch file (preset human), read by
`doodle recognize --json`, and the motion list compared with the intended one (type, direction,
and for flips the number of rotations).  A scribble set (zigzags, tangles, hatching, one-stroke
stars, all in the air) must come out `unknown`.

Thresholds used (CONTRACT.md defaults for the preset human) and the margins kept from them, so
that every drawing is unambiguous by the rules (margins are on the noise-free drawing; device
noise is a few mm):
  h_walk 0.40 m      steps' apex 0.10..0.30 m (>= 0.10 under); jump arcs 0.62..1.40 m (>= 0.22 over)
  d_maxstep 1.00 m   steps 0.30..0.85 m (>= 0.15 under); shuffles 0.25..0.80 m;
                     slides 1.30..2.40 m and long low jumps 1.30..2.00 m (>= 0.30 over)
  alpha 0.35 / 0.65  the highest point of a tiptoe lies at alpha 0.08..0.25, a walk's 0.43..0.57, a
                     stomp's 0.75..0.92 (>= 0.08 from a threshold), and the whole apex plateau (the
                     points within 1.5 % of the apex height) at 0.05..0.28, 0.40..0.60, 0.72..0.95
                     (>= 0.05 from a threshold); no arc end runs level along the ground (within
                     2.5 cm of it for more than 8 cm)
  stand 0.5 s        stands are held or lifted 0.75..1.40 s (>= 0.25 over); any other pause or pen
                     lift is 0.05..0.25 s (>= 0.25 under); hesitations never stop the pen (it moves
                     at 0.2 m/s or faster) and none falls on a shuffle or slide (a pause ends a
                     shuffle by the contract, so a hesitating slide would be two strokes)
  round vs corner    an arc (step, jump, flip) turns at most half of its turning (start tangent to
                     end tangent) within 3 cm of path either side of its apex, and each side at
                     most 5/8 of its own turning (apex to its end) within 3 cm, so that no round
                     top is a rounded corner (a narrow bell, a tall thin parabola are left out);
                     a stiff walk's two sides are straight (bow <= 1 %, 30..65 degrees) and meet
                     at a corner, rounded over at most 8 mm of path
  round vs flat      no arc stays within 5 % of its apex height over more than 30 % of its length
                     (docs/vocabulary.md: a butterfly's flat top covers 40 % or more)
  step_min_height    (0.03 m, docs/vocabulary.md) steps rise >= 0.10 m; shuffles/slides stay within
                     +-6 mm of the drawn ground line
  in_place_max       (0.15 m, docs/vocabulary.md) stomps in place travel <= 0.05 m (no overshoot)
  ground             the drawn ground line is y = 0 tilted <= 0.3 deg and kept within +-2.5 cm
                     (ground_tolerance 0.08 m); landing overshoots dip 0.5..2 cm below it
  loops              flips' loops at the top of an arc over the jump line (attached at 0.33..0.67 of
                     its length and 0.75 of its height or more), semi-axes 0.06..0.24 m, aspect
                     0.65..1.5; several loops follow each other like a coil, each advancing >= 0.8
                     of its half-width;
                     a loop hanging under the arc keeps its bottom above max(0.30 m, 0.6 * apex)
                     (low_dip_fraction 0.5 of the arc and of h_walk); the loop's sense is checked
                     by its signed area (clockwise = front_flip), one loop per rotation
  jump vs leap       a jump arc right after walk/tiptoe/stomp_walk/leap is a leap (same direction
                     as that step); after nothing, stand, jump, flip, shuffle or slide a jump; never
                     drawn right after stiff_walk or stomp_in_place (not named by the contract)
  shuffle/slide      never two ground strokes in a row (they would be one stroke along the ground)
  reversals          where the next gesture travels the other way the pen is lifted (0.05..0.25 s):
                     drawn on, the two gestures would close a loop with its bottom on the ground
Scribbles stay >= 0.35 m above the ground (a gesture must start and end near the ground) and have
>= 5 corners turning >= 100 degrees between straight sides.
"""

import argparse
import json
import math
import os
import random
import struct
import subprocess
import sys
import time
import zlib
from concurrent.futures import ThreadPoolExecutor

H_WALK = 0.40
D_MAXSTEP = 1.00

WALK_H = (0.10, 0.30)
JUMP_H = (0.62, 1.30)
FLIP_H = (0.80, 1.40)
STEP_L = (0.30, 0.85)
SHUFFLE_L = (0.25, 0.80)
SLIDE_L = (1.30, 2.40)
LONGJUMP_L = (1.30, 2.00)
ALPHA = {"walk": (0.43, 0.57), "tiptoe": (0.08, 0.25), "stomp_walk": (0.75, 0.92)}
PLATEAU_BAND = {"walk": (0.40, 0.60), "tiptoe": (0.05, 0.28), "stomp_walk": (0.72, 0.95)}
STAND_T = (0.75, 1.40)
SHORT_GAP = (0.05, 0.25)
PLATEAU = 0.985
MAX_FLAT_TOP = 0.30    # round tops: within 5 % of the apex height over at most 30 % of the length
MAX_TOP_CONCENTRATION = 0.5   # round arcs: at most half their turning within 3 cm of the apex
MIN_SPEED = 0.2     # m/s: a hesitation never becomes a pause (pause_radius 0.015 m in pause_min_time
                    # 0.12 s, docs/vocabulary.md): 0.2 m/s moves 24 mm in 0.12 s

PROFILES = ["tablet", "mouse3", "mouse6", "mouse10", "shaky", "touch"]
MOUSE_PIXEL = {"mouse3": 0.003, "mouse6": 0.006, "mouse10": 0.010}
STEPS = ("walk", "tiptoe", "stomp_walk")
NO_DIR = ("stand", "stomp_in_place")


# ----------------------------------------------------------------------------- arc shapes
def sym_shape(rng):
    """A symmetric bump g(u), u in [0,1], g(0)=g(1)=0, max 1 at u=0.5. Returns (name, list of (u, g))."""
    fam = rng.choice(["parabola", "superellipse", "ellipse_seg", "sine", "bell"])
    n = 240
    pts = []
    if fam == "ellipse_seg":
        c = rng.uniform(0.0, 0.7)           # centre below the ground, in units of the semi-axis
        th0 = math.asin(c)
        for i in range(n + 1):
            th = math.pi - th0 - (math.pi - 2 * th0) * i / n
            x = math.cos(th) / math.cos(th0) if th0 < 1.5 else math.cos(th)
            pts.append(((x + 1) / 2, (math.sin(th) - c) / (1 - c)))
        return fam + "(c=%.2f)" % c, pts
    p = rng.uniform(1.6, 2.6)
    q = rng.uniform(0.5, 1.0)
    w = rng.uniform(0.28, 0.55)
    e0 = math.exp(-(0.5 / w) ** 2)
    for i in range(n + 1):
        u = i / n
        d = abs(2 * u - 1)
        if fam == "parabola":
            g = 1 - d * d
        elif fam == "superellipse":
            g = max(0.0, 1 - d ** p) ** q
        elif fam == "sine":
            g = math.sin(math.pi * u)
        else:
            g = (math.exp(-((u - 0.5) / w) ** 2) - e0) / (1 - e0)
        pts.append((u, max(0.0, g)))
    if fam == "superellipse":
        fam += "(p=%.2f,q=%.2f)" % (p, q)
    elif fam == "bell":
        fam += "(w=%.2f)" % w
    return fam, pts


def skew(rng, pts, alpha):
    """Move the apex of a symmetric bump to x-fraction alpha by a monotone warp of x."""
    pts = [(min(1.0, max(0.0, u)), g) for u, g in pts]
    if abs(alpha - 0.5) < 1e-6:
        return "none", pts
    if rng.random() < 0.5:
        # x = u^k squeezes the start (steep rise) for an early apex; mirrored for a late one, so
        # that the long side is the gentle one and never a level run along the ground
        if alpha < 0.5:
            k = math.log(alpha) / math.log(0.5)
            return "power", [(u ** k, g) for u, g in pts]
        k = math.log(1 - alpha) / math.log(0.5)
        return "power", [(1 - (1 - u) ** k, g) for u, g in pts]
    return "piecewise", [((u / 0.5) * alpha if u <= 0.5 else alpha + (u - 0.5) / 0.5 * (1 - alpha), g)
                         for u, g in pts]


def bezier_shape(rng):
    a = rng.uniform(-0.05, 0.7)
    c = rng.uniform(0.3, 1.05)
    b = rng.uniform(0.4, 1.8)
    d = rng.uniform(0.4, 1.8)
    n = 240
    pts = []
    for i in range(n + 1):
        s = i / n
        m = 1 - s
        x = 3 * m * m * s * a + 3 * m * s * s * c + s ** 3
        y = 3 * m * m * s * b + 3 * m * s * s * d
        pts.append((x, y))
    top = max(y for _, y in pts)
    return "bezier(%.2f,%.2f,%.2f,%.2f)" % (a, b, c, d), [(x, y / top) for x, y in pts]


def plateau(pts):
    xs = [x for x, g in pts if g >= PLATEAU]
    return min(xs), max(xs)


def monotone(pts):
    return all(pts[i + 1][0] >= pts[i][0] - 1e-9 for i in range(len(pts) - 1))


def hugs_ground(pts, L, H):
    """True where an end of the arc runs level along the ground: within 2.5 cm of it for more than
    8 cm (the tokenizer cuts level runs along the ground of ground_run_length 0.15 m, below
    ground_band 0.06 m, level within ground_flatness 0.02 m, into shuffles)."""
    low = [x * L for x, g in pts if g * H < 0.025]
    first = [x for x in low if x < 0.5 * L]
    last = [x for x in low if x >= 0.5 * L]
    return (max(first) if first else 0) > 0.08 or (L - min(last) if last else 0) > 0.08


def top_concentration(pts, L, H, reach=0.03):
    """How much of an arc's turning (start tangent to end tangent) happens within `reach` of arc
    length either side of its highest point: a corner puts all of it there, a round top little."""
    q = [(x * L, g * H) for x, g in pts]
    q = [p for i, p in enumerate(q) if i == 0 or math.dist(p, q[i - 1]) > 1e-6]
    ang = [math.atan2(q[i + 1][1] - q[i][1], q[i + 1][0] - q[i][0]) for i in range(len(q) - 1)]
    s = [0.0]
    for i in range(1, len(q)):
        s.append(s[-1] + math.dist(q[i - 1], q[i]))
    top = max(range(len(q) - 1), key=lambda i: q[i][1])
    lo = max(i for i in range(len(ang)) if s[i] <= max(0.0, s[top] - reach))
    hi = min([i for i in range(len(ang)) if s[i] >= s[top] + reach] or [len(ang) - 1])
    total = abs(ang[-1] - ang[0])
    whole = abs(ang[hi] - ang[lo]) / total if total > 1e-9 else 1.0
    # each side on its own (from the apex, where the tangent is level, to its end): a steep rise
    # that bends into the fall within a few mm is a corner even where the fall is long and round
    ta = ang[min(top, len(ang) - 1)]
    rise = abs(ta - ang[0])
    fall = abs(ang[-1] - ta)
    r_side = abs(ta - ang[lo]) / rise if rise > 1e-9 else 0.0
    f_side = abs(ang[hi] - ta) / fall if fall > 1e-9 else 0.0
    return max(whole, 0.8 * r_side, 0.8 * f_side)


def arc_shape(rng, band, L=1.0, H=1.0, pband=None):
    """A unit arc (x 0..1, y 0..1) whose whole apex plateau lies in the alpha band and whose ends
    leave the ground (for an arc L long and H high)."""
    pband = pband or band
    for _ in range(400):
        if rng.random() < 0.3:
            name, pts = bezier_shape(rng)
            if not monotone(pts):
                continue
        else:
            name, pts = sym_shape(rng)
            alpha = rng.uniform(*band)
            wname, pts = skew(rng, pts, alpha)
            name += "+skew:" + wname
        lo, hi = plateau(pts)
        peak = max(pts, key=lambda p: p[1])[0]
        top = [x for x, g in pts if g >= 0.95]
        if pband[0] <= lo and hi <= pband[1] and band[0] <= peak <= band[1] and not hugs_ground(pts, L, H) \
                and top_concentration(pts, L, H) <= MAX_TOP_CONCENTRATION \
                and max(top) - min(top) <= MAX_FLAT_TOP:
            return name, pts, peak
    pts = [(u, 1 - (2 * u - 1) ** 2) for u in (i / 200 for i in range(201))]
    alpha = (band[0] + band[1]) / 2
    _, pts = skew(rng, pts, alpha)
    return "parabola-fallback", pts, alpha


# ----------------------------------------------------------------------------- the doodle plan
class Ground:
    """The user's ground line: y = 0 drawn a little off and tilted, kept within +-2.5 cm."""

    def __init__(self, rng):
        self.b0 = rng.uniform(-0.01, 0.01)
        self.slope = math.tan(math.radians(rng.uniform(-0.3, 0.3)))

    def __call__(self, x):
        return 0.025 * math.tanh((self.b0 + self.slope * x) / 0.025)


def pick_sequence(rng):
    n = rng.randint(3, 8)
    weights = {"walk": 12, "tiptoe": 8, "stomp_walk": 8, "stiff_walk": 7, "shuffle": 7, "slide": 5,
               "stomp_in_place": 6, "jumparc": 14, "front_flip": 7, "back_flip": 7, "stand": 6}
    names = list(weights)
    seq = []
    while len(seq) < n:
        prev = seq[-1] if seq else None
        m = rng.choices(names, [weights[k] for k in names])[0]
        if m == "stand" and (prev is None or prev[0] == "stand" or len(seq) == n - 1):
            continue
        if m in ("shuffle", "slide") and prev and prev[0] in ("shuffle", "slide"):
            continue
        direction = None if m in NO_DIR else ("backward" if rng.random() < 0.2 else "forward")
        if m == "jumparc":
            ptype = prev[0] if prev else None
            if ptype in ("stiff_walk", "stomp_in_place"):
                continue
            if ptype in STEPS + ("leap",):
                m = "leap"
                direction = prev[1]
            else:
                m = "jump"
        seq.append((m, direction))
    return seq


def speed_profile(rng):
    return rng.choice(["constant", "ease", "ease", "accelerate", "decelerate", "ease_in", "ease_out"])


def profile_factor(kind, f):
    if kind == "constant":
        return 1.0
    if kind == "ease":
        return 0.35 + 0.65 * math.sin(math.pi * f)
    if kind == "accelerate":
        return 0.55 + 0.9 * f
    if kind == "decelerate":
        return 1.45 - 0.9 * f
    if kind == "ease_in":
        return 0.35 + 0.65 * math.sin(0.5 * math.pi * f)
    return 0.35 + 0.65 * math.cos(0.5 * math.pi * f)


class Piece:
    """A pen-down polyline drawn with a speed profile, a hold (pen down, still) or a lift."""

    def __init__(self, kind, pts=None, mid=-1, speed=1.0, prof="constant", slow=(), dur=0.0, ground=False):
        self.kind, self.pts, self.mid, self.speed, self.prof, self.slow, self.dur, self.ground = \
            kind, pts, mid, speed, prof, list(slow), dur, ground


def arclen_fraction(pts, idx):
    s = [0.0]
    for i in range(1, len(pts)):
        s.append(s[-1] + math.dist(pts[i - 1], pts[i]))
    return s[idx] / s[-1] if s[-1] > 0 else 0.5


def signed_area(pts):
    a = 0.0
    for i in range(len(pts)):
        x0, y0 = pts[i]
        x1, y1 = pts[(i + 1) % len(pts)]
        a += x0 * y1 - x1 * y0
    return a / 2


def insert_loops(rng, pts, H, dirn, sense, count, info):
    """Insert `count` loops (sense -1 clockwise, +1 counter-clockwise) near the top of an arc.
    Several loops are drawn one after the other like a coil spring: each advances by at least 0.8
    of its half-width, so that every loop is seen on its own."""
    x0, x1 = pts[0][0], pts[-1][0]
    for _ in range(50):   # early or late along the arc, but at its top: at 0.75 of its height or more
        xt = x0 + (x1 - x0) * rng.uniform(0.33, 0.67)
        i = min(range(2, len(pts) - 2), key=lambda j: abs(pts[j][0] - xt))
        if pts[i][1] >= 0.75 * H:
            break
    else:
        i = max(range(2, len(pts) - 2), key=lambda j: pts[j][1])
    P = pts[i]
    tx, ty = pts[i + 1][0] - pts[i - 1][0], pts[i + 1][1] - pts[i - 1][1]
    tn = math.hypot(tx, ty)
    tx, ty = tx / tn, ty / tn
    if sense < 0:
        nx, ny = ty, -tx      # centre to the right of the heading: the pen turns clockwise
    else:
        nx, ny = -ty, tx      # to the left: counter-clockwise
    loops = []
    lp = []
    shift = 0.0
    for k in range(count):
        rx = rng.uniform(0.06, 0.24)
        ry = rx * rng.uniform(0.65, 1.5)
        if ny < -0.3:             # the loop hangs under the arc: keep its bottom high
            room = (P[1] - max(0.30, 0.6 * H)) / (2 * -ny)
            ry = max(0.06, min(ry, room))
            rx = min(rx, ry * 1.5)
        rx = min(rx, 0.22 * abs(x1 - x0) + 0.03)
        drift = rng.uniform(0.0, 0.7) * rx if count == 1 else rng.uniform(0.8, 1.5) * rx
        m = rng.randint(50, 80)
        Q = (P[0] + dirn * shift, P[1])
        one = [Q]
        for j in range(1, m + 1):
            ph = 2 * math.pi * j / m
            one.append((Q[0] + rx * math.sin(ph) * tx + ry * (1 - math.cos(ph)) * nx + dirn * drift * ph / (2 * math.pi),
                        Q[1] + rx * math.sin(ph) * ty + ry * (1 - math.cos(ph)) * ny))
        area = signed_area(one)
        assert (area < 0) == (sense < 0), "loop sense"
        lp += one[1:]
        shift += drift
        loops.append({"rx": round(rx, 3), "ry": round(ry, 3), "drift": round(drift, 3), "area": round(area, 4)})
    tail = [(x + dirn * shift, y) for x, y in pts[i + 1:]]
    info["loops"] = loops
    info["loops_at"] = round((P[0] - x0) / (x1 - x0), 3)
    info["loops_height"] = round(P[1], 3)
    return pts[:i + 1] + lp + tail


def build_doodle(rng):
    """Returns (pieces, intended list of dicts, meta)."""
    seq = pick_sequence(rng)
    ground = Ground(rng)
    v0 = math.exp(rng.uniform(math.log(0.5), math.log(3.5)))   # drawing speed, m/s
    pieces = []
    intended = []
    x = 0.0
    cur_dir = 1
    for k, (m, direction) in enumerate(seq):
        info = {"type": m}
        if direction:
            info["direction"] = direction
            cur_dir = 1 if direction == "forward" else -1
        dirn = cur_dir
        speed = v0 * rng.uniform(0.8, 1.25)
        prof = speed_profile(rng)
        slow = []
        local = None            # list of (dx, dy) from the start, drawn forwards (+x)
        if m == "stand":
            dur = rng.uniform(*STAND_T)
            info["held"] = round(dur, 3)
            if rng.random() < 0.5:
                pieces.append(Piece("hold", mid=k, dur=dur))
                info["how"] = "held"
            else:
                pieces.append(Piece("lift", mid=k, dur=dur))
                info["how"] = "lifted"
            intended.append(info)
            continue
        if m in STEPS:
            L = rng.uniform(*STEP_L)
            H = rng.uniform(*WALK_H)
            fam, unit, alpha = arc_shape(rng, ALPHA[m], L, H, PLATEAU_BAND[m])
            local = [(u * L, g * H) for u, g in unit]
            info.update(length=round(L, 3), height=round(H, 3), alpha=round(alpha, 3), shape=fam)
            if rng.random() < 0.3:
                slow.append((arclen_fraction(local, max(range(len(local)), key=lambda i: local[i][1])),
                             rng.uniform(0.05, 0.1), rng.uniform(0.15, 0.35)))
                info["hesitation"] = "apex"
        elif m == "stiff_walk":
            for _ in range(100):
                L = rng.uniform(*STEP_L)
                H = rng.uniform(0.12, 0.30)
                a = rng.uniform(0.4, 0.6)
                s1 = math.degrees(math.atan2(H, a * L))
                s2 = math.degrees(math.atan2(H, (1 - a) * L))
                if 30 <= s1 <= 65 and 30 <= s2 <= 65:
                    break
            bow1 = rng.uniform(-0.01, 0.01)
            bow2 = rng.uniform(-0.01, 0.01)
            local = []
            n = 80
            for i in range(n + 1):
                f = i / n
                px, py = a * L * f, H * f
                b = bow1 * math.hypot(a * L, H) * math.sin(math.pi * f)
                local.append((px - b * math.sin(math.radians(s1)), py + b * math.cos(math.radians(s1))))
            for i in range(1, n + 1):
                f = i / n
                px, py = a * L + (1 - a) * L * f, H * (1 - f)
                b = bow2 * math.hypot((1 - a) * L, H) * math.sin(math.pi * f)
                local.append((px + b * math.sin(math.radians(s2)), py + b * math.cos(math.radians(s2))))
            # a hand rounds a corner a little: average over +-f of path (only points within f of
            # the corner move; f <= 8 mm on sides of 15..50 cm is still a corner to the eye)
            fil = rng.uniform(0.0, 0.008)
            if fil > 0.001:
                cum = [0.0]
                for i in range(1, len(local)):
                    cum.append(cum[-1] + math.dist(local[i - 1], local[i]))
                sc = cum[n]
                sm = []
                for i, p in enumerate(local):
                    if abs(cum[i] - sc) > fil:
                        sm.append(p)
                        continue
                    win = [local[j] for j in range(len(local)) if abs(cum[j] - cum[i]) <= fil]
                    sm.append((sum(q[0] for q in win) / len(win), sum(q[1] for q in win) / len(win)))
                local = sm
            slow.append((arclen_fraction(local, n), 0.06, rng.uniform(0.2, 0.4)))
            info.update(length=round(L, 3), height=round(H, 3), corner_at=round(a, 2),
                        sides_deg=[round(s1), round(s2)], corner_rounding=round(fil, 4))
        elif m == "stomp_in_place":
            H = rng.uniform(0.12, 0.30)
            d1 = rng.uniform(-0.03, 0.03)
            d2 = rng.uniform(-0.02, 0.02)
            n = 60
            local = [(d1 * i / n, H * i / n) for i in range(n + 1)]
            local += [(d1 + d2 * i / n, H * (1 - i / n)) for i in range(1, n + 1)]
            slow.append((0.5, 0.06, rng.uniform(0.2, 0.4)))
            info.update(height=round(H, 3), drift=round(d1 + d2, 3))
        elif m in ("shuffle", "slide"):
            L = rng.uniform(*(SHUFFLE_L if m == "shuffle" else SLIDE_L))
            wob = rng.uniform(0.0, 0.004)
            ph = rng.uniform(0, 6.3)
            n = max(40, int(L / 0.005))
            local = [(L * i / n, wob * math.sin(ph + 2 * math.pi * 1.3 * i / n) - wob * math.sin(ph))
                     for i in range(n + 1)]
            info.update(length=round(L, 3))
        elif m in ("jump", "leap"):
            if rng.random() < 0.2:
                L = rng.uniform(*LONGJUMP_L)
                H = rng.uniform(0.15, 0.30)
                info["variant"] = "long_low"
            else:
                L = rng.uniform(0.45, 1.9)
                H = rng.uniform(*JUMP_H)
            fam, unit, alpha = arc_shape(rng, (0.25, 0.75), L, H)
            local = [(u * L, g * H) for u, g in unit]
            info.update(length=round(L, 3), height=round(H, 3), alpha=round(alpha, 3), shape=fam)
            if rng.random() < 0.25:
                slow.append((arclen_fraction(local, max(range(len(local)), key=lambda i: local[i][1])),
                             0.08, rng.uniform(0.2, 0.4)))
                info["hesitation"] = "apex"
        elif m in ("front_flip", "back_flip"):
            L = rng.uniform(0.6, 1.8)
            H = rng.uniform(*FLIP_H)
            fam, unit, alpha = arc_shape(rng, (0.4, 0.6), L, H)
            local = [(u * L, g * H) for u, g in unit]
            rot = rng.choices([1, 2, 3], [70, 25, 5])[0]
            info.update(length=round(L, 3), height=round(H, 3), shape=fam, rotations=rot)
        # place it: mirror for backward, add the ground line
        pts = [(x + dirn * dx, dy + ground(x + dirn * dx)) for dx, dy in local]
        if m in ("front_flip", "back_flip"):
            pts = insert_loops(rng, pts, H, dirn, -1 if m == "front_flip" else 1, info["rotations"], info)
        # a small overshoot under the ground at a landing
        nxt = seq[k + 1] if k + 1 < len(seq) else None
        same_dir_next = nxt is None or (nxt[1] in (None, direction)) or direction is None
        if m not in ("shuffle", "slide", "stomp_in_place") and same_dir_next and rng.random() < 0.3:
            d = rng.uniform(0.005, 0.02)
            w = rng.uniform(0.02, 0.04)
            ex, ey = pts[-1]
            for i in range(1, 9):
                f = i / 8
                xx = ex + dirn * w * f
                pts.append((xx, ground(xx) - d * math.sin(math.pi * f)))
            info["overshoot"] = round(d, 3)
        pieces.append(Piece("draw", pts=pts, mid=k, speed=speed, prof=prof, slow=slow,
                            ground=m in ("shuffle", "slide")))
        info["speed"] = round(speed, 2)
        info["speed_profile"] = prof
        x = pts[-1][0]
        intended.append(info)
        # what comes between this motion and the next
        if nxt and nxt[0] != "stand":
            r = rng.random()
            if nxt[1] and (1 if nxt[1] == "forward" else -1) != dirn:
                # the pen turns back: lifted, or the landing would be the bottom of a loop made of
                # the two gestures (docs/vocabulary.md: a word does not end at a loop's bottom)
                pieces.append(Piece("lift", mid=k, dur=rng.uniform(*SHORT_GAP)))
            elif m == "shuffle" and r < 0.4:
                pieces.append(Piece("hold", mid=k, dur=rng.uniform(0.08, 0.22)))
            elif r < 0.2:
                pieces.append(Piece("lift", mid=k, dur=rng.uniform(*SHORT_GAP)))
    return pieces, intended, {"speed": round(v0, 2)}


# ----------------------------------------------------------------------------- device models
class Device:
    def __init__(self, name, rng):
        self.name = name
        self.rng = rng
        self.rate = {"tablet": 200.0, "shaky": 120.0, "touch": 120.0}.get(name, 60.0)
        self.pixel = MOUSE_PIXEL.get(name)
        self.mod_f = rng.uniform(0.6, 2.0)
        self.mod_ph = rng.uniform(0, 6.3)
        self.mod_a = {"tablet": 0.15, "shaky": 0.1, "touch": 0.08}.get(name, 0.08)
        self.hes = []
        if name == "shaky":
            self.tremor = [(rng.uniform(6, 10), rng.uniform(0.002, 0.006) / 1.4, rng.uniform(0, 6.3),
                            rng.uniform(0, 6.3)) for _ in range(2)]
            self.drift = [(rng.uniform(0.1, 0.4), rng.uniform(0.001, 0.003), rng.uniform(0, 6.3),
                           rng.uniform(0, 6.3)) for _ in range(2)]
        self.grid = (rng.uniform(0, 1), rng.uniform(0, 1))

    def speed_mod(self, t, ground=False):
        f = 1 + self.mod_a * math.sin(2 * math.pi * self.mod_f * t + self.mod_ph)
        for tc, d, fac in ([] if ground else self.hes):
            if abs(t - tc) < d / 2:
                f *= fac
        return f

    def plan_hesitations(self, total_guess):
        if self.name != "shaky":
            return
        t = self.rng.uniform(0.3, 1.5)
        while t < total_guess * 2 + 5:
            self.hes.append((t, self.rng.uniform(0.1, 0.3), self.rng.uniform(0.15, 0.35)))
            t += self.rng.uniform(0.8, 2.5)

    def noise(self, t):
        if self.name != "shaky":
            return 0.0, 0.0
        nx = ny = 0.0
        for f, a, p1, p2 in self.tremor:
            am = a * (0.8 + 0.2 * math.sin(0.7 * t + p1))
            nx += am * math.sin(2 * math.pi * f * t + p1)
            ny += am * math.sin(2 * math.pi * f * t + p2)
        for f, a, p1, p2 in self.drift:
            nx += a * math.sin(2 * math.pi * f * t + p1)
            ny += a * math.sin(2 * math.pi * f * t + p2)
        return nx, ny


def time_pieces(pieces, dev):
    """Dense timed strokes: list of strokes, each a list of (t, x, y, mid)."""
    strokes = [[]]
    t = 0.0
    pos = None
    for pc in pieces:
        if pc.kind == "hold":
            if pos is None:
                continue
            strokes[-1].append((t, pos[0], pos[1], pc.mid))
            t += pc.dur
            strokes[-1].append((t, pos[0], pos[1], pc.mid))
            continue
        if pc.kind == "lift":
            t += pc.dur
            if strokes[-1]:
                strokes.append([])
            if pos is not None:
                pos = (pos[0] + dev.rng.uniform(-0.008, 0.008), pos[1] + dev.rng.uniform(-0.004, 0.004))
            continue
        pts = pc.pts
        if pos is not None and strokes[-1] == [] and pos != pts[0]:
            pts = [pos] + pts[1:]            # the pen comes down a little off the landing
        cum = [0.0]
        for i in range(1, len(pts)):
            cum.append(cum[-1] + math.dist(pts[i - 1], pts[i]))
        S = cum[-1] or 1e-9
        if not strokes[-1]:
            strokes[-1].append((t, pts[0][0], pts[0][1], pc.mid))
        for i in range(1, len(pts)):
            f = cum[i] / S
            v = pc.speed * profile_factor(pc.prof, f) * dev.speed_mod(t, pc.ground)
            for c, w, fac in pc.slow:
                if abs(f - c) < w:
                    v *= fac + (1 - fac) * abs(f - c) / w
            v = max(v, MIN_SPEED)
            t += (cum[i] - cum[i - 1]) / v
            strokes[-1].append((t, pts[i][0], pts[i][1], pc.mid))
        pos = pts[-1]
    return [s for s in strokes if len(s) >= 2]


def sample(strokes, dev):
    """Device sampling of the dense timed strokes: list of strokes of (x, y, t) and mids."""
    rng = dev.rng
    out, mids = [], []
    for st in strokes:
        t0, t1 = st[0][0], st[-1][0]
        times = []
        t = t0
        while t < t1:
            times.append(t)
            step = 1.0 / dev.rate
            if dev.name == "touch":
                step *= rng.uniform(0.85, 1.15)
            elif dev.pixel:
                step *= rng.uniform(0.93, 1.07)
            t += step
        times.append(t1)
        j = 0
        pts, ms = [], []
        for k, tt in enumerate(times):
            while j < len(st) - 2 and st[j + 1][0] <= tt:
                j += 1
            a, b = st[j], st[j + 1]
            f = 0.0 if b[0] <= a[0] else min(1.0, max(0.0, (tt - a[0]) / (b[0] - a[0])))
            x = a[1] + (b[1] - a[1]) * f
            y = a[2] + (b[2] - a[2]) * f
            nx, ny = dev.noise(tt)
            x += nx
            y += ny
            if dev.name == "tablet":
                x += rng.gauss(0, 0.0002)
                y += rng.gauss(0, 0.0002)
            elif dev.name == "touch":
                x += rng.gauss(0, 0.0012)
                y += rng.gauss(0, 0.0012)
            elif dev.name == "shaky":
                x += rng.gauss(0, 0.0003)
                y += rng.gauss(0, 0.0003)
            if dev.pixel:
                p = dev.pixel
                x = (math.floor(x / p + dev.grid[0]) + 0.5 - dev.grid[0]) * p
                y = (math.floor(y / p + dev.grid[1]) + 0.5 - dev.grid[1]) * p
            pts.append([x, y, tt])
            ms.append(a[3])
        # device artefacts
        keep = [True] * len(pts)
        if dev.name == "touch":
            i = 1
            while i < len(pts) - 1:
                if rng.random() < 0.06:
                    burst = rng.choice([1, 1, 1, 2, 3, 4])
                    for q in range(i, min(i + burst, len(pts) - 1)):
                        keep[q] = False
                    i += burst
                i += 1
        if dev.pixel:   # a mouse reports nothing while it does not move
            for i in range(1, len(pts) - 1):
                if pts[i][0] == pts[i - 1][0] and pts[i][1] == pts[i - 1][1] and \
                        pts[i][0] == pts[i + 1][0] and pts[i][1] == pts[i + 1][1]:
                    keep[i] = False
        pts = [p for p, kp in zip(pts, keep) if kp]
        ms = [m for m, kp in zip(ms, keep) if kp]
        if len(pts) >= 2:
            out.append(pts)
            mids.append(ms)
    # round, t non-decreasing across the sketch
    last = 0.0
    for st in out:
        for p in st:
            p[0] = round(p[0], 5)
            p[1] = round(p[1], 5)
            p[2] = max(last, round(p[2], 5))
            last = p[2]
    return out, mids


# ----------------------------------------------------------------------------- scribbles
def scribble(rng):
    kind = rng.choice(["zigzag", "tangle", "hatching", "star"])
    x0 = rng.uniform(-0.5, 0.5)
    info = {"type": "scribble", "kind": kind}
    if kind == "zigzag":
        n = rng.randint(6, 14)
        y0 = rng.uniform(0.45, 1.0)
        amp = rng.uniform(0.15, 0.5)
        d = rng.choice([1, -1])
        pts = [(x0, y0)]
        for i in range(n + 1):
            pts.append((pts[-1][0] + d * rng.uniform(0.05, 0.22), y0 + (amp if i % 2 == 0 else 0) + rng.uniform(-0.03, 0.03)))
        info["corners"] = n
    elif kind == "tangle":
        n = rng.randint(7, 14)
        pts = [(x0, rng.uniform(0.6, 1.2))]
        hd = rng.uniform(0, 2 * math.pi)
        for i in range(n):
            if i:
                hd += math.radians(rng.uniform(100, 165)) * rng.choice([1, -1])
            L = rng.uniform(0.12, 0.4)
            for _ in range(20):
                nx, ny = pts[-1][0] + L * math.cos(hd), pts[-1][1] + L * math.sin(hd)
                if 0.4 <= ny <= 1.7:
                    break
                hd += math.radians(rng.uniform(100, 165)) * rng.choice([1, -1])
            ny = min(1.7, max(0.4, ny))
            pts.append((nx, ny))
        info["corners"] = n - 1
    elif kind == "hatching":
        n = rng.randint(6, 12)
        L = rng.uniform(0.2, 0.6)
        th = rng.uniform(0, math.pi)
        gap = rng.uniform(0.025, 0.06)
        cx, cy = x0, rng.uniform(0.5 + L / 2, 1.2 + L / 2)
        ux, uy = math.cos(th), math.sin(th)
        vx, vy = -uy, ux
        pts = []
        for i in range(n):
            o = (i - n / 2) * gap
            a = (cx + vx * o - ux * L / 2, cy + vy * o - uy * L / 2)
            b = (cx + vx * o + ux * L / 2, cy + vy * o + uy * L / 2)
            pts += [a, b] if i % 2 == 0 else [b, a]
        info["strokes"] = n
    else:
        p, q = rng.choice([(5, 2), (7, 3), (7, 2), (9, 4)])
        r = rng.uniform(0.2, 0.5)
        cx, cy = x0, r + rng.uniform(0.4, 0.8)
        rot = rng.uniform(0, 2 * math.pi)
        pts = [(cx + r * math.cos(rot + 2 * math.pi * q * i / p), cy + r * math.sin(rot + 2 * math.pi * q * i / p))
               for i in range(p + 1)]
        info["star"] = "%d/%d" % (p, q)
    # dense polyline, each side a piece that slows into its corners
    pieces = []
    speed = rng.uniform(0.8, 2.5)
    for i in range(len(pts) - 1):
        a, b = pts[i], pts[i + 1]
        n = max(4, int(math.dist(a, b) / 0.004))
        seg = [(a[0] + (b[0] - a[0]) * k / n, a[1] + (b[1] - a[1]) * k / n) for k in range(n + 1)]
        pieces.append(Piece("draw", pts=seg, mid=0, speed=speed, prof="ease"))
    return pieces, [info]


# ----------------------------------------------------------------------------- run & compare
def label_of(m):
    t = m.get("type")
    lab = t
    if t not in NO_DIR and t != "unknown" and m.get("direction"):
        lab += "<" if m["direction"] == "backward" else ""
    if t in ("front_flip", "back_flip") and m.get("rotations") is not None:
        if int(m["rotations"]) != 1:
            lab += "x%d" % int(m["rotations"])
    return lab


def align(a, b):
    n, m = len(a), len(b)
    D = [[0] * (m + 1) for _ in range(n + 1)]
    for i in range(n + 1):
        D[i][0] = i
    for j in range(m + 1):
        D[0][j] = j
    for i in range(1, n + 1):
        for j in range(1, m + 1):
            D[i][j] = min(D[i - 1][j] + 1, D[i][j - 1] + 1, D[i - 1][j - 1] + (0 if a[i - 1] == b[j - 1] else 1))
    pairs = []
    i, j = n, m
    while i > 0 or j > 0:
        if i > 0 and j > 0 and D[i][j] == D[i - 1][j - 1] + (0 if a[i - 1] == b[j - 1] else 1):
            pairs.append((a[i - 1], b[j - 1]))
            i, j = i - 1, j - 1
        elif i > 0 and D[i][j] == D[i - 1][j] + 1:
            pairs.append((a[i - 1], None))
            i -= 1
        else:
            pairs.append((None, b[j - 1]))
            j -= 1
    return pairs[::-1]


def write_sketch(path, strokes):
    doc = {"format": "motion-doodle", "version": 1, "vocabulary": "human",
           "character": {"preset": "human"}, "motion": strokes}
    with open(path, "w") as f:
        json.dump(doc, f, separators=(",", ":"))


def recognize(binary, path):
    for attempt in range(6):
        try:
            r = subprocess.run([binary, "recognize", "--json", path], capture_output=True, text=True, timeout=60)
            break
        except subprocess.TimeoutExpired:
            return None, "timeout"
        except OSError as e:        # the binary is being relinked by a build: wait and retry
            if attempt == 5:
                return None, "cannot run %s: %s" % (binary, e)
            time.sleep(5)
    try:
        return json.loads(r.stdout), (r.stderr.strip() if r.returncode else "")
    except ValueError:
        return None, "rc %d: %s" % (r.returncode, r.stderr.strip()[:200])


COLOURS = [(220, 30, 30), (30, 120, 220), (20, 160, 60), (200, 120, 0), (150, 40, 180), (0, 150, 150),
           (120, 120, 0), (230, 60, 160)]


def write_png(path, strokes, mids, scale=400):
    xs = [p[0] for s in strokes for p in s]
    ys = [p[1] for s in strokes for p in s]
    x0, x1 = min(xs) - 0.2, max(xs) + 0.2
    y0, y1 = min(min(ys), 0) - 0.2, max(max(ys), H_WALK) + 0.2
    sc = min(scale, 3000 / (x1 - x0), 1500 / (y1 - y0))
    W, Hh = int((x1 - x0) * sc) + 1, int((y1 - y0) * sc) + 1
    img = bytearray([255] * (W * Hh * 3))

    def put(px, py, c):
        if 0 <= px < W and 0 <= py < Hh:
            o = (py * W + px) * 3
            img[o:o + 3] = bytes(c)

    def P(x, y):
        return int((x - x0) * sc), int((y1 - y) * sc)

    for px in range(W):
        put(px, P(0, 0)[1], (0, 0, 0))
        if (px // 6) % 2 == 0:
            put(px, P(0, H_WALK)[1], (160, 160, 160))
    for s, ms in zip(strokes, mids):
        for i in range(len(s)):
            c = COLOURS[ms[i] % len(COLOURS)] if ms[i] >= 0 else (0, 0, 0)
            a = P(s[i][0], s[i][1])
            b = P(s[i - 1][0], s[i - 1][1]) if i else a
            n = max(abs(a[0] - b[0]), abs(a[1] - b[1]), 1)
            for k in range(n + 1):
                put(b[0] + (a[0] - b[0]) * k // n, b[1] + (a[1] - b[1]) * k // n, c)
            for dx in (-1, 0, 1):
                for dy in (-1, 0, 1):
                    put(a[0] + dx, a[1] + dy, c)
    raw = b"".join(b"\0" + bytes(img[y * W * 3:(y + 1) * W * 3]) for y in range(Hh))

    def chunk(t, d):
        return struct.pack(">I", len(d)) + t + d + struct.pack(">I", zlib.crc32(t + d) & 0xffffffff)

    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", W, Hh, 8, 2, 0, 0, 0))
                + chunk(b"IDAT", zlib.compress(raw, 6)) + chunk(b"IEND", b""))


def make_case(seed, idx, profile, is_scribble):
    rng = random.Random("corpus-d/%d/%s/%d/%s" % (seed, "s" if is_scribble else "d", idx, profile))
    if is_scribble:
        pieces, intended = scribble(rng)
        meta = {}
    else:
        pieces, intended, meta = build_doodle(rng)
    dev = Device(profile, rng)
    dev.plan_hesitations(20.0)
    strokes, mids = sample(time_pieces(pieces, dev), dev)
    return strokes, mids, intended, meta


def intended_label(info):
    t = info["type"]
    lab = t
    if info.get("direction") == "backward":
        lab += "<"
    if info.get("rotations", 1) != 1:
        lab += "x%d" % info["rotations"]
    return lab


def run_case(args, workdir, idx, profile, is_scribble):
    strokes, mids, intended, meta = make_case(args.seed, idx, profile, is_scribble)
    name = "%s%04d_%s" % ("s" if is_scribble else "d", idx, profile)
    path = os.path.join(workdir, name + ".json")
    write_sketch(path, strokes)
    out, err = recognize(args.doodle, path)
    got = [label_of(m) for m in (out or {}).get("motions", [])] if out else None
    res = {"name": name, "profile": profile, "scribble": is_scribble, "intended": intended,
           "got": got, "error": err, "meta": meta}
    if is_scribble:
        res["ok"] = got is not None and len(got) > 0 and all(g == "unknown" for g in got)
    else:
        want = [intended_label(i) for i in intended]
        res["want"] = want
        res["pairs"] = align(want, got or [])
        res["ok"] = got == want
    if args.save_failures and not res["ok"]:
        os.makedirs(args.save_failures, exist_ok=True)
        write_sketch(os.path.join(args.save_failures, name + ".json"), strokes)
        with open(os.path.join(args.save_failures, name + ".label.json"), "w") as f:
            json.dump({"intended": intended, "want": res.get("want"), "got": got, "error": err, "meta": meta,
                       "recognized": (out or {}).get("motions")}, f, indent=1)
        try:
            write_png(os.path.join(args.save_failures, name + ".png"), strokes, mids)
        except Exception as e:  # a picture is a convenience, never a failure
            print("png %s: %s" % (name, e), file=sys.stderr)
    if not args.keep:
        os.unlink(path)
    return res


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--n", type=int, default=120, help="doodles (spread over the input profiles)")
    ap.add_argument("--scribbles", type=int, default=None, help="scribbles (default n/3)")
    ap.add_argument("--doodle", default="build/bin/doodle")
    ap.add_argument("--jobs", type=int, default=1)
    ap.add_argument("--save-failures", default=None)
    ap.add_argument("--profile", default="all", help="all, or a comma list of: %s, mouse" % ", ".join(PROFILES))
    ap.add_argument("--keep", default=None, help="keep every sketch file in this folder")
    ap.add_argument("--json-out", default=None, help="write every result here")
    ap.add_argument("--min-correct", type=float, default=None, help="fail (exit 1) below this % of motions right")
    ap.add_argument("--min-doodles", type=float, default=None, help="fail below this % of doodles entirely right")
    ap.add_argument("--max-scribbles-named", type=int, default=None, help="fail when more scribbles become motions")
    args = ap.parse_args()
    profs = PROFILES
    if args.profile != "all":
        want = set()
        for p in args.profile.split(","):
            want |= set(MOUSE_PIXEL) if p == "mouse" else {p}
        bad = want - set(PROFILES)
        if bad:
            ap.error("unknown profile %s" % ",".join(sorted(bad)))
        profs = [p for p in PROFILES if p in want]
    workdir = args.keep or os.path.join("/tmp", "corpus_d_work_%d_%d" % (args.seed, os.getpid()))
    os.makedirs(workdir, exist_ok=True)
    nscrib = args.n // 3 if args.scribbles is None else args.scribbles
    cases = [(i, profs[i % len(profs)], False) for i in range(args.n)]
    cases += [(i, profs[i % len(profs)], True) for i in range(nscrib)]
    with ThreadPoolExecutor(max_workers=max(1, args.jobs)) as ex:
        results = list(ex.map(lambda c: run_case(args, workdir, *c), cases))
    if not args.keep:
        try:
            os.rmdir(workdir)
        except OSError:
            pass
    if args.json_out:
        with open(args.json_out, "w") as f:
            json.dump(results, f, indent=1)

    print("corpus D  seed %d  doodles %d  scribbles %d  binary %s" % (args.seed, args.n, nscrib, args.doodle))
    print("%-8s %8s %10s %10s %10s %12s" % ("profile", "motions", "right %", "doodles", "right %", "scrib named"))
    conf = {}
    tot = [0, 0, 0, 0, 0, 0]
    for p in profs:
        ds = [r for r in results if r["profile"] == p and not r["scribble"]]
        ss = [r for r in results if r["profile"] == p and r["scribble"]]
        nm = sum(len(r["want"]) for r in ds)
        ok = sum(1 for r in ds for a, b in r["pairs"] if a is not None and a == b)
        dok = sum(1 for r in ds if r["ok"])
        named = sum(1 for r in ss if r["got"] and any(g != "unknown" for g in r["got"]))
        for r in ds:
            for a, b in r["pairs"]:
                if a != b:
                    conf.setdefault((a or "(extra)", b or "(missing)"), []).append(r["name"])
        tot = [tot[0] + nm, tot[1] + ok, tot[2] + len(ds), tot[3] + dok, tot[4] + named, tot[5] + len(ss)]
        print("%-8s %8d %9.1f%% %10d %9.1f%% %7d / %d" % (p, nm, 100.0 * ok / max(1, nm), len(ds),
                                                        100.0 * dok / max(1, len(ds)), named, len(ss)))
    print("%-8s %8d %9.1f%% %10d %9.1f%% %7d / %d" % ("all", tot[0], 100.0 * tot[1] / max(1, tot[0]), tot[2],
                                                    100.0 * tot[3] / max(1, tot[2]), tot[4], tot[5]))
    errs = [r for r in results if r["error"]]
    if errs:
        print("errors: %d (e.g. %s: %s)" % (len(errs), errs[0]["name"], errs[0]["error"]))
    print("scribbles named as motions:")
    for r in results:
        if r["scribble"] and not r["ok"]:
            print("  %s %s -> %s" % (r["name"], r["intended"][0]["kind"], r["got"]))
    print("confusions (intended -> got: count, examples; '<' backward, xN rotations):")
    for (a, b), names in sorted(conf.items(), key=lambda kv: -len(kv[1])):
        print("  %-16s -> %-16s %3d  %s" % (a, b, len(names), " ".join(names[:3])))
    # Floors for ctest: an error running the binary, or a figure under its floor, fails the run.
    failed = ["%d runs of the binary failed" % len(errs)] if errs else []
    correct, whole = 100.0 * tot[1] / max(1, tot[0]), 100.0 * tot[3] / max(1, tot[2])
    if args.min_correct is not None and correct < args.min_correct:
        failed.append("%.1f %% of motions right < floor %.1f %%" % (correct, args.min_correct))
    if args.min_doodles is not None and whole < args.min_doodles:
        failed.append("%.1f %% of doodles entirely right < floor %.1f %%" % (whole, args.min_doodles))
    if args.max_scribbles_named is not None and tot[4] > args.max_scribbles_named:
        failed.append("%d scribbles named as motions > %d" % (tot[4], args.max_scribbles_named))
    for line in failed:
        print("FAILED: " + line)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
