#!/usr/bin/env python3
"""Corpus C: a third, independent motion-doodle generator and evaluation for `doodle recognize`.

Written from the outside contract (CONTRACT.md, "The core gestures") and the paper only; it does
not reuse the other corpora's generators or the recognizer's sources.

Each doodle is 3-8 core gestures (walk, tiptoe, stomp_walk, stiff_walk, shuffle, slide,
stomp_in_place, jump, leap, front_flip, back_flip, stand) drawn in one or several pen strokes,
or a scribble that must not be read as motions. Every gesture is drawn from one of several shape
families, timed with bell-shaped speed profiles (2/3 power law slowing in curves, stops at
corners, mid-air hesitations, pauses on the ground), and made sloppy (hooks, overshoot, start
above/below the ground, drift). The clean shape of every gesture is checked against the rules
(heights, lengths and apex ratios away from the thresholds, loops that really loop, round tops
that are not flat) before it is used. Then an input profile samples it (tablet, touch, mouse at
60/125 Hz on three zooms, shaky hand).

Usage: doodle_corpus_c.py [--doodle BIN] [--n N] [--seed S] [--profile P|all]
                          [--save-failures DIR] [--scribbles FRACTION] [--jobs 2]
Python 3 standard library only.
"""
import argparse
import concurrent.futures
import json
import math
import os
import random
import struct
import subprocess
import sys
import tempfile
import zlib

H_WALK = 0.40
D_MAXSTEP = 1.00
STAND = 0.5
TIPTOE_A = 0.35
STOMP_A = 0.65

# seconds a gesture takes to draw (the animation replays the drawing's timing)
DURATIONS = {"walk": (0.25, 0.7), "tiptoe": (0.25, 0.7), "stomp_walk": (0.25, 0.7),
             "stiff_walk": (0.3, 0.8), "shuffle": (0.2, 0.6), "slide": (0.4, 1.2),
             "stomp_in_place": (0.25, 0.6), "jump": (0.45, 1.2), "leap": (0.45, 1.2),
             "front_flip": (0.8, 1.8), "back_flip": (0.8, 1.8)}
STEPS = ("walk", "tiptoe", "stomp_walk", "stiff_walk")
FEET_APART = STEPS + ("leap",)          # a jump arc after these is a leap
NO_DIR = ("stand", "stomp_in_place")
PROFILES = ("tablet", "touch", "mouse60", "mouse125", "shaky")
ZOOMS = (0.002, 0.005, 0.009)           # metres per mouse pixel


# ----------------------------------------------------------------------------- geometry helpers
def mj(t):
    """Minimum-jerk position profile 0..1."""
    t = min(1.0, max(0.0, t))
    return t * t * t * (10 - 15 * t + 6 * t * t)


def resample(pts, step=0.004):
    out = [pts[0]]
    for a, b in zip(pts, pts[1:]):
        d = math.hypot(b[0] - a[0], b[1] - a[1])
        n = max(1, int(math.ceil(d / step)))
        for k in range(1, n + 1):
            u = k / n
            out.append((a[0] + (b[0] - a[0]) * u, a[1] + (b[1] - a[1]) * u))
    return out


def length(pts):
    return sum(math.hypot(b[0] - a[0], b[1] - a[1]) for a, b in zip(pts, pts[1:]))


def catmull_rom(ctrl, per=40):
    """Centripetal Catmull-Rom through ctrl (endpoints duplicated)."""
    P = [ctrl[0]] + list(ctrl) + [ctrl[-1]]
    out = []
    for i in range(1, len(P) - 2):
        p0, p1, p2, p3 = P[i - 1], P[i], P[i + 1], P[i + 2]

        def tj(ti, a, b):
            return ti + max(1e-6, math.hypot(b[0] - a[0], b[1] - a[1])) ** 0.5
        t0 = 0.0
        t1 = tj(t0, p0, p1)
        t2 = tj(t1, p1, p2)
        t3 = tj(t2, p2, p3)
        for k in range(per):
            t = t1 + (t2 - t1) * k / per
            def lerp(a, b, ta, tb):
                if tb - ta < 1e-9:
                    return a
                w = (t - ta) / (tb - ta)
                return (a[0] + (b[0] - a[0]) * w, a[1] + (b[1] - a[1]) * w)
            a1 = lerp(p0, p1, t0, t1); a2 = lerp(p1, p2, t1, t2); a3 = lerp(p2, p3, t2, t3)
            b1 = lerp(a1, a2, t0, t2); b2 = lerp(a2, a3, t1, t3)
            out.append(lerp(b1, b2, t1, t2))
    out.append(ctrl[-1])
    return out


def arc_stats(pts):
    """height, length (chord in x), alpha, flat-top fraction of a ground-to-ground arc (+x)."""
    x0, x1 = pts[0][0], pts[-1][0]
    base = min(pts[0][1], pts[-1][1])
    i = max(range(len(pts)), key=lambda k: pts[k][1])
    h = pts[i][1]
    L = x1 - x0
    alpha = (pts[i][0] - x0) / L if abs(L) > 1e-9 else 0.5
    # flat-top: fraction of the x-length where the pen is within 5 % of the height below the top
    band = h - 0.05 * (h - base)
    xs = [p[0] for p in pts if p[1] >= band]
    flat = (max(xs) - min(xs)) / L if L > 0 else 0
    return h, L, alpha, flat


def apex_round(pts, reach, max_deg=40.0, above=0.5):
    """The top is round, not a corner: wherever the pen is above `above` of the height, the
    chords `reach` before and after a point differ by less than max_deg (a corner, or a top so
    tight that it turns like one, turns far more within a few centimetres)."""
    import bisect
    h = max(p[1] for p in pts)
    S = [0.0]
    for a, b in zip(pts, pts[1:]):
        S.append(S[-1] + math.hypot(b[0] - a[0], b[1] - a[1]))
    for i in range(0, len(pts), 2):
        if pts[i][1] < above * h or S[i] < reach or S[i] > S[-1] - reach:
            continue
        j = bisect.bisect_left(S, S[i] - reach)
        k = bisect.bisect_left(S, S[i] + reach)
        a1 = math.atan2(pts[i][1] - pts[j][1], pts[i][0] - pts[j][0])
        a2 = math.atan2(pts[k][1] - pts[i][1], pts[k][0] - pts[i][0])
        if abs(math.degrees((a2 - a1 + math.pi) % (2 * math.pi) - math.pi)) >= max_deg:
            return False
    return True


