// pace review: the page's behaviour, in standards-only JavaScript (no library, nothing fetched).
// The data is inline in #review-data (what `pace review` measured and compared); under
// `pace serve` updates arrive as Server-Sent Events: "scene" (the whole data again, after a
// successful reload) and "state" (status line, error, and the URL of every frame rendered so far).
(function () {
  'use strict';

  const byId = (id) => document.getElementById(id);
  const svgNamespace = 'http://www.w3.org/2000/svg';
  const canvas = byId('picture');
  const context = canvas.getContext('2d');
  const scrub = byId('scrub');
  const graph = byId('speed-graph');
  // The speed graph's drawing area inside its 640×240 viewBox.
  const plot = { left: 56, right: 16, top: 14, bottom: 30, width: 640, height: 240 };
  const modes = ['current', 'golden', 'difference'];

  const view = {
    data: null,
    frames: [],  // per listed frame: {frame, entry, current, golden, difference} (images may be null)
    index: 0,
    playing: false,
    loop: true,
    onion: false,
    mode: 'current',
    clock: null,  // while playing: {start: ms (performance.now), frame: frame time at start}
    server: null,  // under pace serve: the latest "state" event
    connection: '',  // under pace serve: why the event stream is down, when it is
    shown: null,  // names of the objects whose speed curves the graph shows (null: the default)
    sort: { key: 'length', descending: true },  // of the speed table
    filter: '',  // the speed table shows only names containing this (case-insensitive)
  };
  // The default of the graph: the longest few paths (a rigged asset has dozens of joints).
  const defaultCurves = 6;
  const images = new Map();  // URL -> HTMLImageElement, so a frame loads once

  // What timing_panel.js (the timing editor, a script of its own) shares with this one.
  const review = {
    selected: null,  // the object the timing editor edits
    editStatus: () => null,  // {text, kind} while an edit is under way, else null (set by the editor)
    onLoad: () => {},  // called with the data after each load (set by the editor)
    onFrame: () => {},  // called with the frame shown (set by the editor)
    select(name) {  // a click on a table row
      review.selected = name;
      for (const tr of document.querySelectorAll('#speed-table tr[data-object]'))
        tr.classList.toggle('selected', tr.dataset.object === name);
      review.onSelect(name);
    },
    onSelect: () => {},
    updateStatus: () => updateStatus(),
    data: () => view.data,
    frame: () => (view.frames.length ? view.frames[view.index].frame : null),
    goToFrame: (frame) => goTo(indexOfFrame(frame)),
  };
  window.paceReview = review;

  // ---- images --------------------------------------------------------------------------------

  function picture(url) {
    if (!url) return null;
    let image = images.get(url);
    if (!image) {
      image = new Image();
      image.decoding = 'async';
      image.addEventListener('load', () => {
        if (usedAt(view.index, image)) draw();
        updateStatus();
      });
      image.addEventListener('error', updateStatus);
      image.src = url;
      images.set(url, image);
    }
    return image;
  }

  const isReady = (image) => image !== null && image.complete && image.naturalWidth > 0;

  // Forget images no frame refers to any more (under pace serve, every pass has new URLs).
  function pruneImages() {
    const used = new Set();
    for (const f of view.frames) for (const image of [f.current, f.golden, f.difference]) if (image) used.add(image.src);
    for (const [url, image] of images) if (!used.has(image.src)) images.delete(url);
  }

  function imageOf(index) {
    const f = view.frames[index];
    return f ? f[view.mode] : null;
  }

  function usedAt(index, image) {
    const reach = view.onion ? view.data.onion_frames : 0;
    for (let i = index - reach; i <= index + reach; ++i) if (imageOf(i) === image) return true;
    return false;
  }

  // ---- the picture -----------------------------------------------------------------------------

  function draw() {
    if (!view.frames.length) return;
    context.globalAlpha = 1;
    context.fillStyle = '#000';
    context.fillRect(0, 0, canvas.width, canvas.height);
    const image = imageOf(view.index);
    if (isReady(image)) context.drawImage(image, 0, 0, canvas.width, canvas.height);
    if (view.onion) {
      // Neighbours fade with their distance from the current frame.
      for (let d = view.data.onion_frames; d >= 1; --d) {
        for (const i of [view.index - d, view.index + d]) {
          const neighbour = imageOf(i);
          if (!isReady(neighbour)) continue;
          context.globalAlpha = 0.5 / (d + 1);
          context.drawImage(neighbour, 0, 0, canvas.width, canvas.height);
        }
      }
      context.globalAlpha = 1;
    }
    let label = '';
    if (view.mode !== 'current') {
      label = image ? view.mode : 'no golden frame';
      if (view.mode === 'difference' && image) label += ` ×${view.data.golden.difference_scale}`;
    }
    if (view.onion) label += (label ? ' · ' : '') + `onion ±${view.data.onion_frames}`;
    byId('viewer-label').textContent = label;
  }

  // ---- going to a frame ------------------------------------------------------------------------

  function show(index) {
    const count = view.frames.length;
    if (!count) return;
    view.index = Math.min(Math.max(index, 0), count - 1);
    const f = view.frames[view.index];
    scrub.value = String(view.index);
    byId('frame').textContent = String(f.frame);
    const seconds = (f.frame - view.frames[0].frame) / view.data.fps;
    byId('frame-time').textContent = `${seconds.toFixed(2)} s`;
    movePlayhead(f.frame);
    review.onFrame(f.frame);
    showVerdict(f.entry);
    for (const row of document.querySelectorAll('#golden-table tr[data-index]'))
      row.classList.toggle('current', Number(row.dataset.index) === view.index);
    draw();
  }

  function indexOfFrame(frame) {
    let best = 0;
    for (let i = 0; i < view.frames.length; ++i)
      if (Math.abs(view.frames[i].frame - frame) < Math.abs(view.frames[best].frame - frame)) best = i;
    return best;
  }

  function goTo(index) {
    pause();
    show(index);
  }

  // ---- playback at the scene's frame rate --------------------------------------------------------

  // Frame time runs from the first frame to one step past the last (a frame shows for its step).
  function endTime() {
    const n = view.frames.length;
    const step = n > 1 ? view.frames[n - 1].frame - view.frames[n - 2].frame : 1;
    return view.frames[n - 1].frame + step;
  }

  // The last listed frame at or before frame time t.
  function indexAtTime(t) {
    let index = 0;
    while (index + 1 < view.frames.length && view.frames[index + 1].frame <= t) ++index;
    return index;
  }

  function play() {
    if (view.frames.length < 2) return;
    if (!view.loop && view.index === view.frames.length - 1) show(0);
    view.playing = true;
    view.clock = { start: performance.now(), frame: view.frames[view.index].frame };
    updateTransport();
    requestAnimationFrame(tick);
  }

  function pause() {
    if (!view.playing) return;
    view.playing = false;
    updateTransport();
  }

  function tick(now) {
    if (!view.playing) return;
    const first = view.frames[0].frame;
    const end = endTime();
    let t = view.clock.frame + (Math.max(now - view.clock.start, 0) * view.data.fps) / 1000;
    if (t >= end) {
      if (!view.loop) {
        show(view.frames.length - 1);
        pause();
        return;
      }
      const period = end - first;
      const wraps = Math.floor((t - first) / period);
      t -= wraps * period;
      view.clock.start += (wraps * period * 1000) / view.data.fps;
    }
    const index = indexAtTime(t);
    if (index !== view.index) show(index);
    requestAnimationFrame(tick);
  }

  function updateTransport() {
    byId('play').textContent = view.playing ? 'pause' : 'play';
    byId('loop').setAttribute('aria-pressed', String(view.loop));
    byId('onion').setAttribute('aria-pressed', String(view.onion));
    byId('mode').textContent = view.mode;
    byId('mode').setAttribute('aria-pressed', String(view.mode !== 'current'));
    byId('mode').disabled = !view.data || !view.data.golden;
  }

  // ---- keys --------------------------------------------------------------------------------------

  function toggleHelp(open) {
    byId('help').hidden = !(open === undefined ? byId('help').hidden : open);
  }

  function cycleMode() {
    if (!view.data.golden) return;
    view.mode = modes[(modes.indexOf(view.mode) + 1) % modes.length];
    updateTransport();
    draw();
  }

  window.addEventListener(
    'keydown',
    (event) => {
      if (event.ctrlKey || event.metaKey || event.altKey || !view.frames.length) return;
      // Text typed into the table's filter (or a file name) is text, not keys of the player.
      if (event.target instanceof HTMLInputElement && ['search', 'text'].includes(event.target.type)) return;
      switch (event.key) {
        case ' ':
          if (view.playing) pause();
          else play();
          break;
        case 'ArrowLeft': goTo(view.index - 1); break;
        case 'ArrowRight': goTo(view.index + 1); break;
        case 'Home': goTo(0); break;
        case 'End': goTo(view.frames.length - 1); break;
        case 'l': case 'L':
          view.loop = !view.loop;
          updateTransport();
          break;
        case 'o': case 'O':
          view.onion = !view.onion;
          updateTransport();
          draw();
          break;
        case 'g': case 'G': cycleMode(); break;
        case '?': toggleHelp(); break;
        case 'Escape':
          if (byId('help').hidden) return;
          toggleHelp(false);
          break;
        default:
          return;
      }
      // Handled here, in the capture phase: a focused scrubber or button must not act on it too.
      event.preventDefault();
      event.stopPropagation();
    },
    true,
  );

  function onClick(id, action) {
    byId(id).addEventListener('click', (event) => {
      action();
      event.currentTarget.blur();  // so that Space plays rather than pressing the button again
    });
  }
  onClick('play', () => (view.playing ? pause() : play()));
  onClick('loop', () => { view.loop = !view.loop; updateTransport(); });
  onClick('onion', () => { view.onion = !view.onion; updateTransport(); draw(); });
  onClick('mode', cycleMode);
  onClick('help-button', () => toggleHelp());
  scrub.addEventListener('input', () => goTo(Number(scrub.value)));

  // ---- the speed graph ---------------------------------------------------------------------------

  function svg(name, attributes, parent) {
    const element = document.createElementNS(svgNamespace, name);
    for (const [key, value] of Object.entries(attributes)) element.setAttribute(key, String(value));
    if (parent) parent.appendChild(element);
    return element;
  }

  // 1, 2 or 5 times a power of ten, near `rough`.
  function niceStep(rough) {
    if (!(rough > 0)) return 1;
    const power = Math.pow(10, Math.floor(Math.log10(rough)));
    const r = rough / power;
    return (r < 1.5 ? 1 : r < 3.5 ? 2 : r < 7.5 ? 5 : 10) * power;
  }

  function frameSpan() {
    const first = view.frames.length ? view.frames[0].frame : 0;
    const last = view.frames.length ? view.frames[view.frames.length - 1].frame : 1;
    return { first, last: last > first ? last : first + 1 };
  }

  function xOfFrame(frame) {
    const span = frameSpan();
    return plot.left + ((frame - span.first) / (span.last - span.first)) * (plot.width - plot.left - plot.right);
  }

  function frameOfX(x) {
    const span = frameSpan();
    return span.first + ((x - plot.left) / (plot.width - plot.left - plot.right)) * (span.last - span.first);
  }

  function movePlayhead(frame) {
    const playhead = byId('playhead');
    if (!playhead) return;
    const x = xOfFrame(frame).toFixed(2);
    playhead.setAttribute('x1', x);
    playhead.setAttribute('x2', x);
  }

  // Each object its own colour, whatever its albedo (a rig's joints are all white): hues a golden
  // angle apart at three lightnesses, so that 30 and more stay distinct on the dark panel.
  function objectColor(index) {
    const hue = (index * 137.508) % 360;
    const lightness = [62, 74, 52][index % 3];
    return `hsl(${hue.toFixed(1)}, 72%, ${lightness}%)`;
  }

  const speedObjects = () => (view.data && view.data.speed ? view.data.speed.objects : []);

  // The names the graph shows: those ticked, or by default the longest few paths.
  function shownNames() {
    if (view.shown) return view.shown;
    const longest = speedObjects().slice().sort((a, b) => b.length - a.length).slice(0, defaultCurves);
    return new Set(longest.map((o) => o.name));
  }

  function buildGraph() {
    graph.replaceChildren();
    const shown = shownNames();
    const objects = speedObjects().filter((o) => shown.has(o.name));
    const bottom = plot.height - plot.bottom;
    let top = 0;
    for (const object of objects)
      for (const sample of object.frames.slice(0, -1)) top = Math.max(top, sample.speed);
    top = top > 0 ? top * 1.1 : 1;
    const y = (speed) => bottom - (speed / top) * (bottom - plot.top);

    const span = frameSpan();
    const frameStep = niceStep((span.last - span.first) / 8);
    for (let f = Math.ceil(span.first / frameStep) * frameStep; f <= span.last; f += frameStep) {
      svg('line', { class: 'grid', x1: xOfFrame(f), x2: xOfFrame(f), y1: plot.top, y2: bottom }, graph);
      svg('text', { x: xOfFrame(f), y: bottom + 14, 'text-anchor': 'middle' }, graph).textContent = String(f);
    }
    const speedStep = niceStep(top / 4);
    for (let s = 0; s <= top; s += speedStep) {
      svg('line', { class: 'grid', x1: plot.left, x2: plot.width - plot.right, y1: y(s), y2: y(s) }, graph);
      svg('text', { x: plot.left - 6, y: y(s) + 4, 'text-anchor': 'end' }, graph).textContent =
        String(Number(s.toPrecision(3)));
    }
    svg('line', { class: 'axis', x1: plot.left, x2: plot.width - plot.right, y1: bottom, y2: bottom }, graph);
    svg('line', { class: 'axis', x1: plot.left, x2: plot.left, y1: plot.top, y2: bottom }, graph);
    svg('text', { x: plot.width - plot.right, y: plot.height - 2, 'text-anchor': 'end' }, graph).textContent = 'frame';

    // The legend is the table beside the graph: each row's swatch, and its checkbox shows the curve.
    for (const object of objects) {
      const color = objectColor(speedObjects().indexOf(object));
      const samples = object.frames.slice(0, -1);  // the last frame has no step after it
      const points = samples.map((s) => `${xOfFrame(s.frame).toFixed(2)},${y(s.speed).toFixed(2)}`).join(' ');
      const group = svg('g', { class: 'object', 'data-object': object.name }, graph);
      svg('title', {}, group).textContent = `${object.name} (${object.timing})`;
      if (samples.length > 1) svg('polyline', { class: 'curve', points, stroke: color }, group);
      for (const s of samples)
        svg('circle', { class: 'sample', cx: xOfFrame(s.frame), cy: y(s.speed), r: 1.8, fill: color }, group);
    }
    svg('line', { id: 'playhead', x1: plot.left, x2: plot.left, y1: plot.top, y2: bottom }, graph);
    byId('speed-note').textContent = view.data.speed_note || '';
  }

  function graphFrameAt(event) {
    const point = graph.createSVGPoint();
    point.x = event.clientX;
    point.y = event.clientY;
    const local = point.matrixTransform(graph.getScreenCTM().inverse());
    return indexOfFrame(frameOfX(local.x));
  }
  graph.addEventListener('pointerdown', (event) => {
    if (!view.frames.length) return;
    goTo(graphFrameAt(event));
    graph.setPointerCapture(event.pointerId);
  });
  graph.addEventListener('pointermove', (event) => {
    if (view.frames.length && graph.hasPointerCapture(event.pointerId)) goTo(graphFrameAt(event));
  });

  // ---- tables ------------------------------------------------------------------------------------

  function row(cells, header) {
    const tr = document.createElement('tr');
    for (const cell of cells) {
      const td = document.createElement(header ? 'th' : 'td');
      if (cell instanceof Node) td.appendChild(cell);
      else td.textContent = String(cell);
      tr.appendChild(td);
    }
    return tr;
  }

  const fixed = (value, digits) => (Number.isFinite(value) ? value.toFixed(digits) : '–');

  // The table's columns: header, the value it sorts by.
  const speedColumns = [
    ['object', (o) => o.name],
    ['length', (o) => o.length],
    ['mean step', (o) => o.summary.mean_step],
    ['cv', (o) => (o.summary.still ? -1 : o.summary.cv)],
    ['worst step', (o) => (o.summary.still ? -1 : o.summary.max_deviation)],
  ];

  function sortedObjects() {
    const column = speedColumns.find(([key]) => key === view.sort.key) || speedColumns[1];
    const value = column[1];
    const filter = view.filter.toLowerCase();
    const order = view.sort.descending ? -1 : 1;
    return speedObjects()
      .filter((o) => o.name.toLowerCase().includes(filter))
      .sort((a, b) => {
        const x = value(a);
        const y = value(b);
        return order * (typeof x === 'string' ? x.localeCompare(y) : x - y);
      });
  }

  function buildSpeedTable() {
    const table = byId('speed-table');
    table.replaceChildren();
    const objects = speedObjects();
    byId('speed-filter').hidden = objects.length < 2;
    if (!objects.length) return;
    const header = row(['', ...speedColumns.map(([key]) => key)], true);
    speedColumns.forEach(([key], i) => {
      const th = header.children[i + 1];
      th.className = 'sortable';
      th.dataset.sort = key;
      if (key === view.sort.key) th.setAttribute('aria-sort', view.sort.descending ? 'descending' : 'ascending');
      th.addEventListener('click', () => {
        view.sort = { key, descending: key === view.sort.key ? !view.sort.descending : key !== 'object' };
        buildSpeedTable();
      });
    });
    table.appendChild(header);
    const shown = shownNames();
    for (const object of sortedObjects()) {
      const toggle = document.createElement('input');
      toggle.type = 'checkbox';
      toggle.className = 'show-curve';
      toggle.checked = shown.has(object.name);
      toggle.title = 'show this curve on the graph';
      toggle.addEventListener('click', (event) => event.stopPropagation());
      toggle.addEventListener('change', () => {
        const names = new Set(shownNames());
        if (toggle.checked) names.add(object.name);
        else names.delete(object.name);
        view.shown = names;
        buildGraph();
        movePlayhead(view.frames.length ? view.frames[view.index].frame : 0);
      });
      const name = document.createElement('span');
      const swatch = document.createElement('span');
      swatch.className = 'swatch';
      swatch.style.background = objectColor(objects.indexOf(object));
      name.append(swatch, object.name);
      const summary = object.summary;
      const [from, to] = summary.max_deviation_frames;
      const worst = document.createElement('span');
      worst.textContent = summary.still ? '–' : `${from} → ${to}, ${fixed(100 * summary.max_deviation, 1)} % off`;
      const tr = row([toggle, name, fixed(object.length, 3), fixed(summary.mean_step, 4),
        summary.still ? 'still' : fixed(summary.cv, 4), worst]);
      tr.dataset.object = object.name;
      tr.classList.toggle('selected', object.name === review.selected);
      const worstCell = tr.children[5];
      if (!summary.still) {
        worstCell.className = 'jump';
        worstCell.title = `go to frame ${from}`;
        worstCell.addEventListener('click', (event) => {
          event.stopPropagation();
          goTo(indexOfFrame(from));
        });
      }
      tr.className += ' pick';
      tr.title = 'edit its timing';
      tr.addEventListener('click', () => review.select(object.name));
      table.appendChild(tr);
    }
  }
  byId('speed-filter').addEventListener('input', (event) => {
    view.filter = event.target.value;
    buildSpeedTable();
  });

  function showVerdict(entry) {
    const verdict = byId('verdict');
    verdict.className = '';
    verdict.textContent = '';
    if (!view.data.golden) return;
    if (!entry.golden) {
      verdict.textContent = 'no golden frame';
      verdict.className = 'failure';
      return;
    }
    verdict.textContent = entry.golden.verdict + (entry.golden.error ? `: ${entry.golden.error}` : '');
    verdict.className = entry.golden.verdict.toLowerCase();
  }

  function buildGolden() {
    const golden = view.data.golden;
    byId('golden-panel').hidden = !golden;
    const table = byId('golden-table');
    table.replaceChildren();
    const marks = byId('scrub-marks');
    marks.replaceChildren();
    if (!golden) return;
    const short = (value) => String(Number(value.toPrecision(6)));  // thresholds are floats: 0.004, not 0.0040000001
    byId('golden-caption').textContent = `${golden.pattern}; a frame fails when more than ${short(golden.fail_percent)} % ` +
      `of its pixels differ by over ${short(golden.fail)}, or any by over ${short(golden.hard_fail)}`;
    const counts = { PASS: 0, WARNING: 0, FAILURE: 0 };
    table.appendChild(row(['frame', 'verdict', 'max error', 'pixels over', 'PSNR'], true));
    view.frames.forEach((f, index) => {
      const g = f.entry.golden;
      const verdict = g ? g.verdict : 'FAILURE';
      counts[verdict] += 1;
      // A golden frame missing or unreadable (idiff's file error, 4) has no statistics, only a reason.
      const compared = g && g.result !== 4;
      const tr = row(compared
        ? [f.frame, verdict, fixed(g.max_error, 4), `${fixed(g.fail_percent, 3)} %`, g.psnr === null ? '∞' : `${fixed(g.psnr, 1)} dB`]
        : [f.frame, verdict, 'no golden frame', '', '']);
      if (g && g.error) tr.title = g.error;
      tr.dataset.index = String(index);
      tr.dataset.verdict = verdict;
      tr.className = 'jump';
      tr.children[1].className = `verdict-${verdict.toLowerCase()}`;
      tr.addEventListener('click', () => goTo(index));
      table.appendChild(tr);
      if (verdict !== 'PASS') {
        // Over the scrubber's track, which the thumb's width shortens at both ends.
        const mark = document.createElement('span');
        mark.className = `mark ${verdict.toLowerCase()}`;
        mark.dataset.frame = String(f.frame);
        mark.title = `frame ${f.frame}: ${verdict}`;
        const at = view.frames.length > 1 ? index / (view.frames.length - 1) : 0.5;
        mark.style.left = `calc(var(--thumb) / 2 + (100% - var(--thumb)) * ${at})`;
        marks.appendChild(mark);
      }
    });
    byId('golden-summary').textContent =
      `${view.frames.length} frames: ${counts.PASS} passed, ${counts.WARNING} warned, ${counts.FAILURE} failed`;
  }

  // ---- status ------------------------------------------------------------------------------------

  function updateStatus() {
    const status = byId('status');
    const server = view.server;
    let text = 'ready';
    let kind = '';
    // The timing editor's edit under way comes first; its reading of the file only stands for "ready"
    // (the render's own status says more).
    const edit = review.editStatus();
    if (edit && !edit.onlyForReady) {
      text = edit.text;
      kind = edit.kind;
    } else if (server && server.error) {
      text = `error: ${server.error}`;
      kind = 'error';
    } else if (view.connection) {
      text = view.connection;
      kind = 'error';
    } else if (server && server.status !== 'ready') {
      text = server.status;
      kind = 'busy';
    } else {
      const wanted = view.frames.filter((f) => f.current);
      const loaded = wanted.filter((f) => f.current.complete).length;
      if (loaded < wanted.length) {
        text = `loading ${loaded}/${wanted.length}`;
        kind = 'busy';
      } else if (edit) {
        text = edit.text;
        kind = edit.kind;
      }
    }
    status.textContent = text;
    status.className = kind;
  }

  // ---- data --------------------------------------------------------------------------------------

  function load(data) {
    const previous = view.frames.length ? view.frames[view.index].frame : null;
    view.data = data;
    document.title = `pace review: ${data.title}`;
    byId('title').textContent = data.title;
    byId('facts').textContent =
      `${data.frames.length} frames · ${data.fps_text} fps · ${data.width}×${data.height}`;
    canvas.width = data.width;
    canvas.height = data.height;
    // The stage is as wide as the picture (or the transport bar), whatever the text in it says,
    // so nothing beside it moves from frame to frame.
    byId('stage').style.width = `${Math.max(data.width, 560)}px`;
    view.frames = data.frames.map((entry) => ({
      frame: entry.frame,
      entry,
      current: picture(entry.image),
      golden: entry.golden ? picture(entry.golden.image) : null,
      difference: entry.golden ? picture(entry.golden.difference) : null,
    }));
    if (!data.golden) view.mode = 'current';
    scrub.max = String(Math.max(view.frames.length - 1, 0));
    byId('strobe-panel').hidden = !data.strobe;
    if (data.strobe) byId('strobe').src = data.strobe;
    byId('strobe-caption').textContent = data.strobe_caption || '';
    buildGraph();
    buildSpeedTable();
    buildGolden();
    updateTransport();
    review.onLoad(data);
    show(previous === null ? 0 : indexOfFrame(previous));
    pruneImages();
    updateStatus();
  }

  // Under pace serve: the latest frames, the status line and the error of a failed reload.
  function applyState(state) {
    view.server = state;
    if (state.frames && state.frames.length === view.frames.length) {
      state.frames.forEach((url, i) => {
        if (url) view.frames[i].current = picture(url);
      });
      pruneImages();
    }
    if (state.strobe && state.strobe !== view.data.strobe) {
      view.data.strobe = state.strobe;
      byId('strobe').src = state.strobe;
      byId('strobe-panel').hidden = false;
    }
    draw();
    updateStatus();
  }

  // Started once every script of the page has run (the timing editor registers its hooks first).
  window.addEventListener('DOMContentLoaded', start);
  function start() {
    load(JSON.parse(byId('review-data').textContent));
    if (view.data.live) {
      view.server = { status: view.data.status, error: view.data.error || '' };
      const events = new EventSource('events');
      events.addEventListener('scene', (event) => load(JSON.parse(event.data)));
      events.addEventListener('state', (event) => applyState(JSON.parse(event.data)));
      events.addEventListener('open', () => {
        view.connection = '';
        updateStatus();
      });
      events.addEventListener('error', () => {
        view.connection = 'disconnected from pace serve (retrying)';
        updateStatus();
      });
    }
  }
})();
