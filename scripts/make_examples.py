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

# Figure 1(c) over a 3D scene (docs/scene.md): the street, the wall with its window and the
# building with its roof are examples/figure1c.scene.json; the doodle is drawn in 3D along a route
# and projected through the scene's camera, as a user drawing over that view would draw it.
FIGURE1C_SCENE = {
    "format": "doodle-scene", "version": 1,
    "camera": {"position": [7.0, 4.5, 16.0], "target": [8.0, 1.0, 0.0], "fov": 50},
    "proxies": [
        {"type": "ground", "name": "street"},
        {"type": "wall", "name": "wall", "from": [4.0, -2.5], "to": [4.0, 2.5], "height": 3.2, "thickness": 0.25,
         "openings": [{"name": "window", "along": [1.7, 3.3], "up": [0.7, 2.9]}]},
        {"type": "box", "name": "building", "min": [9.0, 0.0, -4.0], "max": [14.0, 1.6, 2.0]},
        {"type": "box", "name": "house_behind", "min": [-2.0, 0.0, -14.0], "max": [6.0, 5.0, -9.0]},
    ],
}

def project(camera, point):
    """Image coordinates (y up, one unit = half the image height) of a world point."""
    sub = lambda a, b: [a[i] - b[i] for i in range(3)]
    dot = lambda a, b: sum(a[i] * b[i] for i in range(3))
    def norm(a):
        n = math.sqrt(dot(a, a))
        return [c / n for c in a]
    cross = lambda a, b: [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
    forward = norm(sub(camera["target"], camera["position"]))
    right = norm(cross(forward, [0, 1, 0]))
    up = cross(right, forward)
    v = sub(point, camera["position"])
    scale = math.tan(math.radians(camera["fov"]) / 2) * dot(v, forward)
    return dot(v, right) / scale, dot(v, up) / scale

def figure1c():
    camera = FIGURE1C_SCENE["camera"]
    points, t = [], 0.0
    def draw(world):
        nonlocal t
        x, y = project(camera, world)
        points.append([round(x, 6), round(y, 6), round(t, 4)])
        t += 1.0 / RATE
    def gesture(start, end, bump, duration, loops=0, loop_radius=0.3):
        """From ground point `start` to ground point `end` in their vertical plane, `bump` above the
        straight line between them at the middle; loops (clockwise: front flips) at the top."""
        n = max(4, int(duration * RATE))
        for i in range(1, n + 1):
            s = i / n
            dx, dy = 0.0, 0.0
            if loops and 0.3 < s < 0.7:
                phi = 2 * math.pi * loops * (s - 0.3) / 0.4
                dx, dy = loop_radius * math.sin(phi), loop_radius * (math.cos(phi) - 1)
            along = [end[k] - start[k] for k in range(3)]
            length = math.hypot(along[0], along[2])
            way = [along[0] / length, 0.0, along[2] / length]
            base = [start[k] + s * along[k] for k in range(3)]
            draw([base[0] + dx * way[0], base[1] + bump * math.sin(math.pi * s) + dy, base[2] + dx * way[2]])
    def walk(start, end, steps, height=0.25, step_time=0.5):
        for k in range(steps):
            a = [start[i] + (end[i] - start[i]) * k / steps for i in range(3)]
            b = [start[i] + (end[i] - start[i]) * (k + 1) / steps for i in range(3)]
            gesture(a, b, height, step_time)
    draw([0.0, 0.0, 0.0])
    walk([0.0, 0.0, 0.0], [2.6, 0.0, 0.0], 4)                          # walk along the street
    gesture([2.6, 0.0, 0.0], [5.6, 0.0, 0.0], 1.9, 1.5, loops=1)       # front flip through the window
    walk([5.6, 0.0, 0.0], [7.7, 0.0, -1.2], 3)                          # walk, turning towards the building
    gesture([7.7, 0.0, -1.2], [10.2, 1.6, -1.2], 2.1, 1.1)             # leap onto the roof (1.6 m up)
    walk([10.2, 1.6, -1.2], [13.4, 1.6, -1.2], 4)                       # walk on the roof
    gesture([13.4, 1.6, -1.2], [16.2, 0.0, -1.2], 2.2, 1.1)            # leap off the building
    for _ in range(int(0.8 * RATE)):                                     # stand
        draw([16.2, 0.0, -1.2])
    return {"format": "motion-doodle", "version": 1, "vocabulary": "human", "character": {"preset": "human"},
            "scene": "figure1c.scene.json", "motion": [points]}

here = os.path.dirname(os.path.abspath(__file__))
for name, content in [("walk_and_flip.json", walk_and_flip()), ("figure1c.json", figure1c()),
                      ("figure1c.scene.json", FIGURE1C_SCENE)]:
    with open(os.path.join(here, "..", "examples", name), "w") as f:
        json.dump(content, f)
        f.write("\n")
