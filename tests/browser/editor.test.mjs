// Browser test of the editor of `ricciquad serve` (docs/cli.md): the server runs on a free loopback port on
// the paper's two-hole rectangle; in headless Chromium (Debian's, through playwright-core) the page
// loads without an error, frames the whole domain at three window shapes, deletes a cone by clicking on
// it and pressing Delete (the live Gauss–Bonnet text then names the fix), adds one by clicking on the
// canvas, waits for the recomputed quads, compares their singular vertices with the cones placed,
// undoes and redoes, drags a cone, and exports the spec, which `ricciquad quad` runs to the same cones.
// On the eight (a surface) it starts from automatic cones and adds a (3, 5) pair by clicks.
//   node tests/browser/editor.test.mjs PATH/TO/ricciquad EXAMPLES_DIR
// Exits 77 (ctest: skipped) when /usr/bin/chromium is missing.
import assert from 'node:assert/strict';
import { execFileSync, spawn } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { after, before, test } from 'node:test';

import { CHROMIUM, browserTestSetup } from './browser_setup.mjs';

const { chromium, args: [cli, examples] } = browserTestSetup(
  'browser_editor', 'node tests/browser/editor.test.mjs PATH/TO/ricciquad EXAMPLES_DIR');

const DOMAIN = path.join(examples, 'rect-holes-4.json');
const FACES = '600';
let server, url, browser, page, folder;
const problems = [];

/// The cones the page holds, as [vertex, valence] pairs sorted by vertex.
const placed = () => page.evaluate(() => window.editor.editor.cones.map((c) => [c.vertex, c.valence]));
/// Waits until the status line is in `state` ("done", "failed", "idle").
const waitFor = (state) => page.waitForSelector(`#status[data-state="${state}"]`, { timeout: 120000 });
/// The served vertex nearest to (x, y) that is not on the boundary.
const interiorVertexNear = (x, y) => page.evaluate(([px, py]) => {
  const { info } = window.editor.editor, v = info.scene.surface.vertices;
  let best = -1, distance = Infinity;
  for (let i = 0; i < v.length / 3; ++i) {
    const d = Math.hypot(v[3 * i] - px, v[3 * i + 1] - py);
    if (info.boundary[i] === 0 && d < distance) [best, distance] = [i, d];
  }
  return best;
}, [x, y]);
/// Clicks the canvas where served vertex v is drawn.
const clickVertex = async (v) => {
  const [x, y] = await page.evaluate((i) => window.editor.pixelOf(i), v);
  await page.mouse.click(x, y);
};

before(async () => {
  folder = fs.mkdtempSync(path.join(os.tmpdir(), 'ricciquad-editor-'));
  server = spawn(cli, ['serve', DOMAIN, '--port', '0', '--faces', FACES, '--quiet'], { stdio: ['ignore', 'pipe', 'inherit'] });
  url = await new Promise((resolve, reject) => {
    let text = '';
    server.stdout.on('data', (chunk) => {
      text += chunk;
      const m = /http:\/\/127\.0\.0\.1:\d+\//.exec(text);
      if (m) resolve(m[0]);
    });
    server.on('exit', (code) => reject(new Error(`ricciquad serve exited with ${code} before it listened`)));
  });
  browser = await chromium.launch({
    executablePath: CHROMIUM,
    args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader'],
  });
  page = await browser.newPage({ viewport: { width: 1200, height: 800 }, acceptDownloads: true });
  page.on('console', (message) => { if (message.type() === 'error') problems.push('console error: ' + message.text()); });
  page.on('pageerror', (error) => problems.push('page error: ' + error.message));
  page.on('request', (request) => {
    if (!request.url().startsWith(url) && !/^(data|blob):/.test(request.url())) problems.push('request: ' + request.url());
  });
  await page.goto(url);
  await waitFor('done');
});

after(async () => {
  if (browser) await browser.close();
  if (server) server.kill('SIGTERM');
  if (folder) fs.rmSync(folder, { recursive: true, force: true });
});

test('the editor loads the domain with its four cones and computes their quads', async () => {
  assert.deepEqual(problems, []);
  const cones = await placed();
  assert.equal(cones.length, 4);
  assert.ok(cones.every(([, k]) => k === 5));
  assert.match(await page.textContent('#balance'), /Gauss–Bonnet holds/);
  assert.match(await page.textContent('#status'), /^\d+ quads, 4 singular vertices/);
});

