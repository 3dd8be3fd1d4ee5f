#!/usr/bin/env python3
"""Window tests of the editor as a newcomer meets it (issue 15, items 2, 5, 7, 8 and 9), under Xvfb,
waiting on conditions (the editor's stats file, files, window names), never on fixed sleeps. The
stats file says where the widgets a test clicks are ("widgets"), so no pixel is guessed:

- the first run opens the getting-started guide (its three pages), closing it is remembered in
  the editor's settings, the next start does not open it, F1 and the Help menu do;
- a small stroke on the preset character in Character mode is an annotation bound to its head,
  the preset kept (doodle character reads it);
- switching a sketched human to the mech-bot vocabulary asks first, saying what will happen; kept,
  the canvas says why there is no character, wrapped inside the canvas, with "Use the mechbot
  preset" beside it, which works;
- a long doodle opens fitted (all of it and the character in view), Home and F go to the default
  view and back, a smaller window keeps the ground in view and the toolbar wraps inside it;
- the Export prompt writes the file named, at the frame rate and size chosen, and remembers them
  for the document, after a restart too;
- an example opens as an untitled copy: Ctrl+S asks, offering the user's Documents, and the
  example is not written; on it, O shows the onion skin's 8 ghost poses and O again hides them.

Screenshots land in OUT_DIR (newcomer_*.png). Skips (exit 0, "SKIP") without Xvfb, xdotool or import.

usage: tests/editor_e2e/editor_newcomer_e2e.py [BUILD_DIR] [OUT_DIR]
"""
import json
import math
import os
import shutil
import struct
import subprocess
import sys

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import editor_e2e as e2e  # noqa: E402  (reads BUILD_DIR and OUT_DIR from the same arguments)
import editor_windows_e2e as win  # noqa: E402
from editor_e2e import check, read_json_or_none, replace_field_text, stroke, wait_until, wiggle, xdo  # noqa: E402

OUT = e2e.OUT
DOODLE = e2e.DOODLE
WAIT = win.WAIT_TIMEOUT


def stats_of(editor):
    return read_json_or_none(editor.stats) or {}


def widget(editor, name):
    """The widget's rectangle [x, y, w, h] once the editor's stats name it at the same place in
    two writes some frames apart (a window that has just appeared may still move), or None."""
    seen = {}

    def settled(stats):
        rect, frames = stats.get("widgets", {}).get(name), stats.get("frames", 0)
        if rect is None:
            return False
        if seen.get("rect") != rect:
            seen.update(rect=rect, frames=frames)
            return False
        return frames > seen["frames"] + 2
    stats = editor.stats_where(settled)
    return stats["widgets"][name] if stats else None


def tap_widget(editor, name):
    rect = widget(editor, name)
    check(rect is not None, f"the editor shows {name} ({sorted(stats_of(editor).get('widgets', {}))[:12]}...)")
    if rect:
        win.tap(int(rect[0] + rect[2] / 2), int(rect[1] + rect[3] / 2))
    return rect


def start(name, path):
    """`doodle edit path` as win.Editor, or None (a failed check says why) when no window shows."""
    editor = win.Editor(name, path)
    if editor.window is None:
        check(False, f"{name}: the editor opens a window ({editor.tail()})")
        editor.kill()
        return None
    return editor


def quit_cleanly(editor, name):
    status = editor.quit()
    check(status == 0, f"{name}: Ctrl+Q quits cleanly (status {status})")
    editor.kill()
    if status != 0:  # killed: its autosave would be offered to the next check's editor, and stop it
        shutil.rmtree(os.path.join(e2e.ENV["HOME"], ".local/share/doodle/autosave"), ignore_errors=True)


def settings_file(home):
    return os.path.join(home, ".config/doodle/editor.json")


def guide_seen(home):
    with open(settings_file(home) + ".tmp", "w") as f:  # written as a user's earlier session left it
        json.dump({"guide_seen": True}, f)
    os.replace(settings_file(home) + ".tmp", settings_file(home))