def apex_clear(pts, kind):
    """Where the apex lies must not depend on a few millimetres: every point within
    max(1.2 cm, 8 % of the height) of the top lies inside the apex-ratio class of `kind` (a walk:
    that stretch centred, 0.4-0.6)."""
    x0, L = pts[0][0], pts[-1][0] - pts[0][0]
    h = max(p[1] for p in pts)
    band = h - max(0.012, 0.08 * h)
    fr = [(p[0] - x0) / L for p in pts if p[1] >= band]
    if kind == "walk":
        return 0.2 <= min(fr) and max(fr) <= 0.8 and 0.4 <= sum(fr) / len(fr) <= 0.6
    return max(fr) <= 0.34 if kind == "tiptoe" else min(fr) >= 0.66


# ----------------------------------------------------------------------------- gesture shapes
# All shapes are built travelling +x from (0, 0); placement mirrors them for backward travel.
def arc_shape(rng, L, h, alpha, fam):
    if fam == "sine":
        p = rng.uniform(0.75, 1.5)
        pts = []
        for k in range(161):
            u = k / 160
            w = 0.5 * u / alpha if u < alpha else 0.5 + 0.5 * (u - alpha) / (1 - alpha)
            pts.append((L * u, h * math.sin(math.pi * w) ** p))
    elif fam == "ellipse":
        e1, e2 = rng.uniform(0.8, 1.3), rng.uniform(0.8, 1.3)
        pts = []
        for k in range(81):
            th = math.pi / 2 * k / 80
            pts.append((alpha * L * (1 - math.cos(th) ** e1), h * math.sin(th) ** e2))
        for k in range(1, 81):
            th = math.pi / 2 * k / 80
            pts.append((alpha * L + (1 - alpha) * L * math.sin(th) ** e1, h * math.cos(th) ** e2))
    elif fam == "minjerk":
        # two minimum-jerk point-to-point strokes through the apex via-point; y leads x on the
        # rise and lags it on the fall, so the stroke leaves and meets the ground steeply.
        q1, q2 = rng.uniform(0.45, 0.8), rng.uniform(0.45, 0.8)
        pts = []
        for k in range(81):
            t = k / 80
            pts.append((alpha * L * mj(t), h * mj(t ** q1)))
        for k in range(1, 81):
            t = k / 80
            pts.append((alpha * L + (1 - alpha) * L * mj(t), h * (1 - mj(t ** (1 / q2)))))
    elif fam == "parabola":
        pts = []
        for k in range(161):
            u = k / 160
            side = alpha if u < alpha else 1 - alpha
            pts.append((L * u, h * (1 - ((u - alpha) / side) ** 2)))
    else:  # catmull: spline through jittered control points
        a1 = alpha * rng.uniform(0.3, 0.6)
        a2 = alpha + (1 - alpha) * rng.uniform(0.4, 0.7)
        ctrl = [(0, 0), (a1 * L, h * rng.uniform(0.55, 0.85)), (alpha * L, h),
                (a2 * L, h * rng.uniform(0.55, 0.85)), (L, 0)]
        ctrl = [ctrl[0]] + [(x + rng.gauss(0, 0.01 * L), y) for x, y in ctrl[1:-1]] + [ctrl[-1]]
        pts = catmull_rom(ctrl)
    return resample(pts)


ARC_FAMILIES = ("sine", "ellipse", "minjerk", "parabola", "catmull")


def wobble(rng, pts, amp):
    """Slow hand drift perpendicular to the stroke (a few mm)."""
    if amp <= 0 or len(pts) < 3:
        return pts
    Ltot = length(pts) or 1
    f1, f2 = rng.uniform(0.5, 1.5), rng.uniform(1.5, 3)
    ph1, ph2 = rng.uniform(0, 6.3), rng.uniform(0, 6.3)
    out, s = [pts[0]], 0.0
    for i in range(1, len(pts) - 1):
        a, b = pts[i - 1], pts[i + 1]
        s += math.hypot(pts[i][0] - pts[i - 1][0], pts[i][1] - pts[i - 1][1])
        u = s / Ltot
        d = amp * math.sin(math.pi * u) * (math.sin(2 * math.pi * f1 * u + ph1) + 0.5 * math.sin(2 * math.pi * f2 * u + ph2))
        tx, ty = b[0] - a[0], b[1] - a[1]
        n = math.hypot(tx, ty) or 1
        out.append((pts[i][0] - ty / n * d, pts[i][1] + tx / n * d))
    out.append(pts[-1])
    return out


def add_loops(rng, base, sense, n_rot):
    """Splice n_rot loops (sense +1 CCW, -1 CW, in the local +x frame) near the arc's top.
    Returns (pts, info) or None if the loop came out wrong."""
    xs = [p[0] for p in base]
    L = xs[-1] - xs[0]
    frac = rng.uniform(0.35, 0.65)
    i_c = min(range(len(base)), key=lambda k: abs(base[k][0] - frac * L))
    rn = rng.uniform(0.10, 0.38)
    rt = rn * rng.uniform(0.6, 1.3)                 # tightness / aspect
    tilt = rng.uniform(-0.4, 0.4)
    spiral = rng.uniform(-0.35, 0.35)               # loops growing or shrinking as drawn
    adv = rng.uniform(0.0, 1.2) * rt * n_rot        # base travelled during the loop(s)
    # find i1, i2 around i_c spanning `adv` of x
    i1 = i_c
    while i1 > 1 and base[i_c][0] - base[i1][0] < adv / 2:
        i1 -= 1
    i2 = i_c
    while i2 < len(base) - 2 and base[i2][0] - base[i_c][0] < adv / 2:
        i2 += 1
    a, b = base[max(0, i_c - 3)], base[min(len(base) - 1, i_c + 3)]
    ang = math.atan2(b[1] - a[1], b[0] - a[0]) + tilt
    T = (math.cos(ang), math.sin(ang))
    N = (-T[1], T[0])
    loop = []
    M = 90 * n_rot
    for k in range(1, M):
        w = k / M
        phi = 2 * math.pi * n_rot * w
        j = i1 + (i2 - i1) * w
        jj = int(j); fr = j - jj
        q0, q1 = base[jj], base[min(jj + 1, len(base) - 1)]
        Q = (q0[0] + (q1[0] - q0[0]) * fr, q0[1] + (q1[1] - q0[1]) * fr)
        g = 1 + spiral * (w - 0.5)
        ex = rt * g * math.sin(phi)
        ey = sense * rn * g * (1 - math.cos(phi))
        loop.append((Q[0] + ex * T[0] + ey * N[0], Q[1] + ex * T[1] + ey * N[1]))
    pre = resample(base[:i1 + 1])
    mid = resample([base[i1]] + loop + [base[i2]])
    pts = pre + mid[1:] + resample(base[i2:])[1:]
    j1, j2 = len(pre) - 1, len(pre) + len(mid) - 2
    # checks: the loop part must enclose area of the right sign, turn back in x, stay well above ground
    lp = [base[i1]] + loop + [base[i2]]
    area = 0.5 * sum(p[0] * q[1] - q[0] * p[1] for p, q in zip(lp, lp[1:] + lp[:1]))
    far, back = -1e9, 0.0
    for p in lp:
        far = max(far, p[0])
        back = max(back, far - p[0])
    low = min(p[1] for p in lp)
    ok = (area * sense > 0.5 * rn * rt * n_rot) and back > 0.08 and low > 0.50
    info = {"loop_r": round(rn, 3), "loop_rt": round(rt, 3), "loop_at": round(frac, 2),
            "loop_side": "above" if sense > 0 else "below", "loop_low": round(low, 3),
            "spiral": round(spiral, 2)}
    return (pts, info, j1, j2) if ok else None


