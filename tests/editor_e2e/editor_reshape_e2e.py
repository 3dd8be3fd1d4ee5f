#!/usr/bin/env python3
"""Window test of the doodle as a re-editable source (issue 15 item 10), under Xvfb, waiting on
conditions (the editor's stats file, files), never on fixed sleeps:

- a tap on a gesture's name on the canvas selects it and shows its start, apex and end handles;
- with them showing, the pointer on the path shows what the soft brush would move, and ] and [
  make the brush larger and smaller, that stretch with it (the inspector shows its radius);
- dragging the apex up re-recognizes the gesture while the button is held (its height rises in
  the stats before the release), and the release leaves one undo step;
- the saved file, read by `doodle recognize`, has the new height; Ctrl+Z gives the old height
  back, Ctrl+Shift+Z the new one;
- dragging a timeline block's end edge stretches that gesture's duration, one more undo step.

Screenshots land in OUT_DIR (reshape_*.png; reshape_apex_drag.png is docs/editor/apex_drag.png,
reshape_brush.png docs/editor/brush.png).
Skips (exit 0, "SKIP") without Xvfb, xdotool or import.

usage: tests/editor_e2e/editor_reshape_e2e.py [BUILD_DIR] [OUT_DIR]
"""
import json
import os
import subprocess
import sys
import time

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import editor_e2e as e2e  # noqa: E402  (reads BUILD_DIR and OUT_DIR from the same arguments)
import editor_newcomer_e2e as newcomer  # noqa: E402
import editor_windows_e2e as win  # noqa: E402
from editor_e2e import check, read_json_or_none, wait_until, wiggle, xdo  # noqa: E402

OUT = e2e.OUT
DOODLE = e2e.DOODLE
WAIT = win.WAIT_TIMEOUT
RAISE_M = 0.5  # how far the apex is dragged up


def heights(stats):
    return [m.get("height", 0) for m in stats.get("motions", [])]


def recognized_heights(path):
    read = subprocess.run([DOODLE, "recognize", "--json", path], capture_output=True, text=True)
    if read.returncode != 0:
        return []
    return [m.get("height", 0) for m in json.loads(read.stdout).get("motions", [])]


def centre(rect):
    return int(rect[0] + rect[2] / 2), int(rect[1] + rect[3] / 2)


def pixels_per_metre(stats):
    view, canvas = stats["view"], stats["canvas"]
    return canvas[3] / (view["max"][1] - view["min"][1])


