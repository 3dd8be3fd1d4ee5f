# Imports a doodle export (.glb, .gltf or .bvh) into Blender with its stock importers and writes
# every bone's head (its joint) at each frame as JSON, converted back to y up like `bake`:
#   blender -b --factory-startup --python blender_replay.py -- FILE FPS FRAMES OUT.json
# -> {"importer": ..., "first_frame": f, "bones": [names], "frames": [[[x, y, z] per bone] per frame]}
# Frame k is the moment t = k / FPS.
import builtins
import json
import sys

import numpy

# Debian's Blender 3.4 packaging: its glTF importer still uses numpy.bool (gone in numpy 1.24),
# and its BVH importer opens files with mode 'rU' (refused by Python 3.11).
if not hasattr(numpy, "bool"):
    numpy.bool = bool
_builtin_open = builtins.open


def _open_without_universal_newlines(file, mode="r", *args, **kwargs):
    return _builtin_open(file, mode.replace("U", ""), *args, **kwargs)


builtins.open = _open_without_universal_newlines

import bpy  # noqa: E402

path, fps, frame_count, out_path = sys.argv[sys.argv.index("--") + 1:][:4]
fps = float(fps)
frame_count = int(frame_count)

bpy.ops.wm.read_factory_settings(use_empty=True)
scene = bpy.context.scene
# One Blender frame per exported frame: glTF keys land at the scene's rate when imported.
scene.render.fps = max(1, round(fps))
scene.render.fps_base = scene.render.fps / fps

if path.lower().endswith(".bvh"):
    importer = "import_anim.bvh"
    bpy.ops.import_anim.bvh(filepath=path, global_scale=1.0, frame_start=1, use_fps_scale=False,
                            rotate_mode="NATIVE", axis_forward="-Z", axis_up="Y")
    first_frame = 1.0
else:
    importer = "import_scene.gltf"
    bpy.ops.import_scene.gltf(filepath=path)

armatures = [o for o in scene.objects if o.type == "ARMATURE"]
if len(armatures) != 1:
    raise SystemExit(f"expected one armature, found {len(armatures)}")
armature = armatures[0]
action = armature.animation_data.action if armature.animation_data else None
if action is None:
    raise SystemExit("the armature has no action")
if importer == "import_scene.gltf":
    first_frame = float(action.frame_range[0])  # the key at t = 0

bones = [bone.name for bone in armature.pose.bones]
frames = []
for k in range(frame_count):
    at = first_frame + k  # one scene frame per exported frame (integer FPS)
    whole = int(at // 1)
    scene.frame_set(whole, subframe=at - whole)
    world = armature.matrix_world
    row = []
    for bone in armature.pose.bones:
        p = world @ bone.head
        row.append([round(p.x, 7), round(p.z, 7), round(-p.y, 7)])  # Blender z up -> y up
    frames.append(row)

with _builtin_open(out_path, "w") as out:
    json.dump({"importer": importer, "first_frame": first_frame, "action": action.name,
               "action_range": list(action.frame_range), "bones": bones, "frames": frames}, out)
