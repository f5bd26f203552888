#!/usr/bin/env bash
# `pace movie` end to end, checked by ffmpeg's own tools rather than by pace: ffprobe reads the
# codec, pixel format, padded size, colour tags, frame count and the exact rational rate; ffmpeg
# decodes every frame, and this script's own PSNR (Python, on ffmpeg's decoding of the movie and of
# oiiotool's sRGB conversion of the same frames rendered to EXR) finds each decoded frame matching
# its own frame at ≥ 40 dB and no other frame better — so frames are in order, none dropped. Usage: movie_cli_test.sh PACE SOURCE_DIR
set -euo pipefail
pace=$1
source_dir=$2
source "$(dirname "$0")/cli_test_lib.sh"

probe() {  # probe FILE ENTRY: one stream entry of the video stream, counting frames
  ffprobe -v error -count_frames -select_streams v:0 -show_entries "stream=$2" -of default=nw=1:nk=1 "$1"
}

# Every frame of a movie and of a PNG sequence as raw 8-bit RGB, decoded by ffmpeg; the movie's
# BT.709 limited-range Y'CbCr (as its tags say) to full-range RGB, chroma interpolated.
decode_movie() {  # decode_movie MOVIE WIDTH HEIGHT OUT
  ffmpeg -v error -i "$1" -vf "scale=in_color_matrix=bt709:in_range=tv:out_range=pc:flags=bicubic+accurate_rnd+full_chroma_int,crop=$2:$3:0:0,format=rgb24" \
    -f rawvideo -y "$4"
}
decode_pngs() {  # decode_pngs PRINTF_PATTERN OUT
  ffmpeg -v error -start_number 1 -i "$1" -f rawvideo -pix_fmt rgb24 -y "$2"
}
# Frame i of the movie against its own reference frame and its neighbours: passes when its own
# is ≥ 40 dB and the best, so no frame is out of place, missing or repeated.
psnr_in_order() {  # psnr_in_order MOVIE_RGB FRAMES_RGB WIDTH HEIGHT COUNT
  python3 - "$@" <<'PY'
import math, sys
movie, frames = open(sys.argv[1], "rb").read(), open(sys.argv[2], "rb").read()
size = int(sys.argv[3]) * int(sys.argv[4]) * 3
count = int(sys.argv[5])
def psnr(a, b):
    mse = sum((x - y) ** 2 for x, y in zip(a, b)) / len(a)
    return math.inf if mse == 0 else 10 * math.log10(255 ** 2 / mse)
if len(movie) != count * size or len(frames) != count * size:
    sys.exit(f"expected {count} frames of {size} bytes: movie has {len(movie) / size}, references {len(frames) / size}")
ok = True
for i in range(count):
    decoded = movie[i * size:(i + 1) * size]
    scores = {j: psnr(decoded, frames[j * size:(j + 1) * size]) for j in (i - 1, i, i + 1) if 0 <= j < count}
    print(f"  frame {i + 1}: {scores[i]:.1f} dB ({', '.join(f'{s:.1f} dB' for j, s in scores.items() if j != i)} beside)")
    ok = ok and scores[i] >= 40 and scores[i] == max(scores.values())
sys.exit(0 if ok else 1)
PY
}

# 320x180 frames of the preview, its own rate (24); then the same at 30000/1001 in the scene.
"$pace" render "$source_dir/scenes/preview.json" --frames 1-6 --width 320 --height 180 -o "$work/png/f.####.png" --quiet
"$pace" movie "$work/png/f.####.png" -o "$work/preview.mp4" > "$work/out.txt"
check "movie says what it wrote" grep -q "preview.mp4: 6 frames at 24 fps" "$work/out.txt"
check "ffprobe: codec h264" test "$(probe "$work/preview.mp4" codec_name)" = h264
check "ffprobe: yuv420p" test "$(probe "$work/preview.mp4" pix_fmt)" = yuv420p
check "ffprobe: 6 frames" test "$(probe "$work/preview.mp4" nb_read_frames)" = 6
check "ffprobe: the frames' rate, 24/1" test "$(probe "$work/preview.mp4" r_frame_rate)" = 24/1
check "ffprobe: BT.709, limited range" test "$(probe "$work/preview.mp4" color_space,color_range | tr '\n' ' ')" = "tv bt709 "
# What the frames show: their RGB as seen (a PNG's straight colour over its background), opaque, as
# oiiotool converts the same frames rendered to EXR.
as_seen() { oiiotool "$1" --ch R,G,B,A=1.0 --colorconvert linear sRGB -d uint8 -o "$2"; }
"$pace" render "$source_dir/scenes/preview.json" --frames 1-6 --width 320 --height 180 -o "$work/png/f.####.exr" --quiet
for f in 1 2 3 4 5 6; do as_seen "$work/png/f.000$f.exr" "$work/png/ref.000$f.png"; done
decode_pngs "$work/png/ref.%04d.png" "$work/png.rgb"
decode_movie "$work/preview.mp4" 320 180 "$work/movie.rgb"
check "every decoded frame matches its PNG (as seen) at ≥ 40 dB, in order" psnr_in_order "$work/movie.rgb" "$work/png.rgb" 320 180 6