def apex_drag():
    sketch = os.path.join(OUT, "reshape.json")
    steps = []
    for k in range(3):
        points = win.step_points(0.6 * k, 0.5 * k, length=0.6, height=0.15, n=24, seconds=0.5)
        steps += points if not steps else points[1:]
    on_path = win.step_points(0.6, 0.5, length=0.6, height=0.15, n=24, seconds=0.5)[6]  # the second step's
    win.write_sketch(sketch, [steps])
    editor = newcomer.start("reshape", sketch)
    if editor is None:
        return
    ready = editor.stats_where(lambda s: len(s.get("motions", [])) == 3 and "canvas.gesture.1" in s.get("widgets", {}))
    check(ready is not None, f"reshape: the three steps are recognized and named ({newcomer.stats_of(editor).get('motions')})")
    if ready is None:
        newcomer.quit_cleanly(editor, "reshape")
        return
    before = heights(ready)
    newcomer.tap_widget(editor, "canvas.gesture.1")
    picked = editor.stats_where(lambda s: s.get("selected_motion") == 1 and s.get("handles_for") == 1 and
                                "canvas.handle.apex" in s.get("widgets", {}))
    check(picked is not None and all(f"canvas.handle.{k}" in picked["widgets"] for k in ("start", "apex", "end")),
          f"reshape: a tap on the second step's name selects it and shows its handles "
          f"({newcomer.stats_of(editor).get('selected_motion')}, {sorted(newcomer.stats_of(editor).get('widgets', {}))[:8]})")
    if picked is None:
        newcomer.quit_cleanly(editor, "reshape")
        return
    e2e.shot("reshape_handles.png")
    brush_keys(editor, picked, on_path)
    depth = picked["undo_depth"]
    x, y = centre(newcomer.widget(editor, "canvas.handle.apex"))
    rise = int(RAISE_M * pixels_per_metre(picked))
    xdo("mousemove", x, y, "mousedown", 1)
    # Up in small moves, the button held: the editor reads the gesture anew as it goes.
    for k in range(1, 11):
        xdo("mousemove", x, y - rise * k // 10)
    # Frames are drawn on events: poke with the pointer a pixel to and fro where it holds the apex
    # (the usual wiggle would drag the apex along).
    def nudge():
        xdo("mousemove", x + int(time.time() * 10) % 2, y - rise)
    held = wait_until(lambda: (lambda s: s if s and s.get("reshaping") and heights(s)[1:2] and
                               heights(s)[1] > before[1] + 0.8 * RAISE_M else None)(read_json_or_none(editor.stats)),
                      WAIT, poke=nudge)
    check(held is not None, f"reshape: while the apex is dragged the step is read anew, higher ({heights(newcomer.stats_of(editor))}, before {before})")
    e2e.shot("reshape_apex_drag.png")
    xdo("mousemove", x, y - rise, "mouseup", 1)
    done = editor.stats_where(lambda s: not s.get("reshaping") and len(heights(s)) == 3 and
                              heights(s)[1] > before[1] + 0.8 * RAISE_M)
    check(done is not None and abs(heights(done)[1] - before[1] - RAISE_M) < 0.1 and
          abs(heights(done)[0] - before[0]) < 0.02,
          f"reshape: released, the second step is {RAISE_M} m higher and the first as it was "
          f"({done and heights(done)}, before {before})")
    check(done is not None and done["undo_depth"] == depth + 1,
          f"reshape: the whole drag is one undo step ({done and done['undo_depth']}, before {depth})")
    xdo("key", "--clearmodifiers", "ctrl+s")
    saved = wait_until(lambda: (lambda h: h if len(h) == 3 and h[1] > before[1] + 0.8 * RAISE_M else None)(
        recognized_heights(sketch)), WAIT, poke=wiggle)
    check(saved is not None, f"reshape: doodle recognize reads the saved file's step as higher ({recognized_heights(sketch)})")
    xdo("key", "--clearmodifiers", "ctrl+z")
    undone = editor.stats_where(lambda s: len(heights(s)) == 3 and abs(heights(s)[1] - before[1]) < 1e-6)
    check(undone is not None, f"reshape: Ctrl+Z gives the step its old height back ({heights(newcomer.stats_of(editor))})")
    xdo("key", "--clearmodifiers", "ctrl+shift+z")
    redone = editor.stats_where(lambda s: len(heights(s)) == 3 and heights(s)[1] > before[1] + 0.8 * RAISE_M)
    check(redone is not None, f"reshape: Ctrl+Shift+Z the new one ({heights(newcomer.stats_of(editor))})")
    time_stretch(editor)
    newcomer.quit_cleanly(editor, "reshape")


def brush_keys(editor, picked, on_path):
    """With the handles showing, the pointer on the path away from them shows what the soft brush
    would move; ] and [ make the brush larger and smaller, and that stretch with it; the inspector
    shows its Brush slider."""
    radius = picked.get("brush_radius_m", 0)
    check(radius > 0 and "inspector.brush" in picked.get("widgets", {}),
          f"brush: the inspector shows the soft brush's radius with the handles ({radius}, "
          f"{sorted(picked.get('widgets', {}))[:12]})")
    view, canvas = picked["view"], picked["canvas"]
    ppm = pixels_per_metre(picked)
    x = int(canvas[0] + (on_path[0] - view["min"][0]) * ppm)
    y = int(canvas[1] + (view["max"][1] - on_path[1]) * ppm)

    def hover():  # a pixel to and fro on the path: frames come, the pointer stays on it
        xdo("mousemove", x + int(time.time() * 10) % 2, y)

    def stats_where(test):
        return wait_until(lambda: (lambda s: s if s and test(s) else None)(read_json_or_none(editor.stats)), WAIT,
                          poke=hover)
    shown = stats_where(lambda s: s.get("brush_reach", 0) > 1)
    check(shown is not None, f"brush: the pointer on the path shows the points it would move "
          f"({newcomer.stats_of(editor).get('brush_reach')})")
    reach = shown.get("brush_reach", 0) if shown else 0
    xdo("key", "bracketright", "bracketright")
    larger = stats_where(lambda s: s.get("brush_radius_m", 0) > radius * 1.5 and s.get("brush_reach", 0) > reach)
    check(larger is not None, f"brush: ] twice makes it larger, and it reaches more of the path "
          f"({newcomer.stats_of(editor).get('brush_radius_m')} m, {newcomer.stats_of(editor).get('brush_reach')} points; "
          f"was {radius} m, {reach})")
    e2e.shot("reshape_brush.png")
    xdo("key", "bracketleft", "bracketleft")
    back = stats_where(lambda s: abs(s.get("brush_radius_m", 0) - radius) < 1e-9 and s.get("brush_reach") == reach)
    check(back is not None, f"brush: [ twice takes it back ({newcomer.stats_of(editor).get('brush_radius_m')} m, "
          f"{newcomer.stats_of(editor).get('brush_reach')} points)")


def time_stretch(editor):
    """A timeline block's end edge dragged right: that gesture lasts longer, the next as long."""
    stats = editor.stats_where(lambda s: "timeline.block.0" in s.get("widgets", {}) and len(s.get("motions", [])) == 3)
    if stats is None:
        check(False, "stretch: the timeline shows the blocks")
        return
    motions, depth = stats["motions"], stats["undo_depth"]
    durations = [m["t1"] - m["t0"] for m in motions]
    block = newcomer.widget(editor, "timeline.block.0")
    x, y = int(block[0] + block[2]) - 1, int(block[1] + block[3] / 2)
    xdo("mousemove", x, y, "mousedown", 1)
    for k in range(1, 6):
        xdo("mousemove", x + int(block[2]) * k // 5, y)
    xdo("mouseup", 1)

    def stretched(s):
        m = s.get("motions", [])
        return len(m) == 3 and not s.get("reshaping") and m[0]["t1"] - m[0]["t0"] > 1.5 * durations[0]
    done = editor.stats_where(stretched)
    check(done is not None and abs((done["motions"][1]["t1"] - done["motions"][1]["t0"]) - durations[1]) < 0.05 and
          done["undo_depth"] == depth + 1,
          f"stretch: dragging the first block's end edge makes it last longer, the next as long, in one undo step "
          f"({done and [(m['t0'], m['t1']) for m in done['motions']]}, before {[(m['t0'], m['t1']) for m in motions]})")
    e2e.shot("reshape_stretch.png")
    xdo("key", "--clearmodifiers", "ctrl+s")  # saved, so that Ctrl+Q quits without asking
    saved = wait_until(lambda: "*" not in (e2e.window_name(editor.window) or "*"), WAIT, poke=wiggle)
    check(saved, f"stretch: saved ({e2e.window_name(editor.window)!r})")


def main():
    return win.run_window_tests("reshape", lambda home: apex_drag())


if __name__ == "__main__":
    sys.exit(main())
