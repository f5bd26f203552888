// pace review: the speed panel, a script of its own beside review.js (which it talks to through
// window.paceReview): the graph of each path object's speed against frame (a click goes to that
// frame, the playhead follows the frame shown) and the table of `pace speed`'s summary per object
// (sorted by a column, filtered by name; a row picks the object the timing editor edits, its box
// shows its curve on the graph).
(function () {
  'use strict';

  const review = window.paceReview;
  const byId = (id) => document.getElementById(id);
  const svgNamespace = 'http://www.w3.org/2000/svg';
  const graph = byId('speed-graph');
  // The speed graph's drawing area inside its 640×240 viewBox.
  const plot = { left: 56, right: 16, top: 14, bottom: 30, width: 640, height: 240 };
  // The default of the graph: the longest few paths (a rigged asset has dozens of joints).
  const defaultCurves = 6;

  const panel = {
    shown: null,  // names of the objects whose speed curves the graph shows (null: the default)
    sort: { key: 'length', descending: true },  // of the speed table
    filter: '',  // the speed table shows only names containing this (case-insensitive)
  };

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
    const frames = review.frameList();
    const first = frames.length ? frames[0] : 0;
    const last = frames.length ? frames[frames.length - 1] : 1;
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

  const speedObjects = () => {
    const data = review.data();
    return data && data.speed ? data.speed.objects : [];
  };

  // The names the graph shows: those ticked, or by default the longest few paths.
  function shownNames() {
    if (panel.shown) return panel.shown;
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
    byId('speed-note').textContent = review.data().speed_note || '';
  }

  function graphFrameAt(event) {
    const point = graph.createSVGPoint();
    point.x = event.clientX;
    point.y = event.clientY;
    const local = point.matrixTransform(graph.getScreenCTM().inverse());
    return frameOfX(local.x);
  }
  graph.addEventListener('pointerdown', (event) => {
    if (!review.frameList().length) return;
    review.goToFrame(graphFrameAt(event));
    graph.setPointerCapture(event.pointerId);
  });
  graph.addEventListener('pointermove', (event) => {
    if (review.frameList().length && graph.hasPointerCapture(event.pointerId)) review.goToFrame(graphFrameAt(event));
  });

  // ---- the speed table -------------------------------------------------------------------------------

  // The table's columns: header, the value it sorts by.
  const speedColumns = [
    ['object', (o) => o.name],
    ['length', (o) => o.length],
    ['mean step', (o) => o.summary.mean_step],
    ['cv', (o) => (o.summary.still ? -1 : o.summary.cv)],
    ['worst step', (o) => (o.summary.still ? -1 : o.summary.max_deviation)],
  ];

  function sortedObjects() {
    const column = speedColumns.find(([key]) => key === panel.sort.key) || speedColumns[1];
    const value = column[1];
    const filter = panel.filter.toLowerCase();
    const order = panel.sort.descending ? -1 : 1;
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
    const header = review.tableRow(['', ...speedColumns.map(([key]) => key)], true);
    speedColumns.forEach(([key], i) => {
      const th = header.children[i + 1];
      th.className = 'sortable';
      th.dataset.sort = key;
      if (key === panel.sort.key) th.setAttribute('aria-sort', panel.sort.descending ? 'descending' : 'ascending');
      th.addEventListener('click', () => {
        panel.sort = { key, descending: key === panel.sort.key ? !panel.sort.descending : key !== 'object' };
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
        panel.shown = names;
        buildGraph();
        movePlayhead(review.frame() ?? 0);
      });
      const name = document.createElement('span');
      const swatch = document.createElement('span');
      swatch.className = 'swatch';
      swatch.style.background = objectColor(objects.indexOf(object));
      name.append(swatch, object.name);
      const summary = object.summary;
      const [from, to] = summary.max_deviation_frames;
      const worst = document.createElement('span');
      worst.textContent = summary.still ? '–' : `${from} → ${to}, ${review.fixed(100 * summary.max_deviation, 1)} % off`;
      const tr = review.tableRow([toggle, name, review.fixed(object.length, 3), review.fixed(summary.mean_step, 4),
        summary.still ? 'still' : review.fixed(summary.cv, 4), worst]);
      tr.dataset.object = object.name;
      tr.classList.toggle('selected', object.name === review.selected);
      const worstCell = tr.children[5];
      if (!summary.still) {
        worstCell.className = 'jump';
        worstCell.title = `go to frame ${from}`;
        worstCell.addEventListener('click', (event) => {
          event.stopPropagation();
          review.goToFrame(from);
        });
      }
      tr.className += ' pick';
      tr.title = 'edit its timing';
      tr.addEventListener('click', () => review.select(object.name));
      table.appendChild(tr);
    }
  }
  byId('speed-filter').addEventListener('input', (event) => {
    panel.filter = event.target.value;
    buildSpeedTable();
  });

  review.panels.push({
    load() {
      buildGraph();
      buildSpeedTable();
    },
    frame: movePlayhead,
  });
})();
