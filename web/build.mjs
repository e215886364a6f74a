// Bundles a page's script (web/src/viewer.js by default, or ENTRY relative to web/src, e.g. the
// editor's editor/main.ts) with three.js into ONE minified IIFE script (no network at view time):
//   node web/build.mjs [OUTFILE [ENTRY]]      (default: build/web/viewer.js at the repository root)
import { fileURLToPath } from 'node:url';
import path from 'node:path';

const here = path.dirname(fileURLToPath(import.meta.url));
const outfile = path.resolve(process.argv[2] || path.join(here, '..', 'build', 'web', 'viewer.js'));
const entry = path.join(here, 'src', process.argv[3] || 'viewer.js');

let esbuild;
try {
  esbuild = await import('esbuild');
} catch {
  console.error(`web/build.mjs: esbuild is not installed in ${here}/node_modules; run "npm ci --prefix web" (scripts/setup does)`);
  process.exit(1);
}

await esbuild.build({
  entryPoints: [entry],
  bundle: true,
  minify: true,
  format: 'iife',
  target: 'es2020',
  legalComments: 'eof',
  outfile,
  logLevel: 'warning',
});