def first_run_guide(home):
    """The first run opens the guide; closing it is remembered; F1 and Help open it again."""
    os.makedirs(os.path.dirname(settings_file(home)), exist_ok=True)
    if os.path.exists(settings_file(home)):
        os.remove(settings_file(home))
    editor, _ = win.fresh_editor("guide", "newcomer_guide.json")
    if editor is None:
        return
    check(editor.stats_where(lambda s: s.get("help") == ["guide"] and s.get("guide_page") == 0) is not None,
          f"guide: the first run opens the getting-started guide ({stats_of(editor).get('help')})")
    e2e.shot("newcomer_guide_1.png")
    tap_widget(editor, "guide.next")
    check(editor.stats_where(lambda s: s.get("guide_page") == 1) is not None, "guide: Next shows step 2, the doodle")
    e2e.shot("newcomer_guide_2.png")
    tap_widget(editor, "guide.next")
    # Step 3 has no Next, and its Start drawing stands where Next stood: the frame that shows it.
    check(editor.stats_where(lambda s: s.get("guide_page") == 2 and "guide.next" not in s.get("widgets", {})) is not None,
          "guide: and step 3, tuning a gesture")
    e2e.shot("newcomer_guide_3.png")
    tap_widget(editor, "guide.close")
    check(editor.stats_where(lambda s: s.get("help") == []) is not None, "guide: Start drawing closes it")
    saved = wait_until(lambda: (read_json_or_none(settings_file(home)) or {}).get("guide_seen"), WAIT, poke=wiggle)
    check(saved is True, f"guide: closing it is kept in {settings_file(home)} ({read_json_or_none(settings_file(home))})")
    quit_cleanly(editor, "guide")

    editor, _ = win.fresh_editor("guide2", "newcomer_guide.json")
    if editor is None:
        return
    started = editor.stats_where(lambda s: s.get("frames", 0) > 2 and "help" in s)
    check(started is not None and started["help"] == [], f"guide: the next start does not open it ({started and started.get('help')})")
    xdo("key", "F1")
    check(editor.stats_where(lambda s: s.get("help") == ["guide"]) is not None, "guide: F1 opens it")
    xdo("key", "F1")
    check(editor.stats_where(lambda s: s.get("help") == []) is not None, "guide: F1 again closes it")
    tap_widget(editor, "menu.Help")
    check(editor.stats_where(lambda s: s.get("open_menu") == "Help") is not None, "guide: a tap on Help opens the Help menu")
    e2e.shot("newcomer_help_menu.png")
    xdo("key", "Escape")
    editor.stats_where(lambda s: s.get("open_menu") == "")
    quit_cleanly(editor, "guide")


def annotation_on_preset():
    """An eye drawn on the preset in Character mode is an annotation of its head; the preset stays."""
    editor, sketch = win.fresh_editor("annotation", "newcomer_annotation.json")
    if editor is None:
        return
    editor.stats_where(lambda s: s.get("frames", 0) > 0)
    xdo("key", "c")
    editor.stats_where(lambda s: s.get("visible_tab") == "Character")
    eye = [(0.045 + 0.03 * math.cos(2 * math.pi * k / 12), 1.64 + 0.03 * math.sin(2 * math.pi * k / 12))
           for k in range(13)]
    stroke(eye)
    xdo("key", "--clearmodifiers", "ctrl+s")
    saved = wait_until(lambda: (read_json_or_none(sketch) or {}).get("character"), WAIT, poke=wiggle)
    e2e.shot("newcomer_annotation.png")
    strokes = (saved or {}).get("strokes", [])
    check(len(strokes) == 8, f"annotation: the preset's 7 links and the eye are saved ({len(strokes)} strokes, {saved and list(saved)})")
    read = subprocess.run([DOODLE, "character", "--json", sketch], capture_output=True, text=True)
    character = json.loads(read.stdout) if read.returncode == 0 else {}
    annotations = [(a.get("stroke"), a.get("link")) for a in character.get("annotations", [])]
    check(annotations == [(7, "head")] and len(character.get("links", [])) == 7,
          f"annotation: doodle character reads 7 links and the eye bound to the head ({annotations}, "
          f"{len(character.get('links', []))} links{'' if read.returncode == 0 else '; ' + read.stderr.strip()})")
    xdo("key", "m")
    state = editor.stats_where(lambda s: "canvas_message" in s and s.get("frames", 0) > 0)
    check(state is not None and state["canvas_message"] == "",
          f"annotation: Motion mode has the character, no 'No character yet' ({state and state.get('canvas_message')!r})")
    quit_cleanly(editor, "annotation")


