// Poses `[x, y, z, qw, qx, qy, qz]` as three.js transforms.

import { Quaternion, Vector3 } from 'three';

const qa = new Quaternion();
const qb = new Quaternion();

/** Sets `object`'s position and rotation from a pose. */
export function applyPose(object, pose) {
  object.position.set(pose[0], pose[1], pose[2]);
  object.quaternion.set(pose[4], pose[5], pose[6], pose[3]).normalize();
}

/** Sets `object` to the pose interpolated at a bracket of per-sample (or constant) `poses`. */
export function applyPoseAt(object, poses, { i, j, u }) {
  const a = poses.length === 1 ? poses[0] : poses[i];
  const b = poses.length === 1 ? poses[0] : poses[j];
  object.position.set(a[0], a[1], a[2]).lerp(new Vector3(b[0], b[1], b[2]), u);
  qa.set(a[4], a[5], a[6], a[3]).normalize();
  qb.set(b[4], b[5], b[6], b[3]).normalize();
  object.quaternion.slerpQuaternions(qa, qb, u);
}

/** The point interpolated at a bracket of per-sample (or constant) `[x, y, z]` points. */
export function pointAt(points, { i, j, u }) {
  const a = points.length === 1 ? points[0] : points[i];
  const b = points.length === 1 ? points[0] : points[j];
  return new Vector3(a[0], a[1], a[2]).lerp(new Vector3(b[0], b[1], b[2]), u);
}
