// Builds the viewer bundle: `node build.mjs OUTFILE` writes one minified IIFE script from
// src/main.js (three.js, urdf-loader, Chart.js and its plug-ins inlined), fit to be inlined
// in a page's <script> element.

import { build } from 'esbuild';
import { readFileSync } from 'node:fs';
import { dirname, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

const here = dirname(fileURLToPath(import.meta.url));
const outfile = process.argv[2];
if (!outfile) {
  console.error('usage: node build.mjs OUTFILE');
  process.exit(2);
}

await build({
  absWorkingDir: here,
  entryPoints: ['src/main.js'],
  outfile: resolve(process.cwd(), outfile),
  bundle: true,
  minify: true,
  format: 'iife',
  platform: 'browser',
  target: ['chrome100', 'firefox100', 'safari15'],
  charset: 'ascii',
  legalComments: 'eof',
  logLevel: 'warning',
});

// The page inlines the bundle in <script>…</script>: it must never close that element.
const text = readFileSync(resolve(process.cwd(), outfile), 'utf8');
if (/<\/script/i.test(text)) {
  console.error(`${outfile}: the bundle contains "</script" and cannot be inlined`);
  process.exit(1);
}
