#!/usr/bin/env python3
"""The recorded corpus (issue 11 item 6): doodles drawn with the mouse into the real editor under
Xvfb, each saved by the editor (Ctrl+S) together with its input log (`doodle edit --record`), so
that the fixture holds what the editor's input path makes of a hand's events: X11 pointer events at
whole pixels (6.6 mm at the default zoom), stamped by the editor's clock, through its input queue.

The doodles are planned here from the contract's core gestures with shapes of their own (none of
corpus A's or B's shape code), each gesture drawn with margins from the thresholds so that its label
is the contract's, not a guess:

  record: python3 tests/outside/record_corpus.py record --n 100 --seed 1 --out tests/fixtures/recorded
  score:  python3 tests/outside/record_corpus.py score tests/fixtures/recorded [--doodle build/bin/doodle]
          [--min-correct PCT] [--min-doodles PCT]

Scoring runs `doodle recognize --json` on each saved sketch and compares the motions, in order, with
the planned labels (type and direction); it also checks that the saved strokes are the log's pen
strokes (the log and the file agree), and exits 1 below the floors.
"""
import argparse
import json
import math
import os
import random
import subprocess
import sys
import tempfile
import time
from concurrent.futures import ThreadPoolExecutor

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))

# --- Planning: gestures as world points (metres) and the label the contract gives them ----------

H_WALK, D_MAXSTEP = 0.40, 1.00  # the preset human's jump line and longest step (CONTRACT.md)
FEET_APART_AFTER = {"walk", "tiptoe", "stomp_walk", "stiff_walk", "leap"}  # a jump arc after these is a leap


def skewed_arc(rng, x0, length, height, alpha, n):
    """A low or high arc from (x0, 0) over `length` whose apex is at the fraction alpha of the way,
    each half a sine quarter raised to its own power (rounder or more pointed), sampled at n points."""
    power = rng.uniform(0.8, 1.3)
    points = []
    for i in range(n + 1):
        u = i / n
        # Each half maps onto a quarter sine: the apex lands at u = alpha.
        s = 0.5 * u / alpha if u <= alpha else 0.5 + 0.5 * (u - alpha) / (1 - alpha)
        points.append((x0 + length * u, height * math.sin(math.pi * s) ** power))
    return points


def loop_arc(rng, x0, length, height, clockwise, loops, n):
    """A jump arc with `loops` loops at its top, each a circle of radius r entered at the top and
    drawn in the given sense, the arc going on from where the loop closed (drifting forward a little)."""
    base = skewed_arc(rng, x0, length, height, rng.uniform(0.42, 0.58), n)
    top = max(range(len(base)), key=lambda i: base[i][1])
    # Small against the arc, so that the loop hangs clear of the arc's own sides.
    radius = rng.uniform(0.10, 0.16) * min(1.0, height / 0.9, length / 1.2)
    out = base[:top + 1]
    cx_shift = 0.0
    for _ in range(loops):
        tx, ty = out[-1]
        # Entered at the top heading along the arc: a clockwise loop turns right, so it hangs
        # below the top; a counter-clockwise one turns left and stands above it.
        sign = -1 if clockwise else 1
        cx, cy = tx, ty - radius if clockwise else ty + radius
        start = math.pi / 2 if clockwise else -math.pi / 2
        steps = 26
        drift = rng.uniform(0.05, 0.12)
        for k in range(1, steps + 1):
            phi = start + sign * 2 * math.pi * k / steps
            out.append((cx + radius * math.cos(phi) + drift * k / steps, cy + radius * math.sin(phi)))
        cx_shift += drift
    out += [(x + cx_shift, y) for x, y in base[top + 1:]]
    return out


