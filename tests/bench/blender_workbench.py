# Blender peer for bench_render's "shot" cases: renders the shot's models, placed as the shot
# places them, with Workbench (shadows on) at the bench's size, and prints one JSON line with
# Blender's frames/s. Run by bench_render:
#   xvfb-run -a blender -b --factory-startup --python-exit-code 1 --python blender_workbench.py \
#       -- OUT_DIR FRAMES WIDTH HEIGHT CAM_X CAM_Y CAM_Z LOOK_X LOOK_Y LOOK_Z FOV_DEG \
#          MODEL.glb m00 m01 ... m33 [MODEL.glb ...]   (world_from_model, row-major, Z up)
import json
import sys
import time

import numpy

numpy.bool = bool  # Debian's Blender 3.4 glTF importer still uses numpy.bool
import bpy
from mathutils import Matrix, Vector

args = sys.argv[sys.argv.index("--") + 1:]
out_dir, frames, width, height = args[0], int(args[1]), int(args[2]), int(args[3])
cam = [float(v) for v in args[4:11]]
rest = args[11:]

bpy.ops.wm.read_factory_settings(use_empty=True)
scene = bpy.context.scene
triangles = 0
while rest:
    path, m = rest[0], [float(v) for v in rest[1:17]]
    rest = rest[17:]
    before = set(bpy.data.objects)
    bpy.ops.import_scene.gltf(filepath=path)
    placement = Matrix([m[0:4], m[4:8], m[8:12], m[12:16]])
    for obj in set(bpy.data.objects) - before:
        if obj.parent is None:
            obj.matrix_world = placement @ obj.matrix_world
# Triangles drawn (evaluated meshes).
depsgraph = bpy.context.evaluated_depsgraph_get()
for obj in scene.objects:
    if obj.type == "MESH":
        mesh = obj.evaluated_get(depsgraph).to_mesh()
        mesh.calc_loop_triangles()
        triangles += len(mesh.loop_triangles)
        obj.evaluated_get(depsgraph).to_mesh_clear()

camera_data = bpy.data.cameras.new("camera")
camera_data.sensor_fit = "VERTICAL"
camera_data.angle_y = cam[6] * 3.141592653589793 / 180.0
camera = bpy.data.objects.new("camera", camera_data)
scene.collection.objects.link(camera)
camera.location = Vector(cam[0:3])
camera.rotation_euler = (Vector(cam[3:6]) - Vector(cam[0:3])).to_track_quat("-Z", "Y").to_euler()
scene.camera = camera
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
print(json.dumps({"blender_frames": frames, "blender_seconds": seconds, "blender_fps": frames / seconds,
                  "blender_triangles": triangles, "blender_engine": "BLENDER_WORKBENCH",
                  "blender_version": bpy.app.version_string}))
