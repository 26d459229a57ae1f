// The strategy graph (`graph_svg`, Graphviz's SVG): active arcs and the current node highlighted,
// an edge clicked reported by its `FROM->TO` title.

/** The text of an element's direct `<title>` child. */
function titleOf(element) {
  const title = [...element.children].find((child) => child.tagName === 'title');
  return title ? title.textContent.trim() : '';
}

/** The SVG element of Graphviz's output, or null (and a warning) when it does not parse. */
function parseSvg(text) {
  const doc = new DOMParser().parseFromString(text || '', 'image/svg+xml');
  const root = doc.documentElement;
  if (root.nodeName !== 'svg' || doc.getElementsByTagName('parsererror').length > 0) {
    console.warn('stratagem viewer: graph_svg is not an SVG document; no graph drawn');
    return null;
  }
  return document.importNode(root, true);
}

/** `{title: [<g>]}` of the groups of one class (`node` or `edge`). */
function groupsByTitle(svg, className) {
  const map = new Map();
  for (const g of svg.querySelectorAll(`g.${className}`)) {
    const key = titleOf(g);
    map.set(key, [...(map.get(key) ?? []), g]);
  }
  return map;
}

/** Sets `className` on exactly the groups whose title is in `keys`. */
function markGroups(groups, keys, className) {
  for (const [key, elements] of groups) {
    for (const g of elements) g.classList.toggle(className, keys.has(key));
  }
}

/** The titles of the groups that carry `className` now. */
function markedTitles(svg, selector) {
  return [...new Set([...svg.querySelectorAll(selector)].map(titleOf))];
}

/**
 * Shows the graph in `container`; `onEdge(key)` is called with an edge's `FROM->TO` when it
 * is clicked. Returns `{highlight(activeKeys, nodeId), highlightedArcs(), currentNode()}`.
 */
export function createGraph(container, svgText, onEdge) {
  const svg = parseSvg(svgText);
  if (!svg) {
    return { highlight() {}, highlightedArcs: () => [], currentNode: () => '' };
  }
  svg.removeAttribute('width');
  svg.removeAttribute('height');
  container.appendChild(svg);
  const edges = groupsByTitle(svg, 'edge');
  const nodes = groupsByTitle(svg, 'node');
  svg.addEventListener('click', (event) => {
    const edge = event.target.closest('g.edge');
    if (edge) onEdge(titleOf(edge));
  });
  return {
    highlight(activeKeys, nodeId) {
      markGroups(edges, activeKeys, 'active');
      markGroups(nodes, new Set(nodeId === null ? [] : [nodeId]), 'current');
    },
    highlightedArcs: () => markedTitles(svg, 'g.edge.active'),
    currentNode: () => markedTitles(svg, 'g.node.current')[0] ?? '',
  };
}
