// The common start of the browser tests (docs/design.md §11): exit 77 (ctest: skipped) without
// Debian's chromium, the two command-line arguments, playwright-core from web/node_modules.
import fs from 'node:fs';
import { createRequire } from 'node:module';

export const CHROMIUM = '/usr/bin/chromium';

/** Skips `name` when chromium is missing, exits 2 with `usage` unless two arguments are given;
 * returns playwright-core's chromium launcher and the two arguments. */
export function browserTestSetup(name, usage) {
  if (!fs.existsSync(CHROMIUM)) {
    console.log(`${name} skipped: Debian's chromium is not installed at ${CHROMIUM} (apt install chromium; scripts/setup does)`);
    process.exit(77);
  }
  const args = process.argv.slice(2, 4);
  if (args.length < 2 || !args[0] || !args[1]) {
    console.error(`usage: ${usage}`);
    process.exit(2);
  }
  const { chromium } = createRequire(new URL('../../web/package.json', import.meta.url))('playwright-core');
  return { chromium, args };
}
