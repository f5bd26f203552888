#!/usr/bin/env python3
"""Intersection over union of coverage masks: the alpha channels of two PNGs, thresholded.

    iou.py A.png B.png [A2.png B2.png ...] [--min 0.97] [--threshold 0.5] [--min-area 1]

A pixel is covered when its alpha ≥ threshold (alpha in [0, 1]). Prints, per pair, the IoU,
|A ∩ B| / |A ∪ B|, with both areas in pixels. Exit codes: 0 every pair has IoU ≥ --min, 1 some pair
is below it (or a mask has fewer than --min-area covered pixels: two empty masks do not count as a
match), 2 a file is unreadable, not a PNG this reader handles, or the sizes differ.
Standard library only: an 8/16-bit, non-interlaced PNG reader (greyscale, RGB, palette, with alpha
or without: no alpha channel means fully covered).
"""
import argparse
import struct
import sys
import zlib


class PngError(Exception):
    pass


def _unfilter(raw, width, height, bpp, row_bytes):
    out = bytearray(height * row_bytes)
    prev = bytearray(row_bytes)
    at = 0
    for y in range(height):
        kind = raw[at]
        line = bytearray(raw[at + 1:at + 1 + row_bytes])
        at += 1 + row_bytes
        for i in range(row_bytes):
            left = line[i - bpp] if i >= bpp else 0
            up = prev[i]
            upper_left = prev[i - bpp] if i >= bpp else 0
            if kind == 1:
                line[i] = (line[i] + left) & 0xFF
            elif kind == 2:
                line[i] = (line[i] + up) & 0xFF
            elif kind == 3:
                line[i] = (line[i] + ((left + up) >> 1)) & 0xFF
            elif kind == 4:
                p = left + up - upper_left
                pa, pb, pc = abs(p - left), abs(p - up), abs(p - upper_left)
                line[i] = (line[i] + (left if pa <= pb and pa <= pc else up if pb <= pc else upper_left)) & 0xFF
            elif kind != 0:
                raise PngError(f"bad filter type {kind}")
        out[y * row_bytes:(y + 1) * row_bytes] = line
        prev = line
    return out


def read_alpha(path):
    """(width, height, [alpha in 0..1 per pixel, row by row]); see has_alpha for files without"""
    try:
        with open(path, "rb") as f:
            data = f.read()
    except OSError as error:
        raise PngError(str(error))
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise PngError("not a PNG file")
    at, idat, palette_alpha = 8, b"", None
    while at < len(data):
        length, kind = struct.unpack(">I4s", data[at:at + 8])
        body = data[at + 8:at + 8 + length]
        if kind == b"IHDR":
            width, height, depth, colour, _, _, interlace = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat += body
        elif kind == b"tRNS":
            palette_alpha = body
        elif kind == b"IEND":
            break
        at += 12 + length
    if interlace or depth not in (8, 16) or colour not in (0, 2, 3, 4, 6):
        raise PngError(f"unsupported PNG (bit depth {depth}, colour type {colour}, interlace {interlace})")
    channels = {0: 1, 2: 3, 3: 1, 4: 2, 6: 4}[colour]
    sample = depth // 8
    bpp = channels * sample
    pixels = _unfilter(zlib.decompress(idat), width, height, bpp, width * bpp)
    if colour in (4, 6):
        top = 255 if depth == 8 else 65535
        offset = (channels - 1) * sample
        fmt = "B" if depth == 8 else ">H"
        alpha = [struct.unpack_from(fmt, pixels, i * bpp + offset)[0] / top for i in range(width * height)]
    elif colour == 3 and palette_alpha is not None:
        alpha = [(palette_alpha[p] if p < len(palette_alpha) else 255) / 255 for p in pixels]
    else:
        alpha = [1.0] * (width * height)
        NO_ALPHA.add(path)
    return width, height, alpha


NO_ALPHA = set()  # files read without an alpha channel (everything counts as covered)


def iou(a, b, threshold):
    """(IoU, covered pixels of a, of b)"""
    ca = [v >= threshold for v in a]
    cb = [v >= threshold for v in b]
    inter = sum(x and y for x, y in zip(ca, cb))
    union = sum(x or y for x, y in zip(ca, cb))
    return (inter / union if union else 1.0), sum(ca), sum(cb)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("images", nargs="+", help="pairs: A.png B.png ...")
    parser.add_argument("--min", type=float, default=None, help="fail below this IoU")
    parser.add_argument("--threshold", type=float, default=0.5)
    parser.add_argument("--min-area", type=int, default=1, help="fail when a mask covers fewer pixels")
    args = parser.parse_args()
    if len(args.images) % 2:
        parser.error("images come in pairs")
    worst, failed = 1.0, False
    for a_path, b_path in zip(args.images[::2], args.images[1::2]):
        try:
            wa, ha, a = read_alpha(a_path)
            wb, hb, b = read_alpha(b_path)
        except PngError as error:
            print(f"iou: {a_path} / {b_path}: {error}", file=sys.stderr)
            return 2
        if (wa, ha) != (wb, hb):
            print(f"iou: {a_path} is {wa}x{ha}, {b_path} is {wb}x{hb}", file=sys.stderr)
            return 2
        value, area_a, area_b = iou(a, b, args.threshold)
        verdict = ""
        if args.min is not None and value < args.min:
            verdict, failed = f"  FAIL: below {args.min}", True
        if min(area_a, area_b) < args.min_area:
            verdict, failed = f"  FAIL: a mask covers fewer than {args.min_area} pixels", True
        worst = min(worst, value)
        for path in (a_path, b_path):
            if path in NO_ALPHA:
                verdict += f"  ({path} has no alpha channel: all of it counts as covered)"
        print(f"IoU {value:.4f}  {a_path} ({area_a} px) / {b_path} ({area_b} px){verdict}")
    if len(args.images) > 2:
        print(f"lowest IoU {worst:.4f} over {len(args.images) // 2} pairs")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