sed 's/"fps": 24,/"fps": 29.97002997002997,/' "$source_dir/scenes/preview.json" > "$work/ntsc.json"
"$pace" render "$work/ntsc.json" --frames 1-3 --width 64 --height 36 --samples 1 -o "$work/ntsc/f.####.png" --quiet
"$pace" movie "$work/ntsc/f.####.png" -o "$work/ntsc.mp4" > /dev/null
check "--fps defaults to the frames' FramesPerSecond: 30000/1001" test "$(probe "$work/ntsc.mp4" r_frame_rate)" = 30000/1001
"$pace" movie "$work/png/f.####.png" -o "$work/film.mp4" --fps 24000/1001 > /dev/null
check "--fps 24000/1001 stays rational" test "$(probe "$work/film.mp4" r_frame_rate)" = 24000/1001
check "  ... and so does the average rate" test "$(probe "$work/film.mp4" avg_frame_rate)" = 24000/1001
check "  ... 6 frames lasting 6 × 1001/24000 s" test "$(probe "$work/film.mp4" duration)" = 0.250250

# Odd sizes are padded to even ones.
"$pace" render "$source_dir/scenes/preview.json" --frames 1-3 --width 65 --height 37 --samples 1 -o "$work/odd/f.####.png" --quiet
"$pace" movie "$work/odd/f.####.png" -o "$work/odd.mp4" > /dev/null
check "65x37 frames are padded to 66x38" test "$(probe "$work/odd.mp4" width,height | tr '\n' x)" = 66x38x

# EXR frames go through the view transform PNG frames go through: compared with oiiotool's.
"$pace" render "$source_dir/scenes/preview.json" --frames 1-4 --width 320 --height 180 -o "$work/exr/f.####.exr" --quiet
"$pace" movie "$work/exr/f.####.exr" -o "$work/exr.mp4" > /dev/null
for f in 1 2 3 4; do as_seen "$work/exr/f.000$f.exr" "$work/exr/ref.000$f.png"; done
decode_pngs "$work/exr/ref.%04d.png" "$work/exr_ref.rgb"
decode_movie "$work/exr.mp4" 320 180 "$work/exr_movie.rgb"
check "EXR frames: decoded frames match oiiotool's sRGB at ≥ 40 dB, in order" psnr_in_order "$work/exr_movie.rgb" "$work/exr_ref.rgb" 320 180 4
check "EXR frames: their FramesPerSecond too" test "$(probe "$work/exr.mp4" r_frame_rate)" = 24/1

# Bad input: exit 2, one line, no movie.
bad() {  # bad NAME EXPECTED_TEXT ARGS...
  local name=$1 expected=$2
  shift 2
  check "$name: exit 2" test "$(exit_code "$pace" movie "$@")" -eq 2
  check "  ... one line naming it" bash -c "test \$(wc -l < '$work/stderr') -eq 1 && grep -qF -- '$expected' '$work/stderr'"
}
bad "no frames" "no frames found" "$work/none.####.png" -o "$work/bad.mp4"
bad "not .mp4" "expected an .mp4 file" "$work/png/f.####.png" -o "$work/bad.mov"
bad "--fps 0" 'frame rate "0"' "$work/png/f.####.png" -o "$work/bad.mp4" --fps 0
bad "--fps 24/0" 'frame rate "24/0"' "$work/png/f.####.png" -o "$work/bad.mp4" --fps 24/0
bad "--crf 60" "pace movie: --crf: Value 60 not in range 0 to 51" "$work/png/f.####.png" -o "$work/bad.mp4" --crf 60
bad "a missing listed frame" "f.0007.png: frame 7 does not exist" "$work/png/f.####.png" -o "$work/bad.mp4" --frames 1-9
cp "$work/png/f.0001.png" "$work/mixed.0001.png"
cp "$work/odd/f.0002.png" "$work/mixed.0002.png"
bad "frames of two sizes" "is 65x37, the sequence" "$work/mixed.####.png" -o "$work/bad.mp4"
check "no movie is left by bad input" bash -c "! ls '$work'/bad.* '$work'/.bad.* 2>/dev/null | grep -q ."

finish
