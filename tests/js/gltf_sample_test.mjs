// Checks the three.js reference sampler (gltf_sample.mjs) against closed forms on the test assets:
// glTF's sampling rules worked by hand (key values, midpoints, Hermite cubics, shortest-path slerp,
// clamping), hierarchy composition, node naming and selection, default frame ranges, every
// container type. If three.js or the sampler's use of it were wrong, the comparison with pace
// would be worthless; this is what makes it trustworthy.   node gltf_sample_test.mjs
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));
const assets = path.join(here, '..', 'gltf', 'assets');
const sample = (file, ...options) =>
  JSON.parse(execFileSync('node', [path.join(here, 'gltf_sample.mjs'), path.join(assets, file), ...options], { encoding: 'utf8' }));
const at = (result, name, frame) => {
  const object = result.objects.find((o) => o.name === name);
  assert.ok(object, `${name} listed`);
  const sample = object.frames.find((f) => f.frame === frame);
  assert.ok(sample, `${name} frame ${frame} sampled`);
  return sample;
};
const near = (got, want, what, tolerance = 1e-6) => {
  assert.equal(got.length, want.length, what);
  got.forEach((g, i) => assert.ok(Math.abs(g - want[i]) <= tolerance, `${what}: got [${got}], want [${want}]`));
};
const nearRotation = (got, want, what) => {
  const sign = got.reduce((s, g, i) => s + g * want[i], 0) < 0 ? -1 : 1;
  near(got.map((g) => g * sign), want, what);
};
const add = (a, b) => a.map((c, i) => c + b[i]);
const scale = (a, s) => a.map((c) => c * s);
const normalize = (q) => scale(q, 1 / Math.hypot(...q));
const rotate = ([x, y, z, w], v) => {  // q v q*
  const t = [2 * (y * v[2] - z * v[1]), 2 * (z * v[0] - x * v[2]), 2 * (x * v[1] - y * v[0])];
  return [v[0] + w * t[0] + y * t[2] - z * t[1], v[1] + w * t[1] + z * t[0] - x * t[2], v[2] + w * t[2] + x * t[1] - y * t[0]];
};
const axisAngle = (axis, degrees) => {
  const n = Math.hypot(...axis), h = (degrees * Math.PI) / 360;
  return [...scale(axis, Math.sin(h) / n), Math.cos(h)];
};
// glTF's cubic Hermite: p0, p1 values, a = out-tangent of key 0, b = in-tangent of key 1, both
// scaled by the key interval dt; s in [0, 1].
const hermite = (p0, a, p1, b, dt, s) => p0.map((_, i) => (2 * s ** 3 - 3 * s ** 2 + 1) * p0[i]
  + (s ** 3 - 2 * s ** 2 + s) * dt * a[i] + (-2 * s ** 3 + 3 * s ** 2) * p1[i] + (s ** 3 - s ** 2) * dt * b[i]);
const f32 = (v) => v.map(Math.fround);  // the files store float32

let checks = 0;
const check = (name, body) => {
  body();
  checks++;
  console.log(`ok ${name}`);
};

const s24 = sample('samplers.glb', '--frames', '-3-50');
const s48 = sample('samplers.glb', '--fps', '48', '--frames', '0-100');

check('frame list and times', () => {
  assert.deepEqual(s24.frames, Array.from({ length: 54 }, (_, i) => i - 3));
  assert.equal(at(s24, 'translation_step', 12).time, 0.5);
  assert.equal(at(s48, 'translation_step', 12).time, 0.25);
});

check('STEP: clamped before the first key, a key at its own time, held until the next, clamped after', () => {
  near(at(s24, 'translation_step', -3).position, [-3, 4.5, 0], 'before');
  near(at(s24, 'translation_step', 6).position, [-3, 4.5, 0], 'first key (0.25 s)');
  near(at(s24, 'translation_step', 11).position, [-3, 4.5, 0], 'just before the second key');
  near(at(s24, 'translation_step', 12).position, [-3, 5, 0], 'second key (0.5 s)');
  near(at(s24, 'translation_step', 36).position, [-3, 4, 1], 'last key (1.5 s)');
  near(at(s24, 'translation_step', 50).position, [-3, 4, 1], 'after');
});

check('LINEAR vectors: midpoints', () => {
  near(at(s24, 'translation_linear', 6).position, [0, 4.75, 0], 't = 0.25 s, halfway between the first keys');
  near(at(s24, 'scale_linear_child', 12).position, [0.6, 0.5, 0], 'child of a node scaled (0.75, 1.25, 1)');
});

check('CUBICSPLINE vectors: Hermite with tangents scaled by the key interval', () => {
  // keys 0.5 s and 0.75 s: values (2.5, 4.5, 0), (3, 5, 0); out-tangent (2, 1, 0), in-tangent (1, -2, 0)
  const want = hermite([2.5, 4.5, 0], [2, 1, 0], [3, 5, 0], [1, -2, 0], 0.25, 0.5);
  near(at(s48, 'translation_cubic', 30).position, want, 't = 0.625 s');
  near(at(s24, 'translation_cubic', 18).position, [3, 5, 0], 'a key (0.75 s)');
  near(at(s24, 'translation_cubic', 6).position, [2.5, 4.5, 0], 'before the first key (0.5 s)');
});

