// world_rig.glb: motion that comes from a parent's rotation, for `pace retime --scope animation`
// (tests/gltf/check_retime_three.py, tests/export/retime_cli_test.sh). `shoulder` (at 1 above the
// origin) turns about Y and `forearm` (0.8 out along its X) about Z, both on CUBICSPLINE angle
// curves with unequal key spacing and Catmull-Rom angular rates, so the world speed of what they
// carry varies; `hand` (0.6 further out) holds a fixed offset, keyed as Blender writes it (LINEAR
// keys of one value), and turns on its own about X; `finger` hangs below it, unkeyed. Its world path
// is all its ancestors' doing: the fox-like case. `nudged` (under the shoulder) slides at constant
// speed in the shoulder's space, so retiming its own keys leaves its world speed as it was. `tail`
// bobs in the same animation ("swing"), not below the shoulder; `bystander` moves in another
// ("idle"). Range 0–48 at 24 fps; key times are multiples of 1/8 s.
import { Builder } from './lib/build.mjs';
import { writeAsset } from './lib/emit.mjs';
import { box, lookAt } from './lib/shapes.mjs';

const out = process.argv[2];
const b = new Builder();
const eye = [0, 3.5, 4];
b.node('camera', { camera: b.perspectiveCamera('camera', 50), translation: eye, rotation: lookAt(eye, [0, 0.8, 0]) });
const tag = b.mesh('tag', box([0.1, 0.1, 0.1]), { material: b.material('tag', [0.2, 0.5, 0.9, 1]) });

// A CUBICSPLINE rotation about a unit axis through angles (degrees) at times (s): each key's
// quaternion and its derivative, d/dt (a sin θ/2, cos θ/2) = θ'/2 (a cos θ/2, −sin θ/2), with θ'
// the Catmull-Rom rate by time (one-sided at the ends), the same on both sides of a key.
function hinge(axis, times, degrees) {
  const angle = degrees.map((d) => (d * Math.PI) / 180);
  const rate = (k) => {
    const a = Math.max(0, k - 1), c = Math.min(angle.length - 1, k + 1);
    return (angle[c] - angle[a]) / (times[c] - times[a]);
  };
  return angle.flatMap((theta, k) => {
    const half = theta / 2, w = rate(k) / 2;
    const tangent = [...axis.map((x) => x * w * Math.cos(half)), -w * Math.sin(half)];
    return [...tangent, ...axis.map((x) => x * Math.sin(half)), Math.cos(half), ...tangent];
  });
}

const swing = b.animation('swing');
const shoulder = b.node('shoulder', { mesh: tag, translation: [0, 1, 0] });
const shoulderTimes = [0, 0.375, 1.25, 2.0];
b.channel(swing, shoulder, 'rotation', 'CUBICSPLINE', shoulderTimes, hinge([0, 1, 0], shoulderTimes, [0, 12, 85, 120]));
const forearm = b.node('forearm', { parent: shoulder, mesh: tag, translation: [0.8, 0, 0] });
const forearmTimes = [0, 1.0, 2.0];
b.channel(swing, forearm, 'rotation', 'CUBICSPLINE', forearmTimes, hinge([0, 0, 1], forearmTimes, [0, 40, 15]));
const hand = b.node('hand', { parent: forearm, mesh: tag });
b.channel(swing, hand, 'translation', 'LINEAR', [0, 1.0, 2.0], [0.6, 0, 0, 0.6, 0, 0, 0.6, 0, 0]);
b.channel(swing, hand, 'rotation', 'CUBICSPLINE', [0, 2.0], hinge([1, 0, 0], [0, 2.0], [0, 90]));
b.node('finger', { parent: hand, mesh: tag, translation: [0.15, 0, 0] });
const nudged = b.node('nudged', { parent: shoulder, mesh: tag, translation: [0.5, 0, 0.3] });
b.channel(swing, nudged, 'translation', 'LINEAR', [0, 2.0], [0.5, 0, 0.3, 0.5, 0.2, 0.3]);
const tail = b.node('tail', { mesh: tag, translation: [-0.8, 0.5, 0] });
b.channel(swing, tail, 'translation', 'CUBICSPLINE', [0, 0.5, 2.0], [
  [0, 0, 0], [-0.8, 0.5, 0], [0, 0.6, 0],
  [0, 0.2, 0.1], [-0.8, 0.7, 0.1], [0, 0.2, 0.1],
  [0, 0, 0], [-0.8, 0.4, 0.3], [0, 0, 0],
].flat());
const idle = b.animation('idle');
const bystander = b.node('bystander', { mesh: tag, translation: [0, 0, 1.2] });
b.channel(idle, bystander, 'translation', 'LINEAR', [0, 1.0, 2.0], [0, 0, 1.2, 0.4, 0, 1.2, 0, 0, 1.2]);

await writeAsset(b.doc, out);
