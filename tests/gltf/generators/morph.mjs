// morph.gltf + morph.bin (external buffer): a sphere with two morph targets, "bulge" (POSITION and
// NORMAL deltas on the upper cap only, stored as sparse accessors over zeros) and "squash" (dense
// POSITION and NORMAL deltas), default mesh weights [0.3, 0.6]. Five nodes share the mesh:
// morph_step (weights STEP, normalized UNSIGNED_BYTE output), morph_linear (LINEAR, and a LINEAR
// translation), morph_cubic (CUBICSPLINE, overshooting [0, 1]), morph_node_weights (static
// node.weights [0.8, 0.5] override the mesh's) and morph_default (static, the mesh's defaults).
// Seen through an orthographic camera (xmag/ymag = 16/9), and a second one, `close_up`, on the
// three animated nodes.
import { Builder } from './lib/build.mjs';
import { writeAsset } from './lib/emit.mjs';
import { lookAt, sphere } from './lib/shapes.mjs';
import { KHRLightsPunctual } from '../../js/gltf_transform.mjs';

const out = process.argv[2];
const b = new Builder();

b.node('camera', { camera: b.orthographicCamera('ortho', 3.8), translation: [0, 0.3, 10] });
// a close-up of the three animated nodes (`--camera close_up`): coverage there is mostly what moves
b.node('close_up', { camera: b.orthographicCamera('close', 2.2), translation: [-2.4, 0.5, 10] });

const shape = sphere({ radius: 0.9, segments: 16, rings: 10 });
const n = shape.position.length / 3;
const bulgePosition = new Float32Array(3 * n), bulgeNormal = new Float32Array(3 * n);
const squashPosition = new Float32Array(3 * n), squashNormal = new Float32Array(3 * n);
for (let v = 0; v < n; v++) {
  const [x, y, z] = shape.position.slice(3 * v, 3 * v + 3);
  const [nx, ny, nz] = shape.normal.slice(3 * v, 3 * v + 3);
  if (y > 0.3) {
    bulgePosition.set([0.6 * nx, 0.6 * ny, 0.6 * nz], 3 * v);
    bulgeNormal.set([0, 0.2, 0], 3 * v);
  }
  squashPosition.set([0.4 * x, -0.5 * y, 0.4 * z], 3 * v);
  squashNormal.set([-0.2 * nx, 0.3 * ny, -0.2 * nz], 3 * v);
}
const mesh = b.mesh('blob', shape, {
  material: b.material('clay', [0.8, 0.5, 0.3, 1]), weights: [0.3, 0.6],
  targets: [
    { name: 'bulge', POSITION: b.accessor('VEC3', bulgePosition, { sparse: true }), NORMAL: b.accessor('VEC3', bulgeNormal, { sparse: true }) },
    { name: 'squash', POSITION: b.accessor('VEC3', squashPosition), NORMAL: b.accessor('VEC3', squashNormal) },
  ],
});

const names = ['morph_step', 'morph_linear', 'morph_cubic', 'morph_node_weights', 'morph_default'];
const nodes = Object.fromEntries(names.map((name, i) => [name, b.node(name, { mesh, translation: [-4.8 + 2.4 * i, 0, 0] })]));
nodes.morph_node_weights.setWeights([0.8, 0.5]);

const anim = b.animation('morph');
b.channel(anim, nodes.morph_step, 'weights', 'STEP', [0, 0.5, 1.0],
  b.accessor('SCALAR', new Uint8Array([0, 0, 255, 0, 0, 255]), { normalized: true }));
b.channel(anim, nodes.morph_linear, 'weights', 'LINEAR', [0, 0.5, 1.0], [0, 0, 1, 0.5, 0, 1]);
b.channel(anim, nodes.morph_linear, 'translation', 'LINEAR', [0, 0.5, 1.0], [-2.4, 0, 0, -2.4, 0.8, 0, -2.4, 0, 0]);
// overshoots: the first weight rises past 1 after 0.5 s, the second dips below 0 before it
b.channel(anim, nodes.morph_cubic, 'weights', 'CUBICSPLINE', [0, 0.5, 1.0], [
  [0, 0], [0, 0], [2, -3],
  [2, 2], [0.9, 0.3], [5, 2],
  [0, 4], [0.2, 0.9], [0, 0],
].flat());

const lights = b.doc.createExtension(KHRLightsPunctual);
b.node('sun', { rotation: lookAt([1, 1, 2], [0, 0, 0]) })
  .setExtension('KHR_lights_punctual', lights.createLight('sun').setType('directional').setIntensity(3));

await writeAsset(b.doc, out, { container: 'gltf+bin' });
