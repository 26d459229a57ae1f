// `npm test`: builds the bundle, makes pages of the fixtures in a temporary folder with a
// pages.json, and runs the page tests on them (no C++ build needed).

import { execFileSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { isCommand } from './cli.mjs';
import { makePage } from './make_page.mjs';
import { requireChromium, runTests } from './run.mjs';

const here = dirname(fileURLToPath(import.meta.url));
const fixtures = join(here, 'fixtures');
const readJson = (name) => JSON.parse(readFileSync(join(fixtures, name), 'utf8'));

if (isCommand(import.meta.url)) {
  await requireChromium();
  const folder = mkdtempSync(join(tmpdir(), 'stratagem-pages-'));
  const bundleFile = join(folder, 'viewer.js');
  execFileSync(process.execPath, [join(here, '..', 'build.mjs'), bundleFile], { stdio: 'inherit' });
  const bundle = readFileSync(bundleFile, 'utf8');

  const report = { format: 'stratagem.report/1', title: 'benchmark (fixture)', bench: readJson('bench_small.json') };
  const pages = [
    { page: 'two_link.html', kind: 'plan', trajectory: 'two_link.trajectory.json', data: readJson('two_link.view.json') },
    { page: 'two_link_exec.html', kind: 'execution', execution: 'two_link.execution.json', data: readJson('two_link_exec.view.json') },
    { page: 'bench_small.html', kind: 'report', data: report },
  ];
  for (const { page, data, trajectory, execution } of pages) {
    writeFileSync(join(folder, page), makePage(data, bundle));
    for (const file of [trajectory, execution].filter(Boolean)) writeFileSync(join(folder, file), readFileSync(join(fixtures, file)));
  }
  writeFileSync(join(folder, 'pages.json'), JSON.stringify(pages.map(({ data, ...entry }) => entry), null, 1));

  const code = runTests({ ...process.env, STRATAGEM_PAGES: folder });
  if (code === 0) rmSync(folder, { recursive: true, force: true });
  else console.log(`pages kept in ${folder}`);
  process.exit(code);
}
