"""Headless Blender check of a .glb that `mocapkf extract --gltf` wrote (run by blender_reimport.sh):

    blender -b --factory-startup --python blender_check.py -- KEYS.glb ALL.glb OUT.json

Imports KEYS.glb through scripts/blender/import_mocapkf.py (the way the docs tell users to) and
writes to OUT.json: the armature's bone names, each F-curve's key frame numbers, interpolations
and handle types, and the joint positions Blender plays at every file frame compared with those
of ALL.glb (the same clip written with a key at every frame that needs one, so it plays the
original motion): mean and max error in metres. For a CUBICSPLINE file also what Blender plays as
its importer leaves it (automatic handles: `auto_mean_m`, `auto_max_m`).
"""
import json
import math
import os
import sys

import bpy

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "..", "..", "scripts", "blender"))
import import_mocapkf  # noqa: E402


def load(path, restore=True):
    bpy.ops.wm.read_factory_settings(use_empty=True)
    return import_mocapkf.import_clip(path, restore=restore)


def positions(arm, first, last):
    """World positions of every bone's head (its joint), per frame, in glTF metres."""
    scene = bpy.context.scene
    out = []
    for f in range(first, last + 1):
        scene.frame_set(f)
        out.append({pb.name: tuple(arm.matrix_world @ pb.head) for pb in arm.pose.bones})
    return out


def error(played, original):
    """Mean and max distance between the same joints' positions."""
    total, count, worst = 0.0, 0, 0.0
    for p, o in zip(played, original):
        for name, xyz in o.items():
            d = math.dist(p[name], xyz)
            total += d
            count += 1
            worst = max(worst, d)
    return total / count, worst


def main():
    keys_path, all_path, out_path = sys.argv[sys.argv.index("--") + 1:]
    cubic = any(s.get("interpolation") == "CUBICSPLINE"
                for a in import_mocapkf.glb_json(keys_path).get("animations", []) for s in a["samplers"])
    auto = None
    if cubic:
        arm, info = load(keys_path, restore=False)
        auto = positions(arm, info["first_frame"], info["file_frames"] - 1)
    arm, info = load(keys_path)
    report = {"armature": arm is not None}
    if arm is None:
        json.dump(report, open(out_path, "w"))
        return
    report["bones"] = [b.name for b in arm.data.bones]
    action = arm.animation_data.action if arm.animation_data else None
    report["fcurves"] = [
        {"path": fc.data_path, "index": fc.array_index, "frames": [k.co[0] for k in fc.keyframe_points],
         "interpolation": sorted({k.interpolation for k in fc.keyframe_points}),
         "handles": sorted({h for k in fc.keyframe_points for h in (k.handle_left_type, k.handle_right_type)})}
        for fc in (action.fcurves if action else [])]
    first, last = info["first_frame"], info["file_frames"] - 1
    played = positions(arm, first, last)
    arm_all, _ = load(all_path)
    original = positions(arm_all, first, last)
    report["pos_mean_m"], report["pos_max_m"] = error(played, original)
    if auto is not None:
        report["auto_mean_m"], report["auto_max_m"] = error(auto, original)
    json.dump(report, open(out_path, "w"))


main()