def mechbot_switch():
    """A sketched human switched to the mech-bot: asked first; kept, the canvas offers the preset."""
    sketch = os.path.join(OUT, "newcomer_mechbot.json")
    links = e2e.character_links(0.0)
    with open(sketch, "w") as f:
        json.dump({"format": "motion-doodle", "version": 1, "vocabulary": "human",
                   "character": {"strokes": [[[round(x, 4), round(y, 4)] for x, y in link] for link in links]},
                   "motion": []}, f)
    editor = start("mechbot", sketch)
    if editor is None:
        return
    ready = editor.stats_where(lambda s: s.get("frames", 0) > 0 and "canvas_message" in s)
    check(ready is not None and ready["canvas_message"] == "", f"mechbot: the sketched human is ready ({ready and ready.get('canvas_message')!r})")
    win.tap(*win.TABS["Vocabulary"])
    editor.stats_where(lambda s: s.get("visible_tab") == "Vocabulary")
    tap_widget(editor, "vocabulary.mechbot")
    asked = editor.stats_where(lambda s: s.get("open_prompt") == "Switch vocabulary?")
    check(asked is not None, f"mechbot: switching asks first ({stats_of(editor).get('open_prompt')!r})")
    e2e.shot("newcomer_mechbot_prompt.png")
    xdo("key", "Escape")
    closed = editor.stats_where(lambda s: s.get("open_prompt") == "")
    check(closed is not None and closed.get("vocabulary") == "human",
          f"mechbot: Escape cancels the switch ({closed and closed.get('vocabulary')})")
    tap_widget(editor, "vocabulary.mechbot")
    editor.stats_where(lambda s: s.get("open_prompt") == "Switch vocabulary?")
    tap_widget(editor, "switch.keep_strokes")
    shown = editor.stats_where(lambda s: s.get("canvas_message") and "canvas.use_preset" in s.get("widgets", {}))
    check(shown is not None, f"mechbot: kept, the canvas says why there is no character ({stats_of(editor).get('canvas_message')!r})")
    if shown:
        canvas, widgets = shown["canvas"], shown["widgets"]
        message, button = widgets["canvas.message"], widgets["canvas.use_preset"]
        right = canvas[0] + canvas[2]
        check(message[0] + message[2] <= right and message[3] > 20,
              f"mechbot: the message wraps inside the canvas (message {message}, canvas {canvas})")
        check(button[0] + button[2] <= right and button[1] >= message[1] and button[1] < canvas[1] + canvas[3] / 2,
              f"mechbot: 'Use the mechbot preset' is where the message is (button {button}, message {message})")
    e2e.shot("newcomer_mechbot_message.png")
    tap_widget(editor, "canvas.use_preset")
    fixed = editor.stats_where(lambda s: s.get("canvas_message") == "" and s.get("frames", 0) > 0)
    check(fixed is not None, f"mechbot: Use the mechbot preset gives a character ({stats_of(editor).get('canvas_message')!r})")
    xdo("key", "--clearmodifiers", "ctrl+s")
    saved = wait_until(lambda: (lambda d: d if d.get("vocabulary") == "mechbot" else None)(read_json_or_none(sketch) or {}),
                       WAIT, poke=wiggle)
    check(saved is not None and saved.get("character") == {"preset": "mechbot"},
          f"mechbot: saved as the mech-bot vocabulary with its preset ({saved and saved.get('character')})")
    quit_cleanly(editor, "mechbot")


def view_covers(stats, x0, x1, top):
    view = stats.get("view", {})
    lo, hi = view.get("min", [0, 0]), view.get("max", [0, 0])
    return lo[0] <= x0 and hi[0] >= x1 and lo[1] <= 0 and hi[1] >= top


