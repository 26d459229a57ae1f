// The report pages of $STRATAGEM_PAGES/pages.json, in headless chromium: they load without
// errors, are ready, draw at least two charts and are not blank.

import assert from 'node:assert/strict';
import { basename } from 'node:path';
import { after, test } from 'node:test';
import { decodePng, distinctColors, launchOrSkip, openPage } from './browser.mjs';
import { loadManifest } from './pages.mjs';

const entries = loadManifest().filter((entry) => entry.kind === 'report');
const browser = entries.length > 0 ? await launchOrSkip() : null;
if (browser) after(() => browser.close());
else test('report pages', { skip: 'the manifest lists none' }, () => {});

for (const entry of entries) {
  test(`report page ${basename(entry.page)} loads, draws its charts and is not blank`, async () => {
    const { page, problems } = await openPage(browser, entry.page);
    try {
      const state = await page.evaluate(() => ({ ...window.stratagemPage }));
      assert.equal(state.ready, true);
      assert.ok(state.charts >= 2, `${state.charts} charts drawn`);
      const image = await decodePng(browser, await page.screenshot());
      assert.ok(distinctColors(image) > 20, 'the page is not blank');
      assert.deepEqual(problems, []);
    } finally {
      await page.close();
    }
  });
}
