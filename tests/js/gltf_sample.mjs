// three.js reference for glTF animation: loads an asset with GLTFLoader, plays its animations with
// AnimationMixer and prints the world transform of every animated node (and every node below one)
// at each frame, as JSON. An implementation independent of pace, for tests/gltf/compare_three.py.
//
//   node gltf_sample.mjs ASSET.glb|ASSET.gltf [--frames LIST] [--fps F] [--animation NAME|INDEX] [--all-nodes]
//
// Frame n is sampled at t = n / fps (fps 24 unless --fps). LIST is "1-48x2,60" (as pace's --frames);
// the default is round(t_min·fps) … round(t_max·fps) over the keys of the animations played. Every
// animation plays at once unless --animation names one (by name, or by index when no animation
// has that name). Output:
//   {"asset", "fps", "animations": [names], "extent", "frames": [n...],
//    "objects": [{"name", "node", "animated", "frames": [{"frame", "time", "position": [x,y,z],
//                 "rotation": [x,y,z,w], "weights"?: [...]}]}]}
// objects: every node of the default scene that a played channel targets, and every node below
// one (animated: true), and with --all-nodes every other node of the default scene too (animated:
// false), in glTF node order; name = the glTF node name, or `name#index` (index: the glTF node index)
// when the name is empty or used by more than one node of the file. position/rotation: world
// position of the node's origin and world rotation (three.js getWorldPosition/getWorldQuaternion).
// weights: the morph weights three.js applies, for nodes whose mesh has morph targets.
// extent: diagonal of the box holding every animated node's world position and the world bounding
// box of every mesh at or below one, over all frames (1 if that box is a point).
// Exit codes: 0 done, 2 bad arguments or an asset three.js cannot load.
import fs from 'node:fs';
import path from 'node:path';
import * as THREE from 'three';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';

function fail(message) {
  console.error(`gltf_sample: ${message}`);
  process.exit(2);
}

function parseArguments(argv) {
  const options = { fps: 24, frames: null, animation: null, asset: null, allNodes: false };
  for (let i = 0; i < argv.length; i++) {
    const value = () => (i + 1 < argv.length ? argv[++i] : fail(`${argv[i]} needs a value`));
    if (argv[i] === '--frames') options.frames = value();
    else if (argv[i] === '--fps') options.fps = Number(value());
    else if (argv[i] === '--animation') options.animation = value();
    else if (argv[i] === '--all-nodes') options.allNodes = true;
    else if (argv[i].startsWith('--')) fail(`unknown option ${argv[i]}`);
    else if (options.asset === null) options.asset = argv[i];
    else fail(`unexpected argument ${argv[i]}`);
  }
  if (options.asset === null) fail('usage: node gltf_sample.mjs ASSET [--frames LIST] [--fps F] [--animation NAME|INDEX]');
  if (!(options.fps > 0) || !Number.isFinite(options.fps)) fail('--fps must be a positive number');
  return options;
}

// "1-48x2,60" → sorted unique frames (items N, A-B, A-BxS; negative frames allowed).
export function parseFrameList(spec) {
  const frames = new Set();
  for (const raw of spec.split(',')) {
    const item = raw.trim();
    const m = /^(-?\d+)(?:-(-?\d+)(?:[xX](-?\d+))?)?$/.exec(item);
    if (!m) fail(`frame list "${spec}": bad item "${item}"`);
    const first = Number(m[1]), last = m[2] === undefined ? first : Number(m[2]);
    const step = m[3] === undefined ? 1 : Number(m[3]);
    if (last < first || step < 1) fail(`frame list "${spec}": bad item "${item}"`);
    for (let f = first; f <= last; f += step) frames.add(f);
  }
  return [...frames].sort((a, b) => a - b);
}

// ---- reading: everything becomes one GLB buffer (three.js in Node cannot fetch files) ----
const align4 = (n) => (n + 3) & ~3;

function readGlb(bytes, file) {
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  if (bytes.length < 20 || view.getUint32(0, true) !== 0x46546c67) fail(`${file}: not a GLB file`);
  const jsonLength = view.getUint32(12, true);
  const json = JSON.parse(Buffer.from(bytes.subarray(20, 20 + jsonLength)).toString('utf8'));
  let bin = null;
  const binStart = 20 + align4(jsonLength);
  if (binStart + 8 <= bytes.length && view.getUint32(binStart + 4, true) === 0x004e4942) {
    bin = bytes.subarray(binStart + 8, binStart + 8 + view.getUint32(binStart, true));
  }
  return { json, bin };
}

