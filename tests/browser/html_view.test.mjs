// Browser test of the 3D HTML view (docs/design.md §11): the pages html_view writes for the quad pipeline on
// the paper's double torus (and on a planar square) load in headless Chromium (Debian's, through playwright-core; never a
// downloaded browser) without a console error or a network request, sets viewerReady, draws a
// non-empty picture, and every layer checkbox changes it; render_html_png's PNG is not blank.
//   node tests/browser/html_view.test.mjs PATH/TO/rq_browser_pages EXAMPLES_DIR
// Exits 77 (ctest: skipped) when /usr/bin/chromium is missing.
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { after, before, test } from 'node:test';
import { pathToFileURL } from 'node:url';

import { CHROMIUM, browserTestSetup } from './browser_setup.mjs';

const { chromium, args: [writer, examples] } = browserTestSetup(
  'browser_html_view', 'node tests/browser/html_view.test.mjs PATH/TO/rq_browser_pages EXAMPLES_DIR');

const VIEWPORT = { width: 800, height: 600 };
const HIDE_PANEL = '#panel { visibility: hidden; }';
const LAYERS = { checkerboard: true, cross_field: false, cones: true, skeleton: true, quads: true };   // SceneLayers{}

let browser, page, pixelPage, folder;
const problems = [];   // console errors, page errors and requests that leave the file

/// Statistics of PNG screenshots decoded in a blank page: pixels not pure white (the viewer's
/// background) in `a`, and pixels that differ between `a` and `b` when b is given.
async function pixelStats(a, b) {
  return pixelPage.evaluate(async ([first, second]) => {
    const decode = async (base64) => {
      const image = new Image();
      image.src = 'data:image/png;base64,' + base64;
      await image.decode();
      const canvas = document.createElement('canvas');
      canvas.width = image.width;
      canvas.height = image.height;
      const context = canvas.getContext('2d');
      context.drawImage(image, 0, 0);
      return context.getImageData(0, 0, image.width, image.height);
    };
    const x = await decode(first), y = second ? await decode(second) : null;
    let coloured = 0, differing = 0;
    for (let i = 0; i < x.data.length; i += 4) {
      if (x.data[i] !== 255 || x.data[i + 1] !== 255 || x.data[i + 2] !== 255) ++coloured;
      if (y && (x.data[i] !== y.data[i] || x.data[i + 1] !== y.data[i + 1] || x.data[i + 2] !== y.data[i + 2])) ++differing;
    }
    return { width: x.width, height: x.height, pixels: x.width * x.height, coloured, differing };
  }, [a.toString('base64'), b ? b.toString('base64') : null]);
}

/// A screenshot of the viewer without its panel, after the frame counted past `frames` is drawn.
async function shotAfterFrame(frames) {
  await page.waitForFunction((n) => window.viewerFrames > n, frames);
  return page.screenshot({ type: 'png', style: HIDE_PANEL });
}

before(async () => {
  folder = fs.mkdtempSync(path.join(os.tmpdir(), 'ricciquad-browser-'));
  execFileSync(writer, [folder, examples], { stdio: ['ignore', 'inherit', 'inherit'] });
  browser = await chromium.launch({
    executablePath: CHROMIUM,
    args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader'],
  });
  page = await browser.newPage({ viewport: VIEWPORT });
  page.on('console', (message) => { if (message.type() === 'error') problems.push('console error: ' + message.text()); });
  page.on('pageerror', (error) => problems.push('page error: ' + error.message));
  page.on('request', (request) => {
    if (!/^(file|data|blob):/.test(request.url())) problems.push('network request: ' + request.url());
  });
  await page.goto(pathToFileURL(path.join(folder, 'eight-4.html')).href);
  await page.waitForFunction(() => window.viewerReady === true, null, { timeout: 120000 });
  pixelPage = await browser.newPage();
});

after(async () => {
  if (browser) await browser.close();
  if (folder) fs.rmSync(folder, { recursive: true, force: true });
});

test('the page loads without a console error or a network request and sets viewerReady', async () => {
  assert.equal(await page.evaluate(() => window.viewerReady), true);
  assert.equal(await page.locator('.viewer-error').count(), 0);
  assert.deepEqual(problems, []);
});

test('the WebGL canvas fills the window and draws the surface', async () => {
  const size = await page.evaluate(() => {
    const canvas = document.querySelector('canvas');
    return canvas && { width: canvas.clientWidth, height: canvas.clientHeight, webgl2: !!canvas.getContext('webgl2') };
  });
  assert.deepEqual(size, { ...VIEWPORT, webgl2: true });
  const stats = await pixelStats(await page.screenshot({ type: 'png', style: HIDE_PANEL }));
  assert.equal(stats.pixels, VIEWPORT.width * VIEWPORT.height);
  assert.ok(stats.coloured > 0.1 * stats.pixels, `only ${stats.coloured} of ${stats.pixels} pixels are drawn`);
  assert.ok(stats.coloured < 0.9 * stats.pixels, `${stats.coloured} of ${stats.pixels} pixels are not background`);
});

test('the panel has one checkbox per layer, checked as SceneLayers says', async () => {
  const boxes = await page.$$eval('#panel input[type=checkbox]', (inputs) => Object.fromEntries(inputs.map((i) => [i.id, i.checked])));
  assert.deepEqual(boxes, Object.fromEntries(Object.entries(LAYERS).map(([name, on]) => ['layer-' + name, on])));
});

test('toggling each layer changes the picture and toggling it back restores it', async () => {
  const frames = () => page.evaluate(() => window.viewerFrames);
  const initial = await page.screenshot({ type: 'png', style: HIDE_PANEL });
  for (const name of Object.keys(LAYERS)) {
    const box = page.locator('#layer-' + name);
    let count = await frames();
    await box.click();
    const toggled = await shotAfterFrame(count);
    const changed = await pixelStats(initial, toggled);
    assert.ok(changed.differing >= 20, `toggling ${name} changed only ${changed.differing} pixels`);
    count = await frames();
    await box.click();
    const restored = await pixelStats(initial, await shotAfterFrame(count));
    assert.equal(restored.differing, 0, `toggling ${name} back left ${restored.differing} pixels changed`);
  }
  assert.deepEqual(problems, []);
});

test('the planar square page loads without a problem and shows the square face-on', async () => {
  const square = await browser.newPage({ viewport: VIEWPORT });
  const squareProblems = [];
  square.on('console', (message) => { if (message.type() === 'error') squareProblems.push(message.text()); });
  square.on('pageerror', (error) => squareProblems.push(error.message));
  await square.goto(pathToFileURL(path.join(folder, 'square.html')).href);
  await square.waitForFunction(() => window.viewerReady === true, null, { timeout: 120000 });
  const stats = await pixelStats(await square.screenshot({ type: 'png', style: HIDE_PANEL }));
  await square.close();
  assert.deepEqual(squareProblems, []);
  // Face-on, the square spans the window's height less the 10% margin: (600/1.1)² of 800×600 ≈ 62%.
  assert.ok(stats.coloured > 0.55 * stats.pixels, `only ${stats.coloured} of ${stats.pixels} pixels are drawn`);
});

test('render_html_png wrote a 640×480 picture of the surface, not a blank page', async () => {
  const stats = await pixelStats(fs.readFileSync(path.join(folder, 'eight-4.png')));
  assert.equal(stats.width, 640);
  assert.equal(stats.height, 480);
  assert.ok(stats.coloured > 0.1 * stats.pixels, `only ${stats.coloured} of ${stats.pixels} pixels are drawn`);
});
