// Small closed meshes (positions, normals, uvs, indices as typed arrays), quaternions, and a PNG
// encoder for the test textures. Plain math: no glTF here.
import zlib from 'node:zlib';

// ---- quaternions [x, y, z, w] ----
export function axisAngle(axis, degrees) {
  const n = Math.hypot(...axis);
  const h = (degrees * Math.PI) / 360;
  const s = Math.sin(h) / n;
  return [axis[0] * s, axis[1] * s, axis[2] * s, Math.cos(h)];
}
export function qmul(a, b) {
  const [ax, ay, az, aw] = a;
  const [bx, by, bz, bw] = b;
  return [aw * bx + ax * bw + ay * bz - az * by, aw * by - ax * bz + ay * bw + az * bx,
    aw * bz + ax * by - ay * bx + az * bw, aw * bw - ax * bx - ay * by - az * bz];
}
export const qneg = (q) => q.map((c) => -c);
export const qdot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];

// Column-major 4x4 from translation, rotation quaternion and uniform scale.
export function trsMatrix(t, q, s) {
  const [x, y, z, w] = q;
  const r = [1 - 2 * (y * y + z * z), 2 * (x * y + z * w), 2 * (x * z - y * w),
    2 * (x * y - z * w), 1 - 2 * (x * x + z * z), 2 * (y * z + x * w),
    2 * (x * z + y * w), 2 * (y * z - x * w), 1 - 2 * (x * x + y * y)];
  return [r[0] * s, r[1] * s, r[2] * s, 0, r[3] * s, r[4] * s, r[5] * s, 0, r[6] * s, r[7] * s, r[8] * s, 0,
    t[0], t[1], t[2], 1];
}

// ---- meshes ----
// Axis-aligned box centred on the origin, one normal per face.
export function box([sx, sy, sz]) {
  const faces = [  // normal, u axis, v axis
    [[1, 0, 0], [0, 0, -1], [0, 1, 0]], [[-1, 0, 0], [0, 0, 1], [0, 1, 0]],
    [[0, 1, 0], [1, 0, 0], [0, 0, -1]], [[0, -1, 0], [1, 0, 0], [0, 0, 1]],
    [[0, 0, 1], [1, 0, 0], [0, 1, 0]], [[0, 0, -1], [-1, 0, 0], [0, 1, 0]],
  ];
  const half = [sx / 2, sy / 2, sz / 2];
  const pos = [], nrm = [], uv = [], idx = [];
  for (const [n, u, v] of faces) {
    const base = pos.length / 3;
    for (const [a, b] of [[-1, -1], [1, -1], [1, 1], [-1, 1]]) {
      for (let k = 0; k < 3; k++) pos.push((n[k] + a * u[k] + b * v[k]) * half[k]);
      nrm.push(...n);
      uv.push((a + 1) / 2, (1 - b) / 2);
    }
    idx.push(base, base + 1, base + 2, base, base + 2, base + 3);
  }
  return { position: new Float32Array(pos), normal: new Float32Array(nrm), uv: new Float32Array(uv),
    indices: new Uint16Array(idx) };
}

// Capped cylinder along +y from y0 to y0 + height: `rings` + 1 rings of `segments` vertices, plus a
// centre vertex per cap. Side normals are radial; caps share the ring vertices (smooth-ish, closed).
export function cylinder({ radius, height, y0 = 0, segments = 12, rings = 12 }) {
  const pos = [], nrm = [], idx = [];
  for (let r = 0; r <= rings; r++) {
    const y = y0 + (height * r) / rings;
    for (let s = 0; s < segments; s++) {
      const a = (2 * Math.PI * s) / segments;
      pos.push(radius * Math.cos(a), y, -radius * Math.sin(a));
      nrm.push(Math.cos(a), 0, -Math.sin(a));
    }
  }
  for (let r = 0; r < rings; r++) {
    for (let s = 0; s < segments; s++) {
      const a = r * segments + s, b = r * segments + ((s + 1) % segments);
      idx.push(a, b, b + segments, a, b + segments, a + segments);
    }
  }
  for (const [ring, y, ny] of [[0, y0, -1], [rings, y0 + height, 1]]) {
    const centre = pos.length / 3;
    pos.push(0, y, 0);
    nrm.push(0, ny, 0);
    for (let s = 0; s < segments; s++) {
      const a = ring * segments + s, b = ring * segments + ((s + 1) % segments);
      idx.push(...(ny > 0 ? [centre, a, b] : [centre, b, a]));
    }
  }
  return { position: new Float32Array(pos), normal: new Float32Array(nrm), indices: new Uint16Array(idx) };
}

