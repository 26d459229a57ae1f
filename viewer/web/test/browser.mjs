// Headless chromium for the tests: launching it (or skipping with exit code 77 when it cannot
// start), opening a page with its console errors collected, and reading a screenshot's pixels.

import puppeteer from 'puppeteer-core';
import { pathToFileURL } from 'node:url';

export const SKIP = 77;
const CHROMIUM = process.env.CHROMIUM || '/usr/bin/chromium';
const ARGS = ['--no-sandbox', '--enable-unsafe-swiftshader', '--use-angle=swiftshader', '--ignore-gpu-blocklist'];

/** A headless chromium, or null when it cannot be started (the reason printed once). */
export async function tryLaunch() {
  try {
    return await puppeteer.launch({ executablePath: CHROMIUM, headless: true, args: ARGS, protocolTimeout: 120000 });
  } catch (error) {
    console.log(`chromium could not start: ${String(error.message).split('\n')[0]}`);
    return null;
  }
}

/** A headless chromium; when it cannot be started, exits the process with code 77 (skip). */
export async function launchOrSkip() {
  const browser = await tryLaunch();
  if (!browser) process.exit(SKIP);
  return browser;
}

/**
 * Opens `file` in a new page of `browser` and waits (up to `timeoutMs`) for
 * `stratagemPage.ready`. Returns `{page, problems, loadMs}`, `problems` collecting console
 * errors and page errors as they come.
 */
export async function openPage(browser, file, { width = 1400, height = 900, timeoutMs = 20000 } = {}) {
  const page = await browser.newPage();
  await page.setViewport({ width, height });
  const problems = [];
  page.on('console', (message) => {
    if (message.type() === 'error') problems.push(`console error: ${message.text()}`);
  });
  page.on('pageerror', (error) => problems.push(`page error: ${error.message}`));
  const started = Date.now();
  await page.goto(pathToFileURL(file).href, { waitUntil: 'load', timeout: timeoutMs });
  await page.waitForFunction(() => window.stratagemPage && window.stratagemPage.ready === true, { timeout: timeoutMs, polling: 50 });
  return { page, problems, loadMs: Date.now() - started };
}

/**
 * The RGBA pixels of a PNG (a Buffer), decoded by the browser in a blank page:
 * `{width, height, data: Uint8Array}`.
 */
export async function decodePng(browser, png) {
  const page = await browser.newPage();
  try {
    const { width, height, pixels } = await page.evaluate(async (base64) => {
      const image = new Image();
      image.src = `data:image/png;base64,${base64}`;
      await image.decode();
      const canvas = new OffscreenCanvas(image.naturalWidth, image.naturalHeight);
      const context = canvas.getContext('2d');
      context.drawImage(image, 0, 0);
      const data = context.getImageData(0, 0, canvas.width, canvas.height).data;
      let binary = '';
      for (let k = 0; k < data.length; k += 0x8000) binary += String.fromCharCode(...data.subarray(k, k + 0x8000));
      return { width: canvas.width, height: canvas.height, pixels: btoa(binary) };
    }, Buffer.from(png).toString('base64'));
    return { width, height, data: new Uint8Array(Buffer.from(pixels, 'base64')) };
  } finally {
    await page.close();
  }
}

/** The number of distinct colours in an image (each channel quantised to 5 bits). */
export function distinctColors({ data }) {
  const seen = new Set();
  for (let k = 0; k < data.length; k += 4) seen.add(((data[k] >> 3) << 10) | ((data[k + 1] >> 3) << 5) | (data[k + 2] >> 3));
  return seen.size;
}

/** Hue (degrees) and saturation (0..1, HSV) of an RGB colour. */
function hueSaturation(r, g, b) {
  const max = Math.max(r, g, b);
  const spread = max - Math.min(r, g, b);
  if (spread === 0) return [0, 0];
  let hue;
  if (max === r) hue = ((g - b) / spread) % 6;
  else if (max === g) hue = (b - r) / spread + 2;
  else hue = (r - g) / spread + 4;
  return [(hue * 60 + 360) % 360, spread / max];
}

/**
 * How many pixels have the hue of `hex` (within `tolerance` degrees) and some saturation: the
 * colour of a translucent overlay blended with the greys behind it keeps its hue.
 */
export function pixelsOfHue({ data }, hex, { tolerance = 14, saturation = 0.18 } = {}) {
  const n = parseInt(hex.slice(1), 16);
  const [hue] = hueSaturation(n >> 16, (n >> 8) & 255, n & 255);
  let count = 0;
  for (let k = 0; k < data.length; k += 4) {
    const [h, s] = hueSaturation(data[k], data[k + 1], data[k + 2]);
    const gap = Math.abs(h - hue);
    if (s >= saturation && Math.min(gap, 360 - gap) <= tolerance) count++;
  }
  return count;
}
