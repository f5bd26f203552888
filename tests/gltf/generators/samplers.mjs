// samplers.glb: every sampler (STEP, LINEAR, CUBICSPLINE) on every path (translation, rotation,
// scale, weights), one node each in a grid (columns: sampler, rows: path). Key times are multiples
// of 1/8 s, so at 24 fps (and at 30 fps on whole and half seconds) frames land exactly on keys:
// a key's own time must give its value, STEP included. Most channels start after t = 0 and end at
// different times (clamping before the first and after the last key). Extras: a LINEAR slerp
// whose stored keys have negative dot products (the shortest path is the other way round), a
// cubic quaternion with broken tangents and unequal key spacing, a rotation stored as normalized
// SHORT (exactly unit integer quaternions), children below a rotating and a scaling node.
// Two animations ("trs" and "morph"): every animation plays at once by default.
import { Builder } from './lib/build.mjs';
import { writeAsset } from './lib/emit.mjs';
import { axisAngle, box, lookAt, qdot, qmul, qneg } from './lib/shapes.mjs';

const out = process.argv[2];
const b = new Builder();
const cube = b.mesh('cube', box([0.8, 0.8, 0.8]), { material: b.material('grey', [0.7, 0.7, 0.7, 1]) });

const columns = { STEP: -3, LINEAR: 0, CUBICSPLINE: 3 };
const rows = { translation: 4.5, rotation: 2, scale: -0.5, weights: -3 };
const short = { STEP: 'step', LINEAR: 'linear', CUBICSPLINE: 'cubic' };
const at = (path, sampler) => [columns[sampler], rows[path], 0];
const add = (a, d) => a.map((c, i) => c + d[i]);

const trs = b.animation('trs');
const morph = b.animation('morph');
const nodes = {};
for (const path of ['translation', 'rotation', 'scale']) {
  for (const sampler of Object.keys(columns)) {
    const name = `${path}_${short[sampler]}`;
    nodes[name] = b.node(name, { mesh: cube, translation: at(path, sampler) });
  }
}

// translation: offsets from the grid cell
const p0 = at('translation', 'STEP');
b.channel(trs, nodes.translation_step, 'translation', 'STEP', [0.25, 0.5, 1.0, 1.5],
  [[0, 0, 0], [0, 0.5, 0], [0.5, 0.5, 0.5], [0, -0.5, 1]].flatMap((d) => add(p0, d)));
const p1 = at('translation', 'LINEAR');
b.channel(trs, nodes.translation_linear, 'translation', 'LINEAR', [0, 0.5, 0.75, 1.5],
  [[-0.5, 0, 0], [0.5, 0.5, 0], [0.5, -0.5, 0.25], [0, 0, -1]].flatMap((d) => add(p1, d)));
// cubic: starts at 0.5 s, unequal spacing, broken tangents (in ≠ out at the middle keys)
const p2 = at('translation', 'CUBICSPLINE');
b.channel(trs, nodes.translation_cubic, 'translation', 'CUBICSPLINE', [0.5, 0.75, 1.5, 2.0], [
  [0, 0, 0], add(p2, [-0.5, 0, 0]), [2, 1, 0],
  [1, -2, 0], add(p2, [0, 0.5, 0]), [3, 0, -1],
  [0, 0, 2], add(p2, [0.5, 0, 0.5]), [-1, 1, 0],
  [0.5, 0.5, 0.5], add(p2, [0, -0.5, 0]), [0, 0, 0],
].flat());

// rotation
const step = [axisAngle([0, 1, 0], 0), axisAngle([0, 1, 0], 90), axisAngle([1, 0, 1], 135)];
b.channel(trs, nodes.rotation_step, 'rotation', 'STEP', [0, 0.5, 1.25], step.flat());
// Orientations 0°, 120° about y, then a tilt, then 170° about z. Each stored quaternion is negated
// where that makes its dot product with the previous stored key negative: a slerp that does not
// take the shortest path turns the long way round between those keys.
const orientations = [axisAngle([0, 1, 0], 0), axisAngle([0, 1, 0], 120),
  qmul(axisAngle([1, 0, 0], 60), axisAngle([0, 1, 0], 120)), axisAngle([0, 0, 1], 170),
  axisAngle([1, 1, 1], -100)];
