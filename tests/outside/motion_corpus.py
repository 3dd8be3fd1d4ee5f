#!/usr/bin/env python3
"""Outside-view corpus for `doodle recognize`.

An independent generator of motion doodles written only from docs/contract.md and
docs/vocabulary.md (it does not share code or parameters with tests/support/doodle_generator.cpp).
It draws doodles the way a person would: arcs of many sizes, apex positions and shapes, pen
speeds following a bell-shaped profile and the 2/3 power law (slower in curls and corners),
60 Hz mouse input with pixel quantization (event- or timer-driven), 120-200 Hz tablet input,
hand tremor and drift, hesitations at junctions, junctions hovering above or dipping below the
ground, pen lifts, stands, 1-2 loop flips of varying roundness, backward variants.

Usage:
  python3 tests/outside/motion_corpus.py [--n 300] [--seed 1] [--doodle build/bin/doodle]
         [--save-failures DIR] [--write DIR] [--only walk,jump,...] [--show 20]

--write DIR          only write the corpus (NAME.json sketches + NAME.expected.json), don't run
--save-failures DIR  write the failing cases (sketch, expected, recognize output) to DIR
Standard library only; runs doodle sequentially.
"""
import argparse
import collections
import json
import math
import os
import random
import subprocess
import sys
import tempfile
import time

H_WALK = 0.40
D_MAXSTEP = 1.00
IN_PLACE_MAX = 0.15

# motions that have a backwards-travelling variant (docs/vocabulary.md)
BACKWARD = {"walk", "tiptoe", "stomp_walk", "stiff_walk", "moonwalk", "shuffle", "slide", "hop",
            "jump", "leap", "front_flip", "back_flip", "front_handspring"}
NO_DIRECTION = {"stand", "stomp_in_place"}
# a jump arc after these is a leap (feet apart); after these ambiguous ones either is accepted
WALKING_STEPS = {"walk", "tiptoe", "stomp_walk", "stiff_walk"}
AMBIGUOUS_BEFORE_JUMP = {"moonwalk", "stomp_in_place"}

# gestures drawn (the jump arc becomes jump/leap by context)
GESTURE_WEIGHTS = [
    ("walk", 14), ("tiptoe", 7), ("stomp_walk", 7), ("stiff_walk", 6), ("moonwalk", 4),
    ("shuffle", 5), ("slide", 4), ("stomp_in_place", 4), ("tuck_jump", 3), ("hop", 5),
    ("jumparc", 14), ("front_flip", 6), ("back_flip", 6), ("flip_twist", 3), ("butterfly", 3),
    ("front_handspring", 3),
]


# ----------------------------------------------------------------------------- shapes
# Every shape is built in local coordinates: x' from 0 towards the travel direction, y up.
# A shape is a list of segments (each a dense polyline); the pen slows down at segment ends.

def lin(a, b, n):
    return [a + (b - a) * i / (n - 1) for i in range(n)]


def arc_keypoints(keys, rng, n=240):
    """Smooth curve through extremal points keys [(x, y)...]: first piece rises steeply and
    flattens, interior pieces are half-cosine, the last piece falls into the ground."""
    pts = []
    m = len(keys) - 1
    for i in range(m):
        (x0, y0), (x1, y1) = keys[i], keys[i + 1]
        k = rng.uniform(0.85, 1.2)
        cnt = max(8, int(n / m))
        for j in range(cnt):
            if i > 0 and j == 0:
                continue
            v = j / (cnt - 1)
            if i == 0 and m > 1:
                e = math.sin(math.pi * v / 2) ** k
            elif i == m - 1 and m > 1:
                e = 1 - math.cos(math.pi * v / 2) ** k
            else:
                e = (1 - math.cos(math.pi * v)) / 2
            pts.append((x0 + (x1 - x0) * v, y0 + (y1 - y0) * e))
    return pts


BOWS = []  # the bows drawn by straight(), recorded in the gesture info


def straight(p, q, rng, n=80, bow=0.03):
    """A hand-drawn straight stroke: a slight bow perpendicular to it."""
    b = rng.uniform(-bow, bow)
    BOWS.append(round(b, 4))
    dx, dy = q[0] - p[0], q[1] - p[1]
    ln = math.hypot(dx, dy) or 1e-9
    nx, ny = -dy / ln, dx / ln
    out = []
    for i in range(n):
        v = i / (n - 1)
        o = b * ln * 4 * v * (1 - v)
        out.append((p[0] + dx * v + nx * o, p[1] + dy * v + ny * o))
    return out