// UV sphere: poles shared, `segments` around, `rings` from pole to pole.
export function sphere({ radius, segments = 16, rings = 10 }) {
  const pos = [0, radius, 0], nrm = [0, 1, 0], idx = [];
  for (let r = 1; r < rings; r++) {
    const phi = (Math.PI * r) / rings;
    for (let s = 0; s < segments; s++) {
      const th = (2 * Math.PI * s) / segments;
      const n = [Math.sin(phi) * Math.cos(th), Math.cos(phi), -Math.sin(phi) * Math.sin(th)];
      pos.push(...n.map((c) => c * radius));
      nrm.push(...n);
    }
  }
  const south = pos.length / 3;
  pos.push(0, -radius, 0);
  nrm.push(0, -1, 0);
  const at = (r, s) => 1 + (r - 1) * segments + (s % segments);
  for (let s = 0; s < segments; s++) idx.push(0, at(1, s), at(1, s + 1));
  for (let r = 1; r < rings - 1; r++) {
    for (let s = 0; s < segments; s++) {
      idx.push(at(r, s), at(r + 1, s), at(r + 1, s + 1), at(r, s), at(r + 1, s + 1), at(r, s + 1));
    }
  }
  for (let s = 0; s < segments; s++) idx.push(south, at(rings - 1, s + 1), at(rings - 1, s));
  return { position: new Float32Array(pos), normal: new Float32Array(nrm), indices: new Uint16Array(idx) };
}

// ---- PNG (8-bit RGB, no interlace) ----
const CRC_TABLE = Array.from({ length: 256 }, (_, n) => {
  let c = n;
  for (let k = 0; k < 8; k++) c = c & 1 ? 0xedb88320 ^ (c >>> 1) : c >>> 1;
  return c >>> 0;
});
function crc32(bytes) {
  let c = 0xffffffff;
  for (const b of bytes) c = CRC_TABLE[(c ^ b) & 0xff] ^ (c >>> 8);
  return (c ^ 0xffffffff) >>> 0;
}
function chunk(type, data) {
  const head = Buffer.alloc(8);
  head.writeUInt32BE(data.length, 0);
  head.write(type, 4, 'ascii');
  const crc = Buffer.alloc(4);
  crc.writeUInt32BE(crc32(Buffer.concat([head.subarray(4), data])), 0);
  return Buffer.concat([head, data, crc]);
}
// pixel(x, y) → [r, g, b] in 0..255.
export function encodePng(width, height, pixel) {
  const raw = Buffer.alloc(height * (1 + 3 * width));
  for (let y = 0; y < height; y++) {
    for (let x = 0; x < width; x++) raw.set(pixel(x, y), y * (1 + 3 * width) + 1 + 3 * x);
  }
  const ihdr = Buffer.alloc(13);
  ihdr.writeUInt32BE(width, 0);
  ihdr.writeUInt32BE(height, 4);
  ihdr.set([8, 2, 0, 0, 0], 8);  // 8 bits, RGB, deflate, no filter method, no interlace
  return Buffer.concat([Buffer.from([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]), chunk('IHDR', ihdr),
    chunk('IDAT', zlib.deflateSync(raw, { level: 9 })), chunk('IEND', Buffer.alloc(0))]);
}

// A checker texture: `cells` × `cells` squares of two colours.
export function checkerPng(size, cells, a, b) {
  return encodePng(size, size, (x, y) => ((Math.floor((x * cells) / size) + Math.floor((y * cells) / size)) % 2 ? a : b));
}

// The rotation that turns a camera or light (looking down its local −z, +y up) at `eye` towards
// `target`.
export function lookAt(eye, target, up = [0, 1, 0]) {
  const norm = (v) => v.map((c) => c / Math.hypot(...v));
  const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
  const z = norm(eye.map((c, i) => c - target[i]));
  const x = norm(cross(up, z));
  const y = cross(z, x);
  // rotation matrix with columns x, y, z → quaternion (Shepperd)
  const [m00, m11, m22] = [x[0], y[1], z[2]];
  const trace = m00 + m11 + m22;
  let q;
  if (trace > 0) {
    const s = 2 * Math.sqrt(1 + trace);
    q = [(y[2] - z[1]) / s, (z[0] - x[2]) / s, (x[1] - y[0]) / s, s / 4];
  } else if (m00 > m11 && m00 > m22) {
    const s = 2 * Math.sqrt(1 + m00 - m11 - m22);
    q = [s / 4, (y[0] + x[1]) / s, (z[0] + x[2]) / s, (y[2] - z[1]) / s];
  } else if (m11 > m22) {
    const s = 2 * Math.sqrt(1 + m11 - m00 - m22);
    q = [(y[0] + x[1]) / s, s / 4, (z[1] + y[2]) / s, (z[0] - x[2]) / s];
  } else {
    const s = 2 * Math.sqrt(1 + m22 - m00 - m11);
    q = [(z[0] + x[2]) / s, (z[1] + y[2]) / s, s / 4, (x[1] - y[0]) / s];
  }
  return q;
}
