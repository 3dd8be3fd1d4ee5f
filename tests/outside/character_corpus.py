#!/usr/bin/env python3
"""Independent corpus of sketched characters for `doodle character --json`.

Written from docs/contract.md and the Motion Doodles paper (section 3, character sketching) only,
without reading the project's own generator or inference code.  It draws stick-figure side
views facing +x the way people do with a mouse: seven link strokes for a human (five for a
mechbot) as lines, thin ovals/loops or scribbly boxes, a head that is usually a circle, random
stroke order and direction, wobble, uneven mouse sampling, pixel quantization, gaps and overlaps
at the joints, optional annotation strokes (hair, hat, hand, eye, shoe, antenna).

For each character it writes a sketch file with a trivial motion, runs
`build/bin/doodle character --json FILE` (sequentially), and compares the label of every link
stroke, the annotation bindings and the joints (neck, shoulder, elbow, hip, knee, ankle) with
the ground truth, as a fraction of the character's height.

Usage:
    python3 tests/outside/character_corpus.py [--n 400] [--seed 1] [--out DIR] [--doodle PATH]
                                              [--only human|mechbot] [--verbose] [--sweep]
    --sweep: clean line figures with exactly one joint opened by a gap of 0..4 % of height.
Standard library only.  Failing sketches are saved to DIR (with a .truth.json beside each).
"""

import argparse
import collections
import json
import math
import os
import random
import re
import shutil
import subprocess
import sys
import tempfile
import time

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
HUMAN_LINKS = ["head", "torso", "upper_arm", "lower_arm", "upper_leg", "lower_leg", "foot"]
MECH_LINKS = ["head", "torso", "upper_leg", "lower_leg", "foot"]
HUMAN_JOINTS = ["neck", "shoulder", "elbow", "hip", "knee", "ankle"]
MECH_JOINTS = ["neck", "hip", "knee", "ankle"]


# ----------------------------------------------------------------------------- small vector math
def add(a, b):
    return (a[0] + b[0], a[1] + b[1])


def sub(a, b):
    return (a[0] - b[0], a[1] - b[1])


def mul(a, s):
    return (a[0] * s, a[1] * s)


def norm(a):
    return math.hypot(a[0], a[1])


def unit(a):
    n = norm(a) or 1.0
    return (a[0] / n, a[1] / n)


def perp(a):
    return (-a[1], a[0])


def down_dir(deg):
    """Unit vector pointing down, rotated `deg` degrees towards +x (forward)."""
    r = math.radians(deg)
    return (math.sin(r), -math.cos(r))


def up_dir(deg):
    r = math.radians(deg)
    return (math.sin(r), math.cos(r))


def dist(a, b):
    return math.hypot(a[0] - b[0], a[1] - b[1])


# ----------------------------------------------------------------------------- skeleton
PROPORTIONS = {
    # head, torso, thigh, shin, upper_arm, lower_arm, foot, ankle height (relative units)
    "adult":      dict(head=0.13, torso=0.31, thigh=0.24, shin=0.23, uarm=0.17, larm=0.16, foot=0.14),
    "short_legs": dict(head=0.14, torso=0.34, thigh=0.15, shin=0.15, uarm=0.16, larm=0.15, foot=0.12),
    "long_torso": dict(head=0.12, torso=0.42, thigh=0.21, shin=0.20, uarm=0.17, larm=0.16, foot=0.13),
    "big_head":   dict(head=0.24, torso=0.28, thigh=0.20, shin=0.19, uarm=0.15, larm=0.14, foot=0.12),
    "child":      dict(head=0.21, torso=0.29, thigh=0.19, shin=0.18, uarm=0.14, larm=0.13, foot=0.11),
    "long_arms":  dict(head=0.13, torso=0.30, thigh=0.24, shin=0.23, uarm=0.23, larm=0.22, foot=0.14),
}
ARM_POSES = ["hang", "bent", "forward"]


