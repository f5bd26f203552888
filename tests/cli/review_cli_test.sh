#!/usr/bin/env bash
# `pace review` end to end, without a browser (review_page_test.mjs drives one): the folder it
# writes, a page with nothing to fetch, the data inline (what `pace speed --json` prints), frames
# taken --from EXR through the view transform (checked against oiiotool's sRGB), --from PNG copied
# as they are, golden EXR frames, and bad input (exit 2, one line, nothing written).
# Usage: review_cli_test.sh PACE SOURCE_DIR
set -euo pipefail
pace=$1
source_dir=$2
scene=$source_dir/tests/js/scenes/review_ball.json
source "$(dirname "$0")/cli_test_lib.sh"

# The JSON inline in a page, pretty-printed by Python's own parser.
page_data() { python3 - "$1" <<'PY'
import json, re, sys
html = open(sys.argv[1], encoding="utf-8").read()
match = re.search(r'<script type="application/json" id="review-data">(.*?)</script>', html, re.S)
print(json.dumps(json.loads(match.group(1)), indent=1))
PY
}

check "review --help lists --golden and --from" bash -c "'$pace' review --help | grep -q -- '--golden' && '$pace' review --help | grep -q -- '--from'"

"$pace" review "$scene" --frames 1-12 -o "$work/review" --quiet > "$work/stdout"
check "it prints one line: the page's file:// URL" test "$(cat "$work/stdout")" = "file://$work/review/index.html"
check "DIR holds index.html, 12 frames shown and rendered, and the strobe image" bash -c "test -f '$work/review/index.html' && test -f '$work/review/strobe.png' && test \$(ls '$work/review/frames' | grep -c '^frame\.') -eq 12 && test \$(ls '$work/review/frames' | grep -c '^render\.') -eq 12"
# (a data: URL, the inline icon, is part of the page: nothing is fetched for it)
check "the page loads no script, style or anything else from elsewhere" bash -c "! grep -Piq '<(script|link|img|iframe)[^>]*(src|href)=[\"\x27]?+(?!data:)' '$work/review/index.html'"
check "  ... and names no http(s) URL but the SVG namespace" bash -c "test \$(grep -Eo 'https?://[^\"'\'' ]*' '$work/review/index.html' | grep -vc '^http://www.w3.org/2000/svg$') -eq 0"
check "the page has the required elements" bash -c "grep -q '<input type=\"range\" id=\"scrub\"' '$work/review/index.html' && grep -q 'id=\"frame\"' '$work/review/index.html' && grep -q 'id=\"viewer\"' '$work/review/index.html' && grep -q '<svg id=\"speed-graph\"' '$work/review/index.html' && grep -q 'id=\"status\"' '$work/review/index.html'"
page_data "$work/review/index.html" > "$work/data.json"
"$pace" speed "$scene" --frames 1-12 --json > "$work/speed.json"
check "the inline data is the frames and what \`pace speed --json\` prints" python3 - "$work/data.json" "$work/speed.json" <<'PY'
import json, sys
data, speed = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))
assert [f["frame"] for f in data["frames"]] == list(range(1, 13)), data["frames"]
assert data["frames"][0]["image"] == "frames/frame.0001.png"
assert data["fps_text"] == "24" and data["width"] == 96 and data["height"] == 64
ours = data["speed"]["objects"]
assert [o["name"] for o in ours] == [o["name"] for o in speed["objects"]] == ["ball"]
for key in ("length", "frames", "summary", "timing"):
    assert ours[0][key] == speed["objects"][0][key], key
assert ours[0]["color"] == "#f39559", ours[0]["color"]  # sRGB of the ball's (0.9, 0.3, 0.1)
PY

# Without a scene: the default preview (what scripts/preview.sh reviews), from the source tree.
(cd "$source_dir" && "$pace" review --width 64 --height 36 --frames 1-2 -o "$work/preview" --quiet) > "$work/stdout"
check "no scene: the default preview's page, one file:// line" test "$(cat "$work/stdout")" = "file://$work/preview/index.html"
check "  ... titled scenes/preview.json" grep -q '"title":"scenes/preview.json"' "$work/preview/index.html"
check "scripts/preview.sh ends with that review" bash -c "tail -n 1 '$source_dir/scripts/preview.sh' | grep -q 'build/tools/pace review scenes/preview.json -o out/preview'"