def add_loops(base, u0, u1, senses, r, roundness, length):
    """Adds loops to base (list of (x, y), x increasing) between x fractions u0..u1.
    senses: list of +1 (counter-clockwise) / -1 (clockwise) per loop, in local coordinates.
    Prolate-cycloid construction: the pen runs round a circle that travels along the arc."""
    xs0 = base[0][0]
    out = []
    nl = len(senses)
    for (x, y) in base:
        u = (x - xs0) / length
        if u <= u0 or u >= u1:
            out.append((x, y))
            continue
        w = (u - u0) / (u1 - u0) * nl
        li = min(nl - 1, int(w))
        f = w - li
        phi = (10 * f ** 3 - 15 * f ** 4 + 6 * f ** 5) * 2 * math.pi  # the curl starts smoothly
        s = senses[li]
        th0 = -s * math.pi / 2  # rotating velocity starts along +x'
        rx, ry = r * roundness, r / roundness
        ox = rx * (math.cos(th0 + s * phi) - math.cos(th0))
        oy = ry * (math.sin(th0 + s * phi) - math.sin(th0))
        out.append((x + ox, y + oy))
    return out


def densify(pts, step=0.004):
    out = [pts[0]]
    for p in pts[1:]:
        q = out[-1]
        d = math.hypot(p[0] - q[0], p[1] - q[1])
        k = int(d / step)
        for i in range(1, k + 1):
            out.append((q[0] + (p[0] - q[0]) * i / (k + 1), q[1] + (p[1] - q[1]) * i / (k + 1)))
        out.append(p)
    return out


def inverted_v(rng, info, heights, angles_deg, min_length):
    """Two straight strokes up to a corner and down, at slopes drawn from angles_deg."""
    H = rng.uniform(*heights)
    a1, a2 = math.radians(rng.uniform(*angles_deg)), math.radians(rng.uniform(*angles_deg))
    L1, L2 = H / math.tan(a1), H / math.tan(a2)
    if L1 + L2 < min_length:
        s = min_length / (L1 + L2)
        L1, L2 = L1 * s, L2 * s
    info.update(length=L1 + L2, height=H, angles=[round(math.degrees(a1)), round(math.degrees(a2))])
    return [straight((0, 0), (L1, H), rng), straight((L1, H), (L1 + L2, 0), rng)], info


def make_gesture(kind, rng, direction=1):
    """Returns (segments, info). info holds the drawn parameters."""
    del BOWS[:]
    segs, info = _make_gesture(kind, rng, direction)
    if BOWS:
        info["bows"] = list(BOWS)
    return segs, info


