#!/usr/bin/env python3
"""Window tests of the real editor under Xvfb that wait on conditions (files, window names, the
editor's stats file), never on fixed sleeps:

- a 400-step doodle (about 95 KB) and a doodle spanning three days open, draw their timeline (once
  a SIGFPE in ImGui's PathArcToFast, and a tick loop that ate 1.5 GB), keep answering and quit
  cleanly;
- two editors at once: B, started while A has unsaved work, does not offer A's live autosave;
  after kill -9 of A, C offers it, and restoring it gives A's strokes;
- a plugin that passes its trial run and crashes later on a gesture kills the editor, which names
  it on stderr and keeps the strokes drawn before for the next start;
- taps (press and release with no delay, within one frame, as a tablet gives) do what clicks do: a
  tap on an inspector tab shows that tab's content, even with the pointer over another widget just
  before; Escape closes a menu, and a tap on another menu title then opens it;
- File > Export renders in the editor's own process, and the file arrives.

Reuses tests/editor_e2e/editor_e2e.py's Xvfb, xdotool and drawing helpers. Skips (exit 0, "SKIP")
when Xvfb, xdotool or import are missing.

usage: tests/editor_e2e/editor_windows_e2e.py [BUILD_DIR] [OUT_DIR]
"""
import glob
import hashlib
import json
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import editor_e2e as e2e  # noqa: E402  (reads BUILD_DIR and OUT_DIR from the same arguments)
from editor_e2e import arc, check, read_json_or_none, stroke, tail, wait_until, wiggle, xdo  # noqa: E402

OUT = e2e.OUT
DOODLE = e2e.DOODLE
START_TIMEOUT = 60  # seconds for a window to show up on a loaded 2-core machine
# Conditions are polled, so a generous limit costs nothing when the editor is quick; a whole suite
# running beside it on two cores (llvmpipe drawing too) can slow a frame by seconds.
WAIT_TIMEOUT = 60


class Editor:
    """`doodle edit PATH` with its own stats file and log."""

    def __init__(self, name, path):
        self.name = name
        self.stats = os.path.join(OUT, f"windows_{name}_stats.json")
        self.log_path = os.path.join(OUT, f"windows_{name}.log")
        if os.path.exists(self.stats):
            os.remove(self.stats)
        env = dict(e2e.ENV, DOODLE_EDITOR_STATS=self.stats)
        self.log = open(self.log_path, "w")
        self.process = subprocess.Popen([DOODLE, "edit", path], env=env, stdout=self.log, stderr=subprocess.STDOUT)
        self.window = wait_until(self.find_window, START_TIMEOUT)

    def find_window(self):
        if self.process.poll() is not None:
            return None
        found = subprocess.run(["xdotool", "search", "--all", "--pid", str(self.process.pid), "--name", "doodle"],
                               capture_output=True, text=True, env=e2e.ENV)
        return found.stdout.split()[0] if found.returncode == 0 and found.stdout.strip() else None

    def running(self):
        return self.process.poll() is None

    def stats_where(self, test, timeout=WAIT_TIMEOUT):
        """The editor's stats once test(stats) holds (the editor must be drawing frames to write
        them: the mouse is wiggled meanwhile), or None."""
        def ready():
            stats = read_json_or_none(self.stats)
            return stats if stats is not None and test(stats) else None
        return wait_until(ready, timeout, poke=wiggle)

    def quit(self, timeout=WAIT_TIMEOUT):
        """Ctrl+Q, and the exit status (None when it did not exit)."""
        if not self.running():
            return self.process.returncode
        xdo("key", "--clearmodifiers", "ctrl+q")
        try:
            return self.process.wait(timeout=timeout)
        except subprocess.TimeoutExpired:
            return None

    def kill(self):
        if self.running():
            self.process.send_signal(signal.SIGKILL)
        self.process.wait()
        self.log.close()

    def tail(self):
        return tail(self.log_path)


