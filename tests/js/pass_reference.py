"""What the review page's pass picker should show, computed from the EXR frames read by OpenImageIO's
Python binding, never by pace: depth normalised with the whole sequence's least and greatest finite
Z (and, to show the test scene tells the two apart, with each frame's own), motion magnitude over
the sequence's greatest, 0.5 + 0.5 N, and each object's Cryptomatte coverage decoded by the
specification (1.2.0): IDs are uint32_to_float32(MurmurHash3_32(name, seed 0)), written here.

Usage: python3 pass_reference.py FRAME.exr...  Prints JSON: per frame, 8-bit levels per pixel."""
import json
import math
import struct
import sys

import OpenImageIO as oiio


def murmur3_32(data: bytes, seed: int = 0) -> int:
    """MurmurHash3_x86_32, as Austin Appleby published it."""
    c1, c2, mask = 0xCC9E2D51, 0x1B873593, 0xFFFFFFFF
    h = seed
    rotl = lambda x, r: ((x << r) | (x >> (32 - r))) & mask
    whole = len(data) // 4 * 4
    for i in range(0, whole, 4):
        k = int.from_bytes(data[i:i + 4], 'little')
        k = rotl((k * c1) & mask, 15) * c2 & mask
        h = (rotl(h ^ k, 13) * 5 + 0xE6546B64) & mask
    tail = data[whole:]
    if tail:
        k = int.from_bytes(tail, 'little')
        h ^= rotl((k * c1) & mask, 15) * c2 & mask
    h ^= len(data)
    for shift, factor in ((16, 0x85EBCA6B), (13, 0xC2B2AE35)):
        h = (h ^ (h >> shift)) * factor & mask
    return h ^ (h >> 16)


# MurmurHash3's published vectors (SMHasher): the hash above is the one the specification means.
assert murmur3_32(b'') == 0 and murmur3_32(b'', 1) == 0x514E28B7 and murmur3_32(b'hello') == 0x248BFA47
assert murmur3_32(b'Hello, world!', 1234) == 0xFAF6CDB3


def cryptomatte_id_bits(name: str) -> int:
    """uint32_to_float32: the hash's bits with the exponent kept within 1..254."""
    h = murmur3_32(name.encode('utf-8'))
    exponent = min(max((h >> 23) & 255, 1), 254)
    return (h & 0x807FFFFF) | (exponent << 23)


def float_bits(value) -> int:
    return struct.unpack('<I', struct.pack('<f', float(value)))[0]


def level(t: float) -> int:  # round(255 t), t within [0, 1]
    return int(math.floor(255 * min(max(t, 0.0), 1.0) + 0.5))


def depth_level(z: float, near: float, far: float) -> int:  # 0: nothing hit; near 255, far 1
    if not math.isfinite(z):
        return 0
    return 1 + int(math.floor((254 * (far - z) / (far - near) if far > near else 254) + 0.5))


frames = []
for path in sys.argv[1:]:
    image = oiio.ImageBuf(path)
    spec = image.spec()
    pixels = image.get_pixels(oiio.FLOAT).reshape(spec.height * spec.width, spec.nchannels)
    channel = lambda name: pixels[:, spec.channelindex(name)]
    manifest_key = format(murmur3_32(b'CryptoObject'), '08x')[:7]
    manifest = json.loads(spec.getattribute(f'cryptomatte/{manifest_key}/manifest'))
    ranks = []  # (ID, coverage) channel pairs, CryptoObject00.R/G, .B/A, 01.R/G, ...
    for group in range(3):
        for id_channel, coverage_channel in (('R', 'G'), ('B', 'A')):
            ranks.append((channel(f'CryptoObject{group:02}.{id_channel}'),
                          channel(f'CryptoObject{group:02}.{coverage_channel}')))
    coverage = {}
    for name, hex_id in manifest.items():
        bits = cryptomatte_id_bits(name)
        assert format(bits, '08x') == hex_id, f'{path}: the manifest\'s ID of {name} is not the specification\'s'
        coverage[name] = [sum(float(c[p]) for i, c in ranks if float_bits(i[p]) == bits) for p in range(len(pixels))]
    frames.append({'path': path, 'width': spec.width, 'height': spec.height, 'z': [float(v) for v in channel('Z')],
                   'motion': [math.hypot(float(x), float(y)) for x, y in zip(channel('motion.X'), channel('motion.Y'))],
                   'normal': [[level(0.5 + 0.5 * float(v)) for v in channel(f'N.{axis}')] for axis in 'XYZ'],
                   'coverage': coverage})

finite = lambda values: [v for v in values if math.isfinite(v)]
near = min(min(finite(f['z'])) for f in frames)
far = max(max(finite(f['z'])) for f in frames)
fastest = max(max(f['motion']) for f in frames)
out = {'width': frames[0]['width'], 'height': frames[0]['height'], 'near': near, 'far': far, 'frames': []}
for f in frames:
    own_near, own_far = min(finite(f['z'])), max(finite(f['z']))
    out['frames'].append({
        'depth_range': [own_near, own_far],
        'depth': [depth_level(z, near, far) for z in f['z']],
        'depth_per_frame': [depth_level(z, own_near, own_far) for z in f['z']],
        'motion': [level(m / fastest) if fastest > 0 else 0 for m in f['motion']],
        'normal': f['normal'],
        'matte': {name: [level(c) for c in values] for name, values in f['coverage'].items()},
        # A pixel each object covers wholly (rank 0, coverage 1): where the test points.
        'inside': {name: next((p for p, c in enumerate(values) if c >= 1.0), None)
                   for name, values in f['coverage'].items()},
    })
json.dump(out, sys.stdout)
