#!/usr/bin/env python3
"""End-to-end test of the editor under Xvfb, driven by xdotool like a user with a mouse.

Starts its own Xvfb, runs `doodle edit FILE` with a temporary HOME, draws a motion doodle (the
character animates while it is drawn), saves with Ctrl+S, redraws the character with 7 links,
draws more motion, saves again, checks that the file reads back with the strokes drawn, measures
idle CPU, kills the editor with SIGKILL and checks that the restarted editor offers the autosave, browses to and opens a file with the Open
dialog and saves it under new names with Save as.
Screenshots land in OUT_DIR. Skips (exit 0, "SKIP") when Xvfb, xdotool or import are missing.

usage: tests/editor_e2e/editor_e2e.py [BUILD_DIR] [OUT_DIR]
"""
import glob
import json
import math
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BUILD = os.path.abspath(sys.argv[1]) if len(sys.argv) > 1 else os.path.join(ROOT, "build")
OUT = os.path.abspath(sys.argv[2]) if len(sys.argv) > 2 else tempfile.mkdtemp(prefix="doodle-e2e-")
DOODLE = os.path.join(BUILD, "bin", "doodle")
# Seconds between mouse events: 50 Hz, like a slow mouse. The editor stamps each event in the GLFW
# callback, so events that arrive within one frame keep their own times and none is lost.
STEP = 0.02

failures = []


def check(condition, message):
    print(("ok   " if condition else "FAIL ") + message, flush=True)
    if not condition:
        failures.append(message)


def xdo(*args):
    subprocess.run(["xdotool", *map(str, args)], check=True, env=ENV)


def shot(name, background=False):
    path = os.path.join(OUT, name)
    command = ["import", "-window", "root", path]
    if background:
        return subprocess.Popen(command, env=ENV)
    subprocess.run(command, check=True, env=ENV)
    return path


# --- Where the canvas is: the editor's default view (app/ui/editor_app.cpp place_camera) -------
# Menu bar 21 px + toolbar 37 px on top, timeline 150 px below, right column 400 px wide: the
# canvas is 880 x 512 at (0, 58); 3.4 m of height in view; the feet of the character at x = 0 are
# 0.9 m from the left edge, the ground 0.35 m above the bottom.
CANVAS_Y, CANVAS_H = 58, 512
PPM = CANVAS_H / 3.4
GROUND_Y = CANVAS_Y + CANVAS_H - 0.35 * PPM
X0 = 0.9 * PPM


def px(x, y):
    return int(round(X0 + x * PPM)), int(round(GROUND_Y - y * PPM))


def stroke(points, background_shot=None):
    """Draws one pen-down stroke through world points (metres) with one xdotool command chain, a
    frame's sleep between events; optionally takes a screenshot two thirds of the way."""
    def chain(pts):
        args = []
        for p in pts:
            x, y = px(*p)
            args += ["mousemove", x, y, "sleep", STEP]
        return args
    split = len(points) * 2 // 3 if background_shot else len(points)
    x, y = px(*points[0])
    xdo("mousemove", x, y, "sleep", STEP, "mousedown", 1, "sleep", STEP, *chain(points[1:split]))
    process = shot(background_shot, background=True) if background_shot else None
    xdo(*chain(points[split:]), "sleep", STEP, "mouseup", 1, "sleep", STEP)
    return process


def arc(x0, x1, height, n=20):
    """A gesture as world points: an arc from x0 to x1."""
    return [(x0 + (x1 - x0) * i / n, height * math.sin(math.pi * i / n)) for i in range(n + 1)]


def flip_arc(x0, x1, height, radius=0.2, n=30, steps=30):
    """A jump arc with one clockwise loop (a front flip) entered on its rising side, as
    tests/support/doodle_generator.cpp draws them: the loop top is the highest point."""
    base = arc(x0, x1, height, n)
    entry = n // 5
    (ax, ay), (bx, by) = base[entry - 1], base[entry + 1]
    length = math.hypot(bx - ax, by - ay)
    tx, ty = (bx - ax) / length, (by - ay) / length
    sx, sy = base[entry]
    cx, cy = sx + radius * ty, sy - radius * tx  # centre to the right of the travel: clockwise
    rx, ry = sx - cx, sy - cy
    advance = 0.4 * radius
    points = base[:entry + 1]
    for k in range(1, steps + 1):
        phi = -2 * math.pi * k / steps
        points.append((cx + rx * math.cos(phi) - ry * math.sin(phi) + advance * k / steps,
                       cy + rx * math.sin(phi) + ry * math.cos(phi)))
    points += [(x + advance, y) for x, y in base[entry + 1:]]
    return points


