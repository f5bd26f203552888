// Writes a glTF-Transform Document as .glb, as .gltf with an external .bin, or as .gltf with data:
// URIs, after an optional patch of the glTF JSON for what glTF-Transform cannot express (a node
// `matrix`, a sparse accessor over a non-zero base). Output is deterministic: same document, same bytes.
import fs from 'node:fs';
import path from 'node:path';
import { NodeIO, Format, KHRLightsPunctual } from '../../../js/gltf_transform.mjs';

const GLB_MAGIC = 0x46546c67;  // "glTF"
const CHUNK_JSON = 0x4e4f534a;
const CHUNK_BIN = 0x004e4942;

const align4 = (n) => (n + 3) & ~3;

// The single binary buffer of an asset, grown by patches: append() returns the byte offset.
export class BinaryBuffer {
  constructor(bytes) {
    this.parts = [bytes];
    this.length = bytes.byteLength;
  }
  append(bytes) {
    const offset = align4(this.length);
    if (offset > this.length) this.parts.push(new Uint8Array(offset - this.length));
    this.parts.push(new Uint8Array(bytes.buffer, bytes.byteOffset, bytes.byteLength));
    this.length = offset + bytes.byteLength;
    return offset;
  }
  bytes() {
    return Buffer.concat(this.parts.map((p) => Buffer.from(p.buffer, p.byteOffset, p.byteLength)));
  }
}

// Adds a bufferView holding `array` (a typed array) and returns its index.
export function addBufferView(json, bin, array, target) {
  const byteOffset = bin.append(new Uint8Array(array.buffer, array.byteOffset, array.byteLength));
  const view = { buffer: 0, byteOffset, byteLength: array.byteLength };
  if (target !== undefined) view.target = target;
  json.bufferViews.push(view);
  return json.bufferViews.length - 1;
}

const COMPONENT_TYPES = new Map([
  [Int8Array, 5120], [Uint8Array, 5121], [Int16Array, 5122], [Uint16Array, 5123], [Uint32Array, 5125],
  [Float32Array, 5126],
]);
export const componentType = (array) => COMPONENT_TYPES.get(array.constructor);

function packGlb(json, binBytes) {
  const jsonBytes = Buffer.from(JSON.stringify(json), 'utf8');
  const jsonPadded = Buffer.concat([jsonBytes, Buffer.alloc(align4(jsonBytes.length) - jsonBytes.length, 0x20)]);
  const binPadded = Buffer.concat([binBytes, Buffer.alloc(align4(binBytes.length) - binBytes.length, 0)]);
  const header = Buffer.alloc(12);
  const total = 12 + 8 + jsonPadded.length + 8 + binPadded.length;
  header.writeUInt32LE(GLB_MAGIC, 0);
  header.writeUInt32LE(2, 4);
  header.writeUInt32LE(total, 8);
  const chunkHeader = (length, type) => {
    const b = Buffer.alloc(8);
    b.writeUInt32LE(length, 0);
    b.writeUInt32LE(type, 4);
    return b;
  };
  return Buffer.concat([header, chunkHeader(jsonPadded.length, CHUNK_JSON), jsonPadded,
    chunkHeader(binPadded.length, CHUNK_BIN), binPadded]);
}

// container: 'glb' | 'gltf+bin' (external NAME.bin beside the .gltf) | 'gltf+data' (data: URIs).
// patch(json, bin): edits the glTF JSON in place, may append data to `bin` (a BinaryBuffer).
export async function writeAsset(doc, outPath, { container = 'glb', patch } = {}) {
  const io = new NodeIO().registerExtensions([KHRLightsPunctual]);
  const jsonDoc = await io.writeJSON(doc, { format: Format.GLB });
  const json = jsonDoc.json;
  const resources = Object.values(jsonDoc.resources);
  if (json.buffers?.length !== 1 || resources.length !== 1) throw new Error(`${outPath}: expected one buffer`);
  const bin = new BinaryBuffer(resources[0]);
  json.bufferViews ??= [];
  if (patch) patch(json, bin);
  const binBytes = bin.bytes();
  json.buffers[0].byteLength = binBytes.length;

  if (container === 'glb') {
    fs.writeFileSync(outPath, packGlb(json, binBytes));
    return;
  }
  if (container === 'gltf+data') {
    json.buffers[0].uri = `data:application/octet-stream;base64,${binBytes.toString('base64')}`;
  } else if (container === 'gltf+bin') {
    const binName = path.basename(outPath).replace(/\.gltf$/, '.bin');
    json.buffers[0].uri = binName;
    fs.writeFileSync(path.join(path.dirname(outPath), binName), binBytes);
  } else {
    throw new Error(`unknown container ${container}`);
  }
  fs.writeFileSync(outPath, JSON.stringify(json, null, 1) + '\n');
}

// The JSON index of the node, mesh, ... named `name` (glTF-Transform writes properties in creation
// order, so patches find them by name).
export function indexByName(list, name) {
  const i = list.findIndex((x) => x.name === name);
  if (i < 0) throw new Error(`no element named ${name}`);
  return i;
}