def rss_mb(pid):
    try:
        with open(f"/proc/{pid}/status") as f:
            for line in f:
                if line.startswith("VmRSS:"):
                    return int(line.split()[1]) / 1024
    except OSError:
        pass
    return 0


def write_sketch(path, strokes):
    with open(path, "w") as f:
        json.dump({"format": "motion-doodle", "version": 1, "vocabulary": "human", "character": {"preset": "human"},
                   "motion": [[[round(x, 3), round(y, 3), round(t, 3)] for x, y, t in s] for s in strokes]}, f,
                  separators=(",", ":"))


def step_points(x0, t0, length=0.5, height=0.15, n=11, seconds=0.4):
    return [(x, y, t0 + seconds * i / n) for i, (x, y) in enumerate(arc(x0, x0 + length, height, n))]


def long_doodles():
    """A 400-step doodle in one stroke (about 95 KB), and two steps three days apart."""
    steps = []
    for k in range(400):
        points = step_points(0.5 * k, 0.4 * k)
        steps += points if not steps else points[1:]
    long_path = os.path.join(OUT, "windows_400_steps.json")
    write_sketch(long_path, [steps])
    days_path = os.path.join(OUT, "windows_three_days.json")
    write_sketch(days_path, [step_points(0, 0), step_points(0.5, 3 * 86400.0)])
    return (long_path, len(steps)), (days_path, 2 * 12)


def open_draw_and_quit(name, path, points):
    """The editor opens the file, draws frames with its timeline and keeps answering, then quits."""
    editor = Editor(name, path)
    check(editor.window is not None, f"{name}: the editor opens a window ({editor.tail() if not editor.window else ''})")
    if editor.window is None:
        editor.kill()
        return
    stats = editor.stats_where(lambda s: s.get("motion_points") == points and s.get("frames", 0) > 0)
    check(stats is not None and editor.running(),
          f"{name}: it draws frames of the {points}-point doodle, timeline included "
          f"({'running' if editor.running() else f'exited with {editor.process.returncode}'}; {editor.tail()})")
    frames = stats.get("frames", 0) if stats else 0
    later = editor.stats_where(lambda s: s.get("frames", 0) > frames)
    check(later is not None, f"{name}: it keeps drawing frames when poked (it answers)")
    check(rss_mb(editor.process.pid) < 1024, f"{name}: it stays under 1 GB ({rss_mb(editor.process.pid):.0f} MB)")
    e2e.shot(f"windows_{name}.png")
    status = editor.quit()
    check(status == 0, f"{name}: Ctrl+Q quits cleanly (status {status})")
    editor.kill()


def fresh_editor(name, file_name):
    """An editor on a new sketch OUT/file_name (removed first): (the Editor, the sketch's path), or
    (None, path) when no window showed up (a failed check says so)."""
    sketch = os.path.join(OUT, file_name)
    if os.path.exists(sketch):
        os.remove(sketch)
    editor = Editor(name, sketch)
    check(editor.window is not None, f"{name}: the editor opens a window ({editor.tail() if not editor.window else ''})")
    if editor.window is None:
        editor.kill()
        return None, sketch
    return editor, sketch


