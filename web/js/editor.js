// The arena builder: tools, selection, dragging, the element menu, pending e-pucks and
// demonstrations, undo/redo, and every change sent to the server against the revision it was
// made on. A change refused as stale is re-applied to the newer arena (merged) or, when the
// element it was for is gone, reported as refused: never silently lost.
import { ApiError, api, clientId } from './api.js';
import { applyEdit, EditConflict, inverse, placeProblems } from './document.js';
import { COLLECTIONS, hits, moved, newElement, point, positionOf } from './elements.js';
import { AS_OFTEN, distanceToSegment, flowSegments, regionAt, regionName, sameRegion } from './flows.js';
import { placementProblems } from './placement.js';

// Placed e-pucks and drawn flows are kept in the browser until Demo saves them, so a reload
// does not lose them.
const pendingKey = (arenaId) => `studio.pending.${arenaId}`;
const pendingFlowsKey = (arenaId) => `studio.pending-flows.${arenaId}`;
const isRegion = (r) => r && typeof r === 'object' && (Number.isInteger(r.patch) || Number.isInteger(r.spawn) || typeof r.color === 'string');

// A refused Demo's problems of its robots, by the placed e-puck each names.
function refusedRobots(error, demonstrationIndex) {
  if (!(error instanceof ApiError)) return [];
  const out = [];
  for (const p of error.problems) {
    const m = new RegExp(`^/demonstrations/${demonstrationIndex}/robots/(\\d+)`).exec(p.path);
    if (m && p.severity === 'error') out.push({ index: Number(m[1]), message: p.message });
  }
  return out;
}

// The server's refusal with its first problems, each named as the user sees the element.
function describeRefusal(error, doc) {
  if (!(error instanceof ApiError) || !error.problems.length) return error.message;
  const errors = placeProblems(doc, error.problems).filter((p) => p.severity === 'error');
  if (!errors.length) return error.message;
  const shown = errors.slice(0, 3).map((p) => (p.label ? `${p.label}: ${p.message}` : p.message)).join('; ');
  return `${shown}${errors.length > 3 ? ` (and ${errors.length - 3} more)` : ''}`;
}

export class Editor {
  constructor(view, notify) {
    this.view = view;
    this.notify = notify;
    this.doc = null;
    this.revision = 0;
    this.geometry = null;
    this.problems = [];        // the stored arena's
    this.refusedDemo = [];     // a refused Demo's problems of the placed e-pucks, until they change
    this.tool = 'select';
    this.selection = null;
    this.pending = [];
    this.pendingFlows = [];    // flows drawn with the Flow tool, saved with the e-pucks by Demo
    this.flowStart = null;     // the region a flow being drawn starts from
    this.flowByColour = false;
    this.flowRate = null;      // trips per robot per minute for the next flow; null: as often as they can
    this.preview = null;
    this.previewFlows = [];
    this.playback = null;
    this.snap = 0.05;
    this.undoStack = [];
    this.redoStack = [];
    this.queue = Promise.resolve();
    this.inFlight = 0;
    this.listeners = [];
    this.drag = null;
  }

  onchange(listener) { this.listeners.push(listener); }
  changed() {
    this.keepPending();
    this.render();
    for (const l of this.listeners) l(this);
  }

  render() {
    if (!this.doc) return;
    const doc = this.drag?.preview ?? this.doc;
    this.view.render({ doc, geometry: this.geometry, selection: this.selection, problems: this.allProblems(), pending: this.pending,
                       pendingFlows: this.pendingFlows, previewFlows: this.previewFlows, flowStart: this.flowStart,
                       preview: this.preview, playback: this.playback, snap: this.snap });
  }

  // The stored arena's problems, then those of the e-pucks placed but not yet saved.
  allProblems() {
    if (!this.doc) return [];
    const found = placementProblems(this.doc, this.geometry, this.pending);
    for (const r of this.refusedDemo) if (!found.some((p) => p.index === r.index)) found.push(r);
    const placed = found.map((p) => ({ severity: 'error', path: `e-puck ${p.index + 1}`, label: `e-puck ${p.index + 1} (placed, not saved)`,
                                       message: p.message, element: `pending:${p.index}`, at: this.pending[p.index]?.position ?? null }));
    return [...this.problems, ...placed];
  }