def make_gesture(rng, kind, rot=1, d=1):
    """Clean shape (local +x frame), pieces for timing, and the parameters drawn. Retries until the
    shape is unambiguous under the contract's rules."""
    for _ in range(5000):
        info = {}
        if kind in ("walk", "tiptoe", "stomp_walk"):
            L = rng.uniform(0.2, 0.9)
            h = rng.uniform(0.10, 0.35)
            alpha = {"walk": (0.41, 0.59), "tiptoe": (0.12, 0.30), "stomp_walk": (0.72, 0.88)}[kind]
            alpha = rng.uniform(*alpha)
            fam = rng.choice(ARC_FAMILIES)
            pts = arc_shape(rng, L, h, alpha, fam)
            rh, rL, ra, flat = arc_stats(pts)
            lo, hi = {"walk": (0.39, 0.60), "tiptoe": (0.0, 0.315), "stomp_walk": (0.715, 1.0)}[kind]
            if not (0.10 <= rh < 0.36 and 0.18 < rL < 0.9 and lo <= ra <= hi and apex_clear(pts, kind)
                    and apex_round(pts, 0.03, 40.0)):
                continue
            info = {"family": fam, "L": round(rL, 3), "h": round(rh, 3), "alpha": round(ra, 3)}
            apex = max(range(len(pts)), key=lambda k: pts[k][1])
            return pts, [(0, apex, "smooth"), (apex, len(pts) - 1, "smooth")], info
        if kind in ("jump", "leap", "front_flip", "back_flip"):
            flip = kind.endswith("flip")
            if flip:
                L = rng.uniform(0.5, 2.5)
                h = rng.uniform(0.9, 1.9)
            elif rng.random() < 0.2:              # low but longer than d_maxstep
                h = rng.uniform(0.2, 0.34)
                L = rng.uniform(1.15, min(2.5, h / 0.12))
            else:
                L = rng.uniform(0.3, 2.5)
                h = rng.uniform(0.46, 1.7)
            alpha = rng.uniform(0.3, 0.7)
            fam = rng.choice(ARC_FAMILIES)
            pts = arc_shape(rng, L, h, alpha, fam)
            rh, rL, ra, flat = arc_stats(pts)
            if not ((rh > 0.45 or rL > 1.12) and flat < 0.3 and apex_round(pts, 0.05, 45.0)):   # a round top: not flat, not pointed
                continue
            info = {"family": fam, "L": round(rL, 3), "h": round(rh, 3), "alpha": round(ra, 3),
                    "flat_top": round(flat, 3)}
            if flip:
                # CW front, CCW back in the world; drawing backward mirrors the local frame
                sense = (-1 if kind == "front_flip" else 1) * d
                res = add_loops(rng, pts, sense, rot)
                if res is None:
                    continue
                pts, linfo, j1, j2 = res
                info.update(linfo)
                info["rotations"] = rot
                return pts, [(0, j1, "smooth"), (j1, j2, "smooth"), (j2, len(pts) - 1, "smooth")], info
            apex = max(range(len(pts)), key=lambda k: pts[k][1])
            return pts, [(0, apex, "smooth"), (apex, len(pts) - 1, "smooth")], info
        if kind == "stiff_walk":
            L = rng.uniform(0.2, 0.9)
            h = rng.uniform(0.1, 0.35)
            alpha = rng.uniform(0.35, 0.65)
            C = (alpha * L, h)
            bow1, bow2 = rng.uniform(-0.015, 0.015), rng.uniform(-0.015, 0.015)

            def side(a, b, bow):
                out = []
                for k in range(41):
                    u = k / 40
                    dx, dy = b[0] - a[0], b[1] - a[1]
                    off = bow * math.sin(math.pi * u) * math.hypot(dx, dy)
                    n = math.hypot(dx, dy)
                    out.append((a[0] + dx * u - dy / n * off, a[1] + dy * u + dx / n * off))
                return out
            r = side((0, 0), C, bow1)
            ov = rng.uniform(0.0, 0.012)
            if ov > 0.003:                       # overshoot past the corner, cut back into the fall
                d1 = (C[0] / math.hypot(*C), C[1] / math.hypot(*C))
                fd = (L - C[0], -C[1]); fn = math.hypot(*fd)
                O = (C[0] + d1[0] * ov, C[1] + d1[1] * ov)
                F = (C[0] + fd[0] / fn * ov * 1.5, C[1] + fd[1] / fn * ov * 1.5)
                r = r + [O]
                f = [F] + side(F, (L, 0), bow2)[1:]
            else:
                f = side(C, (L, 0), bow2)[1:]
            pts = resample(r + f)
            corner = len(resample(r)) - 1
            # both sides clearly diagonal (34 degrees or steeper: the paper's tokens call a line
            # within 30 degrees of horizontal flat, so a flatter V is no "inverted V" to them)
            a_up = math.degrees(math.atan2(h, alpha * L))
            a_dn = math.degrees(math.atan2(h, (1 - alpha) * L))
            if not (0.18 < L < 0.9 and a_up >= 34 and a_dn >= 34):
                continue
            info = {"family": "vee", "L": round(L, 3), "h": round(h, 3), "alpha": round(alpha, 3),
                    "overshoot": round(ov, 3), "side_deg": [round(a_up), round(a_dn)]}
            return pts, [(0, corner, "corner"), (corner, len(pts) - 1, "corner")], info
        if kind in ("shuffle", "slide"):
            L = rng.uniform(0.15, 0.88) if kind == "shuffle" else rng.uniform(1.12, 2.6)
            y0 = rng.uniform(-0.008, 0.015)
            slope = rng.uniform(-0.01, 0.01)
            sag = rng.uniform(-0.006, 0.006)
            pts = [(L * k / 60, y0 + slope * k / 60 + sag * math.sin(math.pi * k / 60)) for k in range(61)]
            pts = resample(pts)
            return pts, [(0, len(pts) - 1, "line")], {"family": "line", "L": round(L, 3), "y0": round(y0, 3)}
        if kind == "stomp_in_place":
            h = rng.uniform(0.12, 0.35)
            lean = rng.uniform(-0.04, 0.04)
            back = rng.uniform(-0.03, 0.03)
            top = (lean, h)
            up = [(top[0] * k / 30, h * k / 30) for k in range(31)]
            dn = [(top[0] + (back - top[0]) * k / 30, h * (1 - k / 30)) for k in range(1, 31)]
            pts = resample(up + dn)
            corner = len(resample(up)) - 1
            return pts, [(0, corner, "corner"), (corner, len(pts) - 1, "corner")], \
                {"family": "updown", "h": round(h, 3), "drift": round(back, 3)}
    raise RuntimeError("could not draw " + kind)


