// pace review: the page's player — frames, playback, keys, onion skin, golden A/B, status — in
// standards-only JavaScript (no library, nothing fetched); the panels are scripts of their own.
// The data is inline in #review-data (what `pace review` measured and compared); under
// `pace serve` updates arrive as Server-Sent Events: "scene" (the whole data again, after a
// successful reload) and "state" (status line, error, and the URL of every frame rendered so far).
(function () {
  'use strict';

  const byId = (id) => document.getElementById(id);
  const canvas = byId('picture');
  const context = canvas.getContext('2d');
  const scrub = byId('scrub');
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
  };
  const images = new Map();  // URL -> HTMLImageElement, so a frame loads once

  // What the page's other scripts share with this one: speed_panel.js (graph and table),
  // timing_panel.js (the timing editor) and pass_picker.js (the passes of EXR frames).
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
    frameList: () => view.frames.map((f) => f.frame),  // the frame numbers, ascending
    // Each panel's load(data) runs after each load, its frame(frame) whenever a frame is shown.
    panels: [],
    tableRow: (cells, header) => row(cells, header),
    fixed: (value, digits) => fixed(value, digits),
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
    for (const panel of review.panels) panel.frame(f.frame);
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
    for (const panel of review.panels) panel.load(data);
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
