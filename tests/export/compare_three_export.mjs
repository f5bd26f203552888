// Compares three.js's playback of an exported asset (tests/js/gltf_sample.mjs --all-nodes output)
// with pace's own motion of the scene (pace_world_motion output): every node of the source scene
// (each object, pivot and the camera, animated or not) must be a node three.js plays, and every
// node an animation of the file moves must be one of pace's; each at every frame within
// `tolerance` × extent in position, `tolerance` radians in rotation (up to sign) and `tolerance`
// in each morph weight. (Comparing only the nodes the export animates let a dropped channel pass.)
//   node compare_three_export.mjs THREE.json PACE.json [TOLERANCE=1e-5]
import { readFileSync } from 'node:fs';

const [threeFile, paceFile, toleranceText] = process.argv.slice(2);
const three = JSON.parse(readFileSync(threeFile, 'utf8'));
const pace = JSON.parse(readFileSync(paceFile, 'utf8'));
const tolerance = Number(toleranceText ?? 1e-5);
let worstPosition = 0, worstAngle = 0, worstWeight = 0, compared = 0, failures = 0;
const played = new Map(three.objects.map((o) => [o.name, o]));
for (const name of Object.keys(pace.nodes)) {
  if (!played.has(name)) {
    console.log(`FAIL pace moves node ${name}; the exported file has no node of that name in its scene`);
    failures++;
  }
}
for (const object of three.objects) {
  const reference = pace.nodes[object.name];
  if (!reference) {
    // A node of the export's own (a scene light's): fine while nothing animates it.
    if (object.animated) {
      console.log(`FAIL three.js plays node ${object.name}, which pace did not write`);
      failures++;
    }
    continue;
  }
  const byFrame = new Map(reference.map((s) => [s.frame, s]));
  for (const sample of object.frames) {
    const expected = byFrame.get(sample.frame);
    if (!expected) { console.log(`FAIL ${object.name}: no pace sample at frame ${sample.frame}`); failures++; continue; }
    const d = Math.hypot(...sample.position.map((x, i) => x - expected.position[i]));
    // Both as unit quaternions: three.js decomposes a world matrix composed in float32 keys, and a
    // norm off 1 by 1e-9 would read as 1e-4 rad through acos.
    const norm = (q) => Math.hypot(...q);
    const dot = Math.abs(sample.rotation.reduce((sum, x, i) => sum + x * expected.rotation[i], 0)) /
                (norm(sample.rotation) * norm(expected.rotation));
    const angle = 2 * Math.acos(Math.min(1, dot));
    // Morph weights (a number each, about 0 … 1): within `tolerance` of pace's, and both or neither.
    let weightError = 0;
    if (sample.weights || expected.weights) {
      const w = sample.weights ?? [], e = expected.weights ?? [];
      weightError = w.length === e.length ? Math.max(0, ...w.map((x, i) => Math.abs(x - e[i]))) : Infinity;
      worstWeight = Math.max(worstWeight, weightError);
    }
    worstPosition = Math.max(worstPosition, d / three.extent);
    worstAngle = Math.max(worstAngle, angle);
    compared++;
    if (d > tolerance * three.extent || angle > tolerance || weightError > tolerance) {
      if (failures < 10) console.log(`FAIL ${object.name} frame ${sample.frame}: ${d} apart (${d / three.extent} of the extent), ${angle} rad, weights ${weightError} off`);
      failures++;
    }
  }
}
console.log(`${compared} node-frames compared: worst position ${worstPosition.toExponential(2)} of the extent, ` +
            `worst rotation ${worstAngle.toExponential(2)} rad, worst morph weight ${worstWeight.toExponential(2)} ` +
            `(allowed ${tolerance})`);
process.exit(failures === 0 && compared > 0 ? 0 : 1);
