// Where placed e-pucks cannot stand, found as they are placed: outside the walls, on an obstacle,
// on another e-puck. The same rules as the server's validation (core/arena/validation.cpp), which
// stays the judge when Demo saves them; these only say so before the user presses it.
import { EPUCK_RADIUS } from './elements.js';

function insidePolygon(polygon, [x, y]) {
  let inside = false;
  for (let i = 0, j = polygon.length - 1; i < polygon.length; j = i++) {
    const [xi, yi] = polygon[i], [xj, yj] = polygon[j];
    if ((yi > y) !== (yj > y) && x < ((xj - xi) * (y - yi)) / (yj - yi) + xi) inside = !inside;
  }
  return inside;
}

function distanceToSegment([px, py], [ax, ay], [bx, by]) {
  const dx = bx - ax, dy = by - ay, length2 = dx * dx + dy * dy;
  const t = length2 > 0 ? Math.max(0, Math.min(1, ((px - ax) * dx + (py - ay) * dy) / length2)) : 0;
  return Math.hypot(px - ax - t * dx, py - ay - t * dy);
}

function distanceToBoundary(polygon, p) {
  let best = Infinity;
  for (let i = 0, j = polygon.length - 1; i < polygon.length; j = i++) best = Math.min(best, distanceToSegment(p, polygon[j], polygon[i]));
  return best;
}

// The distance from p to an obstacle's footprint (a length x thickness rectangle), 0 inside it.
function distanceToObstacle(o, p) {
  const a = (-o.orientation_deg * Math.PI) / 180, dx = p[0] - o.center[0], dy = p[1] - o.center[1];
  const x = Math.abs(dx * Math.cos(a) - dy * Math.sin(a)) - o.length / 2, y = Math.abs(dx * Math.sin(a) + dy * Math.cos(a)) - o.thickness / 2;
  return Math.hypot(Math.max(x, 0), Math.max(y, 0));
}

const fmt = (v) => String(Math.round(v * 1000) / 1000);

// The problems of the placed e-pucks, each {index, message}: robots numbered from 1, as the
// Element panel and the server's messages number them.
export function placementProblems(doc, geometry, robots) {
  const problems = [];
  robots.forEach((r, i) => {
    const p = r.position, name = `e-puck ${i + 1}`;
    if (geometry?.floor && (!insidePolygon(geometry.floor, p) || distanceToBoundary(geometry.floor, p) < EPUCK_RADIUS)) {
      problems.push({ index: i, message: `${name} at (${fmt(p[0])}, ${fmt(p[1])}) is not inside the arena` });
      return;
    }
    if (doc.obstacles.some((o) => distanceToObstacle(o, p) < EPUCK_RADIUS)) problems.push({ index: i, message: `${name} overlaps an obstacle` });
    const other = robots.findIndex((q, j) => j < i && Math.hypot(q.position[0] - p[0], q.position[1] - p[1]) < 2 * EPUCK_RADIUS);
    if (other >= 0) problems.push({ index: i, message: `${name} overlaps e-puck ${other + 1} (centres closer than 0.07 m)` });
  });
  return problems;
}
