#!/usr/bin/env python3
"""`pace serve` end to end over real HTTP (urllib, no browser): a port in use is refused, a
/frames/ path that names no frame is a 404, and the timing editor's routes — GET and PUT
/api/timing/NAME and /api/named-timing/NAME with their ETag, If-Match (409), 400s that leave the
file byte for byte, the Content-Type / Host / Origin guard, editing off on a non-loopback --host,
a burst of 20 PUTs read back by a poller that never sees a partial file, and an edit checked with
`pace speed` on the saved file. Usage: serve_cli_test.py PACE SOURCE_DIR"""
import http.client
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import threading
import time
import urllib.parse

pace, source = sys.argv[1], sys.argv[2]
work = tempfile.mkdtemp(prefix="pace-serve-cli-")
passed = failed = 0
servers = []


def check(name, condition, detail=""):
    global passed, failed
    if condition:
        passed += 1
        print(f"ok   {name}")
    else:
        failed += 1
        print(f"FAIL {name}{': ' + str(detail) if detail else ''}")


def start(scene, *extra):
    """A pace serve on --port 0 (unless extra names one); its process, port and stderr file."""
    err = open(os.path.join(work, f"serve{len(servers)}.err"), "w+")
    args = [pace, "serve", scene, "--frames", "1-6"] + list(extra)
    if "--port" not in extra:
        args += ["--port", "0"]
    process = subprocess.Popen(args, stdout=subprocess.PIPE, stderr=err, text=True)
    servers.append(process)
    line = process.stdout.readline()
    match = re.search(r"http://[^:]+:(\d+)/", line)
    return process, int(match.group(1)) if match else None, err


def request(port, method, path, body=None, headers=None, host=None):
    connection = http.client.HTTPConnection("127.0.0.1", port, timeout=30)
    all_headers = {"Host": host or f"127.0.0.1:{port}"}
    if body is not None:
        all_headers["Content-Type"] = "application/json"
    all_headers.update(headers or {})
    connection.request(method, path, body=body, headers=all_headers)
    response = connection.getresponse()
    data = response.read()
    connection.close()
    return response.status, dict(response.getheaders()), data


def read(path):
    with open(path, "rb") as f:
        return f.read()