def make_human(rng):
    prop_name = rng.choice(list(PROPORTIONS))
    p = {k: v * rng.uniform(0.88, 1.12) for k, v in PROPORTIONS[prop_name].items()}
    arm_pose = rng.choice(ARM_POSES)
    thigh_a = rng.uniform(-4, 18)            # knee forward of the hip
    knee_bend = rng.uniform(0, 30)
    shin_a = thigh_a - knee_bend
    lean = rng.uniform(-5, 10)
    hip = (0.0, 0.0)
    knee = add(hip, mul(down_dir(thigh_a), p["thigh"]))
    ankle = add(knee, mul(down_dir(shin_a), p["shin"]))
    foot_ang = math.radians(rng.uniform(-7, 7))
    heel_back = rng.uniform(-0.01, 0.025)     # foot stroke may start a bit behind the ankle
    heel = add(ankle, (-heel_back * math.cos(foot_ang), -heel_back * math.sin(foot_ang)))
    toe = add(ankle, (p["foot"] * math.cos(foot_ang), p["foot"] * math.sin(foot_ang)))
    neck = add(hip, mul(up_dir(lean), p["torso"]))
    head_a = rng.uniform(-8, 22)
    head_top = add(neck, mul(up_dir(head_a), p["head"]))
    shoulder = add(neck, mul(sub(hip, neck), rng.uniform(0.0, 0.14)))
    if arm_pose == "hang":
        b1, bend = rng.uniform(12, 35), rng.uniform(0, 25)
    elif arm_pose == "bent":
        b1, bend = rng.uniform(8, 35), rng.uniform(50, 100)
    else:
        b1, bend = rng.uniform(55, 100), rng.uniform(0, 40)
    elbow = add(shoulder, mul(down_dir(b1), p["uarm"]))
    wrist = add(elbow, mul(down_dir(b1 + bend), p["larm"]))
    ground = min(ankle[1], toe[1], heel[1]) - rng.uniform(0.025, 0.045)
    pts = dict(hip=hip, knee=knee, ankle=ankle, heel=heel, toe=toe, neck=neck, head_top=head_top,
               shoulder=shoulder, elbow=elbow, wrist=wrist)
    segs = {
        "head": ("neck", "head_top"), "torso": ("hip", "neck"), "upper_arm": ("shoulder", "elbow"),
        "lower_arm": ("elbow", "wrist"), "upper_leg": ("hip", "knee"), "lower_leg": ("knee", "ankle"),
        "foot": ("heel", "toe"),
    }
    tags = dict(kind="human", proportions=prop_name, arm_pose=arm_pose)
    return pts, segs, ground, tags


def make_mechbot(rng):
    p = dict(head=rng.uniform(0.12, 0.2), torso=rng.uniform(0.25, 0.38), thigh=rng.uniform(0.18, 0.28),
             shin=rng.uniform(0.18, 0.28), foot=rng.uniform(0.12, 0.2))
    thigh_a = -rng.uniform(15, 40)           # knee behind the hip (bends backwards)
    shin_a = thigh_a + rng.uniform(30, 65)   # shin comes forward to the ankle
    lean = rng.uniform(-5, 10)
    hip = (0.0, 0.0)
    knee = add(hip, mul(down_dir(thigh_a), p["thigh"]))
    ankle = add(knee, mul(down_dir(shin_a), p["shin"]))
    foot_ang = math.radians(rng.uniform(-6, 6))
    heel_back = rng.uniform(0.0, 0.04)
    heel = add(ankle, (-heel_back * math.cos(foot_ang), -heel_back * math.sin(foot_ang)))
    toe = add(ankle, (p["foot"] * math.cos(foot_ang), p["foot"] * math.sin(foot_ang)))
    neck = add(hip, mul(up_dir(lean), p["torso"]))
    head_top = add(neck, mul(up_dir(rng.uniform(-10, 15)), p["head"]))
    ground = min(ankle[1], toe[1], heel[1]) - rng.uniform(0.02, 0.04)
    pts = dict(hip=hip, knee=knee, ankle=ankle, heel=heel, toe=toe, neck=neck, head_top=head_top)
    segs = {"head": ("neck", "head_top"), "torso": ("hip", "neck"), "upper_leg": ("hip", "knee"),
            "lower_leg": ("knee", "ankle"), "foot": ("heel", "toe")}
    tags = dict(kind="mechbot", proportions="mech", arm_pose="none")
    return pts, segs, ground, tags


def place(pts, ground, rng):
    """Scale so that the head top is H above the ground, put it at a random x."""
    top = pts["head_top"][1]
    H = math.exp(rng.uniform(math.log(0.5), math.log(3.0)))
    s = H / (top - ground)
    x0 = rng.uniform(-3, 3)
    y_err = rng.uniform(-0.015, 0.015) * H   # feet "near" the ground
    out = {k: ((v[0] - pts["hip"][0]) * s + x0, (v[1] - ground) * s + y_err) for k, v in pts.items()}
    return out, H


# ----------------------------------------------------------------------------- stroke shapes
def shape_line(a, b, rng):
    L = dist(a, b)
    bow = rng.uniform(-0.04, 0.04) * L
    u, n = unit(sub(b, a)), perp(unit(sub(b, a)))
    out = []
    for i in range(41):
        s = i / 40
        out.append(add(add(a, mul(u, s * L)), mul(n, bow * math.sin(math.pi * s))))
    if rng.random() < 0.2:  # little hook at the end of the stroke
        hook = mul(add(mul(n, rng.choice([-1, 1])), mul(u, -0.5)), 0.04 * L)
        out += [add(out[-1], mul(hook, k / 4)) for k in range(1, 5)]
    return out


