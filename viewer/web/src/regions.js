// The constraint regions (`regions`): translucent shapes in their frames, shown while active and
// coloured by whether the constraint holds at the current sample.

import {
  BoxGeometry,
  ConeGeometry,
  CylinderGeometry,
  DoubleSide,
  EdgesGeometry,
  Group,
  LineBasicMaterial,
  LineSegments,
  Mesh,
  MeshPhongMaterial,
  SphereGeometry,
} from 'three';
import { applyPoseAt, pointAt } from './poses.js';
import { nearestIndex, nodeWindow, perSample, regionActive, spanBracket } from './timing.js';

/** Region colours: the constraint holds, is violated, or is not evaluated at this sample. */
const HOLDS_COLOR = '#2ca02c';
const VIOLATED_COLOR = '#d62728';
const UNKNOWN_COLOR = '#9a9a9a';

const OPACITY = 0.35;
const DIRECTION_LENGTH = 0.15; // m, the display length of a direction cone
const CONE_HEIGHT = 0.3; // m, a position cone's height when params.z gives none
const OPEN_BOX = 0.3; // m, where a box unbounded both ways along an axis is cut, about the frame origin
const SLAB = 0.01; // m, the thickness drawn beyond a half-space's bound
const OVERLAY_RADIUS = 0.3; // m: a bounded region up to this size is drawn over everything
const OPEN_CYLINDER = 0.5; // m, where a cylinder's unbounded end is cut
const WIDEST_CONE = 1.4; // rad; wider half angles are drawn as a spherical cap

/** The upper bound of a `[lo, hi]` interval (or a plain number), null when unbounded. */
function upper(bound) {
  return Array.isArray(bound) ? bound[1] : (bound ?? null);
}

/**
 * A box from `min`/`max`. Along an axis unbounded on both sides it spans ±OPEN_BOX about the
 * frame origin; along an axis bounded on one side only (a half-space: above a table top) it is
 * a SLAB thick beyond its bound, so the boundary is drawn, not a block of space.
 */
function boxGeometry({ min, max }) {
  const lo = min.map((v, k) => v ?? (max[k] === null ? -OPEN_BOX : max[k] - SLAB));
  const hi = max.map((v, k) => v ?? (min[k] === null ? OPEN_BOX : min[k] + SLAB));
  const size = hi.map((v, k) => Math.max(v - lo[k], 1e-4));
  const geometry = new BoxGeometry(...size);
  return geometry.translate(...lo.map((v, k) => v + size[k] / 2));
}

/** A cylinder about z: outer radius, z span cut at ±OPEN_CYLINDER; null when the radius is unbounded. */
function cylinderGeometry({ radius, z }) {
  const r = upper(radius);
  if (r === null) return null;
  const lo = z?.[0] ?? -OPEN_CYLINDER;
  const hi = z?.[1] ?? Math.max(OPEN_CYLINDER, lo + OPEN_CYLINDER);
  const geometry = new CylinderGeometry(r, r, Math.max(hi - lo, 1e-4), 48, 1, true);
  return geometry.rotateX(Math.PI / 2).translate(0, 0, (lo + hi) / 2);
}

/** The directions within `halfAngle` of +z, apex at the origin, `height` long along z (a cap of that radius when wide). */
function coneGeometry(halfAngle, height) {
  if (halfAngle > WIDEST_CONE) {
    const cap = new SphereGeometry(height, 48, 24, 0, 2 * Math.PI, 0, Math.min(halfAngle, Math.PI));
    return cap.rotateX(Math.PI / 2);
  }
  const cone = new ConeGeometry(height * Math.tan(halfAngle), height, 48, 1, true);
  return cone.translate(0, -height / 2, 0).rotateX(-Math.PI / 2);
}

/** Whether a region's geometry fits in a ball of OVERLAY_RADIUS (a large one would veil the scene). */
function small(geometry) {
  geometry.computeBoundingSphere();
  return geometry.boundingSphere.radius <= OVERLAY_RADIUS;
}