try:
    scene = os.path.join(work, "scene.json")
    shutil.copy(os.path.join(source, "tests/js/scenes/review_ball.json"), scene)
    server, port, server_err = start(scene)
    check("pace serve prints its URL", port is not None)

    # ---- a port in use ----
    second = subprocess.run([pace, "serve", scene, "--port", str(port)], capture_output=True, text=True, timeout=60)
    lines = second.stderr.strip().splitlines()
    check("a second pace serve on a port in use exits 1", second.returncode == 1, second.returncode)
    check("  ... with one line naming the port", len(lines) == 1 and str(port) in lines[0], second.stderr)
    check("  ... and every page load still reaches the first server",
          all(request(port, "GET", "/")[0] == 200 for _ in range(10)))

    # ---- /frames/ paths that name no frame ----
    for path in ["/frames/x", "/frames/999/frame.0001.png", "/frames/1/", "/frames/1/frame.x.png", "/frames/strobe-x.png"]:
        status, _, data = request(port, "GET", path)
        check(f"GET {path} is 404", status == 404, f"{status}, {len(data)} bytes")

    # ---- GET /api/timing ----
    status, headers, data = request(port, "GET", "/api/timing/ball")
    body = json.loads(data)
    check("GET /api/timing/ball: 200 with the object, its timing, length, frames and fraction",
          status == 200 and body["object"] == "ball" and body["timing"] == {"type": "parametric"} and
          len(body["frames"]) == 24 and len(body["fraction"]) == 24, data[:200])
    speed = json.loads(subprocess.run([pace, "speed", scene, "--json"], capture_output=True, text=True).stdout)
    ball = speed["objects"][0]
    check("  ... the fraction is s / length as pace speed measures it",
          all(abs(f - s["s"] / ball["length"]) < 1e-9 for f, s in zip(body["fraction"], ball["frames"])))
    etag = headers.get("ETag", "")
    check("  ... with an ETag", re.fullmatch(r'"[0-9a-f]{16}"', etag) is not None, etag)
    status, _, _ = request(port, "GET", "/api/timing/" + urllib.parse.quote("no/such#ball", safe=""))
    check("GET of an unknown (percent-encoded) name is 404", status == 404, status)

    # ---- bad PUTs: the file stays byte for byte ----
    original = read(scene)
    bad = [
        ('{"type": "distance-time", "knots": [[1, 0], [12, 0.7], [24, 0.5]]}', {}, 400, "/objects/1/position/timing"),
        ('{"type": "distance-time", "knots": [[1, 0], [12, 2], [24, 1]]}', {}, 400, "/objects/1/position/timing"),
        ('{"type": "sideways"}', {}, 400, "/objects/1/position/timing/type"),
        ('{"type": ', {}, 400, "invalid JSON"),
        ('{"type": "constant-speed"}', {"Content-Type": "text/plain"}, 415, "Content-Type"),
        ('{"type": "constant-speed"}', {"Origin": "http://evil.example"}, 403, "Origin"),
        ('{"type": "constant-speed"}', {"If-Match": '"0123456789abcdef"'}, 409, "changed"),
    ]
    for text, extra, expected, words in bad:
        status, _, data = request(port, "PUT", "/api/timing/ball", text, extra)
        error = json.loads(data).get("error", "") if data else ""
        check(f"PUT {text[:40]!r} {extra or ''}: {expected}, naming {words!r}, the file unchanged",
              status == expected and words in error and "\n" not in error and read(scene) == original,
              f"{status} {error}")
    status, _, _ = request(port, "PUT", "/api/timing/ball", '{"type": "constant-speed"}', host="evil.example:80")
    check("PUT with another Host (DNS rebinding) is 403, the file unchanged", status == 403 and read(scene) == original)
    status, _, _ = request(port, "PUT", "/api/timing/nobody", "null")
    check("PUT to an unknown object is 404, the file unchanged", status == 404 and read(scene) == original, status)

    # ---- a good PUT, then pace speed on the saved file ----
    knots = {"type": "distance-time", "knots": [[1, 0], [12, 0.25], [24, 1]]}
    status, headers, data = request(port, "PUT", "/api/timing/ball", json.dumps(knots), {"If-Match": etag})
    check("PUT with the file's ETag: 200 {\"ok\": true}", status == 200 and json.loads(data) == {"ok": True}, data)
    saved = json.loads(read(scene))
    expected = json.loads(original)
    expected["objects"][1]["position"]["timing"] = knots
    check("  ... the file differs only in that timing, as parsed JSON", saved == expected)
    check("  ... its keys in their original order", list(saved) == list(json.loads(original)) and
          list(saved["objects"][1]) == list(json.loads(original)["objects"][1]))
    speed = json.loads(subprocess.run([pace, "speed", scene, "--json"], capture_output=True, text=True).stdout)
    s = speed["objects"][0]
    check("  ... pace speed on the saved file has the knot at frame 12: s / L = 0.25",
          abs(s["frames"][11]["s"] / s["length"] - 0.25) < 1e-9, s["frames"][11])
    deadline = time.time() + 30
    while time.time() < deadline and "rendering again" not in open(server_err.name).read() and \
            open(server_err.name).read().count("6 frames at") < 4:
        time.sleep(0.1)
    log = open(server_err.name).read()
    check("  ... rendered again at once, and the watcher skipped the event of its own write",
          log.count("6 frames at") >= 4 and "changed: rendering again" not in log, log[-400:])

    # ---- null removes the key; an edit in an editor is still picked up ----
    status, _, _ = request(port, "PUT", "/api/timing/ball", "null")
    without = json.loads(read(scene))
    check("PUT null removes the timing key (the default)", status == 200 and "timing" not in without["objects"][1]["position"])
    with open(scene, "w") as f:
        f.write(original.decode())
    deadline = time.time() + 10
    while time.time() < deadline and "changed: rendering again" not in open(server_err.name).read():
        time.sleep(0.1)
    check("an edit made in an editor still renders again", "changed: rendering again" in open(server_err.name).read())

    # ---- a burst of 20 PUTs, a reader polling the file ----
    partial = []
    stop = threading.Event()

    def poll():
        while not stop.is_set():
            try:
                json.loads(read(scene))
            except (ValueError, FileNotFoundError) as e:
                partial.append(str(e))

    reader = threading.Thread(target=poll)
    reader.start()
    last = None
    start_time = time.time()
    for k in range(20):
        last = {"type": "distance-time", "knots": [[1, 0], [12, 0.3 + 0.01 * k], [24, 1]]}
        request(port, "PUT", "/api/timing/ball", json.dumps(last))
    burst = time.time() - start_time
    stop.set()
    reader.join()
    check(f"20 PUTs ({burst:.2f} s): the file holds the last", json.loads(read(scene))["objects"][1]["position"]["timing"] == last)
    check("  ... and the reader never saw a partial file", not partial, partial[:3])
    deadline = time.time() + 60
    while time.time() < deadline and b'"status":"ready"' not in request(port, "GET", "/")[2]:
        time.sleep(0.1)
    server.terminate()
    server.wait(timeout=30)
    log = open(server_err.name).read()
    check("  ... renders of superseded edits were cancelled (fewer full passes than edits)",
          log.count("6 frames at 96x64") < 20, log.count("6 frames at 96x64"))

    # ---- editing is off on a non-loopback --host unless --allow-edits ----
    open_server, open_port, _ = start(scene, "--host", "0.0.0.0")
    status, _, _ = request(open_port, "PUT", "/api/timing/ball", "null", host=f"0.0.0.0:{open_port}")
    check("with --host 0.0.0.0, a PUT is 403", status == 403, status)
    open_server.terminate()
    open_server.wait(timeout=30)
    allowed, allowed_port, _ = start(scene, "--host", "0.0.0.0", "--allow-edits")
    status, _, _ = request(allowed_port, "PUT", "/api/timing/ball", "null", host=f"0.0.0.0:{allowed_port}")
    check("  ... and with --allow-edits it is 200", status == 200, status)
    allowed.terminate()
    allowed.wait(timeout=30)
    # ---- POST /api/retime for a served glTF asset, checked with pace speed on the output ----
    assets = os.path.join(work, "assets")
    os.mkdir(assets)
    asset = os.path.join(assets, "retime.glb")
    shutil.copy(os.path.join(source, "tests/gltf/assets/retime.glb"), asset)
    asset_bytes = read(asset)
    glb_server, glb_port, _ = start(asset)
    request_body = {"node": "slider", "timing": {"type": "constant-speed"}, "output": "even.glb"}
    status, _, data = request(glb_port, "POST", "/api/retime", json.dumps(request_body))
    answer = json.loads(data)
    check("POST /api/retime writes the retimed copy beside the asset: 200 with before and after cv",
          status == 200 and answer.get("ok") and answer["before"]["cv"] > 0.5 and answer["after"]["cv"] < 1e-6, data)
    even = os.path.join(assets, "even.glb")
    uniform = subprocess.run([pace, "speed", even, "--object", "slider", "--check-uniform", "1e-4"], capture_output=True)
    check("  ... pace speed on the output: uniform (cv <= 1e-4)", uniform.returncode == 0, uniform.stderr)
    check("  ... and the asset itself is untouched", read(asset) == asset_bytes)
    written = read(even)
    status, _, data = request(glb_port, "POST", "/api/retime", json.dumps(request_body))
    check("an existing output without \"overwrite\": 409, the file kept", status == 409 and read(even) == written, data)
    eased = dict(request_body, overwrite=True, timing={"type": "ease-in-out", "ease": "sine"})
    status, _, data = request(glb_port, "POST", "/api/retime", json.dumps(eased))
    check("  ... with \"overwrite\": true it is replaced", status == 200 and read(even) != written, data)
    for output in ["../even.glb", "/tmp/even.glb", "retime.glb", "sub/even.glb"]:
        status, _, data = request(glb_port, "POST", "/api/retime", json.dumps(dict(request_body, output=output)))
        error = json.loads(data).get("error", "")
        check(f"output {output!r} is refused (400, naming /output)", status == 400 and "/output" in error, data)
    check("  ... and the asset is still untouched", read(asset) == asset_bytes)
    status, _, data = request(glb_port, "POST", "/api/retime", json.dumps(dict(request_body, node="nobody", output="x.glb")))
    check("an unknown node: 400", status == 400, data)
    # Timings pace retime refuses are refused here too, by their pointer, with nothing written.
    for timing, pointer in [({"type": "ease-in-out", "ease": "sin"}, "/timing/ease"),
                            ({"type": "constant_speed"}, "/timing/type"),
                            ({"type": "ease-in-out", "ease": "constant-acceleration", "ease_in": 0.7, "ease_out": 0.5},
                             "/timing/ease_in"),
                            ({"type": "distance-time"}, "/timing/type distance-time"),
                            ({"type": "distance-time", "knots": [[0, 0], "x"]}, "/timing/knots/1")]:
        body = dict(request_body, output="bad.glb", timing=timing)
        status, _, data = request(glb_port, "POST", "/api/retime", json.dumps(body))
        error = json.loads(data).get("error", "")
        check(f"timing {json.dumps(timing)}: 400 naming {pointer}, nothing written",
              status == 400 and error.startswith(f"request body: {pointer}") and
              not os.path.exists(os.path.join(assets, "bad.glb")), data)
    status, _, _ = request(glb_port, "POST", "/api/retime", json.dumps(request_body), {"Content-Type": "text/plain"})
    check("POST /api/retime as text/plain: 415", status == 415, status)
    glb_server.terminate()
    glb_server.wait(timeout=30)
except Exception as error:  # noqa: BLE001 - any failure is a failed check, with its reason
    check("the test ran to its end", False, repr(error))
finally:
    for process in servers:
        if process.poll() is None:
            process.kill()
    shutil.rmtree(work, ignore_errors=True)
print(f"{passed} passed, {failed} failed")
sys.exit(0 if failed == 0 else 1)
