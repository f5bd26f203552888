// textured.gltf: everything in data: URIs (the buffer and a PNG image). A turntable turning once in
// 3 s (LINEAR rotation) under a static base placed by a node `matrix`, carrying:
//   crate  — a box with a checker baseColorTexture (sRGB), TEXCOORD_0 as normalized UNSIGNED_SHORT,
//            COLOR_0 as normalized UNSIGNED_BYTE;
//   banner — a quad as a non-indexed TRIANGLE_STRIP, doubleSided, alphaMode MASK (cutoff 0.4);
//   disk   — a hexagon as a TRIANGLE_FAN with UNSIGNED_BYTE indices, no NORMAL (flat normals), an
//            emissive material, its POSITION a sparse accessor over a base bufferView (three base
//            vertices are wrong on purpose; the sparse values put them right);
//   ribbon — one mesh, two primitives: an indexed TRIANGLE_STRIP (UNSIGNED_INT indices) and a
//            non-indexed TRIANGLES list.
// Lights: KHR_lights_punctual spot, point and directional. A perspective camera.
import { Builder } from './lib/build.mjs';
import { addBufferView, indexByName, writeAsset } from './lib/emit.mjs';
import { axisAngle, box, checkerPng, lookAt, trsMatrix } from './lib/shapes.mjs';
import { KHRLightsPunctual, Primitive } from '../../js/gltf_transform.mjs';

const out = process.argv[2];
const b = new Builder();

const eye = [0, 2.5, 6];
b.node('camera', { camera: b.perspectiveCamera('camera', 50), translation: eye, rotation: lookAt(eye, [0, 0.3, 0]) });
const base = b.node('turntable_base');  // placed by `matrix` (patch below)
const turntable = b.node('turntable', { parent: base });

// crate: quantized texture coordinates and colours
const crateShape = box([0.8, 0.8, 0.8]);
const count = crateShape.position.length / 3;
const uv16 = Uint16Array.from(crateShape.uv, (c) => Math.round(c * 65535));
const colour8 = new Uint8Array(4 * count);
for (let v = 0; v < count; v++) colour8.set([255, 128 + (v % 4) * 40, 64 + (v % 3) * 60, 255], 4 * v);
const crateMaterial = b.material('crate', [1, 1, 1, 1]);
const crateMesh = b.mesh('crate', { ...crateShape, uv: undefined }, {
  material: crateMaterial,
  attributes: { TEXCOORD_0: b.accessor('VEC2', uv16, { normalized: true }),
    COLOR_0: b.accessor('VEC4', colour8, { normalized: true }) },
});
b.node('crate', { parent: turntable, mesh: crateMesh, translation: [-1.2, 0.4, 0] });

// banner: strip order 0 1 2 3 gives triangles (0 1 2) and (2 1 3)
const bannerMaterial = b.material('banner', [0.2, 0.8, 0.3, 0.9], (m) =>
  m.setDoubleSided(true).setAlphaMode('MASK').setAlphaCutoff(0.4));
const bannerMesh = b.mesh('banner', {
  position: new Float32Array([-0.5, 0, 0, 0.5, 0, 0, -0.5, 1, 0, 0.5, 1, 0]),
  normal: new Float32Array([0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1]),
}, { material: bannerMaterial, mode: Primitive.Mode.TRIANGLE_STRIP });
b.node('banner', { parent: turntable, mesh: bannerMesh, translation: [1.2, 0.1, 0], rotation: axisAngle([0, 1, 0], -30) });

// disk: hexagon fan around the centre, counter-clockwise seen from +y
const hexagon = [0, 0, 0];
for (let k = 0; k <= 6; k++) {
  const a = (-2 * Math.PI * k) / 6;
  hexagon.push(0.6 * Math.cos(a), 0, 0.6 * Math.sin(a));
}
const diskMaterial = b.material('glow', [0.9, 0.9, 0.2, 1], (m) => m.setEmissiveFactor([0.4, 0.3, 0]));
const diskMesh = b.mesh('disk', { position: new Float32Array(hexagon), indices: Uint8Array.from({ length: 8 }, (_, i) => i) },
  { material: diskMaterial, mode: Primitive.Mode.TRIANGLE_FAN });
b.node('disk', { parent: turntable, mesh: diskMesh, translation: [0, 0.05, 1.2] });