const stored = [orientations[0]];
for (const q of orientations.slice(1)) {
  const prev = stored[stored.length - 1];
  stored.push(qdot(prev, q) > 0 ? qneg(q) : q);
}
if (!stored.slice(1).every((q, i) => qdot(q, stored[i]) < 0)) throw new Error('negative dots expected');
b.channel(trs, nodes.rotation_linear, 'rotation', 'LINEAR', [0.25, 0.625, 1.0, 1.5, 2.0], stored.flat());
// cubic quaternion: tangents in quaternion units per second, not tangent to the unit sphere, so
// the interpolated quaternion must be normalised
b.channel(trs, nodes.rotation_cubic, 'rotation', 'CUBICSPLINE', [0.125, 0.5, 1.75], [
  [0, 0, 0, 0], axisAngle([0, 0, 1], 0), [0, 1.5, 1, 0],
  [0.5, 0.5, 0, -0.5], axisAngle([0, 1, 1], 100), [-1, 0.25, 0.5, 0],
  [0.3, 0, 0, 0.3], axisAngle([1, 0, 0], -60), [0, 0, 0, 0],
].flat());
// below the cubic rotation: a child off-axis traces the rotation in world space
b.node('rotation_cubic_child', { parent: nodes.rotation_cubic, mesh: cube, translation: [0.9, 0.3, 0],
  scale: [0.4, 0.4, 0.4] });

// rotation stored as normalized SHORT: integer quaternions with a²+b²+c²+d² = 32767² exactly, so
// the decoded keys are unit quaternions (the second pair has a negative dot product)
const shortKeys = [[0, 0, 0, 32767], [-37, 13850, -2, 29696], [18982, 19019, -10, 18752],
  [5, 2, -32272, -5674]];
const rotationShort = b.node('rotation_short', { mesh: cube, translation: [6, rows.rotation, 0] });
b.channel(trs, rotationShort, 'rotation', 'LINEAR', [0, 0.5, 1.0, 1.5],
  b.accessor('VEC4', new Int16Array(shortKeys.flat()), { normalized: true }));

// scale: non-uniform, always positive; nodes without rotation (world rotation stays exact)
b.channel(trs, nodes.scale_step, 'scale', 'STEP', [0.375, 1.0, 1.625],
  [1, 1, 1, 1.5, 0.5, 1, 0.6, 1.2, 1.6]);
b.channel(trs, nodes.scale_linear, 'scale', 'LINEAR', [0, 1.0, 2.0], [1, 1, 1, 0.5, 1.5, 1, 1.5, 1.5, 0.5]);
b.node('scale_linear_child', { parent: nodes.scale_linear, mesh: cube, translation: [0.8, 0.8, 0],
  scale: [0.3, 0.3, 0.3] });
b.channel(trs, nodes.scale_cubic, 'scale', 'CUBICSPLINE', [0.25, 1.25, 1.75], [
  [0, 0, 0], [1, 1, 1], [1, -0.5, 0],
  [0, 0, 1], [1.4, 0.7, 1.2], [-1, 0.5, 0],
  [0, 0, 0], [0.8, 1.2, 0.9], [0, 0, 0],
].flat());

// weights: a box with two morph targets (POSITION and NORMAL deltas), default weights [0.5, 0]
const shape = box([0.8, 0.8, 0.8]);
const stretch = shape.position.map((c, i) => (i % 3 === 1 && c > 0 ? 0.6 : 0));
const bulge = shape.position.map((c, i) => (i % 3 === 0 ? c * 0.5 : 0));
const tilt = shape.normal.map((c, i) => (i % 3 === 1 ? 0.1 * Math.sign(c) : 0));
const morphCube = b.mesh('morph_cube', shape, {
  material: b.material('blue', [0.3, 0.4, 0.9, 1]), weights: [0.5, 0],
  targets: [{ name: 'stretch', POSITION: b.accessor('VEC3', stretch), NORMAL: b.accessor('VEC3', tilt) },
    { name: 'bulge', POSITION: b.accessor('VEC3', bulge), NORMAL: b.accessor('VEC3', new Float32Array(tilt.length)) }],
});
const weightNodes = Object.fromEntries(Object.keys(columns).map((s) => [s,
  b.node(`weights_${short[s]}`, { mesh: morphCube, translation: at('weights', s) })]));
b.channel(morph, weightNodes.STEP, 'weights', 'STEP', [0.5, 1.0, 1.5], [0, 0, 1, 0, 0.5, 1]);
b.channel(morph, weightNodes.LINEAR, 'weights', 'LINEAR', [0, 1.0, 2.0], [0, 0, 1, 0.5, 0, 1]);
b.channel(morph, weightNodes.CUBICSPLINE, 'weights', 'CUBICSPLINE', [0.25, 1.0, 2.0], [
  [0, 0], [0, 0], [2, 0],
  [0, 1], [1, 0.5], [-1, 0],
  [0, 0], [0.2, 1], [0, 0],
].flat());

const eye = [1.5, 1, 13];
b.node('camera', { camera: b.perspectiveCamera('camera', 40), translation: eye, rotation: lookAt(eye, [1.5, 1, 0]) });

await writeAsset(b.doc, out);