def fit_and_resize():
    """A long doodle opens fitted; Home and F; a smaller window keeps the ground and the toolbar."""
    sketch = os.path.join(OUT, "newcomer_long.json")
    steps = []
    for k in range(12):  # 8.4 m of walking: the default view shows 5.8 m
        points = win.step_points(0.7 * k, 0.5 * k, length=0.7, height=0.15)
        steps += points if not steps else points[1:]
    win.write_sketch(sketch, [steps])
    editor = start("fit", sketch)
    if editor is None:
        return
    fitted = editor.stats_where(lambda s: s.get("frames", 0) > 5 and "view" in s)  # the tab bar laid out too
    check(fitted is not None and view_covers(fitted, -0.3, 8.4, 1.7),
          f"fit: the doodle (0 to 8.4 m) and the character are in view on open ({fitted and fitted.get('view')})")
    e2e.shot("newcomer_fit_on_open.png")
    xdo("key", "Home")
    home = editor.stats_where(lambda s: not view_covers(s, -0.3, 8.4, 1.7))
    check(home is not None, "fit: Home shows the default view, without the doodle's end")
    xdo("key", "f")
    check(editor.stats_where(lambda s: view_covers(s, -0.3, 8.4, 1.7)) is not None, "fit: F fits it all again")
    xdo("key", "Home")
    editor.stats_where(lambda s: not view_covers(s, -0.3, 8.4, 1.7))
    # A smaller window: 700 x 420 (the canvas under 300 px high).
    xdo("windowsize", editor.window, 700, 420)
    small = editor.stats_where(lambda s: s.get("canvas", [0, 0, 0, 0])[2] < 500)
    check(small is not None, f"fit: the window shrinks ({stats_of(editor).get('canvas')})")
    if small:
        view = small["view"]
        check(view["min"][1] < 0 < view["max"][1], f"fit: the ground stays in view ({view})")
        toolbar = {k: v for k, v in small["widgets"].items() if k.startswith("toolbar.")}
        right = max((v[0] + v[2] for v in toolbar.values()), default=0)
        check(small.get("toolbar_rows", 1) >= 2 and right <= 700,
              f"fit: the toolbar wraps inside the window ({small.get('toolbar_rows')} rows, right edge {right:.0f})")
        tabs_y = small["canvas"][1]
        check(all(v[1] + v[3] <= tabs_y + 1 for v in toolbar.values()), "fit: the canvas starts under the toolbar's rows")
    e2e.shot("newcomer_small_window.png")
    xdo("windowsize", editor.window, 1280, 720)
    editor.stats_where(lambda s: s.get("canvas", [0, 0, 0, 0])[2] > 800)
    quit_cleanly(editor, "fit")


def png_size(path):
    with open(path, "rb") as f:
        header = f.read(24)
    return struct.unpack(">II", header[16:24]) if header[:8] == b"\x89PNG\r\n\x1a\n" else (0, 0)


def export_dialog():
    """Export with a chosen format, name, frame rate and size writes that; the choice is remembered."""
    sketch = os.path.join(OUT, "newcomer_export.json")
    shutil.copy(os.path.join(e2e.ROOT, "examples", "walk_and_flip.json"), sketch)
    out = os.path.join(OUT, "newcomer_frames")
    shutil.rmtree(out, ignore_errors=True)
    editor = start("export", sketch)
    if editor is None:
        return
    editor.stats_where(lambda s: s.get("frames", 0) > 0)
    xdo("key", "--clearmodifiers", "ctrl+e")
    prompt = editor.stats_where(lambda s: s.get("open_prompt") == "Export")
    check(prompt is not None and prompt["export_settings"]["name"] == "newcomer_export.mp4" and
          prompt["export_settings"]["folder"] == OUT,
          f"export: Ctrl+E opens the Export prompt with the sketch's name and folder ({prompt and prompt['export_settings']})")
    tap_widget(editor, "export.format")
    tap_widget(editor, "export.format.png_frames")
    editor.stats_where(lambda s: s.get("export_settings", {}).get("format") == "png_frames")
    for field, text in (("export.name", "newcomer_frames"), ("export.fps", "8"), ("export.width", "320"),
                        ("export.height", "180")):
        tap_widget(editor, field)
        replace_field_text(text)
    chosen = {"format": "png_frames", "name": "newcomer_frames", "folder": OUT, "fps": 8, "width": 320, "height": 180}
    typed = editor.stats_where(lambda s: s.get("export_settings") == chosen)
    check(typed is not None, f"export: the prompt takes the format, name, frame rate and size ({stats_of(editor).get('export_settings')})")
    e2e.shot("newcomer_export_prompt.png")
    tap_widget(editor, "export.export")
    done = editor.stats_where(lambda s: s.get("last_export"), timeout=WAIT * 2)
    check(done is not None and done["last_export"] == "exported " + out,
          f"export: the log says it was exported ({done and done.get('last_export')!r})")
    frames = sorted(os.listdir(out)) if os.path.isdir(out) else []
    baked = subprocess.run([DOODLE, "bake", "--json", sketch, "--fps", "8"], capture_output=True, text=True)
    expected = len(json.loads(baked.stdout)["frames"]) if baked.returncode == 0 else -1
    check(abs(len(frames) - expected) <= 1, f"export: {len(frames)} frames at 8 fps, as bake has {expected}")
    sizes = {png_size(os.path.join(out, name)) for name in frames}
    check(sizes == {(320, 180)}, f"export: each frame is 320 x 180 ({sizes})")
    for when in ("the next Export", "after a restart, the next Export"):
        if when.startswith("after"):
            quit_cleanly(editor, "export")
            editor = start("export2", sketch)
            if editor is None:
                return
            editor.stats_where(lambda s: s.get("frames", 0) > 0)
        xdo("key", "--clearmodifiers", "ctrl+e")
        again = editor.stats_where(lambda s: s.get("open_prompt") == "Export")
        check(again is not None and again["export_settings"] == chosen,
              f"export: {when} starts from those settings ({again and again['export_settings']})")
        xdo("key", "Escape")
        editor.stats_where(lambda s: s.get("open_prompt") == "")
    quit_cleanly(editor, "export")


