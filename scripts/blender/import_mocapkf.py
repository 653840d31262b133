"""Imports a .glb that `mocapkf export --gltf` (or `extract --gltf`) wrote into Blender, on the
clip's own frame numbers: the scene runs at the file's frame rate, so a key at file frame 92 is a
key at Blender frame 92, and the frame range is the clip's.

    blender --python scripts/blender/import_mocapkf.py -- CLIP.glb
    blender -b --python scripts/blender/import_mocapkf.py -- CLIP.glb   # headless, e.g. to check

The file's asset extras (`mocapkf`: frame_time, first_frame, file_frames, keys) say how its
times map to frames; Blender's own glTF importer does the rest. It keeps LINEAR keys as they are,
but of a CUBICSPLINE sampler (`--interp cubic`) it keeps only the key values, with automatic
handles. This script then restores the file's tangents as Bezier handles, so that Blender plays
the file's curves:

- A cubic Bezier segment whose handles sit at one third and two thirds of the segment in frames
  is a cubic in time, so it can be any cubic, glTF's Hermite segment included. Its two inner
  control points follow from the curve's values at s = 1/3 and 2/3 (two linear equations).
- Those values must be in the F-curve's own space (bone space, Blender's axes), and the importer
  maps each glTF value to it on its own, by a map that is linear for rotations (left and right
  products with fixed quaternions) and affine for translations. So the script samples each glTF
  curve at s = 1/3 and 2/3 (from the file's own samplers: unnormalised Hermite components, as the
  F-curves hold), writes them as LINEAR keys to a helper file, lets the same importer convert
  them, and reads the converted values back; then deletes the helper's objects.
- Handles are FREE (glTF's in- and out-tangents of a key are independent), so Blender keeps them.
  Blender normalises a quaternion F-curve's value as glTF players do, so the playback matches.

    blender --python scripts/blender/import_mocapkf.py -- CLIP.glb --auto-handles  # as imported
"""
import json
import os
import struct
import sys
import tempfile

import bpy


def glb_chunks(path):
    """The JSON chunk of a binary glTF file (parsed) and its BIN chunk (bytes, b"" if none)."""
    with open(path, "rb") as f:
        data = f.read()
    magic, _version, _length = struct.unpack_from("<4sII", data, 0)
    if magic != b"glTF":
        raise ValueError(f"{path}: not a binary glTF file")
    chunk_length, chunk_type = struct.unpack_from("<II", data, 12)
    if chunk_type != 0x4E4F534A:  # "JSON"
        raise ValueError(f"{path}: the first chunk is not JSON")
    gltf = json.loads(data[20:20 + chunk_length])
    binary = b""
    at = 20 + chunk_length
    if at + 8 <= len(data):
        bin_length, bin_type = struct.unpack_from("<II", data, at)
        if bin_type == 0x004E4942:  # "BIN"
            binary = data[at + 8:at + 8 + bin_length]
    return gltf, binary


def glb_json(path):
    """The JSON chunk of a binary glTF file."""
    return glb_chunks(path)[0]


COMPONENTS = {"SCALAR": 1, "VEC3": 3, "VEC4": 4}


def read_accessor(gltf, binary, index, path):
    """A float accessor's elements as lists of floats (tightly packed or strided)."""
    accessor = gltf["accessors"][index]
    if accessor.get("componentType") != 5126 or accessor.get("type") not in COMPONENTS:
        raise ValueError(f"{path}: accessor {index} is not float SCALAR/VEC3/VEC4")
    n = COMPONENTS[accessor["type"]]
    view = gltf["bufferViews"][accessor["bufferView"]]
    start = view.get("byteOffset", 0) + accessor.get("byteOffset", 0)
    stride = view.get("byteStride", 4 * n)
    return [list(struct.unpack_from(f"<{n}f", binary, start + i * stride)) for i in range(accessor["count"])]


def hermite(v0, b0, v1, a1, h, s):
    """glTF's CUBICSPLINE segment at s in [0, 1]: values v0, v1, out-tangent b0 and in-tangent a1
    per second, h seconds long (unnormalised: what a quaternion F-curve's components hold)."""
    s2, s3 = s * s, s * s * s
    h00, h10, h01, h11 = 2 * s3 - 3 * s2 + 1, s3 - 2 * s2 + s, -2 * s3 + 3 * s2, s3 - s2
    return [h00 * p + h10 * h * m + h01 * q + h11 * h * n for p, m, q, n in zip(v0, b0, v1, a1)]


