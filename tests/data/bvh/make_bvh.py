# Makes the BVH files in this folder with Debian's Blender (3.4.1) and its bundled BVH
# exporter (io_anim_bvh). Run from this folder:
#   blender -b --factory-startup --python make_bvh.py
# An armature of four bones (a root that moves, a spine chain and an arm), animated over
# 30 frames at 30 fps by keyframes set here, exported once per rotation order the exporter
# offers that the tests use. Nothing in the build or the tests runs Blender.
import math

import bpy

bpy.ops.wm.read_factory_settings(use_empty=True)
scene = bpy.context.scene
scene.render.fps = 30
scene.frame_start = 1
scene.frame_end = 30

arm_data = bpy.data.armatures.new("Rig")
rig = bpy.data.objects.new("Rig", arm_data)
scene.collection.objects.link(rig)
bpy.context.view_layer.objects.active = rig
bpy.ops.object.mode_set(mode='EDIT')
bones = {}
for name, head, tail, parent in [
    ("Hips", (0, 0, 1.0), (0, 0, 1.2), None),
    ("Spine", (0, 0, 1.2), (0, 0, 1.6), "Hips"),
    ("Neck", (0, 0, 1.6), (0, 0.05, 1.8), "Spine"),
    ("Arm", (0, 0, 1.55), (0.5, 0, 1.5), "Spine"),
]:
    b = arm_data.edit_bones.new(name)
    b.head, b.tail = head, tail
    if parent:
        b.parent = arm_data.edit_bones[parent]
        b.use_connect = False
    bones[name] = b
bpy.ops.object.mode_set(mode='POSE')

# Rotations in degrees per frame: smooth turns, and on the arm a turn past 180 degrees
# (so the file holds a wrap from about +170 to -170 between two frames).
for frame in range(1, 31):
    s = (frame - 1) / 29
    hips = rig.pose.bones["Hips"]
    hips.rotation_mode = 'XYZ'
    hips.location = (0.3 * math.sin(2 * math.pi * s), 0.1 * s, 0.05 * math.cos(2 * math.pi * s))
    hips.rotation_euler = (math.radians(10 * math.sin(2 * math.pi * s)), math.radians(40 * s), math.radians(-15 * s))
    hips.keyframe_insert("location", frame=frame)
    hips.keyframe_insert("rotation_euler", frame=frame)
    for name, amp in [("Spine", 25), ("Neck", 35)]:
        pb = rig.pose.bones[name]
        pb.rotation_mode = 'ZXY'
        pb.rotation_euler = (math.radians(amp * math.sin(3 * s)), math.radians(amp * 0.5 * math.cos(2 * s)), math.radians(amp * s))
        pb.keyframe_insert("rotation_euler", frame=frame)
    arm = rig.pose.bones["Arm"]
    arm.rotation_mode = 'XYZ'
    arm.rotation_euler = (math.radians(20 * s), math.radians(5), math.radians(150 + 60 * s))  # 150 -> 210 degrees
    arm.keyframe_insert("rotation_euler", frame=frame)

bpy.ops.object.mode_set(mode='OBJECT')
rig.select_set(True)
for order in ["NATIVE", "ZXY", "XYZ", "YZX"]:
    bpy.ops.export_anim.bvh(filepath=f"blender_{order.lower()}.bvh", frame_start=1, frame_end=30, rotate_mode=order, root_transform_only=False)
