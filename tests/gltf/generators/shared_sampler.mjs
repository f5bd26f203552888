// shared_sampler.glb: one sampler driving two channels, and one time accessor feeding three
// samplers — what `pace retime` must split rather than rewrite. `lead` and `twin` (under the
// static `dock`) run the same curved CUBICSPLINE path through ONE sampler; `twin` also turns
// (LINEAR) and `lead` tilts (LINEAR), each through a sampler of its own whose input is that same
// time accessor. Retiming `lead` must give it new samplers and leave `twin`'s sampler, the shared
// time accessor and `twin`'s rotation as they were. Key times 0–2 s (multiples of 1/8 s), 24 fps
// frames 0–48.
import { Builder } from './lib/build.mjs';
import { writeAsset } from './lib/emit.mjs';
import { axisAngle, box } from './lib/shapes.mjs';

const out = process.argv[2];
const b = new Builder();
const tag = b.mesh('tag', box([0.2, 0.2, 0.2]), { material: b.material('tag', [0.3, 0.6, 0.9, 1]) });
const lead = b.node('lead', { mesh: tag });
const dock = b.node('dock', { translation: [0, 0, -1.5] });
const twin = b.node('twin', { parent: dock, mesh: tag });

// Unevenly spaced keys, Catmull-Rom tangents by time: the speed varies, so the retime has work to do.
const times = [0, 0.25, 0.75, 1.0, 2.0];
const points = [[-1.5, 0, 0], [-1.0, 0.5, 0.2], [0, 0.6, 0.4], [0.4, 0.3, 0.1], [1.5, 0, -0.3]];
const tangent = (k) => {
  const a = Math.max(0, k - 1), c = Math.min(points.length - 1, k + 1);
  return points[c].map((p, i) => (p - points[a][i]) / (times[c] - times[a]));
};
const input = b.accessor('SCALAR', new Float32Array(times));
const sampler = (output, type, interpolation) =>
  b.doc.createAnimationSampler().setInput(input).setOutput(b.accessor(type, new Float32Array(output)))
    .setInterpolation(interpolation);
const path = sampler(points.flatMap((p, k) => [...tangent(k), ...p, ...tangent(k)]), 'VEC3', 'CUBICSPLINE');
const turn = sampler([0, 40, 90, 120, 200].flatMap((degrees) => axisAngle([0, 1, 0], degrees)), 'VEC4', 'LINEAR');
const tilt = sampler([0, 10, 25, 20, 5].flatMap((degrees) => axisAngle([1, 0, 0], degrees)), 'VEC4', 'LINEAR');
const move = b.animation('move').addSampler(path).addSampler(turn).addSampler(tilt);
const target = (node, targetPath, s) =>
  move.addChannel(b.doc.createAnimationChannel().setTargetNode(node).setTargetPath(targetPath).setSampler(s));
target(lead, 'translation', path);
target(twin, 'translation', path);
target(twin, 'rotation', turn);
target(lead, 'rotation', tilt);

await writeAsset(b.doc, out);