# ----------------------------------------------------------------------------- scribbles
def make_scribble(rng, kind, x0):
    if kind == "air_zigzag":
        # alternating high and low corners with steep sides, so every corner is sharp (a random
        # walk of corners can come out as a plain arc, which is no scribble)
        x = x0
        pts = [(x, rng.uniform(0.5, 0.8))]
        for k in range(rng.randint(6, 13)):
            x += rng.uniform(-0.08, 0.12)
            pts.append((x, rng.uniform(1.0, 1.5) if k % 2 == 0 else rng.uniform(0.5, 0.8)))
        return pts
    if kind == "ground_zigzag":
        pts = [(x0, 0.0)]; x = x0
        # starts and ends on the ground, but its valleys stay well above the ground (a junction
        # that dips low would fairly end a word: "low dips" split gestures)
        for k in range(rng.randint(6, 12)):
            x += rng.uniform(-0.2, 0.25)
            pts.append((x, rng.uniform(0.26, 0.38) if k % 2 else rng.uniform(0.45, 0.7)))
        pts.append((x + rng.uniform(0.05, 0.2), 0.0))
        return pts
    if kind == "tangle":
        cx, cy = x0 + 0.4, rng.uniform(0.6, 1.2)
        pts, ang = [], rng.uniform(0, 6.3)
        x, y = cx, cy
        for k in range(rng.randint(8, 14)):
            ang += rng.choice((-1, 1)) * rng.uniform(1.6, 2.8)   # sharp turns both ways
            d = rng.uniform(0.12, 0.35)
            x = min(max(x + d * math.cos(ang), cx - 0.4), cx + 0.4)
            y = min(max(y + d * math.sin(ang), cy - 0.3), cy + 0.4)
            pts.append((x, y))
        return pts
    if kind == "hatching":
        n = rng.randint(7, 14)
        sl = rng.uniform(0.5, 1.2)
        w, ln = rng.uniform(0.04, 0.1), rng.uniform(0.25, 0.6)
        y0 = rng.uniform(0.5, 1.0)
        pts = []
        for k in range(n):
            bx = x0 + k * w
            a, b = (bx, y0), (bx + ln * math.cos(sl), y0 + ln * math.sin(sl))
            pts += [a, b] if k % 2 == 0 else [b, a]
        return pts
    if kind == "star":
        r = rng.uniform(0.2, 0.5)
        cx, cy = x0 + r, rng.uniform(0.55, 0.9) + r
        rot = rng.uniform(0, 6.3)
        return [(cx + r * math.cos(rot + 4 * math.pi * k / 5), cy + r * math.sin(rot + 4 * math.pi * k / 5))
                for k in range(6)]
    # spiral (in the air, 2-4 turns, either way)
    turns = rng.uniform(2, 4); r = rng.uniform(0.2, 0.45)
    cx, cy = x0 + r, rng.uniform(0.55, 0.8) + r
    s = rng.choice((-1, 1))
    M = int(120 * turns)
    return [(cx + r * k / M * math.cos(s * 2 * math.pi * turns * k / M),
             cy + r * k / M * math.sin(s * 2 * math.pi * turns * k / M)) for k in range(M + 1)]


SCRIBBLES = ("air_zigzag", "ground_zigzag", "tangle", "hatching", "star", "spiral")


# ----------------------------------------------------------------------------- timing
def time_pieces(rng, pts, pieces, duration, t0):
    """Assign times along pts. Each piece is one point-to-point movement with a minimum-jerk
    (bell-shaped) speed profile in time, keeping a residual speed k at smooth joins and almost
    none at corners; the pen slows in tight curves (2/3 power law: distances are weighted by
    curvature before the profile is applied)."""
    T = [0.0] * len(pts)
    t = t0
    T[0] = t
    plan_w = []
    for (a, b, kind) in pieces:
        ww = 0.0
        for i in range(a + 1, b + 1):
            ww += math.hypot(pts[i][0] - pts[i - 1][0], pts[i][1] - pts[i - 1][1])
        plan_w.append(ww)
    for pi, (a, b, kind) in enumerate(pieces):
        if b <= a:
            continue
        w = [0.0]
        for i in range(a + 1, b + 1):
            ds = math.hypot(pts[i][0] - pts[i - 1][0], pts[i][1] - pts[i - 1][1])
            curv = 1.0
            if 0 < i < len(pts) - 1:
                p, q, r = pts[i - 1], pts[i], pts[i + 1]
                a1 = math.atan2(q[1] - p[1], q[0] - p[0]); a2 = math.atan2(r[1] - q[1], r[0] - q[0])
                dth = abs((a2 - a1 + math.pi) % (2 * math.pi) - math.pi)
                kap = dth / max(ds, 1e-6)
                curv = min(1.0, max(0.35, (3.0 / max(kap, 1e-6)) ** (1 / 3)))
            w.append(w[-1] + ds / curv)
        W = w[-1] or 1e-6
        k = rng.uniform(0.45, 0.85) if kind != "corner" else rng.uniform(0.0, 0.12)
        # the piece's share of the gesture's duration: by path length, stretched in tight curves
        Tp = duration * plan_w[pi] / (sum(plan_w) or 1) * (W / (plan_w[pi] or 1)) ** 0.5
        # invert f(tau) = (1-k) mj(tau) + k tau on a fine table
        M = 600
        tab = [(1 - k) * mj(j / M) + k * j / M for j in range(M + 1)]
        j = 0
        for n, i in enumerate(range(a + 1, b + 1), start=1):
            target = w[n] / W
            while j < M and tab[j + 1] < target:
                j += 1
            lo, hi = tab[j], tab[min(j + 1, M)]
            fr = 0.0 if hi - lo < 1e-12 else (target - lo) / (hi - lo)
            T[i] = t + Tp * min(1.0, (j + fr) / M)
        t = T[b]
    return T


# ----------------------------------------------------------------------------- doodle plan
def plan(rng):
    n = rng.randint(3, 8)
    weights = {"walk": 10, "tiptoe": 6, "stomp_walk": 6, "stiff_walk": 6, "shuffle": 6, "slide": 4,
               "stomp_in_place": 4, "jumparc": 10, "front_flip": 6, "back_flip": 6, "stand": 4}
    seq = []
    while len(seq) < n:
        names = list(weights)
        k = rng.choices(names, [weights[x] for x in names])[0]
        prev = seq[-1] if seq else None
        if k == "stand" and (prev is None or prev == "stand" or len(seq) == n - 1):
            continue
        if k == "jumparc":
            if prev == "stomp_in_place":       # neither feet-together nor a walking step: ambiguous
                continue
            k = "leap" if prev in FEET_APART else "jump"
        seq.append(k)
    return seq


