#!/usr/bin/env python3
"""The timing editor's latency in `pace serve` (issue 22): scenes/preview.json at 640x360, 10 edits
of ball_parametric's timing by PUT /api/timing, each waited out before the next. Per edit, from
sending the PUT: to the "scene" event whose data shows the edited file (its source_etag is the
PUT's ETag: the speed graph and table are the new ones), and to the "state" event where every one
of the 48 frames is a quarter-size one of that edit. Prints each figure, the medians and their
ratio to the targets (<= 100 ms, <= 1.5 s): a ratio <= 1 meets it.
Usage: python3 bench/serve_edit_benchmark.py [PACE] [SOURCE_DIR]"""
import http.client
import json
import os
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import threading
import time

pace = sys.argv[1] if len(sys.argv) > 1 else "build/tools/pace"
source = sys.argv[2] if len(sys.argv) > 2 else os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
graph_target_s, quarter_target_s, edits = 0.100, 1.5, 10

work = tempfile.mkdtemp(prefix="pace-serve-bench-")
scene = os.path.join(work, "preview.json")
shutil.copy(os.path.join(source, "scenes/preview.json"), scene)
server = subprocess.Popen([pace, "serve", scene, "--port", "0", "--width", "640", "--height", "360"],
                          stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
port = int(re.search(r":(\d+)/", server.stdout.readline()).group(1))

events = []  # (arrival time, name, data)
arrived = threading.Condition()


def follow():
    connection = http.client.HTTPConnection("127.0.0.1", port)
    connection.request("GET", "/events")
    response = connection.getresponse()
    name, data = None, []
    for raw in response:
        line = raw.decode().rstrip("\n")
        if line.startswith("event: "):
            name = line[7:]
        elif line.startswith("data: "):
            data.append(line[6:])
        elif line == "" and name:
            with arrived:
                events.append((time.perf_counter(), name, json.loads("".join(data))))
                arrived.notify_all()
            name, data = None, []


threading.Thread(target=follow, daemon=True).start()


def wait_for(predicate, since, timeout=120):
    """The arrival time of the first event after index `since` for which predicate holds."""
    deadline = time.perf_counter() + timeout
    with arrived:
        while True:
            for when, name, data in events[since:]:
                if predicate(name, data):
                    return when
            left = deadline - time.perf_counter()
            if left <= 0:
                raise TimeoutError("no such event")
            arrived.wait(left)


def put(timing):
    connection = http.client.HTTPConnection("127.0.0.1", port)
    connection.request("PUT", "/api/timing/ball_parametric", body=json.dumps(timing),
                       headers={"Content-Type": "application/json", "Host": f"127.0.0.1:{port}"})
    response = connection.getresponse()
    response.read()
    return response.status, response.getheader("ETag")


try:
    wait_for(lambda name, data: name == "state" and data.get("status") == "ready", 0)
    graph, quarter = [], []
    for k in range(edits):
        timing = {"type": "distance-time", "knots": [[1, 0], [20 + k, 0.3 + 0.02 * k], [48, 1]]}
        since = len(events)
        sent = time.perf_counter()
        status, etag = put(timing)
        assert status == 200, status
        shown = wait_for(lambda name, data: name == "scene" and data.get("source_etag") == etag, since)
        scene_at = next(i for i, (when, name, data) in enumerate(events) if i >= since and name == "scene"
                        and data.get("source_etag") == etag)
        # Quarter-size frames are those of the first pass after that scene: every frame has an image
        # once its status says 48/48 (quarter size).
        done = wait_for(lambda name, data: name == "state" and data.get("status", "").startswith("rendering 48/48 (quarter"),
                        scene_at)
        wait_for(lambda name, data: name == "state" and data.get("status") == "ready", scene_at)
        graph.append(shown - sent)
        quarter.append(done - sent)
        print(f"edit {k + 1:2}: speed graph {1000 * graph[-1]:6.1f} ms, 48 quarter-size frames {quarter[-1]:.3f} s")
    g, q = statistics.median(graph), statistics.median(quarter)
    print(f"median of {edits}: PUT -> updated speed graph {1000 * g:.1f} ms (target <= {1000 * graph_target_s:.0f} ms, "
          f"ratio {g / graph_target_s:.2f})")
    print(f"median of {edits}: PUT -> all 48 frames at quarter size {q:.3f} s (target <= {quarter_target_s} s, "
          f"ratio {q / quarter_target_s:.2f})")
finally:
    server.terminate()
    server.wait(timeout=30)
    shutil.rmtree(work, ignore_errors=True)
