// pace serve: the timing editor, a script of its own beside review.js (which it talks to through
// window.paceReview). #timing draws the selected object's s(t)/L against frame (a named timing's
// u(t)), #timing-speed its speed on the same frame axis. Knots are dragged (pointer events),
// added by a double-click on the curve, removed with Delete; presets, undo and redo send the
// object's whole timing to PUT api/timing/NAME (api/named-timing/NAME), with the ETag of the file
// they were made on. Under `pace review` (no server) the panel only shows the curve.
(function () {
  'use strict';

  const review = window.paceReview;
  const byId = (id) => document.getElementById(id);
  const svgNamespace = 'http://www.w3.org/2000/svg';
  const panel = byId('timing-panel');
  const curveSvg = byId('timing');
  const speedSvg = byId('timing-speed');
  const picker = byId('timing-object');
  // Drawing areas inside the viewBoxes (640×200 and 640×90), in SVG units.
  const area = { left: 48, right: 16, top: 10, bottom: 22, width: 640, height: 200 };
  const speedArea = { left: 48, right: 16, top: 6, bottom: 16, width: 640, height: 90 };
  const frameDigits = 2;  // knots' frames are kept to 1/100 frame
  const valueDigits = 4;  // and their fractions to 1e-4
  const minKnotGap = 0.05;  // frames between neighbouring knots while dragging
  // While dragging, the file is rewritten at most this often (ms); the last position always is.
  const dragSendInterval = 120;

  const presets = {
    'constant-speed': { type: 'constant-speed' },
    'ease-in-out': { type: 'ease-in-out', ease: 'sine' },
    'ease-in': { type: 'ease-in-out', ease: 'constant-acceleration', ease_in: 1, ease_out: 0 },
    'ease-out': { type: 'ease-in-out', ease: 'constant-acceleration', ease_in: 0, ease_out: 1 },
    parametric: { type: 'parametric' },
  };

  const editor = {
    live: false,
    target: null,  // {kind: 'object' | 'named', name}
    loaded: null,  // the GET answer for target
    etag: '',  // of the file the loaded answer (or our last edit) was made on
    value: null,  // the timing as the file holds it (null: the key is absent)
    knots: [],  // [{frame, value}] as shown, ascending
    dirty: false,  // knots moved since the last answer: draw them, not the server's curve
    selected: -1,
    undo: [],
    redo: [],
    queued: null,  // {value, entry}: the next edit to send
    sending: false,
    lastSent: 0,
    fetching: false,
    awaiting: '',  // the ETag of our own write, until the page's data shows it
    error: '',
    drag: null,  // {index, pointerId, before}
    timingNames: [],
    asset: false,  // pace serve of a glTF asset: an edit writes a retimed copy (POST api/retime)
    ownOutputs: new Set(),  // copies this page wrote: it may replace them
    result: '',  // what the last retime wrote
  };

  function svg(name, attributes, parent) {
    const element = document.createElementNS(svgNamespace, name);
    for (const [key, value] of Object.entries(attributes)) element.setAttribute(key, String(value));
    if (parent) parent.appendChild(element);
    return element;
  }

  const round = (value, digits) => Number(value.toFixed(digits));
  const routeOf = (target) =>
    `${target.kind === 'named' ? 'api/named-timing/' : 'api/timing/'}${encodeURIComponent(target.name)}`;

  // ---- the curve between knots, for drawing while they move: monotone cubic (Fritsch–Butland
  // slopes), the same family of curve the scene loader interpolates distance-time knots with ----

  function monotoneCurve(knots) {
    const n = knots.length;
    if (n === 1) return () => knots[0].value;
    const slopes = [];
    const secants = [];
    for (let i = 0; i + 1 < n; ++i) secants.push((knots[i + 1].value - knots[i].value) / (knots[i + 1].frame - knots[i].frame));
    for (let i = 0; i < n; ++i) {
      if (i === 0) slopes.push(secants[0]);
      else if (i === n - 1) slopes.push(secants[n - 2]);
      else {
        const a = secants[i - 1];
        const b = secants[i];
        const h0 = knots[i].frame - knots[i - 1].frame;
        const h1 = knots[i + 1].frame - knots[i].frame;
        slopes.push(a * b <= 0 ? 0 : (3 * (h0 + h1)) / ((2 * h1 + h0) / a + (h1 + 2 * h0) / b));
      }
    }
    return (t) => {
      if (t <= knots[0].frame) return knots[0].value;
      if (t >= knots[n - 1].frame) return knots[n - 1].value;
      let i = 0;
      while (knots[i + 1].frame < t) ++i;
      const h = knots[i + 1].frame - knots[i].frame;
      const s = (t - knots[i].frame) / h;
      const s2 = s * s;
      const s3 = s2 * s;
      return (2 * s3 - 3 * s2 + 1) * knots[i].value + (s3 - 2 * s2 + s) * h * slopes[i] +
        (-2 * s3 + 3 * s2) * knots[i + 1].value + (s3 - s2) * h * slopes[i + 1];
    };
  }

  // ---- geometry -----------------------------------------------------------------------------------

  function frameRange() {
    const frames = editor.loaded ? editor.loaded.frames : [];
    const first = frames.length ? frames[0] : 0;
    const last = frames.length ? frames[frames.length - 1] : 1;
    return { first, last: last > first ? last : first + 1 };
  }

  function valueRange() {
    if (!editor.target || editor.target.kind === 'object') return { low: 0, high: 1 };
    const values = (editor.loaded ? editor.loaded.u : []).concat(editor.knots.map((k) => k.value));
    let low = Math.min(...values);
    let high = Math.max(...values);
    if (!(high > low)) high = low + 1;
    const pad = (high - low) * 0.08;
    return { low: low - pad, high: high + pad };
  }

  const xOf = (frame, box = area) => {
    const r = frameRange();
    return box.left + ((frame - r.first) / (r.last - r.first)) * (box.width - box.left - box.right);
  };
  const frameOf = (x) => {
    const r = frameRange();
    return r.first + ((x - area.left) / (area.width - area.left - area.right)) * (r.last - r.first);
  };
  const yOf = (value) => {
    const r = valueRange();
    return area.height - area.bottom - ((value - r.low) / (r.high - r.low)) * (area.height - area.bottom - area.top);
  };
  const valueOf = (y) => {
    const r = valueRange();
    return r.low + ((area.height - area.bottom - y) / (area.height - area.bottom - area.top)) * (r.high - r.low);
  };

  function pointerAt(event) {
    const point = curveSvg.createSVGPoint();
    point.x = event.clientX;
    point.y = event.clientY;
    return point.matrixTransform(curveSvg.getScreenCTM().inverse());
  }

  // ---- drawing ----------------------------------------------------------------------------------

  // The curve's value at every listed frame: the server's while nothing moved, else the knots'.
  function shownValues() {
    const loaded = editor.loaded;
    const frames = loaded.frames;
    if (!editor.dirty) return frames.map((f, i) => ({ frame: f, value: (loaded.fraction || loaded.u)[i] }));
    const curve = monotoneCurve(editor.knots);
    const values = [];
    for (let f = frames[0]; f <= frames[frames.length - 1] + 1e-9; f += 0.25) values.push({ frame: f, value: curve(f) });
    return values;
  }

  function draw() {
    curveSvg.replaceChildren();
    speedSvg.replaceChildren();
    if (!editor.loaded) return;
    const named = editor.target.kind === 'named';
    const r = frameRange();
    const bottom = area.height - area.bottom;
    for (const f of [r.first, Math.round((r.first + r.last) / 2), r.last]) {
      svg('line', { class: 'grid', x1: xOf(f), x2: xOf(f), y1: area.top, y2: bottom }, curveSvg);
      svg('text', { x: xOf(f), y: bottom + 14, 'text-anchor': 'middle' }, curveSvg).textContent = String(f);
    }
    const v = valueRange();
    for (const value of named ? [v.low, (v.low + v.high) / 2, v.high] : [0, 0.5, 1]) {
      svg('line', { class: 'grid', x1: area.left, x2: area.width - area.right, y1: yOf(value), y2: yOf(value) }, curveSvg);
      svg('text', { x: area.left - 6, y: yOf(value) + 4, 'text-anchor': 'end' }, curveSvg).textContent =
        String(Number(value.toPrecision(3)));
    }
    svg('text', { x: area.left + 4, y: area.top + 10 }, curveSvg).textContent = named ? 'u' : 's / L';
    const values = shownValues();
    svg('polyline', {
      id: 'timing-curve',
      class: 'curve',
      points: values.map((p) => `${xOf(p.frame).toFixed(2)},${yOf(p.value).toFixed(2)}`).join(' '),
    }, curveSvg);
    svg('line', { id: 'timing-playhead', x1: 0, x2: 0, y1: area.top, y2: bottom }, curveSvg);
    if (editor.live) {
      editor.knots.forEach((knot, index) => {
        const circle = svg('circle', {
          class: index === editor.selected ? 'knot selected' : 'knot',
          cx: xOf(knot.frame), cy: yOf(knot.value), r: 5,
          'data-knot': index, 'data-frame': knot.frame,
        }, curveSvg);
        circle.setAttribute(named ? 'data-u' : 'data-fraction', String(knot.value));
      });
    }
    drawSpeed(values);
    movePlayhead(review.frame());
  }

  // The speed: ds/dt (scene units per frame) for a path, du/dt for a named timing.
  function drawSpeed(values) {
    const scale = editor.target.kind === 'named' ? 1 : editor.loaded.length;
    const rates = [];
    for (let i = 0; i + 1 < values.length; ++i) {
      const dt = values[i + 1].frame - values[i].frame;
      rates.push({ frame: (values[i].frame + values[i + 1].frame) / 2, rate: ((values[i + 1].value - values[i].value) / dt) * scale });
    }
    const top = Math.max(1e-12, ...rates.map((p) => Math.abs(p.rate))) * 1.1;
    const bottom = speedArea.height - speedArea.bottom;
    const y = (rate) => bottom - (rate / top) * (bottom - speedArea.top);
    svg('line', { class: 'axis', x1: speedArea.left, x2: speedArea.width - speedArea.right, y1: bottom, y2: bottom }, speedSvg);
    svg('text', { x: speedArea.left - 6, y: speedArea.top + 8, 'text-anchor': 'end' }, speedSvg).textContent =
      String(Number(top.toPrecision(2)));
    svg('text', { x: speedArea.left + 4, y: speedArea.top + 10 }, speedSvg).textContent =
      editor.target.kind === 'named' ? 'du/dt' : 'ds/dt';
    svg('polyline', {
      class: 'curve',
      points: rates.map((p) => `${xOf(p.frame, speedArea).toFixed(2)},${y(p.rate).toFixed(2)}`).join(' '),
    }, speedSvg);
    svg('line', { id: 'timing-speed-playhead', x1: 0, x2: 0, y1: speedArea.top, y2: bottom }, speedSvg);
  }

  function movePlayhead(frame) {
    if (frame === null || !editor.loaded) return;
    for (const [id, box] of [['timing-playhead', area], ['timing-speed-playhead', speedArea]]) {
      const line = byId(id);
      if (!line) continue;
      const x = xOf(frame, box).toFixed(2);
      line.setAttribute('x1', x);
      line.setAttribute('x2', x);
    }
  }

  function updateButtons() {
    byId('undo').disabled = !editor.undo.length;
    byId('redo').disabled = !editor.redo.length;
    const named = editor.target && editor.target.kind === 'named';
    for (const button of document.querySelectorAll('#timing-presets button')) button.disabled = named || !editor.loaded;
    byId('timing-mode').textContent = !editor.target ? '' : editor.asset
      ? editor.result || `path length ${editor.loaded ? editor.loaded.length.toFixed(3) : '–'}: an edit writes the copy named here`
      : named
      ? 'a named timing u(t): no presets'
      : `path length ${editor.loaded ? editor.loaded.length.toFixed(3) : '–'}`;
  }

  // ---- talking to pace serve ----------------------------------------------------------------------

  async function fetchTiming() {
    if (!editor.target) return;
    const target = editor.target;
    editor.fetching = true;
    review.updateStatus();
    try {
      const response = await fetch(routeOf(target), { cache: 'no-store' });
      const answer = await response.json();
      if (target !== editor.target) return;
      if (!response.ok) {
        editor.error = answer.error || `HTTP ${response.status}`;
        return;
      }
      editor.loaded = answer;
      editor.etag = response.headers.get('ETag') || '';
      editor.value = answer.timing;
      editor.knots = answer.knots.map(([frame, value]) => ({ frame, value }));
      editor.dirty = false;
      if (editor.selected >= editor.knots.length) editor.selected = -1;
    } catch (error) {
      editor.error = `cannot read the timing: ${error.message}`;
    } finally {
      editor.fetching = false;
      draw();
      updateButtons();
      review.updateStatus();
    }
  }

  // Sends `value` as the target's timing; `entry` (an undo record) is kept only if it is accepted.
  function send(value, entry) {
    editor.queued = { value, entry, target: editor.target };
    editor.error = '';
    review.updateStatus();  // not ready from now on, before any answer
    flush();
  }

  async function flush() {
    if (editor.sending || !editor.queued) return;
    const { value, entry, target } = editor.queued;
    editor.queued = null;
    editor.sending = true;
    editor.lastSent = performance.now();
    try {
      const response = await request(value, target);
      const answer = await response.json();
      if (response.ok && editor.asset) {
        editor.ownOutputs.add(answer.output);
        editor.value = value;
        editor.result = `wrote ${answer.output}: cv ${answer.before.cv.toFixed(4)} → ${answer.after.cv.toFixed(4)}`;
      } else if (response.ok) {
        editor.etag = response.headers.get('ETag') || '';
        editor.awaiting = editor.etag;
        editor.value = value;
        // The scene event of this write may have come before its answer.
        if (review.data().source_etag === editor.etag && !editor.queued) ownWriteLoaded();
        if (entry) {
          editor.undo.push(entry);
          if (!entry.redone) editor.redo = [];
        }
      } else {
        editor.error = answer.error || `HTTP ${response.status}`;
        editor.queued = null;  // nothing after a refused edit: the page shows the file again
        editor.awaiting = '';
        if (entry && entry.undone) editor.undo.push(entry.undone);
        await fetchTiming();  // changes nothing: back to what the file holds (409: what it holds now)
      }
    } catch (error) {
      editor.error = `cannot send the edit: ${error.message}`;
    } finally {
      editor.sending = false;
      updateButtons();
      review.updateStatus();
      if (editor.queued) flush();
    }
  }

  // A scene's edit rewrites its timing (PUT); an asset's writes a retimed copy beside it (POST).
  function request(value, target) {
    if (!editor.asset) {
      return fetch(routeOf(target), {
        method: 'PUT',
        headers: { 'Content-Type': 'application/json', 'If-Match': editor.etag },
        body: JSON.stringify(value),
      });
    }
    const output = byId('retime-output').value.trim();
    const r = frameRange();
    return fetch('api/retime', {
      method: 'POST',
      headers: { 'Content-Type': 'application/json' },
      body: JSON.stringify({ node: target.name, timing: value, output, overwrite: editor.ownOutputs.has(output),
        frames: [r.first, r.last] }),
    });
  }

  // The page's data now shows our own last write: read the timing back (the server's curve and knots).
  function ownWriteLoaded() {
    editor.awaiting = '';
    fetchTiming();
  }

  // The timing the knots make: distance-time knots, or a named timing's curve with its other keys.
  function knotsValue() {
    const knots = editor.knots.map((k) => [round(k.frame, frameDigits), round(k.value, valueDigits)]);
    if (editor.target.kind === 'named') return { ...(editor.value || {}), knots };
    return { type: 'distance-time', knots };
  }

  function edit(value, before) {
    if (!editor.loaded) return;  // the target's timing is still being read: its value is not known yet
    // (an asset's copy has no undo: its timing was the asset's own, which no timing object says)
    send(value, editor.asset ? null : { target: editor.target, before, after: value });
  }

  // ---- gestures -----------------------------------------------------------------------------------

  function limitsOf(index) {
    const knots = editor.knots;
    const r = frameRange();
    const previous = knots[index - 1];
    const next = knots[index + 1];
    return {
      firstFrame: previous ? previous.frame + minKnotGap : r.first,
      lastFrame: next ? next.frame - minKnotGap : r.last,
      // Distances never decrease; the end knots move only in time.
      low: editor.target.kind === 'named' ? -Infinity : previous ? previous.value : knots[index].value,
      high: editor.target.kind === 'named' ? Infinity : next ? next.value : knots[index].value,
    };
  }

  function moveKnot(index, event) {
    const p = pointerAt(event);
    const limits = limitsOf(index);
    const knot = editor.knots[index];
    const clamp = (v, a, b) => Math.min(Math.max(v, a), b);
    knot.frame = round(clamp(frameOf(p.x), limits.firstFrame, limits.lastFrame), frameDigits);
    const endKnot = editor.target.kind === 'object' && (index === 0 || index === editor.knots.length - 1);
    if (!endKnot) knot.value = round(clamp(valueOf(p.y), limits.low, limits.high), valueDigits);
    editor.dirty = true;
    draw();
  }

  curveSvg.addEventListener('pointerdown', (event) => {
    const index = event.target.dataset ? Number(event.target.dataset.knot) : NaN;
    if (!editor.live || !editor.loaded || !Number.isInteger(index)) return;
    event.preventDefault();
    editor.selected = index;
    editor.drag = { index, pointerId: event.pointerId, before: editor.value, moved: false };
    curveSvg.setPointerCapture(event.pointerId);
    draw();
  });
  curveSvg.addEventListener('pointermove', (event) => {
    const drag = editor.drag;
    if (!drag || drag.pointerId !== event.pointerId) return;
    moveKnot(drag.index, event);
    drag.moved = true;
    review.updateStatus();
    // Live while dragging: the render follows, at most every dragSendInterval ms (no undo record);
    // an asset's copy is written once, on release.
    if (!editor.asset && performance.now() - editor.lastSent > dragSendInterval) send(knotsValue(), null);
  });
  const endDrag = (event) => {
    const drag = editor.drag;
    if (!drag || drag.pointerId !== event.pointerId) return;
    editor.drag = null;
    if (drag.moved) {
      moveKnot(drag.index, event);
      edit(knotsValue(), drag.before);
    }
  };
  curveSvg.addEventListener('pointerup', endDrag);
  curveSvg.addEventListener('pointercancel', endDrag);

  // A double-click adds a knot at that whole frame, on the curve: the file's value there.
  curveSvg.addEventListener('dblclick', (event) => {
    if (!editor.live || !editor.loaded) return;
    const r = frameRange();
    const frame = Math.round(frameOf(pointerAt(event).x));
    if (frame <= r.first || frame >= r.last || editor.knots.some((k) => Math.abs(k.frame - frame) < minKnotGap)) return;
    const values = editor.loaded.fraction || editor.loaded.u;
    const value = editor.dirty ? monotoneCurve(editor.knots)(frame) : values[editor.loaded.frames.indexOf(frame)];
    const before = editor.value;
    editor.knots.push({ frame, value: round(value, valueDigits) });
    editor.knots.sort((a, b) => a.frame - b.frame);
    editor.selected = editor.knots.findIndex((k) => k.frame === frame);
    editor.dirty = true;
    draw();
    edit(knotsValue(), before);
  });

  function removeSelected() {
    const index = editor.selected;
    if (index <= 0 || index >= editor.knots.length - 1) return;  // the ends stay
    const before = editor.value;
    editor.knots.splice(index, 1);
    editor.selected = -1;
    editor.dirty = true;
    draw();
    edit(knotsValue(), before);
  }

  function undo() {
    const entry = editor.undo.pop();
    if (!entry) return;
    editor.redo.push(entry);
    select(entry.target);
    send(entry.before, null);
  }

  function redo() {
    const entry = editor.redo.pop();
    if (!entry) return;
    select(entry.target);
    send(entry.after, { ...entry, redone: true });
  }

  window.addEventListener('keydown', (event) => {
    if (!editor.live || event.target instanceof HTMLInputElement || event.target instanceof HTMLSelectElement) return;
    const key = event.key.toLowerCase();
    if ((event.ctrlKey || event.metaKey) && key === 'z') {
      if (event.shiftKey) redo();
      else undo();
    } else if ((event.ctrlKey || event.metaKey) && key === 'y') {
      redo();
    } else if (event.key === 'Delete' && !event.ctrlKey) {
      removeSelected();
    } else {
      return;
    }
    event.preventDefault();
  });

  byId('undo').addEventListener('click', undo);
  byId('redo').addEventListener('click', redo);
  for (const [name, value] of Object.entries(presets)) {
    const button = document.querySelector(`[data-preset="${name}"]`);
    if (button) button.addEventListener('click', () => edit(structuredClone(value), editor.value));
  }

  // ---- choosing what to edit ----------------------------------------------------------------------

  function select(target) {
    if (editor.target && target.kind === editor.target.kind && target.name === editor.target.name) return;
    editor.target = target;
    editor.loaded = null;  // no edits until this target's timing is read
    editor.knots = [];
    editor.selected = -1;
    editor.error = '';
    draw();
    updateButtons();
    picker.value = `${target.kind}:${target.name}`;
    review.selected = target.kind === 'object' ? target.name : null;
    if (editor.live) fetchTiming();
    else showStatic();
  }

  // Under pace review: the curve from the page's own speed data (s / length at each frame).
  function showStatic() {
    const object = (review.data().speed?.objects || []).find((o) => o.name === editor.target.name);
    if (!object) return;
    editor.loaded = {
      frames: object.frames.map((f) => f.frame),
      fraction: object.frames.map((f) => (object.length > 0 ? f.s / object.length : 0)),
      length: object.length,
      knots: [],
    };
    editor.knots = [];
    draw();
    updateButtons();
  }

  function fillPicker(data) {
    // A scene's path objects, or an asset's animated nodes when it is retimed.
    const objects = (data.speed?.objects || []).filter((o) => (o.timing === 'asset') === editor.asset);
    const options = objects.map((o) => ({ kind: 'object', name: o.name, label: o.name }));
    for (const name of editor.timingNames) options.push({ kind: 'named', name, label: `timing ${name} (u)` });
    const current = picker.value;
    picker.replaceChildren();
    for (const o of options) {
      const option = document.createElement('option');
      option.value = `${o.kind}:${o.name}`;
      option.textContent = o.label;
      option.dataset.kind = o.kind;
      option.dataset.name = o.name;
      picker.appendChild(option);
    }
    if (options.some((o) => `${o.kind}:${o.name}` === current)) picker.value = current;
    panel.hidden = options.length === 0;
    return options;
  }

  picker.addEventListener('change', () => {
    const option = picker.selectedOptions[0];
    if (option) select({ kind: option.dataset.kind, name: option.dataset.name });
  });

  review.onSelect = (name) => select({ kind: 'object', name });
  review.onFrame = movePlayhead;
  review.onLoad = (data) => {
    editor.asset = Boolean(data.live && data.retime);
    editor.live = Boolean(data.live && (data.editable || data.retime));
    panel.classList.toggle('read-only', !editor.live);
    byId('retime-controls').hidden = !editor.asset;
    if (editor.asset && !byId('retime-output').value) {
      const stem = data.title.split('/').pop().replace(/\.(glb|gltf)$/i, '');
      byId('retime-output').value = `${stem}.retimed.glb`;
    }
    const options = fillPicker(data);
    if (!options.length) return;
    const stillThere = editor.target && options.some((o) => o.kind === editor.target.kind && o.name === editor.target.name);
    if (!stillThere) {
      editor.target = null;
      select(options[0]);
    } else if (editor.live && !editor.sending && !editor.queued) {
      if (data.source_etag === editor.awaiting) ownWriteLoaded();
      else if (data.source_etag !== editor.etag) fetchTiming();  // changed elsewhere (an editor)
    } else if (!editor.live) {
      showStatic();
    } else {
      picker.value = `${editor.target.kind}:${editor.target.name}`;
    }
  };
  review.editStatus = () => {
    if (editor.error) return { text: `error: ${editor.error}`, kind: 'error' };
    if (editor.sending || editor.queued || (editor.drag && editor.drag.moved)) return { text: 'saving the edit', kind: 'busy' };
    if (editor.awaiting) return { text: 'rendering the edit', kind: 'busy' };
    if (editor.fetching) return { text: 'reading the timing', kind: 'busy', onlyForReady: true };
    return null;
  };

  // The named timings, once (a scene's set of names changes only with a reload of the page).
  window.addEventListener('DOMContentLoaded', async () => {
    const data = review.data();
    if (!data || !data.live || !data.editable) return;
    try {
      const response = await fetch('api/named-timings', { cache: 'no-store' });
      if (response.ok) editor.timingNames = (await response.json()).names;
    } catch (error) {
      return;
    }
    fillPicker(review.data());
  });

  // For tests and scripts: send any timing as an edit, as a gesture would.
  window.paceTimingEditor = { edit: (value) => edit(value, editor.value), state: () => editor };
})();