test('the whole domain is in view at any window shape', async () => {
  for (const viewport of [{ width: 1200, height: 800 }, { width: 700, height: 900 }, { width: 1400, height: 400 }]) {
    await page.setViewportSize(viewport);
    await page.waitForTimeout(300);   // the ResizeObserver reframes
    const inside = await page.evaluate(() => {
      const { info } = window.editor.editor, v = info.scene.surface.vertices;
      const rect = window.editor.view.renderer.domElement.getBoundingClientRect();
      let worst = Infinity;
      for (let i = 0; i < v.length / 3; ++i) {
        const [x, y] = window.editor.pixelOf(i);
        worst = Math.min(worst, x - rect.left, rect.right - x, y - rect.top, rect.bottom - y);
      }
      return worst;
    });
    assert.ok(inside > 0, `at ${viewport.width}×${viewport.height} a vertex is ${-inside} px outside the canvas`);
  }
  await page.setViewportSize({ width: 1200, height: 800 });
  await page.waitForTimeout(300);
});

test('deleting, adding, undoing and redoing cones on the canvas updates the balance and the quads', async () => {
  const before = await placed();
  const quadsBefore = await page.evaluate(() => window.editor.editor.quads);
  // Delete the cone at (1.5, 0.5): click on it, press Delete.
  const gone = await interiorVertexNear(1.5, 0.5);
  assert.ok(before.some(([v]) => v === gone));
  await clickVertex(gone);
  assert.equal(await page.getAttribute('#cone-list li.selected', 'data-vertex'), String(gone));
  await page.keyboard.press('Delete');
  assert.equal((await placed()).length, 3);
  assert.match(await page.textContent('#balance'), /fails.*add 1 unit of valence above 4/);
  await waitFor('idle');

  // Add a valence-5 cone at (2, 0.35) by a click on the canvas: the balance holds and the quads recompute.
  await page.selectOption('#valence-interior', '5');
  const added = await interiorVertexNear(2.0, 0.35);
  await clickVertex(added);
  const after = await placed();
  assert.ok(after.some(([v, k]) => v === added && k === 5), JSON.stringify(after));
  assert.match(await page.textContent('#balance'), /Gauss–Bonnet holds/);
  await waitFor('done');
  const result = await page.evaluate(() => ({ quads: window.editor.editor.quads,
                                              singular: window.editor.editor.singular.map((c) => [c.vertex, c.valence]) }));
  assert.deepEqual(result.singular, after, 'the quad mesh is singular exactly at the placed cones');
  assert.notEqual(result.quads, quadsBefore);
  assert.match(await page.textContent('#status'), new RegExp(`^${result.quads} quads, 4 singular vertices`));

  await page.click('#undo');
  assert.equal((await placed()).length, 3);
  await page.click('#undo');
  assert.deepEqual(await placed(), before);
  await page.keyboard.press('Control+Shift+Z');
  await page.keyboard.press('Control+Shift+Z');
  assert.deepEqual(await placed(), after);
  await waitFor('done');
  assert.deepEqual(problems, []);
});

test('dragging a cone moves it to the vertex where the drag ends, and the quads follow', async () => {
  const from = await interiorVertexNear(2.0, 0.35), to = await interiorVertexNear(1.5, 0.5);   // back where it was
  assert.ok((await placed()).some(([v]) => v === from));
  const [x0, y0] = await page.evaluate((i) => window.editor.pixelOf(i), from);
  const [x1, y1] = await page.evaluate((i) => window.editor.pixelOf(i), to);
  await page.mouse.move(x0, y0);
  await page.mouse.down();
  await page.mouse.move(x1, y1, { steps: 8 });
  await page.mouse.up();
  const moved = await placed();
  assert.ok(moved.some(([v, k]) => v === to && k === 5) && !moved.some(([v]) => v === from), JSON.stringify(moved));
  await waitFor('done');
  assert.deepEqual(await page.evaluate(() => window.editor.editor.singular.map((c) => [c.vertex, c.valence])), moved);
});

test('the exported spec runs in `ricciquad quad` with the cones placed', async () => {
  const [download] = await Promise.all([page.waitForEvent('download'), page.click('#download-spec')]);
  assert.equal(download.suggestedFilename(), 'rect-holes-4.edited.json');
  const spec = path.join(folder, 'edited.json');
  await download.saveAs(spec);
  const report = path.join(folder, 'report.json');
  execFileSync(cli, ['quad', spec, '-o', path.join(folder, 'quads.obj'), '--faces', FACES, '--report', report, '--quiet']);
  const { cones } = JSON.parse(fs.readFileSync(report, 'utf8'));
  const editorCones = await page.evaluate(() => {
    const { info } = window.editor.editor, v = info.scene.surface.vertices;
    return window.editor.editor.cones.map((c) => [v[3 * c.vertex], v[3 * c.vertex + 1], c.valence]);
  });
  const sorted = (list) => list.map((c) => c.map((x) => Math.round(x * 1e4) / 1e4)).sort((a, b) => a[0] - b[0] || a[1] - b[1]);
  assert.deepEqual(sorted(cones.map((c) => [c.position[0], c.position[1], c.valence])), sorted(editorCones));
  assert.deepEqual(problems, []);
});

