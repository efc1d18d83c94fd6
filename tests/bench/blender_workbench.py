# Blender peer for bench_render's "shot" cases: imports the shot exported as .glb by Intent's
# own glTF writer (engine/export: skinned human, props, objects, camera, the animation), and
# renders its first FRAMES frames with Workbench (shadows on) at the bench's size, writing
# PNGs as ours does; prints one JSON line with Blender's frames/s. Run by bench_render:
#   xvfb-run -a blender -b --factory-startup --python-exit-code 1 --python blender_workbench.py \
#       -- OUT_DIR FRAMES WIDTH HEIGHT FPS SHOT.glb
import json
import sys
import time

import numpy

numpy.bool = bool  # Debian's Blender 3.4 glTF importer still uses numpy.bool
import bpy

args = sys.argv[sys.argv.index("--") + 1:]
out_dir, frames, width, height, fps, path = (args[0], int(args[1]), int(args[2]), int(args[3]),
                                             int(args[4]), args[5])

bpy.ops.wm.read_factory_settings(use_empty=True)
scene = bpy.context.scene
scene.render.fps = fps  # the importer maps key times to frames at the scene's rate
start = time.perf_counter()
bpy.ops.import_scene.gltf(filepath=path)
import_seconds = time.perf_counter() - start
cameras = [o for o in scene.objects if o.type == "CAMERA"]
if not cameras:
    raise SystemExit("the exported shot has no camera")
scene.camera = cameras[0]
# Triangles drawn (evaluated meshes).
triangles = 0
depsgraph = bpy.context.evaluated_depsgraph_get()
for obj in scene.objects:
    if obj.type == "MESH":
        mesh = obj.evaluated_get(depsgraph).to_mesh()
        mesh.calc_loop_triangles()
        triangles += len(mesh.loop_triangles)
        obj.evaluated_get(depsgraph).to_mesh_clear()
sun = bpy.data.lights.new("key", "SUN")
sun_object = bpy.data.objects.new("key", sun)
scene.collection.objects.link(sun_object)

scene.render.engine = "BLENDER_WORKBENCH"
scene.display.shading.show_shadows = True
scene.display.shading.light = "STUDIO"
scene.render.resolution_x, scene.render.resolution_y = width, height
scene.render.resolution_percentage = 100
scene.render.image_settings.file_format = "PNG"
scene.render.filepath = out_dir + "/blender.####"
scene.frame_start, scene.frame_end = 1, frames
start = time.perf_counter()
bpy.ops.render.render(animation=True)
seconds = time.perf_counter() - start
print(json.dumps({"blender_frames": frames, "blender_seconds": round(seconds, 3),
                  "blender_fps": round(frames / seconds, 4), "blender_import_s": round(import_seconds, 3),
                  "blender_triangles": triangles, "blender_engine": "BLENDER_WORKBENCH",
                  "blender_version": bpy.app.version_string}))
