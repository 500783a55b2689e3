// Browser test of the viewer: opens the HTML written by `mpyr view` in headless Debian Chromium
// (playwright-core, no downloaded browser), checks the canvas is drawn, that moving the slider
// changes pixels, and that malformed files give a readable error rather than a blank page.
// A page written with --columns 3 lays its four envs out as a grid: a row of three, then one.
// Usage: node browser_test.mjs VIEW.html MALFORMED.traj TRUNCATED.traj VIEWER_DIR GRID.html
import { createRequire } from 'node:module';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';

const [html, malformed, truncated, viewerDir, gridHtml] = process.argv.slice(2);
const require = createRequire(path.join(path.resolve(viewerDir), 'package.json'));
const { chromium } = require('playwright-core');

let failures = 0;
function check(ok, what) {
  console.log(`${ok ? 'ok  ' : 'FAIL'} ${what}`);
  if (!ok) failures += 1;
}

const userDataDir = fs.mkdtempSync(path.join(os.tmpdir(), 'mpyr-chromium-'));
const context = await chromium.launchPersistentContext(userDataDir, {
  executablePath: '/usr/bin/chromium',
  headless: true,
  viewport: { width: 900, height: 700 },
  // Flags per the machine notes: no sandbox as root, no background networking on the closed
  // network; SwiftShader gives WebGL without a GPU.
  args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking',
    '--disable-component-update', '--disable-sync', '--use-angle=swiftshader', '--enable-unsafe-swiftshader'],
});
try {
  const page = await context.newPage();
  const consoleErrors = [];
  page.on('pageerror', (e) => consoleErrors.push(e.message));
  await page.goto('file://' + path.resolve(html));
  await page.waitForFunction(() => window.__mpyr && window.__mpyr.status !== 'loading', null, { timeout: 30000 });
  check(await page.evaluate(() => window.__mpyr.status) === 'ready', 'embedded trajectories load');
  check(consoleErrors.length === 0, `no page errors ${consoleErrors.join('; ')}`);
  const info = await page.textContent('#mpyr-info');
  check(/v2/.test(info) && /v1/.test(info), `both embedded files listed: ${info}`);

  // Reads the WebGL canvas (preserveDrawingBuffer) into 2D pixels: the count of pixels that are
  // not the sky colour, and a hash of all of them.
  const sample = () => page.evaluate(() => {
    window.__mpyr.render();
    const gl = document.getElementById('mpyr-canvas');
    const c = document.createElement('canvas');
    c.width = gl.width; c.height = gl.height;
    const g = c.getContext('2d');
    g.drawImage(gl, 0, 0);
    const d = g.getImageData(0, 0, c.width, c.height).data;
    let notSky = 0, hash = 0;
    for (let i = 0; i < d.length; i += 4) {
      if (Math.abs(d[i] - 0xe2) + Math.abs(d[i + 1] - 0xe9) + Math.abs(d[i + 2] - 0xf1) > 30) notSky++;
      hash = (Math.imul(hash, 31) + d[i] + 7 * d[i + 1] + 13 * d[i + 2]) | 0;
    }
    return { notSky, hash, total: d.length / 4 };
  });
  const first = await sample();
  check(first.total > 10000 && first.notSky > first.total * 0.05, `canvas drawn (${first.notSky} of ${first.total} pixels not sky)`);
  const plotInk = await page.evaluate(() => {
    const c = document.getElementById('mpyr-plot');
    const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
    let ink = 0;
    for (let i = 3; i < d.length; i += 4) ink += d[i] > 0;
    return ink;
  });
  check(plotInk > 200, `channel plot drawn (${plotInk} pixels)`);

  const max = Number(await page.getAttribute('#mpyr-slider', 'max'));
  check(max > 10, `slider spans the frames (max ${max})`);
  await page.locator('#mpyr-slider').fill(String(max));
  const last = await sample();
  check(last.hash !== first.hash, 'moving the slider changes the pixels');
  check(await page.evaluate(() => window.__mpyr.frame) > 10, 'moving the slider changes the frame');
  await page.locator('#mpyr-slider').fill('0');
  check((await sample()).hash === first.hash, 'back at frame 0 the picture is the same again');

  await page.click('#mpyr-play');
  // wait for the first animation frames rather than a fixed time: on a loaded machine (the suite
  // runs in parallel) the browser may not draw within half a second
  const advanced = await page
    .waitForFunction(() => window.__mpyr.time > 0, null, { timeout: 20000 })
    .then(() => true, () => false);
  check(advanced, 'play advances the time');
  await page.click('#mpyr-play');

  for (const bad of [malformed, truncated]) {
    await page.setInputFiles('#mpyr-file', bad);
    await page.waitForFunction(() => document.getElementById('mpyr-error').style.display === 'block', null, { timeout: 10000 });
    const message = await page.textContent('#mpyr-error');
    check(message.includes(path.basename(bad)) && /(magic|truncated|checksum)/.test(message),
      `malformed file gives a readable error: ${message}`);
    check((await sample()).notSky > first.total * 0.05, 'the page still shows the previous trajectories');
  }
  // A page opened with a malformed embedded file shows the error, not a blank page.
  const bad = html.replace(/\.html$/, '_bad.html');
  fs.writeFileSync(bad, fs.readFileSync(html, 'utf8').replace(/(data-name="[^"]*">)[A-Za-z0-9+/]{16}/, '$1AAAAAAAAAAAAAAAA'));
  await page.goto('file://' + path.resolve(bad));
  await page.waitForFunction(() => window.__mpyr && window.__mpyr.status !== 'loading', null, { timeout: 30000 });
  const embeddedError = await page.textContent('#mpyr-error');
  check(/Cannot open trajectory: .*(magic|checksum)/.test(embeddedError), `damaged embedded data reported: ${embeddedError}`);

  // The grid page: the layout starts as 'grid', envs fill rows of three in argument order, every
  // actor stands at its cell's offset, and switching to 'side by side' puts them in one row.
  await page.goto('file://' + path.resolve(gridHtml));
  await page.waitForFunction(() => window.__mpyr && window.__mpyr.status !== 'loading', null, { timeout: 30000 });
  check(await page.inputValue('#mpyr-layout') === 'grid', 'a --columns page opens in the grid layout');
  const cells = await page.evaluate(() => JSON.stringify(window.__mpyr.cells));
  check(cells === '[[0,0],[0,1],[0,2],[1,0]]', `four envs in rows of three: ${cells}`);
  const shifts = await page.evaluate(() => window.__mpyr.actors.map((a) => [a.shift.x, a.shift.y]));
  check(shifts[3][1] > 1 && shifts[3][0] === 0 && shifts[2][1] === 0 && shifts[2][0] > shifts[1][0],
    `grid offsets by row and column: ${JSON.stringify(shifts)}`);
  check((await sample()).notSky > first.total * 0.05, 'the grid is drawn');
  await page.selectOption('#mpyr-layout', 'side');
  const sideCells = await page.evaluate(() => JSON.stringify(window.__mpyr.cells));
  check(sideCells === '[[0,0],[0,1],[0,2],[0,3]]', `side by side is one row: ${sideCells}`);
} finally {
  await context.close();
  fs.rmSync(userDataDir, { recursive: true, force: true });
}
console.log(failures ? `${failures} check(s) failed` : 'all browser checks passed');
process.exit(failures ? 1 : 0);
