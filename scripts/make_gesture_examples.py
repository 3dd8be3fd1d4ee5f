#!/usr/bin/env python3
"""Writes a vocabulary's gesture sheet data (gestures.json): one clean example doodle per motion.

The examples are drawn here as clean parametric shapes and written only when `doodle recognize`
makes the intended motion of every one, so the sheet never teaches a gesture the recognizer
would not take. Vocabulary authors may as well draw their own examples by hand;
tests/vocabulary checks every example of every bundled vocabulary.

usage: scripts/make_gesture_examples.py [VOCABULARY_DIR ...]   (default: vocabularies/human and mechbot)
"""
import json
import math
import os
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DOODLE = os.path.join(ROOT, "build", "bin", "doodle")
RATE = 100.0  # samples per second


def arc(x0, x1, height, alpha=0.5, n=60, y0=0.0, y1=0.0):
    """A smooth arc from (x0, y0) to (x1, y1) whose apex `height` comes at alpha of the way."""
    pts = []
    for i in range(n + 1):
        u = i / n
        s = 0.5 * u / alpha if u < alpha else 0.5 + 0.5 * (u - alpha) / (1 - alpha)
        base = y0 + (y1 - y0) * (0 if s < 0.5 else 1)
        lift = math.sin(math.pi * s)
        y = (y0 + (height - y0) * lift) if s < 0.5 else (y1 + (height - y1) * lift)
        pts.append((x0 + (x1 - x0) * u, y))
    return pts


def quarter(x0, x1, y0, y1, n=40):
    """A quarter of an ellipse from (x0, y0) to (x1, y1): level at the high end."""
    rising = y1 > y0
    pts = []
    for i in range(n + 1):
        u = i / n
        a = math.pi / 2 * (u if rising else 1 - u)
        y = min(y0, y1) + abs(y1 - y0) * math.sin(a)
        pts.append((x0 + (x1 - x0) * u, y))
    return pts


def loop_at(pts, index, radius, clockwise, turns=1):
    """Inserts a round loop at pts[index] (the pen keeps going the way it went): a clockwise loop
    hangs below a path that travels right, a counter-clockwise one stands above it."""
    px, py = pts[index]
    travel = 1 if pts[-1][0] >= pts[0][0] else -1
    below = clockwise == (travel > 0)
    cx, cy = px, py - radius if below else py + radius
    start = math.atan2(py - cy, px - cx)
    sense = -1 if clockwise else 1
    curl = [(cx + radius * math.cos(start + sense * 2 * math.pi * k / 40),
             cy + radius * math.sin(start + sense * 2 * math.pi * k / 40)) for k in range(1, 40 * turns)]
    return pts[:index + 1] + curl + pts[index:]


def polyline(*corners, n=30):
    pts = [corners[0]]
    for a, b in zip(corners, corners[1:]):
        pts += [(a[0] + (b[0] - a[0]) * k / n, a[1] + (b[1] - a[1]) * k / n) for k in range(1, n + 1)]
    return pts


def timed(pts, seconds, t0=0.0):
    """Samples the path at RATE with a pen that eases in and out (slow at both ends)."""
    lengths = [0.0]
    for a, b in zip(pts, pts[1:]):
        lengths.append(lengths[-1] + math.dist(a, b))
    total = lengths[-1] or 1.0
    samples = max(2, int(seconds * RATE))
    out, j = [], 0
    for k in range(samples + 1):
        u = k / samples
        s = total * (u - math.sin(2 * math.pi * u) / (2 * math.pi))  # eased arc length
        while j + 1 < len(lengths) - 1 and lengths[j + 1] < s:
            j += 1
        span = lengths[j + 1] - lengths[j] or 1.0
        f = min(1.0, max(0.0, (s - lengths[j]) / span))
        x = pts[j][0] + (pts[j + 1][0] - pts[j][0]) * f
        y = pts[j][1] + (pts[j + 1][1] - pts[j][1]) * f
        out.append([round(x, 4), round(max(0.0, y), 4), round(t0 + u * seconds, 3)])
    return out


def hold(point, seconds, t0):
    return [[point[0], point[1], round(t0 + k / RATE, 3)] for k in range(1, int(seconds * RATE) + 1)]


def flip(clockwise, turns=1, twist=False):
    pts = arc(0.0, 1.6, 1.35, 0.5, n=80)
    top = max(range(len(pts)), key=lambda i: pts[i][1])
    if twist:  # a figure of eight: one loop each way
        pts = loop_at(pts, top, 0.16, True)
        return loop_at(pts, top + 40, 0.16, False)
    for _ in range(turns):
        pts = loop_at(pts, top, 0.18, clockwise)
    return pts


def one_stroke(pts, seconds):
    return [timed(pts, seconds)]


def leap():
    first = timed(arc(0.0, 0.55, 0.16), 0.55)
    second = timed(arc(0.55, 2.0, 0.9), 1.1, first[-1][2])
    return [first + second[1:]]


def stand():
    first = timed(arc(0.0, 0.6, 0.17), 0.6)
    still = hold(first[-1][:2], 0.8, first[-1][2])
    second = timed(arc(0.6, 1.2, 0.17), 0.6, still[-1][2])
    return [first + still + second[1:]]