def _make_gesture(kind, rng, direction):
    info = {}
    if kind in ("walk", "tiptoe", "stomp_walk"):
        L = rng.uniform(0.2, 0.93)
        H = min(rng.uniform(0.06, 0.33), 1.3 * L)
        H = max(H, 0.05)
        alpha = {"walk": rng.uniform(0.40, 0.60), "tiptoe": rng.uniform(0.12, 0.28),
                 "stomp_walk": rng.uniform(0.72, 0.88)}[kind]
        info.update(length=L, height=H, alpha=alpha)
        return [arc_keypoints([(0, 0), (alpha * L, H), (L, 0)], rng)], info
    if kind == "jumparc":
        if rng.random() < 0.15:  # long and low: a jump because it is longer than d_maxstep
            L, H = rng.uniform(1.25, 2.5), rng.uniform(0.18, 0.36)
            info["long_low"] = True
        else:
            L, H = rng.uniform(0.5, 2.5), rng.uniform(0.5, 2.2)
        alpha = rng.uniform(0.3, 0.7)
        info.update(length=L, height=H, alpha=alpha)
        return [arc_keypoints([(0, 0), (alpha * L, H), (L, 0)], rng)], info
    if kind == "stiff_walk":
        return inverted_v(rng, info, (0.12, 0.34), (38, 70), 0.2)
    if kind in ("stomp_in_place", "tuck_jump"):
        H = rng.uniform(0.12, 0.34) if kind == "stomp_in_place" else rng.uniform(0.55, 1.8)
        xt = rng.uniform(-0.05, 0.05)
        xe = rng.uniform(-0.06, 0.06)
        info.update(height=H, top_dx=xt, end_dx=xe)
        return [straight((0, 0), (xt, H), rng, bow=0.02), straight((xt, H), (xe, 0), rng, bow=0.02)], info
    if kind == "hop":
        return inverted_v(rng, info, (0.55, 1.6), (45, 78), 0.3)
    if kind in ("shuffle", "slide"):
        L = rng.uniform(0.2, 0.8) if kind == "shuffle" else rng.uniform(1.25, 2.5)
        info.update(length=L)
        return [straight((0, 0), (L, 0), rng, bow=0.01)], info
    if kind in ("front_flip", "back_flip", "flip_twist", "moonwalk"):
        if kind == "moonwalk":
            L, H = rng.uniform(0.3, 0.9), rng.uniform(0.12, 0.22)
            nloops = 1
            r = rng.uniform(0.04, 0.075)
        else:
            L, H = rng.uniform(0.7, 2.5), rng.uniform(0.6, 2.0)
            nloops = 2 if kind == "flip_twist" else rng.choice([1, 1, 2])
            r = min(0.4, max(0.07, rng.uniform(0.07, 0.2) * (H + L)))
        alpha = rng.uniform(0.35, 0.65)
        roundness = rng.uniform(0.7, 1.4)
        # the loop window along x: per loop 2-4.5 times the loop's x radius (always turns back),
        # at most half the arc
        k = rng.uniform(2.0, 4.5)
        if r * roundness * k * nloops > 0.5 * L:
            k = max(1.8, 0.5 * L / (r * roundness * nloops))
        if r * roundness * k * nloops > 0.5 * L:
            r = 0.5 * L / (roundness * k * nloops)
        win = r * roundness * k * nloops / L
        u0 = min(max(0.1, alpha - win / 2), 0.9 - win)
        u1 = u0 + win
        if kind == "front_flip":
            world = [-1] * nloops
        elif kind == "back_flip":
            world = [+1] * nloops
        elif kind == "flip_twist":
            world = rng.choice([[-1, +1], [+1, -1]])
        else:
            world = [rng.choice([-1, +1])]
            if world[0] * direction > 0:  # the loop goes above the arc: keep it low
                H = min(H, 0.36 - 2 * r / roundness)
        info.update(length=L, height=H, alpha=alpha, loops=nloops, loop_radius=r,
                    roundness=roundness, world_senses=world)
        base = densify(arc_keypoints([(0, 0), (alpha * L, H), (L, 0)], rng, n=600), 0.002)
        # senses are given in the world; set_local() mirrors them for backward gestures
        return [("loops", base, u0, u1, world, r, roundness, L)], info
    if kind == "butterfly":
        H = rng.uniform(0.6, 1.6)
        # docs/vocabulary.md: the flat top covers at least 40 % of the length; drawn 45-60 %.
        r1, r2 = rng.uniform(0.3, 0.8), rng.uniform(0.3, 0.8)
        F = (r1 + r2) * rng.uniform(0.82, 1.5)
        tilt = rng.uniform(-0.05, 0.05) * F
        c = rng.uniform(0.0, 0.4)
        rise = [(r1 * v, H * (c * v + (1 - c) * math.sin(math.pi * v / 2))) for v in lin(0, 1, 80)]
        top = straight((r1, H), (r1 + F, H + tilt), rng, bow=0.01)
        fall = [(r1 + F + r2 * v, (H + tilt) * (1 - (c * v + (1 - c) * (1 - math.cos(math.pi * v / 2)))))
                for v in lin(0, 1, 80)]
        info.update(length=r1 + F + r2, height=H, flat=F)
        return [rise, top, fall], info
    if kind == "front_handspring":
        L = rng.uniform(0.8, 2.5)
        H1, H2 = rng.uniform(0.6, 1.8), 0
        H2 = H1 * rng.uniform(0.85, 1.15)
        D = min(H1, H2) * rng.uniform(0.55, 0.8)
        a1, ad, a2 = rng.uniform(0.2, 0.35), rng.uniform(0.45, 0.55), rng.uniform(0.65, 0.8)
        info.update(length=L, heights=[H1, D, H2])
        return [arc_keypoints([(0, 0), (a1 * L, H1), (ad * L, D), (a2 * L, H2), (L, 0)], rng)], info
    raise ValueError(kind)