def example_copy(home):
    """An example opens as an untitled copy; Ctrl+S offers ~/Documents and leaves the example alone."""
    example = os.path.join(e2e.ROOT, "examples", "walk_and_flip.json")
    before = open(example, "rb").read()
    mtime = os.stat(example).st_mtime_ns
    documents = os.path.join(home, "Documents")
    os.makedirs(documents, exist_ok=True)
    editor = start("example", example)
    if editor is None:
        return
    named = editor.stats_where(lambda s: s.get("frames", 0) > 0 and "document_name" in s)
    check(named is not None and named["document_name"] == "untitled (copy of walk_and_flip.json)" and
          named["document_path"] == "", f"example: it opens as an untitled copy ({named and named.get('document_name')!r})")
    xdo("key", "--clearmodifiers", "ctrl+s")
    asked = editor.stats_where(lambda s: s.get("open_prompt") == "Save sketch as")
    mine = os.path.join(documents, "walk_and_flip.json")
    check(asked is not None and asked["browser_field"] == mine,
          f"example: Ctrl+S asks where, offering the user's Documents ({asked and asked.get('browser_field')!r})")
    e2e.shot("newcomer_example_save.png")
    xdo("key", "Return")
    saved = wait_until(lambda: os.path.exists(mine), WAIT, poke=wiggle)
    check(saved, f"example: the copy is saved in {documents} ({os.listdir(documents)})")
    closed = editor.stats_where(lambda s: s.get("open_prompt") == "" and s.get("document_path") == mine)
    check(closed is not None, f"example: the prompt closes and the copy is the user's file ({stats_of(editor).get('document_path')!r})")
    check(open(example, "rb").read() == before and os.stat(example).st_mtime_ns == mtime,
          "example: the bundled example is not written")
    onion_skin(editor)
    quit_cleanly(editor, "example")


def onion_skin(editor):
    """O shows 8 ghost poses along the motion behind the doodle, and O again hides them."""
    xdo("key", "o")
    ghosts = editor.stats_where(lambda s: s.get("onion_ghosts") == 8)
    check(ghosts is not None, f"onion skin: O draws 8 ghost poses ({stats_of(editor).get('onion_ghosts')})")
    e2e.shot("newcomer_onion_skin.png")  # docs/editor/onion_skin.png
    xdo("key", "o")
    gone = editor.stats_where(lambda s: s.get("onion_ghosts") == 0)
    check(gone is not None, f"onion skin: O again hides them ({stats_of(editor).get('onion_ghosts')})")


def main():
    def tests(home):
        first_run_guide(home)
        guide_seen(home)
        annotation_on_preset()
        mechbot_switch()
        fit_and_resize()
        export_dialog()
        example_copy(home)
    return win.run_window_tests("newcomer", tests, guide_seen=False)


if __name__ == "__main__":
    sys.exit(main())
