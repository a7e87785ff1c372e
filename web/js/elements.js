// What the builder's palette places and how each element is edited: defaults, the fields of
// its menu, hit tests and moves. Elements are the arena document's own JSON (docs/formats.md).
export const COLLECTIONS = ['patches', 'spawns', 'obstacles', 'lights', 'demonstrations'];

export const TOOLS = [
  { key: 'select', label: 'Select', shortcut: 'v' },
  { key: 'disk', label: 'Disk', shortcut: 'd', collection: 'patches' },
  { key: 'quad', label: 'Quad', shortcut: 'q', collection: 'patches' },
  { key: 'spawn-disk', label: 'SpawnDisk', shortcut: 's', collection: 'spawns' },
  { key: 'spawn-quad', label: 'SpawnQuad', shortcut: 'a', collection: 'spawns' },
  { key: 'obstacle', label: 'Obstacle', shortcut: 'o', collection: 'obstacles' },
  { key: 'light', label: 'Light', shortcut: 'l', collection: 'lights' },
  { key: 'epuck', label: 'E-puck', shortcut: 'e' },
  { key: 'flow', label: 'Flow', shortcut: 'f' },
];

const round = (v) => Math.round(v * 1000) / 1000;
export const point = (p) => [round(p[0]), round(p[1])];

export function newElement(tool, at) {
  const center = point(at);
  switch (tool) {
    case 'disk': return { kind: 'disk', center, diameter: 0.3, color: 'black' };
    case 'quad': return { kind: 'quad', center, width: 0.4, height: 0.3, orientation_deg: 0, color: 'black' };
    case 'spawn-disk': return { kind: 'disk', center, diameter: 0.5 };
    case 'spawn-quad': return { kind: 'quad', center, width: 0.5, height: 0.3, orientation_deg: 0 };
    case 'obstacle': return { center, length: 0.3, orientation_deg: 0, thickness: 0.01, height: 0.08 };
    case 'light': return { position: center, height: 0.4, intensity: 1.0 };
    default: return null;
  }
}

// The fields of an element's menu: [label, property, type, options].
export function fieldsOf(collection, element) {
  const fields = [];
  if (collection === 'patches') fields.push(['colour', 'color', 'choice', ['black', 'white', 'gray']]);
  if (collection === 'patches' || collection === 'spawns') {
    if (element.kind === 'disk') fields.push(['diameter (m)', 'diameter', 'number', { min: 0.01, step: 0.01 }]);
    else {
      fields.push(['width (m)', 'width', 'number', { min: 0.01, step: 0.01 }]);
      fields.push(['height (m)', 'height', 'number', { min: 0.01, step: 0.01 }]);
      fields.push(['orientation (deg)', 'orientation_deg', 'number', { step: 5 }]);
    }
  }
  if (collection === 'obstacles') {
    fields.push(['length (m)', 'length', 'number', { min: 0.01, step: 0.01 }]);
    fields.push(['orientation (deg)', 'orientation_deg', 'number', { step: 5 }]);
    fields.push(['thickness (m)', 'thickness', 'number', { min: 0.001, step: 0.005 }]);
  }
  if (collection === 'lights') {
    fields.push(['intensity', 'intensity', 'number', { min: 0, step: 0.5 }]);
    fields.push(['height (m)', 'height', 'number', { min: 0, step: 0.05 }]);
  }
  if (collection === 'demonstrations') fields.push(['name', 'name', 'text', {}]);
  if (collection !== 'demonstrations') {
    const key = collection === 'lights' ? 'position' : 'center';
    fields.push(['x (m)', `${key}.0`, 'number', { step: 0.01 }]);
    fields.push(['y (m)', `${key}.1`, 'number', { step: 0.01 }]);
  }
  return fields;
}

export function getField(element, property) {
  const [key, index] = property.split('.');
  return index === undefined ? element[key] : element[key][Number(index)];
}

export function setField(element, property, value) {
  const copy = structuredClone(element);
  const [key, index] = property.split('.');
  if (index === undefined) copy[key] = value;
  else copy[key][Number(index)] = value;
  return copy;
}

export const positionOf = (collection, element) => (collection === 'lights' ? element.position : element.center);

export function moved(collection, element, to) {
  const copy = structuredClone(element);
  if (collection === 'lights') copy.position = point(to);
  else copy.center = point(to);
  return copy;
}

function toLocal(p, center, degrees) {
  const a = (-degrees * Math.PI) / 180;
  const dx = p[0] - center[0], dy = p[1] - center[1];
  return [dx * Math.cos(a) - dy * Math.sin(a), dx * Math.sin(a) + dy * Math.cos(a)];
}

// Whether a click at p (metres) hits the element; `slack` widens thin things.
export function hits(collection, element, p, slack = 0) {
  if (collection === 'lights') return Math.hypot(p[0] - element.position[0], p[1] - element.position[1]) <= Math.max(0.06, slack);
  if (collection === 'obstacles') {
    const [x, y] = toLocal(p, element.center, element.orientation_deg);
    return Math.abs(x) <= element.length / 2 + slack && Math.abs(y) <= element.thickness / 2 + slack;
  }
  if (element.kind === 'disk') return Math.hypot(p[0] - element.center[0], p[1] - element.center[1]) <= element.diameter / 2;
  const [x, y] = toLocal(p, element.center, element.orientation_deg);
  return Math.abs(x) <= element.width / 2 && Math.abs(y) <= element.height / 2;
}

export const EPUCK_RADIUS = 0.035;
