// pace review: the pass picker, a script of its own beside review.js (which it talks to through
// window.paceReview). When the frames are EXR with passes (`pace review SCENE --aov ...`, or --from
// such frames), #review-data holds "passes": 8-bit planes per frame (tools/review/src/pass_previews.cpp
// says how they are made). A file:// page cannot read pixels back from the frames' files (a canvas
// that draws one is tainted), so every pixel the picker shows comes from that inline data, drawn on
// its own canvas over the picture: beauty (the frame itself), depth and motion (normalised over the
// whole sequence), normal, and the Cryptomatte matte of the object under the pointer.
(function () {
  'use strict';

  const review = window.paceReview;
  const byId = (id) => document.getElementById(id);
  const bar = byId('passes');
  const view = byId('pass-view');
  const context = view.getContext('2d');
  const label = byId('pass-label');
  const names = ['beauty', 'depth', 'motion', 'normal', 'matte'];
  // Depth where nothing is hit (+inf): this dark blue, apart from the greys of finite depths.
  const noHit = [32, 48, 96];

  const picker = {
    passes: null,  // data.passes, or null
    pass: 'beauty',
    object: 0,  // the matte's object: 1 + its index in passes.matte.objects, 0 for none yet
    planes: new Map(),  // "pass:frame index" -> Promise of the decoded planes (Uint8Array)
    drawing: 0,  // counts draws, so that a slow decode never draws over a later one
  };

  // base64 → zlib → planes of rows, each row undoing the differences from its left pixel.
  async function decode(text, width) {
    const bytes = Uint8Array.from(atob(text), (c) => c.charCodeAt(0));
    const stream = new Blob([bytes]).stream().pipeThrough(new DecompressionStream('deflate'));
    const planes = new Uint8Array(await new Response(stream).arrayBuffer());
    for (let start = 0; start < planes.length; start += width)
      for (let x = 1; x < width; ++x) planes[start + x] = (planes[start + x] + planes[start + x - 1]) & 255;
    return planes;
  }

  function planesOf(pass, index) {
    const key = `${pass}:${index}`;
    if (!picker.planes.has(key)) picker.planes.set(key, decode(picker.passes.frames[index][pass], picker.passes.width));
    return picker.planes.get(key);
  }

  function frameIndex() {
    const frame = review.frame();
    return picker.passes.frames.findIndex((f) => f.frame === frame);
  }

  // The matte's object and coverage (0-255) of `rank` at pixel p.
  function matteAt(planes, rank, p, pixels) {
    const at = 3 * rank * pixels;
    return [planes[at + p] | (planes[at + pixels + p] << 8), planes[at + 2 * pixels + p]];
  }

  function fill(pass, planes) {
    const { width, height } = picker.passes;
    const pixels = width * height;
    const image = context.createImageData(width, height);
    const rgba = image.data;
    for (let p = 0; p < pixels; ++p) {
      let rgb;
      if (pass === 'depth') rgb = planes[p] === 0 ? noHit : [planes[p], planes[p], planes[p]];
      else if (pass === 'motion') rgb = [planes[p], planes[p], planes[p]];
      else if (pass === 'normal') rgb = [planes[p], planes[pixels + p], planes[2 * pixels + p]];
      else {
        let coverage = 0;
        for (let rank = 0; rank < picker.passes.matte.ranks; ++rank) {
          const [object, cover] = matteAt(planes, rank, p, pixels);
          if (object === picker.object && object !== 0) coverage = cover;  // an object holds one rank at most
        }
        rgb = [coverage, coverage, coverage];
      }
      rgba.set([rgb[0], rgb[1], rgb[2], 255], 4 * p);
    }
    context.putImageData(image, 0, 0);
  }

  const digits = (value) => String(Number(value.toPrecision(4)));

  function caption(pass) {
    const passes = picker.passes;
    if (pass === 'depth') {
      if (passes.depth.near === null) return 'depth: nothing is hit in any frame (blue)';
      return `depth: ${digits(passes.depth.near)} (white) to ${digits(passes.depth.far)} (black) scene units ` +
        'over the whole sequence; blue: nothing hit';
    }
    if (pass === 'motion') return `motion: |pixels to the next frame|, 0 (black) to ${digits(passes.motion.max)} (white)`;
    if (pass === 'normal') return 'normal: 0.5 + 0.5 · N (world space) as RGB';
    if (pass === 'matte') {
      const name = picker.object ? passes.matte.objects[picker.object - 1] : '';
      return name ? `matte: ${name}` : 'matte: point at an object';
    }
    return '';
  }

  async function draw() {
    const pass = picker.pass;
    const passes = picker.passes;
    const shown = passes !== null && pass !== 'beauty';
    view.hidden = !shown;
    label.textContent = shown ? caption(pass) : '';
    view.dataset.shown = '';
    if (!shown) return;
    const index = frameIndex();
    if (index < 0 || !passes.frames[index][pass]) return;
    const ticket = ++picker.drawing;
    const planes = await planesOf(pass, index);
    if (ticket !== picker.drawing) return;
    fill(pass, planes);
    // What the canvas shows, once it shows it (the tests wait for this).
    view.dataset.shown = `${pass}:${passes.frames[index].frame}:${picker.object}`;
  }

  function choose(pass) {
    picker.pass = pass;
    for (const button of bar.querySelectorAll('button[data-pass]'))
      button.setAttribute('aria-pressed', String(button.dataset.pass === pass));
    draw();
  }

  // The object whose matte covers the pixel under the pointer most (rank 0).
  async function pointAt(event) {
    if (picker.pass !== 'matte' || !picker.passes) return;
    const index = frameIndex();
    if (index < 0) return;
    const box = view.getBoundingClientRect();
    const { width, height } = picker.passes;
    const x = Math.floor(((event.clientX - box.left) / box.width) * width);
    const y = Math.floor(((event.clientY - box.top) / box.height) * height);
    if (x < 0 || y < 0 || x >= width || y >= height) return;
    const planes = await planesOf('matte', index);
    const [object] = matteAt(planes, 0, y * width + x, width * height);
    if (object === 0 || object === picker.object) return;
    picker.object = object;
    draw();
  }
  view.addEventListener('pointermove', pointAt);

  for (const name of names) {
    const button = document.createElement('button');
    button.type = 'button';
    button.className = 'toggle';
    button.dataset.pass = name;
    button.textContent = name;
    button.addEventListener('click', (event) => {
      choose(name);
      event.currentTarget.blur();  // so that Space plays rather than pressing the button again
    });
    bar.insertBefore(button, label);
  }

  review.panels.push({
    load(data) {
      picker.passes = data.passes || null;
      picker.planes.clear();
      bar.hidden = !picker.passes;
      if (!picker.passes) picker.pass = 'beauty';
      view.width = picker.passes ? picker.passes.width : 1;
      view.height = picker.passes ? picker.passes.height : 1;
      for (const button of bar.querySelectorAll('button[data-pass]'))
        button.disabled = button.dataset.pass !== 'beauty' && !(picker.passes && picker.passes[button.dataset.pass]);
      if (picker.passes && !picker.passes[picker.pass] && picker.pass !== 'beauty') picker.pass = 'beauty';
      if (picker.passes && picker.passes.matte && picker.object > picker.passes.matte.objects.length) picker.object = 0;
      choose(picker.pass);
    },
    frame: () => draw(),
  });
})();