test('on the eight (a surface): automatic cones, then a (3, 5) pair added by clicks, each recomputed', async () => {
  const eight = spawn(cli, ['serve', path.join(examples, 'eight.obj'), '--cones', path.join(examples, 'eight-4.cones.json'),
                            '--port', '0', '--faces', '800', '--quiet'], { stdio: ['ignore', 'pipe', 'inherit'] });
  try {
    const eightUrl = await new Promise((resolve, reject) => {
      let text = '';
      eight.stdout.on('data', (chunk) => {
        text += chunk;
        const m = /http:\/\/127\.0\.0\.1:\d+\//.exec(text);
        if (m) resolve(m[0]);
      });
      eight.on('exit', (code) => reject(new Error(`ricciquad serve exited with ${code} before it listened`)));
    });
    const surface = await browser.newPage({ viewport: { width: 1000, height: 700 } });
    const errors = [];
    surface.on('pageerror', (error) => errors.push(error.message));
    await surface.goto(eightUrl);
    const state = (s) => surface.waitForSelector(`#status[data-state="${s}"]`, { timeout: 120000 });
    const cones = () => surface.evaluate(() => window.editor.editor.cones.map((c) => [c.vertex, c.valence]));
    await state('done');
    assert.equal((await cones()).length, 4);
    const initial = await cones();

    await surface.click('#auto');
    await surface.waitForFunction((before) => JSON.stringify(window.editor.editor.cones.map((c) => [c.vertex, c.valence])) !==
                                              before, JSON.stringify(initial), { timeout: 120000 });
    assert.match(await surface.textContent('#balance'), /Gauss–Bonnet holds/);
    await state('done');
    const automatic = await cones();
    assert.deepEqual(await surface.evaluate(() => window.editor.editor.singular.map((c) => [c.vertex, c.valence])), automatic);

    // Two vertices the view shows in front (a click there picks them), away from the cones and each other.
    const [a, b] = await surface.evaluate(() => {
      const { editor, view } = window.editor, v = editor.info.scene.surface.vertices;
      const p = (i) => [v[3 * i], v[3 * i + 1], v[3 * i + 2]];
      const lo = [0, 1, 2].map((k) => Math.min(...v.filter((_, j) => j % 3 === k)));
      const hi = [0, 1, 2].map((k) => Math.max(...v.filter((_, j) => j % 3 === k)));
      const diagonal = Math.hypot(...hi.map((x, k) => x - lo[k]));
      const far = (i, others, d) => others.every((o) => Math.hypot(...p(i).map((x, k) => x - p(o)[k])) > d * diagonal);
      const rect = view.renderer.domElement.getBoundingClientRect();
      const centre = [(rect.left + rect.right) / 2, (rect.top + rect.bottom) / 2];
      const visible = [];
      for (let i = 0; i < v.length / 3; ++i) {
        const [x, y] = view.pixelOf(i);
        if (Math.hypot(x - centre[0], y - centre[1]) < 0.3 * rect.height && view.pick(x, y) === i) visible.push(i);
      }
      const coneVertices = editor.cones.map((c) => c.vertex);
      const first = visible.find((i) => far(i, coneVertices, 0.1));
      const second = visible.find((i) => far(i, [...coneVertices, first], 0.08) && !far(i, [first], 0.15));
      return [first, second];
    });
    assert.ok(a !== undefined && b !== undefined, 'no two free visible vertices');
    const click = async (i) => {
      const [x, y] = await surface.evaluate((k) => window.editor.pixelOf(k), i);
      await surface.mouse.click(x, y);
    };
    await surface.selectOption('#valence-interior', '3');
    await click(a);
    assert.match(await surface.textContent('#balance'), /fails.*add 1 unit of valence above 4/);
    await surface.selectOption('#valence-interior', '5');
    await click(b);
    const pair = await cones();
    assert.equal(pair.length, automatic.length + 2);
    assert.match(await surface.textContent('#balance'), /Gauss–Bonnet holds/);
    await surface.waitForSelector('#status[data-state="done"], #status[data-state="failed"]', { timeout: 120000 });
    if ((await surface.getAttribute('#status', 'data-state')) === 'done')
      assert.deepEqual(await surface.evaluate(() => window.editor.editor.singular.map((c) => [c.vertex, c.valence])), pair);
    else   // the pipeline may refuse a placement: then the page says why in words
      assert.ok((await surface.textContent('#error')).length > 20);
    assert.deepEqual(errors, []);
    await surface.close();
  } finally {
    eight.kill('SIGTERM');
  }
});
