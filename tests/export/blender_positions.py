"""Imports a .glb/.gltf or .bvh into Blender (headless) and prints the world positions of
named objects or bones at given frames, for tests/export/blender_import_test.cpp:
    blender -b --factory-startup --python-exit-code 1 --python blender_positions.py -- \
        FILE FPS FRAMES NAMES
FRAMES and NAMES are comma-separated; frames are Blender's. Prints one line
"INTENT_RESULT <json>" with {"positions": {frame: {name: [x, y, z]}}, "events": {...},
"fps": ..., "frame_range": [start, end]}. Shims for Debian's Blender 3.4 (REFERENCE §8):
numpy.bool for the glTF importer, mode 'rU' for the BVH importer."""
import builtins
import json
import sys

import numpy

numpy.bool = bool  # the glTF importer still uses the alias NumPy removed
import bpy  # noqa: E402

args = sys.argv[sys.argv.index("--") + 1:]
path, fps, frames, names = args[0], float(args[1]), [int(f) for f in args[2].split(",")], args[3].split(",")

bpy.ops.wm.read_factory_settings(use_empty=True)
scene = bpy.context.scene
scene.render.fps = int(round(fps))  # set before import: the glTF importer keys at t x fps
scene.render.fps_base = scene.render.fps / fps

if path.lower().endswith(".bvh"):
    import io_anim_bvh.import_bvh as import_bvh

    def open_without_u(file, mode="r", *rest, **kw):
        return builtins.open(file, mode.replace("U", ""), *rest, **kw)

    import_bvh.open = open_without_u  # Python 3.11 rejects mode 'rU'
    bpy.ops.import_anim.bvh(filepath=path, global_scale=1.0, frame_start=1, use_fps_scale=False,
                            update_scene_fps=False, update_scene_duration=True)
else:
    bpy.ops.import_scene.gltf(filepath=path, guess_original_bind_pose=False)


def world_position(name):
    obj = bpy.data.objects.get(name)
    if obj is not None and obj.type != "ARMATURE":
        return list(obj.matrix_world.translation)
    for arm in (o for o in scene.objects if o.type == "ARMATURE"):
        bone = arm.pose.bones.get(name)
        if bone is not None:
            return list(arm.matrix_world @ bone.head)
    raise KeyError(f"no object or bone named {name!r}; objects: {[o.name for o in scene.objects]}")


positions = {}
for frame in frames:
    scene.frame_set(frame)
    positions[frame] = {name: world_position(name) for name in names}

events = {}
for obj in scene.objects:
    for key in obj.keys():
        if key.startswith("intent_event_") and key != "intent_event_count":
            value = obj[key]
            events[f"{obj.name}:{key}"] = {k: (value[k] if isinstance(value[k], (int, float, str)) else list(value[k]))
                                           for k in value.keys()}
print("INTENT_RESULT " + json.dumps({"positions": positions, "events": events, "fps": scene.render.fps / scene.render.fps_base,
                                     "frame_range": [scene.frame_start, scene.frame_end]}))
