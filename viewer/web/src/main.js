// The bundle's entry: reads the page's data and builds the page its `format` names.

import { mountReport } from './report.js';
import { mountView } from './view.js';

const MOUNTS = { 'stratagem.view/1': mountView, 'stratagem.report/1': mountReport };

/** `window.stratagemPage` with an `errors` array that collects uncaught errors and rejections. */
function pageState() {
  const page = { ready: false, errors: [] };
  window.addEventListener('error', (event) => page.errors.push(String(event.message)));
  window.addEventListener('unhandledrejection', (event) => page.errors.push(String(event.reason)));
  window.stratagemPage = page;
  return page;
}

/** Builds the page from the `#stratagem-data` JSON; a failure is shown on the page and logged. */
function main() {
  const page = pageState();
  try {
    const data = JSON.parse(document.getElementById('stratagem-data').textContent);
    const mount = MOUNTS[data.format];
    if (!mount) throw new Error(`unknown page format "${data.format}"`);
    mount(data, page);
  } catch (error) {
    page.errors.push(String(error));
    document.body.append(Object.assign(document.createElement('pre'), { textContent: `stratagem viewer: ${error.stack || error}` }));
    console.error(error);
  }
}

main();