def build_doodle(rng, profile, hesitation=0.25):
    """Returns strokes [[(x, y, t)]] (clean, before the input profile), the expected gestures
    and annotations for the plot."""
    seq = plan(rng)
    mixed = rng.random() < 0.2
    ddir = rng.choice((1, -1))
    slow = rng.uniform(0.8, 1.3) * (1.2 if profile == "shaky" else 1.0)   # this drawer's tempo
    hook_p = rng.uniform(0.2, 0.7)
    strokes, cur = [], []
    x, y, t = 0.0, rng.uniform(-0.01, 0.015), 0.0
    expected = []
    prev = None
    for gi, kind in enumerate(seq):
        if kind == "stand":
            dur = rng.uniform(0.75, 1.4)
            if cur and rng.random() < 0.6:          # held still on the ground
                cur.append((x, y, t + dur))
                expected.append({"type": "stand", "direction": None, "t0": t, "t1": t + dur,
                                 "x0": x, "x1": x, "info": {"how": "held"}})
            else:                                  # lifted that long
                if cur:
                    strokes.append(cur)
                cur = []
                expected.append({"type": "stand", "direction": None, "t0": t, "t1": t + dur,
                                 "x0": x, "x1": x, "info": {"how": "lifted"}})
                x += rng.uniform(-0.02, 0.02)
                y = rng.uniform(-0.01, 0.015)
            t += dur
            prev = kind
            continue
        d = ddir if not mixed else rng.choice((1, -1))
        rot = 2 if kind.endswith("flip") and rng.random() < 0.2 else 1
        pts, pieces, info = make_gesture(rng, kind, rot, d)
        # pauses and lifts between gestures
        if cur:
            if prev in ("shuffle", "slide") and kind in ("shuffle", "slide"):
                # two ground strokes in a row need a short pause (under stand) or a lift
                if rng.random() < 0.7:
                    p = rng.uniform(0.3, 0.42)
                    t += p
                    cur.append((x, y, t))
                    info["pause_before"] = round(p, 3)
                else:
                    strokes.append(cur); cur = []
                    t += rng.uniform(0.08, 0.3)
                    x += rng.uniform(-0.02, 0.02)
                    info["lift_before"] = True
            elif rng.random() < 0.25:                # several strokes: lift between gestures
                strokes.append(cur); cur = []
                t += rng.uniform(0.06, 0.3)
                x += rng.uniform(-0.02, 0.02)
                y = rng.uniform(-0.01, 0.015)
                info["lift_before"] = True
            elif rng.random() < 0.25:                # short pause on the ground
                p = rng.uniform(0.03, 0.2)
                t += p
                cur.append((x, y, t))
                info["pause_before"] = round(p, 3)
        # sloppy hand: ends a little above/below the ground, drift
        yend = rng.uniform(-0.012, 0.018)
        n = len(pts)
        pts = [(px, py + y * (1 - i / (n - 1)) + yend * i / (n - 1)) for i, (px, py) in enumerate(pts)]
        if kind not in ("shuffle", "slide", "stiff_walk", "stomp_in_place"):
            pts = wobble(rng, pts, rng.uniform(0.0, 0.004))
        dur = rng.uniform(*DURATIONS[kind]) * (1.5 if rot == 2 else 1.0) * slow
        T = time_pieces(rng, pts, pieces, dur, t)
        # mid-air hesitation
        if kind not in ("shuffle", "slide") and rng.random() < hesitation:
            i = rng.randint(n // 5, 4 * n // 5)
            if pts[i][1] > 0.06:
                hz = rng.uniform(0.04, 0.15)
                T = T[:i + 1] + [tt + hz for tt in T[i + 1:]]
                info["hesitation"] = round(hz, 3)
        wpts = [(x + d * px, py, tt) for (px, py), tt in zip(pts, T)]
        if not cur:
            if rng.random() < hook_p:                # pen-down hook
                hx, hy = rng.uniform(-0.008, 0.008), rng.uniform(-0.002, 0.008)
                cur.append((wpts[0][0] + hx, wpts[0][1] + hy, wpts[0][2] - 0.02))
                info["hook_down"] = True
            cur.extend(wpts)
        else:
            cur.extend(wpts[1:])
        label = kind
        expected.append({"type": kind, "direction": None if kind in NO_DIR else ("forward" if d > 0 else "backward"),
                         "rotations": rot if kind.endswith("flip") else None,
                         "t0": T[0], "t1": T[-1], "x0": wpts[0][0], "x1": wpts[-1][0], "info": info})
        x, y, t = wpts[-1][0], wpts[-1][1], T[-1]
        prev = label
    if cur:
        strokes.append(cur)
    # pen-up hooks at ends of strokes
    for s in strokes:
        if len(s) > 3 and rng.random() < hook_p:
            ex, ey, et = s[-1]
            s.append((ex + rng.uniform(-0.008, 0.008), ey + rng.uniform(-0.002, 0.008), et + 0.02))
    return strokes, expected


def build_scribble_doodle(rng, profile):
    kinds = [rng.choice(SCRIBBLES) for _ in range(rng.randint(1, 2))]
    strokes, t, x = [], 0.0, 0.0
    expected = []
    speed = rng.uniform(1.5, 4.0)
    for k in kinds:
        ctrl = make_scribble(rng, k, x)
        if k == "spiral":
            pts = resample(ctrl)
            pieces = [(0, len(pts) - 1, "smooth")]
        else:
            pts, pieces = [ctrl[0]], []
            for a, b in zip(ctrl, ctrl[1:]):
                seg = resample([a, b])
                i0 = len(pts) - 1
                pts += seg[1:]
                pieces.append((i0, len(pts) - 1, "corner"))
        T = time_pieces(rng, pts, pieces, length(pts) / speed, t)
        strokes.append([(px, py, tt) for (px, py), tt in zip(pts, T)])
        expected.append({"type": "scribble:" + k, "direction": None, "t0": T[0], "t1": T[-1],
                         "x0": min(p[0] for p in pts), "x1": max(p[0] for p in pts), "info": {}})
        t = T[-1] + rng.uniform(0.1, 0.3)
        x = max(p[0] for p in pts) + rng.uniform(0.3, 0.8)
    return strokes, expected


# ----------------------------------------------------------------------------- input profiles
def interp_stroke(s, tq):
    """Positions of stroke s at sorted times tq."""
    out, j = [], 0
    for t in tq:
        while j < len(s) - 2 and s[j + 1][2] < t:
            j += 1
        a, b = s[j], s[j + 1] if j + 1 < len(s) else s[j]
        dt = b[2] - a[2]
        w = 0.0 if dt <= 1e-12 else min(1.0, max(0.0, (t - a[2]) / dt))
        out.append((a[0] + (b[0] - a[0]) * w, a[1] + (b[1] - a[1]) * w, t))
    return out


def apply_profile(rng, strokes, profile, zoom):
    rate = {"tablet": 200, "touch": 120, "mouse60": 60, "mouse125": 125, "shaky": 150}[profile]
    out = []
    # shaky hand parameters (per doodle)
    f1, f2 = rng.uniform(4, 10), rng.uniform(4, 10)
    A = rng.uniform(0.003, 0.008)
    ph = [rng.uniform(0, 6.3) for _ in range(4)]
    dfx, dfy = rng.uniform(0.15, 0.5), rng.uniform(0.15, 0.5)
    dax, day = rng.uniform(0.0, 0.02), rng.uniform(0.0, 0.008)
    ox = rng.uniform(0, zoom)
    last_t = -1.0
    for s in strokes:
        t0, t1 = s[0][2], s[-1][2]
        n = max(2, int(math.floor((t1 - t0) * rate)) + 1)
        tq = []
        for k in range(n):
            tt = t0 + k / rate
            if profile == "touch":
                tt += rng.gauss(0, 0.002)
                if rng.random() < 0.03 and 0 < k < n - 1:
                    continue                      # dropped sample
            elif profile == "tablet":
                tt += rng.gauss(0, 0.0003)
            tq.append(min(max(tt, t0), t1))
        tq.sort()
        if tq[-1] < t1:
            tq.append(t1)
        pts = interp_stroke(s, tq)
        res = []
        for (x, y, t) in pts:
            if profile == "tablet":
                x += rng.gauss(0, 0.0006); y += rng.gauss(0, 0.0006)
            elif profile == "touch":
                x += rng.gauss(0, 0.0015); y += rng.gauss(0, 0.0015)
            elif profile == "shaky":
                g = 0.7 + 0.3 * math.sin(0.9 * t + ph[3])
                x += A * g * (math.sin(2 * math.pi * f1 * t + ph[0]) * 0.8 + 0.3 * math.sin(2 * math.pi * f2 * t + ph[1]))
                y += A * g * (math.sin(2 * math.pi * f1 * t + ph[2]) * 0.8 + 0.3 * math.sin(2 * math.pi * f2 * t + ph[0]))
                x += dax * math.sin(2 * math.pi * dfx * t + ph[1]) + rng.gauss(0, 0.0006)
                y += day * math.sin(2 * math.pi * dfy * t + ph[2]) + rng.gauss(0, 0.0006)
            else:  # mouse: quantized to pixels, events only when the pixel changes
                x = round((x - ox) / zoom) * zoom + ox
                y = round(y / zoom) * zoom
            t = max(t, last_t)
            last_t = t
            if profile.startswith("mouse") and res and abs(res[-1][0] - x) < 1e-9 and abs(res[-1][1] - y) < 1e-9:
                continue
            res.append((x, y, t))
        if profile.startswith("mouse") and res[-1][2] < pts[-1][2] and len(res) > 1:
            # the button-up event arrives at the end, at the last pixel
            res.append((res[-1][0], res[-1][1], pts[-1][2]))
        if len(res) >= 2:
            out.append([[round(x, 5), round(y, 5), round(t, 5)] for x, y, t in res])
    return out


# ----------------------------------------------------------------------------- scoring
def label(m):
    t = m.get("type")
    if t in NO_DIR or t == "unknown" or (t or "").startswith("scribble"):
        return t
    s = "%s/%s" % (t, "fwd" if m.get("direction") == "forward" else "bwd")
    if t.endswith("flip") and (m.get("rotations") or 1) != 1:
        s += "x%d" % m.get("rotations")
    return s


def align(a, b):
    n, m = len(a), len(b)
    D = [[0] * (m + 1) for _ in range(n + 1)]
    for i in range(n + 1):
        D[i][0] = i
    for j in range(m + 1):
        D[0][j] = j
    for i in range(1, n + 1):
        for j in range(1, m + 1):
            D[i][j] = min(D[i - 1][j] + 1, D[i][j - 1] + 1, D[i - 1][j - 1] + (a[i - 1] != b[j - 1]))
    pairs, i, j = [], n, m
    while i > 0 or j > 0:
        if i > 0 and j > 0 and D[i][j] == D[i - 1][j - 1] + (a[i - 1] != b[j - 1]):
            pairs.append((a[i - 1], b[j - 1])); i -= 1; j -= 1
        elif i > 0 and D[i][j] == D[i - 1][j] + 1:
            pairs.append((a[i - 1], None)); i -= 1
        else:
            pairs.append((None, b[j - 1])); j -= 1
    return pairs[::-1]


# ----------------------------------------------------------------------------- PNG plot
FONT = {  # 3x5 glyphs, rows top to bottom
    'a': "010101111101101", 'b': "110101110101110", 'c': "011100100100011", 'd': "110101101101110",
    'e': "111100110100111", 'f': "111100110100100", 'g': "011100101101011", 'h': "101101111101101",
    'i': "111010010010111", 'j': "001001001101010", 'k': "101101110101101", 'l': "100100100100111",
    'm': "101111111101101", 'n': "110101101101101", 'o': "010101101101010", 'p': "110101110100100",
    'q': "010101101110011", 'r': "110101110101101", 's': "011100010001110", 't': "111010010010010",
    'u': "101101101101111", 'v': "101101101101010", 'w': "101101111111101", 'x': "101101010101101",
    'y': "101101010010010", 'z': "111001010100111", '0': "111101101101111", '1': "010110010010111",
    '2': "110001010100111", '3': "110001010001110", '4': "101101111001001", '5': "111100110001110",
    '6': "011100111101111", '7': "111001010010010", '8': "111101111101111", '9': "111101111001110",
    '_': "000000000000111", '-': "000000111000000", '/': "001001010100100", '.': "000000000000010",
    '?': "110001010000010", ':': "000010000010000", '>': "100010001010100", ' ': "000000000000000",
}
PALETTE = [(31, 119, 180), (255, 127, 14), (44, 160, 44), (214, 39, 40), (148, 103, 189),
           (140, 86, 75), (227, 119, 194), (23, 190, 207)]


class Canvas:
    def __init__(self, w, h):
        self.w, self.h = w, h
        self.px = bytearray([255] * (w * h * 3))

    def dot(self, x, y, c, r=0):
        for yy in range(y - r, y + r + 1):
            for xx in range(x - r, x + r + 1):
                if 0 <= xx < self.w and 0 <= yy < self.h:
                    k = (yy * self.w + xx) * 3
                    self.px[k:k + 3] = bytes(c)

    def line(self, x0, y0, x1, y1, c, r=0, dash=0):
        n = int(max(abs(x1 - x0), abs(y1 - y0))) + 1
        for i in range(n + 1):
            if dash and (i // dash) % 2:
                continue
            u = i / n
            self.dot(int(round(x0 + (x1 - x0) * u)), int(round(y0 + (y1 - y0) * u)), c, r)

    def text(self, x, y, s, c, sc=2):
        for ch in s.lower():
            g = FONT.get(ch, FONT['?'])
            for r in range(5):
                for q in range(3):
                    if g[r * 3 + q] == '1':
                        for a in range(sc):
                            for b in range(sc):
                                self.dot(x + q * sc + a, y + r * sc + b, c)
            x += 4 * sc

    def png(self, path):
        raw = b"".join(b"\x00" + bytes(self.px[y * self.w * 3:(y + 1) * self.w * 3]) for y in range(self.h))

        def chunk(tag, data):
            return struct.pack(">I", len(data)) + tag + data + struct.pack(">I", zlib.crc32(tag + data) & 0xffffffff)
        with open(path, "wb") as f:
            f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", self.w, self.h, 8, 2, 0, 0, 0))
                    + chunk(b"IDAT", zlib.compress(raw, 6)) + chunk(b"IEND", b""))


def plot(path, motion, expected, got):
    allp = [p for s in motion for p in s]
    xs = [p[0] for p in allp]; ys = [p[1] for p in allp]
    xmin, xmax = min(xs) - 0.2, max(xs) + 0.2
    ymin, ymax = min(min(ys), 0) - 0.45, max(max(ys), H_WALK) + 0.35
    ppm = max(60, min(260, 1400 / (xmax - xmin)))
    W, Hh = int((xmax - xmin) * ppm) + 1, int((ymax - ymin) * ppm) + 1
    W = max(W, 360)
    cv = Canvas(W, Hh)
    X = lambda x: int(round((x - xmin) * ppm))
    Y = lambda y: int(round((ymax - y) * ppm))
    cv.line(0, Y(0), W - 1, Y(0), (0, 0, 0))
    cv.line(0, Y(H_WALK), W - 1, Y(H_WALK), (150, 150, 150), dash=6)

    def color_at(t):
        for gi, e in enumerate(expected):
            if e["t0"] - 1e-6 <= t <= e["t1"] + 1e-6:
                return PALETTE[gi % len(PALETTE)]
        return (120, 120, 120)
    for s in motion:
        for a, b in zip(s, s[1:]):
            cv.line(X(a[0]), Y(a[1]), X(b[0]), Y(b[1]), color_at(a[2]), r=1)
        cv.dot(X(s[0][0]), Y(s[0][1]), (0, 0, 0), 3)          # pen down: black square
    for gi, e in enumerate(expected):
        c = PALETTE[gi % len(PALETTE)]
        cv.line(X(e["x0"]), Y(0) - 6, X(e["x0"]), Y(0) + 6, c, r=0)
        cv.text(min(X((e["x0"] + e["x1"]) / 2), W - 60), 4 + 12 * (gi % 3), "%d %s" % (gi, label(e)), c)
    for mi, m in enumerate(got):
        x0 = (m.get("start") or [0, 0])[0]
        cv.line(X(x0), Y(0), X(x0), Y(0) + 14, (200, 0, 0))
        cv.text(min(X(x0) + 2, W - 60), Y(0) + 16 + 12 * (mi % 3), "%d %s" % (mi, label(m)), (200, 0, 0))
    cv.png(path)


# ----------------------------------------------------------------------------- running
def make_case(seed, profile, i, scribble_frac, hesitation=0.25):
    rng = random.Random("corpusc-%d-%s-%d" % (seed, profile, i))
    zoom = ZOOMS[i % 3] if profile.startswith("mouse") else 0.0
    scribble = rng.random() < scribble_frac
    if scribble:
        strokes, expected = build_scribble_doodle(rng, profile)
    else:
        strokes, expected = build_doodle(rng, profile, hesitation)
    motion = apply_profile(rng, strokes, profile, zoom or 0.002)
    name = "%s_s%d_%03d" % (profile, seed, i)
    return {"name": name, "profile": profile, "zoom": zoom, "scribble": scribble,
            "sketch": {"format": "motion-doodle", "version": 1, "vocabulary": "human",
                       "character": {"preset": "human"}, "motion": motion},
            "expected": expected}


RUN_ENV = None
EXTRA_ARGS = []


def setup_env(a):
    """The binary loads its vocabulary and plugins at run time (from the build tree unless told
    otherwise): with --plugin-path/--vocabulary-path they come from folders that nobody rebuilds
    while the evaluation runs."""
    global RUN_ENV, EXTRA_ARGS
    RUN_ENV = dict(os.environ)
    if a.plugin_path:
        RUN_ENV["DOODLE_PLUGIN_PATH"] = a.plugin_path
        EXTRA_ARGS = ["--allow-plugins"]
    if a.vocabulary_path:
        RUN_ENV["DOODLE_VOCABULARY_PATH"] = a.vocabulary_path


def loaded_fingerprint(binary):
    import hashlib
    p = subprocess.run([binary, "vocab", "show", "human", "--json"] + EXTRA_ARGS, capture_output=True,
                       text=True, env=RUN_ENV)
    try:
        d = json.loads(p.stdout)
    except ValueError:
        return {"error": p.stderr.strip()}
    files = {}
    for f in d.get("plugin_files", []) + [binary]:
        try:
            files[f] = hashlib.sha256(open(f, "rb").read()).hexdigest()[:16]
        except OSError as ex:
            files[f] = str(ex)
    return {"vocabulary": d.get("path"), "motions": len(d.get("motions", [])), "errors": d.get("errors"), "files": files}


def run_case(binary, tmpdir, case):
    path = os.path.join(tmpdir, case["name"] + ".json")
    with open(path, "w") as f:
        json.dump(case["sketch"], f)
    try:
        p = subprocess.run([binary, "recognize", "--json"] + EXTRA_ARGS + [path], capture_output=True, text=True,
                           timeout=60, env=RUN_ENV)
        out = json.loads(p.stdout) if p.stdout.strip() else {}
        rc = p.returncode
    except (subprocess.TimeoutExpired, ValueError) as ex:
        out, rc = {"error": {"message": str(ex)}}, -1
    os.unlink(path)
    return out, rc


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--doodle", default=os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))), "build", "bin", "doodle"))
    ap.add_argument("--n", type=int, default=100)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--profile", default="all", help="|".join(PROFILES) + " or all")
    ap.add_argument("--save-failures", default=None)
    ap.add_argument("--scribbles", type=float, default=0.15)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--hesitation", type=float, default=0.25,
                    help="chance that a gesture has a mid-air hesitation (the pen stops 0.04-0.15 s); 0 for none")
    ap.add_argument("--json-summary", default=None)
    ap.add_argument("--plugin-path", default=None, help="DOODLE_PLUGIN_PATH for the binary (adds --allow-plugins)")
    ap.add_argument("--vocabulary-path", default=None, help="DOODLE_VOCABULARY_PATH for the binary")
    ap.add_argument("--min-correct", type=float, default=None, metavar="PCT",
                    help="exit 1 when fewer motions than this percentage come out right, over all profiles")
    ap.add_argument("--min-doodles", type=float, default=None, metavar="PCT",
                    help="exit 1 when fewer doodles than this percentage come out entirely right")
    ap.add_argument("--max-scribbles-named", type=int, default=None, metavar="N",
                    help="exit 1 when more scribbles than this are named as motions")
    a = ap.parse_args()
    profiles = PROFILES if a.profile == "all" else tuple(a.profile.split(","))
    cases = [make_case(a.seed, p, i, a.scribbles, a.hesitation) for p in profiles for i in range(a.n)]
    setup_env(a)
    fp0 = loaded_fingerprint(a.doodle)
    if fp0.get("motions", 0) < 12 or fp0.get("errors"):
        sys.exit("doodle_corpus_c: the binary does not load the human vocabulary cleanly: %s" % fp0)
    tmpdir = tempfile.mkdtemp(prefix="corpusc_")
    with concurrent.futures.ThreadPoolExecutor(max_workers=a.jobs) as ex:
        results = list(ex.map(lambda c: run_case(a.doodle, tmpdir, c), cases))
    os.rmdir(tmpdir)
    fp1 = loaded_fingerprint(a.doodle)
    if fp1 != fp0:
        print("WARNING: what the binary loads changed during the run (plugins rebuilt?): %s -> %s" % (fp0, fp1))
    if a.save_failures:
        os.makedirs(a.save_failures, exist_ok=True)
    stats = {}
    confusion = {}
    scrib_named = {}
    for case, (out, rc) in zip(cases, results):
        prof = case["profile"] + ("@%gmm" % (case["zoom"] * 1000) if case["zoom"] else "")
        st = stats.setdefault(prof, {"doodles": 0, "right": 0, "exp": 0, "ok": 0, "extra": 0,
                                     "scribbles": 0, "scrib_named": 0, "errors": 0})
        got = out.get("motions", []) if isinstance(out, dict) else []
        gl = [label(m) for m in got]
        fail = False
        if rc != 0:
            st["errors"] += 1
            fail = True
        if case["scribble"]:
            st["scribbles"] += 1
            named = [g for g in gl if g != "unknown"]
            if named:
                st["scrib_named"] += 1
                fail = True
                for g in named:
                    k = (case["expected"][0]["type"], g)
                    scrib_named[k] = scrib_named.get(k, 0) + 1
        else:
            el = [label(e) for e in case["expected"]]
            st["doodles"] += 1
            st["exp"] += len(el)
            pairs = align(el, gl)
            good = sum(1 for e, g in pairs if e == g)
            st["ok"] += good
            st["extra"] += sum(1 for e, g in pairs if e is None)
            if el == gl:
                st["right"] += 1
            else:
                fail = True
            for e, g in pairs:
                if e != g:
                    k = (e or "(none)", g or "(missing)")
                    confusion[k] = confusion.get(k, 0) + 1
        if fail and a.save_failures:
            base = os.path.join(a.save_failures, case["name"])
            with open(base + ".json", "w") as f:
                json.dump(case["sketch"], f)
            with open(base + ".expected.json", "w") as f:
                json.dump({"profile": case["profile"], "zoom_m_per_px": case["zoom"],
                           "labels": [label(e) for e in case["expected"]], "gestures": case["expected"]}, f, indent=1)
            with open(base + ".got.json", "w") as f:
                json.dump({"rc": rc, "labels": gl, "output": out}, f, indent=1)
            try:
                plot(base + ".png", case["sketch"]["motion"], case["expected"], got)
            except Exception as exn:  # a plot must not stop the evaluation
                print("plot failed for", case["name"], exn, file=sys.stderr)
    print("corpus C, seed %d, n %d per profile, hesitation %g, binary %s" % (a.seed, a.n, a.hesitation, a.doodle))
    print("loaded: vocabulary %s, %d motions, %s" % (fp0.get("vocabulary"), fp0.get("motions", 0),
                                                     ", ".join("%s %s" % (os.path.basename(k), v) for k, v in fp0.get("files", {}).items())))
    print("%-16s %8s %14s %8s %16s %12s %6s" % ("profile", "doodles", "motions right", "extra", "doodles right", "scribbles->motion", "rc!=0"))
    tot = {"doodles": 0, "right": 0, "exp": 0, "ok": 0, "extra": 0, "scribbles": 0, "scrib_named": 0, "errors": 0}
    for prof in sorted(stats):
        st = stats[prof]
        for k in tot:
            tot[k] += st[k]
    for prof, st in sorted(stats.items()) + [("ALL", tot)]:
        print("%-16s %8d %7d/%-5d %5.1f%% %5d %7d/%-4d %5.1f%% %6d/%-4d %6d" % (
            prof, st["doodles"], st["ok"], st["exp"], 100.0 * st["ok"] / max(1, st["exp"]), st["extra"],
            st["right"], st["doodles"], 100.0 * st["right"] / max(1, st["doodles"]),
            st["scrib_named"], st["scribbles"], st["errors"]))
    print("\nconfusion (expected -> got, errors only; (missing) = not reported, (none) = extra):")
    for (e, g), c in sorted(confusion.items(), key=lambda kv: -kv[1]):
        print("  %4d  %-22s -> %s" % (c, e, g))
    if scrib_named:
        print("\nscribbles named as motions:")
        for (e, g), c in sorted(scrib_named.items(), key=lambda kv: -kv[1]):
            print("  %4d  %-24s -> %s" % (c, e, g))
    if a.json_summary:
        with open(a.json_summary, "w") as f:
            json.dump({"stats": stats, "confusion": [[e, g, c] for (e, g), c in confusion.items()],
                       "scribbles": [[e, g, c] for (e, g), c in scrib_named.items()]}, f, indent=1)
    failed = []
    correct, whole = 100.0 * tot["ok"] / max(1, tot["exp"]), 100.0 * tot["right"] / max(1, tot["doodles"])
    if a.min_correct is not None and correct < a.min_correct:
        failed.append("%.1f %% of motions right < floor %.1f %%" % (correct, a.min_correct))
    if a.min_doodles is not None and whole < a.min_doodles:
        failed.append("%.1f %% of doodles entirely right < floor %.1f %%" % (whole, a.min_doodles))
    if a.max_scribbles_named is not None and tot["scrib_named"] > a.max_scribbles_named:
        failed.append("%d scribbles named as motions > %d" % (tot["scrib_named"], a.max_scribbles_named))
    for message in failed:
        print("FAIL: " + message)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
