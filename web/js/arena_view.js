// Draws an arena document as SVG in metres (y up), with rulers, a grid, the selection, the
// problems next to the elements they concern, pending e-pucks, a demonstration preview and a
// run being played back. Every element carries data-collection and data-id for scripts.
import { EPUCK_RADIUS } from './elements.js';
import { flowSegments, flowText, regionAreas } from './flows.js';

const SVG = 'http://www.w3.org/2000/svg';
const FLOOR = { black: '#101010', white: '#fafafa', gray: '#a0a0a0' };

function node(name, attributes = {}, parent = null) {
  const e = document.createElementNS(SVG, name);
  for (const [k, v] of Object.entries(attributes)) e.setAttribute(k, v);
  if (parent) parent.append(e);
  return e;
}

const pointsText = (list) => list.map((p) => `${p[0]},${p[1]}`).join(' ');

function quadCorners(e) {
  const a = (e.orientation_deg * Math.PI) / 180, c = Math.cos(a), s = Math.sin(a);
  return [[-1, -1], [1, -1], [1, 1], [-1, 1]].map(([u, v]) => {
    const x = (u * e.width) / 2, y = (v * e.height) / 2;
    return [e.center[0] + x * c - y * s, e.center[1] + x * s + y * c];
  });
}

function obstacleCorners(o) {
  return quadCorners({ center: o.center, width: o.length, height: Math.max(o.thickness, 0.012), orientation_deg: o.orientation_deg });
}

export class ArenaView {
  constructor(svg) {
    this.svg = svg;
    this.half = 1.5;
  }

  // The world point under a client (mouse) position.
  toWorld(clientX, clientY) {
    const m = this.world.getScreenCTM().inverse();
    const p = new DOMPoint(clientX, clientY).matrixTransform(m);
    return [p.x, p.y];
  }

  pixelsPerMetre() {
    return this.svg.getBoundingClientRect().width / (2 * this.half);
  }

  render(state) {
    const { doc, geometry } = state;
    const lights = doc.lights.map((l) => Math.max(Math.abs(l.position[0]), Math.abs(l.position[1])) + 0.1);
    // Room around the walls for a light outside them, as the reference missions place it.
    this.half = Math.max((geometry?.outer_radius ?? 1.3) + 0.35, ...lights.map((l) => l + 0.1));
    const h = this.half;
    this.svg.setAttribute('viewBox', `${-h} ${-h} ${2 * h} ${2 * h}`);
    this.svg.replaceChildren();
    this.world = node('g', { transform: 'scale(1,-1)' }, this.svg);
    this.drawGrid(state);
    this.drawArena(state);
    this.drawRobots(state);
    this.drawFlows(state);
    this.drawRulers();
  }

  // Flows as arrows: a saved demonstration's in preview, those drawn and not saved yet (which
  // select like elements), and the region a flow being drawn starts from.
  drawFlows({ doc, pendingFlows = [], previewFlows = [], flowStart, selection }) {
    const g = node('g', { class: 'flows' }, this.world);
    const arrow = (flow, className, k) => {
      const a = node('g', { class: `flow ${className}` }, g);
      if (className === 'pending') {
        a.dataset.collection = 'pending-flow';
        a.dataset.id = k;
        if (selection?.collection === 'pending-flow' && selection.id === k) a.classList.add('selected');
      }
      node('title', {}, a).textContent = flowText(doc, flow);
      for (const [p, q] of flowSegments(doc, flow)) {
        const d = [q[0] - p[0], q[1] - p[1]], l = Math.hypot(d[0], d[1]) || 1, u = [d[0] / l, d[1] / l];
        const head = Math.min(0.08, l * 0.45), base = [q[0] - u[0] * head, q[1] - u[1] * head];
        node('line', { x1: p[0], y1: p[1], x2: base[0], y2: base[1] }, a);
        node('polygon', { points: [[q[0], q[1]], [base[0] - u[1] * head * 0.55, base[1] + u[0] * head * 0.55], [base[0] + u[1] * head * 0.55, base[1] - u[0] * head * 0.55]]
          .map((v) => v.join(',')).join(' ') }, a);
      }
    };
    previewFlows.forEach((f, k) => arrow(f, 'preview', k));
    pendingFlows.forEach((f, k) => arrow(f, 'pending', k));
    if (flowStart) for (const area of regionAreas(doc, flowStart)) {
      const attrs = { class: 'flow-start' };
      if (area.kind === 'disk') node('circle', { cx: area.center[0], cy: area.center[1], r: area.diameter / 2, ...attrs }, g);
      else node('polygon', { points: pointsText(quadCorners(area)), ...attrs }, g);
    }
  }

  drawGrid({ snap }) {
    if (!snap) return;
    const g = node('g', { class: 'grid' }, this.world);
    for (let v = -Math.floor(this.half / snap) * snap; v <= this.half; v += snap) {
      node('line', { x1: v, y1: -this.half, x2: v, y2: this.half }, g);
      node('line', { x1: -this.half, y1: v, x2: this.half, y2: v }, g);
    }
  }