check('LINEAR rotation: shortest-path slerp across negative dot products', () => {
  // stored keys at 0.625 s and 1.0 s: 120° about y, then minus (60° about x · 120° about y)
  const q1 = f32(axisAngle([0, 1, 0], 120));
  const tilt = axisAngle([1, 0, 0], 60), yaw = axisAngle([0, 1, 0], 120);
  const q2 = [tilt[3] * yaw[0] + tilt[0] * yaw[3] + tilt[1] * yaw[2] - tilt[2] * yaw[1],
    tilt[3] * yaw[1] - tilt[0] * yaw[2] + tilt[1] * yaw[3] + tilt[2] * yaw[0],
    tilt[3] * yaw[2] + tilt[0] * yaw[1] - tilt[1] * yaw[0] + tilt[2] * yaw[3],
    tilt[3] * yaw[3] - tilt[0] * yaw[0] - tilt[1] * yaw[1] - tilt[2] * yaw[2]];
  // halfway along the shorter arc: the normalised sum of q1 and the stored key's negation (= q2)
  nearRotation(at(s48, 'rotation_linear', 39).rotation, normalize(add(q1, q2)), 't = 0.8125 s');
  nearRotation(at(s24, 'rotation_linear', 15).rotation, q1, 'a key (0.625 s)');
});

check('LINEAR rotation from normalized SHORT keys', () => {
  nearRotation(at(s24, 'rotation_short', 12).rotation, scale([-37, 13850, -2, 29696], 1 / 32767), 'key at 0.5 s');
});

check('CUBICSPLINE rotation: Hermite on components, normalised', () => {
  // keys 0.125 s and 0.5 s
  const want = normalize(hermite(f32(axisAngle([0, 0, 1], 0)), [0, 1.5, 1, 0], f32(axisAngle([0, 1, 1], 100)),
    [0.5, 0.5, 0, -0.5], 0.375, (0.3125 - 0.125) / 0.375));
  nearRotation(at(s48, 'rotation_cubic', 15).rotation, want, 't = 0.3125 s');
  nearRotation(at(s24, 'rotation_cubic', 12).rotation, axisAngle([0, 1, 1], 100), 'a key (0.5 s)');
  const parent = at(s48, 'rotation_cubic', 15);
  near(at(s48, 'rotation_cubic_child', 15).position, add(parent.position, rotate(parent.rotation, [0.9, 0.3, 0])),
    'child at (0.9, 0.3, 0) in the rotating frame');
});

check('weights: STEP, LINEAR, CUBICSPLINE', () => {
  near(at(s24, 'weights_step', 6).weights, [0, 0], 'before the first key: the first key, not the mesh default');
  near(at(s24, 'weights_step', 24).weights, [1, 0], 'a key (1 s)');
  near(at(s24, 'weights_step', 23).weights, [0, 0], 'held until then');
  near(at(s24, 'weights_linear', 12).weights, [0.5, 0.25], 'midpoint');
  const want = hermite([0, 0], [2, 0], [1, 0.5], [0, 1], 0.75, 0.5);
  near(at(sample('samplers.glb', '--fps', '48', '--frames', '30'), 'weights_cubic', 30).weights, want, 't = 0.625 s');
});

check('objects: every targeted node and every node below one, names unique or name#index', () => {
  const h = sample('hierarchy.glb');
  assert.deepEqual(h.objects.map((o) => o.name), ['root', 'arm', 'hand', 'finger', 'tip#5', 'tip#6', '#7', 'follow_cam', 'key_light']);
  assert.deepEqual([h.frames[0], h.frames.at(-1)], [0, 60], 'default range: keys 0 … 2.5 s at 24 fps');
  const limb = sample('hierarchy.glb', '--animation', 'limb');
  assert.deepEqual(limb.objects.map((o) => o.name), ['arm', 'hand', 'finger', 'tip#5', 'tip#6', '#7', 'key_light']);
  assert.deepEqual([limb.frames[0], limb.frames.at(-1)], [12, 60], 'limb alone: keys 0.5 … 2.5 s');
  assert.deepEqual(sample('hierarchy.glb', '--animation', '0', '--frames', '0').animations, ['root_motion']);
});

check('hierarchy: world transforms compose (node matrix included)', () => {
  const h = sample('hierarchy.glb', '--frames', '24');
  const root = at(h, 'root', 24), arm = at(h, 'arm', 24), hand = at(h, 'hand', 24), finger = at(h, 'finger', 24);
  // t = 1 s: root turned 180° about y at (1, 0.5, -1); arm: scale 1 + 0.6 · (0.5 / 0.75), rotation 30° about z
  nearRotation(root.rotation, axisAngle([0, 1, 0], 180), 'root');
  near(root.position, [1, 0.5, -1], 'root');
  near(arm.position, add(root.position, rotate(root.rotation, [2, 0, 0])), 'arm');
  const armScale = 1 + 0.6 * (0.5 / 0.75);
  near(hand.position, add(arm.position, scale(rotate(arm.rotation, [1.5, 0, 0]), armScale)), 'hand');
  near(finger.position, add(hand.position, scale(rotate(hand.rotation, [1, 0.2, 0]), armScale)), 'finger (matrix)');
});

check('containers: .gltf with external .bin and with data: URIs load', () => {
  const m = sample('morph.gltf', '--frames', '12');
  near(at(m, 'morph_linear', 12).position, [-2.4, 0.8, 0], 'LINEAR translation key at 0.5 s');
  near(at(m, 'morph_step', 12).weights, [1, 0], 'normalized UNSIGNED_BYTE weights');
  const t = sample('textured.gltf', '--frames', '36');
  assert.deepEqual(t.objects.map((o) => o.name), ['turntable', 'crate', 'banner', 'disk', 'ribbon']);
});

console.log(`gltf_sample_test: ${checks} checks passed`);
