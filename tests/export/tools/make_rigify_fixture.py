# Makes tests/fixtures/rigs/rigify_metarig.glb, the third-party rig of the retargeting tests
# (docs/export.md, "Your own character (glTF rig)"): Rigify's human meta-rig with a simple mesh of
# cylinders along its limbs, bound with automatic weights and written by Blender's own glTF
# exporter, so that the tests read a file doodle did not write; then rigify_generated.glb, the
# rig Rigify generates from it, with only its DEF- (deform) bones exported, as game engines take
# it (its DEF- thighs, arms and pelvis hang from the rig's root, not from the hips). CI has no
# Blender: the .glb files are committed. Run from the repository root:
#   blender -b --factory-startup --python tests/export/tools/make_rigify_fixture.py
import os
import sys

import numpy

numpy.bool = bool  # Debian's Blender 3.4 glTF addon still uses the removed alias

import addon_utils
import bpy
from mathutils import Vector

OUT = os.path.join(os.getcwd(), "tests", "fixtures", "rigs", "rigify_metarig.glb")
GENERATED = os.path.join(os.path.dirname(OUT), "rigify_generated.glb")
# The bones the mesh follows: the ones doodle retargets. Fingers and the face stay bare.
BODY = ["spine", "spine.001", "spine.002", "spine.003", "spine.004", "spine.005", "spine.006"]
for side in ("L", "R"):
    BODY += [f"{b}.{side}" for b in ("thigh", "shin", "foot", "toe", "shoulder", "upper_arm", "forearm", "hand")]
RADIUS = 0.045  # metres: thin limbs keep the file small
VERTICES = 8    # around each cylinder

bpy.ops.wm.read_factory_settings(use_empty=True)
addon_utils.enable("rigify", default_set=True)
bpy.ops.object.armature_human_metarig_add()
rig = bpy.context.active_object
rig.name = "metarig"

pieces = []
for name in BODY:
    bone = rig.data.bones[name]
    head = rig.matrix_world @ bone.head_local
    tail = rig.matrix_world @ bone.tail_local
    axis = tail - head
    bpy.ops.mesh.primitive_cylinder_add(vertices=VERTICES, radius=RADIUS, depth=axis.length,
                                        location=(head + tail) / 2)
    piece = bpy.context.active_object
    piece.rotation_mode = "QUATERNION"
    piece.rotation_quaternion = Vector((0, 0, 1)).rotation_difference(axis.normalized())
    pieces.append(piece)

bpy.ops.object.select_all(action="DESELECT")
for piece in pieces:
    piece.select_set(True)
bpy.context.view_layer.objects.active = pieces[0]
bpy.ops.object.join()
body = bpy.context.active_object
body.name = "body"
skin = bpy.data.materials.new("skin")
skin.diffuse_color = (0.8, 0.6, 0.5, 1)
body.data.materials.append(skin)
bpy.ops.object.transform_apply(location=True, rotation=True, scale=True)

bpy.ops.object.select_all(action="DESELECT")
body.select_set(True)
rig.select_set(True)
bpy.context.view_layer.objects.active = rig
bpy.ops.object.parent_set(type="ARMATURE_AUTO")

os.makedirs(os.path.dirname(OUT), exist_ok=True)
bpy.ops.export_scene.gltf(filepath=OUT, export_format="GLB", export_animations=False)
print("make_rigify_fixture: wrote", OUT, os.path.getsize(OUT), "bytes")

# The generated rig, the same mesh bound to its deform bones.
bpy.ops.object.select_all(action="DESELECT")
rig.select_set(True)
bpy.context.view_layer.objects.active = rig
bpy.ops.pose.rigify_generate()
generated = bpy.data.objects["rig"]
body.parent = None
body.modifiers.clear()
body.vertex_groups.clear()
bpy.ops.object.select_all(action="DESELECT")
body.select_set(True)
generated.select_set(True)
bpy.context.view_layer.objects.active = generated
bpy.ops.object.parent_set(type="ARMATURE_AUTO")
bpy.ops.export_scene.gltf(filepath=GENERATED, export_format="GLB", export_animations=False, use_selection=True,
                          export_def_bones=True)
print("make_rigify_fixture: wrote", GENERATED, os.path.getsize(GENERATED), "bytes")
sys.exit(0)
