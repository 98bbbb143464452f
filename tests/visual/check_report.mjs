// Opens an odyn report page from its file:// URL in headless Chromium and checks
// that the player drew the animation.
//
//   node check_report.mjs PAGE.html [--out SHOT.png] [--time T] [--wait S] [--deps CACHE_DIR]
//
// Fails (exit 1) on a page error, a console error or warning, a failed request
// (the page must be self-contained), a player that does not draw within S
// seconds (default 15),
// and on a blank model: the canvas is screenshotted (at time T, default the
// middle, paused), and the pixels that are neither the player's background nor
// its ground grid (nor a blend of the two) must be >= 2% of the canvas, lie in
// the box the player reports for the triangles it drew (4 px slack) and span at
// least half its width and height. See src/io/report/player.js for the contract.
import fs from 'node:fs';
import path from 'node:path';
import { pathToFileURL } from 'node:url';
import { parseArgs, nodeModulesDir, runMain } from './deps.mjs';
import { launch, watchPage } from './browser.mjs';
import { decodePng, measure, nearSegment, checkPicture } from './png.mjs';

const CANVAS = 'canvas#odyn-view';

runMain('check_report', async () => {
  const { positional, options } = parseArgs(process.argv.slice(2), ['out', 'time', 'wait']);
  if (positional.length !== 1) throw new Error('usage: node check_report.mjs PAGE.html [--out SHOT.png] [--time T] [--wait S] [--deps CACHE_DIR]');
  const pagePath = path.resolve(positional[0]);
  if (!fs.existsSync(pagePath)) throw new Error(`${pagePath} does not exist`);
  const outPng = options.out ? path.resolve(options.out) : null;
  const time = options.time !== undefined ? Number(options.time) : null;
  if (time !== null && !Number.isFinite(time)) throw new Error(`--time ${options.time} is not a number`);
  const wait = options.wait !== undefined ? Number(options.wait) : 15;
  if (!(wait > 0)) throw new Error(`--wait ${options.wait} is not a positive number of seconds`);
  const modules = nodeModulesDir(options);
  const started = Date.now();

  const browser = await launch(modules);
  const failures = [];
  let info = null, png = null, problems = [], notes = [];
  try {
    const page = await browser.newPage({ viewport: { width: 1000, height: 800 }, deviceScaleFactor: 1 });
    ({ problems, notes } = watchPage(page, { warningsFail: true }));
    await page.goto(pathToFileURL(pagePath).href, { waitUntil: 'load', timeout: 30000 });
    // Wait for the first frame, but give up as soon as the page has gone wrong.
    const deadline = Date.now() + 1000 * wait;
    for (;;) {
      const drawn = await page.evaluate((sel) => {
        const c = document.querySelector(sel);
        return Boolean(c && c.odynPlayer && Number(c.dataset.odynFrames) >= 1);
      }, CANVAS);
      if (drawn) break;
      if (problems.length || Date.now() > deadline) {
        failures.push(`the player did not draw in ${CANVAS}` + (problems.length ? '' : ` within ${wait} s`));
        break;
      }
      await page.waitForTimeout(100);
    }
    if (!failures.length) {
      // Pause at a fixed time so that the picture does not depend on timing.
      info = await page.evaluate(([sel, t]) => {
        const player = document.querySelector(sel).odynPlayer;
        player.pause();
        player.seek(t ?? player.info().duration / 2);
        return player.info();
      }, [CANVAS, time]);
      await page.waitForTimeout(100); // let a late error surface before the verdict
      // The canvas's content box only: an element screenshot would include its border.
      const clip = await page.evaluate((sel) => {
        const c = document.querySelector(sel), r = c.getBoundingClientRect();
        return { x: r.left + c.clientLeft + window.scrollX, y: r.top + c.clientTop + window.scrollY,
                 width: c.clientWidth, height: c.clientHeight };
      }, CANVAS);
      png = await page.screenshot({ type: 'png', clip, fullPage: true, timeout: 30000 });
    }
  } finally {
    await browser.close();
  }
  failures.unshift(...problems);
  for (const n of notes) console.log(`check_report: ${n}`);

  if (info) {
    console.log(`check_report: ${pagePath}: player at t = ${info.time} s of ${info.duration} s, ` +
                `${info.frames} frames drawn, ${info.triangles} triangles in the last, canvas ${info.width} x ${info.height}`);
  }
  if (png) {
    if (outPng) fs.writeFileSync(outPng, png);
    const img = decodePng(png);
    // The screenshot is in CSS pixels, the player's box in canvas pixels.
    const sx = img.width / info.width, sy = img.height / info.height;
    const box = info.screenBox &&
      { x0: info.screenBox.x0 * sx, x1: info.screenBox.x1 * sx, y0: info.screenBox.y0 * sy, y1: info.screenBox.y1 * sy };
    if (!(info.triangles > 0)) failures.push('the player drew no triangle');
    const m = measure(img, nearSegment(info.background, info.grid, 10));
    const { failures: pictureFailures, numbers } = checkPicture(m, box);
    failures.push(...pictureFailures);
    console.log(`check_report: canvas picture${outPng ? ' ' + outPng : ''}: ${JSON.stringify(numbers)}`);
  }
  console.log(`check_report: took ${((Date.now() - started) / 1000).toFixed(2)} s`);
  if (failures.length) {
    for (const f of failures) console.log(`check_report: FAIL: ${f}`);
    return 1;
  }
  console.log('check_report: PASS');
  return 0;
});
