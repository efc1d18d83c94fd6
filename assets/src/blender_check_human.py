"""Blender (headless) import check of human.glb: an armature carrying every VRM humanoid bone
of the rig file (52, incl. all finger bones) and skinned meshes bound to it with an Armature
modifier and vertex groups. Run by ctest (assets.blender_import_human):
    blender -b --factory-startup --python-exit-code 1 --python blender_check_human.py -- human.glb
Exits non-zero (an AssertionError) on any failure."""
import sys

import numpy

numpy.bool = bool  # Debian's Blender 3.4 glTF importer still uses the removed alias.
import bpy  # noqa: E402

path = sys.argv[sys.argv.index("--") + 1]
bpy.ops.wm.read_factory_settings(use_empty=True)
bpy.ops.import_scene.gltf(filepath=path)

armatures = [o for o in bpy.context.scene.objects if o.type == "ARMATURE"]
assert len(armatures) == 1, f"expected one armature, got {len(armatures)}"
bones = {b.name for b in armatures[0].data.bones}

expected = {"hips", "spine", "chest", "upperChest", "neck", "head"}
for side in ("left", "right"):
    for part in ("Shoulder", "UpperArm", "LowerArm", "Hand", "UpperLeg", "LowerLeg", "Foot", "Toes",
                 "ThumbMetacarpal", "ThumbProximal", "ThumbDistal"):
        expected.add(side + part)
    for finger in ("Index", "Middle", "Ring", "Little"):
        for seg in ("Proximal", "Intermediate", "Distal"):
            expected.add(side + finger + seg)
missing = expected - bones
assert not missing, f"missing bones: {sorted(missing)}"
assert len(expected) == 52, len(expected)

# Hierarchy spot checks (parents as in the VRM humanoid).
parent = {b.name: (b.parent.name if b.parent else None) for b in armatures[0].data.bones}
assert parent["leftLowerArm"] == "leftUpperArm"
assert parent["leftIndexProximal"] == "leftHand"
assert parent["rightThumbDistal"] == "rightThumbProximal"

meshes = [o for o in bpy.context.scene.objects if o.type == "MESH"]
assert meshes, "no mesh imported"
skinned = 0
triangles = 0
for m in meshes:
    mods = [md for md in m.modifiers if md.type == "ARMATURE"]
    if mods and mods[0].object == armatures[0]:
        skinned += 1
    groups = {g.name for g in m.vertex_groups}
    assert groups <= bones, f"vertex groups that are not bones: {sorted(groups - bones)}"
    m.data.calc_loop_triangles()
    triangles += len(m.data.loop_triangles)
assert skinned == len(meshes), f"{skinned} of {len(meshes)} meshes are skinned to the armature"
# Every finger bone deforms some vertices.
all_groups = set()
for m in meshes:
    all_groups |= {g.name for g in m.vertex_groups}
fingers = {b for b in expected if any(f in b for f in ("Thumb", "Index", "Middle", "Ring", "Little"))}
assert fingers <= all_groups, f"finger bones without weights: {sorted(fingers - all_groups)}"
assert 10000 <= triangles <= 40000, triangles

# Height check in Blender's Z-up world: the seated head top is about 1.37 m above the floor.
top = max((m.matrix_world @ v.co).z for m in meshes for v in m.data.vertices)
assert 1.30 < top < 1.45, top
print(f"blender_check_human: OK: {len(bones)} bones, {len(meshes)} skinned meshes, {triangles} triangles, "
      f"top {top:.3f} m")