def sampled_gltf(gltf, binary, path):
    """The file with every CUBICSPLINE sampler replaced by LINEAR keys at each key and at 1/3 and
    2/3 of each segment (the curve's values there), or None if the file has no CUBICSPLINE sampler."""
    gltf = json.loads(json.dumps(gltf))
    extra = bytearray()
    found = False

    def add_accessor(rows, kind):
        nonlocal extra
        offset = len(binary) + len(extra)
        for row in rows:
            extra += struct.pack(f"<{len(row)}f", *row)
        gltf["bufferViews"].append({"buffer": 0, "byteOffset": offset, "byteLength": 4 * sum(map(len, rows))})
        accessor = {"bufferView": len(gltf["bufferViews"]) - 1, "componentType": 5126, "count": len(rows),
                    "type": kind}
        if kind == "SCALAR":
            accessor["min"], accessor["max"] = [min(r[0] for r in rows)], [max(r[0] for r in rows)]
        gltf["accessors"].append(accessor)
        return len(gltf["accessors"]) - 1

    for animation in gltf.get("animations", []):
        for sampler in animation["samplers"]:
            if sampler.get("interpolation") != "CUBICSPLINE":
                continue
            found = True
            times = [t[0] for t in read_accessor(gltf, binary, sampler["input"], path)]
            triplets = read_accessor(gltf, binary, sampler["output"], path)
            if len(triplets) != 3 * len(times):
                raise ValueError(f"{path}: a CUBICSPLINE sampler holds {len(triplets)} values for {len(times)} keys")
            a, v, b = triplets[0::3], triplets[1::3], triplets[2::3]
            out_times, out_values = [[times[0]]], [v[0]]
            for k in range(len(times) - 1):
                h = times[k + 1] - times[k]
                for s in (1.0 / 3.0, 2.0 / 3.0):
                    out_times.append([times[k] + s * h])
                    out_values.append(hermite(v[k], b[k], v[k + 1], a[k + 1], h, s))
                out_times.append([times[k + 1]])
                out_values.append(v[k + 1])
            sampler["input"] = add_accessor(out_times, "SCALAR")
            sampler["output"] = add_accessor(out_values, "VEC4" if len(v[0]) == 4 else "VEC3")
            sampler["interpolation"] = "LINEAR"
    if not found:
        return None
    data = binary + bytes(extra)
    gltf["buffers"] = [{"byteLength": len(data)}]
    return gltf, data


def write_glb(path, gltf, binary):
    text = json.dumps(gltf, separators=(",", ":")).encode()
    text += b" " * (-len(text) % 4)
    binary += b"\0" * (-len(binary) % 4)
    with open(path, "wb") as f:
        f.write(struct.pack("<4sII", b"glTF", 2, 12 + 8 + len(text) + 8 + len(binary)))
        f.write(struct.pack("<II", len(text), 0x4E4F534A) + text)
        f.write(struct.pack("<II", len(binary), 0x004E4942) + binary)


def import_gltf(path):
    # FLAT: the default (NORMALS) path of Debian's Blender 3.4 importer uses numpy.bool, which numpy
    # 1.24 removed; the mesh is only a stand-in for the bones anyway.
    bpy.ops.import_scene.gltf(filepath=path, import_shading="FLAT")


def converted_samples(sampled_path):
    """Imports the helper file; returns {(data_path, index): [values at its keys]} of its armature's
    action, and removes everything that import added."""
    collections = ("objects", "actions", "armatures", "meshes", "materials", "collections")
    before = {c: set(getattr(bpy.data, c)) for c in collections}
    import_gltf(sampled_path)
    added = {c: [x for x in getattr(bpy.data, c) if x not in before[c]] for c in collections}
    curves = {}
    for obj in added["objects"]:
        if obj.type == "ARMATURE" and obj.animation_data and obj.animation_data.action:
            for fc in obj.animation_data.action.fcurves:
                curves[(fc.data_path, fc.array_index)] = [k.co[1] for k in fc.keyframe_points]
    for c in collections:
        for x in added[c]:
            getattr(bpy.data, c).remove(x)
    return curves


def bezier_inner(p0, y1, y3, p3):
    """The inner control points of the cubic Bezier from p0 to p3 through y1 at s = 1/3 and y3 at
    s = 2/3: B(1/3) = (8 p0 + 12 c1 + 6 c2 + p3) / 27, B(2/3) = (p0 + 6 c1 + 12 c2 + 8 p3) / 27."""
    a = 27 * y1 - 8 * p0 - p3
    b = 27 * y3 - p0 - 8 * p3
    return (2 * a - b) / 18, (2 * b - a) / 18


