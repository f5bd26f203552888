// Compares three.js's playback of an exported asset (tests/js/gltf_sample.mjs output) with pace's
// own motion of the scene (pace_world_motion output): every node three.js lists must be one pace
// wrote, at every frame within `tolerance` × extent in position and `tolerance` radians in
// rotation (up to sign).
//   node compare_three_export.mjs THREE.json PACE.json [TOLERANCE=1e-5]
import { readFileSync } from 'node:fs';

const [threeFile, paceFile, toleranceText] = process.argv.slice(2);
const three = JSON.parse(readFileSync(threeFile, 'utf8'));
const pace = JSON.parse(readFileSync(paceFile, 'utf8'));
const tolerance = Number(toleranceText ?? 1e-5);
let worstPosition = 0, worstAngle = 0, compared = 0, failures = 0;
for (const object of three.objects) {
  const reference = pace.nodes[object.name];
  if (!reference) {
    console.log(`FAIL three.js plays node ${object.name}, which pace did not write`);
    failures++;
    continue;
  }
  const byFrame = new Map(reference.map((s) => [s.frame, s]));
  for (const sample of object.frames) {
    const expected = byFrame.get(sample.frame);
    if (!expected) { console.log(`FAIL ${object.name}: no pace sample at frame ${sample.frame}`); failures++; continue; }
    const d = Math.hypot(...sample.position.map((x, i) => x - expected.position[i]));
    const dot = Math.abs(sample.rotation.reduce((sum, x, i) => sum + x * expected.rotation[i], 0));
    const angle = 2 * Math.acos(Math.min(1, dot));
    worstPosition = Math.max(worstPosition, d / three.extent);
    worstAngle = Math.max(worstAngle, angle);
    compared++;
    if (d > tolerance * three.extent || angle > tolerance) {
      if (failures < 10) console.log(`FAIL ${object.name} frame ${sample.frame}: ${d} apart (${d / three.extent} of the extent), ${angle} rad`);
      failures++;
    }
  }
}
console.log(`${compared} node-frames compared: worst position ${worstPosition.toExponential(2)} of the extent, ` +
            `worst rotation ${worstAngle.toExponential(2)} rad (allowed ${tolerance})`);
process.exit(failures === 0 && compared > 0 ? 0 : 1);
