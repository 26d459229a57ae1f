// `node test/screenshot.mjs PAGE.html OUT.png [--time T] [--width W --height H]`: opens a page
// in headless chromium, waits until it is ready, sets the time (view pages) and saves a
// full-page screenshot. Exits 77 when chromium cannot start.

import { parseArgs } from 'node:util';
import { launchOrSkip, openPage } from './browser.mjs';
import { isCommand } from './cli.mjs';

/** Saves the screenshot of `file` at `time` (null: the page's initial time) to `out`. */
export async function screenshot(file, out, { time = null, width = 1400, height = 900 } = {}) {
  const browser = await launchOrSkip();
  try {
    const { page, problems } = await openPage(browser, file, { width, height });
    if (time !== null) await page.evaluate((t) => window.stratagemPage.setTime?.(t), time);
    await page.screenshot({ path: out, fullPage: true });
    for (const problem of problems) console.error(problem);
  } finally {
    await browser.close();
  }
}

if (isCommand(import.meta.url)) {
  const { values, positionals } = parseArgs({
    allowPositionals: true,
    options: { time: { type: 'string' }, width: { type: 'string' }, height: { type: 'string' } },
  });
  if (positionals.length !== 2) {
    console.error('usage: node test/screenshot.mjs PAGE.html OUT.png [--time T] [--width W --height H]');
    process.exit(2);
  }
  await screenshot(positionals[0], positionals[1], {
    time: values.time === undefined ? null : Number(values.time),
    width: Number(values.width ?? 1400),
    height: Number(values.height ?? 900),
  });
}
