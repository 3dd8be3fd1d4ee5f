#!/usr/bin/env python3
"""Writes the mech-bot gait figures of docs/vocabulary.md ("The mech-bot's gaits"): for each gait a
sketch (docs/motion/mechbot/GAIT.json, its gesture sheet drawing from vocabularies/mechbot/
gestures.json, steps three times in a row, the flights drawn taller for the 1.4 m mech-bot (the
sheet's are a human's: its centre of mass would barely rise), then the pen held), an onion still
(`doodle render GAIT.json --onion 9 --size 640x300 -o GAIT.png`) and a strip of eight frames from
take-off to the end of the gait (GAIT_strip.png, ImageMagick's convert +append; the camera
follows the gaits that travel and fits the doodle of those done in place).

usage: scripts/make_mechbot_figures.py   (after a build; writes into docs/motion/mechbot)
"""
import json
import os
import subprocess
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DOODLE = os.path.join(ROOT, "build", "bin", "doodle")
OUT = os.path.join(ROOT, "docs", "motion", "mechbot")
REPEAT = {"march": 3, "skitter": 3, "quake_stomp": 2, "thruster_hop": 1, "spring_jump": 1}
TALLER = {"thruster_hop": 1.6, "spring_jump": 1.4}
IN_PLACE = {"quake_stomp", "spring_jump"}
FPS, FRAMES = 30, 8


def sketch(stroke, times, taller=1.0):
    x0, t0 = stroke[0][0], stroke[0][2]
    width, duration = stroke[-1][0] - x0, stroke[-1][2] - t0
    points = []
    for k in range(times):
        points += [[round(x - x0 + k * width, 4), round(y * taller, 4), round(t - t0 + k * duration, 4)]
                   for i, (x, y, t) in enumerate(stroke) if not (k and i == 0)]
    x, _, t = points[-1]
    points += [[x, 0.0, round(t + 0.1 * i, 4)] for i in range(1, 9)]
    return {"format": "motion-doodle", "version": 1, "vocabulary": "mechbot",
            "character": {"preset": "mechbot"}, "motion": [points]}


def main():
    with open(os.path.join(ROOT, "vocabularies", "mechbot", "gestures.json")) as f:
        gestures = {g["motion"]: g for g in json.load(f)["gestures"]}
    os.makedirs(OUT, exist_ok=True)
    for gait, times in REPEAT.items():
        path = os.path.join(OUT, gait + ".json")
        with open(path, "w") as f:
            json.dump(sketch(gestures[gait]["strokes"][-1], times, TALLER.get(gait, 1.0)), f, separators=(",", ":"))
            f.write("\n")
        recognized = json.loads(subprocess.run([DOODLE, "recognize", "--json", path], capture_output=True,
                                               text=True, check=True).stdout)
        types = [m["type"] for m in recognized["motions"]]
        assert types[:times] == [gait] * times, f"{gait}: recognized as {types}"
        end = recognized["motions"][times - 1]["t1"] - recognized["motions"][0]["t0"]
        subprocess.run([DOODLE, "render", path, "--onion", "9", "--size", "640x300", "-o",
                        os.path.join(OUT, gait + ".png")], check=True)
        with tempfile.TemporaryDirectory() as frames:
            subprocess.run([DOODLE, "render", path, "--fps", str(FPS), "--size", "200x300", "--camera",
                            "fit" if gait in IN_PLACE else "follow",
                            "-o", frames + "/"], check=True)
            picked = [os.path.join(frames, "frame_%04d.png" % round(k * end * FPS / (FRAMES - 1)))
                      for k in range(FRAMES)]
            subprocess.run(["convert", *picked, "+append", os.path.join(OUT, gait + "_strip.png")], check=True)
        print(f"{gait}: {' '.join(types)}; strip over {end:.2f} s")


if __name__ == "__main__":
    main()
