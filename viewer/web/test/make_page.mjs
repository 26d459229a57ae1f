// Wraps a page's data and the viewer bundle in the HTML that DATA.md describes, as `stratagem
// view` does: `node test/make_page.mjs DATA.json OUT.html [--bundle viewer.js]` (default
// dist/viewer.js, made by `npm run build`).

import { readFileSync, writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { isCommand } from './cli.mjs';

const here = dirname(fileURLToPath(import.meta.url));

/** HTML text with `& < > "` escaped. */
function escapeHtml(text) {
  return String(text).replace(/[&<>"]/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;' })[c]);
}

/** The page for `data` (an object) and the bundle's text. */
export function makePage(data, bundle) {
  const json = JSON.stringify(data).replaceAll('<', '\\u003c');
  return (
    `<!doctype html><html><head><meta charset="utf-8"><title>${escapeHtml(data.title ?? 'stratagem')}</title></head><body>\n` +
    `<script id="stratagem-data" type="application/json">${json}</script>\n` +
    `<script>${bundle}</script></body></html>\n`
  );
}

if (isCommand(import.meta.url)) {
  const [dataFile, outFile, flag, bundleFile = join(here, '..', 'dist', 'viewer.js')] = process.argv.slice(2);
  if (!dataFile || !outFile || (flag !== undefined && flag !== '--bundle')) {
    console.error('usage: node test/make_page.mjs DATA.json OUT.html [--bundle viewer.js]');
    process.exit(2);
  }
  const data = JSON.parse(readFileSync(dataFile, 'utf8'));
  writeFileSync(outFile, makePage(data, readFileSync(bundleFile, 'utf8')));
}