function resolveUri(uri, dir) {
  const dataUri = /^data:[^,]*;base64,(.*)$/s.exec(uri);
  if (dataUri) return new Uint8Array(Buffer.from(dataUri[1], 'base64'));
  return new Uint8Array(fs.readFileSync(path.resolve(dir, decodeURIComponent(uri))));
}

// The asset's JSON with all buffers concatenated into the GLB's binary chunk.
function toGlb(file) {
  const bytes = new Uint8Array(fs.readFileSync(file));
  const isGlb = bytes.length >= 4 && new DataView(bytes.buffer, bytes.byteOffset).getUint32(0, true) === 0x46546c67;
  const { json, bin } = isGlb ? readGlb(bytes, file) : { json: JSON.parse(Buffer.from(bytes).toString('utf8')), bin: null };
  const parts = [];
  const offsets = [];
  let length = 0;
  for (const buffer of json.buffers ?? []) {
    const data = buffer.uri === undefined ? bin : resolveUri(buffer.uri, path.dirname(file));
    if (data === null) fail(`${file}: buffer without uri and no GLB binary chunk`);
    offsets.push(length);
    parts.push(data, new Uint8Array(align4(data.length) - data.length));
    length += align4(data.length);
  }
  for (const view of json.bufferViews ?? []) {
    view.byteOffset = (view.byteOffset ?? 0) + offsets[view.buffer];
    view.buffer = 0;
  }
  if (json.buffers?.length) json.buffers = [{ byteLength: length }];
  const jsonBytes = Buffer.from(JSON.stringify(json), 'utf8');
  const jsonChunk = Buffer.concat([jsonBytes, Buffer.alloc(align4(jsonBytes.length) - jsonBytes.length, 0x20)]);
  const binChunk = Buffer.concat(parts.map((p) => Buffer.from(p.buffer, p.byteOffset, p.byteLength)));
  const header = Buffer.alloc(20);
  header.writeUInt32LE(0x46546c67, 0);
  header.writeUInt32LE(2, 4);
  header.writeUInt32LE(12 + 8 + jsonChunk.length + (binChunk.length ? 8 + binChunk.length : 0), 8);
  header.writeUInt32LE(jsonChunk.length, 12);
  header.writeUInt32LE(0x4e4f534a, 16);
  const binHeader = Buffer.alloc(8);
  binHeader.writeUInt32LE(binChunk.length, 0);
  binHeader.writeUInt32LE(0x004e4942, 4);
  const glb = Buffer.concat(binChunk.length ? [header, jsonChunk, binHeader, binChunk] : [header, jsonChunk]);
  return glb.buffer.slice(glb.byteOffset, glb.byteOffset + glb.byteLength);
}

// Textures are not needed for motion and cannot be decoded in Node: every texture loads as none.
class NoTextures {
  constructor() {
    this.name = 'pace_no_textures';
  }
  loadTexture() {
    return Promise.resolve(null);
  }
}

async function load(file) {
  const loader = new GLTFLoader().register(() => new NoTextures());
  try {
    return await loader.parseAsync(toGlb(file), '');
  } catch (error) {
    fail(`${file}: three.js cannot load it: ${error.message ?? error}`);
  }
}

// ---- what to sample ----
function selectAnimations(json, clips, which) {
  const all = (json.animations ?? []).map((_, i) => i);
  if (which === null) return all;
  const byName = all.filter((i) => json.animations[i].name === which);
  if (byName.length > 0) return [byName[0]];
  if (/^\d+$/.test(which) && Number(which) < all.length) return [Number(which)];
  fail(`no animation named or numbered "${which}" (there are ${all.length})`);
}

function sceneNodes(json) {
  const order = [];
  const parentOf = new Map();
  const visit = (i, parent) => {
    order.push(i);
    parentOf.set(i, parent);
    for (const c of json.nodes[i].children ?? []) visit(c, i);
  };
  const scene = json.scenes?.[json.scene ?? 0];
  for (const root of scene?.nodes ?? []) visit(root, null);
  return { order, parentOf };
}

