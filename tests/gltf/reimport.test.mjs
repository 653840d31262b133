// Re-imports the .glb files `mocapkf extract --gltf` writes: Khronos's glTF-Validator (no errors)
// and three.js (GLTFLoader + AnimationMixer, in node), sampled at every analysed frame's time on
// the file's timeline. The original motion is the same clip written with every needed key
// (`--method budget --budget 0`: a rebuild with no error), played by three.js too, so both sides
// are three.js FK of float32 files. Checks: the samplers hold exactly the key times; the mean and
// max joint-position error three.js plays equal what mocapkf reports within 0.1 mm: `extract`'s
// own figures for slerp (glTF LINEAR is slerp) and for cubic (CUBICSPLINE with the fitted
// tangents, BVH and ASF/AMC), and the figures export prints for the file (`gltf.played`) for every one.
//   node reimport.test.mjs MOCAPKF_BINARY DATA_DIR
import { execFileSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';

import validator from 'gltf-validator';
import * as THREE from 'three';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';

const [binary, data] = process.argv.slice(2);
if (!binary || !data) {
  console.error('usage: node reimport.test.mjs MOCAPKF_BINARY DATA_DIR');
  process.exit(2);
}
const work = mkdtempSync(join(tmpdir(), 'mocapkf-gltf-'));
let passed = 0;
let failed = 0;
const check = (ok, what) => {
  if (ok) passed++;
  else failed++;
  console.log(`${ok ? 'ok  ' : 'FAIL'} ${what}`);
};

function extract(file, args, out) {
  const text = execFileSync(binary, ['extract', join(data, file), ...args, '--gltf', out, '--force', '--json'], {
    encoding: 'utf8',
  });
  return JSON.parse(text);
}

async function validate(path) {
  const report = await validator.validateBytes(new Uint8Array(readFileSync(path)));
  const errors = report.issues.messages.filter((m) => m.severity === 0);
  for (const e of errors.slice(0, 5)) console.log(`  ${e.code} ${e.pointer ?? ''}: ${e.message}`);
  return errors.length;
}

async function load(path) {
  const bytes = readFileSync(path);
  const buffer = bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength);
  const gltf = await new Promise((resolve, reject) => new GLTFLoader().parse(buffer, '', resolve, reject));
  const joints = await gltf.parser.getDependencies('node');
  return { gltf, joints };
}

// World positions (file units) of the joint nodes (all but the mesh node, the last) at every
// analysed frame t, played at (t + first_frame) · frame_time.
function play({ gltf, joints }, frames, firstFrame, frameTime, metresPerUnit) {
  const mixer = new THREE.AnimationMixer(gltf.scene);
  mixer.clipAction(gltf.animations[0]).play();
  const nodes = joints.slice(0, joints.length - 1);
  const out = [];
  const p = new THREE.Vector3();
  for (let t = 0; t < frames; t++) {
    mixer.setTime((t + firstFrame) * frameTime);
    gltf.scene.updateMatrixWorld(true);
    const row = new Float64Array(3 * nodes.length);
    nodes.forEach((node, j) => {
      node.getWorldPosition(p);
      row[3 * j] = p.x / metresPerUnit;
      row[3 * j + 1] = p.y / metresPerUnit;
      row[3 * j + 2] = p.z / metresPerUnit;
    });
    out.push(row);
  }
  return out;
}

function positionError(played, original) {
  let sum = 0;
  let max = 0;
  let count = 0;
  for (let t = 0; t < played.length; t++)
    for (let k = 0; k < played[t].length; k += 3) {
      const d = Math.hypot(played[t][k] - original[t][k], played[t][k + 1] - original[t][k + 1],
                           played[t][k + 2] - original[t][k + 2]);
      sum += d;
      max = Math.max(max, d);
      count++;
    }
  return { mean: sum / count, max };
}