  keepPending() {
    if (!this.arenaId) return;
    try {
      if (this.pending.length) localStorage.setItem(pendingKey(this.arenaId), JSON.stringify(this.pending));
      else localStorage.removeItem(pendingKey(this.arenaId));
      if (this.pendingFlows.length) localStorage.setItem(pendingFlowsKey(this.arenaId), JSON.stringify(this.pendingFlows));
      else localStorage.removeItem(pendingFlowsKey(this.arenaId));
    } catch { /* private mode: placed e-pucks are not kept */ }
  }

  keptFlows(arenaId) {
    try {
      const kept = JSON.parse(localStorage.getItem(pendingFlowsKey(arenaId)) ?? '[]');
      return Array.isArray(kept) ? kept.filter((f) => isRegion(f?.from) && isRegion(f?.to) && (f.rate === AS_OFTEN || Number.isFinite(f.rate))) : [];
    } catch { return []; }
  }

  keptPending(arenaId) {
    try {
      const kept = JSON.parse(localStorage.getItem(pendingKey(arenaId)) ?? '[]');
      return Array.isArray(kept) ? kept.filter((r) => Array.isArray(r?.position) && r.position.length === 2 && r.position.every(Number.isFinite))
                                     .map((r) => ({ position: point(r.position), heading_deg: Number.isFinite(r.heading_deg) ? r.heading_deg : 0 })) : [];
    } catch { return []; }
  }

  adopt(view) {
    this.arenaId = view.id;
    this.doc = view.arena;
    this.revision = view.revision;
    this.geometry = view.geometry ?? this.geometry;
    this.problems = placeProblems(view.arena, view.problems ?? []);
    // A selection of an element still being added waits for its id; any other that is gone goes.
    const s = this.selection;
    if (s && s.collection !== 'pending' && !s.pendingAdd && !this.element(s)) this.selection = null;
  }

  async open(id) {
    const view = await api.arena(id);
    this.undoStack = [];
    this.redoStack = [];
    this.pending = this.keptPending(id);
    this.pendingFlows = this.keptFlows(id);
    this.flowStart = null;
    this.refusedDemo = [];
    this.preview = null;
    this.previewFlows = [];
    this.playback = null;
    this.selection = null;
    this.adopt(view);
    this.changed();
  }

  element(selection) {
    if (!selection) return null;
    if (selection.collection === 'pending') return this.pending[selection.id] ?? null;
    if (selection.collection === 'pending-flow') return this.pendingFlows[selection.id] ?? null;
    return this.doc[selection.collection]?.find((e) => e.id === selection.id) ?? null;
  }

  // --- sending changes -------------------------------------------------------------------

  edit(edit, { record = true } = {}) {
    if (record) {
      this.undoStack.push(edit);
      this.redoStack = [];
    }
    this.inFlight++;
    const run = this.queue.then(() => this.commit(typeof edit === 'function' ? edit() : edit)).finally(() => { this.inFlight--; });
    this.queue = run.catch(() => {});
    return run;
  }

  async commit(edit) {
    const base = this.doc;
    let next;
    try {
      edit.resolve?.(base);
      next = applyEdit(base, edit);
    } catch (e) {
      this.refused(edit, e.message);
      return;
    }
    this.doc = next;
    this.changed();
    try {
      this.accept(edit, base, await api.replaceArena(this.arenaId, this.revision, next));
    } catch (e) {
      if (e instanceof ApiError && e.status === 409) return this.merge(edit);
      this.doc = base;
      if (this.selection?.pendingAdd === edit) this.selection = null;
      if (edit.collection === 'demonstrations' && edit.before === null) this.refusedDemo = refusedRobots(e, base.demonstrations.length);
      edit.onRefused?.();  // a refused Demo's e-pucks never leave the arena
      this.dropFromHistory(edit);
      // The Problems list is the stored arena's: asked for again, not the refused document's.
      // The page shows it before it says why, so what the message names is there to see.
      await this.reload();
      this.changed();
      this.notify(`Not saved: ${describeRefusal(e, next)}`, 'error');
    }
  }

