// hierarchy.glb: a 4-level chain root → arm → hand → finger → tip, animated on the first three
// levels with rotation and (uniform) scale, so world transforms compose; `finger` is placed by a
// node `matrix`. Two animations, "root_motion" and "limb" (limb's keys start at 0.5 s): both play
// by default, --animation picks one. Names: two nodes called "tip" and one without a name (so
// `name#index`). Also: a perspective camera (the first camera of the scene), an orthographic one
// riding on root, KHR_lights_punctual spot (on hand), point and directional lights, a textured box
// (PNG in the GLB), a static node outside the animated tree, and a second scene placed before the
// default one (`"scene": 1`).
import { Builder } from './lib/build.mjs';
import { indexByName, writeAsset } from './lib/emit.mjs';
import { axisAngle, box, checkerPng, lookAt, trsMatrix } from './lib/shapes.mjs';
import { KHRLightsPunctual } from '../../js/gltf_transform.mjs';

const out = process.argv[2];
const b = new Builder();
const lights = b.doc.createExtension(KHRLightsPunctual);
const light = (name, type, intensity, extra = (l) => l) =>
  extra(lights.createLight(name).setType(type).setIntensity(intensity).setColor([1, 0.95, 0.9]));

const checker = b.doc.createTexture('checker').setMimeType('image/png')
  .setImage(checkerPng(16, 4, [230, 120, 40], [40, 60, 200]));
const textured = b.material('checker', [1, 1, 1, 1], (m) => m.setBaseColorTexture(checker));
const grey = b.material('grey', [0.7, 0.7, 0.7, 1]);
const block = b.mesh('block', box([1, 0.5, 0.5]), { material: textured });
const small = b.mesh('small', box([0.3, 0.3, 0.3]), { material: grey });

const eye = [0, 7, 9];
b.node('camera', { camera: b.perspectiveCamera('main', 45), translation: eye, rotation: lookAt(eye, [0, 0.5, 0]) });
const root = b.node('root', { mesh: block });
const arm = b.node('arm', { parent: root, mesh: block, translation: [2, 0, 0] });
const hand = b.node('hand', { parent: arm, mesh: block, translation: [1.5, 0, 0] });
const finger = b.node('finger', { parent: hand, mesh: small });  // placed by `matrix` (patch below)
b.node('tip', { parent: finger, mesh: small, translation: [0.6, 0, 0] });
b.node('tip', { parent: hand, mesh: small, translation: [0, 0.7, 0] });
b.node('', { parent: arm, mesh: small, translation: [0, -0.8, 0] });
const camEye = [0, 4, 6];
b.node('follow_cam', { parent: root, camera: b.orthographicCamera('follow', 4), translation: camEye,
  rotation: lookAt(camEye, [0, 0, 0]) });
b.node('key_light', { parent: hand, translation: [0, 1.5, 0], rotation: lookAt([0, 1.5, 0], [0, 0, 0], [0, 0, -1]) })
  .setExtension('KHR_lights_punctual', light('key', 'spot', 20, (l) => l.setInnerConeAngle(0.3).setOuterConeAngle(0.6).setRange(20)));
b.node('static_prop', { mesh: block, translation: [0, -2, 0] });
b.node('sun', { rotation: lookAt([1, 2, 1], [0, 0, 0]) }).setExtension('KHR_lights_punctual', light('sun', 'directional', 2));
b.node('bulb', { translation: [-3, 3, 2] }).setExtension('KHR_lights_punctual', light('bulb', 'point', 40));
b.doc.createScene('decoy').addChild(b.doc.createNode('decoy').setMesh(small).setTranslation([0, 5, 0]));

const rootMotion = b.animation('root_motion');
b.channel(rootMotion, root, 'rotation', 'LINEAR', [0, 0.5, 1.0, 1.5, 2.0],
  [0, 90, 180, 270, 360].flatMap((deg) => axisAngle([0, 1, 0], deg)));
b.channel(rootMotion, root, 'translation', 'CUBICSPLINE', [0, 1.0, 2.0], [
  [0, 0, 0], [0, 0, 0], [1, 2, 0],
  [0, -1, 0], [1, 0.5, -1], [0, 1, 0],
  [-2, 0, 0], [0, 0, 0], [0, 0, 0],
].flat());

const limb = b.animation('limb');
b.channel(limb, arm, 'scale', 'LINEAR', [0.5, 1.25, 2.5], [1, 1, 1, 1.6, 1.6, 1.6, 0.7, 0.7, 0.7]);
b.channel(limb, arm, 'rotation', 'STEP', [0.5, 1.0, 1.5],
  [0, 30, -20].flatMap((deg) => axisAngle([0, 0, 1], deg)));
b.channel(limb, hand, 'rotation', 'CUBICSPLINE', [0.75, 1.5, 2.5], [
  [0, 0, 0, 0], axisAngle([0, 0, 1], 0), [0, 0, 0.8, 0],
  [0.2, 0, 0.2, 0], axisAngle([1, 0, 1], 70), [0, 0.5, 0, -0.2],
  [0, 0, 0, 0], axisAngle([0, 1, 0], -45), [0, 0, 0, 0],
].flat());

await writeAsset(b.doc, out, {
  patch(json) {
    const f = json.nodes[indexByName(json.nodes, 'finger')];
    f.matrix = trsMatrix([1, 0.2, 0], axisAngle([0, 0, 1], 30), 0.8);
    // the decoy scene first, the real one default: "the default scene, else the first"
    const main = json.scenes[json.scene];
    json.scenes = [json.scenes.find((s) => s !== main), main];
    json.scene = 1;
  },
});