def plan_gesture(rng, kind, x0, direction):
    """(points, label, seconds to draw, hold after) for one gesture starting at x0."""
    d = direction
    if kind in ("walk", "tiptoe", "stomp_walk"):
        length, height = rng.uniform(0.35, 0.8), rng.uniform(0.1, 0.3)
        alpha = {"walk": rng.uniform(0.44, 0.56), "tiptoe": rng.uniform(0.16, 0.26), "stomp_walk": rng.uniform(0.74, 0.84)}[kind]
        points = skewed_arc(rng, 0, length, height, alpha, 18)
        seconds = rng.uniform(0.45, 0.8)
    elif kind == "stiff_walk":
        # Sides at 30 to 60 degrees: the top turns 60 to 120 degrees, a corner beyond doubt.
        length = rng.uniform(0.4, 0.8)
        height = min(0.32, 0.5 * length * math.tan(math.radians(rng.uniform(30, 60))))
        half = 8
        points = [(length * 0.5 * i / half, height * i / half) for i in range(half + 1)]
        points += [(length * (0.5 + 0.5 * i / half), height * (1 - i / half)) for i in range(1, half + 1)]
        seconds = rng.uniform(0.5, 0.8)
    elif kind in ("jump", "leap"):
        length, height = rng.uniform(0.8, 1.5), rng.uniform(0.65, 1.1)
        points = skewed_arc(rng, 0, length, height, rng.uniform(0.42, 0.58), 26)
        seconds = rng.uniform(0.6, 1.0)
    elif kind in ("front_flip", "back_flip"):
        length, height = rng.uniform(1.0, 1.5), rng.uniform(0.85, 1.2)
        # A front flip's loop turns clockwise whichever way the arc travels (CONTRACT.md): drawn
        # towards -x the mirrored shape below turns the other way, so plan it mirrored.
        clockwise = (kind == "front_flip") == (d > 0)
        points = loop_arc(rng, 0, length, height, clockwise, 1, 26)
        seconds = rng.uniform(1.0, 1.5)
    elif kind == "shuffle":
        length = rng.uniform(0.3, 0.7)
        points = [(length * i / 10, 0.0) for i in range(11)]
        seconds = rng.uniform(0.35, 0.6)
    elif kind == "slide":
        length = rng.uniform(1.3, 1.7)
        points = [(length * i / 16, 0.0) for i in range(17)]
        seconds = rng.uniform(0.6, 0.9)
    elif kind == "stomp_in_place":
        height = rng.uniform(0.2, 0.3)
        points = [(0.0, height * i / 6) for i in range(7)] + [(0.0, height * (1 - i / 6)) for i in range(1, 7)]
        seconds = rng.uniform(0.4, 0.6)
    else:
        raise ValueError(kind)
    world = [(x0 + d * x, y) for x, y in points]
    label = (kind, None if kind == "stomp_in_place" else ("forward" if d > 0 else "backward"))
    return world, label, seconds


def plan_doodle(rng):
    """A doodle: 3 to 6 gestures in one stroke or several, with stands between some; the labels in
    order. Jump arcs are a jump or a leap by what came before (the contract's feet rule)."""
    direction = 1 if rng.random() < 0.75 else -1
    x = rng.uniform(-0.5, 0.2) if direction > 0 else rng.uniform(4.0, 4.6)
    steps = ["walk", "tiptoe", "stomp_walk", "stiff_walk"]
    kinds = []
    for i in range(rng.randint(3, 6)):
        r = rng.random()
        kinds.append(rng.choice(steps) if r < 0.45 else
                     "jump_arc" if r < 0.6 else
                     rng.choice(["front_flip", "back_flip"]) if r < 0.72 else
                     rng.choice(["shuffle", "stomp_in_place"]) if r < 0.84 else
                     "slide" if r < 0.9 else "stand")
    if kinds[0] == "stand":
        kinds[0] = "walk"
    strokes, labels, previous = [], [], "stand"
    current, clock = [], 0.0
    for kind in kinds:
        if kind == "stand" and previous == "stand":
            continue
        if kind == "jump_arc" and previous == "stomp_in_place":
            kind = "walk"  # the contract names no foot rule for a jump straight out of a stomp
        if kind == "stand":
            last = current[-1] if current else strokes[-1][-1]  # held before the pen lifts
            last["hold"] = rng.uniform(0.75, 1.0)
            labels.append(("stand", None))
            previous = "stand"
            continue
        if kind == "jump_arc":
            kind = "leap" if previous in FEET_APART_AFTER else "jump"
        if kind in ("shuffle", "slide") and previous in ("shuffle", "slide") and current:
            # Two strokes along the ground in one are one stroke along the ground: lift the pen.
            strokes.append(current)
            current = []
        points, label, seconds = plan_gesture(rng, kind, x, direction)
        # Where the room ends, the doodle ends.
        if not (-0.8 < points[-1][0] < 4.8):
            break
        current.append({"points": points, "seconds": seconds, "hold": 0.0})
        labels.append(label)
        previous = kind
        x = points[-1][0]
        # Sometimes the pen is lifted between gestures (a pen-up longer than a stand is one too).
        if rng.random() < 0.2:
            strokes.append(current)
            current = []
    if current:
        strokes.append(current)
    # A trailing stand, if any, stays (the pen held at the end, then lifted).
    return strokes, labels