# ----------------------------------------------------------------------------- pen dynamics

def timed_segment(pts, rng, beta, eps):
    """Assigns relative times to a dense polyline: bell-shaped speed envelope (slow at the
    ends) times the 2/3 power law of curvature."""
    pts = densify(pts, 0.003)
    n = len(pts)
    s = [0.0]
    for i in range(1, n):
        s.append(s[-1] + math.hypot(pts[i][0] - pts[i - 1][0], pts[i][1] - pts[i - 1][1]))
    S = s[-1] or 1e-9
    m = rng.uniform(0.7, 1.5)
    ts = [0.0]
    for i in range(1, n):
        # curvature from three points
        a, b, c = pts[max(0, i - 3)], pts[i], pts[min(n - 1, i + 3)]
        ab = math.hypot(b[0] - a[0], b[1] - a[1])
        bc = math.hypot(c[0] - b[0], c[1] - b[1])
        ac = math.hypot(c[0] - a[0], c[1] - a[1])
        cross = abs((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]))
        kappa = 2 * cross / (ab * bc * ac) if ab * bc * ac > 1e-12 else 0.0
        u = s[i] / S
        env = eps + (1 - eps) * math.sin(math.pi * u) ** m
        w = env * (kappa + 2.0) ** (-beta)
        ts.append(ts[-1] + (s[i] - s[i - 1]) / max(w, 1e-3))
    return pts, ts


class Pen:
    """Collects the dense timed pen path, stroke by stroke."""

    def __init__(self):
        self.strokes = []  # list of list of (x, y, t)
        self.cur = None
        self.t = 0.0

    def down(self, x, y):
        self.cur = [(x, y, self.t)]
        self.strokes.append(self.cur)

    def up(self, gap):
        self.cur = None
        self.t += gap

    def pos(self):
        p = self.cur[-1]
        return p[0], p[1]

    def hold(self, dur):
        x, y = self.pos()
        n = max(2, int(dur / 0.004))
        t0 = self.t
        for i in range(1, n + 1):
            self.cur.append((x, y, t0 + dur * i / n))
        self.t = t0 + dur

    def draw(self, world_segments, dur, rng):
        beta = rng.uniform(0.12, 0.33)
        eps = rng.uniform(0.12, 0.4)
        timed = [timed_segment(seg, rng, beta, eps) for seg in world_segments]
        total = sum(ts[-1] for _, ts in timed) or 1e-9
        t0 = self.t
        for pts, ts in timed:
            for (x, y), tt in zip(pts[1:], ts[1:]):
                self.cur.append((x, y, t0 + tt / total * dur))
            t0 += ts[-1] / total * dur
        self.t = t0


def to_world(segments, x0, y_start, y_end, direction):
    """Local segments -> world, with the start/end heights blended in (hover / dip)."""
    flat = []
    for seg in segments:
        if isinstance(seg, tuple) and seg[0] == "loops":
            _, base, u0, u1, world, r, roundness, L = seg
            local = [s * direction for s in world]  # mirroring reverses the turning sense
            flat.append(add_loops(base, u0, u1, local, r, roundness, L))
        else:
            flat.append(seg)
    n_all = sum(len(s) for s in flat)
    out, k = [], 0
    for seg in flat:
        ws = []
        for (x, y) in seg:
            f = k / max(1, n_all - 1)
            ws.append((x0 + direction * x, y + y_start * (1 - f) + y_end * f))
            k += 1
        out.append(ws)
    return out


# ----------------------------------------------------------------------------- devices

