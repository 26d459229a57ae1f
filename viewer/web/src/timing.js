// Pure helpers over the page's display samples: interpolation and what is active when.

/** The bracketing samples of time `t` in increasing `times`: `{i, j, u}` with t ≈ times[i]·(1-u) + times[j]·u. */
export function bracket(times, t) {
  const last = times.length - 1;
  if (last <= 0 || t <= times[0]) return { i: 0, j: 0, u: 0 };
  if (t >= times[last]) return { i: last, j: last, u: 0 };
  let lo = 0;
  let hi = last;
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (times[mid] <= t) lo = mid;
    else hi = mid;
  }
  const span = times[hi] - times[lo];
  return { i: lo, j: hi, u: span > 0 ? (t - times[lo]) / span : 0 };
}

/** A bracket of the display samples as indices into a region's arrays, which start at its
 *  span's first sample (`samples: [first, last]`), clamped into the span. */
export function spanBracket([first, last], { i, j, u }) {
  const local = (k) => Math.min(Math.max(k, first), last) - first;
  return { i: local(i), j: local(j), u };
}

/** The index of the sample nearest to a bracket. */
export function nearestIndex({ i, j, u }) {
  return u < 0.5 ? i : j;
}

/** Entry `k` of a per-sample array, or its only entry when it holds one (a constant). */
export function perSample(values, k) {
  return values.length === 1 ? values[0] : values[k];
}

/** Linear interpolation of two equal-length number arrays. */
export function lerpArrays(a, b, u) {
  return a.map((v, k) => v + (b[k] - v) * u);
}

/** The median spacing of the display samples (the display step), seconds. */
function displayStep(times) {
  const gaps = [];
  for (let k = 1; k < times.length; k++) {
    if (times[k] > times[k - 1]) gaps.push(times[k] - times[k - 1]);
  }
  if (gaps.length === 0) return 0;
  gaps.sort((a, b) => a - b);
  return gaps[gaps.length >> 1];
}

/** How close to a node's time a node constraint counts as active, seconds. */
export function nodeWindow(times) {
  return Math.max(displayStep(times) / 2, 0.05);
}

/** The `FROM->TO` key of an arc (the title Graphviz gives its edge). */
export function arcKey(arc) {
  return `${arc.from}->${arc.to}`;
}

/** Whether the arc spans time `t`. */
export function arcActive(arc, t) {
  return arc.start <= t && t <= arc.end;
}

/** Whether a region is drawn at time `t`: an arc's on its span, a node's within `nearNode` s of its time. */
export function regionActive(region, t, nearNode) {
  if (region.where.startsWith('node ')) return Math.abs(t - region.start) <= nearNode;
  return region.start <= t && t <= region.end;
}

/** The node at time `t`: the nearest within 0.05 s, else the last one passed; null before the first. */
export function currentNode(nodes, t) {
  let passed = null;
  let nearest = null;
  for (const node of nodes) {
    const gap = Math.abs(node.time - t);
    if (gap <= 0.05 && (nearest === null || gap < Math.abs(nearest.time - t))) nearest = node;
    if (node.time <= t) passed = node;
  }
  return (nearest || passed)?.id ?? null;
}