def two_editors(home):
    """B started while A has unsaved work leaves A's autosave alone; C, after A's kill -9, offers it."""
    autosaves = os.path.join(home, ".local/share/doodle/autosave")
    a, sketch = fresh_editor("A", "windows_two_editors.json")
    if a is None:
        return
    drawn = arc(0.0, 0.6, 0.2) + arc(0.6, 1.2, 0.2)[1:]
    # Drawn once the editor draws frames, and again if a loaded machine kept the first stroke from
    # reaching it (the check below is on the autosave of a stroke the editor did get).
    a.stats_where(lambda s: s.get("frames", 0) > 0)
    for _ in range(2):
        stroke(drawn)
        if a.stats_where(lambda s: s.get("motion_points", 0) > 0, timeout=20):
            break

    def a_autosave():
        for path in glob.glob(os.path.join(autosaves, f"session-{a.process.pid}-*.json")):
            content = read_json_or_none(path)
            if content and len(content.get("motion", [])) == 1:
                return path
        return None
    a_file = wait_until(a_autosave, WAIT_TIMEOUT, poke=wiggle)
    check(a_file is not None, f"A autosaves its unsaved stroke ({os.listdir(autosaves) if os.path.isdir(autosaves) else []})")
    if a_file is None:
        a.kill()
        return

    b = Editor("B", os.path.join(OUT, "windows_b.json"))
    check(b.window is not None, f"B: a second editor opens beside A ({b.tail() if not b.window else ''})")
    b_stats = b.stats_where(lambda s: "recovery_offered" in s) if b.window else None
    check(b_stats is not None and b_stats["recovery_offered"] == "",
          f"B does not offer A's live autosave ({b_stats.get('recovery_offered') if b_stats else 'no stats'})")
    check(os.path.exists(a_file), "A's autosave is still there after B started")
    b.kill()
    a.kill()  # kill -9: A's drawing is only in its autosave now
    check(os.path.exists(a_file), "A's autosave survives its kill -9")

    offered, motion = restart_and_restore("C", sketch)
    check(offered == a_file, f"C offers A's drawing for recovery ({offered})")
    xs = [p[0] for p in motion[0]] if len(motion) == 1 else []
    check(len(motion) == 1 and len(motion[0]) >= len(drawn) and abs(xs[0]) < 0.05 and abs(xs[-1] - 1.2) < 0.05,
          f"the restored drawing, saved, is A's stroke ({len(motion)} strokes, x {xs[:1]} .. {xs[-1:]})")


def restart_and_restore(name, sketch):
    """Starts the editor again on sketch, restores the crashed session it offers (Enter) and saves
    it (Ctrl+S), then quits: (the autosave it offered or None, the motion strokes saved)."""
    editor = Editor(name, sketch)
    check(editor.window is not None, f"{name}: the editor starts again ({editor.tail() if not editor.window else ''})")
    if editor.window is None:
        editor.kill()
        return None, []
    stats = editor.stats_where(lambda s: s.get("recovery_offered"))
    offered = stats["recovery_offered"] if stats else None
    saved = None
    if offered:
        xdo("key", "Return")  # Restore
        editor.stats_where(lambda s: s.get("recovery_offered") == "")
        xdo("key", "--clearmodifiers", "ctrl+s")
        saved = wait_until(lambda: (read_json_or_none(sketch) or {}).get("motion"), WAIT_TIMEOUT, poke=wiggle)
    status = editor.quit()
    check(status == 0, f"{name} quits cleanly once saved (status {status})")
    editor.kill()
    return offered, saved or []


