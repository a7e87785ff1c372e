// Demonstrated flows in the page: the region under a click (a patch, a spawn area, or every patch
// of the clicked patch's colour), regions named as the element lists name them, and the arrows
// that draw a flow from each area of its first region to the nearest area of its second.
import { hits } from './elements.js';

export const AS_OFTEN = 'as often as they can';

// The region a click at p names: the top-most spawn area, else the top-most patch (or, with
// byColour, every patch of its colour); null on the bare floor.
export function regionAt(doc, p, byColour) {
  for (let k = doc.spawns.length - 1; k >= 0; k--) if (hits('spawns', doc.spawns[k], p)) return { spawn: doc.spawns[k].id };
  for (let k = doc.patches.length - 1; k >= 0; k--)
    if (hits('patches', doc.patches[k], p)) return byColour ? { color: doc.patches[k].color } : { patch: doc.patches[k].id };
  return null;
}

export function regionAreas(doc, region) {
  if (region.color !== undefined) return doc.patches.filter((e) => e.color === region.color);
  if (region.spawn !== undefined) return doc.spawns.filter((e) => e.id === region.spawn);
  return doc.patches.filter((e) => e.id === region.patch);
}

export function regionName(doc, region) {
  if (region.color !== undefined) return `the ${region.color} patches`;
  const [list, word, id] = region.spawn !== undefined ? [doc.spawns, 'spawn area', region.spawn] : [doc.patches, 'patch', region.patch];
  const k = list.findIndex((e) => e.id === id);
  return k >= 0 ? `${word} ${k + 1}` : `a ${word} no longer there`;
}

export const sameRegion = (a, b) => JSON.stringify(a) === JSON.stringify(b);

export function rateText(flow) {
  return typeof flow.rate === 'number' ? `${flow.rate} trip${flow.rate === 1 ? '' : 's'} a robot a minute` : AS_OFTEN;
}

export function flowText(doc, flow) {
  return `${regionName(doc, flow.from)} → ${regionName(doc, flow.to)}, ${rateText(flow)}`;
}

// The area's point nearest p (p itself inside it).
function closestPoint(area, p) {
  if (area.kind === 'disk') {
    const d = [p[0] - area.center[0], p[1] - area.center[1]], l = Math.hypot(d[0], d[1]), r = area.diameter / 2;
    return l <= r ? p : [area.center[0] + (d[0] * r) / l, area.center[1] + (d[1] * r) / l];
  }
  const a = (area.orientation_deg * Math.PI) / 180, c = Math.cos(a), s = Math.sin(a);
  const dx = p[0] - area.center[0], dy = p[1] - area.center[1];
  const u = Math.max(-area.width / 2, Math.min(area.width / 2, dx * c + dy * s));
  const v = Math.max(-area.height / 2, Math.min(area.height / 2, -dx * s + dy * c));
  return [area.center[0] + u * c - v * s, area.center[1] + u * s + v * c];
}

// The flow's arrows: [from, to] segments in metres across the gap between each area of its
// first region and the nearest area of its second (as the studio's pictures draw them).
export function flowSegments(doc, flow) {
  const targets = regionAreas(doc, flow.to);
  return regionAreas(doc, flow.from).flatMap((a) => {
    if (!targets.length) return [];
    const b = targets.reduce((best, t) => (Math.hypot(t.center[0] - a.center[0], t.center[1] - a.center[1]) <
                                           Math.hypot(best.center[0] - a.center[0], best.center[1] - a.center[1]) ? t : best));
    let start = closestPoint(a, b.center), end = closestPoint(b, start);
    // Touching or overlapping areas: centre to centre instead, so the arrow still shows the way.
    if (Math.hypot(end[0] - start[0], end[1] - start[1]) < 0.05) [start, end] = [a.center, b.center];
    return [[start, end]];
  });
}

// Distance from p to a segment, for picking an arrow.
export function distanceToSegment(p, [a, b]) {
  const d = [b[0] - a[0], b[1] - a[1]], l2 = d[0] * d[0] + d[1] * d[1];
  const t = l2 ? Math.max(0, Math.min(1, ((p[0] - a[0]) * d[0] + (p[1] - a[1]) * d[1]) / l2)) : 0;
  return Math.hypot(p[0] - a[0] - t * d[0], p[1] - a[1] - t * d[1]);
}
