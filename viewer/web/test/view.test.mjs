// The plan and execution pages of $STRATAGEM_PAGES/pages.json, driven in headless chromium:
// they load without errors, show the configuration of their trajectory or execution file at
// each node time, highlight the active arcs and the current node, draw the active arcs'
// regions, render a 3-D view that is not blank and shows the regions' colours, and play an
// arc's span once its edge is clicked.

import assert from 'node:assert/strict';
import { basename } from 'node:path';
import { after, before, describe, test } from 'node:test';
import { decodePng, distinctColors, launchOrSkip, openPage, pixelsOfHue } from './browser.mjs';
import { arcRegionShapes, configurationAt, constrainedArcs, loadManifest, loadMotion } from './pages.mjs';

const HOLDS = '#2ca02c';
const VIOLATED = '#d62728';
const SCREENSHOTS_PER_PAGE = 2; // the first constrained arcs (a screenshot costs ~1 s in SwiftShader)
const entries = loadManifest().filter((entry) => entry.kind === 'plan' || entry.kind === 'execution');
const browser = entries.length > 0 ? await launchOrSkip() : null;
if (browser) after(() => browser.close());
else test('plan and execution pages', { skip: 'the manifest lists none' }, () => {});

/** Calls `stratagemPage.setTime(t)` and returns `stratagemPage[probe]()`. */
async function probeAt(page, t, probe) {
  return page.evaluate((time, name) => {
    window.stratagemPage.setTime(time);
    return window.stratagemPage[name]();
  }, t, probe);
}

/** The middle of an arc's span. */
const midpoint = (arc) => (arc.start + arc.end) / 2;

for (const entry of entries) {
  describe(`${entry.kind} page ${basename(entry.page)}`, () => {
    let page;
    let problems;
    let data;
    const motion = loadMotion(entry);

    before(async () => {
      ({ page, problems } = await openPage(browser, entry.page));
      data = await page.evaluate(() => JSON.parse(document.getElementById('stratagem-data').textContent));
    });
    after(() => page?.close());

    test('loads without console errors and is ready within 20 s', async (t) => {
      const state = await page.evaluate(() => ({ ...window.stratagemPage }));
      assert.equal(state.ready, true);
      assert.deepEqual(problems, []);
      assert.deepEqual(state.errors, []);
      assert.ok(state.firstFrameMs > 0, 'firstFrameMs is recorded');
      t.diagnostic(`first frame at ${state.firstFrameMs.toFixed(0)} ms`);
    });

    test('at each node time the robot has the configuration of the file', async () => {
      for (const [node, time] of Object.entries(motion.nodeTimes)) {
        const values = await probeAt(page, time, 'jointValues');
        const expected = configurationAt(motion, time);
        motion.jointNames.forEach((name, k) => {
          assert.ok(name in values, `joint ${name} is reported`);
          const gap = Math.abs(values[name] - expected[k]);
          assert.ok(gap <= 1e-6, `node ${node} at ${time} s: ${name} = ${values[name]}, expected ${expected[k]}`);
        });
        const current = await page.evaluate(() => window.stratagemPage.currentNode());
        assert.notEqual(current, '', `a current node is highlighted at node ${node}`);
      }
    });

    test('at the middle of each constrained arc the graph highlights the active arcs', async () => {
      const arcs = constrainedArcs(data);
      assert.ok(arcs.length > 0, 'the page has constrained arcs');
      for (const arc of arcs) {
        const highlighted = (await probeAt(page, midpoint(arc), 'highlightedArcs')).sort();
        const active = (await page.evaluate(() => window.stratagemPage.activeArcs())).sort();
        assert.deepEqual(highlighted, active, `at ${midpoint(arc)} s`);
        assert.ok(highlighted.includes(`${arc.from}->${arc.to}`), `${arc.from}->${arc.to} is highlighted`);
      }
    });

    test("at the middle of each constrained arc the scene shows the arc's regions", async () => {
      for (const arc of constrainedArcs(data)) {
        const mid = midpoint(arc);
        const inScene = await probeAt(page, mid, 'regionsInScene');
        const shapes = new Set(inScene.map((r) => r.shape));
        const activeRegions = { ...data, regions: data.regions.filter((r) => r.start <= mid && mid <= r.end) };
        for (const shape of arcRegionShapes(activeRegions, arc)) {
          assert.ok(shapes.has(shape), `a ${shape} region of ${arc.from}->${arc.to} is drawn at ${mid} s`);
        }
      }
    });

    test('the 3-D view is not blank and shows the colours of the regions drawn', async (t) => {
      const canvas = await page.$('.stage canvas');
      for (const arc of constrainedArcs(data).slice(0, SCREENSHOTS_PER_PAGE)) {
        const inScene = await probeAt(page, midpoint(arc), 'regionsInScene');
        const image = await decodePng(browser, await canvas.screenshot());
        assert.ok(distinctColors(image) > 64, `the view at ${midpoint(arc)} s is not blank`);
        for (const color of new Set(inScene.map((r) => r.color).filter((c) => c === HOLDS || c === VIOLATED))) {
          const count = pixelsOfHue(image, color);
          t.diagnostic(`${arc.from}->${arc.to}: ${count} pixels of ${color}`);
          assert.ok(count >= 50, `the view at ${midpoint(arc)} s shows ${color} (${count} pixels)`);
        }
      }
      assert.deepEqual(problems, [], 'no console errors while driven');
    });

    test("clicking an arc's edge jumps to its start, shades its span, and play runs within it", async () => {
      const arc = constrainedArcs(data)[0];
      const key = `${arc.from}->${arc.to}`;
      const shown = await page.evaluate((title) => {
        const edge = [...document.querySelectorAll('.graph g.edge')].find((g) => g.querySelector('title').textContent.trim() === title);
        edge.querySelector('path').dispatchEvent(new MouseEvent('click', { bubbles: true }));
        return { time: window.stratagemPage.time, shaded: !document.querySelector('.span-shade').hidden };
      }, key);
      assert.ok(Math.abs(shown.time - arc.start) < 1e-9, `time ${shown.time} is the start of ${key}`);
      assert.ok(shown.shaded, 'the span is shaded on the slider');
      await page.click('.timeline .play');
      // Samples every 50 ms, at least 8 of them, until playback has moved (a loaded machine may
      // draw the first frames late), for 10 s at most.
      const seen = [];
      for (let k = 0; k < 200 && (k < 8 || seen.every((time) => time === arc.start)); k++) {
        await new Promise((resolve) => setTimeout(resolve, 50));
        seen.push(await page.evaluate(() => window.stratagemPage.time));
      }
      await page.click('.timeline .play');
      assert.ok(seen.some((time) => time !== arc.start), `playback moved: ${seen}`);
      for (const time of seen)
        assert.ok(time >= arc.start && time <= arc.end, `playback at ${time} within [${arc.start}, ${arc.end}]`);
      assert.deepEqual(problems, [], 'no console errors while played');
    });
  });
}