  drawArena({ doc, geometry, selection, problems }) {
    const w = this.world;
    const clipId = 'floor-clip';
    if (geometry) {
      const clip = node('clipPath', { id: clipId }, w);
      node('polygon', { points: pointsText(geometry.floor) }, clip);
      node('polygon', { points: pointsText(geometry.floor), class: 'floor' }, w);
    }
    const onFloor = node('g', geometry ? { 'clip-path': `url(#${clipId})` } : {}, w);
    const flagged = new Set(problems.map((p) => p.element));
    const mark = (e, collection, id) => {
      e.dataset.collection = collection;
      e.dataset.id = id;
      const key = `${collection}:${id}`;
      if (selection && selection.collection === collection && selection.id === id) e.classList.add('selected');
      if (flagged.has(key)) e.classList.add('problem');
      return e;
    };
    for (const p of doc.patches) {
      const attrs = { fill: FLOOR[p.color] ?? FLOOR.gray, class: 'patch' };
      const e = p.kind === 'disk' ? node('circle', { cx: p.center[0], cy: p.center[1], r: p.diameter / 2, ...attrs }, onFloor)
                                  : node('polygon', { points: pointsText(quadCorners(p)), ...attrs }, onFloor);
      mark(e, 'patches', p.id);
    }
    for (const s of doc.spawns) {
      const attrs = { class: 'spawn' };
      const e = s.kind === 'disk' ? node('circle', { cx: s.center[0], cy: s.center[1], r: s.diameter / 2, ...attrs }, w)
                                  : node('polygon', { points: pointsText(quadCorners(s)), ...attrs }, w);
      mark(e, 'spawns', s.id);
    }
    for (const o of doc.obstacles) mark(node('polygon', { points: pointsText(obstacleCorners(o)), class: 'obstacle' }, w), 'obstacles', o.id);
    if (geometry) for (const wall of geometry.walls) node('polygon', { points: pointsText(wall), class: 'wall' }, w);
    for (const l of doc.lights) {
      const g = mark(node('g', { class: 'light' }, w), 'lights', l.id);
      node('circle', { cx: l.position[0], cy: l.position[1], r: 0.05 }, g);
      node('circle', { cx: l.position[0], cy: l.position[1], r: 0.085, class: 'halo' }, g);
    }
    // A red dot beside every element a problem names, with the message as its tooltip.
    for (const p of problems) {
      if (!p.at) continue;
      const dot = node('circle', { cx: p.at[0] + 0.06, cy: p.at[1] + 0.06, r: 0.025, class: `problem-dot ${p.severity}` }, w);
      node('title', {}, dot).textContent = `${p.label ?? p.path}: ${p.message}`;
    }
  }

  drawRobots({ pending, preview, playback, selection, problems }) {
    const flagged = new Set(problems.map((p) => p.element));
    const draw = (robots, className, collection) =>
      robots.forEach((r, k) => {
        const g = node('g', { class: `epuck ${className}` }, this.world);
        if (collection) {
          g.dataset.collection = collection;
          g.dataset.id = k;
          if (selection && selection.collection === collection && selection.id === k) g.classList.add('selected');
          if (flagged.has(`${collection}:${k}`)) g.classList.add('problem');
        }
        if (r.state !== undefined && r.state >= 0) g.classList.add(`state-${r.state % 4}`);
        node('circle', { cx: r.position[0], cy: r.position[1], r: EPUCK_RADIUS }, g);
        const a = (r.heading_deg * Math.PI) / 180;
        node('line', { x1: r.position[0], y1: r.position[1], x2: r.position[0] + EPUCK_RADIUS * Math.cos(a), y2: r.position[1] + EPUCK_RADIUS * Math.sin(a) }, g);
      });
    if (preview) draw(preview, 'preview');
    if (playback) draw(playback, 'playback');
    draw(pending, 'pending', 'pending');
  }

  drawRulers() {
    const h = this.half, g = node('g', { class: 'ruler' }, this.svg);
    for (let k = Math.ceil(-h * 10); k <= Math.floor(h * 10); k++) {
      const v = k / 10, major = k % 5 === 0, len = major ? 0.06 : 0.03;
      node('line', { x1: v, y1: -h, x2: v, y2: -h + len }, g);
      node('line', { x1: -h, y1: -v, x2: -h + len, y2: -v }, g);
      // Numbers clear of the corner where the two rulers meet.
      if (major && k !== 0 && v > -h + 0.25) node('text', { x: v, y: -h + 0.11, 'text-anchor': 'middle' }, g).textContent = `${v.toFixed(1)}`;
      if (major && k !== 0 && v < h - 0.25) node('text', { x: -h + 0.08, y: -v + 0.012 }, g).textContent = `${v.toFixed(1)}`;
    }
  }
}