// ribbon: a zig-zag strip (indexed, UNSIGNED_INT) and a loose triangle list (non-indexed)
const ribbonPositions = [];
for (let k = 0; k < 6; k++) ribbonPositions.push(k * 0.3, 0, 0, k * 0.3, 0.4, 0);
const ribbonStrip = b.doc.createPrimitive().setMode(Primitive.Mode.TRIANGLE_STRIP)
  .setAttribute('POSITION', b.accessor('VEC3', new Float32Array(ribbonPositions)))
  .setIndices(b.accessor('SCALAR', Uint32Array.from({ length: 12 }, (_, i) => i)))
  .setMaterial(b.material('ribbon', [0.8, 0.2, 0.6, 1], (m) => m.setDoubleSided(true)));
const looseTriangles = b.doc.createPrimitive()
  .setAttribute('POSITION', b.accessor('VEC3', new Float32Array([0, 0.6, 0, 0.4, 0.6, 0, 0.2, 0.9, 0, 0.6, 0.6, 0, 1.0, 0.6, 0, 0.8, 0.9, 0])))
  .setAttribute('NORMAL', b.accessor('VEC3', new Float32Array(Array.from({ length: 6 }, () => [0, 0, 1]).flat())));
const ribbonMesh = b.doc.createMesh('ribbon').addPrimitive(ribbonStrip).addPrimitive(looseTriangles);
b.node('ribbon', { parent: turntable, mesh: ribbonMesh, translation: [-0.75, 0.2, -1.2] });

const lights = b.doc.createExtension(KHRLightsPunctual);
const light = (name, type, intensity) => lights.createLight(name).setType(type).setIntensity(intensity);
b.node('spot', { translation: [2, 3, 2], rotation: lookAt([2, 3, 2], [0, 0, 0]) })
  .setExtension('KHR_lights_punctual', light('spot', 'spot', 80).setInnerConeAngle(0.2).setOuterConeAngle(0.5));
b.node('fill', { translation: [-3, 2, 1] }).setExtension('KHR_lights_punctual', light('fill', 'point', 15).setRange(12));
b.node('sun', { rotation: lookAt([0, 1, 1], [0, 0, 0]) }).setExtension('KHR_lights_punctual', light('sun', 'directional', 1.5));

const spin = b.animation('spin');
b.channel(spin, turntable, 'rotation', 'LINEAR', [0, 1, 2, 3], [0, 120, 240, 360].flatMap((d) => axisAngle([0, 1, 0], d)));

const png = checkerPng(16, 4, [250, 250, 250], [200, 40, 40]);

await writeAsset(b.doc, out, {
  container: 'gltf+data',
  patch(json, bin) {
    json.nodes[indexByName(json.nodes, 'turntable_base')].matrix =
      trsMatrix([0, -0.4, 0], axisAngle([1, 0, 0], 10), 1.2);

    // the checker texture as a data: URI image
    json.images = [{ name: 'checker', uri: `data:image/png;base64,${png.toString('base64')}` }];
    json.samplers = [{ magFilter: 9728, minFilter: 9728 }];  // NEAREST: crisp checker cells
    json.textures = [{ source: 0, sampler: 0 }];
    json.materials[indexByName(json.materials, 'crate')].pbrMetallicRoughness.baseColorTexture = { index: 0 };

    // disk POSITION: spoil three vertices of the base view, restore them through `sparse`
    const diskPrimitive = json.meshes[indexByName(json.meshes, 'disk')].primitives[0];
    const accessor = json.accessors[diskPrimitive.attributes.POSITION];
    const view = json.bufferViews[accessor.bufferView];
    const stride = view.byteStride ?? 12;
    const baseBytes = bin.parts[0];
    const data = new DataView(baseBytes.buffer, baseBytes.byteOffset, baseBytes.byteLength);
    const spoiled = [0, 2, 5];
    const restored = new Float32Array(3 * spoiled.length);
    spoiled.forEach((vertex, k) => {
      const at = (view.byteOffset ?? 0) + (accessor.byteOffset ?? 0) + vertex * stride;
      for (let c = 0; c < 3; c++) {
        restored[3 * k + c] = data.getFloat32(at + 4 * c, true);
        data.setFloat32(at + 4 * c, c === 1 ? 9 : -9, true);  // far outside the accessor's min/max
      }
    });
    accessor.sparse = {
      count: spoiled.length,
      indices: { bufferView: addBufferView(json, bin, new Uint8Array(spoiled)), componentType: 5121 },
      values: { bufferView: addBufferView(json, bin, restored) },
    };
  },
});
