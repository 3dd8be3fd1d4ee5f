#!/usr/bin/env python3
"""Writes the bundled example sketches (examples/*.json): doodles drawn the way a mouse at 60 Hz
would sample them. Run once when the gesture design changes; the files are committed."""
import json, math, os

RATE = 60.0

class Pen:
    def __init__(self, x, t=0.0):
        self.points, self.x, self.y, self.t = [], x, 0.0, t
    def add(self, x, y):
        self.points.append([round(x, 4), round(max(y, 0.0), 4), round(self.t, 4)])
        self.x, self.y = x, y
        self.t += 1.0 / RATE
    def arc(self, length, height, duration, apex=0.5, loops=0, loop_radius=0.2, clockwise=True):
        """A ground-to-ground arc; apex = where along it the top comes; loops drawn at the top."""
        n = max(4, int(duration * RATE))
        x0 = self.x
        for i in range(1, n + 1):
            s = i / n
            # Skewed parabola: the apex at fraction `apex` of the length.
            u = s / apex if s < apex else (1 - s) / (1 - apex)
            y = height * (1 - (1 - u) ** 2)
            dx, dy = 0.0, 0.0
            if loops:
                s1, s2 = apex - 0.2, apex + 0.2
                if s1 < s < s2:
                    phi = 2 * math.pi * loops * (s - s1) / (s2 - s1)
                    # Clockwise starts at the loop's top, counter-clockwise at its bottom.
                    dx = loop_radius * math.sin(phi)
                    dy = loop_radius * (math.cos(phi) - 1) if clockwise else -loop_radius * (math.cos(phi) - 1)
            self.add(x0 + length * s + dx, y + dy)
    def line(self, length, duration):
        n = max(2, int(duration * RATE))
        x0 = self.x
        for i in range(1, n + 1):
            self.add(x0 + length * i / n, self.y)
    def rest(self, duration):
        for _ in range(int(duration * RATE)):
            self.add(self.x, self.y)

def sketch(pen, character=None):
    pen_points = [[pen.points[0][0], 0.0, 0.0]] + pen.points
    return {"format": "motion-doodle", "version": 1, "vocabulary": "human",
            "character": character or {"preset": "human"}, "motion": [pen_points]}

def walk_and_flip():
    pen = Pen(0.0)
    pen.arc(0.6, 0.15, 0.5)                     # walk
    pen.arc(0.6, 0.16, 0.5)                     # walk
    pen.arc(0.6, 0.14, 0.45, apex=0.25)         # tiptoe
    pen.arc(1.4, 0.9, 0.9)                      # leap (after a step)
    pen.rest(0.8)                               # stand
    pen.arc(1.6, 1.3, 1.4, loops=1, loop_radius=0.25)  # front flip
    pen.line(0.5, 0.5)                          # shuffle
    return sketch(pen)

here = os.path.dirname(os.path.abspath(__file__))
with open(os.path.join(here, "..", "examples", "walk_and_flip.json"), "w") as f:
    json.dump(walk_and_flip(), f)
    f.write("\n")
