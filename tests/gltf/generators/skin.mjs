// skin.glb: a skinned limb — a capped cylinder 3 units tall along +y bound to three joints
// (upper at y = 0, lower at y = 1, tip at y = 2) with inverse bind matrices. Influences come in two
// sets: JOINTS_0/WEIGHTS_0 (UNSIGNED_BYTE joints, normalized UNSIGNED_BYTE weights) hold upper and
// lower, JOINTS_1/WEIGHTS_1 (UNSIGNED_SHORT joints, normalized UNSIGNED_SHORT weights) hold tip, so a
// renderer reading only the first set leaves the top of the limb behind. Weights sum to exactly 1.
// Animation "bend": LINEAR rotations of upper and lower (≤ 20° between keys), a CUBICSPLINE rotation
// of tip, a LINEAR translation of the skeleton's parent. A perspective camera sees the whole motion.
import { Builder } from './lib/build.mjs';
import { writeAsset } from './lib/emit.mjs';
import { axisAngle, cylinder, lookAt } from './lib/shapes.mjs';
import { KHRLightsPunctual } from '../../js/gltf_transform.mjs';

const out = process.argv[2];
const b = new Builder();

const eye = [-0.9, 1.5, 6];
b.node('camera', { camera: b.perspectiveCamera('camera', 40), translation: eye, rotation: lookAt(eye, [-0.9, 1.5, 0]) });
const limbRoot = b.node('limb_root');
const upper = b.node('upper', { parent: limbRoot });
const lower = b.node('lower', { parent: upper, translation: [0, 1, 0] });
const tip = b.node('tip', { parent: lower, translation: [0, 1, 0] });

const shape = cylinder({ radius: 0.3, height: 3, segments: 12, rings: 12 });
const count = shape.position.length / 3;
const joints0 = new Uint8Array(4 * count), weights0 = new Uint8Array(4 * count);
const joints1 = new Uint16Array(4 * count), weights1 = new Uint16Array(4 * count);
const ramp = (y, from, to) => Math.min(1, Math.max(0, (y - from) / (to - from)));
for (let v = 0; v < count; v++) {
  const y = shape.position[3 * v + 1];
  // fractions in 255ths, so both sets sum to exactly 1 (65535 = 255 · 257)
  const tipShare = Math.round(255 * ramp(y, 1.75, 2.25));
  const lowerShare = Math.round(255 * ramp(y, 0.75, 1.25)) - tipShare;
  const upperShare = 255 - lowerShare - tipShare;
  // a joint slot without weight holds joint 0 (the validator warns about anything else)
  joints0.set([0, lowerShare ? 1 : 0, 0, 0], 4 * v);
  weights0.set([upperShare, lowerShare, 0, 0], 4 * v);
  joints1.set([tipShare ? 2 : 0, 0, 0, 0], 4 * v);
  weights1.set([257 * tipShare, 0, 0, 0], 4 * v);
}
const limbMesh = b.mesh('limb', shape, {
  material: b.material('skin', [0.85, 0.55, 0.4, 1]),
  attributes: {
    JOINTS_0: b.accessor('VEC4', joints0), WEIGHTS_0: b.accessor('VEC4', weights0, { normalized: true }),
    JOINTS_1: b.accessor('VEC4', joints1), WEIGHTS_1: b.accessor('VEC4', weights1, { normalized: true }),
  },
});
const inverseBind = new Float32Array([0, 1, 2].flatMap((y) => [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, -y, 0, 1]));
const skin = b.doc.createSkin('limb_skin').addJoint(upper).addJoint(lower).addJoint(tip).setSkeleton(limbRoot)
  .setInverseBindMatrices(b.accessor('MAT4', inverseBind));
b.node('limb_mesh', { mesh: limbMesh }).setSkin(skin);

const lights = b.doc.createExtension(KHRLightsPunctual);
b.node('lamp', { translation: [2, 4, 4] })
  .setExtension('KHR_lights_punctual', lights.createLight('lamp').setType('point').setIntensity(60));

const bend = b.animation('bend');
const about = (axis, degrees) => degrees.flatMap((d) => axisAngle(axis, d));
b.channel(bend, upper, 'rotation', 'LINEAR', [0, 0.25, 0.5, 0.75, 1.0], about([0, 0, 1], [0, 15, 30, 40, 30]));
b.channel(bend, lower, 'rotation', 'LINEAR', [0, 0.25, 0.5, 0.75, 1.0], about([0, 0, 1], [0, 20, 40, 60, 45]));
b.channel(bend, tip, 'rotation', 'CUBICSPLINE', [0, 0.5, 1.0], [
  [0, 0, 0, 0], axisAngle([0, 0, 1], 0), [0.2, 0, 0.5, 0],
  [0, 0, 0.2, 0], axisAngle([1, 0, 2], 35), [0, 0, -0.3, 0],
  [0, 0, 0, 0], axisAngle([0, 0, 1], 10), [0, 0, 0, 0],
].flat());
b.channel(bend, limbRoot, 'translation', 'LINEAR', [0, 0.5, 1.0], [0, 0, 0, 0.5, 0, 0, 0, 0.2, 0]);

await writeAsset(b.doc, out);
