// The robot: its URDF parsed by urdf-loader, meshes taken from the page, joints set by name.

import URDFLoader from 'urdf-loader';

/**
 * The urdf-loader robot of `robot` (the page's `robot` entry), built synchronously with the
 * meshes of `library`. A `package://PKG/PATH` or relative filename reaches the library exactly
 * as the URDF writes it. Joint limits are not enforced: the page shows the data as it is.
 */
export function loadRobot(robot, library) {
  const loader = new URDFLoader(library.manager);
  loader.packages = (pkg) => `package://${pkg}`;
  loader.loadMeshCb = (uri, manager, material, done) => done(library.instantiate(uri, material));
  const model = loader.parse(robot.urdf);
  for (const joint of Object.values(model.joints)) joint.ignoreLimits = true;
  const missing = robot.joint_names.filter((name) => !(name in model.joints));
  if (missing.length > 0) console.warn(`stratagem viewer: the URDF has no joint ${missing.join(', ')}`);
  return model;
}

/** Sets the robot's joints `names[k]` to `values[k]` (mimic joints follow). */
export function setJoints(model, names, values) {
  names.forEach((name, k) => model.joints[name]?.setJointValue(values[k]));
  model.updateMatrixWorld(true);
}

/** `{name: value}` of the robot's joints `names`, read back from urdf-loader. */
export function readJoints(model, names) {
  const out = {};
  for (const name of names) {
    const joint = model.joints[name];
    out[name] = joint ? joint.angle : null;
  }
  return out;
}