def doodle():
    """Walk, walk, jump, front flip, walk: one stroke."""
    points = arc(0.0, 0.6, 0.2)
    points += arc(0.6, 1.2, 0.2)[1:]
    points += arc(1.2, 2.4, 0.85, n=30)[1:]
    points += flip_arc(2.4, 3.5, 1.1)[1:]
    points += arc(3.58, 4.2, 0.2)[1:]
    return points


def link_outline(a, b, half_width, n=14):
    """A closed-ish ellipse around segment a-b, as a child draws a body part."""
    (ax, ay), (bx, by) = a, b
    cx, cy = (ax + bx) / 2, (ay + by) / 2
    length = math.hypot(bx - ax, by - ay) / 2
    ux, uy = (bx - ax) / (2 * length), (by - ay) / (2 * length)
    points = []
    for k in range(n + 1):
        t = 2 * math.pi * k / n
        along, across = length * 1.08 * math.cos(t), half_width * math.sin(t)
        points.append((cx + ux * along - uy * across, cy + uy * along + ux * across))
    return points


def character_links(x):
    """The 7 links of a side-view human standing at x, about 1.75 m tall."""
    hip, knee, ankle, toe = (x, 0.9), (x + 0.06, 0.5), (x, 0.09), (x + 0.24, 0.04)
    neck, top, shoulder, elbow, wrist = (x, 1.45), (x, 1.75), (x, 1.38), (x + 0.16, 1.12), (x + 0.36, 0.98)
    return [
        link_outline((x, 1.46), top, 0.11),        # head
        link_outline(hip, neck, 0.14),             # torso
        link_outline(shoulder, elbow, 0.045),      # upper arm
        link_outline(elbow, wrist, 0.04),          # lower arm
        link_outline(hip, knee, 0.065),            # upper leg
        link_outline(knee, ankle, 0.055),          # lower leg
        link_outline(ankle, toe, 0.04),            # foot
    ]


def cpu_seconds(pid):
    with open(f"/proc/{pid}/stat") as f:
        fields = f.read().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")


def wait_for_window(process, timeout=60):
    deadline = time.time() + timeout
    while time.time() < deadline:
        if process.poll() is not None:
            return None
        found = subprocess.run(["xdotool", "search", "--name", "doodle"], capture_output=True, text=True, env=ENV)
        if found.returncode == 0 and found.stdout.strip():
            return found.stdout.split()[0]
        time.sleep(0.2)
    return None


def window_name(window):
    found = subprocess.run(["xdotool", "getwindowname", window], capture_output=True, text=True, env=ENV)
    return found.stdout.strip()


# Rows of the Open / Save-as browser (app/ui/file_dialog.cpp), centred in the 1280x720 window:
# the folder listing starts at x 487; its first row (the ".." entry) is at y 230, 19 px a row.
LISTING_X, LISTING_ROW0, LISTING_ROW_H = 540, 230, 19


def listing_row(i):
    return LISTING_X, LISTING_ROW0 + i * LISTING_ROW_H


def wait_until(condition, timeout, poke=None):
    """condition()'s first true value, polled every 0.1 s, or None after timeout seconds. poke()
    runs every 0.3 s meanwhile: the editor draws frames (and writes its stats) only on events."""
    deadline = time.time() + timeout
    poked = 0.0
    while time.time() < deadline:
        value = condition()
        if value:
            return value
        if poke and time.time() - poked > 0.3:
            poke()
            poked = time.time()
        time.sleep(0.1)
    return None


def wiggle(x0=300, y=300):
    """Moves the mouse a little (no button): events that make the editor draw a frame."""
    xdo("mousemove", x0 + int(time.time() * 10) % 40, y)


def read_json_or_none(path):
    try:
        return read_json(path)
    except (OSError, ValueError):
        return None


