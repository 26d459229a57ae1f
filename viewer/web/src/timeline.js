// The timeline bar: play/pause, speed, a time slider with the node times marked, the current
// time, and an optional span (an arc's) that shades the slider and bounds playback.

import { el, formatSeconds } from './dom.js';

const SPEEDS = [0.25, 0.5, 1, 2, 4];

/** The slider's tick marks: one per node, labelled by its id (labels alternate between two rows). */
function nodeTicks(nodes, fraction) {
  return nodes.map((node, k) =>
    el(
      'div',
      { class: `tick row${k % 2}`, style: `left: ${100 * fraction(node.time)}%`, title: `${node.id} at ${formatSeconds(node.time)}` },
      el('span', { text: node.id }),
    ),
  );
}

/** The speed selector, 1× chosen. */
function speedSelect() {
  const select = el('select', { title: 'playback speed' });
  for (const speed of SPEEDS) select.append(el('option', { value: String(speed), text: `${speed}×` }));
  select.value = '1';
  return select;
}

/**
 * The timeline in `container` over [start, end]; `onTime(t)` is called when the user or
 * playback moves the time. Returns `{set(t), setSpan(span | null)}`: `set` only shows t.
 */
export function createTimeline(container, { start, end, nodes }, onTime) {
  const length = Math.max(end - start, 1e-9);
  const fraction = (t) => (t - start) / length;
  const play = el('button', { class: 'play', type: 'button', text: '▶', title: 'play / pause' });
  const speed = speedSelect();
  const slider = el('input', { type: 'range', min: String(start), max: String(end), step: 'any', value: String(start) });
  const shade = el('div', { class: 'span-shade', hidden: '' });
  const clear = el('button', { class: 'clear-span', type: 'button', text: '× span', hidden: '' });
  const readout = el('span', { class: 'readout' });
  const rail = el('div', { class: 'rail' }, shade, ...nodeTicks(nodes, fraction));
  const track = el('div', { class: 'track' }, slider, rail);
  container.append(play, speed, track, readout, clear);

  const state = { time: start, span: null, playing: false, last: 0 };
  const bounds = () => (state.span ? [state.span.start, state.span.end] : [start, end]);

  function set(t) {
    state.time = t;
    slider.value = String(t);
    readout.textContent = `${formatSeconds(t)} / ${formatSeconds(end)}`;
  }

  function step(now) {
    if (!state.playing) return;
    const [lo, hi] = bounds();
    // A frame's timestamp may precede the performance.now() of the toggle that asked for it.
    let t = state.time + (Math.max(0, now - state.last) / 1000) * Number(speed.value);
    state.last = now;
    if (t > hi && state.span) t = lo + ((t - lo) % (hi - lo || 1)); // loops within the span
    else if (t >= hi) [t, state.playing, play.textContent] = [hi, false, '▶'];
    onTime(t);
    requestAnimationFrame(step);
  }

  function toggle() {
    state.playing = !state.playing;
    play.textContent = state.playing ? '❚❚' : '▶';
    if (!state.playing) return;
    const [lo, hi] = bounds();
    if (state.time >= hi || state.time < lo) onTime(lo);
    state.last = performance.now();
    requestAnimationFrame(step);
  }

  function setSpan(span) {
    state.span = span;
    shade.hidden = clear.hidden = !span;
    if (span) {
      shade.style.left = `${100 * fraction(span.start)}%`;
      shade.style.width = `${100 * (fraction(span.end) - fraction(span.start))}%`;
    }
  }

  play.addEventListener('click', toggle);
  clear.addEventListener('click', () => setSpan(null));
  slider.addEventListener('input', () => onTime(Number(slider.value)));
  set(start);
  return { set, setSpan };
}