class Device:
    def __init__(self, rng):
        self.kind = "mouse60" if rng.random() < 0.5 else "tablet"
        if self.kind == "mouse60":
            self.rate = 60.0
            self.pixel = rng.uniform(0.002, 0.006)
            self.event_mode = rng.random() < 0.6  # events only on movement
            self.jitter = 0.003
        else:
            self.rate = rng.uniform(120, 200)
            self.pixel = 0.0002
            self.event_mode = False
            self.jitter = 0.0008
        self.ox, self.oy = rng.uniform(0, self.pixel), rng.uniform(0, self.pixel)
        # tremor: a few fast sinusoids + a slow drift
        amp = rng.uniform(0.0003, 0.0015)
        self.trem = [(amp * rng.uniform(0.5, 1), rng.uniform(6, 12), rng.uniform(0, 6.3), rng.uniform(0, 6.3))
                     for _ in range(3)]
        damp = rng.uniform(0.0005, 0.003)
        self.drift = [(damp, rng.uniform(0.5, 2.0), rng.uniform(0, 6.3), rng.uniform(0, 6.3))]
        self.phase = rng.uniform(0, 1 / self.rate)
        self.rng = rng

    def noise(self, t):
        dx = dy = 0.0
        for a, f, p1, p2 in self.trem + self.drift:
            dx += a * math.sin(2 * math.pi * f * t + p1)
            dy += a * math.sin(2 * math.pi * f * t * 1.07 + p2)
        return dx, dy

    def quant(self, v, o):
        return round((v - o) / self.pixel) * self.pixel + o

    def sample(self, stroke):
        """Samples one dense timed stroke at the device clock."""
        ts = [p[2] for p in stroke]
        t_start, t_end = ts[0], ts[-1]
        k = math.ceil((t_start - self.phase) * self.rate)
        times = []
        while True:
            tk = self.phase + k / self.rate
            if tk > t_end:
                break
            times.append(tk)
            k += 1
        if not times or times[0] > t_start + 1e-9:
            times.insert(0, t_start)
        if times[-1] < t_end - 1e-6:
            times.append(t_end)
        out = []
        j = 0
        last_t = -1.0
        for i, tk in enumerate(times):
            while j < len(ts) - 2 and ts[j + 1] < tk:
                j += 1
            ta, tb = ts[j], ts[j + 1] if j + 1 < len(ts) else ts[j]
            f = 0.0 if tb <= ta else min(1.0, max(0.0, (tk - ta) / (tb - ta)))
            xa, ya, _ = stroke[j]
            xb, yb, _ = stroke[min(j + 1, len(stroke) - 1)]
            x, y = xa + (xb - xa) * f, ya + (yb - ya) * f
            nx, ny = self.noise(tk)
            x, y = self.quant(x + nx, self.ox), self.quant(y + ny, self.oy)
            tr = tk + (self.rng.uniform(-self.jitter, self.jitter) if 0 < i < len(times) - 1 else 0.0)
            tr = max(tr, last_t)
            tr = round(tr, 4)
            if tr < last_t:
                tr = last_t
            last_t = tr
            pt = [round(x, 4), round(y, 4), tr]
            if self.event_mode and out and 0 < i < len(times) - 1 and pt[0] == out[-1][0] and pt[1] == out[-1][1]:
                continue
            out.append(pt)
        return out


# ----------------------------------------------------------------------------- doodles

def pick(rng, items):
    tot = sum(w for _, w in items)
    r = rng.uniform(0, tot)
    for name, w in items:
        r -= w
        if r <= 0:
            return name
    return items[-1][0]