def json_where(path, test, poke=None):
    """The JSON file's content once test(content) holds (the sketch after a save, an autosave, the
    stats after a key), or None after WAIT_TIMEOUT seconds."""
    return wait_until(lambda: (lambda s: s if s is not None and test(s) else None)(read_json_or_none(path)),
                      WAIT_TIMEOUT, poke=poke)


# Seconds a polled condition may take: a whole suite running beside the editor on two cores
# (llvmpipe drawing too) can slow a frame by seconds; a quick editor costs no more than it needs.
WAIT_TIMEOUT = 60


def replace_field_text(text):
    """Ctrl+A in the focused text field, then types text, and nothing more: the caller presses
    Enter at once, while the editor may still be feeding the characters to the field."""
    xdo("keydown", "ctrl", "keydown", "a", "keyup", "a", "keyup", "ctrl")
    xdo("type", "--delay", 30, text)


def browse_and_save_as(window, home, stats_path):
    """Ctrl+O, click into two folders, double-click a sketch; Save as with a typed name (.json is
    added) and Enter pressed right after it; Save as over another file asks first; the recent files
    remember both. Each step waits for what the editor shows (its stats file names the open prompt
    and the browser's folder; the window title; the files), never a fixed time."""
    def shows(test):
        # The dialog covers the middle: the mouse wiggles over the canvas's left edge, outside it.
        return wait_until(lambda: (lambda s: s if s is not None and test(s) else None)(read_json_or_none(stats_path)),
                          WAIT_TIMEOUT, poke=lambda: wiggle(20, 400))

    def titled(prefix):
        return wait_until(lambda: window_name(window).startswith(prefix), WAIT_TIMEOUT, poke=lambda: wiggle(20, 400))
    browse = os.path.join(OUT, "browse")
    shutil.rmtree(browse, ignore_errors=True)
    os.makedirs(os.path.join(browse, "sub"))
    copy = os.path.join(browse, "sub", "copy.json")
    shutil.copy(os.path.join(OUT, "e2e_doodle.json"), copy)
    for name in ("walk10.json", "walk2.json", "notes.txt"):
        shutil.copy(os.path.join(OUT, "e2e_doodle.json"), os.path.join(browse, name))
    # The dialog shows the folder of the open file (OUT): "..", "browse/", then OUT's sketches.
    xdo("key", "--clearmodifiers", "ctrl+o")
    check(shows(lambda s: s.get("open_prompt") == "Open sketch" and s.get("browser_folder") == OUT) is not None,
          "Ctrl+O shows the Open prompt in the open file's folder")
    shot("11_open_dialog.png")
    xdo("mousemove", *listing_row(1), "sleep", STEP, "click", 1)
    check(shows(lambda s: s.get("browser_folder") == browse) is not None, "a click on browse/ enters it")
    shot("12_open_dialog_browse.png")  # "..", "sub/", walk2.json, walk10.json; no notes.txt
    xdo("mousemove", *listing_row(1), "sleep", STEP, "click", 1)
    check(shows(lambda s: s.get("browser_folder") == os.path.join(browse, "sub")) is not None,
          "a click on sub/ enters it")
    xdo("mousemove", *listing_row(1), "sleep", STEP, "click", 1, "sleep", 0.1, "click", 1)
    check(titled("copy.json"),
          f"double-clicking copy.json opens it (title '{window_name(window)}')")
    xdo("key", "--clearmodifiers", "ctrl+shift+s")
    shows(lambda s: s.get("open_prompt") == "Save sketch as")
    replace_field_text("renamed")
    xdo("key", "Return")
    renamed = os.path.join(browse, "sub", "renamed.json")
    titled("rename")  # the save, whatever name it took: a lost last character gives "rename.json"
    check(window_name(window).startswith("renamed.json"), f"the title follows Save as ({window_name(window)})")
    check(os.path.exists(renamed), "Save as with a typed name and Enter at once writes renamed.json beside the open "
          f"file ({sorted(os.listdir(os.path.join(browse, 'sub')))})")
    before = os.path.getmtime(copy)
    xdo("key", "--clearmodifiers", "ctrl+shift+s")
    shows(lambda s: s.get("open_prompt") == "Save sketch as")
    replace_field_text("copy.json")
    xdo("key", "Return")
    asked = shows(lambda s: s.get("open_prompt") in ("Replace", ""))
    shot("13_replace_prompt.png")
    check(asked is not None and asked.get("open_prompt") == "Replace" and os.path.getmtime(copy) == before and
          window_name(window).startswith("renamed.json"),
          f"Save as over another file asks before replacing it (prompt {asked and asked.get('open_prompt')!r}, "
          f"files {sorted(os.listdir(os.path.join(browse, 'sub')))})")
    xdo("key", "Return")
    check(titled("copy.json") and os.path.getmtime(copy) > before, "Replace (Enter) writes it")
    recent = os.path.join(home, ".local/share/doodle/recent.json")
    listed = read_json(recent) if os.path.exists(recent) else []
    check(len(listed) >= 2 and listed[0] == copy and renamed in listed,
          f"the recent files list the files opened and saved, newest first ({listed[:3]})")


