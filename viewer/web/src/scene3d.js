// The 3-D stage: renderer, z-up camera, lights, floor grid and orbit controls; drawn on demand.

import {
  Box3,
  Color,
  DirectionalLight,
  GridHelper,
  HemisphereLight,
  PerspectiveCamera,
  Scene,
  Sphere,
  Vector2,
  Vector3,
  WebGLRenderer,
} from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';

/** Lights for a z-up world. */
function addLights(scene) {
  const sky = new HemisphereLight(0xffffff, 0x8a8a80, 1.6);
  sky.position.set(0, 0, 1);
  const sun = new DirectionalLight(0xffffff, 1.8);
  sun.position.set(2.5, 1.5, 4);
  const fill = new DirectionalLight(0xffffff, 0.6);
  fill.position.set(-3, -2, 1.5);
  scene.add(sky, sun, fill);
}

/** A light grey grid on the floor (z = 0) that covers `radius` about the origin. */
function floorGrid(radius) {
  const size = Math.max(2, 2 * Math.ceil(radius + 0.5));
  const grid = new GridHelper(size, size * 10, 0xb4b4b4, 0xdcdcdc);
  grid.rotation.x = Math.PI / 2;
  return grid;
}

/**
 * A stage in `container`: `{scene, camera, renderer, render(), frame(objects)}`. The canvas
 * follows the container's size; orbiting redraws.
 */
export function createStage(container) {
  const renderer = new WebGLRenderer({ antialias: true });
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  container.appendChild(renderer.domElement);
  const scene = new Scene();
  scene.background = new Color(0xf3f4f6);
  addLights(scene);
  const camera = new PerspectiveCamera(45, 1, 0.01, 100);
  camera.up.set(0, 0, 1);
  const controls = new OrbitControls(camera, renderer.domElement);
  const render = () => renderer.render(scene, camera);
  controls.addEventListener('change', render);
  const resize = () => {
    const { clientWidth: w, clientHeight: h } = container;
    const size = renderer.getSize(new Vector2());
    if (w === 0 || h === 0 || (w === size.x && h === size.y)) return;
    renderer.setSize(w, h, false);
    camera.aspect = w / h;
    camera.updateProjectionMatrix();
    render();
  };
  new ResizeObserver(resize).observe(container);
  resize();

  /** Points the camera at the bounding sphere of `objects` and lays the floor under them. */
  function frame(objects) {
    const box = new Box3();
    for (const object of objects) box.expandByObject(object);
    const sphere = box.isEmpty() ? new Sphere(new Vector3(), 1) : box.getBoundingSphere(new Sphere());
    const radius = Math.max(sphere.radius, 0.2);
    const distance = (1.15 * radius) / Math.sin((camera.fov * Math.PI) / 360);
    camera.position.copy(sphere.center).add(new Vector3(1.4, 1.0, 0.75).setLength(distance));
    camera.near = distance / 100;
    camera.far = distance * 20;
    camera.updateProjectionMatrix();
    controls.target.copy(sphere.center);
    controls.update();
    scene.add(floorGrid(sphere.center.length() + radius));
  }
  return { scene, camera, renderer, render, frame };
}
