// The timing editor of `pace serve`'s page in a browser, driven by the mouse and keyboard as a
// person would: a knot dragged (the file, the knot's data-fraction and the table's cv checked
// against `pace speed` on the saved file), a double-click and Delete, every preset (then `pace
// speed --check-uniform 1e-3` on the file after constant speed), undo back to the file's original
// JSON (a timing key that was absent included), redo, and an invalid edit (the server's error in
// #status, the file unchanged byte for byte). Expected values come from the file as read by
// Node's own JSON parser and from `pace speed`, never from the page. One scenario for every browser
// (timing_page_test.mjs: Chromium, timing_firefox_test.mjs: Firefox).
// With PACE_TIMING_SCREENSHOT=FILE it also saves the page mid-drag there (docs/review-timing.png).
import { mkdirSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { checks, run } from './browser.mjs';
import { startServe } from './serve_process.mjs';

export async function testTimingPage(driver, [pace, source]) {
  const work = mkdtempSync(join(tmpdir(), 'pace-timing-test-'));
  const serverTemp = join(work, 'tmp');
  mkdirSync(serverTemp);
  const { check, finish } = checks();

  // The review scene (a ball on a parametric path) and a second path object with no timing key.
  const scene = JSON.parse(readFileSync(join(source, 'tests/js/scenes/review_ball.json'), 'utf8'));
  scene.objects.push({ name: 'slider', shape: 'sphere', radius: 0.4, color: [0.2, 0.8, 0.3],
    position: { path: { type: 'catmull-rom', points: [[-4, 0, 2.2], [0, 0, 2.6], [4, 0, 2.2]] } } });
  // A named timing u(t) turning a box: its own editor mode.
  scene.timings = { turn: { knots: [[1, 1], [12, 6], [24, 24]], slopes: 'monotone' } };
  scene.objects.push({ name: 'turner', shape: 'box', size: [0.6, 0.6, 0.6], position: [3, 0, -2],
    rotation: { type: 'hinge', axis: [0, 1, 0], timing: 'turn', angle: { knots: [[1, 0], [24, 90]] } } });
  const sceneFile = join(work, 'scene.json');
  const originalText = `${JSON.stringify(scene, null, 1)}\n`;
  writeFileSync(sceneFile, originalText);
  const fileJson = () => JSON.parse(readFileSync(sceneFile, 'utf8'));
  const ballTiming = () => fileJson().objects[1].position.timing;

  const serve = startServe(pace, [sceneFile, '--port', '0'], serverTemp);
  const killServer = serve.kill;
  process.on('exit', () => {
    killServer();
    rmSync(work, { recursive: true, force: true });
  });

  const waitFor = async (what, condition, timeoutMs = 30000) => {
    const start = Date.now();
    for (;;) {
      if (await condition()) return Date.now() - start;
      if (Date.now() - start > timeoutMs) throw new Error(`timed out after ${timeoutMs} ms waiting for ${what}`);
      await new Promise((r) => setTimeout(r, 50));
    }
  };

  let browser;
  try {
    await waitFor('pace serve to print its URL', () => /http:\/\/\S+\//.test(serve.out));
    const url = serve.out.match(/http:\/\/\S+\//)[0];
    const origin = url.replace(/\/$/, '');
    browser = await driver.launchBrowser();
    // (a let: the asset's page at the end is another, allowed only its own server)
    let { page, record } = await driver.watchedPage(browser, (u) => u.startsWith(`${origin}/`) || u.startsWith('data:'));
    const inPage = (f, ...args) => page.evaluate(f, args);
    const status = () => inPage(() => document.getElementById('status').textContent);
    const ready = async () => (await status()) === 'ready';
    const knots = () => inPage(() => [...document.querySelectorAll('#timing [data-knot]')].map((k) => ({
      index: Number(k.dataset.knot), frame: Number(k.dataset.frame), fraction: Number(k.dataset.fraction),
      box: (({ x, y, width, height }) => ({ x, y, width, height }))(k.getBoundingClientRect()),
    })));
    const box = (selector) => inPage(([s]) => {
      const { x, y, width, height } = document.querySelector(s).getBoundingClientRect();
      return { x, y, width, height };
    }, selector);
    const centre = (b) => [b.x + b.width / 2, b.y + b.height / 2];
    // The x of frame f on #timing, from its own axis: the first and last knots sit at the ends.
    const speedOf = (file, name) =>
      JSON.parse(run(pace, ['speed', file, '--json', '--object', name])).objects[0];

    await page.goto(url);
    await waitFor('the first render', ready);
    await page.evaluate(() => {
      window.paceTestStatuses = [];
      const element = document.getElementById('status');
      new MutationObserver(() => window.paceTestStatuses.push(element.textContent))
        .observe(element, { childList: true, characterData: true, subtree: true });
    });
    const statusesSince = async () => {
      const seen = await inPage(() => window.paceTestStatuses.splice(0));
      return seen;
    };

    // The panel: object picker, graph, speed and presets in view together.
    const options = await inPage(() => [...document.querySelectorAll('#timing-object option')].map((o) => o.value));
    check('#timing-object lists the path objects', options.includes('object:ball') && options.includes('object:slider'),
      JSON.stringify(options));
    const viewport = await inPage(() => ({ width: window.innerWidth, height: window.innerHeight }));
    const inView = async (selector) => {
      const b = await box(selector);
      return b.width > 0 && b.x >= 0 && b.y >= 0 && b.x + b.width <= viewport.width && b.y + b.height <= viewport.height;
    };
    const allInView = (await Promise.all(['#timing', '#timing-speed', '#timing-object', '[data-preset="parametric"]',
      '[data-preset="constant-speed"]'].map(inView))).every(Boolean);
    check(`the graph, its speed, the picker and the presets are in view together (${viewport.width}×${viewport.height})`,
      allInView);
    let shown = await knots();
    check('a parametric timing shows the knots its conversion makes, its two ends at least',
      shown.length >= 2 && shown[0].frame === 1 && shown[shown.length - 1].frame === 24, JSON.stringify(shown.map((k) => [k.frame, k.fraction])));

    // ---- drag a knot ----
    const target = shown.length > 2 ? 1 : 0;
    const before = shown[target];
    const [kx, ky] = centre(before.box);
    await statusesSince();
    await page.mouse.move(kx, ky);
    await page.mouse.down();
    for (let step = 1; step <= 6; ++step) await page.mouse.move(kx + 2 * step, ky - 5 * step);
    if (process.env.PACE_TIMING_SCREENSHOT) await page.screenshot({ path: process.env.PACE_TIMING_SCREENSHOT });
    await page.mouse.up();
    await waitFor('the dragged timing to render', ready);
    const seenDrag = await statusesSince();
    const firstReady = seenDrag.indexOf('ready');
    const distinct = seenDrag.filter((s, i) => i === 0 || s !== seenDrag[i - 1]);
    check('#status left "ready" while the edit was sent and rendered, then came back',
      firstReady > 0 && seenDrag.slice(firstReady).every((s) => s === 'ready'), JSON.stringify(distinct));
    let timing = ballTiming();
    shown = await knots();
    check('the drag wrote distance-time knots to the file', timing && timing.type === 'distance-time' &&
      timing.knots.length === shown.length, JSON.stringify(timing));
    check('  ... the dragged knot moved up (further along at its frame)', shown[target].fraction > before.fraction ||
      target === 0, `${before.fraction} -> ${shown[target].fraction}`);
    check('  ... and data-frame / data-fraction are the file\'s knots',
      shown.every((k, i) => k.frame === timing.knots[i][0] && k.fraction === timing.knots[i][1]),
      JSON.stringify({ page: shown.map((k) => [k.frame, k.fraction]), file: timing.knots }));
    check('  ... distances stay monotone', timing.knots.every((k, i) => i === 0 || k[1] >= timing.knots[i - 1][1]));
    const speed = speedOf(sceneFile, 'ball');
    const cvCell = await inPage(() => document.querySelectorAll('#speed-table tr[data-object="ball"] td')[4].textContent);
    check('  ... the table\'s cv is pace speed\'s on the saved file', cvCell === speed.summary.cv.toFixed(4),
      `${cvCell} vs ${speed.summary.cv}`);

    // ---- every preset ----
    const presets = {
      'constant-speed': { type: 'constant-speed' },
      'ease-in-out': { type: 'ease-in-out', ease: 'sine' },
      'ease-in': { type: 'ease-in-out', ease: 'constant-acceleration', ease_in: 1, ease_out: 0 },
      'ease-out': { type: 'ease-in-out', ease: 'constant-acceleration', ease_in: 0, ease_out: 1 },
      parametric: { type: 'parametric' },
    };
    for (const [name, value] of Object.entries(presets)) {
      await page.mouse.click(...centre(await box(`[data-preset="${name}"]`)));
      await waitFor(`the ${name} preset`, async () => (await ready()) &&
        JSON.stringify(ballTiming()) === JSON.stringify(value));
      check(`preset ${name} writes ${JSON.stringify(value)}`, true);
    }
    await page.mouse.click(...centre(await box('[data-preset="constant-speed"]')));
    await waitFor('constant speed again', async () => (await ready()) && ballTiming().type === 'constant-speed');
    let uniform = 0;
    try { run(pace, ['speed', sceneFile, '--object', 'ball', '--check-uniform', '1e-3']); } catch (error) { uniform = error.status; }
    check('after constant-speed, pace speed --check-uniform 1e-3 passes on the file', uniform === 0, uniform);

    // ---- a double-click adds a knot on the curve, Delete removes it ----
    shown = await knots();
    const graph = await box('#timing');
    const xFirst = centre(shown[0].box)[0];
    const xLast = centre(shown[shown.length - 1].box)[0];
    const x12 = xFirst + ((12 - 1) / 23) * (xLast - xFirst);
    if (page.mouse.dblclick) await page.mouse.dblclick(x12, graph.y + graph.height / 2);
    else await page.mouse.click(x12, graph.y + graph.height / 2, { count: 2, clickCount: 2 });
    await waitFor('the added knot', async () => (await ready()) && (ballTiming().knots || []).length === 3);
    shown = await knots();
    check('a double-click adds a knot at that frame, on the curve (constant speed: 11/23)',
      shown.length === 3 && shown[1].frame === 12 && Math.abs(shown[1].fraction - 11 / 23) < 1e-3,
      JSON.stringify(shown.map((k) => [k.frame, k.fraction])));
    await page.mouse.click(...centre(shown[1].box));
    await page.keyboard.press('Delete');
    await waitFor('the removed knot', async () => (await ready()) && (ballTiming().knots || []).length === 2);
    check('Delete removes the selected knot', (await knots()).length === 2);

    // ---- another object, picked by its table row; a preset on a timing that was absent ----
    await page.mouse.click(...centre(await box('#speed-table tr[data-object="slider"] td:nth-child(2)')));
    await waitFor('the slider in the editor', async () =>
      (await inPage(() => document.getElementById('timing-object').value)) === 'object:slider' && (await knots()).length >= 2);
    check('a click on a table row picks that object for the editor', true);
    await page.mouse.click(...centre(await box('[data-preset="ease-in-out"]')));
    await waitFor('the slider eased', async () => (await ready()) && fileJson().objects[2].position.timing?.ease === 'sine');
    // Chords key by key: puppeteer's press() takes one key only.
    const chord = async (modifiers, key) => {
      for (const m of modifiers) await page.keyboard.down(m);
      await page.keyboard.press(key);
      for (const m of modifiers.slice().reverse()) await page.keyboard.up(m);
    };
    await chord(['Control'], 'z');
    await waitFor('the undone ease', async () => (await ready()) && !('timing' in fileJson().objects[2].position));
    check('Ctrl+Z takes the timing key away again (it was absent)', true);
    await chord(['Control', 'Shift'], 'Z');
    await waitFor('the redone ease', async () => (await ready()) && fileJson().objects[2].position.timing?.ease === 'sine');
    check('Ctrl+Shift+Z redoes it', true);

    // ---- undo everything: the file's original JSON value ----
    for (let n = 0; n < 40 && !(await inPage(() => document.getElementById('undo').disabled)); ++n) {
      await page.mouse.click(...centre(await box('#undo')));
      await waitFor('an undo', async () => ready());
      await new Promise((r) => setTimeout(r, 100));
      await waitFor('an undo', async () => ready());
    }
    check('undoing every edit gives back the original JSON value exactly',
      JSON.stringify(fileJson()) === JSON.stringify(JSON.parse(originalText)), JSON.stringify(fileJson().objects.slice(1)));

    // ---- the speed table: sort, filter, a box per row showing its curve, a colour each ----
    const rows = () => inPage(() => [...document.querySelectorAll('#speed-table tr[data-object]')].map((tr) => tr.dataset.object));
    const lengths = Object.fromEntries(JSON.parse(run(pace, ['speed', sceneFile, '--json'])).objects.map((o) => [o.name, o.length]));
    const byLength = Object.keys(lengths).sort((a, b) => lengths[b] - lengths[a]);
    check('the table lists the longest path first by default', JSON.stringify(await rows()) === JSON.stringify(byLength),
      JSON.stringify({ page: await rows(), byLength }));
    await page.mouse.click(...centre(await box('#speed-table th[data-sort="object"]')));
    check('  ... a click on the object header sorts by name', JSON.stringify(await rows()) ===
      JSON.stringify(Object.keys(lengths).sort()), JSON.stringify(await rows()));
    await page.mouse.click(...centre(await box('#speed-filter')));
    await page.keyboard.type('sli');
    check('  ... the filter keeps the names that contain its text', JSON.stringify(await rows()) === '["slider"]',
      JSON.stringify(await rows()));
    const curves = () => inPage(() => document.querySelectorAll('#speed-graph polyline').length);
    const curvesBefore = await curves();
    await page.mouse.click(...centre(await box('#speed-table tr[data-object="slider"] input.show-curve')));
    check('  ... its row\'s box hides the curve', (await curves()) === curvesBefore - 1, `${curvesBefore} -> ${await curves()}`);
    await page.mouse.click(...centre(await box('#speed-table tr[data-object="slider"] input.show-curve')));
    check('  ... and shows it again', (await curves()) === curvesBefore);
    const colours = await inPage(() => [...document.querySelectorAll('#speed-graph polyline')].map((p) => p.getAttribute('stroke')));
    check('each curve has its own colour', new Set(colours).size === colours.length && colours.length >= 2, JSON.stringify(colours));
    for (let n = 0; n < 3; ++n) await page.keyboard.press('Backspace');

    // ---- a named timing: u against frame, knots dragged likewise, no presets ----
    await inPage(() => {
      const picker = document.getElementById('timing-object');
      picker.value = 'named:turn';
      picker.dispatchEvent(new Event('change'));
    });
    await waitFor('the named timing in the editor', async () => (await inPage(() =>
      document.querySelectorAll('#timing [data-u]').length)) === 3);
    check('a named timing shows its knots as u (data-u), the presets off', await inPage(() =>
      [...document.querySelectorAll('#timing-presets button')].every((b) => b.disabled)));
    const uKnot = await inPage(() => {
      const { x, y, width, height } = document.querySelector('#timing [data-knot="1"]').getBoundingClientRect();
      return { x, y, width, height };
    });
    const [ux, uy] = centre(uKnot);
    await page.mouse.move(ux, uy);
    await page.mouse.down();
    for (let step = 1; step <= 4; ++step) await page.mouse.move(ux, uy - 6 * step);
    await page.mouse.up();
    await waitFor('the dragged named timing', async () => (await ready()) && fileJson().timings.turn.knots[1][1] > 6);
    const turn = fileJson().timings.turn;
    const shownU = await inPage(() => Number(document.querySelector('#timing [data-knot="1"]').dataset.u));
    check('dragging its knot up rewrites timings.turn in the file, its other keys kept',
      turn.slopes === 'monotone' && Math.abs(turn.knots[1][0] - 12) < 0.5 && turn.knots[1][1] === shownU,
      JSON.stringify({ turn, shownU }));
    const others = fileJson();
    delete others.timings;
    const originalOthers = JSON.parse(originalText);
    delete originalOthers.timings;
    check('  ... and nothing else in the file', JSON.stringify(others) === JSON.stringify(originalOthers));
    await inPage(() => {
      const picker = document.getElementById('timing-object');
      picker.value = 'object:ball';
      picker.dispatchEvent(new Event('change'));
    });
    await waitFor('the ball in the editor again', async () => (await inPage(() =>
      document.querySelectorAll('#timing [data-fraction]').length)) >= 2);

    // (before the invalid edit below, whose 400 the browser logs as an error)
    check('no console errors', record.consoleErrors.length === 0, record.consoleErrors.join(' | '));
    check('no page errors', record.pageErrors.length === 0, record.pageErrors.join(' | '));
    // ---- an invalid edit ----
    const untouched = readFileSync(sceneFile);
    await inPage(() => window.paceTimingEditor.edit({ type: 'distance-time', knots: [[1, 0], [12, 0.8], [24, 0.5]] }));
    await waitFor('the error', async () => (await status()).startsWith('error:'));
    const error = await status();
    check('an invalid edit shows the server\'s one-line error in #status, naming the pointer',
      /\/objects\/\d+\/position\/timing/.test(error) && !error.includes('\n'), error);
    check('  ... and the file is unchanged, byte for byte', readFileSync(sceneFile).equals(untouched));

    // ---- a glTF asset: the same panel writes a retimed copy beside it ----
    const assets = join(work, 'assets');
    mkdirSync(assets);
    const asset = join(assets, 'retime.glb');
    writeFileSync(asset, readFileSync(join(source, 'tests/gltf/assets/retime.glb')));
    const assetServe = startServe(pace, [asset, '--port', '0'], serverTemp);
    await waitFor('the asset server', () => /http:\/\/\S+\//.test(assetServe.out));
    const assetUrl = assetServe.out.match(/http:\/\/\S+\//)[0];
    ({ page, record } = await driver.watchedPage(browser, (u) => u.startsWith(assetUrl) || u.startsWith('data:')));
    await page.goto(assetUrl);
    await waitFor('the asset page', ready);
    await inPage(() => {
      const picker = document.getElementById('timing-object');
      picker.value = 'object:slider';
      picker.dispatchEvent(new Event('change'));
    });
    await waitFor('the node in the editor', async () => (await knots()).length >= 2);
    check('an asset\'s node shows its knots, and the name of the copy to write',
      (await inPage(() => document.getElementById('retime-output').value)) === 'retime.retimed.glb');
    await page.mouse.click(...centre(await box('[data-preset="constant-speed"]')));
    await waitFor('the retimed copy', async () => (await inPage(() =>
      document.getElementById('timing-mode').textContent)).startsWith('wrote retime.retimed.glb'));
    let copyUniform = 0;
    try {
      run(pace, ['speed', join(assets, 'retime.retimed.glb'), '--object', 'slider', '--check-uniform', '1e-4']);
    } catch (error) { copyUniform = error.status; }
    check('  ... the constant-speed preset writes it: pace speed --check-uniform 1e-4 passes on the copy',
      copyUniform === 0, copyUniform);
    check('  ... and the asset is untouched',
      readFileSync(asset).equals(readFileSync(join(source, 'tests/gltf/assets/retime.glb'))));
    check('  ... with no console or page errors', record.consoleErrors.length === 0 && record.pageErrors.length === 0,
      [...record.consoleErrors, ...record.pageErrors].join(' | '));
    assetServe.kill();
  } catch (error) {
    check('the test ran to its end', false, `${error.message}\n--- pace serve's stderr:\n${serve.err.slice(-1500)}`);
  } finally {
    if (browser) await browser.close();
    killServer();
    rmSync(work, { recursive: true, force: true });
  }
  finish();
}