def restore_tangents(arm, path):
    """Gives every F-curve of `arm` (imported from `path`) Bezier handles that play the file's
    CUBICSPLINE curves. Returns the number of F-curves changed (0 for a LINEAR file)."""
    gltf, binary = glb_chunks(path)
    sampled = sampled_gltf(gltf, binary, path)
    if sampled is None or arm is None or not arm.animation_data or not arm.animation_data.action:
        return 0
    with tempfile.TemporaryDirectory() as work:
        helper = os.path.join(work, "sampled.glb")
        write_glb(helper, *sampled)
        samples = converted_samples(helper)
    changed = 0
    for fc in arm.animation_data.action.fcurves:
        points = fc.keyframe_points
        values = samples.get((fc.data_path, fc.array_index))
        if values is None or len(values) != 3 * len(points) - 2:
            raise ValueError(f"{path}: no converted samples for F-curve {fc.data_path}[{fc.array_index}]")
        for k, point in enumerate(points):
            # The helper's keys are the file's keys, converted by the same map (no sign flipped).
            if abs(values[3 * k] - point.co[1]) > 1e-5 * max(1.0, abs(point.co[1])):
                raise ValueError(f"{path}: F-curve {fc.data_path}[{fc.array_index}] key {k} converts to "
                                 f"{values[3 * k]} in the helper, {point.co[1]} in the import")
            point.interpolation = "BEZIER"
            point.handle_left_type = "FREE"
            point.handle_right_type = "FREE"
        for k in range(len(points) - 1):
            left, right = points[k], points[k + 1]
            x0, x3 = left.co[0], right.co[0]
            c1, c2 = bezier_inner(left.co[1], values[3 * k + 1], values[3 * k + 2], right.co[1])
            left.handle_right = (x0 + (x3 - x0) / 3, c1)
            right.handle_left = (x3 - (x3 - x0) / 3, c2)
        # The ends' outer handles play no part: mirror the inner ones.
        for point, inner, outer in ((points[0], "handle_right", "handle_left"),
                                    (points[-1], "handle_left", "handle_right")):
            hx, hy = getattr(point, inner)
            setattr(point, outer, (2 * point.co[0] - hx, 2 * point.co[1] - hy))
        fc.update()
        changed += 1
    return changed


def mocapkf_extras(gltf):
    extras = gltf.get("asset", {}).get("extras", {})
    return extras.get("mocapkf") if isinstance(extras, dict) else None


def set_frame_rate(scene, frame_time):
    """fps / fps_base = 1 / frame_time exactly: Blender frame = glTF time / frame_time."""
    fps = max(1, round(1.0 / frame_time))
    scene.render.fps = fps
    scene.render.fps_base = fps * frame_time


def retime_keys(arm, scene):
    """Blender's importer puts a key at glTF time · fps, but the scene plays frame f at
    f · fps_base / fps: rescale the keys so that a key at time t sits at frame t / frame_time (the
    file frame number the key came from, whole where it is within 1e-3 of one)."""
    base = scene.render.fps_base
    if base == 1.0 or arm is None or not arm.animation_data or not arm.animation_data.action:
        return
    for fc in arm.animation_data.action.fcurves:
        for point in fc.keyframe_points:
            x = point.co[0] / base
            if abs(x - round(x)) < 1e-3:
                x = float(round(x))
            shift = x - point.co[0]
            point.co[0] = x
            point.handle_left[0] += shift
            point.handle_right[0] += shift
        fc.update()


def import_clip(path, restore=True):
    """Imports `path` (and, unless not `restore`, restores its CUBICSPLINE tangents as Bezier
    handles); returns (armature object, the file's mocapkf extras)."""
    info = mocapkf_extras(glb_json(path))
    scene = bpy.context.scene
    if info:
        set_frame_rate(scene, info["frame_time"])
    import_gltf(path)
    armatures = [o for o in bpy.context.scene.objects if o.type == "ARMATURE"]
    arm = armatures[0] if armatures else None
    retime_keys(arm, scene)
    if restore:
        restore_tangents(arm, path)
    if info:
        scene.frame_start = info["first_frame"]
        scene.frame_end = info["file_frames"] - 1
    return arm, info


def main():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    auto = "--auto-handles" in argv
    argv = [a for a in argv if a != "--auto-handles"]
    if len(argv) != 1:
        print("usage: blender --python import_mocapkf.py -- CLIP.glb [--auto-handles]", file=sys.stderr)
        sys.exit(2)
    import_clip(argv[0], restore=not auto)


if __name__ == "__main__":
    main()
