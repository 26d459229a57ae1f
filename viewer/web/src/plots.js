// The view page's plots: every constraint margin over time, and for executions each force
// sensor's components with its thresholds and the events; a cursor line at the current time.

import { Chart, PALETTE, withAlpha } from './charts.js';
import { el } from './dom.js';
import { arcKey } from './timing.js';

const AXES = ['x', 'y', 'z'];
const AXIS_COLORS = ['#e15759', '#59a14f', '#4e79a7'];
const LEGEND_ALL = 8; // up to this many margin series, the legend lists them all

/** `{x, y}` points of parallel time and value arrays (null values leave gaps). */
function points(times, values) {
  return times.map((t, k) => ({ x: t, y: values[k] ?? null }));
}

/** A vertical line annotation at `x`. */
function verticalLine(x, color, extra = {}) {
  return { type: 'line', xMin: x, xMax: x, borderColor: color, borderWidth: 1.5, ...extra };
}

/** A line chart over time in a new box of `container`; `legendFilter(dataset)` picks the legend's entries. */
function timeChart(container, { title, yTitle, datasets, annotations, range, legendFilter = () => true }) {
  const canvas = el('canvas');
  container.append(el('div', { class: 'chart-box' }, canvas));
  return new Chart(canvas, {
    type: 'line',
    data: { datasets },
    options: {
      responsive: true,
      maintainAspectRatio: false,
      parsing: false,
      normalized: true,
      interaction: { mode: 'nearest', intersect: false },
      elements: { point: { radius: 0 }, line: { tension: 0 } },
      scales: {
        x: { type: 'linear', min: range[0], max: range[1], title: { display: true, text: 'time (s)' } },
        y: { title: { display: true, text: yTitle } },
      },
      plugins: {
        title: { display: true, text: title },
        legend: {
          position: 'bottom',
          labels: { boxWidth: 12, font: { size: 10 }, filter: (item, chartData) => legendFilter(chartData.datasets[item.datasetIndex]) },
        },
        annotation: { annotations: { cursor: verticalLine(range[0], '#222'), ...annotations } },
      },
    },
  });
}

/**
 * The margins chart: one series per constraint, a dashed zero line. With more than
 * LEGEND_ALL series the legend lists only those `isActive(where)` (the others fade).
 */
function marginChart(container, margins, range, isActive) {
  const datasets = margins.map((m, k) => ({
    label: `${m.where}: ${m.what}`,
    data: points(m.times, m.values),
    borderColor: PALETTE[k % PALETTE.length],
    borderWidth: 1,
    where: m.where,
  }));
  const zero = { type: 'line', yMin: 0, yMax: 0, borderColor: '#555', borderWidth: 1, borderDash: [6, 4] };
  const all = margins.length <= LEGEND_ALL;
  const title = `constraint margins (≥ 0 holds)${all ? '' : '; legend: the active ones'}`;
  const legendFilter = (dataset) => all || isActive(dataset.where);
  return timeChart(container, { title, yTitle: 'margin (m or rad)', datasets, annotations: { zero }, range, legendFilter });
}

/** `FROM->TO` of a threshold's arc, whether written `A->B` or `arc A -> B`. */
function thresholdArc(arc) {
  return String(arc).replace(/^arc\s+/, '').replace(/\s*->\s*/, '->');
}

/** Horizontal threshold lines (over the arc's span when known), coloured by axis. */
function thresholdLines(thresholds, spans) {
  const lines = {};
  thresholds.forEach((th, k) => {
    const key = thresholdArc(th.arc);
    const span = spans.get(key) ?? {};
    for (const [bound, value] of [['min', th.min], ['max', th.max]]) {
      if (value === null || value === undefined) continue;
      const text = `${key}: f${AXES[th.axis]} ${bound === 'min' ? '≥' : '≤'} ${value}`;
      lines[`th${k}${bound}`] = {
        type: 'line', yMin: value, yMax: value, xMin: span.start, xMax: span.end,
        borderColor: AXIS_COLORS[th.axis], borderWidth: 1.5, borderDash: [4, 3],
        label: { display: true, content: text, position: 'end', font: { size: 9 }, backgroundColor: 'rgba(255,255,255,0.85)', color: '#333' },
      };
    }
  });
  return lines;
}

/** The events as labelled vertical marks. */
function eventLines(events) {
  const lines = {};
  events.forEach((event, k) => {
    const about = event.node ?? (event.from ? `${event.from}->${event.to}` : (event.object ?? ''));
    lines[`event${k}`] = verticalLine(event.t, '#888', {
      borderWidth: 1,
      borderDash: [2, 3],
      label: { display: true, content: `${event.kind} ${about}`.trim(), position: 'start', rotation: -90, font: { size: 9 }, backgroundColor: 'rgba(255,255,255,0.85)', color: '#333' },
    });
  });
  return lines;
}

/** One force sensor's chart: fx, fy, fz with its thresholds and the events. */
function forceChart(container, name, sensor, events, spans, range) {
  const datasets = AXES.map((axis, a) => ({
    label: `f${axis}`,
    data: points(sensor.times, sensor.force.map((f) => f[a])),
    borderColor: AXIS_COLORS[a],
    borderWidth: 1.5,
  }));
  const annotations = { ...eventLines(events), ...thresholdLines(sensor.thresholds ?? [], spans) };
  return timeChart(container, { title: `force at ${name} (in frame ${sensor.frame ?? name})`, yTitle: 'force (N)', datasets, annotations, range });
}

/** Emphasises the margin series whose `where` is in `active`, fades the others. */
function emphasise(chart, active) {
  chart.data.datasets.forEach((dataset, k) => {
    const color = PALETTE[k % PALETTE.length];
    const on = active.has(dataset.where);
    dataset.borderColor = on ? color : withAlpha(color, 0.35);
    dataset.borderWidth = on ? 2.5 : 1;
  });
}

/**
 * The plots of a view page in `container`. Returns `{count, setTime(t, activeWheres)}`:
 * moves every cursor to t and emphasises the margins whose `where` is in `activeWheres`.
 */
export function createPlots(container, data) {
  const range = [data.times[0], data.times[data.times.length - 1]];
  const spans = new Map(data.arcs.map((arc) => [arcKey(arc), arc]));
  let active = new Set();
  const charts = [];
  const margins = data.margins.length > 0 ? marginChart(container, data.margins, range, (where) => active.has(where)) : null;
  if (margins) charts.push(margins);
  for (const [name, sensor] of Object.entries(data.forces ?? {})) {
    charts.push(forceChart(container, name, sensor, data.events ?? [], spans, range));
  }
  let emphasised = '';
  return {
    count: charts.length,
    setTime(t, activeWheres) {
      const key = [...activeWheres].sort().join('\n');
      active = activeWheres;
      if (margins && key !== emphasised) emphasise(margins, activeWheres);
      emphasised = key;
      for (const chart of charts) {
        Object.assign(chart.options.plugins.annotation.annotations.cursor, { xMin: t, xMax: t });
        chart.update('none');
      }
    },
  };
}
