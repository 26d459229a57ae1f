// The scene's objects (`objects`): primitive or mesh shapes moved by their per-sample poses.

import {
  BoxGeometry,
  Color,
  CylinderGeometry,
  Group,
  Mesh,
  MeshPhongMaterial,
  SphereGeometry,
} from 'three';
import { applyPose, applyPoseAt } from './poses.js';

/** A three.js colour and opacity from `[r, g, b(, a)]` in 0..1 or a CSS colour string. */
function parseColor(color, fallback = '#8c8c8c') {
  if (Array.isArray(color)) {
    return { color: new Color(color[0], color[1], color[2]), opacity: color[3] ?? 1 };
  }
  return { color: new Color(typeof color === 'string' ? color : fallback), opacity: 1 };
}

/** The three.js object of a shape, or null (and a warning) when it cannot be drawn. */
function shapeObject(shape, material, library) {
  switch (shape.type) {
    case 'box':
      return new Mesh(new BoxGeometry(...shape.size), material);
    case 'sphere':
      return new Mesh(new SphereGeometry(shape.radius, 32, 16), material);
    case 'cylinder': {
      const geometry = new CylinderGeometry(shape.radius, shape.radius, shape.length, 32);
      return new Mesh(geometry.rotateX(Math.PI / 2), material);
    }
    case 'mesh': {
      const object = library.instantiate(shape.mesh, material);
      object?.scale.set(...(shape.scale ?? [1, 1, 1]));
      return object;
    }
    default:
      console.warn(`stratagem viewer: an object shape of type "${shape.type}" is not drawn`);
      return null;
  }
}

/** One object: a group at the object frame holding the shape at its origin. */
function buildObject(spec, library) {
  const { color, opacity } = parseColor(spec.color);
  const material = new MeshPhongMaterial({ color, opacity, transparent: opacity < 1, shininess: 20 });
  const frame = new Group();
  frame.name = spec.name;
  const shape = shapeObject(spec.shape, material, library);
  if (shape) {
    const holder = new Group();
    applyPose(holder, spec.origin ?? [0, 0, 0, 1, 0, 0, 0]);
    holder.add(shape);
    frame.add(holder);
  }
  return frame;
}

/** Adds the page's objects to `scene`; `update(bracket)` moves them to a time. */
export function createObjects(scene, specs, library) {
  const built = specs.map((spec) => ({ spec, frame: buildObject(spec, library) }));
  for (const { frame } of built) scene.add(frame);
  return {
    groups: built.map(({ frame }) => frame),
    update(at) {
      for (const { spec, frame } of built) applyPoseAt(frame, spec.poses, at);
    },
  };
}
