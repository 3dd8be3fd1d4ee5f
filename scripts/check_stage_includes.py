#!/usr/bin/env python3
"""The stage graph for headers (docs/architecture.md, "The stage graph the build enforces").

The link checks (doodle_link_check_<stage>) catch a call into a stage a stage does not name; this
catches an include of one: each SDK file, public header or stage source, may include only headers
of its own stage and of the stages it may call (sdk/CMakeLists.txt, read here), directly or
through them. Exit 1 listing each offending include with its file and line."""
import pathlib
import re
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
SDK = ROOT / "sdk"

# Which stage owns each public header: the stage that implements it, or for a header-only type
# the lowest stage that uses it (Motion is recognition's output; the vocabulary carries the
# motion limits that synthesis reads).
OWNER = {
    "diagnostics.hpp": "sketch", "geometry.hpp": "sketch", "files.hpp": "sketch", "json_text.hpp": "sketch",
    "number_range.hpp": "sketch", "printable_text.hpp": "sketch", "process.hpp": "sketch", "sketch.hpp": "sketch",
    "character.hpp": "character",
    "plugin.h": "recognition", "motion.hpp": "recognition", "tokenizer.hpp": "recognition",
    "token_regex.hpp": "recognition", "recognizer.hpp": "recognition", "recognition_thresholds.hpp": "recognition",
    "vocabulary.hpp": "vocabulary", "thresholds.hpp": "vocabulary", "plugin_calls.hpp": "vocabulary",
    "motion_limits.hpp": "vocabulary",
    "synthesis.hpp": "synthesis", "pipeline.hpp": "synthesis",
    "scene.hpp": "scene", "scene_thresholds.hpp": "scene",
    "placement.hpp": "placement",
    "render.hpp": "render", "gl_renderer.hpp": "render", "scene_view.hpp": "render",
    "export.hpp": "export",
    "output.hpp": "output",
}


def stage_deps():
    text = (SDK / "CMakeLists.txt").read_text()
    deps = {}
    for name, args in re.findall(r"^doodle_stage\((\w+)(.*)\)\s*$", text, re.M):
        deps[name] = re.findall(r"doodle::(\w+)", args)
    return deps


def closure(stage, deps):
    seen, todo = {stage}, [stage]
    while todo:
        for d in deps.get(todo.pop(), []):
            if d not in seen:
                seen.add(d)
                todo.append(d)
    return seen


def main():
    deps = stage_deps()
    problems = []
    headers = sorted((SDK / "include/doodle").iterdir())
    for h in headers:
        if h.name not in OWNER:
            problems.append(f"{h.relative_to(ROOT)}: no stage owns this header (add it to OWNER in {pathlib.Path(__file__).name})")
    files = [(h, OWNER.get(h.name)) for h in headers]
    for stage in deps:
        files += [(f, stage) for f in sorted((SDK / "src" / stage).glob("*.[ch]pp"))]
    for path, stage in files:
        if not stage:
            continue
        allowed = closure(stage, deps)
        for number, line in enumerate(path.read_text().splitlines(), 1):
            m = re.match(r'\s*#\s*include\s*[<"](?:doodle/([\w.]+)|(\w+)/[\w.]+)[>"]', line)
            if not m:
                continue
            owner = OWNER.get(m.group(1)) if m.group(1) else (m.group(2) if m.group(2) in deps else None)
            if owner and owner not in allowed:
                problems.append(f"{path.relative_to(ROOT)}:{number}: the {stage} stage includes {owner}'s "
                                f"{m.group(1) or line.split()[-1]}, a stage it may not call ({', '.join(sorted(allowed))})")
    for p in problems:
        print(p)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