# (motion, caption, strokes). The shown gesture is the last motion of that name.
EXAMPLES = [
    ("walk", "a low arc, apex near its middle", lambda: one_stroke(arc(0, 0.6, 0.18), 0.6)),
    ("tiptoe", "a low arc whose apex comes early", lambda: one_stroke(arc(0, 0.5, 0.16, 0.2), 0.6)),
    ("stomp_walk", "a low arc whose apex comes late", lambda: one_stroke(arc(0, 0.6, 0.22, 0.8), 0.7)),
    ("stiff_walk", "a low inverted V of two straight strokes",
     lambda: one_stroke(polyline((0, 0), (0.25, 0.24), (0.5, 0)), 0.6)),
    ("moonwalk", "a low arc with a loop at its top",
     lambda: one_stroke(loop_at(arc(0, 0.6, 0.2, n=60), 30, 0.05, True), 0.9)),
    ("shuffle", "a short straight stroke along the ground", lambda: one_stroke(polyline((0, 0), (0.45, 0)), 0.45)),
    ("slide", "a long straight stroke along the ground", lambda: one_stroke(polyline((0, 0), (1.7, 0)), 0.9)),
    ("stomp_in_place", "straight up and back down, below the jump line",
     lambda: one_stroke(polyline((0, 0), (0.0, 0.28), (0.01, 0)), 0.5)),
    ("tuck_jump", "straight up over the jump line and back down",
     lambda: one_stroke(polyline((0, 0), (0.0, 0.95), (0.01, 0)), 0.8)),
    ("hop", "a tall inverted V over the jump line", lambda: one_stroke(polyline((0, 0), (0.3, 0.75), (0.6, 0)), 0.8)),
    ("jump", "an arc over the jump line, feet together", lambda: one_stroke(arc(0, 1.5, 0.9), 1.0)),
    ("leap", "a jump arc after a walking step: feet apart", leap),
    ("front_flip", "a jump arc with a clockwise loop at its top", lambda: one_stroke(flip(True), 1.6)),
    ("back_flip", "a jump arc with a counter-clockwise loop at its top", lambda: one_stroke(flip(False), 1.6)),
    ("flip_twist", "a jump arc with a figure of eight at its top", lambda: one_stroke(flip(True, twist=True), 2.0)),
    ("butterfly", "a jump arc with a flat top over half its length",
     lambda: one_stroke(quarter(0, 0.45, 0.0, 1.0) + polyline((0.45, 1.0), (1.55, 1.0))[1:] +
                        quarter(1.55, 2.0, 1.0, 0.0)[1:], 1.5)),
    ("front_handspring", "a jump arc with a dip at its top (an m)",
     lambda: one_stroke(arc(0, 0.8, 1.1, 0.5, y1=0.7) + arc(0.8, 1.6, 1.1, 0.5, y0=0.7)[1:], 1.4)),
    ("stand", "the pen held still for more than half a second", stand),
]


# The mech-bot's gaits take the drawings of the human motions they stand in for
# (plugins/mechbot); the motions its vocabulary does without (it leaves them out, or does not
# load their plugin) have no drawing on its sheet.
MECHBOT_GAITS = {
    "tiptoe": ("skitter", "a low arc whose apex comes early: quick, low steps on the balls of the feet"),
    "stomp_walk": ("march", "a low arc whose apex comes late: a heavy step that settles"),
    "stomp_in_place": ("quake_stomp", "straight up and back down, below the jump line: a stomp that shakes the frame"),
    "tuck_jump": ("spring_jump", "straight up over the jump line and back down: crouch deep, spring"),
    "hop": ("thruster_hop", "a tall inverted V over the jump line: both feet off on the thrusters"),
}


def examples_for(vocabulary_dir):
    """(motion, caption, draw) of one vocabulary: the human's, or the mech-bot's with its gaits."""
    name = os.path.basename(os.path.normpath(vocabulary_dir))
    shown = subprocess.run([DOODLE, "vocab", "show", name, "--json"], capture_output=True, text=True, check=True)
    motions = {m["name"] for m in json.loads(shown.stdout)["motions"]}
    gaits = MECHBOT_GAITS if name == "mechbot" else {}
    examples = [gaits[m] + (draw,) if m in gaits else (m, caption, draw) for m, caption, draw in EXAMPLES]
    return [e for e in examples if e[0] in motions]


def recognized(strokes, vocabulary="human"):
    sketch = {"format": "motion-doodle", "version": 1, "vocabulary": vocabulary,
              "character": {"preset": vocabulary}, "motion": strokes}
    with tempfile.NamedTemporaryFile("w", suffix=".json", delete=False) as f:
        json.dump(sketch, f)
        path = f.name
    try:
        out = subprocess.run([DOODLE, "recognize", "--json", path], capture_output=True, text=True, check=True)
        result = json.loads(out.stdout)
        return [m["type"] for m in result["motions"]], "".join(t["token"] for t in result["tokens"])
    finally:
        os.unlink(path)


def main():
    dirs = sys.argv[1:] or [os.path.join(ROOT, "vocabularies", v) for v in ("human", "mechbot")]
    sheets, failed = [], False
    for d in dirs:
        gestures = []
        for motion, caption, draw in examples_for(d):
            strokes = draw()
            types, tokens = recognized(strokes, os.path.basename(os.path.normpath(d)))
            if motion not in types:
                print(f"make_gesture_examples: {motion} is recognized as {types} (tokens {tokens})", file=sys.stderr)
                failed = True
            gestures.append({"motion": motion, "caption": caption, "strokes": strokes})
        sheets.append((d, gestures))
    if failed:
        sys.exit(1)
    for d, gestures in sheets:
        path = os.path.join(d, "gestures.json")
        with open(path + ".tmp", "w") as f:
            f.write('{"gestures": [\n')
            f.write(",\n".join(json.dumps(g, separators=(",", ":")) for g in gestures))
            f.write("\n]}\n")
        os.replace(path + ".tmp", path)
        print(f"wrote {path} ({len(gestures)} gestures)")


if __name__ == "__main__":
    main()