export function nodeNames(json) {
  const count = new Map();
  for (const n of json.nodes ?? []) count.set(n.name ?? '', (count.get(n.name ?? '') ?? 0) + 1);
  return (json.nodes ?? []).map((n, i) => {
    const name = n.name ?? '';
    return name !== '' && count.get(name) === 1 ? name : `${name}#${i}`;
  });
}

async function main() {
  const options = parseArguments(process.argv.slice(2));
  const gltf = await load(options.asset);
  const json = gltf.parser.json;
  const played = selectAnimations(json, gltf.animations, options.animation);

  const { order, parentOf } = sceneNodes(json);
  const targeted = new Set();
  for (const a of played) for (const c of json.animations[a].channels) if (c.target.node !== undefined) targeted.add(c.target.node);
  const isListed = (i) => {
    for (let n = i; n !== null && n !== undefined; n = parentOf.get(n)) if (targeted.has(n)) return true;
    return false;
  };
  const animated = new Set(order.filter(isListed));
  const listed = order.filter((i) => options.allNodes || animated.has(i)).sort((a, b) => a - b);
  const names = nodeNames(json);

  // glTF node index → three.js object: the parser's node dependency (cached: the same object that
  // is in gltf.scene), checked to be below gltf.scene and against parser.associations where that
  // knows the object. (associations alone will not do: three.js reduces it to the scene it loaded
  // last, which need not be the default one — hierarchy.glb's is not.)
  const objects = new Map();
  for (const i of listed) {
    const object = await gltf.parser.getDependency('node', i);
    let root = object;
    while (root.parent) root = root.parent;
    if (root !== gltf.scene) fail(`node ${i} is not in the default scene three.js loaded`);
    const associated = gltf.parser.associations.get(object)?.nodes;
    if (associated !== undefined && associated !== i) fail(`node ${i}: three.js associates its object with node ${associated}`);
    objects.set(i, object);
  }

  const clips = played.map((a) => gltf.animations[a]);
  let frames;
  if (options.frames !== null) {
    frames = parseFrameList(options.frames);
  } else {
    const times = clips.flatMap((c) => c.tracks.flatMap((t) => [t.times[0], t.times[t.times.length - 1]]));
    if (times.length === 0) fail('no animation to take the default frame range from: pass --frames');
    frames = parseFrameList(`${Math.round(Math.min(...times) * options.fps)}-${Math.round(Math.max(...times) * options.fps)}`);
  }

  const mixer = new THREE.AnimationMixer(gltf.scene);
  const actions = clips.map((clip) => {
    const action = mixer.clipAction(clip);
    action.setLoop(THREE.LoopOnce, 1);
    action.clampWhenFinished = true;
    action.play();
    return action;
  });

  const bounds = new THREE.Box3();
  const samples = new Map(listed.map((i) => [i, []]));
  const position = new THREE.Vector3();
  const rotation = new THREE.Quaternion();
  for (const frame of frames) {
    const time = frame / options.fps;
    // the mixer is driven by setting each action's time and updating by 0 s, so frames are
    // independent of each other (no accumulated time, any order, before 0 and past the end)
    for (const action of actions) action.time = time;
    mixer.update(0);
    gltf.scene.updateMatrixWorld(true);
    for (const i of listed) {
      const object = objects.get(i);
      object.getWorldPosition(position);
      object.getWorldQuaternion(rotation);
      if (animated.has(i)) {
        bounds.expandByPoint(position);
        bounds.expandByObject(object);
      }
      const sample = { frame, time, position: position.toArray(), rotation: rotation.toArray() };
      const morphed = object.morphTargetInfluences ? object : object.children.find((c) => c.morphTargetInfluences);
      if (morphed && json.nodes[i].mesh !== undefined) sample.weights = Array.from(morphed.morphTargetInfluences);
      samples.get(i).push(sample);
    }
  }
  const diagonal = bounds.isEmpty() ? 0 : bounds.max.distanceTo(bounds.min);

  const result = {
    asset: options.asset,
    fps: options.fps,
    animations: played.map((a) => json.animations[a].name ?? `animation_${a}`),
    extent: diagonal > 0 ? diagonal : 1,
    frames,
    objects: listed.map((i) => ({ name: names[i], node: i, animated: animated.has(i), frames: samples.get(i) })),
  };
  process.stdout.write(JSON.stringify(result) + '\n');
}

if (import.meta.url === `file://${process.argv[1]}`) await main();
