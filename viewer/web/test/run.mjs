// Runs the page tests on $STRATAGEM_PAGES (what ctest calls): exits 77 (skip) with one line
// when chromium cannot start at all, else runs `node --test` on test/*.test.mjs and exits
// with its code.

import { spawnSync } from 'node:child_process';
import { readdirSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { SKIP, tryLaunch } from './browser.mjs';
import { isCommand } from './cli.mjs';

const here = dirname(fileURLToPath(import.meta.url));

/** Exits 77 unless chromium starts (and closes again). */
export async function requireChromium() {
  const browser = await tryLaunch();
  if (!browser) process.exit(SKIP);
  await browser.close();
}

/** Runs the test files under node's test runner with `env`; returns its exit code. */
export function runTests(env = process.env) {
  const files = readdirSync(here).filter((name) => name.endsWith('.test.mjs')).sort().map((name) => join(here, name));
  const run = spawnSync(process.execPath, ['--test', '--test-concurrency=1', ...files], { stdio: 'inherit', env });
  return run.status ?? 1;
}

if (isCommand(import.meta.url)) {
  await requireChromium();
  process.exit(runTests());
}
