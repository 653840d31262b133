#!/usr/bin/env bash
# Blender (Debian's, headless) re-imports the .glb files of `mocapkf extract --gltf` through
# scripts/blender/import_mocapkf.py: an armature with a bone for every joint and end site, and an
# action whose every F-curve keeps exactly the K keys, at the key frames' file frame numbers.
# Prints the joint-position error Blender plays (its F-curves interpolate quaternion components,
# not slerp) beside the file's own, and checks it stays within 1 % of it (+ 0.1 mm).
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
check(all(c["interpolation"] == ["LINEAR"] for c in curves), "all LINEAR")
unit = g["metres_per_unit"]
mean, worst = blender["pos_mean_m"] / unit, blender["pos_max_m"] / unit
played = g["played"]
print(f"  Blender plays mean {mean:.6g}, max {worst:.6g} file units; the file (slerp): mean "
      f"{played['pos_mean_units']:.6g}, max {played['pos_max_units']:.6g}")
tolerance = (0.01 / (100 * unit)) if g["unit_known"] else 0.0
check(abs(mean - played["pos_mean_units"]) <= 0.01 * played["pos_mean_units"] + tolerance,
      "Blender's mean error within 1 % of the file's")
sys.exit(0 if ok else 1)
PY
  then passed=$((passed + 1)); else failed=$((failed + 1)); fi
}

check_case cmu_daz/09_06.bvh --method uniform --k 12 --interp slerp
check_case cmu_asfamc/09_06-run.amc --method amplitude --interp slerp
check_case other/test_freebvh_mixamo.bvh --method uniform --k 8 --interp slerp
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
