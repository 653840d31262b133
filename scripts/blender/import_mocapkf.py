"""Imports a .glb that `mocapkf export --gltf` (or `extract --gltf`) wrote into Blender, on the
clip's own frame numbers: the scene runs at the file's frame rate, so a key at file frame 92 is a
key at Blender frame 92, and the frame range is the clip's.

    blender --python scripts/blender/import_mocapkf.py -- CLIP.glb
    blender -b --python scripts/blender/import_mocapkf.py -- CLIP.glb   # headless, e.g. to check

The file's asset extras (`mocapkf`: frame_time, first_frame, file_frames, keys) say how its
times map to frames; Blender's own glTF importer does the rest (it keeps LINEAR keys as they are).
"""
import json
import struct
import sys

import bpy


def glb_json(path):
    """The JSON chunk of a binary glTF file."""
    with open(path, "rb") as f:
        magic, _version, _length = struct.unpack("<4sII", f.read(12))
        if magic != b"glTF":
            raise ValueError(f"{path}: not a binary glTF file")
        chunk_length, chunk_type = struct.unpack("<II", f.read(8))
        if chunk_type != 0x4E4F534A:  # "JSON"
            raise ValueError(f"{path}: the first chunk is not JSON")
        return json.loads(f.read(chunk_length))


def mocapkf_extras(gltf):
    extras = gltf.get("asset", {}).get("extras", {})
    return extras.get("mocapkf") if isinstance(extras, dict) else None


def set_frame_rate(scene, frame_time):
    """fps / fps_base = 1 / frame_time exactly: Blender frame = glTF time / frame_time."""
    fps = max(1, round(1.0 / frame_time))
    scene.render.fps = fps
    scene.render.fps_base = fps * frame_time


def import_clip(path):
    """Imports `path`; returns (armature object, the file's mocapkf extras)."""
    info = mocapkf_extras(glb_json(path))
    scene = bpy.context.scene
    if info:
        set_frame_rate(scene, info["frame_time"])
    # FLAT: the default (NORMALS) path of Debian's Blender 3.4 importer uses numpy.bool, which numpy
    # 1.24 removed; the mesh is only a stand-in for the bones anyway.
    bpy.ops.import_scene.gltf(filepath=path, import_shading="FLAT")
    armatures = [o for o in bpy.context.scene.objects if o.type == "ARMATURE"]
    if info:
        scene.frame_start = info["first_frame"]
        scene.frame_end = info["file_frames"] - 1
    return (armatures[0] if armatures else None), info


def main():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    if len(argv) != 1:
        print("usage: blender --python import_mocapkf.py -- CLIP.glb", file=sys.stderr)
        sys.exit(2)
    import_clip(argv[0])


if __name__ == "__main__":
    main()
