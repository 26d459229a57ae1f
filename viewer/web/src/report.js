// The benchmark report page (`stratagem.report/1`): per experiment a box plot of the solved
// runs' planning times beside the paper's medians and a bar chart of success rates, then a
// table of every row.

import { Chart, PALETTE } from './charts.js';
import { addStyle, el } from './dom.js';
import { BASE_CSS, REPORT_CSS } from './style.js';

const PAPER_COLOR = '#d62728';

/** A number with 3 significant digits, or '–'. */
function fmt(value, unit = '') {
  return value === null || value === undefined || !Number.isFinite(value) ? '–' : `${Number(value.toPrecision(3))}${unit}`;
}

/** The experiments in the order of `rows`: `[{id, title, rows}]`. */
function experiments(bench) {
  const byId = new Map();
  for (const row of bench.rows) {
    if (!byId.has(row.experiment)) byId.set(row.experiment, { id: row.experiment, title: row.title, rows: [] });
    byId.get(row.experiment).rows.push(row);
  }
  return [...byId.values()];
}

/** The planning times of the solved runs of one experiment and planner. */
function solvedTimes(bench, experiment, planner) {
  return bench.results
    .filter((r) => r.experiment === experiment && r.planner === planner && r.status === 'solved')
    .map((r) => r.time_s);
}

/** A new chart in a box of `container`. */
function chartIn(container, config) {
  const canvas = el('canvas');
  container.append(el('div', { class: 'chart-box' }, canvas));
  return new Chart(canvas, config);
}

/** Short horizontal marks beside each box at the paper's median time, labelled. */
function paperMarks(rows) {
  const marks = {};
  rows.forEach((row, k) => {
    const time = row.paper?.time_s;
    if (time === undefined || time === null) return;
    marks[`paper${k}`] = {
      type: 'line', xMin: k + 0.22, xMax: k + 0.48, yMin: time, yMax: time, borderColor: PAPER_COLOR, borderWidth: 3,
      label: { display: true, content: `paper ${fmt(time, ' s')}`, yAdjust: -10, font: { size: 9 }, color: PAPER_COLOR, backgroundColor: 'rgba(0,0,0,0)', padding: 0 },
    };
  });
  return marks;
}

/** A log axis range `[min, max]` of whole decades that holds every value with some room. */
function logRange(values) {
  const positive = values.filter((v) => Number.isFinite(v) && v > 0);
  if (positive.length === 0) return [0.01, 10];
  const decade = (v, round) => 10 ** round(Math.log10(v));
  return [decade(Math.min(...positive) / 1.3, Math.floor), decade(Math.max(...positive) * 1.3, Math.ceil)];
}

/** The box plot (log scale) of one experiment's solved planning times, one box per planner. */
function timeChart(container, bench, experiment) {
  const times = experiment.rows.map((row) => solvedTimes(bench, experiment.id, row.planner));
  const [min, max] = logRange([...times.flat(), ...experiment.rows.map((row) => row.paper?.time_s), bench.budget_s]);
  const budget = { type: 'line', yMin: bench.budget_s, yMax: bench.budget_s, borderColor: '#888', borderDash: [5, 4], borderWidth: 1, label: { display: true, content: `budget ${bench.budget_s} s`, position: 'start', font: { size: 9 } } };
  return chartIn(container, {
    type: 'boxplot',
    data: {
      labels: experiment.rows.map((row) => row.planner),
      datasets: [{
        label: 'ours: solved runs (box: quartiles, whiskers: 1.5 IQR)',
        data: times,
        backgroundColor: 'rgba(78, 121, 167, 0.35)', borderColor: PALETTE[0], borderWidth: 1.5,
        itemRadius: 2.5, itemBackgroundColor: PALETTE[0], outlierBackgroundColor: PALETTE[0],
        barPercentage: 0.5,
      }],
    },
    options: {
      responsive: true, maintainAspectRatio: false,
      scales: { y: { type: 'logarithmic', min, max, title: { display: true, text: 'planning time (s, log)' } } },
      plugins: {
        title: { display: true, text: 'planning time of the solved runs; red: the paper’s median' },
        legend: { position: 'bottom' },
        annotation: { annotations: { budget, ...paperMarks(experiment.rows) } },
      },
    },
  });
}

/** The bar chart of one experiment's success rates: ours beside the paper's. */
function successChart(container, experiment) {
  const rows = experiment.rows;
  return chartIn(container, {
    type: 'bar',
    data: {
      labels: rows.map((row) => row.planner),
      datasets: [
        { label: 'ours', data: rows.map((row) => (row.runs > 0 ? row.successes / row.runs : null)), backgroundColor: PALETTE[0] },
        { label: 'paper', data: rows.map((row) => row.paper?.success ?? null), backgroundColor: PAPER_COLOR },
      ],
    },
    options: {
      responsive: true, maintainAspectRatio: false,
      scales: { y: { min: 0, max: 1, ticks: { callback: (v) => `${Math.round(v * 100)}%` }, title: { display: true, text: 'success rate' } } },
      plugins: { title: { display: true, text: 'success rate' }, legend: { position: 'bottom' } },
    },
  });
}

/** The table of every row: runs, successes, median, p90, the paper's time and the speed-up. */
function summaryTable(bench) {
  const head = ['experiment', 'planner', 'runs', 'successes', 'median', 'p90', 'paper time', 'speed-up'];
  const rows = bench.rows.map((row) => {
    const median = row.time_s?.median;
    const paper = row.paper?.time_s;
    const cells = [row.experiment, row.planner, row.runs, row.successes, fmt(median, ' s'), fmt(row.time_s?.p90, ' s'), fmt(paper, ' s'), fmt(paper / median, '×')];
    return el('tr', {}, ...cells.map((cell, k) => el('td', { class: k < 2 ? 'text' : '', text: String(cell) })));
  });
  return el('table', {}, el('tr', {}, ...head.map((h) => el('th', { text: h }))), ...rows);
}

/** The page header: title and how the benchmark ran. */
function header(data) {
  const b = data.bench;
  const meta = `${b.date ?? ''} · ${b.machine ?? ''} · ${b.runs} runs per row · budget ${b.budget_s} s · ${b.threads} threads · wall ${fmt(b.wall_s, ' s')}`;
  return el('header', {}, el('h1', { text: data.title }), el('span', { class: 'meta', text: meta }));
}

/** Builds the report page for `data` and fills `page` with `{ready, charts}`. */
export function mountReport(data, page) {
  addStyle(BASE_CSS + REPORT_CSS);
  const main = el('main');
  document.body.append(el('div', { class: 'report' }, header(data), main));
  let charts = 0;
  for (const experiment of experiments(data.bench)) {
    const pair = el('div', { class: 'pair' });
    main.append(el('section', { class: 'experiment' }, el('h2', { text: `${experiment.id} — ${experiment.title}` }), pair));
    timeChart(pair, data.bench, experiment);
    successChart(pair, experiment);
    charts += 2;
  }
  main.append(el('h2', { text: 'all rows' }), summaryTable(data.bench));
  Object.assign(page, { charts, ready: true });
}
