// The review page's pass picker in a browser: `pace review SCENE --aov ...` of a small scene whose
// ball comes towards the camera, so that each frame's depth range differs from the sequence's.
// What each view should show is computed by pass_reference.py from the EXR frames read by
// OpenImageIO's Python binding (Cryptomatte decoded there by the specification), never by pace;
// what the page shows is read from its pass canvas (getImageData, which a tainted canvas refuses).
// `pace serve SCENE --aov ...` gets the same picker, with the same data, once its full-size frames
// are rendered. One scenario for every browser (pass_picker_test.mjs: Chromium, pass_picker_firefox_test.mjs).
import { mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { checks, run } from './browser.mjs';
import { startServe } from './serve_process.mjs';

const sleep = (ms) => new Promise((resolve) => setTimeout(resolve, ms));
const passList = 'depth,normal,motion,cryptomatte';
const noHit = [32, 48, 96];  // depth where nothing is hit, as docs/review.md gives it

export async function testPassPicker(driver, [pace, source]) {
  const work = mkdtempSync(join(tmpdir(), 'pace-passes-test-'));
  const { check, finish } = checks();
  const scene = join(source, 'tests/js/scenes/passes_ball.json');
  const url = run(pace, ['review', scene, '--aov', passList, '-o', join(work, 'review'), '--quiet']).trim();
  const frames = [1, 2, 3, 4];
  const exr = frames.map((f) => join(work, `review/frames/render.${String(f).padStart(4, '0')}.exr`));
  // --from the same frames: the same passes (the picker's data comes from the frames, whoever made them).
  const passesOf = (folder) => JSON.parse(readFileSync(join(work, folder, 'index.html'), 'utf8')
    .match(/id="review-data">(.*?)<\/script>/s)[1]).passes;
  run(pace, ['review', '--from', join(work, 'review/frames/render.####.exr'), '-o', join(work, 'from'), '--quiet']);
  check('--from the EXR frames gives the same passes', passesOf('from') !== null &&
    JSON.stringify(passesOf('from')) === JSON.stringify(passesOf('review')));
  const reference = JSON.parse(run('/usr/bin/python3', [join(source, 'tests/js/pass_reference.py'), ...exr],
    { maxBuffer: 64 << 20 }));

  // The scene tells a per-frame normalisation from the sequence's: frame 1's depths span less.
  const first = reference.frames[0];
  check('(the test scene: frame 1 spans less depth than the sequence)', first.depth_range[0] > reference.near + 1,
    JSON.stringify([first.depth_range, reference.near]));
  check('(  ... so normalising frame 1 by itself would differ)',
    first.depth.some((v, p) => v !== first.depth_per_frame[p]));
  check('(the test scene has pixels nothing hits)', first.depth.includes(0));

  const local = (address) => address.startsWith('file://') || address.startsWith('data:');
  const browser = await driver.launchBrowser();
  try {
    const { page, record } = await driver.watchedPage(browser, local);
    const inPage = (read, ...rest) => page.evaluate(read, rest);
    const text = (selector) => inPage(([s]) => document.querySelector(s).textContent, selector);
    const waitUntil = async (condition, timeoutMs) => {
      for (const start = Date.now(); Date.now() - start < timeoutMs; await sleep(25)) {
        if (await condition()) return true;
      }
      return false;
    };
    // The pass canvas once it shows `pass` of `frame`: its RGB per pixel (or the error reading it).
    const shownPixels = async (pass, frame) => {
      const drawn = await waitUntil(async () =>
        (await inPage(() => document.getElementById('pass-view').dataset.shown || '')).startsWith(`${pass}:${frame}:`), 5000);
      if (!drawn) return { error: `the pass view never showed ${pass} of frame ${frame}` };
      return inPage(() => {
        const view = document.getElementById('pass-view');
        try {
          const rgba = view.getContext('2d').getImageData(0, 0, view.width, view.height).data;
          const rgb = [];
          for (let p = 0; p < rgba.length; p += 4) rgb.push([rgba[p], rgba[p + 1], rgba[p + 2]]);
          return { rgb };
        } catch (error) {
          return { error: String(error) };
        }
      });
    };
    // Pixels whose RGB is not `expected(p)`: how many, and the first few.
    const differences = (shown, expected) => {
      if (shown.error) return shown.error;
      const wrong = [];
      shown.rgb.forEach((rgb, p) => {
        const want = expected(p);
        if (rgb.some((v, i) => v !== want[i])) wrong.push(`pixel ${p}: ${rgb} not ${want}`);
      });
      return wrong.length ? `${wrong.length} of ${shown.rgb.length} pixels differ: ${wrong.slice(0, 3).join('; ')}` : '';
    };
    const grey = (v) => [v, v, v];
    const clickPass = (name) => page.click(`#passes button[data-pass="${name}"]`);
    const goToFrame = async (index) => {
      await page.keyboard.press('Home');
      for (let i = 0; i < index; ++i) await page.keyboard.press('ArrowRight');
    };

    await page.goto(url);
    const ready = await waitUntil(async () => (await text('#status')) === 'ready', 20000);
    check('the page says ready', ready, await text('#status'));
    const offered = await inPage(() =>
      [...document.querySelectorAll('#passes button[data-pass]')].filter((b) => !b.disabled).map((b) => b.dataset.pass));
    check('the picker offers beauty, depth, motion, normal and matte', offered.join() === 'beauty,depth,motion,normal,matte',
      offered.join());

    // Depth: every pixel of every frame against the sequence-wide normalisation.
    await clickPass('depth');
    for (const [index, frame] of frames.entries()) {
      const expected = reference.frames[index].depth;
      await goToFrame(index);
      const wrong = differences(await shownPixels('depth', frame), (p) => (expected[p] === 0 ? noHit : grey(expected[p])));
      check(`depth of frame ${frame}: 1 + round(254 (far - Z) / (far - near)) of the whole sequence, blue where nothing is hit`,
        wrong === '', wrong);
    }
    check('  ... its caption gives the sequence\'s range', (await text('#pass-label')).includes(
      String(Number(reference.near.toPrecision(4)))), await text('#pass-label'));

    await clickPass('motion');
    for (const [index, frame] of frames.entries()) {
      await goToFrame(index);
      const wrong = differences(await shownPixels('motion', frame), (p) => grey(reference.frames[index].motion[p]));
      check(`motion of frame ${frame}: round(255 |motion| / the sequence's greatest)`, wrong === '', wrong);
    }

    await clickPass('normal');
    await goToFrame(1);
    {
      const [x, y, z] = reference.frames[1].normal;
      const wrong = differences(await shownPixels('normal', 2), (p) => [x[p], y[p], z[p]]);
      check('normal of frame 2: round(255 (0.5 + 0.5 N))', wrong === '', wrong);
    }

    // Matte: the object under the pointer, its coverage as the EXR's Cryptomatte ranks hold it.
    await clickPass('matte');
    const pointAt = async (pixel) => {
      const box = await inPage(() => {
        const r = document.getElementById('pass-view').getBoundingClientRect();
        return { x: r.x, y: r.y, width: r.width, height: r.height };
      });
      const { width, height } = reference;
      await page.mouse.move(box.x + ((pixel % width) + 0.5) * (box.width / width),
        box.y + (Math.floor(pixel / width) + 0.5) * (box.height / height));
    };
    for (const [index, name] of [[0, 'ball'], [0, 'floor'], [2, 'floor'], [2, 'ball']]) {
      await goToFrame(index);
      await pointAt(reference.frames[index].inside[name]);
      const named = await waitUntil(async () => (await text('#pass-label')) === `matte: ${name}`, 5000);
      check(`pointing at the ${name} in frame ${frames[index]} names it`, named, await text('#pass-label'));
      const coverage = reference.frames[index].matte[name];
      const wrong = differences(await shownPixels('matte', frames[index]), (p) => grey(coverage[p]));
      check(`  ... and shows its matte: round(255 coverage) from the CryptoObject ranks`, wrong === '', wrong);
    }

    await clickPass('beauty');
    check('beauty hides the pass view: the frame itself shows',
      await inPage(() => document.getElementById('pass-view').hidden));

    check('no console errors', record.consoleErrors.length === 0, record.consoleErrors.join(' | '));
    check('no page errors', record.pageErrors.length === 0, record.pageErrors.join(' | '));
    check('nothing leaves file://, and no EXR is read by the page',
      record.refused.length === 0 && record.requests.every(local) && !record.requests.some((u) => u.endsWith('.exr')),
      record.requests.join(' '));

    // pace serve: the same passes, from its own full-size frames, and the same views.
    const serve = startServe(pace, [scene, '--port', '0', '--aov', passList], work);
    process.on('exit', serve.kill);
    const printed = await waitUntil(() => /http:\/\/\S+\//.test(serve.out), 30000);
    check('pace serve --aov starts', printed, serve.err);
    if (printed) {
      const origin = serve.out.match(/http:\/\/\S+\//)[0].replace(/\/$/, '');
      const served = await driver.watchedPage(browser, (address) => address.startsWith(origin) || address.startsWith('data:'));
      await served.page.goto(`${origin}/`);
      const livePasses = () => served.page.evaluate(() => JSON.stringify(window.paceReview.data().passes));
      const arrived = await waitUntil(async () => (await livePasses()) !== 'null', 30000);
      check('pace serve --aov: the page gets the passes once the full-size frames are rendered', arrived);
      check('  ... the same passes as pace review makes of the same scene',
        (await livePasses()) === JSON.stringify(passesOf('review')));
      await served.page.click('#passes button[data-pass="depth"]');
      const drawn = await waitUntil(async () => (await served.page.evaluate(() =>
        document.getElementById('pass-view').dataset.shown || '')).startsWith('depth:1:'), 5000);
      check('  ... and shows them: depth of frame 1', drawn);
      check('  ... without console errors', served.record.consoleErrors.length === 0, served.record.consoleErrors.join(' | '));
      serve.server.kill('SIGINT');
      await Promise.race([serve.exited, sleep(15000)]);
    }
  } finally {
    await browser.close();
  }
  rmSync(work, { recursive: true, force: true });
  finish();
}