const cases = [
  // An inserted T-pose left out (keys at file frame = index + 1), unit known (CMU conversion).
  { file: 'cmu_mb/01_01.bvh', args: ['--method', 'amplitude', '--interp', 'slerp'], exact: true },
  { file: 'cmu_mb/01_01.bvh', args: ['--method', 'budget', '--budget', '1', '--interp', 'linear'], exact: false },
  // DAZ: a T-pose and its blend-in left out; 6-channel joints (translations animated).
  { file: 'cmu_daz/09_06.bvh', args: ['--method', 'uniform', '--k', '12', '--interp', 'slerp'], exact: true },
  { file: 'other/bandai1_kick_normal_001.bvh', args: ['--method', 'nearopt', '--interp', 'slerp'], exact: true },
  // Joint names with ':'; unit unknown.
  { file: 'other/test_freebvh_mixamo.bvh', args: ['--method', 'uniform', '--k', '8', '--interp', 'slerp'], exact: true },
  // ASF/AMC: bone axes, 1- and 2-channel joints (slerp of those leaves the joint's channels, so
  // only the file's own figures are compared).
  { file: 'cmu_asfamc/09_06-run.amc', args: ['--method', 'amplitude', '--interp', 'slerp'], exact: false },
  // CUBICSPLINE: the fitted tangents per second; three.js plays extract's cubic figures.
  { file: 'cmu_mb/01_01.bvh', args: ['--method', 'amplitude', '--interp', 'cubic'], exact: true },
  { file: 'cmu_daz/09_06.bvh', args: ['--method', 'uniform', '--k', '12', '--interp', 'cubic'], exact: true },
  { file: 'other/bandai1_kick_normal_001.bvh', args: ['--method', 'nearopt', '--interp', 'cubic'], exact: true },
  // ASF under cubic: a 2-channel joint is a product of two curves that one sampler approximates
  // (matched at the keys and in its end slopes); the gap moves extract's mean and max by less than
  // 0.001 mm here, so the file still plays extract's figures.
  { file: 'cmu_asfamc/09_06-run.amc', args: ['--method', 'amplitude', '--interp', 'cubic'], exact: true },
];

try {
  for (const c of cases) {
    const name = `${c.file} ${c.args.join(' ')}`;
    const keysOut = join(work, 'keys.glb');
    const allOut = join(work, 'all.glb');
    const r = extract(c.file, c.args, keysOut);
    const all = extract(c.file, ['--method', 'budget', '--budget', '0', '--interp', 'slerp'], allOut);
    check((await validate(keysOut)) === 0, `${name}: glTF-Validator reports no error`);
    check((await validate(allOut)) === 0, `${c.file} budget 0: glTF-Validator reports no error`);

    const g = r.gltf;
    const frameTime = JSON.parse(execFileSync(binary, ['info', join(data, c.file), '--json'], { encoding: 'utf8' }))
      .frame_time;
    const keys = await load(keysOut);
    const times = keys.gltf.animations[0].tracks.map((track) => Array.from(track.times));
    const expected = r.keyframes.map((k) => Math.fround((k + r.first_frame) * frameTime));
    check(times.length > 0 && times.every((ts) => JSON.stringify(ts) === JSON.stringify(expected)),
          `${name}: every track holds exactly the ${r.k} key times (file frames ${r.keyframes[0] + r.first_frame}..)`);

    const played = play(keys, r.frames, r.first_frame, frameTime, g.metres_per_unit);
    const original = play(await load(allOut), all.frames, all.first_frame, frameTime, all.gltf.metres_per_unit);
    const e = positionError(played, original);
    // 0.1 mm in file units (1e-5 of the height where the unit is unknown).
    const unitCm = g.unit_known ? r.pos_mean_cm / r.pos_mean_units : NaN;
    const tolerance = g.unit_known ? 0.01 / unitCm : 1e-5 * (r.pos_mean_units / (r.pos_mean / 100));
    const close = (a, b) => Math.abs(a - b) <= tolerance;
    console.log(`  three.js: mean ${e.mean.toPrecision(6)}, max ${e.max.toPrecision(6)} units; file: mean ` +
                `${g.played.pos_mean_units.toPrecision(6)}, max ${g.played.pos_max_units.toPrecision(6)}; extract: ` +
                `mean ${r.pos_mean_units.toPrecision(6)}, max ${r.pos_max_units.toPrecision(6)} (tolerance ${tolerance.toPrecision(3)})`);
    check(close(e.mean, g.played.pos_mean_units) && close(e.max, g.played.pos_max_units),
          `${name}: three.js plays the error export reports for the file`);
    if (c.exact)
      check(close(e.mean, r.pos_mean_units) && close(e.max, r.pos_max_units),
            `${name}: three.js plays extract's ${r.params.interp} error`);
  }
} finally {
  rmSync(work, { recursive: true, force: true });
}
console.log(`${passed} passed, ${failed} failed`);
process.exit(failed ? 1 : 0);