def read_json(path):
    with open(path) as f:
        return json.load(f)


def start_editor(path, stats, log_name):
    env = dict(ENV, DOODLE_EDITOR_STATS=stats)
    log = open(os.path.join(OUT, log_name), "w")
    process = subprocess.Popen([DOODLE, "edit", path], env=env, stdout=log, stderr=subprocess.STDOUT)
    window = wait_for_window(process)
    if window is not None:  # its first frames, which the stats file counts
        wait_until(lambda: (read_json_or_none(stats) or {}).get("frames", 0) > 0, WAIT_TIMEOUT, poke=wiggle)
    return process, window


def skip(reason):
    """Exit 0 with SKIP on a developer's machine; a failure where the tools must be
    (DOODLE_REQUIRE_TOOLS, set by scripts/test.sh after it installed them)."""
    if os.environ.get("DOODLE_REQUIRE_TOOLS", "0") not in ("", "0"):
        print(f"FAIL: {reason} (DOODLE_REQUIRE_TOOLS is set)")
        return 1
    print(f"SKIP: {reason}")
    return 0


def tail(path, lines=15):
    try:
        with open(path, errors="replace") as f:
            return "".join(f.readlines()[-lines:]).strip() or "(empty)"
    except OSError:
        return "(none)"


def start_xvfb():
    """Starts Xvfb on a display it picks itself (-displayfd: no clash with a server we cannot see,
    such as one in another mount namespace) and waits until it answers. -noreset: an X server
    resets when its last client leaves (the probe below, the editor killed on purpose), and a
    client connecting during the reset is refused. Returns (process, ":N")."""
    log = open(os.path.join(OUT, "xvfb.log"), "w")
    if os.environ.get("DOODLE_E2E_DISPLAY"):
        display = os.environ["DOODLE_E2E_DISPLAY"]
        process = subprocess.Popen(["Xvfb", display, "-screen", "0", "1280x720x24", "-nolisten", "tcp", "-noreset"],
                                   stdout=subprocess.DEVNULL, stderr=log)
    else:
        read_end, write_end = os.pipe()
        process = subprocess.Popen(["Xvfb", "-displayfd", str(write_end), "-screen", "0", "1280x720x24",
                                    "-nolisten", "tcp", "-noreset"], stdout=subprocess.DEVNULL, stderr=log,
                                   pass_fds=(write_end,))
        os.close(write_end)
        number = b""
        with os.fdopen(read_end, "rb") as pipe:  # Xvfb writes "N\n" once it listens, or closes on failure
            number = pipe.readline().strip()
        if not number:
            process.wait()
            return None, "it never reported a display"
        display = ":" + number.decode()
    for _ in range(100):
        if process.poll() is not None:
            return None, f"it exited with {process.returncode} on {display}"
        probe = subprocess.run(["xdotool", "getmouselocation"], capture_output=True, env=dict(ENV, DISPLAY=display))
        if probe.returncode == 0:
            return process, display
        time.sleep(0.1)
    process.terminate()
    process.wait()
    return None, f"no answer on {display} in 10 s"


def report_no_window(editor, log_name):
    state = "still running" if editor.poll() is None else f"exited with {editor.returncode}"
    print(f"the editor showed no window ({state}); {log_name}:\n{tail(os.path.join(OUT, log_name))}\n"
          f"xvfb.log:\n{tail(os.path.join(OUT, 'xvfb.log'))}", flush=True)


