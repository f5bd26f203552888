// retime.glb: motion for `pace retime` to even out. `mover` (under the static, turned `stage`) runs a
// smooth 3D path keyed as CUBICSPLINE with C1 tangents (Catmull-Rom by time) at unequal key spacing,
// so its speed varies about fourfold; it also turns (LINEAR slerp, a kink at 0.75 s), grows once
// (STEP scale at 1 s) and swells (LINEAR morph weight), and carries `mover_child`, which turns on a
// cubic of its own. `slider` runs a straight line with uneven CUBICSPLINE keys (monotone tangents
// along the line): there chords are arcs, so its steps can be checked as world distances.
// `bystander` moves in another animation ("idle") with `rider` on it (an animated ancestor: retimed,
// rider's warp is measured in its parent's space) and must come through a retime of `mover` untouched, as must the camera, the point light, the materials and the extras. Range 0–48 at
// 24 fps; coordinates stay within ±2 so float32 keys resolve steps to ~1e-7.
import { Builder } from './lib/build.mjs';
import { writeAsset } from './lib/emit.mjs';
import { axisAngle, box, lookAt } from './lib/shapes.mjs';
import { KHRLightsPunctual } from '../../js/gltf_transform.mjs';

const out = process.argv[2];
const b = new Builder();
const lights = b.doc.createExtension(KHRLightsPunctual);

const eye = [0, 3, 6];
b.node('camera', { camera: b.perspectiveCamera('camera', 45), translation: eye, rotation: lookAt(eye, [0, 0.3, 0]) });
b.node('lamp', { translation: [1, 4, 3] })
  .setExtension('KHR_lights_punctual', lights.createLight('lamp').setType('point').setIntensity(40));

const shape = box([0.3, 0.2, 0.2]);
const swell = new Float32Array(shape.position.length);
for (let i = 0; i < swell.length; i++) swell[i] = 0.3 * shape.position[i];
const body = b.mesh('body', shape, {
  material: b.material('paint', [0.9, 0.4, 0.2, 1], (m) => m.setExtras({ kept: 'material extras' })),
  targets: [{ name: 'swell', POSITION: b.accessor('VEC3', swell) }], weights: [0],
});
const tag = b.mesh('tag', box([0.1, 0.1, 0.1]), { material: b.material('tag', [0.2, 0.5, 0.9, 1]) });

const stage = b.node('stage', { translation: [0.2, 0, -0.1], rotation: axisAngle([0, 1, 0], 20) });
const mover = b.node('mover', { parent: stage, mesh: body });
mover.setExtras({ kept: 'node extras' });
const child = b.node('mover_child', { parent: mover, mesh: tag, translation: [0, 0.35, 0] });
const bystander = b.node('bystander', { mesh: tag, translation: [0, -0.5, 1] });

// The path: key times (s) spaced unevenly, positions, Catmull-Rom tangents by time (in = out).
const times = [0, 0.25, 0.5, 1.0, 1.25, 2.0];
const points = [[-1.5, 0, 0], [-1.2, 0.4, 0.3], [-0.4, 0.6, 0.5], [0.5, 0.3, 0.2], [0.8, 0.1, -0.3], [1.4, 0.2, -0.6]];
const tangent = (k) => {
  const a = Math.max(0, k - 1), c = Math.min(points.length - 1, k + 1);
  return points[c].map((p, i) => (p - points[a][i]) / (times[c] - times[a]));
};
const travel = b.animation('travel');
b.channel(travel, mover, 'translation', 'CUBICSPLINE', times,
  points.flatMap((p, k) => [...tangent(k), ...p, ...tangent(k)]));
b.channel(travel, mover, 'rotation', 'LINEAR', [0, 0.75, 2.0],
  [axisAngle([0, 1, 0], 0), axisAngle([0, 1, 0], 80), axisAngle([1, 1, 0], 30)].flat());
b.channel(travel, mover, 'scale', 'STEP', [0, 1.0], [1, 1, 1, 1.2, 1.2, 1.2]);
b.channel(travel, mover, 'weights', 'LINEAR', [0, 1.0, 2.0], [0, 1, 0.3]);
b.channel(travel, child, 'rotation', 'CUBICSPLINE', [0, 2.0], [
  [0, 0, 0, 0], axisAngle([0, 0, 1], 0), [0, 0, 0.4, 0],
  [0, 0, 0.1, 0], axisAngle([0, 0, 1], 70), [0, 0, 0, 0],
].flat());
// The straight line: distance u along a unit direction, keyed unevenly, slopes the harmonic mean of
// the neighbouring secants (Fritsch–Butland: u never turns back).
const slider = b.node('slider', { mesh: tag });
const direction = [0.8, 0.3, -0.52].map((c, _, d) => c / Math.hypot(...d));
const start = [-1.3, -0.5, 0.8];
const sliderTimes = [0, 0.25, 0.5, 1.5, 2.0], along = [0, 0.3, 1.5, 2.2, 3.0];
const secant = (k) => (along[k + 1] - along[k]) / (sliderTimes[k + 1] - sliderTimes[k]);
const slope = (k) => (k === 0 ? secant(0) : k === along.length - 1 ? secant(k - 1)
  : (2 * secant(k - 1) * secant(k)) / (secant(k - 1) + secant(k)));
b.channel(travel, slider, 'translation', 'CUBICSPLINE', sliderTimes, along.flatMap((u, k) => {
  const m = direction.map((d) => d * slope(k));
  return [...m, ...start.map((p, i) => p + direction[i] * u), ...m];
}));
const idle = b.animation('idle');
b.channel(idle, bystander, 'translation', 'LINEAR', [0, 1.0, 2.0], [0, -0.5, 1, 0.4, -0.5, 1, 0, -0.5, 1]);
// `rider` moves on the moving bystander: retimed, its warp is measured in its parent's space.
const rider = b.node('rider', { parent: bystander, mesh: tag });
b.channel(idle, rider, 'translation', 'CUBICSPLINE', [0, 0.5, 2.0],
  [[0, 0, 0], [0, 0.2, 0], [0, 0, 1], [0, 0.5, 0.5], [0, 0.4, 0.3], [0, 0.5, 0.5], [0, 0, 0], [0, 0.3, 0.9], [0, 0, 0]].flat());

await writeAsset(b.doc, out);
