// `pace serve` in a browser: the page follows edits of the scene file and of a mesh it names
// without reloading; a broken edit shows the one-line error and keeps the last frames; Ctrl-C
// (SIGINT) stops the server cleanly. Colours are checked against closed forms (ambient light 1: a
// pixel is the sRGB encoding of the albedo) and whole pictures against `pace render`'s EXR
// converted by oiiotool. One scenario for every browser (serve_page_test.mjs: Chromium,
// serve_firefox_test.mjs: Firefox), touching the page only through what playwright's and
// puppeteer's pages share (goto, evaluate) and the browser module's `shoot`, as
// review_page_checks.mjs does.
import { mkdirSync, mkdtempSync, readdirSync, readFileSync, renameSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { checks, idiff, run } from './browser.mjs';
import { startServe } from './serve_process.mjs';

// Runs every check on `pace serve`'s page in the browser of `driver` (chromium.mjs, firefox.mjs:
// launchBrowser, watchedPage). `args`: PACE SOURCE_DIR.
export async function testServePage(driver, [pace, source]) {
  const work = mkdtempSync(join(tmpdir(), 'pace-serve-test-'));
  const serverTemp = join(work, 'tmp');  // pace serve's TMPDIR: its frames live there, and must go
  mkdirSync(serverTemp);
  const { check, finish } = checks();

  // The review scene plus a 1×1 tile (an OBJ mesh) raised over the floor's top-left corner.
  const tile = (x) => `v ${x - 0.5} 0.5 -2.5\nv ${x + 0.5} 0.5 -2.5\nv ${x + 0.5} 0.5 -1.5\nv ${x - 0.5} 0.5 -1.5\nf 1 2 3\nf 1 3 4\n`;
  const base = JSON.parse(readFileSync(join(source, 'tests/js/scenes/review_ball.json'), 'utf8'));
  base.objects.push({ name: 'tile', shape: 'mesh', file: 'tile.obj', color: [0.9, 0.8, 0.1] });
  const sceneWith = (floor) => {
    const scene = structuredClone(base);
    scene.objects[0].color = floor;
    return `${JSON.stringify(scene, null, 1)}\n`;
  };
  const sceneFile = join(work, 'scene.json');
  writeFileSync(join(work, 'tile.obj'), tile(-4));
  writeFileSync(sceneFile, sceneWith([0.2, 0.3, 0.6]));

  // Pixels in the 96×64 top view (8 pixels per unit, x right, −z up): the floor, the tile.
  const floorPixel = [48, 10];
  const tilePixel = [16, 16];
  const srgb8 = (v) => Math.round(255 * (v <= 0.0031308 ? 12.92 * v : 1.055 * v ** (1 / 2.4) - 0.055));
  const expected = (albedo) => albedo.map(srgb8);

  const serve = startServe(pace, [sceneFile, '--port', '0', '--frames', '1-12'], serverTemp);
  const { server, exited, kill: killServer } = serve;
  // Should the test end early (the browser not installed: exit 77), the server and the folder go too.
  process.on('exit', () => {
    killServer();
    rmSync(work, { recursive: true, force: true });
  });

  const waitFor = async (what, condition, timeoutMs) => {
    const start = Date.now();
    for (;;) {
      const value = await condition();
      if (value) return Date.now() - start;
      if (Date.now() - start > timeoutMs) throw new Error(`timed out after ${timeoutMs} ms waiting for ${what}`);
      await new Promise((r) => setTimeout(r, 100));
    }
  };

  let browser;
  try {
    await waitFor('pace serve to print its URL', () => /http:\/\/\S+\//.test(serve.out), 30000);
    const url = serve.out.match(/http:\/\/\S+\//)[0];
    check('pace serve listens on 127.0.0.1 by default', url.startsWith('http://127.0.0.1:'), url);
    const origin = url.replace(/\/$/, '');

    browser = await driver.launchBrowser();
    const served = (u) => u.startsWith(`${origin}/`) || u.startsWith('data:');
    const { page, record, shoot } = await driver.watchedPage(browser, served);
    let shot = 0;
    const screenshot = async () => {
      const file = join(work, `shot${shot++}.png`);
      await shoot('#picture', file);
      return file;
    };
    // One pixel of a PNG file as 8-bit values, decoded by the browser in a page of its own (a data:
    // URL, so the canvas may be read), apart from the page under test.
    const decoder = await browser.newPage();
    // The page under test in front again: Firefox throttles a background tab's timers and paints
    // more the longer it stays there, and its screenshots wait for them.
    await page.bringToFront();
    const pixel = (file, [x, y]) => decoder.evaluate(async ({ png, x, y }) => {
      const image = new Image();
      image.src = `data:image/png;base64,${png}`;
      await image.decode();
      const canvas = new OffscreenCanvas(image.width, image.height);
      const context = canvas.getContext('2d');
      context.drawImage(image, 0, 0);
      return Array.from(context.getImageData(x, y, 1, 1).data.slice(0, 3));
    }, { png: readFileSync(file).toString('base64'), x, y });
    const near = (a, b) => a.every((v, i) => Math.abs(v - b[i]) <= 1);
    const status = () => page.evaluate(() => document.getElementById('status').textContent);
    // The page shows `albedo` at `where` once the server says ready.
    const showing = (where, albedo) => async () =>
      (await status()) === 'ready' && near(await pixel(await screenshot(), where), expected(albedo));
    // Frame 1 of the scene as it is on disk, as `pace render` draws it: its EXR's RGB (the frame as
    // seen, background included) converted to sRGB by oiiotool.
    const reference = (name) => {
      const pattern = join(work, `${name}.####.exr`);
      run(pace, ['render', sceneFile, '--frames', '1', '-o', pattern, '--quiet']);
      const png = join(work, `${name}.png`);
      run('oiiotool', [pattern.replace('####', '0001'), '--ch', 'R,G,B', '--colorconvert', 'linear', 'sRGB', '-d', 'uint8',
        '-o', png]);
      return png;
    };

    await page.goto(url);
    await waitFor('the first render', showing(floorPixel, [0.2, 0.3, 0.6]), 30000);
    check('the page shows the scene: floor colour as the closed form says', true);
    check('  ... and the tile', near(await pixel(await screenshot(), tilePixel), expected([0.9, 0.8, 0.1])));
    let compared = idiff(await screenshot(), reference('first'));
    check('  ... the whole picture as `pace render` draws it', compared.code === 0, compared.out);
    await page.evaluate(() => { window.paceTestSameDocument = true; });
    const statuses = () => page.evaluate(() => window.paceTestStatuses);
    await page.evaluate(() => {
      window.paceTestStatuses = [];
      const element = document.getElementById('status');
      new MutationObserver(() => window.paceTestStatuses.push(element.textContent))
        .observe(element, { childList: true, characterData: true, subtree: true });
    });

    // Edit the floor's colour in place.
    writeFileSync(sceneFile, sceneWith([0.6, 0.3, 0.2]));
    let latency = await waitFor('the new colour', showing(floorPixel, [0.6, 0.3, 0.2]), 20000);
    check(`an edited colour shows without a reload (${(latency / 1000).toFixed(1)} s after the edit)`,
      await page.evaluate(() => window.paceTestSameDocument === true));
    compared = idiff(await screenshot(), reference('edited'));
    check('  ... the whole picture as `pace render` draws the edited scene', compared.code === 0, compared.out);
    const seen = await statuses();
    check('  ... the status said "rendering n/N" and then "ready"', seen.some((s) => /^rendering \d+\/12/.test(s)) &&
      seen[seen.length - 1] === 'ready', JSON.stringify(seen));
    const passes = serve.err.match(/pace serve: 12 frames at \d+x\d+.*/g) || [];
    check('  ... rendered at a quarter size first, then full', passes.length >= 4 &&
      /at 24x16, 1 samples \(quarter size\)/.test(passes[passes.length - 2]) && /at 96x64, 1 samples:/.test(passes[passes.length - 1]),
      JSON.stringify(passes));

    // Edit the mesh the scene names: the tile moves away, the floor shows where it was.
    writeFileSync(join(work, 'tile.obj'), tile(4));
    latency = await waitFor('the moved tile', showing(tilePixel, [0.6, 0.3, 0.2]), 20000);
    check(`an edited mesh shows too (${(latency / 1000).toFixed(1)} s)`, true);

    // A broken edit, saved the way many editors save: a new file renamed over the old one.
    const good = await screenshot();
    writeFileSync(`${sceneFile}.new`, '{"fps": 24,,}\n');
    renameSync(`${sceneFile}.new`, sceneFile);
    await waitFor('the error', async () => (await status()).startsWith('error:'), 20000);
    const error = await status();
    check('a broken scene shows its one-line error, naming file, line and column',
      !error.includes('\n') && /scene\.json:1:\d+: invalid JSON/.test(error), error);
    compared = idiff(await screenshot(), good);
    check('  ... and keeps the last good frames', compared.code === 0, compared.out);

    // Mended: it renders again.
    writeFileSync(sceneFile, sceneWith([0.2, 0.3, 0.6]));
    await waitFor('the mended scene', showing(floorPixel, [0.2, 0.3, 0.6]), 20000);
    check('a mended scene renders again', (await status()) === 'ready');
    check('  ... still without a reload', await page.evaluate(() => window.paceTestSameDocument === true));

    check('no console errors', record.consoleErrors.length === 0, record.consoleErrors.join(' | '));
    check('no page errors', record.pageErrors.length === 0, record.pageErrors.join(' | '));
    // A page without an icon of its own makes the browser ask the server for /favicon.ico: a 404.
    const icon = await page.evaluate(() => document.querySelector('link[rel~="icon"]')?.getAttribute('href') ?? '');
    check('the page brings its own icon, inline, and nothing asks for /favicon.ico', icon.startsWith('data:') &&
      !record.requests.some((url) => new URL(url).pathname === '/favicon.ico'), icon || 'no icon');
    check(`no request leaves ${origin}`, record.refused.length === 0 && record.requests.every(served),
      record.refused.join(' '));
    await browser.close();
    browser = undefined;

    // Ctrl-C.
    server.kill('SIGINT');
    const ended = await Promise.race([exited, new Promise((r) => setTimeout(() => r(null), 15000))]);
    check('SIGINT stops pace serve with exit code 0', ended !== null && ended.code === 0, JSON.stringify(ended));
    check('  ... saying so', /pace serve: stopped\n$/.test(serve.err), serve.err.slice(-200));
    check('  ... and leaves no frames behind', readdirSync(serverTemp).length === 0, readdirSync(serverTemp).join(' '));
  } catch (error) {
    check('the test ran to its end', false, `${error.message}\n--- pace serve's stderr:\n${serve.err}`);
  } finally {
    if (browser) await browser.close();
    killServer();
    rmSync(work, { recursive: true, force: true });
  }
  finish();
}