def open_editor(path, stats, log_name):
    """start_editor, and when no window appears, says why and tries once more: a start can lose
    a race with a loaded machine. Returns (process, window or None)."""
    editor, window = start_editor(path, stats, log_name)
    if window is None:
        report_no_window(editor, log_name)
        if editor.poll() is None:
            editor.kill()
        editor.wait()
        retry_log = log_name.replace(".log", "_retry.log")
        editor, window = start_editor(path, stats, retry_log)
        if window is None:
            report_no_window(editor, retry_log)
    return editor, window


def main():
    global ENV
    for tool in ("Xvfb", "xdotool", "import"):
        if not shutil.which(tool):
            return skip(f"{tool} is not installed (apt-get install xvfb xdotool imagemagick)")
    if not os.access(DOODLE, os.X_OK):
        return skip(f"{DOODLE} is not built")
    os.makedirs(OUT, exist_ok=True)
    home = tempfile.mkdtemp(prefix="doodle-e2e-home-")
    ENV = dict(os.environ, HOME=home)
    ENV.pop("XDG_DATA_HOME", None)
    ENV.pop("XDG_CONFIG_HOME", None)
    # A user who has seen the getting-started guide (the first run opens it over the canvas).
    os.makedirs(os.path.join(home, ".config/doodle"), exist_ok=True)
    with open(os.path.join(home, ".config/doodle/editor.json"), "w") as f:
        json.dump({"guide_seen": True}, f)
    xvfb, display = start_xvfb()
    if xvfb is None:
        return skip(f"Xvfb could not start ({display}); its log: {tail(os.path.join(OUT, 'xvfb.log'))}")
    ENV["DISPLAY"] = display
    editor = None
    try:
        sketch = os.path.join(OUT, "e2e_doodle.json")
        if os.path.exists(sketch):
            os.remove(sketch)
        stats_path = os.path.join(OUT, "stats.json")
        editor, window = open_editor(sketch, stats_path, "editor1.log")
        check(window is not None, "the editor opens a window titled doodle")
        if window is None:
            return 1
        shot("01_start.png")

        # Motion mode is the default: draw the doodle; a screenshot while the pen is still down.
        start = time.time()
        background = stroke(doodle(), background_shot="02_while_drawing.png")
        drawing_seconds = time.time() - start
        if background:
            background.wait()
        time.sleep(2.5)  # the live animation plays out
        shot("03_after_motion.png")
        xdo("key", "--clearmodifiers", "ctrl+s")
        saved = json_where(sketch, lambda s: s.get("motion")) or {}
        check(os.path.exists(sketch), "Ctrl+S writes the file named on the command line")
        motion = saved.get("motion", [])
        check(len(motion) == 1, f"the saved file has the one motion stroke drawn (got {len(motion)})")
        check(len(motion) == 1 and len(motion[0]) >= len(doodle()),
              f"the stroke has at least its {len(doodle())} mouse points ({len(motion[0]) if motion else 0})")
        if motion:
            xs = [p[0] for p in motion[0]]
            check(abs(xs[0] - 0.0) < 0.05 and abs(xs[-1] - 4.2) < 0.05,
                  f"the points are where the mouse went, in metres (x {xs[0]:.2f} .. {xs[-1]:.2f})")
            ts = [p[2] for p in motion[0]]
            check(all(b >= a for a, b in zip(ts, ts[1:])), "time never goes backwards")
            check(abs((ts[-1] - ts[0]) - drawing_seconds) < 1.0,
                  f"the times follow the drawing ({ts[-1] - ts[0]:.2f} s drawn in {drawing_seconds:.2f} s)")

        # Play it again and catch a frame of the replay.
        xdo("key", "r")
        time.sleep(1.2)
        shot("04_replay.png")

        # The gesture sheet (G) and the vocabulary panel.
        xdo("key", "g")
        time.sleep(0.6)
        shot("04b_gesture_sheet.png")
        xdo("key", "g")
        xdo("mousemove", 1078, 76, "sleep", STEP, "click", 1)
        time.sleep(0.6)
        shot("04c_vocabulary_panel.png")
        xdo("mousemove", 921, 76, "sleep", STEP, "click", 1)
        time.sleep(0.3)

        # Idle: once the replay is over nothing moves, and the editor should sleep.
        time.sleep(max(3.0, drawing_seconds))
        c0 = cpu_seconds(editor.pid)
        time.sleep(5.0)
        idle_cpu = (cpu_seconds(editor.pid) - c0) / 5.0 * 100
        check(idle_cpu < 10, f"idle CPU {idle_cpu:.1f}% over 5 s")

        # Character mode: redraw the character with 7 links.
        xdo("key", "--clearmodifiers", "ctrl+r")
        time.sleep(0.3)
        for i, link in enumerate(character_links(3.0)):
            stroke(link)
            if i == 3:
                shot("05_character_half.png")
        time.sleep(0.5)
        shot("06_character_done.png")
        xdo("key", "m")
        time.sleep(0.3)
        stroke(arc(3.0, 3.6, 0.2) + arc(3.6, 4.2, 0.2)[1:])
        time.sleep(2.0)
        shot("07_sketched_character_moves.png")
        xdo("key", "--clearmodifiers", "ctrl+s")
        saved = json_where(sketch, lambda s: len(s.get("motion", [])) >= 2) or {}
        check(len(saved.get("character", {}).get("strokes", [])) == 7, "the 7 character links are saved as strokes")
        check(len(saved.get("motion", [])) == 2, f"both motion strokes are saved ({len(saved.get('motion', []))})")
        recognized = subprocess.run([DOODLE, "character", "--json", sketch], capture_output=True, text=True)
        check(recognized.returncode == 0, "doodle character reads the saved character: " +
              (recognized.stdout.strip()[:200] if recognized.returncode == 0 else recognized.stderr.strip()))

        # Crash: an unsaved stroke, the autosave that has it (a few seconds), then SIGKILL.
        stroke(arc(4.2, 4.7, 0.18))
        autosave_dir = os.path.join(home, ".local/share/doodle/autosave")
        wait_until(lambda: any(len((read_json_or_none(path) or {}).get("motion", [])) == 3
                               for path in glob.glob(os.path.join(autosave_dir, "session-*.json"))),
                   WAIT_TIMEOUT, poke=wiggle)
        editor.send_signal(signal.SIGKILL)
        editor.wait()
        autosaves = sorted(glob.glob(os.path.join(autosave_dir, "session-*.json")))
        check(len(autosaves) == 1, f"an autosave of this editor's own survives kill -9 ({autosaves})")
        if autosaves:
            check(len(read_json(autosaves[0]).get("motion", [])) == 3, "the autosave has the unsaved third stroke")
        editor, window = open_editor(sketch, stats_path + ".2", "editor2.log")
        check(window is not None and editor.poll() is None, "the editor starts again after the crash")
        if window is None:
            return 1
        shot("08_recovery_offered.png")
        xdo("key", "Return")
        json_where(stats_path + ".2", lambda s: s.get("recovery_offered") == "" and s.get("open_prompt") == "",
                   poke=wiggle)
        shot("09_recovered.png")
        xdo("key", "--clearmodifiers", "ctrl+s")
        saved = json_where(sketch, lambda s: len(s.get("motion", [])) == 3) or {}
        check(len(saved.get("motion", [])) == 3, "the recovered stroke is saved back to the file")
        browse_and_save_as(window, home, stats_path + ".2")
        # Unsaved work: quitting asks first; Escape cancels; undoing back to the saved state
        # makes the document clean again, and then Ctrl+Q quits at once.
        stroke(arc(4.7, 5.1, 0.15))
        xdo("key", "--clearmodifiers", "ctrl+q")
        asked = json_where(stats_path + ".2", lambda s: s.get("open_prompt") == "Unsaved changes", poke=wiggle)
        shot("10_unsaved_prompt.png")
        check(asked is not None and editor.poll() is None, "Ctrl+Q with unsaved changes asks instead of quitting")
        xdo("key", "Escape")
        cancelled = json_where(stats_path + ".2", lambda s: s.get("open_prompt") == "", poke=wiggle)
        check(cancelled is not None and editor.poll() is None, "Escape cancels the quit")
        xdo("key", "--clearmodifiers", "ctrl+z")
        json_where(stats_path + ".2", lambda s: s.get("undo_depth", 0) < cancelled.get("undo_depth", 0) if cancelled else True,
                   poke=wiggle)
        xdo("key", "--clearmodifiers", "ctrl+q")
        try:
            editor.wait(timeout=WAIT_TIMEOUT)
        except subprocess.TimeoutExpired:
            pass
        check(editor.poll() == 0, "Ctrl+Q quits cleanly with nothing unsaved")
        left = glob.glob(os.path.join(autosave_dir, "session-*"))
        check(not left, f"a clean exit removes the autosave and its lock ({left})")

        if os.path.exists(stats_path):
            stats = read_json(stats_path)
            frame, latency = stats["busy_frame_ms"], stats["latency_ms"]
            cpu = stats["busy_frame_cpu_ms"]
            with open("/proc/loadavg") as f:
                load = f.read().split()[0]
            print(f"figures (load average {load} on {os.cpu_count()} cores): frame ms while drawing/animating median "
                  f"{frame['median']:.1f} p95 {frame['p95']:.1f} worst {frame['worst']:.1f} ({frame['count']} frames), "
                  f"process CPU ms per frame median {cpu['median']:.1f} worst {cpu['worst']:.1f}; "
                  f"pointer event -> swapped frame ms median "
                  f"{latency['median']:.1f} p95 {latency['p95']:.1f} worst {latency['worst']:.1f}; idle CPU {idle_cpu:.1f}%; "
                  f"recognition {stats['recompute_ms']['recognition']:.2f} ms + synthesis "
                  f"{stats['recompute_ms']['synthesis']:.2f} ms for {stats['motion_points']} points")
            # The frames drawn while the pen was down, where their time goes phase by phase, and the
            # slowest one's phases: printed, never asserted (speed is measured: docs/style.md).
            drawing = stats.get("drawing_frame_ms", {})

            def phases(key):
                return ", ".join(f"{name} {v['median']:.1f}/{v['p95']:.1f}/{v['worst']:.1f}"
                                 for name, v in stats.get(key, {}).items())

            def frame(key):
                worst = stats.get(key, {})
                return f"{worst.get('ms', 0):.1f} ms (wall " + ", ".join(
                    f"{n} {v:.1f}" for n, v in worst.get("wall", {}).items()) + "; main-thread CPU " + ", ".join(
                    f"{n} {v:.1f}" for n, v in worst.get("cpu", {}).items()) + "; main thread on the run queue " + \
                    ", ".join(f"{n} {v:.1f}" for n, v in worst.get("queue", {}).items()) + ")"
            print(f"while drawing: frame ms median {drawing.get('median', 0):.1f} p95 {drawing.get('p95', 0):.1f} "
                  f"worst {drawing.get('worst', 0):.1f}, {drawing.get('over_50', 0)} of {drawing.get('count', 0)} "
                  f"frames over 50 ms; phases ms median/p95/worst: wall {phases('drawing_phase_ms')}; main-thread "
                  f"CPU {phases('drawing_phase_cpu_ms')}; main thread on the run queue "
                  f"{phases('drawing_phase_queue_ms')}; the slowest frame {frame('worst_drawing_frame')}; the one "
                  f"with the most main-thread CPU {frame('worst_drawing_frame_by_cpu')}; slowest stats write "
                  f"(between frames, on the loop) {stats.get('stats_write_ms', 0):.1f} ms; still windows drawn anew "
                  f"{stats.get('still_windows', {}).get('redrawn', 0)} of {stats.get('still_windows', {}).get('frames', 0)} frames")
            starts = stats.get("live_start_ms", {})
            print(f"live: a gesture's end -> the character playing it, sketch ms median {starts.get('median', 0):.0f} "
                  f"p90 {starts.get('p90', 0):.0f} worst {starts.get('worst', 0):.0f} ({starts.get('count', 0)} gestures)")
    finally:
        if editor and editor.poll() is None:
            editor.kill()
            editor.wait()
        xvfb.terminate()
        xvfb.wait()
        shutil.rmtree(home, ignore_errors=True)
    print(f"screenshots in {OUT}")
    return verdict()


def verdict():
    """The exit status of a run: 1 when a check failed, else 0, said on the last line."""
    if failures:
        print(f"{len(failures)} checks failed")
        return 1
    print("all checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
