// `node test/first_frame.mjs PAGE.html [ROUNDS]`: how fast a page shows its first frame, in a
// fresh headless chromium per round (the cold start a user meets) and then again in the warm
// one; prints each round's firstFrameMs and the medians. Exits 77 when chromium cannot start.

import { launchOrSkip, openPage } from './browser.mjs';
import { isCommand } from './cli.mjs';

/** The first frame's time of `file`, cold (new browser) and warm (the same browser again), ms. */
async function measure(file) {
  const browser = await launchOrSkip();
  try {
    const times = [];
    for (let k = 0; k < 2; k++) {
      const { page } = await openPage(browser, file);
      times.push(await page.evaluate(() => window.stratagemPage.firstFrameMs));
      await page.close();
    }
    return times;
  } finally {
    await browser.close();
  }
}

const median = (values) => [...values].sort((a, b) => a - b)[values.length >> 1];

/** Measures the page of the command line ROUNDS times and prints the rounds and medians. */
async function main([file, rounds = '5']) {
  if (!file) {
    console.error('usage: node test/first_frame.mjs PAGE.html [ROUNDS]');
    process.exit(2);
  }
  const cold = [];
  const warm = [];
  for (let k = 0; k < Number(rounds); k++) {
    const [c, w] = await measure(file);
    cold.push(c);
    warm.push(w);
    console.log(`round ${k + 1}: first frame ${c.toFixed(0)} ms cold, ${w.toFixed(0)} ms warm`);
  }
  console.log(`median of ${rounds}: ${median(cold).toFixed(0)} ms cold, ${median(warm).toFixed(0)} ms warm`);
}

if (isCommand(import.meta.url)) await main(process.argv.slice(2));
