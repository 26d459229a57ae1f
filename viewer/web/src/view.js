// The view page (`stratagem.view/1`): 3-D scene, strategy graph, plots and timeline kept at one
// time, and the page state the tests read (`window.stratagemPage`).

import { addStyle, el } from './dom.js';
import { createGraph } from './graph.js';
import { createMeshLibrary } from './meshes.js';
import { createObjects } from './objects.js';
import { createPlots } from './plots.js';
import { createRegions, regionsInScene } from './regions.js';
import { loadRobot, readJoints, setJoints } from './robot.js';
import { createStage } from './scene3d.js';
import { BASE_CSS, VIEW_CSS } from './style.js';
import { createTimeline } from './timeline.js';
import { arcActive, arcKey, bracket, currentNode, lerpArrays, nodeWindow } from './timing.js';

/** The header: title, strategy, robot, and for an execution its outcome. */
function header(data) {
  const meta = el('span', { class: 'meta', text: `${data.kind} · strategy ${data.strategy} · robot ${data.robot.name}` });
  const parts = [el('h1', { text: data.title }), meta];
  const outcome = data.outcome;
  if (outcome) {
    const text = `${outcome.success ? 'succeeded' : 'failed'} · reached ${outcome.reached}${outcome.message ? ` · ${outcome.message}` : ''}`;
    parts.push(el('span', { class: `outcome ${outcome.success ? 'ok' : 'failed'}`, text }));
  }
  return el('header', {}, ...parts);
}

/** The page's boxes: `{stage, graph, plots, timeline}`. */
function layout(data) {
  const boxes = {
    stage: el('section', { class: 'stage' }),
    graph: el('section', { class: 'graph' }),
    plots: el('section', { class: 'plots' }),
    timeline: el('footer', { class: 'timeline' }),
  };
  const main = el('main', {}, boxes.stage, el('aside', {}, boxes.graph, boxes.plots));
  document.body.append(el('div', { class: 'view' }, header(data), main, boxes.timeline));
  return boxes;
}

/** The 3-D part: stage, robot, objects and regions. `pose(t)` moves them all to time t. */
function build3d(data, container) {
  const stage = createStage(container);
  const library = createMeshLibrary(data.robot.meshes);
  const robot = loadRobot(data.robot, library);
  stage.scene.add(robot);
  const objects = createObjects(stage.scene, data.objects ?? [], library);
  const regions = createRegions(stage.scene, data);
  const pose = (t) => {
    const at = bracket(data.times, t);
    setJoints(robot, data.robot.joint_names, lerpArrays(data.q[at.i], data.q[at.j], at.u));
    objects.update(at);
    regions.update(t, at);
  };
  pose(data.times[0]);
  stage.frame([robot, ...objects.groups]);
  return { stage, library, robot, pose };
}

/** The `where` of every constraint active at t (active arcs, and nodes within `nearNode` s). */
function activeWheres(data, t, nearNode) {
  const arcs = data.arcs.filter((arc) => arcActive(arc, t)).map((arc) => `arc ${arc.from} -> ${arc.to}`);
  const nodes = data.nodes.filter((node) => Math.abs(node.time - t) <= nearNode).map((node) => `node ${node.id}`);
  return new Set([...arcs, ...nodes]);
}

/**
 * Builds the view page for `data` and fills `page` (window.stratagemPage) with its state and
 * controls; `page.ready` turns true once the robot, its meshes and the first frame are drawn.
 */
export function mountView(data, page) {
  addStyle(BASE_CSS + VIEW_CSS);
  const boxes = layout(data);
  const start = data.times[0];
  const end = data.times[data.times.length - 1];
  const nearNode = nodeWindow(data.times);
  const activeKeys = (t) => [...new Set(data.arcs.filter((arc) => arcActive(arc, t)).map(arcKey))];
  // The graph and the timeline first: the 3-D view then starts at its final size.
  const graph = createGraph(boxes.graph, data.graph_svg, (key) => showArc(key));
  const timeline = createTimeline(boxes.timeline, { start, end, nodes: data.nodes }, (t) => setTime(t));
  const three = build3d(data, boxes.stage);
  three.stage.render();
  page.firstFrameMs = performance.now();
  const plots = createPlots(boxes.plots, data);

  function setTime(t) {
    const time = Math.min(Math.max(Number(t), start), end);
    three.pose(time);
    graph.highlight(new Set(activeKeys(time)), currentNode(data.nodes, time));
    plots.setTime(time, activeWheres(data, time, nearNode));
    timeline.set(time);
    three.stage.render();
    page.time = time;
  }

  function showArc(key) {
    const arc = data.arcs.find((candidate) => arcKey(candidate) === key);
    if (!arc) return;
    timeline.setSpan(arc);
    setTime(arc.start);
  }

  Object.assign(page, {
    duration: end,
    setTime,
    jointValues: () => readJoints(three.robot, data.robot.joint_names),
    activeArcs: () => activeKeys(page.time),
    highlightedArcs: graph.highlightedArcs,
    currentNode: graph.currentNode,
    regionsInScene: () => regionsInScene(three.stage.scene, data.regions),
    charts: plots.count,
  });
  setTime(Math.max(0, start));
  three.library.whenIdle().then(() => {
    three.stage.render();
    page.ready = true;
  });
}