  async reload() {
    try {
      this.adopt(await api.arena(this.arenaId));
    } catch (e) {
      this.notify(`The stored arena could not be read again: ${e.message}`, 'error');
    }
  }

  // The server's answer: the stored arena, and for an added element the id it was given.
  accept(edit, base, view) {
    if (edit.collection && edit.before === null && edit.id === null) {
      const known = new Set(base[edit.collection].map((e) => e.id));
      edit.id = view.arena[edit.collection].find((e) => !known.has(e.id))?.id ?? null;
      if (this.selection?.pendingAdd === edit) this.selection = { collection: edit.collection, id: edit.id };
    }
    this.adopt(view);
    this.changed();
  }

  async merge(edit) {
    const fresh = await api.arena(this.arenaId);
    this.adopt(fresh);
    try {
      const base = this.doc;
      edit.resolve?.(base);
      this.accept(edit, base, await api.replaceArena(this.arenaId, this.revision, applyEdit(base, edit)));
      this.notify('Another editor changed the arena meanwhile: your change was merged into theirs.', 'info');
    } catch (e) {
      this.refused(edit, e instanceof EditConflict || e instanceof ApiError ? e.message : String(e));
    }
  }

  refused(edit, why) {
    edit.onRefused?.();
    this.dropFromHistory(edit);
    this.notify(`Your change was refused: ${why}.`, 'error');
    this.changed();
  }

  dropFromHistory(edit) {
    this.undoStack = this.undoStack.filter((e) => e !== edit);
  }

  undo() {
    const edit = this.undoStack.pop();
    if (!edit) return;
    this.redoStack.push(edit);
    if (edit.local) {
      edit.revert();
      this.changed();
      return;
    }
    // Built when its turn comes: an add still in flight has no id yet.
    this.edit(() => inverse(edit), { record: false });
  }

  redo() {
    const edit = this.redoStack.pop();
    if (!edit) return;
    this.undoStack.push(edit);
    if (edit.local) {
      edit.apply();
      this.changed();
      return;
    }
    this.edit(edit, { record: false });  // an element re-added keeps its id
  }

  // A local change (pending e-pucks) that undo and redo know.
  localEdit(apply, revert) {
    const edit = { local: true, apply, revert };
    this.refusedDemo = [];
    apply();
    this.undoStack.push(edit);
    this.redoStack = [];
    this.changed();
  }

  // --- the user's actions ------------------------------------------------------------------

  snapped(p) {
    if (!this.snap) return point(p);
    return point([Math.round(p[0] / this.snap) * this.snap, Math.round(p[1] / this.snap) * this.snap]);
  }

  place(p) {
    if (this.tool === 'flow') return this.drawFlow(p);
    if (this.tool === 'epuck') {
      const robot = { position: point(p), heading_deg: 0 };
      this.localEdit(() => { this.pending.push(robot); this.selection = { collection: 'pending', id: this.pending.length - 1 }; },
                     () => { this.pending.splice(this.pending.indexOf(robot), 1); this.selection = null; });
      return;
    }
    const element = newElement(this.tool, this.snapped(p));
    const collection = { disk: 'patches', quad: 'patches', 'spawn-disk': 'spawns', 'spawn-quad': 'spawns', obstacle: 'obstacles', light: 'lights' }[this.tool];
    const edit = { collection, id: null, before: null, after: element };
    this.selection = { collection, id: null, pendingAdd: edit };
    this.changed();  // the menu now waits for the new element, not the last one
    this.edit(edit);
  }

