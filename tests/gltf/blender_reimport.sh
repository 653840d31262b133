#!/usr/bin/env bash
# Blender (Debian's, headless) re-imports the .glb files of `mocapkf extract --gltf` through
# scripts/blender/import_mocapkf.py: an armature with a bone for every joint and end site, and an
# action whose every F-curve keeps exactly the K keys, at the key frames' file frame numbers.
# Prints the joint-position error Blender plays beside the file's own. LINEAR: its F-curves
# interpolate quaternion components, not slerp, so it stays within 1 % of it (+ 0.1 mm).
# CUBICSPLINE: the importer leaves automatic handles (printed: what Blender plays without the
# script); with the tangents restored as FREE Bezier handles, Blender plays the file's error and
# extract's --interp cubic error within 0.1 mm (1e-5 of the height where the unit is unknown).
#   bash blender_reimport.sh MOCAPKF_BINARY DATA_DIR
set -euo pipefail
binary=$1 data=$2
here=$(cd "$(dirname "$0")" && pwd)
command -v blender >/dev/null || { echo "blender not installed (scripts/setup.sh installs it)"; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
passed=0 failed=0

check_case() {  # FILE ARGS...
  local file=$1; shift
  "$binary" extract "$data/$file" "$@" --gltf "$work/keys.glb" --force --json >"$work/keys.json" 2>/dev/null
  "$binary" extract "$data/$file" --method budget --budget 0 --interp slerp --gltf "$work/all.glb" --force --json \
    >"$work/all.json" 2>/dev/null
  blender -b --factory-startup --python "$here/blender_check.py" -- "$work/keys.glb" "$work/all.glb" \
    "$work/blender.json" >"$work/blender.log" 2>&1 || { cat "$work/blender.log"; failed=$((failed + 1)); return; }
  if python3 - "$work" "$file $*" <<'PY'
import json, sys
work, name = sys.argv[1], sys.argv[2]
keys = json.load(open(f"{work}/keys.json"))
blender = json.load(open(f"{work}/blender.json"))
g = keys["gltf"]
ok = True
def check(cond, what):
    global ok
    ok = ok and cond
    print(("ok   " if cond else "FAIL ") + f"{name}: {what}")
check(blender["armature"], "Blender makes an armature")
file_frames = [k + keys["first_frame"] for k in keys["keyframes"]]
check(len(blender["bones"]) == g["nodes"], f"it has a bone for each of the {g['nodes']} joints and end sites")
curves = blender["fcurves"]
check(len(curves) > 0 and all(len(c["frames"]) == keys["k"] for c in curves),
      f"each of its {len(curves)} F-curves keeps exactly K = {keys['k']} keys")
check(all(all(abs(f - e) < 1e-3 for f, e in zip(c["frames"], file_frames)) for c in curves),
      f"at the key frames' file frame numbers ({file_frames[0]}, {file_frames[1]}, ... {file_frames[-1]})")
cubic = g["sampler"] == "CUBICSPLINE"
unit = g["metres_per_unit"]
mean, worst = blender["pos_mean_m"] / unit, blender["pos_max_m"] / unit
played = g["played"]
print(f"  Blender plays mean {mean:.6g}, max {worst:.6g} file units; the file ({g['interp']}): mean "
      f"{played['pos_mean_units']:.6g}, max {played['pos_max_units']:.6g}; extract: mean "
      f"{keys['pos_mean_units']:.6g}, max {keys['pos_max_units']:.6g}")
if not cubic:
    check(all(c["interpolation"] == ["LINEAR"] for c in curves), "all LINEAR")
    tolerance = (0.01 / (100 * unit)) if g["unit_known"] else 0.0
    check(abs(mean - played["pos_mean_units"]) <= 0.01 * played["pos_mean_units"] + tolerance,
          "Blender's mean error within 1 % of the file's")
else:
    print(f"  as imported (automatic handles): mean {blender['auto_mean_m'] / unit:.6g}, "
          f"max {blender['auto_max_m'] / unit:.6g} file units")
    check(all(c["interpolation"] == ["BEZIER"] and c["handles"] == ["FREE"] for c in curves),
          "all BEZIER with FREE handles (the tangents restored)")
    height = keys["pos_mean_units"] / (keys["pos_mean"] / 100)
    tolerance = 0.01 / (100 * unit) if g["unit_known"] else 1e-5 * height
    close = lambda a, b: abs(a - b) <= tolerance
    check(close(mean, played["pos_mean_units"]) and close(worst, played["pos_max_units"]),
          f"Blender plays the file's mean and max error within {tolerance:.3g} units")
    check(close(mean, keys["pos_mean_units"]) and close(worst, keys["pos_max_units"]),
          f"and extract's --interp cubic mean and max within {tolerance:.3g} units")
    check(blender["auto_mean_m"] / unit > mean + tolerance, "automatic handles play something else")
sys.exit(0 if ok else 1)
PY
  then passed=$((passed + 1)); else failed=$((failed + 1)); fi
}

check_case cmu_daz/09_06.bvh --method uniform --k 12 --interp slerp
check_case cmu_asfamc/09_06-run.amc --method amplitude --interp slerp
check_case other/test_freebvh_mixamo.bvh --method uniform --k 8 --interp slerp
check_case cmu_mb/01_01.bvh --method amplitude --interp cubic
check_case cmu_daz/09_06.bvh --method uniform --k 12 --interp cubic
check_case cmu_asfamc/09_06-run.amc --method amplitude --interp cubic
check_case other/test_freebvh_mixamo.bvh --method uniform --k 8 --interp cubic
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
