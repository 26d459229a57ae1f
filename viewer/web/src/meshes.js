// The meshes embedded in the page (`robot.meshes`): looked up by URI, decoded from base64 and
// parsed with three.js's loaders, each file once.

import { LoadingManager, Mesh, MeshPhongMaterial } from 'three';
import { STLLoader } from 'three/examples/jsm/loaders/STLLoader.js';
import { ColladaLoader } from 'three/examples/jsm/loaders/ColladaLoader.js';
import { OBJLoader } from 'three/examples/jsm/loaders/OBJLoader.js';

const IMAGE_TYPES = { png: 'image/png', jpg: 'image/jpeg', jpeg: 'image/jpeg' };
// A 1×1 white PNG, for a texture that is not embedded (so nothing is fetched from disk).
const BLANK_IMAGE =
  'data:image/png;base64,iVBORw0KGgoAAAANSUhEUgAAAAEAAAABCAAAAAA6fptVAAAACklEQVR4nGP4DwABAQEAsTj2FAAAAABJRU5ErkJggg==';

/** Bytes of a base64 string. */
function decodeBase64(text) {
  const binary = atob(text);
  const bytes = new Uint8Array(binary.length);
  for (let k = 0; k < binary.length; k++) bytes[k] = binary.charCodeAt(k);
  return bytes;
}

/** `a/b/../c` → `a/c`, keeping a `scheme://` prefix. */
function normalizePath(uri) {
  const out = [];
  for (const part of uri.split('/')) {
    if (part === '..' && out.length > 0 && out[out.length - 1] !== '') out.pop();
    else if (part !== '.') out.push(part);
  }
  return out.join('/');
}

/** How many trailing path components two URIs share (case-insensitive). */
function sharedTail(a, b) {
  const pa = a.toLowerCase().split('/');
  const pb = b.toLowerCase().split('/');
  let n = 0;
  while (n < pa.length && n < pb.length && pa[pa.length - 1 - n] === pb[pb.length - 1 - n]) n++;
  return n;
}

/** The key of `meshes` for `uri`: itself when present, else the key sharing the longest path tail (at least the file name). */
function findMeshKey(meshes, uri) {
  if (uri in meshes) return uri;
  const wanted = normalizePath(uri);
  let best = null;
  let bestShared = 0;
  for (const key of Object.keys(meshes)) {
    const shared = sharedTail(normalizePath(key), wanted);
    if (shared > bestShared) [best, bestShared] = [key, shared];
  }
  return best;
}

/** The directory part of a URI, with its trailing slash. */
function directoryOf(uri) {
  return uri.slice(0, uri.lastIndexOf('/') + 1);
}

/** Parses one embedded file into what `instantiate` copies: a geometry (STL) or an object (DAE, OBJ). */
function parseEntry(entry, key, manager) {
  const bytes = decodeBase64(entry.base64);
  const format = String(entry.format).toLowerCase();
  if (format === 'stl') return { geometry: new STLLoader(manager).parse(bytes.buffer) };
  const text = new TextDecoder().decode(bytes);
  if (format === 'dae') {
    const dae = new ColladaLoader(manager).parse(text, directoryOf(key));
    // The vertices are taken in the link or object frame whatever the file's up axis, as DART
    // reads them and as urdf-loader places a robot's meshes; only the unit's scale is kept.
    dae?.scene.rotation.set(0, 0, 0);
    return dae ? { object: dae.scene, ownMaterials: true } : null;
  }
  if (format === 'obj') return { object: new OBJLoader(manager).parse(text), ownMaterials: false };
  console.warn(`stratagem viewer: mesh ${key} has the unknown format "${entry.format}"`);
  return null;
}

/** parseEntry, or null and a console warning when the file does not parse. */
function tryParse(entry, key, manager) {
  try {
    return parseEntry(entry, key, manager);
  } catch (error) {
    console.warn(`stratagem viewer: mesh ${key} could not be parsed: ${error.message}`);
    return null;
  }
}

/** A copy of a parsed entry, `material` applied unless a DAE brings its own. */
function copyOf(parsed, material) {
  if (parsed.geometry) return new Mesh(parsed.geometry, material);
  const object = parsed.object.clone();
  if (!parsed.ownMaterials) {
    object.traverse((child) => {
      if (child.isMesh) child.material = material;
    });
  }
  return object;
}

/**
 * The mesh library of a page: `instantiate(uri, material)` gives a new three.js object for an
 * embedded mesh (null and a console warning when missing); `manager` is the LoadingManager
 * whose URL modifier serves embedded images (textures) and never reaches the disk;
 * `whenIdle()` resolves once the images it started have loaded.
 */
export function createMeshLibrary(meshes = {}) {
  const parsed = new Map();
  const warned = new Set();
  const warnOnce = (message) => {
    if (!warned.has(message)) console.warn(message);
    warned.add(message);
  };
  let loading = false;
  const waiting = [];
  const manager = new LoadingManager(() => {
    loading = false;
    waiting.splice(0).forEach((resolve) => resolve());
  });
  manager.onStart = () => {
    loading = true;
  };
  manager.setURLModifier((url) => {
    if (/^(data|blob):/.test(url)) return url;
    const uri = normalizePath(url);
    const key = findMeshKey(meshes, uri);
    const type = key && IMAGE_TYPES[String(meshes[key].format).toLowerCase()];
    if (type) return `data:${type};base64,${meshes[key].base64}`;
    warnOnce(`stratagem viewer: image ${uri} is not embedded; drawn blank`);
    return BLANK_IMAGE;
  });

  function instantiate(uri, material = new MeshPhongMaterial()) {
    const key = findMeshKey(meshes, uri);
    if (key === null) {
      warnOnce(`stratagem viewer: mesh ${uri} is not embedded; not drawn`);
      return null;
    }
    if (!parsed.has(key)) parsed.set(key, tryParse(meshes[key], key, manager));
    const entry = parsed.get(key);
    return entry ? copyOf(entry, material) : null;
  }
  const whenIdle = () => (loading ? new Promise((resolve) => waiting.push(resolve)) : Promise.resolve());
  return { instantiate, manager, whenIdle };
}