# --- Drawing into the editor ---------------------------------------------------------------------


def record(args):
    sys.path.insert(0, os.path.join(ROOT, "tests", "editor_e2e"))
    sys.argv = [sys.argv[0], args.build, tempfile.mkdtemp(prefix="doodle-record-")]
    import editor_e2e as e2e  # noqa: E402  (its Xvfb, xdotool and canvas helpers)
    for tool in ("Xvfb", "xdotool"):
        if not __import__("shutil").which(tool):
            print(f"{tool} is not installed (apt-get install xvfb xdotool)")
            return 1
    os.makedirs(args.out, exist_ok=True)
    home = tempfile.mkdtemp(prefix="doodle-record-home-")
    e2e.ENV = dict(os.environ, HOME=home)
    e2e.ENV.pop("XDG_DATA_HOME", None)
    xvfb, display = e2e.start_xvfb()
    if xvfb is None:
        print(f"Xvfb could not start: {display}")
        return 1
    e2e.ENV["DISPLAY"] = display
    rng = random.Random(args.seed)
    made = 0
    try:
        for index in range(args.first, args.first + args.n):
            strokes, labels = plan_doodle(rng)
            name = f"r{index:03d}"
            sketch = os.path.abspath(os.path.join(args.out, name + ".json"))
            log = os.path.abspath(os.path.join(args.out, name + ".log"))
            for path in (sketch, log):
                if os.path.exists(path):
                    os.remove(path)
            editor = subprocess.Popen([e2e.DOODLE, "edit", sketch, "--record", log], env=e2e.ENV,
                                      stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
            window = e2e.wait_for_window(editor)
            if window is None:
                editor.kill()
                editor.wait()
                print(f"{name}: no window", flush=True)
                continue
            time.sleep(0.8)  # first frames
            for stroke in strokes:
                draw_stroke(e2e, stroke)
                e2e.xdo("sleep", rng.uniform(0.1, 0.3))
            e2e.xdo("key", "--clearmodifiers", "ctrl+s")
            saved = e2e.wait_until(lambda: os.path.exists(sketch), 20)
            e2e.xdo("key", "--clearmodifiers", "ctrl+q")
            try:
                editor.wait(timeout=30)
            except subprocess.TimeoutExpired:
                editor.kill()
                editor.wait()
            if not saved or not os.path.exists(log):
                print(f"{name}: not saved (file {bool(saved)}, log {os.path.exists(log)})", flush=True)
                continue
            with open(os.path.join(args.out, name + ".expected.json"), "w") as f:
                json.dump({"motions": [{"type": t, "direction": d} for t, d in labels]}, f)
                f.write("\n")
            made += 1
            print(f"{name}: {' '.join(t for t, _ in labels)}", flush=True)
    finally:
        xvfb.terminate()
        xvfb.wait()
    print(f"recorded {made} of {args.n}")
    return 0 if made == args.n else 1


def draw_stroke(e2e, gestures):
    """One pen-down stroke through the gestures, each at its own pace (xdotool sleeps between
    moves), the pen held still where a gesture is followed by a stand."""
    first = gestures[0]["points"][0]
    x, y = e2e.px(*first)
    chain = ["mousemove", x, y, "sleep", 0.03, "mousedown", 1]
    for g in gestures:
        points = g["points"][1:]
        pause = g["seconds"] / max(1, len(points))
        for p in points:
            x, y = e2e.px(*p)
            chain += ["mousemove", x, y, "sleep", round(pause, 3)]
        if g["hold"] > 0:
            chain += ["sleep", round(g["hold"], 3)]
    chain += ["mouseup", 1]
    e2e.xdo(*chain)


# --- Scoring -------------------------------------------------------------------------------------


def log_strokes(path):
    """The motion strokes the log's pen events make (down, move/hold, up) as [[x, y], ...]."""
    strokes, current = [], None
    with open(path) as f:
        for line in f:
            event = json.loads(line)
            kind = event.get("e")
            if kind == "down":
                current = [(event["x"], event["y"])]
            elif kind in ("move", "hold") and current is not None:
                current.append((event["x"], event["y"]))
            elif kind in ("up", "cancel") and current is not None:
                if kind == "up":
                    strokes.append(current)
                current = None
    return strokes


def align(expected, got):
    """Edit-distance alignment; the number of expected motions matched exactly."""
    n, m = len(expected), len(got)
    cost = [[0] * (m + 1) for _ in range(n + 1)]
    for i in range(n + 1):
        cost[i][0] = i
    for j in range(m + 1):
        cost[0][j] = j
    for i in range(1, n + 1):
        for j in range(1, m + 1):
            cost[i][j] = min(cost[i - 1][j] + 1, cost[i][j - 1] + 1,
                             cost[i - 1][j - 1] + (0 if expected[i - 1] == got[j - 1] else 1))
    i, j, right = n, m, 0
    while i > 0 and j > 0:
        if cost[i][j] == cost[i - 1][j - 1] + (0 if expected[i - 1] == got[j - 1] else 1):
            right += expected[i - 1] == got[j - 1]
            i, j = i - 1, j - 1
        elif cost[i][j] == cost[i - 1][j] + 1:
            i -= 1
        else:
            j -= 1
    return right, cost[n][m]


def score(args):
    names = sorted(f[:-len(".expected.json")] for f in os.listdir(args.folder) if f.endswith(".expected.json"))
    if not names:
        print(f"no recorded doodles in {args.folder}")
        return 1

    def one(name):
        base = os.path.join(args.folder, name)
        expected = [(m["type"], m.get("direction")) for m in json.load(open(base + ".expected.json"))["motions"]]
        result = subprocess.run([args.doodle, "recognize", "--json", base + ".json"], capture_output=True, text=True,
                                timeout=60)
        if result.returncode != 0:
            return name, expected, None, result.stderr.strip(), True
        got = [(m["type"], m.get("direction")) for m in json.loads(result.stdout)["motions"]]
        saved = [[(p[0], p[1]) for p in s] for s in json.load(open(base + ".json")).get("motion", [])]
        logged = log_strokes(base + ".log")
        # The file holds the log's strokes (the editor may drop a repeated point, never move one).
        agree = len(saved) == len(logged) and all(
            abs(a[0][0] - b[0][0]) < 1e-3 and abs(a[-1][0] - b[-1][0]) < 1e-3 for a, b in zip(saved, logged))
        return name, expected, got, "", agree

    with ThreadPoolExecutor(2) as pool:
        results = list(pool.map(one, names))
    motions = right = whole = 0
    disagree = []
    for name, expected, got, error, agree in results:
        motions += len(expected)
        if got is None:
            print(f"{name}: recognize failed: {error}")
            continue
        r, distance = align(expected, got)
        right += r
        whole += distance == 0
        if not agree:
            disagree.append(name)
        if distance and args.verbose:
            print(f"{name}: expected {' '.join(t for t, _ in expected)}\n{'':6}got      {' '.join(t for t, _ in got)}")
    pct_right, pct_whole = 100.0 * right / motions, 100.0 * whole / len(results)
    print(f"recorded corpus {args.folder}: {len(results)} doodles, {motions} motions: "
          f"{pct_right:.1f} % of motions right, {pct_whole:.1f} % of doodles entirely right")
    status = 0
    if disagree:
        print(f"the saved file and the input log disagree for {len(disagree)}: {' '.join(disagree[:10])}")
        status = 1
    if args.min_correct is not None and pct_right < args.min_correct:
        print(f"FAIL: {pct_right:.1f} % of motions right < floor {args.min_correct} %")
        status = 1
    if args.min_doodles is not None and pct_whole < args.min_doodles:
        print(f"FAIL: {pct_whole:.1f} % of doodles entirely right < floor {args.min_doodles} %")
        status = 1
    return status


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    sub = parser.add_subparsers(dest="command", required=True)
    rec = sub.add_parser("record", help="draw doodles into the editor under Xvfb and keep file + log")
    rec.add_argument("--n", type=int, default=100)
    rec.add_argument("--first", type=int, default=0, help="number of the first doodle (names r000...)")
    rec.add_argument("--seed", type=int, default=1)
    rec.add_argument("--out", default=os.path.join(ROOT, "tests", "fixtures", "recorded"))
    rec.add_argument("--build", default=os.path.join(ROOT, "build"))
    sc = sub.add_parser("score", help="recognize the recorded doodles and compare with their plans")
    sc.add_argument("folder")
    sc.add_argument("--doodle", default=os.path.join(ROOT, "build", "bin", "doodle"))
    sc.add_argument("--min-correct", type=float, metavar="PCT")
    sc.add_argument("--min-doodles", type=float, metavar="PCT")
    sc.add_argument("--verbose", action="store_true")
    args = parser.parse_args()
    return record(args) if args.command == "record" else score(args)


if __name__ == "__main__":
    sys.exit(main())