def make_doodle(rng, only=None):
    dev = Device(rng)
    n = rng.randint(1, 8)
    weights = [(k, w) for k, w in GESTURE_WEIGHTS if not only or k in only or (k == "jumparc" and ("jump" in only or "leap" in only))]
    main_dir = 1 if rng.random() < 0.8 else -1
    pen = Pen()
    x = rng.uniform(-1.0, 1.0)
    pen.down(x, rng.uniform(0.0, 0.02))
    expected = []
    prev_type = None  # type of the previous motion (for jump / leap)
    prev_kind = None
    for gi in range(n):
        kind = pick(rng, weights)
        # two ground strokes in a row need a pause between them, else they are one stroke
        junction = "first" if gi == 0 else None
        if gi > 0:
            r = rng.random()
            if prev_kind in ("shuffle", "slide") and (kind in ("shuffle", "slide") or r < 0.6):
                junction = "ground_pause"
            elif r < 0.14:
                junction = "stand_hold"
            elif r < 0.22:
                junction = "stand_lift"
            elif r < 0.40:
                junction = "penlift"
            elif r < 0.62:
                junction = "hesitate"
            else:
                junction = "cursive"
        # --- junction
        if junction in ("stand_hold", "stand_lift"):
            dur = rng.uniform(0.65, 1.5)
            if junction == "stand_hold":
                pen.hold(dur)
            else:
                px, py = pen.pos()
                pen.up(dur)
                pen.down(px + rng.uniform(-0.01, 0.01), rng.uniform(0.0, 0.02))
            expected.append({"type": "stand", "accept": ["stand"], "direction": None,
                             "kind": "stand", "tags": {"junction": junction}, "info": {"pause": round(dur, 3)}})
            prev_type = "stand"
        elif junction == "ground_pause":
            pen.hold(rng.uniform(0.28, 0.42))
        elif junction == "penlift":
            px, py = pen.pos()
            pen.up(rng.uniform(0.06, 0.35))
            pen.down(px + rng.uniform(-0.015, 0.015), rng.uniform(0.0, 0.025))
        elif junction == "hesitate":
            pen.hold(rng.uniform(0.04, 0.2))
        # --- direction
        if kind in ("butterfly", "flip_twist", "tuck_jump", "stomp_in_place"):
            direction = 1
        else:
            direction = main_dir if rng.random() < 0.85 else -main_dir
        if kind in ("stomp_in_place", "tuck_jump"):
            direction = 1
        segs, info = make_gesture(kind, rng, direction)
        # expected type
        if kind == "jumparc":
            if prev_type in WALKING_STEPS or prev_type == "leap":
                accept = ["leap"]
            elif prev_type in AMBIGUOUS_BEFORE_JUMP:
                accept = ["jump", "leap"]
            else:
                accept = ["jump"]
            etype = accept[0]
        else:
            etype = kind
            accept = [kind]
        # duration: 0.25..2 s, longer for the bigger / loopier gestures
        complexity = {"front_flip": 1.5, "back_flip": 1.5, "flip_twist": 1.8, "butterfly": 1.4,
                      "front_handspring": 1.4, "moonwalk": 1.3, "slide": 1.2}.get(kind, 1.0)
        if info.get("loops") == 2:
            complexity *= 1.25
        dur = math.exp(rng.uniform(math.log(0.25), math.log(2.0))) * complexity
        dur = min(max(dur, 0.25 * complexity), 2.5)
        # and no faster than a hand moves: 1.5-4 m/s on average (at 2-6 mm a pixel)
        plen = sum(math.hypot(b[0] - a[0], b[1] - a[1]) for seg in to_world(segs, 0, 0, 0, 1)
                   for a, b in zip(seg, seg[1:]))
        dur = max(dur, plen / rng.uniform(1.5, 4.0))
        px, py = pen.pos()
        y_end = rng.uniform(-0.015, 0.04) if rng.random() < 0.85 else 0.0
        if kind in ("shuffle", "slide"):  # along the ground: it ends low
            y_end = min(y_end, 0.02)
            info["end_y"] = y_end
        world = to_world(segs, px, py, y_end, direction)
        t0 = pen.t
        pen.draw(world, dur, rng)
        speed = "fast" if dur < 0.5 else ("slow" if dur > 1.2 else "medium")
        e = {"type": etype, "accept": accept,
             "direction": None if etype in NO_DIRECTION or etype not in BACKWARD | {"jump", "leap"} else ("forward" if direction > 0 else "backward"),
             "kind": kind, "t0": round(t0, 3), "t1": round(pen.t, 3),
             "tags": {"junction": junction, "speed": speed, "dir": "fwd" if direction > 0 else "bwd"},
             "info": {k: (round(v, 3) if isinstance(v, float) else v) for k, v in info.items()}}
        if kind in ("front_flip", "back_flip"):
            e["rotations"] = info["loops"]
        expected.append(e)
        prev_type = etype
        prev_kind = kind
    motion = [dev.sample(s) for s in pen.strokes]
    motion = [s for s in motion if len(s) >= 2]
    sketch = {"format": "motion-doodle", "version": 1, "vocabulary": "human",
              "character": {"preset": "human"}, "motion": motion}
    profile = {"device": dev.kind, "pixel_mm": round(dev.pixel * 1000, 2), "rate": round(dev.rate),
               "event_mode": dev.event_mode}
    return sketch, expected, profile


# ----------------------------------------------------------------------------- scoring