def shape_oval(a, b, rng, width=None, half=None):
    L = dist(a, b)
    c = mul(add(a, b), 0.5)
    u, n = unit(sub(b, a)), perp(unit(sub(b, a)))
    ra = L / 2
    rb = half if half is not None else ra * (width if width is not None else rng.uniform(0.12, 0.35))
    th0 = rng.uniform(0, 2 * math.pi)
    turns = rng.uniform(0.97, 1.15)
    sgn = rng.choice([-1, 1])
    wob_f, wob_a, wob_p = rng.randint(2, 4), rng.uniform(0.0, 0.08), rng.uniform(0, 6.3)
    drift = rng.uniform(-0.06, 0.06)   # loop does not close on itself exactly
    m = 90
    out = []
    for i in range(m + 1):
        s = i / m
        th = th0 + sgn * 2 * math.pi * turns * s
        k = 1 + wob_a * math.sin(wob_f * th + wob_p) + drift * s
        out.append(add(c, add(mul(u, ra * k * math.cos(th)), mul(n, rb * k * math.sin(th)))))
    return out


def shape_box(a, b, rng, half=None):
    L = dist(a, b)
    u, n = unit(sub(b, a)), perp(unit(sub(b, a)))
    w = half if half is not None else L * rng.uniform(0.08, 0.2)
    corners = [add(a, mul(n, -w)), add(b, mul(n, -w)), add(b, mul(n, w)), add(a, mul(n, w))]
    j = 0.04 * L
    corners = [add(c, (rng.uniform(-j, j), rng.uniform(-j, j))) for c in corners]
    if rng.random() < 0.5:
        corners.reverse()
    k0 = rng.randrange(4)
    corners = corners[k0:] + corners[:k0]
    extra = rng.uniform(0.05, 0.6)    # overshoot, sometimes traced again partially (scribble)
    seq = corners + [corners[0]]
    out = []
    for i in range(4):
        p, q = seq[i], seq[i + 1]
        for s in range(12):
            out.append(add(p, mul(sub(q, p), s / 12)))
    p, q = seq[0], seq[1]
    e = int(12 * extra * 4)
    for s in range(e + 1):
        i = min(s // 12, 3)
        p, q = seq[i], seq[i + 1]
        f = (s % 12) / 12
        out.append(add(add(p, mul(sub(q, p), f)), mul(n, 0.02 * L)))
    return out


def shape_circle(c, r, rng):
    th0 = rng.uniform(0, 2 * math.pi)
    sgn = rng.choice([-1, 1])
    turns = rng.uniform(0.95, 1.2)
    ecc = rng.uniform(0.85, 1.1)
    drift = rng.uniform(-0.1, 0.1)
    out = []
    m = 80
    for i in range(m + 1):
        s = i / m
        th = th0 + sgn * 2 * math.pi * turns * s
        k = 1 + drift * s
        out.append((c[0] + r * k * math.cos(th), c[1] + r * k * ecc * math.sin(th)))
    return out


# ----------------------------------------------------------------------------- mouse model
def mouse(path, H, rng, px, t0):
    """Resample an ideal path the way a mouse reports it, wobble it, quantize to pixels."""
    cum = [0.0]
    for i in range(1, len(path)):
        cum.append(cum[-1] + dist(path[i - 1], path[i]))
    total = cum[-1]
    if total <= 0:
        return [(path[0][0], path[0][1], t0)], t0
    dur = max(0.12, total / (H * rng.uniform(0.8, 2.5)))    # drawing speed
    rate = rng.choice([60.0, 100.0, 125.0])
    nsamp = max(4, int(dur * rate))
    # slow-fast-slow speed profile: position along the path = smoothstep-like of time
    wob = [0.0, 0.0]
    wob_amp = H * rng.uniform(0.001, 0.004)
    out = []
    j = 0
    for k in range(nsamp + 1):
        tau = k / nsamp
        tau += rng.uniform(-0.3, 0.3) / nsamp if 0 < k < nsamp else 0.0
        tau = min(1.0, max(0.0, tau))
        f = 0.5 - 0.5 * math.cos(math.pi * tau)
        f = 0.6 * f + 0.4 * tau
        target = f * total
        while j < len(cum) - 2 and cum[j + 1] < target:
            j += 1
        seg = cum[j + 1] - cum[j]
        w = 0.0 if seg <= 0 else (target - cum[j]) / seg
        p = add(path[j], mul(sub(path[j + 1], path[j]), w))
        wob[0] = 0.85 * wob[0] + rng.gauss(0, wob_amp)
        wob[1] = 0.85 * wob[1] + rng.gauss(0, wob_amp)
        p = add(p, tuple(wob))
        q = (round(p[0] / px) * px, round(p[1] / px) * px)
        t = t0 + tau * dur
        if out and q == out[-1][:2] and rng.random() < 0.7:
            continue   # mice mostly report only moves
        out.append((q[0], q[1], t))
    return out, t0 + dur


# ----------------------------------------------------------------------------- a whole character
HUMAN_ADJ = [("head", "torso"), ("torso", "upper_arm"), ("upper_arm", "lower_arm"), ("torso", "upper_leg"),
             ("upper_leg", "lower_leg"), ("lower_leg", "foot")]
MECH_ADJ = [("head", "torso"), ("torso", "upper_leg"), ("upper_leg", "lower_leg"), ("lower_leg", "foot")]


def adj_set(adj):
    return {tuple(sorted(p)) for p in adj}


def seg_point(p, a, b):
    ab = sub(b, a)
    l2 = ab[0] * ab[0] + ab[1] * ab[1]
    if l2 <= 0:
        return dist(p, a)
    t = max(0.0, min(1.0, ((p[0] - a[0]) * ab[0] + (p[1] - a[1]) * ab[1]) / l2))
    return dist(p, (a[0] + t * ab[0], a[1] + t * ab[1]))


def stroke_dist(s1, s2, prune=float("inf")):
    """Smallest distance between two polylines (0 where they cross, near enough)."""
    xs1, ys1 = [p[0] for p in s1], [p[1] for p in s1]
    xs2, ys2 = [p[0] for p in s2], [p[1] for p in s2]
    dx = max(0.0, min(xs2) - max(xs1), min(xs1) - max(xs2))
    dy = max(0.0, min(ys2) - max(ys1), min(ys1) - max(ys2))
    if math.hypot(dx, dy) > prune:
        return math.hypot(dx, dy)   # a lower bound is all that is needed that far apart
    best = float("inf")
    for A, B in ((s1, s2), (s2, s1)):
        segs = list(zip(B, B[1:])) or [(B[0], B[0])]
        for p in A:
            for a, b in segs:
                d = seg_point(p, a, b)
                if d < best:
                    best = d
    return best


def link_path(name, a, b, style, H, rng):
    """Ideal path of one link stroke between joint points a -> b (with gap/overlap)."""
    u = unit(sub(b, a))
    g1 = rng.uniform(-0.02, 0.03) * H   # >0 overlap past the joint, <0 gap
    g2 = rng.uniform(-0.02, 0.03) * H
    if name == "head":
        hs = style["head"]
        L = dist(a, b)
        gap = rng.uniform(-0.015, 0.02) * H   # >0: circle floats above the neck (or overlaps)
        a2 = add(a, mul(u, gap))
        if hs == "circle":
            c = add(a2, mul(u, L / 2))
            return shape_circle(c, L / 2, rng)
        if hs == "oval":
            return shape_oval(a2, b, rng, width=rng.uniform(0.55, 0.85))
        if hs == "box":
            return shape_box(a2, b, rng)
        return shape_line(a2, b, rng)
    a2 = sub(a, mul(u, g1))
    b2 = add(b, mul(u, g2))
    # perpendicular slip at the joints
    n = perp(u)
    a2 = add(a2, mul(n, rng.uniform(-0.008, 0.008) * H))
    b2 = add(b2, mul(n, rng.uniform(-0.008, 0.008) * H))
    st = style["links"][name]
    L = dist(a2, b2)
    half = H * (rng.uniform(0.03, 0.08) if name == "torso" else rng.uniform(0.01, 0.03))
    half = min(half, 0.3 * L)
    if st == "line":
        return shape_line(a2, b2, rng)
    if st == "oval":
        return shape_oval(a2, b2, rng, half=half)
    return shape_box(a2, b2, rng, half=half)


def annotations_for(kind, P, H, rng):
    """A few decoration strokes with the link each should bind to."""
    out = []
    head_c = mul(add(P["neck"], P["head_top"]), 0.5)
    r = dist(P["neck"], P["head_top"]) / 2
    choices = ["hair", "hat", "eye"] + (["hand", "shoe"] if kind == "human" else ["antenna"])
    for what in rng.sample(choices, rng.randint(1, 2)):
        if what == "hair":
            pts = []
            for i in range(9):
                ang = math.radians(150 - 120 * i / 8)
                rr = r * (1.0 + (0.25 if i % 2 else 0.05))
                pts.append(add(head_c, (rr * math.cos(ang), rr * math.sin(ang))))
            out.append((what, "head", pts))
        elif what == "hat":
            top = P["head_top"]
            w = r * rng.uniform(0.8, 1.3)
            h = r * rng.uniform(0.5, 1.0)
            pts = [add(top, (-w, 0)), add(top, (-w * 0.6, h)), add(top, (w * 0.6, h)), add(top, (w, 0)),
                   add(top, (-w, 0))]
            dense = []
            for i in range(4):
                for s in range(8):
                    dense.append(add(pts[i], mul(sub(pts[i + 1], pts[i]), s / 8)))
            out.append((what, "head", dense))
        elif what == "eye":
            c = add(head_c, (r * 0.45, r * 0.2))
            out.append((what, "head", shape_circle(c, r * 0.12, rng)))
        elif what == "antenna":
            top = P["head_top"]
            out.append((what, "head", shape_line(top, add(top, (r * 0.2, r * 0.9)), rng)))
        elif what == "hand":
            d = unit(sub(P["wrist"], P["elbow"]))
            rr = 0.025 * H
            out.append((what, "lower_arm", shape_circle(add(P["wrist"], mul(d, rr * 0.8)), rr, rng)))
        elif what == "shoe":
            toe = P["toe"]
            rr = 0.02 * H
            out.append((what, "foot", shape_circle(add(toe, (-rr * 0.5, rr * 0.3)), rr, rng)))
    return out


def generate(i, seed, only=None):
    rng = random.Random(seed * 100003 + i)
    kind = only or ("mechbot" if rng.random() < 0.2 else "human")
    pts, segs, ground, tags = (make_mechbot if kind == "mechbot" else make_human)(rng)
    P, H = place(pts, ground, rng)
    names = list(segs)
    r = rng.random()
    if r < 0.25:
        look = "lines"
        links = {n: "line" for n in names}
    elif r < 0.5:
        look = "ovals"
        links = {n: "oval" for n in names}
    elif r < 0.7:
        look = "boxes"
        links = {n: "box" for n in names}
    else:
        look = "mixed"
        links = {n: rng.choice(["line", "oval", "box"]) for n in names}
    if kind == "mechbot" and look in ("boxes", "mixed") or rng.random() < 0.15:
        head = rng.choice(["box", "oval", "circle"])
    else:
        head = rng.choices(["circle", "oval", "line"], [0.7, 0.22, 0.08])[0]
    style = dict(links=links, head=head)
    tags.update(look=look, head=head)
    px = H / rng.uniform(120, 500)
    with_t = rng.random() < 0.6
    order = names[:]
    rng.shuffle(order)
    strokes, truth_labels = [], []
    t = 0.0
    for n in order:
        a, b = P[segs[n][0]], P[segs[n][1]]
        path = link_path(n, a, b, style, H, rng)
        if rng.random() < 0.5:
            path = path[::-1]
        pts_, t = mouse(path, H, rng, px, t)
        t += rng.uniform(0.2, 1.0)
        strokes.append(pts_)
        truth_labels.append(n)
    ann = annotations_for(kind, P, H, rng) if rng.random() < 0.35 else []
    ann_truth = []
    for what, link, path in ann:
        if rng.random() < 0.5:
            path = path[::-1]
        pts_, t = mouse(path, H, rng, px, t)
        t += rng.uniform(0.2, 1.0)
        strokes.append(pts_)
        ann_truth.append((what, link))
    tags["annotations"] = len(ann_truth)
    # how the drawing came out: the widest gap between linked strokes, the closest contact
    # between strokes that are not neighbours (both in % of height)
    idx = {n: k for k, n in enumerate(order)}
    adj = HUMAN_ADJ if kind == "human" else MECH_ADJ
    gaps = [100 * stroke_dist(strokes[idx[a]], strokes[idx[b]], 0.05 * H) / H for a, b in adj]
    far = []
    for x in range(len(order)):
        for y in range(x + 1, len(order)):
            pair = tuple(sorted((order[x], order[y])))
            if pair not in adj_set(adj):
                far.append((100 * stroke_dist(strokes[x], strokes[y], 0.05 * H) / H, "%s~%s" % pair))
    far.sort()
    tags["max_gap"] = round(max(gaps), 2)
    tags["gaps"] = {"%s-%s" % pr: round(g, 2) for pr, g in zip(adj, gaps)}
    tags["closest_nonneighbours"] = [round(far[0][0], 2), far[0][1]]
    g = max(gaps)
    tags["gap"] = "touch<0.5" if g < 0.5 else "small<1.5" if g < 1.5 else "medium<3" if g < 3 else "large>=3"
    c = far[0][0]
    tags["contact"] = "clear>3" if c > 3 else "near1-3" if c > 1 else "touching<1"

    def fmt(s):
        if with_t:
            return [[round(x, 5), round(y, 5), round(tt, 4)] for x, y, tt in s]
        return [[round(x, 5), round(y, 5)] for x, y, _ in s]

    x0 = P["ankle"][0]
    st = 0.25 * H
    motion = [[[x0 + st * k / 10, st * 0.35 * math.sin(math.pi * k / 10), t + 0.5 + 0.04 * k]
               for k in range(11)]]
    motion = [[[round(a, 5), round(b, 5), round(c, 4)] for a, b, c in motion[0]]]
    sketch = {"format": "motion-doodle", "version": 1,
              "vocabulary": "mechbot" if kind == "mechbot" else "human",
              "character": {"strokes": [fmt(s) for s in strokes]},
              "motion": motion}
    joints = HUMAN_JOINTS if kind == "human" else MECH_JOINTS
    truth = {"kind": kind, "height": H, "labels": truth_labels,
             "annotations": [{"stroke": len(truth_labels) + k, "what": w, "link": l}
                             for k, (w, l) in enumerate(ann_truth)],
             "joints": {j: list(P[j]) for j in joints}, "tags": tags}
    return sketch, truth


# ----------------------------------------------------------------------------- running doodle
def run_doodle(doodle, path):
    r = None
    for attempt in range(120):   # the binary may be missing or half-written while someone rebuilds
        if not os.access(doodle, os.X_OK):
            time.sleep(5)
            continue
        try:
            r = subprocess.run([doodle, "character", "--json", path], capture_output=True, text=True, timeout=30)
        except subprocess.TimeoutExpired:
            return 124, None, "timeout"
        except OSError as e:
            time.sleep(5)
            continue
        if r.returncode < 0 or r.returncode == 127:   # killed or not loadable mid-rebuild: try again
            time.sleep(5)
            continue
        break
    if r is None:
        return 127, None, "could not run " + doodle
    try:
        out = json.loads(r.stdout) if r.stdout.strip() else None
    except ValueError:
        out = None
    return r.returncode, out, r.stderr.strip()


def evaluate(truth, rc, out, err):
    res = {"rc": rc, "status": None, "wrong": [], "joint_err": {}, "ann_wrong": 0, "ann_total": 0}
    if rc != 0 or not isinstance(out, dict) or "links" not in out:
        res["status"] = "refused"
        msg = err or (json.dumps(out)[:200] if out else "no output")
        if isinstance(out, dict) and isinstance(out.get("error"), dict):
            msg = out["error"].get("message", msg)
        res["message"] = msg
        if rc not in (0, 1):
            res["status"] = "crash"
        return res
    got = {}
    for l in out.get("links", []):
        got[l.get("stroke")] = l.get("label")
    for k, lab in enumerate(truth["labels"]):
        if got.get(k) != lab:
            res["wrong"].append((k, lab, got.get(k)))
    if out.get("kind") != truth["kind"]:
        res["wrong"].append((-1, truth["kind"], out.get("kind")))
    res["status"] = "correct" if not res["wrong"] else "mislabelled"
    anns = {a.get("stroke"): a.get("link") for a in out.get("annotations", []) if isinstance(a, dict)}
    for a in truth["annotations"]:
        res["ann_total"] += 1
        if anns.get(a["stroke"]) != a["link"]:
            res["ann_wrong"] += 1
            res.setdefault("ann_fail", []).append((a["what"], a["link"], anns.get(a["stroke"])))
    H = truth["height"]
    js = out.get("joints", {})
    for j, p in truth["joints"].items():
        q = js.get(j)
        if isinstance(q, list) and len(q) >= 2:
            res["joint_err"][j] = 100.0 * dist(p, q) / H
        else:
            res["joint_err"][j] = None
    return res


def pct(vals, q):
    if not vals:
        return float("nan")
    v = sorted(vals)
    k = min(len(v) - 1, max(0, int(math.ceil(q * len(v))) - 1))
    return v[k]


def describe(truth, res):
    t = truth["tags"]
    s = "%s/%s/%s/head=%s" % (t["kind"], t["proportions"], t["arm_pose"], t["look"] + ":" + t["head"])
    if res["status"] in ("refused", "crash"):
        return s + " REFUSED: " + res.get("message", "")[:160]
    if res["status"] == "mislabelled":
        return s + " WRONG: " + ", ".join("%s->%s" % (a, b) for _, a, b in res["wrong"])
    bad = {j: round(e, 1) for j, e in res["joint_err"].items() if e is None or e > 5}
    return s + " ok joints>5%%: %s" % bad


def refusal_pattern(truth, msg):
    labels = truth["labels"]
    named = []
    m = re.search(r"character\.strokes\[(\d+)\]: (.*)", msg)
    if m:
        named.append(int(m.group(1)))
        body = m.group(2)
    else:
        m = re.search(r"character: (?!character)(.*)", msg)
        body = m.group(1) if m else msg
    mm = re.search(r"strokes? ([\d, and]+)", body)
    if mm:
        named += [int(x) for x in re.findall(r"\d+", mm.group(1))]
    names = [labels[k] if 0 <= k < len(labels) else "annotation#%d" % k for k in named]
    what = re.sub(r"\d+", "N", body.split(";")[0])
    what = re.sub(r"^could not identify the (links|torso): ", "", what)
    t = truth["tags"]
    extra = ""
    if "not joined" in body and names:
        gaps = [g for pr, g in t["gaps"].items() if names[0] in pr.split("-")]
        if gaps:
            g = min(gaps)
            extra = " [its gap %s%% H]" % ("<0.5" if g < 0.5 else "0.5-1.5" if g < 1.5 else "1.5-3" if g < 3 else ">3")
    near = t["closest_nonneighbours"]
    if near[0] <= 1.5:
        extra += " [%s touch]" % near[1]
    return "%s {%s}%s" % (what[:60], ",".join(names), extra)


def norm_msg(m):
    m = re.sub(r"/\S+", "FILE", m)
    return re.sub(r"-?\d+(\.\d+)?", "N", m)[:140]


def sweep(doodle, seed):
    """Clean line-drawn adult figures with exactly one joint opened by a gap of g % of height."""
    print("gap sweep: clean line figures (all other joints overlap by 1% H), one joint opened; not correct, of 20")
    tmp = tempfile.mkdtemp(prefix="charsweep-")
    gaps = [0.0, 0.5, 1.0, 1.5, 2.0, 3.0, 4.0]
    print("  %-22s" % "joint \\ gap % H" + "".join("%7.1f" % g for g in gaps))
    for which in HUMAN_ADJ:
        row = []
        for g in gaps:
            bad = 0
            for k in range(20):
                rng = random.Random(seed * 7919 + k)
                pts, segs, ground, tags = make_human(rng)
                P, H = place(pts, ground, rng)
                strokes = []
                for n in HUMAN_LINKS:
                    a, b = P[segs[n][0]], P[segs[n][1]]
                    u = unit(sub(b, a))
                    ga = gb = 0.01 * H
                    if n == which[1]:
                        ga = -g / 100 * H   # open the joint at the start of the child link
                    if n == "head":
                        if n == which[0]:
                            ga = -g / 100 * H
                        a2 = add(a, mul(u, -ga))
                        L = dist(a2, b)
                        path = shape_circle(add(a2, mul(u, L / 2)), L / 2, random.Random(k))
                    else:
                        path = [sub(a, mul(u, ga)), add(b, mul(u, gb))]
                        path = [add(path[0], mul(sub(path[1], path[0]), i / 20)) for i in range(21)]
                    strokes.append([[round(x, 5), round(y, 5)] for x, y in path])
                sk = {"format": "motion-doodle", "version": 1, "vocabulary": "human",
                      "character": {"strokes": strokes},
                      "motion": [[[P["ankle"][0], 0.0, 0.0], [P["ankle"][0] + 0.2 * H, 0.05 * H, 0.2],
                                  [P["ankle"][0] + 0.4 * H, 0.0, 0.4]]]}
                path_ = os.path.join(tmp, "s.json")
                with open(path_, "w") as f:
                    json.dump(sk, f)
                rc, out, err = run_doodle(doodle, path_)
                res = evaluate({"kind": "human", "height": H, "labels": HUMAN_LINKS, "annotations": [],
                                "joints": {}}, rc, out, err)
                bad += res["status"] != "correct"
                if os.environ.get("SWEEP_DEBUG") and res["status"] != "correct" and g == 0.0:
                    print(which, k, res.get("message", res["wrong"])[-200:], round(dist(P["shoulder"], P["neck"]) / H * 100, 1), tags)
            row.append(bad)
        print("  %-22s" % ("%s-%s" % which) + "".join("%7d" % b for b in row))
    shutil.rmtree(tmp, ignore_errors=True)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--n", type=int, default=400)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--out", default=None, help="where failing cases go (default: a new temporary folder)")
    ap.add_argument("--doodle", default=os.path.join(REPO, "build", "bin", "doodle"))
    ap.add_argument("--only", choices=["human", "mechbot"])
    ap.add_argument("--joint-fail", type=float, default=10.0, help="joint error (%% of height) saved as failure")
    ap.add_argument("--verbose", action="store_true")
    ap.add_argument("--sweep", action="store_true", help="only the joint-gap sweep")
    ap.add_argument("--min-correct", type=float, default=0.0, metavar="PCT",
                    help="exit 1 when fewer characters than this percentage are labelled right (the ctest floor)")
    ap.add_argument("--max-mislabelled", type=float, default=100.0, metavar="PCT",
                    help="exit 1 when more characters than this percentage are mislabelled")
    args = ap.parse_args()
    if args.sweep:
        sweep(args.doodle, args.seed)
        return
    if args.out is None:
        args.out = tempfile.mkdtemp(prefix="character-corpus-")
    elif os.path.isdir(args.out):
        shutil.rmtree(args.out)
    os.makedirs(args.out, exist_ok=True)
    tmp = tempfile.mkdtemp(prefix="charcorpus-")
    groups = collections.defaultdict(list)
    confusions = collections.Counter()
    patterns = collections.Counter()
    messages = collections.Counter()
    worst_joint = collections.Counter()
    ann_wrong = collections.Counter()
    ann_tot = ann_bad = 0
    for i in range(args.n):
        sketch, truth = generate(i, args.seed, args.only)
        path = os.path.join(tmp, "c%04d.json" % i)
        with open(path, "w") as f:
            json.dump(sketch, f)
        rc, out, err = run_doodle(args.doodle, path)
        res = evaluate(truth, rc, out, err)
        t = truth["tags"]
        for key in ("all", "kind=" + t["kind"], "look=" + t["look"], "head=" + t["head"],
                    "prop=" + t["proportions"], "arm=" + t["arm_pose"],
                    "annot=" + ("yes" if t["annotations"] else "no"), "gap=" + t["gap"],
                    "contact=" + t["contact"],
                    "near=" + (t["closest_nonneighbours"][1] if t["closest_nonneighbours"][0] <= 3 else "none"),
                    "clean=" + ("yes" if t["gap"] in ("touch<0.5", "small<1.5") and t["contact"] == "clear>3" else "no")):
            groups[key].append(res)
        ann_tot += res["ann_total"]
        ann_bad += res["ann_wrong"]
        for a in res.get("ann_fail", []):
            ann_wrong["%s: %s->%s" % a] += 1
        failed = res["status"] != "correct"
        if res["status"] in ("refused", "crash"):
            messages[norm_msg(res.get("message", ""))] += 1
        elif res["status"] == "mislabelled":
            confusions[" ".join(sorted("%s->%s" % (a, b) for _, a, b in res["wrong"]))] += 1
        else:
            big = [(e, j) for j, e in res["joint_err"].items() if e is None or e > args.joint_fail]
            if big:
                failed = True
                for e, j in big:
                    worst_joint[j] += 1
        if res["ann_wrong"]:
            failed = True
        if failed:
            base = os.path.join(args.out, "c%04d_%s_%s_%s" % (i, t["kind"], t["look"], res["status"]))
            shutil.copy(path, base + ".json")
            with open(base + ".truth.json", "w") as f:
                json.dump({"truth": truth, "result": res, "doodle": out}, f, indent=1)
        if res["status"] in ("refused", "crash"):
            patterns[refusal_pattern(truth, res.get("message", ""))] += 1
        if args.verbose:
            print("%4d %s" % (i, describe(truth, res)))
        os.remove(path)
    shutil.rmtree(tmp, ignore_errors=True)

    def line(key, rs):
        n = len(rs)
        c = sum(r["status"] == "correct" for r in rs)
        rf = sum(r["status"] in ("refused", "crash") for r in rs)
        ml = sum(r["status"] == "mislabelled" for r in rs)
        errs = [e for r in rs if r["status"] == "correct" for e in r["joint_err"].values() if e is not None]
        return "%-18s n=%4d  correct %5.1f%%  refused %5.1f%%  mislabelled %5.1f%%   joints med %5.2f  p95 %6.2f  max %6.2f" % (
            key, n, 100 * c / n, 100 * rf / n, 100 * ml / n, pct(errs, 0.5), pct(errs, 0.95), max(errs) if errs else float("nan"))

    print("doodle character corpus: n=%d seed=%d  (joint errors in %% of height, over correctly labelled characters)" % (args.n, args.seed))
    for key in sorted(groups, key=lambda k: (k != "all", k)):
        print(line(key, groups[key]))
    print("\nper joint (correctly labelled):")
    for j in HUMAN_JOINTS:
        errs = [r["joint_err"][j] for r in groups["all"] if r["status"] == "correct" and r["joint_err"].get(j) is not None]
        missing = sum(1 for r in groups["all"] if r["status"] == "correct" and j in r["joint_err"] and r["joint_err"][j] is None)
        if errs:
            print("  %-9s med %5.2f  p95 %6.2f  max %6.2f  missing %d" % (j, pct(errs, 0.5), pct(errs, 0.95), max(errs), missing))
    print("\nannotations: %d of %d bound to the wrong link" % (ann_bad, ann_tot))
    for k, v in ann_wrong.most_common(6):
        print("  %3d  %s" % (v, k))
    print("\nrefusal messages:")
    for k, v in messages.most_common(8):
        print("  %3d  %s" % (v, k))
    print("\nrefusals by what was drawn (strokes named in the message -> their true labels):")
    for k, v in patterns.most_common(14):
        print("  %3d  %s" % (v, k))
    print("\nlabel confusions (truth->got):")
    for k, v in confusions.most_common(10):
        print("  %3d  %s" % (v, k))
    print("\ncorrectly labelled but a joint > %.0f%% of height off:" % args.joint_fail)
    for k, v in worst_joint.most_common():
        print("  %3d  %s" % (v, k))
    print("\nfailing files: %s" % args.out)
    everyone = groups["all"]
    correct = 100.0 * sum(r["status"] == "correct" for r in everyone) / max(1, len(everyone))
    mislabelled = 100.0 * sum(r["status"] == "mislabelled" for r in everyone) / max(1, len(everyone))
    if correct < args.min_correct or mislabelled > args.max_mislabelled:
        print("FAIL: %.1f%% labelled right (at least %.1f%% wanted), %.1f%% mislabelled (at most %.1f%%)"
              % (correct, args.min_correct, mislabelled, args.max_mislabelled))
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
