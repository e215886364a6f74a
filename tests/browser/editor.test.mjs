// Browser test of the editor of `ricciquad serve` (docs/cli.md): the server runs on a free loopback port on
// the paper's two-hole rectangle; in headless Chromium (Debian's, through playwright-core) the page
// loads without an error, frames the whole domain at two window shapes, deletes a cone by clicking on
// it and pressing Delete (the live Gauss–Bonnet text then names the fix), adds one by clicking on the
// canvas, waits for the recomputed quads, compares their singular vertices with the cones placed,
// undoes and redoes, and exports the spec, which `ricciquad quad` runs to the same cones.
//   node tests/browser/editor.test.mjs PATH/TO/ricciquad EXAMPLES_DIR
// Exits 77 (ctest: skipped) when /usr/bin/chromium is missing.
import assert from 'node:assert/strict';
import { execFileSync, spawn } from 'node:child_process';
import fs from 'node:fs';
import { createRequire } from 'node:module';
import os from 'node:os';
import path from 'node:path';
import { after, before, test } from 'node:test';

const CHROMIUM = '/usr/bin/chromium';
if (!fs.existsSync(CHROMIUM)) {
  console.log(`browser_editor skipped: Debian's chromium is not installed at ${CHROMIUM} (apt install chromium; scripts/setup does)`);
  process.exit(77);
}
const [cli, examples] = process.argv.slice(2);
if (!cli || !examples) {
  console.error('usage: node tests/browser/editor.test.mjs PATH/TO/ricciquad EXAMPLES_DIR');
  process.exit(2);
}
const { chromium } = createRequire(new URL('../../web/package.json', import.meta.url))('playwright-core');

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