def align(expected, got):
    """Levenshtein alignment of expected motions to recognised motion types."""
    n, m = len(expected), len(got)
    D = [[0] * (m + 1) for _ in range(n + 1)]
    for i in range(1, n + 1):
        D[i][0] = i
    for j in range(1, m + 1):
        D[0][j] = j
    for i in range(1, n + 1):
        for j in range(1, m + 1):
            c = 0 if got[j - 1] in expected[i - 1]["accept"] else 1
            D[i][j] = min(D[i - 1][j - 1] + c, D[i - 1][j] + 1, D[i][j - 1] + 1)
    i, j, pairs = n, m, []
    while i > 0 or j > 0:
        if i > 0 and j > 0 and D[i][j] == D[i - 1][j - 1] + (0 if got[j - 1] in expected[i - 1]["accept"] else 1):
            pairs.append((i - 1, j - 1)); i -= 1; j -= 1
        elif i > 0 and D[i][j] == D[i - 1][j] + 1:
            pairs.append((i - 1, None)); i -= 1
        else:
            pairs.append((None, j - 1)); j -= 1
    return pairs[::-1]


def run_doodle(binary, path):
    for attempt in range(30):
        if os.path.exists(binary):
            break
        time.sleep(10)
    p = subprocess.run([binary, "recognize", "--json", path], capture_output=True, text=True, timeout=60)
    try:
        out = json.loads(p.stdout)
    except ValueError:
        out = {"error": {"message": "no JSON (rc %d): %s" % (p.returncode, p.stderr.strip()[:200])}}
    return p.returncode, out