def plugin_crash(home):
    """An approved plugin that passes its trial run and crashes on a high arc (test-plugins/
    fragile.so) kills the editor, which names it and keeps the strokes drawn before; the next
    start offers them."""
    plugins = os.path.join(e2e.BUILD, "test-plugins")
    fragile = os.path.realpath(os.path.join(plugins, "fragile.so"))
    if not os.path.exists(fragile):
        check(False, f"the test plugin {fragile} is built")
        return
    vocabulary = os.path.join(home, ".local/share/doodle/vocabularies/mine")
    shutil.rmtree(vocabulary, ignore_errors=True)
    shutil.copytree(os.path.join(e2e.ROOT, "vocabularies/human/programs"), os.path.join(vocabulary, "programs"))
    with open(os.path.join(vocabulary, "vocabulary.json"), "w") as f:
        json.dump({"plugins": ["locomotion", "jumps", "flips", "fragile"]}, f)
    # Approved as the editor's "Trust and load" would (sdk/src/vocabulary/plugin_approval.cpp).
    info = os.stat(fragile)
    with open(fragile, "rb") as module:
        digest = hashlib.sha256(module.read()).hexdigest()
    os.makedirs(os.path.join(home, ".config/doodle"), exist_ok=True)
    with open(os.path.join(home, ".config/doodle/approved-plugins.json"), "w") as f:
        json.dump({"approved": [{"path": os.path.realpath(fragile), "size": info.st_size, "sha256": digest}]}, f)
    sketch = os.path.join(OUT, "windows_plugin_crash.json")
    with open(sketch, "w") as f:
        json.dump({"format": "motion-doodle", "version": 1, "vocabulary": "mine", "character": {"preset": "human"},
                   "motion": []}, f)
    saved_env = e2e.ENV
    e2e.ENV = dict(saved_env, DOODLE_PLUGIN_PATH=plugins)
    try:
        d = Editor("D", sketch)
        check(d.window is not None, f"D: the editor opens a sketch of the vocabulary with the plugin ({d.tail() if not d.window else ''})")
        if d.window is None:
            d.kill()
            return
        # Two walking steps within the autosave interval (the second is only in the crash copy),
        # then an arc 2.8 m high, which the plugin crashes on. Each step is drawn once the editor
        # draws frames, and again if a loaded machine kept it from reaching the editor.
        d.stats_where(lambda s: s.get("frames", 0) > 0)
        held = None
        for step in (arc(0.0, 0.6, 0.2), arc(0.6, 1.2, 0.2)):
            before = (held or {}).get("motion_points", 0)
            for _ in range(2):
                stroke(step)
                held = d.stats_where(lambda s: s.get("motion_points", 0) >= before + len(step), timeout=20) or held
                if held and held["motion_points"] >= before + len(step):
                    break
        # Both steps in the document before the arc that crashes: what the crash copy must hold is
        # what the editor had, not what xdotool had sent.
        held_points = (held or {}).get("motion_points", 0)
        check(held_points >= 2 * 21, f"D holds both steps before the crashing arc ({held_points} points)")
        stroke(arc(1.2, 2.6, 2.8, n=30))
        died = wait_until(lambda: not d.running(), WAIT_TIMEOUT, poke=wiggle)
        d.kill()
        log = open(d.log_path, errors="replace").read()
        check(died and d.process.returncode == -signal.SIGSEGV,
              f"D dies of the plugin's SIGSEGV (status {d.process.returncode})")
        check(f"doodle: error: plugin 'fragile' ({fragile}) crashed with SIGSEGV in identify of motion 'fragile'" in log,
              f"D names the plugin and the call on stderr ({d.tail()})")
        check("the unsaved drawing was kept in" in log, "D says where it kept the unsaved drawing")
        offered, motion = restart_and_restore("E", sketch)
        check(offered is not None, "E offers the drawing D had when the plugin crashed")
        spans = [(round(min(p[0] for p in st), 2), round(max(p[0] for p in st), 2), len(st)) for st in motion if st]
        check(len(motion) >= 2 and sum(len(st) for st in motion) == held_points,
              f"restored and saved, it holds the {held_points} points of the steps drawn before the crash "
              f"({len(motion)} strokes: x from, x to, points {spans})")
    finally:
        e2e.ENV = saved_env


# Where the right column's tabs and the menu titles are in the default 1280 x 720 window (menu bar
# 21 px, toolbar 37 px, right column 400 px from x = 880).
TABS = {"Inspector": (921, 76), "Character": (997, 76), "Vocabulary": (1078, 76), "Log": (1140, 76)}
MENUS = {"File": (22, 10), "Edit": (63, 10), "Play": (105, 10), "View": (150, 10)}
CLEAR_LOG = (920, 138)  # the Log tab's first widget
EXPORT_ROW = 131  # File > Export, and its submenu's items (x from 225)
EXPORT_ITEMS = {"mp4": 131, "gif": 150, "glb": 169, "bvh": 188}


def tap(x, y):
    """Moves there and presses and releases at once: both reach the editor within one frame."""
    xdo("mousemove", x, y, "mousedown", 1, "mouseup", 1)


