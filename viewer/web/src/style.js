// The pages' stylesheet.

/** CSS shared by the view and report pages. */
export const BASE_CSS = `
* { box-sizing: border-box; }
html, body { margin: 0; height: 100%; font: 13px/1.4 system-ui, -apple-system, "Segoe UI", Roboto, sans-serif; color: #222; background: #fafafa; }
header { padding: 8px 14px; border-bottom: 1px solid #ddd; background: #fff; display: flex; gap: 18px; align-items: baseline; flex-wrap: wrap; }
header h1 { font-size: 17px; margin: 0; }
header .meta { color: #666; }
.outcome { padding: 1px 8px; border-radius: 4px; font-weight: 600; }
.outcome.ok { background: #dff3df; color: #1b6e1b; }
.outcome.failed { background: #f8dcdc; color: #9b1c1c; }
.chart-box { position: relative; height: 240px; background: #fff; border: 1px solid #e3e3e3; border-radius: 4px; padding: 4px; margin-bottom: 8px; }
`;

/** CSS of the view page (3-D view, graph, plots, timeline). */
export const VIEW_CSS = `
.view { display: grid; grid-template-rows: auto 1fr auto; height: 100vh; }
.view main { display: grid; grid-template-columns: minmax(0, 3fr) minmax(320px, 2fr); min-height: 0; }
.stage { position: relative; min-height: 300px; background: #f3f4f6; }
.stage canvas { position: absolute; inset: 0; width: 100%; height: 100%; display: block; }
.view aside { display: grid; grid-template-rows: minmax(120px, 38%) 1fr; min-height: 0; border-left: 1px solid #ddd; }
.graph { overflow: auto; padding: 6px; background: #fff; border-bottom: 1px solid #ddd; }
.graph svg { width: 100%; height: 100%; }
.graph g.edge { cursor: pointer; }
.graph g.edge.active path { stroke: #ff7f0e; stroke-width: 3.5px; }
.graph g.edge.active polygon { stroke: #ff7f0e; fill: #ff7f0e; }
.graph g.edge.active text { fill: #b35400; font-weight: 600; }
.graph g.node.current ellipse, .graph g.node.current polygon { fill: #ffe08a; stroke: #b35400; stroke-width: 2.5px; }
.plots { overflow: auto; padding: 8px; }
.timeline { display: flex; gap: 10px; align-items: center; padding: 8px 14px 24px; background: #fff; border-top: 1px solid #ddd; }
.timeline button, .timeline select { font: inherit; padding: 2px 8px; }
.timeline .play { width: 40px; }
.track { position: relative; flex: 1; height: 22px; }
.track input { position: absolute; inset: 0; width: 100%; margin: 0; background: transparent; z-index: 2; }
.rail { position: absolute; left: 8px; right: 8px; top: 0; bottom: 0; pointer-events: none; }
.span-shade { position: absolute; top: 3px; bottom: 3px; background: rgba(255, 127, 14, 0.28); border-radius: 3px; }
.tick { position: absolute; top: 16px; width: 1px; height: 8px; background: #666; }
.tick span { position: absolute; left: 0; transform: translateX(-50%); font-size: 10px; color: #444; white-space: nowrap; }
.tick.row0 span { top: 7px; }
.tick.row1 span { top: 18px; }
.readout { font-variant-numeric: tabular-nums; min-width: 150px; }
`;

/** CSS of the report page. */
export const REPORT_CSS = `
.report { padding: 0 0 20px; }
.report main { padding: 12px 16px; }
.experiment { background: #fff; border: 1px solid #e3e3e3; border-radius: 6px; padding: 10px 12px; margin-bottom: 14px; }
.experiment h2 { font-size: 15px; margin: 0 0 8px; }
.experiment .pair { display: grid; grid-template-columns: 3fr 2fr; gap: 10px; }
.experiment .chart-box { height: 280px; border: 0; }
table { border-collapse: collapse; background: #fff; font-variant-numeric: tabular-nums; }
th, td { border: 1px solid #ddd; padding: 3px 8px; text-align: right; }
th { background: #f0f0f0; }
td.text { text-align: left; }
`;
