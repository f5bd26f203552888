// `pace review` in a browser, used as a person would: keys, the scrubber, playback, the speed
// graph, the golden A/B, the onion skin. Expected pictures are the frames' EXR files made into
// pictures by OpenImageIO's oiiotool, compared with screenshots by OpenImageIO's idiff, never by
// the page's own code. One scenario for every browser (review_page_test.mjs: Chromium,
// review_firefox_test.mjs: Firefox): it touches the page only through what playwright's and
// puppeteer's pages share (goto, keyboard, mouse, evaluate) and the browser module's `shoot`.
import { existsSync, mkdirSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { checks, idiff, run } from './browser.mjs';

const frames = 24;
const sleep = (ms) => new Promise((resolve) => setTimeout(resolve, ms));

// Runs every check on `pace review`'s page in the browser of `driver` (chromium.mjs, firefox.mjs:
// launchBrowser, watchedPage). `args`: PACE SOURCE_DIR.
export async function testReviewPage(driver, [pace, source]) {
  const work = mkdtempSync(join(tmpdir(), 'pace-review-test-'));
  const { check, finish } = checks();

  // Golden frames (EXR, so the review renders and compares EXR): frames 1-12 of the scene itself,
  // 13-24 of the scene with the ball's colour changed.
  const scene = join(source, 'tests/js/scenes/review_ball.json');
  const fps = JSON.parse(readFileSync(scene, 'utf8')).fps;  // frames per second, the scene's own
  const changed = join(work, 'review_ball_green.json');
  writeFileSync(changed, readFileSync(scene, 'utf8').replace('"color": [0.9, 0.3, 0.1]', '"color": [0.1, 0.8, 0.2]'));
  const golden = join(work, 'golden/ball.####.exr');
  run(pace, ['render', scene, '--frames', '1-12', '-o', golden, '--quiet']);
  run(pace, ['render', changed, '--frames', '13-24', '-o', golden, '--quiet']);

  const printed = run(pace, ['review', scene, '-o', join(work, 'review'), '--golden', golden, '--quiet']);
  const lines = printed.trim().split('\n');
  check('pace review prints one line: the file:// URL of index.html', lines.length === 1 &&
    lines[0] === `file://${join(work, 'review/index.html')}`, printed);

  // What a frame should look like, made by oiiotool from an EXR: its RGB (the frame as seen, the
  // background included), opaque, sRGB-encoded. The review's own render, and the golden frames.
  const numbered = (f) => String(f).padStart(4, '0');
  const asSeen = (exr, name) => {
    const png = join(work, `expected/${name}.png`);
    mkdirSync(join(work, 'expected'), { recursive: true });
    if (!existsSync(png)) run('oiiotool', [exr, '--ch', 'R,G,B', '--colorconvert', 'linear', 'sRGB', '-d', 'uint8', '-o', png]);
    return png;
  };
  const frame = (f) => asSeen(join(work, `review/frames/render.${numbered(f)}.exr`), `frame.${numbered(f)}`);
  const goldenFrame = (f) => asSeen(join(work, `golden/ball.${numbered(f)}.exr`), `golden.${numbered(f)}`);
  // Per-channel maxima that oiiotool --printstats reports for the image an expression makes.
  const oiiotoolStats = (args) => run('oiiotool', [...args, '--printstats']);
  const maxima = (stats) => stats.match(/Stats Max: ([^(]*)/)[1].trim().split(/\s+/).map(Number);

  const local = (url) => url.startsWith('file://') || url.startsWith('data:');
  const browser = await driver.launchBrowser();
  try {
    const { page, record, shoot, seesFileRequests } = await driver.watchedPage(browser, local);
    // What the page shows, read from the DOM as it is.
    const inPage = (read, selector, ...rest) => page.evaluate(read, [selector, ...rest]);
    const text = (selector) => inPage(([s]) => document.querySelector(s).textContent, selector);
    const attribute = (selector, name) => inPage(([s, n]) => document.querySelector(s).getAttribute(n), selector, name);
    const visible = (selector) => inPage(([s]) => document.querySelector(s).checkVisibility(), selector);
    const count = (selector) => inPage(([s]) => document.querySelectorAll(s).length, selector);
    const dataOf = (selector, key) =>
      inPage(([s, k]) => [...document.querySelectorAll(s)].map((e) => e.dataset[k]), selector, key);
    const boundingBox = (selector) => inPage(([s]) => {
      const r = document.querySelector(s).getBoundingClientRect();
      return { x: r.x, y: r.y, width: r.width, height: r.height };
    }, selector);
    // A click where a person would click: the middle of the element, scrolled into view first.
    const clickOn = async (selector) => {
      await inPage(([s]) => document.querySelector(s).scrollIntoView({ block: 'center' }), selector);
      const b = await boundingBox(selector);
      await page.mouse.click(b.x + b.width / 2, b.y + b.height / 2);
    };
    const shown = async () => Number(await text('#frame'));
    let shot = 0;
    // The picture as the reviewer sees it, compared by idiff with an image file.
    const pictureMatches = async (expected) => {
      const file = join(work, `shot${shot++}.png`);
      await shoot('#picture', file);
      return idiff(file, expected);
    };
    const waitUntil = async (condition, timeoutMs) => {
      for (const start = Date.now(); Date.now() - start < timeoutMs; await sleep(50)) {
        if (await condition()) return true;
      }
      return false;
    };

    await page.goto(lines[0]);
    const ready = await waitUntil(async () => (await text('#status')) === 'ready', 20000);
    check('the page loads every frame and says ready', ready, await text('#status'));
    check('it starts at frame 1', (await shown()) === 1);
    check('the scrubber is an input type=range over the frames', await page.evaluate(() => {
      const scrub = document.getElementById('scrub');
      return scrub.type === 'range' && scrub.min === '0' && scrub.max === '23';
    }));
    const box = await boundingBox('#picture');
    check('the picture is shown at its own size, on the pixel grid', box.width === 96 && box.height === 64 &&
      Number.isInteger(box.x) && Number.isInteger(box.y), JSON.stringify(box));
    let compared = await pictureMatches(frame(1));
    check('the screenshot shows frame 1 exactly', compared.code === 0, compared.out);
    compared = await pictureMatches(frame(5));
    check('  ... and not frame 5', compared.code !== 0, compared.out);

    // Keys.
    for (let i = 0; i < 3; ++i) await page.keyboard.press('ArrowRight');
    check('→ three times: frame 4', (await shown()) === 4);
    await page.keyboard.press('ArrowLeft');
    check('←: frame 3', (await shown()) === 3);
    compared = await pictureMatches(frame(3));
    check('  ... and the picture is frame 3', compared.code === 0, compared.out);
    await page.keyboard.press('End');
    check('End: the last frame', (await shown()) === frames);
    compared = await pictureMatches(frame(frames));
    check('  ... and the picture is frame 24', compared.code === 0, compared.out);
    await page.keyboard.press('Home');
    check('Home: the first frame', (await shown()) === 1);

    // The playhead follows the frame: evenly spaced steps to the right for evenly spaced frames.
    const playheadX = async () => {
      const b = await boundingBox('#playhead');
      return b.x + b.width / 2;
    };
    const xs = [await playheadX()];
    for (let i = 0; i < 5; ++i) {
      await page.keyboard.press('ArrowRight');
      xs.push(await playheadX());
    }
    const steps = xs.slice(1).map((x, i) => x - xs[i]);
    check('the playhead moves right with each frame, in equal steps', steps.every((s) => s > 1 && Math.abs(s - steps[0]) < 0.6),
      JSON.stringify(steps));

    // Clicking the graph where the playhead stood at frame 5 goes back to frame 5.
    await page.keyboard.press('End');
    const graph = await boundingBox('#speed-graph');
    await page.mouse.click(xs[4], graph.y + graph.height / 2);
    check('clicking the speed graph goes to the frame under the pointer', (await shown()) === 5, String(await shown()));
    check('  ... and the playhead is there', Math.abs((await playheadX()) - xs[4]) < 0.6);
    check('the graph has one curve per path object', (await count('#speed-graph polyline')) === 1);

    // The table shows what `pace speed --json` prints.
    const speed = JSON.parse(run(pace, ['speed', scene, '--json'])).objects[0];
    // (the first cell holds the box that shows or hides the object's curve)
    const cells = await inPage(([s]) => [...document.querySelectorAll(s)].slice(1).map((td) => td.textContent),
      '#speed-table tr[data-object="ball"] td');
    check('the speed table has the object, its length, mean step and cv', cells[0] === 'ball' &&
      cells[1] === speed.length.toFixed(3) && cells[2] === speed.summary.mean_step.toFixed(4) &&
      cells[3] === speed.summary.cv.toFixed(4), JSON.stringify(cells));
    const [from, to] = speed.summary.max_deviation_frames;
    check('  ... and its worst step', cells[4] === `${from} → ${to}, ${(100 * speed.summary.max_deviation).toFixed(1)} % off`,
      cells[4]);

    // The scrubber, with the mouse: its ends and its middle.
    const track = await boundingBox('#scrub');
    const y = track.y + track.height / 2;
    await page.mouse.click(track.x + track.width - 1, y);
    check('clicking the scrubber\'s right end: the last frame', (await shown()) === frames);
    await page.mouse.click(track.x + 1, y);
    check('clicking its left end: the first frame', (await shown()) === 1);
    await page.mouse.click(track.x + track.width / 2, y);
    const middle = await shown();
    check('clicking its middle: a middle frame', Math.abs(middle - 12.5) <= 1, String(middle));
    compared = await pictureMatches(frame(middle));
    check('  ... whose picture is shown', compared.code === 0, compared.out);

    // Playback at the scene's frame rate (`fps`, read from the scene file above), on the page's own
    // clock: for 4 s, at every animation frame, that animation frame's timestamp t (the `now` every
    // requestAnimationFrame callback of it gets, the page's own included) and the frame shown.
    // Playing at r frames per second from frame f0 at time s, the page shows frame ⌊f0 + r·(t − s)⌋
    // (counted on over the loop) — or, should its callback of that animation frame run after ours,
    // that of the animation frame before. So any two samples i < j, m frames apart, bound r:
    //   (m − 1) / (t_j − t_{i−1})  <  r  <  (m + 1) / (t_{j−1} − t_i),
    // whatever the animation frames' spacing. Over 4 s the bounds are about ±0.25 frames per second
    // apart; they must hold fps and lie within fps ± 1 (so a page at 25 or 23 fails). The first two
    // samples are left out: until the page's clock starts (performance.now() at the key press) it
    // holds the first frame.
    const given = await page.evaluate(() => JSON.parse(document.getElementById('review-data').textContent).fps);
    check(`the page is given the scene's rate, ${fps} fps`, given === fps, String(given));
    await page.keyboard.press('Home');
    check('loop is on at first', (await attribute('#loop', 'aria-pressed')) === 'true');
    await page.keyboard.press(' ');
    const samples = await page.evaluate(() => new Promise((resolve) => {
      const out = [];
      const sample = (now) => {
        out.push([now / 1000, Number(document.getElementById('frame').textContent)]);
        if (now - out[0][0] * 1000 < 4000) requestAnimationFrame(sample);
        else resolve(out);
      };
      requestAnimationFrame(sample);
    }));
    await page.keyboard.press(' ');
    let wraps = 0;
    const unwrapped = samples.map(([t, f], i) => {
      if (i > 0 && f < samples[i - 1][1]) wraps += 1;
      return [t, f + frames * wraps];
    });
    let lowest = -Infinity, highest = Infinity;
    for (let i = 2; i < unwrapped.length; ++i) {
      for (let j = i + 1; j < unwrapped.length; ++j) {
        const apart = unwrapped[j][1] - unwrapped[i][1];
        lowest = Math.max(lowest, (apart - 1) / (unwrapped[j][0] - unwrapped[i - 1][0]));
        if (unwrapped[j - 1][0] > unwrapped[i][0])
          highest = Math.min(highest, (apart + 1) / (unwrapped[j - 1][0] - unwrapped[i][0]));
      }
    }
    const longestStep = Math.max(...unwrapped.slice(1).map(([t], i) => t - unwrapped[i][0]));
    check(`Space plays at ${fps} frames per second: between ${lowest.toFixed(3)} and ${highest.toFixed(3)} ` +
      `(${unwrapped.length} animation frames over ${(unwrapped.at(-1)[0] - unwrapped[0][0]).toFixed(2)} s, at most ` +
      `${(1000 * longestStep).toFixed(1)} ms apart)`, lowest < fps && fps < highest && lowest > fps - 1 && highest < fps + 1);
    check('  ... and loops past the last frame', wraps >= 1);
    const paused = await shown();
    await sleep(300);
    check('Space again pauses', (await shown()) === paused && (await text('#play')) === 'play');

    await page.keyboard.press('l');
    check('L turns loop off', (await attribute('#loop', 'aria-pressed')) === 'false');
    await page.keyboard.press('End');
    await page.keyboard.press('ArrowLeft');
    await page.keyboard.press('ArrowLeft');
    await page.keyboard.press(' ');
    await sleep(600);
    check('without loop, playing stops at the last frame', (await shown()) === frames && (await text('#play')) === 'play');
    await page.keyboard.press('L');
    check('L turns it on again', (await attribute('#loop', 'aria-pressed')) === 'true');

    // Golden A/B: frames 13-24 differ from their golden frames, 1-12 do not.
    const marks = (await dataOf('#scrub-marks .mark.failure', 'frame')).map(Number);
    check('the failing frames are marked on the scrubber: 13 to 24', JSON.stringify(marks) ===
      JSON.stringify(Array.from({ length: 12 }, (_, i) => 13 + i)), JSON.stringify(marks));
    const verdicts = await dataOf('#golden-table tr[data-index]', 'verdict');
    check('the verdict of every frame is listed: PASS for 1-12, FAILURE for 13-24',
      verdicts.length === frames && verdicts.every((v, i) => v === (i < 12 ? 'PASS' : 'FAILURE')), JSON.stringify(verdicts));
    await clickOn('#golden-table tr[data-index="15"]');
    check('clicking a verdict goes to its frame', (await shown()) === 16);
    check('  ... and says it fails', (await text('#verdict')) === 'FAILURE');
    check('the view is the current frame', (await text('#mode')) === 'current');
    await page.keyboard.press('g');
    check('G: golden', (await text('#mode')) === 'golden');
    compared = await pictureMatches(goldenFrame(16));
    check('  ... the picture is the golden frame 16', compared.code === 0, compared.out);
    compared = await pictureMatches(frame(16));
    check('  ... not the current one', compared.code !== 0, compared.out);
    await page.keyboard.press('G');
    check('G: difference', (await text('#mode')) === 'difference');
    const expectedDifference = join(work, 'difference.png');
    run('oiiotool', [frame(16), goldenFrame(16), '--absdiff', '--mulc', '10', '-o', expectedDifference]);
    compared = await pictureMatches(expectedDifference);
    check('  ... the picture is |current − golden| × 10 (as oiiotool makes it)', compared.code === 0, compared.out);
    await page.keyboard.press('g');
    check('G: current again', (await text('#mode')) === 'current');
    compared = await pictureMatches(frame(16));
    check('  ... the current frame 16', compared.code === 0, compared.out);

    // Onion skin: frames 14, 15, 17 and 18 (two either side) faded over frame 16. Blending only moves
    // a pixel towards its neighbours' values, so it changes by no more than the largest difference
    // between frame 16 and a neighbour there — and nowhere they agree.
    await page.keyboard.press('o');
    check('O turns the onion skin on', (await attribute('#onion', 'aria-pressed')) === 'true');
    const onion = join(work, 'onion.png');
    await shoot('#picture', onion);
    const neighbours = [14, 15, 17, 18].flatMap((f, i) => [frame(f), frame(16), '--absdiff', ...(i > 0 ? ['--max'] : [])]);
    const beyond = maxima(oiiotoolStats([onion, frame(16), '--absdiff', ...neighbours, '--sub']));
    const change = maxima(oiiotoolStats([onion, frame(16), '--absdiff']));
    check('  ... the neighbours show over frame 16', Math.max(...change) > 0.05, JSON.stringify(change));
    check('  ... and nothing else: no pixel moves further than its neighbours differ', Math.max(...beyond) <= 1.5 / 255,
      JSON.stringify(beyond));
    await page.keyboard.press('O');
    compared = await pictureMatches(frame(16));
    check('O again: frame 16 alone', compared.code === 0, compared.out);

    await page.keyboard.press('?');
    check('? shows the keys', await visible('#help'));
    await page.keyboard.press('Escape');
    check('Escape hides them', !(await visible('#help')));

    check('no console errors', record.consoleErrors.length === 0, record.consoleErrors.join(' | '));
    check('no page errors', record.pageErrors.length === 0, record.pageErrors.join(' | '));
    check('no request leaves file://', record.refused.length === 0 && record.requests.every(local), record.refused.join(' '));
    if (seesFileRequests)
      check('the frames are loaded from the folder', record.requests.filter((u) => u.includes('/frames/frame.')).length === frames);
    else console.log('(this browser reports no file:// requests; the screenshots show the frames the folder holds)');
    // The watch itself: a request leaving file:// is seen and refused, so the checks above can fail.
    // (A name that never resolves, on no port a browser bans; Firefox may upgrade it to https.)
    await page.evaluate(() => { new Image().src = 'http://pace-probe.invalid/probe.png'; });
    const probeRefused = await waitUntil(() => record.refused.some((url) => url.includes('//pace-probe.invalid/')), 5000);
    check('(a probe request to pace-probe.invalid is seen and refused)', probeRefused, record.refused.join(' '));
  } finally {
    await browser.close();
    rmSync(work, { recursive: true, force: true });
  }
  finish();
}
