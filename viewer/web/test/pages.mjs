// The pages under test: the manifest `$STRATAGEM_PAGES/pages.json` and what each view page
// should show, computed from its trajectory or execution file (not from the page).

import { readFileSync } from 'node:fs';
import { join } from 'node:path';

/** The manifest's entries with absolute paths: `[{page, kind, trajectory?, execution?}]`. */
export function loadManifest(folder = process.env.STRATAGEM_PAGES) {
  if (!folder) throw new Error('STRATAGEM_PAGES is not set (a folder holding pages.json)');
  const entries = JSON.parse(readFileSync(join(folder, 'pages.json'), 'utf8'));
  return entries.map((entry) => {
    const out = { ...entry };
    for (const key of ['page', 'trajectory', 'execution']) if (entry[key]) out[key] = join(folder, entry[key]);
    return out;
  });
}

/** The motion of a trajectory or execution file: `{jointNames, times, qs, nodeTimes}`. */
export function loadMotion(entry) {
  const file = JSON.parse(readFileSync(entry.trajectory ?? entry.execution, 'utf8'));
  const samples = entry.kind === 'execution' ? file.samples : file.points;
  return {
    jointNames: file.joint_names,
    times: samples.map((s) => s.t),
    qs: samples.map((s) => s.q),
    nodeTimes: file.node_times,
  };
}

/** The configuration at t, linear between the samples (clamped at the ends). */
export function configurationAt({ times, qs }, t) {
  if (t <= times[0]) return qs[0];
  const last = times.length - 1;
  if (t >= times[last]) return qs[last];
  let k = 0;
  while (times[k + 1] < t) k++;
  const u = (t - times[k]) / (times[k + 1] - times[k]);
  return qs[k].map((v, j) => v + (qs[k + 1][j] - v) * u);
}

/** The arcs of page data that have constraints (a region or a margin naming them). */
export function constrainedArcs(data) {
  const wheres = new Set([...data.regions, ...data.margins].map((c) => c.where));
  return data.arcs.filter((arc) => wheres.has(`arc ${arc.from} -> ${arc.to}`));
}

/** Whether a region can be drawn (a bounded outer size; a direction region is a cone). */
export function drawable(region) {
  const upper = (bound) => (Array.isArray(bound) ? bound[1] : bound ?? null);
  const p = region.params ?? {};
  if (region.direction) return region.shape === 'cone' && upper(p.half_angle) !== null;
  if (region.shape === 'box') return true;
  if (region.shape === 'sphere' || region.shape === 'cylinder') return upper(p.radius) !== null;
  if (region.shape === 'cone') return upper(p.half_angle) !== null;
  return false;
}

/** The shapes of an arc's drawable regions. */
export function arcRegionShapes(data, arc) {
  const where = `arc ${arc.from} -> ${arc.to}`;
  return [...new Set(data.regions.filter((r) => r.where === where && drawable(r)).map((r) => r.shape))];
}