  // The Flow tool: a first click picks where the robots come from, a second where they go; the
  // flow waits, with the placed e-pucks, for Demo.
  drawFlow(p) {
    const region = regionAt(this.doc, p, this.flowByColour);
    if (!region) {
      this.notify('A flow goes from a patch or a spawn area to another: click one.', 'error');
      return;
    }
    if (!this.flowStart) {
      this.flowStart = region;
      this.notify(`Flow from ${regionName(this.doc, region)}: now click where the robots should go.`, 'info');
      this.changed();
      return;
    }
    const from = this.flowStart;
    this.flowStart = null;
    if (sameRegion(from, region)) {
      this.notify(`A flow needs two regions: this one starts and ends at ${regionName(this.doc, region)}.`, 'error');
      this.changed();
      return;
    }
    const flow = { from, to: region, rate: this.flowRate ?? AS_OFTEN };
    this.localEdit(() => { this.pendingFlows.push(flow); this.selection = { collection: 'pending-flow', id: this.pendingFlows.length - 1 }; },
                   () => { this.pendingFlows.splice(this.pendingFlows.indexOf(flow), 1); this.selection = null; });
  }

  // The top-most thing at p: pending e-pucks and flows, then lights, obstacles, spawns, patches.
  pick(p) {
    const slack = 6 / this.view.pixelsPerMetre();
    const robot = this.pending.findIndex((r) => Math.hypot(r.position[0] - p[0], r.position[1] - p[1]) <= 0.035 + slack / 2);
    if (robot >= 0) return { collection: 'pending', id: robot };
    const flow = this.pendingFlows.findIndex((f) => flowSegments(this.doc, f).some((s) => distanceToSegment(p, s) <= 0.02 + slack));
    if (flow >= 0) return { collection: 'pending-flow', id: flow };
    for (const collection of ['lights', 'obstacles', 'spawns', 'patches']) {
      const items = this.doc[collection];
      for (let k = items.length - 1; k >= 0; k--) if (hits(collection, items[k], p, slack)) return { collection, id: items[k].id };
    }
    return null;
  }

  select(selection) {
    this.selection = selection;
    this.changed();
  }

  startDrag(p) {
    const target = this.pick(p);
    this.select(target);
    if (!target) return;
    if (target.collection === 'pending-flow') return;  // an arrow is selected, not dragged
    const element = this.element(target);
    const origin = target.collection === 'pending' ? element.position : positionOf(target.collection, element);
    this.drag = { target, element: structuredClone(element), offset: [origin[0] - p[0], origin[1] - p[1]], moved: false, preview: null };
  }

  dragTo(p) {
    const d = this.drag;
    if (!d) return;
    const to = this.snapped([p[0] + d.offset[0], p[1] + d.offset[1]]);
    d.moved = true;
    if (d.target.collection === 'pending') {
      this.pending[d.target.id] = { ...this.pending[d.target.id], position: to };
    } else {
      d.preview = structuredClone(this.doc);
      const items = d.preview[d.target.collection];
      items[items.findIndex((e) => e.id === d.target.id)] = moved(d.target.collection, d.element, to);
    }
    this.render();
  }

  endDrag() {
    const d = this.drag;
    this.drag = null;
    if (!d || !d.moved) return;
    if (d.target.collection === 'pending') {
      const index = d.target.id, before = d.element, after = this.pending[index];
      this.localEdit(() => { this.pending[index] = after; }, () => { this.pending[index] = before; });
      return;
    }
    const after = d.preview[d.target.collection].find((e) => e.id === d.target.id);
    this.edit({ collection: d.target.collection, id: d.target.id, before: d.element, after });
  }

  change(selection, updated) {
    if (selection.collection === 'pending-flow') {
      const index = selection.id, before = this.pendingFlows[index];
      this.localEdit(() => { this.pendingFlows[index] = updated; }, () => { this.pendingFlows[index] = before; });
      return;
    }
    if (selection.collection === 'pending') {
      const index = selection.id, before = this.pending[index];
      this.localEdit(() => { this.pending[index] = updated; }, () => { this.pending[index] = before; });
      return;
    }
    this.edit({ collection: selection.collection, id: selection.id, before: this.element(selection), after: updated });
  }