# --from EXR: the page shows them through linear → clamp → sRGB, as oiiotool converts them.
sed 's/"fps": 24,/"fps": 29.97002997002997,/' "$scene" > "$work/ntsc.json"
"$pace" render "$work/ntsc.json" --frames 1-4 -o "$work/exr/ball.####.exr" --quiet
"$pace" review --from "$work/exr/ball.####.exr" -o "$work/from_exr" --quiet > /dev/null
# The frame as seen: RGB (which holds the background where nothing covers a pixel), opaque.
as_seen() { oiiotool "$1" --ch R,G,B,A=1.0 --colorconvert linear sRGB -d uint8 -o "$2"; }
as_seen "$work/exr/ball.0003.exr" "$work/exr_ref.png"
check "--from EXR: frames shown as oiiotool's sRGB conversion" idiff -fail 0.0021 "$work/from_exr/frames/frame.0003.png" "$work/exr_ref.png"
page_data "$work/from_exr/index.html" > "$work/from_exr.json"
check "  ... at the rate the frames record, 30000/1001" grep -q '"fps_text": "30000/1001"' "$work/from_exr.json"
check "  ... and without a scene, no speed graph, saying why" grep -q '"speed_note": "no scene given with --from: no speed graph"' "$work/from_exr.json"
check "  ... and, the frames having no passes, no pass picker" grep -q '"passes": null' "$work/from_exr.json"
"$pace" render "$scene" --frames 4 -o "$work/exr24/ball.####.exr" --quiet
as_seen "$work/exr24/ball.0004.exr" "$work/png_ref.png"
"$pace" review "$scene" --from "$work/review/frames/render.####.png" --frames 2-5 -o "$work/from_png" --quiet > /dev/null
check "--from PNG (straight alpha): shown as seen, over the background, opaque" idiff -fail 0.004 -failpercent 0.2 "$work/from_png/frames/frame.0004.png" "$work/png_ref.png"
check "  ... with a scene, its speed graph at those frames" bash -c "page_data() { python3 -c 'import json,re,sys; h=open(sys.argv[1]).read(); print(json.loads(re.search(r\"id=.review-data.>(.*?)</script>\", h, re.S).group(1))[\"speed\"][\"objects\"][0][\"frames\"][0][\"frame\"])' \"\$1\"; }; test \"\$(page_data '$work/from_png/index.html')\" = 2"

# Golden EXR frames: the review renders EXR too and compares like with like.
"$pace" review "$scene" --frames 1-3 -o "$work/golden_exr" --golden "$work/exr/ball.####.exr" --quiet > /dev/null 2> "$work/stderr"
check "golden EXR: frames of the same scene at another fps still pass" grep -q "0 of 3 frames fail" "$work/stderr"
check "  ... shown through the view transform" idiff -fail 0.0021 "$work/golden_exr/frames/golden.0003.png" "$work/exr_ref.png"

# Bad input: exit 2, one line, no file written.
bad() {  # bad NAME EXPECTED_TEXT ARGS...
  local name=$1 expected=$2
  shift 2
  rm -rf "$work/bad"
  check "$name: exit 2" test "$(exit_code "$pace" review "$@" -o "$work/bad" --quiet)" -eq 2
  check "  ... one line naming it" bash -c "test \$(wc -l < '$work/stderr') -eq 1 && grep -qF -- '$expected' '$work/stderr'"
  check "  ... and no file written" bash -c "test -z \"\$(find '$work/bad' -type f 2>/dev/null)\""
}
bad "a missing scene" "missing.json" "$work/missing.json"
printf '{"fps": 24,,}' > "$work/broken.json"
bad "a broken scene" "broken.json:1:12: invalid JSON" "$work/broken.json"
bad "--golden without frames" "no golden frame for frames 1 to 24" "$scene" --golden "$work/none.####.png"
bad "--golden without a placeholder" "--golden $work/g.png" "$scene" --golden "$work/g.png"
bad "--from without frames" "--from: $work/none.####.png: no frames found" --from "$work/none.####.png"
bad "--from EXR against golden PNG" "compare EXR frames with EXR" --from "$work/exr/ball.####.exr" --golden "$work/review/frames/frame.####.png"
# The pass picker: passes are EXR channels, and every frame must have the first's.
bad "--aov against golden PNG" "passes are rendered as EXR" "$scene" --aov depth --golden "$work/review/frames/frame.####.png"
bad "--aov with --from" "--from shows the passes its EXR frames have" --from "$work/exr/ball.####.exr" --aov depth
"$pace" render "$scene" --frames 1 --aov depth,cryptomatte -o "$work/mixed/ball.####.exr" --quiet
"$pace" render "$scene" --frames 2 --aov depth -o "$work/mixed/ball.####.exr" --quiet
bad "--from frames with different passes" "ball.0002.exr: has depth (Z), but frame 1 has depth (Z), CryptoObject with 6 ranks: every frame of the review needs the same passes" --from "$work/mixed/ball.####.exr"
"$pace" render "$scene" --frames 1-2 --aov depth -o "$work/truncated/ball.####.exr" --quiet
head -c $(($(stat -c %s "$work/truncated/ball.0002.exr") / 2)) "$work/truncated/ball.0002.exr" > "$work/truncated/cut.exr" && mv "$work/truncated/cut.exr" "$work/truncated/ball.0002.exr"
bad "--from a truncated EXR with passes" "truncated/ball.0002.exr" --from "$work/truncated/ball.####.exr"
bad "--onion 99" "--onion" "$scene" --onion 99
bad "--strobe-every 0" "pace review: --strobe-every: Value 0 not in range 1 to 2147483647" "$scene" --strobe-every 0
bad "--width 0" "image width 0" "$scene" --width 0

finish