/** Whether every bound the region is drawn from is finite (null is unbounded). */
function bounded({ params = {}, direction }) {
  const used = direction ? [params.half_angle] : Object.values(params);
  return used.every((bounds) => [bounds].flat().every((v) => v !== null));
}

/** The geometry of a region in its frame, or null when it cannot be drawn. */
function regionGeometry(region) {
  const { shape, params = {}, direction } = region;
  if (direction) {
    const half = upper(params.half_angle);
    return shape === 'cone' && half !== null ? coneGeometry(half, DIRECTION_LENGTH) : null;
  }
  switch (shape) {
    case 'box':
      return boxGeometry(params);
    case 'sphere': {
      const r = upper(params.radius);
      return r === null ? null : new SphereGeometry(r, 40, 20);
    }
    case 'cylinder':
      return cylinderGeometry(params);
    case 'cone': {
      const half = upper(params.half_angle);
      return half === null ? null : coneGeometry(half, upper(params.z) ?? CONE_HEIGHT);
    }
    default:
      return null;
  }
}

/**
 * The translucent mesh and outline of one region, tagged with its index. A small bounded region
 * is an `overlay`, drawn over everything (no depth test): it is often inside what it constrains
 * (a cone about a grasped block's axis, under the hand) and must still be seen. A large one, or
 * one cut from an unbounded region (a half-space above a table), stays in the scene's depth, or
 * it would veil the scene.
 */
function regionGroup(geometry, index, overlay) {
  const surface = new MeshPhongMaterial({
    transparent: true,
    opacity: OPACITY,
    depthWrite: false,
    depthTest: !overlay,
    side: DoubleSide,
  });
  const outline = new LineBasicMaterial({ transparent: true, opacity: 0.8, depthTest: !overlay });
  const group = new Group();
  group.add(new Mesh(geometry, surface), new LineSegments(new EdgesGeometry(geometry, 25), outline));
  group.userData.regionIndex = index;
  group.renderOrder = 1;
  return group;
}

/** `holds` at a bracket: the nearest sample's value, else the other side's (null outside the span). */
function holdsAt(holds, at) {
  if (!holds || holds.length === 0) return null;
  const near = nearestIndex(at);
  return perSample(holds, near) ?? perSample(holds, near === at.i ? at.j : at.i) ?? null;
}

/** The colour of a holds value. */
function holdsColor(holds) {
  if (holds === null) return UNKNOWN_COLOR;
  return holds ? HOLDS_COLOR : VIOLATED_COLOR;
}

/** Moves, colours and shows one region at time `t` (`at`: its bracket of the display samples). */
function updateRegion({ region, group }, t, at, nearNode) {
  group.visible = regionActive(region, t, nearNode);
  if (!group.visible) return;
  const local = spanBracket(region.samples, at);
  applyPoseAt(group, region.poses, local);
  if (region.direction) group.position.copy(pointAt(region.anchors, local));
  const holds = holdsAt(region.holds, local);
  const color = holdsColor(holds);
  group.userData.holds = holds;
  group.userData.color = color;
  for (const child of group.children) child.material.color.set(color);
}

/**
 * Adds the page's drawable regions to `scene` (hidden); `update(t, bracket)` shows those
 * active at t in their frames and colours them by `holds`.
 */
export function createRegions(scene, data) {
  const nearNode = nodeWindow(data.times);
  const drawn = [];
  data.regions.forEach((region, index) => {
    const geometry = regionGeometry(region);
    if (!geometry) return;
    const group = regionGroup(geometry, index, bounded(region) && small(geometry));
    group.visible = false;
    scene.add(group);
    drawn.push({ region, group });
  });
  return {
    update(t, at) {
      for (const entry of drawn) updateRegion(entry, t, at, nearNode);
    },
  };
}

/** `[{index, shape, where, holds, color}]` of the region meshes visible in `scene` now. */
export function regionsInScene(scene, regions) {
  const out = [];
  scene.traverseVisible((object) => {
    const index = object.userData.regionIndex;
    if (index === undefined) return;
    const { shape, where } = regions[index];
    out.push({ index, shape, where, holds: object.userData.holds, color: object.userData.color });
  });
  return out;
}