def taps():
    """Tabs and menus answer taps (the editor's stats file says which tab shows, which menu is open)."""
    editor, _ = fresh_editor("taps", "windows_taps.json")
    if editor is None:
        return
    stats = editor.stats_where(lambda s: s.get("visible_tab"))
    check(stats is not None and stats["visible_tab"] == "Inspector",
          f"taps: the Inspector tab shows at the start ({stats.get('visible_tab') if stats else 'no stats'})")

    def tab_shows(name):
        return editor.stats_where(lambda s: s.get("visible_tab") == name)
    # From the canvas, then from over a button of the panel (ImGui hovers it the frame before).
    tap(*TABS["Log"])
    check(tab_shows("Log") is not None, "taps: a tap on the Log tab shows the log")
    # Frames drawn with the pointer over the Clear log button (kept there, a few pixels to and fro).
    frames = (read_json_or_none(editor.stats) or {}).get("frames", 0)
    hovered = wait_until(lambda: (read_json_or_none(editor.stats) or {}).get("frames", 0) > frames + 2, WAIT_TIMEOUT,
                         poke=lambda: xdo("mousemove", CLEAR_LOG[0] + int(time.time() * 10) % 2 * 6, CLEAR_LOG[1]))
    check(hovered is not None, "taps: the editor draws frames with the pointer over the log's button")
    tap(*TABS["Character"])
    shown = tab_shows("Character")
    check(shown is not None, "taps: a tap on the Character tab, the pointer over the log's button just before, "
          f"shows the character panel ({(read_json_or_none(editor.stats) or {}).get('visible_tab')})")
    e2e.shot("windows_taps_tab.png")
    tap(*TABS["Inspector"])
    check(tab_shows("Inspector") is not None, "taps: and a tap on the Inspector tab brings the inspector back")

    # stats_where's pokes move the mouse over the canvas: that neither opens nor closes a menu.
    def menu_open(name):
        return editor.stats_where(lambda s: s.get("open_menu") == name)
    tap(*MENUS["File"])
    check(menu_open("File") is not None, "taps: a tap on File opens its menu")
    xdo("key", "Escape")
    check(menu_open("") is not None,
          f"taps: Escape closes the menu ({(read_json_or_none(editor.stats) or {}).get('open_menu')!r} open)")
    tap(*MENUS["Edit"])
    check(menu_open("Edit") is not None, "taps: after Escape, a tap on Edit opens the Edit menu "
          f"({(read_json_or_none(editor.stats) or {}).get('open_menu')!r} open)")
    e2e.shot("windows_taps_menu.png")
    xdo("key", "Escape")
    menu_open("")
    status = editor.quit()
    check(status == 0, f"taps: Ctrl+Q quits cleanly (status {status})")
    editor.kill()