def tokens_string(out):
    return "".join(t.get("token", "?") for t in out.get("tokens", []))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--n", type=int, default=300)
    ap.add_argument("--seed", type=int, default=1)
    here = os.path.dirname(os.path.abspath(__file__))
    ap.add_argument("--doodle", default=os.path.join(here, "..", "..", "build", "bin", "doodle"))
    ap.add_argument("--save-failures", metavar="DIR")
    ap.add_argument("--write", metavar="DIR", help="only write the corpus")
    ap.add_argument("--only", help="comma-separated gesture kinds to draw (jumparc for jump/leap)")
    ap.add_argument("--show", type=int, default=15, help="failing doodles to print")
    ap.add_argument("--min-correct", type=float, default=0.0, metavar="PCT",
                    help="exit 1 when fewer gestures than this percentage come out right (the ctest floor)")
    args = ap.parse_args()
    binary = os.path.abspath(args.doodle)
    only = set(args.only.split(",")) if args.only else None
    rng = random.Random(args.seed)
    tmp = args.write or tempfile.mkdtemp(prefix="motion_corpus_")
    os.makedirs(tmp, exist_ok=True)
    if args.save_failures:
        os.makedirs(args.save_failures, exist_ok=True)

    per_motion = collections.Counter()
    per_motion_ok = collections.Counter()
    per_tag = collections.Counter()
    per_dir = collections.Counter()
    per_dir_ok = collections.Counter()
    per_tag_ok = collections.Counter()
    confusions = collections.Counter()
    doodles_ok = 0
    dir_errors = collections.Counter()
    rot_errors = collections.Counter()
    errors = 0
    fails = []
    for idx in range(args.n):
        sketch, expected, profile = make_doodle(rng, only)
        name = "d%04d" % idx
        path = os.path.join(tmp, name + ".json")
        with open(path, "w") as f:
            json.dump(sketch, f, separators=(",", ":"))
        with open(os.path.join(tmp, name + ".expected.json"), "w") as f:
            json.dump({"profile": profile, "expected": expected}, f, indent=1)
        if args.write:
            continue
        rc, out = run_doodle(binary, path)
        if rc != 0 or "error" in out:
            errors += 1
        got = [m.get("type", "?") for m in out.get("motions", [])]
        pairs = align(expected, got)
        all_ok = True
        for ei, gj in pairs:
            if ei is None:
                confusions[("(extra)", got[gj])] += 1
                all_ok = False
                continue
            e = expected[ei]
            ok = gj is not None and got[gj] in e["accept"]
            g = out["motions"][gj] if gj is not None else None
            if ok and e["direction"] and e["type"] in BACKWARD | {"jump", "leap"}:
                if g.get("direction") != e["direction"]:
                    ok = False
                    dir_errors[e["type"]] += 1
            if ok and "rotations" in e and g.get("rotations") != e["rotations"]:
                rot_errors[e["type"]] += 1  # reported separately, not counted as wrong
            key = e["type"] if e["kind"] != "jumparc" or len(e["accept"]) == 1 else "jump|leap"
            if e["info"].get("long_low"):
                key += "(long_low)"
            per_motion[key] += 1
            if e["type"] in BACKWARD:
                per_dir["%s/%s" % (e["type"], e["tags"]["dir"])] += 1
                if ok:
                    per_dir_ok["%s/%s" % (e["type"], e["tags"]["dir"])] += 1
            tags = ["device=" + profile["device"]] + ["%s=%s" % kv for kv in e["tags"].items()]
            for t in tags:
                per_tag[t] += 1
            if ok:
                per_motion_ok[key] += 1
                for t in tags:
                    per_tag_ok[t] += 1
            else:
                all_ok = False
                confusions[(e["type"], (got[gj] if gj is not None else "(missing)") +
                            ("" if gj is None or got[gj] in e["accept"] else "") +
                            (" [dir]" if gj is not None and got[gj] in e["accept"] else ""))] += 1
        if all_ok:
            doodles_ok += 1
        else:
            fails.append((name, expected, got, out, profile))
            if args.save_failures:
                base = os.path.join(args.save_failures, name)
                with open(base + ".json", "w") as f:
                    json.dump(sketch, f, separators=(",", ":"))
                with open(base + ".expected.json", "w") as f:
                    json.dump({"profile": profile, "expected": expected, "got": got,
                               "tokens": tokens_string(out), "recognize": out}, f, indent=1)
    if args.write:
        print("wrote %d doodles to %s" % (args.n, tmp))
        return 0
    tot = sum(per_motion.values())
    ok = sum(per_motion_ok.values())
    print("doodle: %s   corpus: %s   seed %d   n %d" % (binary, tmp, args.seed, args.n))
    print("doodles fully right: %d/%d = %.1f%%   gestures right: %d/%d = %.1f%%   recognize errors: %d"
          % (doodles_ok, args.n, 100.0 * doodles_ok / max(1, args.n), ok, tot, 100.0 * ok / max(1, tot), errors))
    print("\nper motion (type and, for motions with a backward variant, direction):")
    for k in sorted(per_motion, key=lambda k: per_motion_ok[k] / per_motion[k]):
        print("  %-22s %4d/%-4d %5.1f%%" % (k, per_motion_ok[k], per_motion[k], 100.0 * per_motion_ok[k] / per_motion[k]))
    print("\nper motion and drawing direction:")
    for k in sorted(per_dir):
        print("  %-22s %4d/%-4d %5.1f%%" % (k, per_dir_ok[k], per_dir[k], 100.0 * per_dir_ok[k] / per_dir[k]))
    print("\nper profile (gesture accuracy):")
    for k in sorted(per_tag):
        print("  %-26s %4d/%-4d %5.1f%%" % (k, per_tag_ok[k], per_tag[k], 100.0 * per_tag_ok[k] / per_tag[k]))
    print("\ntop confusions (expected -> got):")
    for (a, b), c in confusions.most_common(25):
        print("  %4d  %s -> %s" % (c, a, b))
    if dir_errors:
        print("\ndirection errors (right type, wrong direction):", dict(dir_errors))
    if rot_errors:
        print("rotation-count mismatches on otherwise right flips (not counted as wrong):", dict(rot_errors))
    print("\nfailing doodles (first %d):" % args.show)
    for name, expected, got, out, profile in fails[:args.show]:
        print("  %s %s exp=%s got=%s tokens=%s words=%s" % (
            name, profile["device"], [e["type"] if len(e["accept"]) == 1 else "jump|leap" for e in expected], got,
            tokens_string(out), [m.get("word") for m in out.get("motions", [])]))
    if args.save_failures:
        print("\nfailing cases written to %s (NAME.json sketch, NAME.expected.json expected/got/recognize)"
              % os.path.abspath(args.save_failures))
    if errors or 100.0 * ok / max(1, tot) < args.min_correct:
        print("FAIL: %.1f%% of gestures right (at least %.1f%% wanted), %d recognize errors"
              % (100.0 * ok / max(1, tot), args.min_correct, errors))
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