  // One field of an element, set on the element as it is when the change is sent (not as the
  // menu showed it): typing in two fields quickly, or beside another editor, loses nothing.
  setProperty(selection, update) {
    if (selection.collection === 'pending') return this.change(selection, update(this.pending[selection.id]));
    if (selection.collection === 'pending-flow') return this.change(selection, update(this.pendingFlows[selection.id]));
    const edit = { collection: selection.collection, id: selection.id, before: null, after: null };
    edit.resolve = (doc) => {
      const current = doc[edit.collection].find((e) => e.id === edit.id);
      if (!current) throw new EditConflict('another editor deleted the element this change was for');
      edit.before = structuredClone(current);
      edit.after = update(current);
      delete edit.resolve;  // undo and redo replay the values it had
    };
    return this.edit(edit);
  }

  remove(selection) {
    if (!selection) return;
    if (selection.collection === 'pending-flow') {
      const index = selection.id, flow = this.pendingFlows[index];
      this.localEdit(() => { this.pendingFlows.splice(index, 1); this.selection = null; }, () => { this.pendingFlows.splice(index, 0, flow); });
      return;
    }
    if (selection.collection === 'pending') {
      const index = selection.id, robot = this.pending[index];
      this.localEdit(() => { this.pending.splice(index, 1); this.selection = null; }, () => { this.pending.splice(index, 0, robot); });
      return;
    }
    const element = this.element(selection);
    if (!element) return;
    this.selection = null;
    this.edit({ collection: selection.collection, id: selection.id, before: element, after: null });
  }

  // The shape or the mission settings, updated as they are when the change is sent.
  changeField(field, update) {
    const edit = { field, before: null, after: null };
    edit.resolve = (doc) => {
      edit.before = structuredClone(doc[field]);
      edit.after = update(structuredClone(doc[field]));
      delete edit.resolve;
    };
    return this.edit(edit);
  }

  // "Demo": the placed e-pucks and the drawn flows become a demonstration and leave the arena.
  // With a moment ({at_s} or {from_s, to_s}), the configuration is asked for then.
  saveDemonstration(name, moment = null) {
    if (!this.pending.length && !this.pendingFlows.length) {
      this.notify('Place e-pucks (E-puck tool) or draw a flow (Flow tool) first, then press Demo.', 'error');
      return null;
    }
    const robots = this.pending.map((r) => ({ position: r.position, heading_deg: r.heading_deg }));
    const after = { name, robots };
    if (moment) after.moment = moment;
    if (this.pendingFlows.length) after.flows = this.pendingFlows.map((f) => structuredClone(f));
    const edit = { collection: 'demonstrations', id: null, before: null, after };
    const kept = this.pending, keptFlows = this.pendingFlows;
    edit.onRefused = () => { this.pending = kept; this.pendingFlows = keptFlows; };
    this.pending = [];
    this.pendingFlows = [];
    this.refusedDemo = [];
    this.selection = null;
    const done = this.edit(edit);
    done.then(() => {
      if (!this.doc.demonstrations.some((d) => d.id === edit.id && edit.id !== null)) {  // refused or merged away: keep them
        this.pending = kept;
        this.pendingFlows = keptFlows;
      }
      this.changed();
    });
    this.changed();
    return done;
  }

  // A change by another client arrived over the WebSocket.
  async remoteChange(message) {
    if (message.type !== 'arena.changed' && message.type !== 'arena.deleted') return;
    if (message.by === clientId || message.revision <= this.revision || this.inFlight > 0) return;
    if (message.type === 'arena.deleted') {
      this.notify('Another editor deleted this arena.', 'error');
      return;
    }
    this.adopt(await api.arena(this.arenaId));
    this.notify(`Arena changed by ${message.by || 'another client'} (revision ${message.revision}).`, 'info');
    this.changed();
  }

  elementCount() {
    return COLLECTIONS.reduce((n, c) => n + (c === 'demonstrations' ? 0 : this.doc[c].length), 0);
  }
}