def export_in_process():
    """File > Export > GIF (or glTF without ffmpeg) renders in the editor's own process, beside its
    window's GL context, and the file arrives complete under the suggested name."""
    sketch = os.path.join(OUT, "windows_export.json")
    use_gif = shutil.which("ffmpeg") is not None
    out = os.path.join(OUT, "windows_export.gif" if use_gif else "windows_export.glb")
    for path in (sketch, out):
        if os.path.exists(path):
            os.remove(path)
    shutil.copy(os.path.join(e2e.ROOT, "examples", "walk_and_flip.json"), sketch)
    editor = Editor("export", sketch)
    check(editor.window is not None, f"export: the editor opens a window ({editor.tail() if not editor.window else ''})")
    if editor.window is None:
        editor.kill()
        return
    editor.stats_where(lambda s: s.get("frames", 0) > 0)
    # File, then along the Export row into its submenu (ImGui opens a submenu on hover), then the item.
    tap(*MENUS["File"])
    check(editor.stats_where(lambda s: s.get("open_menu") == "File") is not None, "export: File opens")
    item = EXPORT_ITEMS["gif" if use_gif else "glb"]
    for x, y in ((40, EXPORT_ROW), (150, EXPORT_ROW), (250, EXPORT_ROW), (250, item)):
        # Drawn frames with the pointer there (a pixel to and fro keeps them coming, and the menu open).
        frames = (read_json_or_none(editor.stats) or {}).get("frames", 0)
        wait_until(lambda: (read_json_or_none(editor.stats) or {}).get("frames", 0) > frames + 2, WAIT_TIMEOUT,
                   poke=lambda: xdo("mousemove", x + int(time.time() * 10) % 2, y))
    xdo("click", 1)
    prompt = wait_until(lambda: (lambda s: s if s and s.get("open_prompt") == "Export" else None)(
        read_json_or_none(editor.stats)), WAIT_TIMEOUT, poke=lambda: wiggle(20, 400))
    check(prompt is not None, "export: the Export item opens the Export prompt")
    e2e.shot("windows_export_prompt.png")
    xdo("key", "Return")
    done = wait_until(lambda: (lambda s: s if s and s.get("last_export") else None)(read_json_or_none(editor.stats)),
                      WAIT_TIMEOUT, poke=lambda: wiggle(20, 400))
    check(done is not None and done["last_export"] == "exported " + out,
          f"export: the log says it was exported ({done and done.get('last_export')!r})")
    check(os.path.exists(out) and os.path.getsize(out) > 0, f"export: {out} arrived")
    left = [name for name in os.listdir(OUT) if "partial" in name]
    check(not left, f"export: no temporary is left ({left})")
    status = editor.quit()
    check(status == 0, f"export: Ctrl+Q quits cleanly (status {status})")
    editor.kill()


def run_window_tests(name, tests, guide_seen=True):
    """Runs tests(home) on an Xvfb of its own with a temporary HOME (the first run's guide already
    seen unless guide_seen is False), and the verdict; SKIP without Xvfb, xdotool or import."""
    for tool in ("Xvfb", "xdotool", "import"):
        if not shutil.which(tool):
            return e2e.skip(f"{tool} is not installed (apt-get install xvfb xdotool imagemagick)")
    if not os.access(DOODLE, os.X_OK):
        return e2e.skip(f"{DOODLE} is not built")
    os.makedirs(OUT, exist_ok=True)
    home = tempfile.mkdtemp(prefix=f"doodle-{name}-home-")
    e2e.ENV = dict(os.environ, HOME=home)
    e2e.ENV.pop("XDG_DATA_HOME", None)
    e2e.ENV.pop("XDG_CONFIG_HOME", None)
    if guide_seen:  # a user who has seen the getting-started guide (the first run opens it over the canvas)
        os.makedirs(os.path.join(home, ".config/doodle"), exist_ok=True)
        with open(os.path.join(home, ".config/doodle/editor.json"), "w") as f:
            json.dump({"guide_seen": True}, f)
    xvfb, display = e2e.start_xvfb()
    if xvfb is None:
        return e2e.skip(f"Xvfb could not start ({display}); its log: {tail(os.path.join(OUT, 'xvfb.log'))}")
    e2e.ENV["DISPLAY"] = display
    started = time.time()
    try:
        tests(home)
    finally:
        xvfb.terminate()
        xvfb.wait()
        shutil.rmtree(home, ignore_errors=True)
    print(f"{name} tests took {time.time() - started:.1f} s")
    return e2e.verdict()


def main():
    def tests(home):
        (long_path, long_points), (days_path, days_points) = long_doodles()
        print(f"400-step doodle: {os.path.getsize(long_path) / 1024:.0f} KB, {long_points} points", flush=True)
        open_draw_and_quit("400_steps", long_path, long_points)
        open_draw_and_quit("three_days", days_path, days_points)
        two_editors(home)
        plugin_crash(home)
        taps()
        export_in_process()
    return run_window_tests("window", tests)


if __name__ == "__main__":
    sys.exit(main())
