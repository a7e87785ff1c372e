// The browser studio: wires the arena view, the editor, its panels, the design panel and the
// live streams together.
import { api, withToken } from './api.js';
import { ArenaView } from './arena_view.js';
import { DesignPanel } from './design.js';
import { elementLabel } from './document.js';
import { Editor } from './editor.js';
import { AS_OFTEN, flowText } from './flows.js';
import { momentField, momentText, parseMoment, sequenceSteps, timeOrder } from './moments.js';
import { fieldsOf, getField, setField, TOOLS } from './elements.js';
import { Live } from './live.js';

const $ = (selector) => document.querySelector(selector);
const create = (tag, attrs = {}, text) => {
  const e = document.createElement(tag);
  Object.assign(e, attrs);
  if (text !== undefined) e.textContent = text;
  return e;
};

const SHAPES = {
  dodecagon: { kind: 'regular_polygon', sides: 12, side_length: 0.66 },
  decagon: { kind: 'regular_polygon', sides: 10, side_length: 0.8 },
  octagon: { kind: 'regular_polygon', sides: 8, side_length: 1.0 },
  hexagon: { kind: 'regular_polygon', sides: 6, side_length: 1.3 },
  square: { kind: 'rectangle', width: 2.4, height: 2.4 },
  rectangle: { kind: 'rectangle', width: 3.0, height: 2.0 },
};

function shapeName(shape) {
  for (const [name, s] of Object.entries(SHAPES))
    if (s.kind === shape.kind && (s.kind === 'rectangle' ? s.width === shape.width && s.height === shape.height : s.sides === shape.sides)) return name;
  return shape.kind === 'rectangle' ? 'rectangle' : 'custom';
}

let toastTimer;
function notify(text, kind = 'info') {
  const t = $('#toast');
  t.textContent = text;
  t.className = kind;
  clearTimeout(toastTimer);
  toastTimer = setTimeout(() => { t.textContent = ''; t.className = ''; }, kind === 'error' ? 9000 : 5000);
}

const view = new ArenaView($('#arena'));
const editor = new Editor(view, notify);
let live, design;
const LAST_ARENA = 'studio.last-arena';
const NO_ARENA = 'Open or create an arena first: New (an empty dodecagon or a preset) or a stored arena, at the top.';

// --- palette and canvas ------------------------------------------------------------------

function buildPalette() {
  const palette = $('#palette');
  for (const tool of TOOLS) {
    const b = create('button', { type: 'button', title: `${tool.label} (${tool.shortcut})` }, tool.label);
    b.dataset.tool = tool.key;
    b.onclick = () => setTool(tool.key);
    palette.append(b);
  }
  setTool('select');
}

function setTool(key) {
  editor.tool = key;
  if (editor.flowStart) {  // a flow half drawn is dropped with its tool
    editor.flowStart = null;
    editor.render();
  }
  for (const b of document.querySelectorAll('#palette button')) b.setAttribute('aria-pressed', String(b.dataset.tool === key));
  $('#arena').dataset.tool = key;
}

function wireCanvas() {
  const svg = $('#arena');
  svg.addEventListener('pointerdown', (e) => {
    if (e.button !== 0) return;
    if (!editor.doc) return notify(NO_ARENA, 'error');
    const p = view.toWorld(e.clientX, e.clientY);
    svg.setPointerCapture(e.pointerId);
    if (editor.tool === 'select') editor.startDrag(p);
    else editor.place(p);
  });
  svg.addEventListener('pointermove', (e) => {
    if (!editor.doc) return;
    const p = view.toWorld(e.clientX, e.clientY);
    $('#cursor').textContent = `x ${p[0].toFixed(3)} m, y ${p[1].toFixed(3)} m`;
    editor.dragTo(p);
  });
  svg.addEventListener('pointerup', () => editor.endDrag());
}

function wireKeyboard() {
  document.addEventListener('keydown', (e) => {
    const typing = ['INPUT', 'SELECT', 'TEXTAREA'].includes(document.activeElement?.tagName);
    if (e.key === 'Escape') {
      if (typing) document.activeElement.blur();
      editor.playback = null;
      setTool('select');
      editor.select(null);
      return;
    }
    if (typing) return;
    const mod = e.ctrlKey || e.metaKey;
    if (mod && e.key.toLowerCase() === 'z') {
      e.preventDefault();
      if (e.shiftKey) editor.redo();
      else editor.undo();
    } else if (mod && e.key.toLowerCase() === 'y') {
      e.preventDefault();
      editor.redo();
    } else if (e.key === 'Delete' || e.key === 'Backspace') {
      e.preventDefault();
      editor.remove(editor.selection);
    } else if (!mod && (e.key === '[' || e.key === ']')) {
      rotateSelection(e.key === ']' ? 15 : -15);
    } else if (!mod) {
      const tool = TOOLS.find((t) => t.shortcut === e.key.toLowerCase());
      if (tool) setTool(tool.key);
    }
  });
}

function rotateSelection(degrees) {
  const s = editor.selection, element = editor.element(s);
  if (!element) return;
  const key = s.collection === 'pending' ? 'heading_deg' : 'orientation_deg';
  if (element[key] === undefined) return;
  editor.setProperty(s, (current) => ({ ...structuredClone(current), [key]: (current[key] + degrees) % 360 }));
}

// --- panels ----------------------------------------------------------------------------------

let inspected = null;  // what the menu shows: "collection:id" and its fields

function inspectorFields(s, element) {
  if (s.collection === 'pending-flow') return [];  // its rate is edited in the list of drawn flows
  if (s.collection === 'pending')
    return [['heading (deg)', 'heading_deg', 'number', { step: 15 }], ['x (m)', 'position.0', 'number', { step: 0.01 }], ['y (m)', 'position.1', 'number', { step: 0.01 }]];
  return fieldsOf(s.collection, element);
}

function renderInspector() {
  const panel = $('#inspector');
  const s = editor.selection, element = editor.element(s);
  if (!s || !element) {
    inspected = null;
    panel.replaceChildren(create('p', { className: 'hint' }, 'Click an element to edit it; pick a tool on the left to place one.'));
    return;
  }
  const fields = inspectorFields(s, element);
  const key = `${s.collection}:${s.id}:${fields.map((f) => f[1]).join(',')}`;
  if (inspected === key) {
    // The same element: refresh the values in place, never under the user's cursor.
    for (const input of panel.querySelectorAll('[name]'))
      if (input !== document.activeElement) input.value = getField(element, input.name);
    return;
  }
  inspected = key;
  panel.replaceChildren();
  const title = s.collection === 'pending' ? `e-puck ${s.id + 1} (not saved: press Demo)`
    : s.collection === 'pending-flow' ? `flow ${s.id + 1} (not saved: press Demo): ${flowText(editor.doc, element)}` : elementLabel(editor.doc, s.collection, s.id);
  panel.append(create('h3', {}, title));
  for (const [label, property, type, options] of fields) {
    const row = create('label', {}, label);
    let input;
    if (type === 'choice') {
      input = create('select');
      for (const o of options) input.add(new Option(o, o));
    } else {
      input = create('input', { type: type === 'number' ? 'number' : 'text', step: options.step ?? 'any' });
      if (options.min !== undefined) input.min = options.min;
    }
    input.name = property;
    input.value = getField(element, property);
    input.onchange = () => {
      const value = type === 'number' ? Number(input.value) : input.value;
      if (type === 'number' && (input.value.trim() === '' || !Number.isFinite(value))) {
        input.value = getField(editor.element(s) ?? element, property);
        return notify(`${label}: a number, please (it stays ${input.value})`, 'error');
      }
      editor.setProperty(s, (current) => setField(current, property, value))?.then(() => {
        const stored = editor.element(s);
        if (stored) input.value = getField(stored, property);
      });
    };
    row.append(input);
    panel.append(row);
  }
  const remove = create('button', { type: 'button', className: 'danger' }, 'Delete');
  remove.onclick = () => editor.remove(s);
  panel.append(remove);
}

function renderArenaPanel() {
  const doc = editor.doc;
  if (!doc) return;
  const show = (selector, value) => {
    const input = $(selector);
    if (input !== document.activeElement) input.value = value;  // never under the user's cursor
  };
  show('#arena-name', doc.mission.name);
  show('#arena-objective', doc.mission.objective);
  show('#arena-robots', doc.mission.robots);
  show('#arena-length', doc.mission.length_s);
  show('#arena-demonstrations-hold', doc.mission.demonstrations_hold ?? 'throughout');
  show('#arena-shape', shapeName(doc.shape));
  show('#build-name', buildName(doc));
  $('#revision').textContent = `arena ${editor.arenaId}, revision ${editor.revision}`;
  const option = [...$('#arena-list').options].find((o) => Number(o.value) === editor.arenaId);
  if (option) option.textContent = `${editor.arenaId}: ${doc.mission.name} (rev ${editor.revision})`;
}

function wireArenaPanel(info) {
  const objective = $('#arena-objective');
  objective.add(new Option('none (demonstrations only)', ''));
  for (const m of info.missions) objective.add(new Option(`${m.name}: ${m.title}`, m.name));
  const shape = $('#arena-shape');
  for (const name of Object.keys(SHAPES)) shape.add(new Option(name, name));
  shape.add(new Option('custom', 'custom'));
  shape.onchange = () => {
    if (!SHAPES[shape.value]) return;
    const chosen = SHAPES[shape.value];
    editor.changeField('shape', (current) => ({ ...current, ...chosen }));
  };
  const inputs = { length_s: 'length', demonstrations_hold: 'demonstrations-hold' };
  const mission = (key, parse) => () => {
    const input = $(`#arena-${inputs[key] ?? key}`);
    if (parse === Number && input.value.trim() === '') {
      input.value = editor.doc.mission[key];
      return notify(`${input.closest('label').firstChild.textContent.trim()}: a number, please (it stays ${input.value})`, 'error');
    }
    const value = parse(input.value);
    // Once answered, the field shows what is stored: the value, or the old one if it was refused.
    editor.changeField('mission', (current) => ({ ...current, [key]: value })).then(() => { input.value = editor.doc.mission[key]; });
  };
  $('#arena-name').onchange = mission('name', String);
  $('#arena-objective').onchange = mission('objective', String);
  $('#arena-robots').onchange = mission('robots', Number);
  $('#arena-length').onchange = mission('length_s', Number);
  $('#arena-demonstrations-hold').onchange = mission('demonstrations_hold', String);
}

function renderDemonstrations() {
  const list = $('#demos');
  list.replaceChildren();
  if (!editor.doc) return;
  const n = editor.pending.length;
  $('#pending-count').textContent = n ? `${n} e-puck${n === 1 ? '' : 's'} placed, not saved yet: press Demo` : 'No e-puck placed (E-puck tool)';
  renderPendingFlows();
  renderSequence();
  // In time order: those without a moment first, then the sequence; each keeps its number.
  for (const k of timeOrder(editor.doc.demonstrations)) {
    const d = editor.doc.demonstrations[k];
    const item = create('li');
    item.dataset.id = d.id;
    const name = create('input', { type: 'text', value: d.name, title: 'Rename' });
    name.onchange = () => editor.setProperty({ collection: 'demonstrations', id: d.id }, (current) => ({ ...current, name: name.value }));
    const moment = create('input', { type: 'text', value: momentField(d.moment), placeholder: 'when', size: 7, className: 'moment',
                                     title: `When this configuration should hold, in seconds: a moment (60) or a window (0 - 60); empty: ${momentText(null)} (demonstrations hold)` });
    moment.setAttribute('aria-label', `moment of demonstration ${k + 1}`);
    moment.onchange = () => {
      const parsed = parseMoment(moment.value);
      if (parsed.error) {
        notify(parsed.error, 'error');
        moment.value = momentField(d.moment);
        return;
      }
      editor.setProperty({ collection: 'demonstrations', id: d.id }, (current) => {
        const { moment: _, ...rest } = current;
        return parsed.moment ? { ...rest, moment: parsed.moment } : rest;
      });
    };
    const flows = d.flows?.length ?? 0;
    const parts = [d.robots.length || !flows ? `${d.robots.length} robots` : '', flows ? `${flows} flow${flows === 1 ? '' : 's'}` : ''].filter(Boolean);
    const count = create('span', { className: 'count', title: (d.flows ?? []).map((f) => flowText(editor.doc, f)).join('\n') }, parts.join(', '));
    const preview = create('button', { type: 'button' }, editor.preview === d.robots ? 'Hide' : 'Preview');
    preview.onclick = () => {
      const showing = editor.preview === d.robots;
      editor.preview = showing ? null : d.robots;
      editor.previewFlows = showing ? [] : d.flows ?? [];
      editor.changed();
    };
    const remove = create('button', { type: 'button', className: 'danger' }, 'Delete');
    remove.onclick = () => editor.remove({ collection: 'demonstrations', id: d.id });
    item.append(create('span', { className: 'index' }, `${k + 1}.`), name, moment, count, preview, remove);
    list.append(item);
  }
}

// With demonstrations at two moments or more: the sequence in time order, and a button that
// previews each moment's configuration in turn.
let sequenceTimer = null;
function renderSequence() {
  const steps = sequenceSteps(editor.doc.demonstrations);
  const box = $('#sequence');
  box.hidden = steps.length < 2;
  if (box.hidden) return;
  $('#sequence-text').textContent = `Sequence: ${steps.map((s) => `${s.text} (${s.demonstrations.map((k) => k + 1).join(', ')})`).join(' → ')}`;
  $('#sequence-play').textContent = sequenceTimer ? 'Stop' : 'Preview sequence';
}

function stopSequence() {
  clearInterval(sequenceTimer);
  sequenceTimer = null;
  $('#sequence-step').textContent = '';
}

function playSequence() {
  if (sequenceTimer) {
    stopSequence();
    editor.preview = null;
    editor.changed();
    return;
  }
  const steps = sequenceSteps(editor.doc.demonstrations);
  let at = 0;
  const show = () => {
    if (at >= steps.length || !editor.doc) {
      stopSequence();
      editor.preview = null;
      editor.changed();
      return;
    }
    const d = editor.doc.demonstrations[steps[at].demonstrations[0]];
    editor.preview = d?.robots ?? null;
    editor.previewFlows = [];
    $('#sequence-step').textContent = `${at + 1}/${steps.length}: ${steps[at].text}, ${d?.name ?? ''}`;
    at += 1;
    editor.changed();
  };
  sequenceTimer = setInterval(show, 1500);
  show();
}

// The flows drawn and not saved yet, each with its rate to change and a button to drop it.
function renderPendingFlows() {
  const flows = editor.pendingFlows;
  $('#pending-flows-count').textContent = flows.length ? `${flows.length} flow${flows.length === 1 ? '' : 's'} drawn, saved with Demo` : '';
  $('#pending-flows').replaceChildren(...flows.map((f, k) => {
    const item = create('li');
    item.dataset.flow = k;
    if (editor.selection?.collection === 'pending-flow' && editor.selection.id === k) item.setAttribute('aria-current', 'true');
    const rate = create('input', { type: 'number', min: '0', step: '0.1', placeholder: AS_OFTEN, value: typeof f.rate === 'number' ? String(f.rate) : '',
                                   title: 'Trips a robot a minute (empty: as often as they can)' });
    rate.setAttribute('aria-label', `rate of flow ${k + 1}`);
    rate.onchange = () => editor.change({ collection: 'pending-flow', id: k }, { ...f, rate: rate.value === '' ? AS_OFTEN : Number(rate.value) });
    const remove = create('button', { type: 'button', className: 'danger' }, 'Delete');
    remove.onclick = () => editor.remove({ collection: 'pending-flow', id: k });
    item.append(create('span', {}, flowText(editor.doc, f).replace(/, [^,]*$/, '')), rate, remove);
    return item;
  }));
}

function renderProblems() {
  const list = $('#problems');
  list.replaceChildren();
  const problems = editor.allProblems();
  for (const p of problems) {
    const item = create('li', { className: p.severity }, p.label ? `${p.label}: ${p.message}` : p.message);
    if (p.element) {
      item.tabIndex = 0;
      item.onclick = () => {
        const [collection, id] = p.element.split(':');
        editor.select({ collection, id: Number(id) });
      };
    }
    list.append(item);
  }
  if (!problems.length) list.append(create('li', { className: 'ok' }, editor.doc ? 'No problems.' : 'No arena open.'));
}

// --- arenas: open, new, import, build ------------------------------------------------------

let storedArenas = [];
async function refreshArenaList(selected) {
  const { arenas } = await api.arenas();
  storedArenas = arenas;
  const select = $('#arena-list');
  select.replaceChildren(new Option('open an arena...', ''));
  for (const a of arenas) select.add(new Option(`${a.id}: ${a.name} (rev ${a.revision})`, a.id));
  if (selected) select.value = selected;
}

async function openArena(id) {
  if (editor.arenaId) live.unsubscribe(`arena:${editor.arenaId}`);
  await editor.open(id);
  live.subscribe(`arena:${id}`, (m) => editor.remoteChange(m).catch((e) => notify(e.message, 'error')));
  history.replaceState(null, '', `#arena=${id}`);
  try { localStorage.setItem(LAST_ARENA, String(id)); } catch { /* private mode: not remembered */ }
  $('#welcome').hidden = true;
  $('#build-name').value = buildName(editor.doc);
  await refreshArenaList(id);
  await design.openArena(id);
}

// A preset, or an empty dodecagon with a name of its own ("new arena 3"), not "untitled".
function newArenaBody(presetKey) {
  if (presetKey) return { preset: presetKey };
  const taken = new Set(storedArenas.map((a) => a.name));
  let n = storedArenas.length + 1;
  while (taken.has(`new arena ${n}`)) n++;
  return { name: `new arena ${n}` };
}

// The Build name follows the mission's name until the user types one of their own.
let buildNameTyped = false;
const buildName = (doc) => (buildNameTyped ? $('#build-name').value : doc.mission.name.replace(/[^A-Za-z0-9_.-]+/g, '_'));

// The first screen: what to do when no arena is open.
function showWelcome(presets, arenas) {
  const choices = $('#welcome-choices');
  choices.replaceChildren();
  const start = async (body, label) => {
    try {
      const arena = await api.createArena(body);
      await openArena(arena.id);
      notify(`Created arena ${arena.id} (${label}).`);
    } catch (e) { notify(e.message, 'error'); }
  };
  const button = (text, onclick) => { const b = create('button', { type: 'button' }, text); b.onclick = onclick; choices.append(b); };
  button('New empty arena (dodecagon)', () => start(newArenaBody(''), 'empty dodecagon'));
  for (const p of presets) button(p.title, () => start({ preset: p.key }, p.key.toUpperCase()));
  const stored = $('#welcome-arenas');
  stored.replaceChildren();
  for (const a of arenas.slice(0, 8)) {
    const item = create('li');
    const open = create('button', { type: 'button' }, `${a.name} (arena ${a.id}, revision ${a.revision})`);
    open.onclick = () => openArena(a.id).catch((e) => notify(e.message, 'error'));
    item.append(open);
    stored.append(item);
  }
  $('#welcome-stored').hidden = !arenas.length;
  $('#welcome').hidden = false;
}

function wireFiles(presets) {
  const preset = $('#new-preset');
  preset.add(new Option('empty dodecagon', ''));
  for (const p of presets) preset.add(new Option(`${p.key.toUpperCase()}: ${p.title}`, p.key));
  $('#new-arena').onclick = async () => {
    try {
      const arena = await api.createArena(newArenaBody(preset.value));
      await openArena(arena.id);
      notify(`Created arena ${arena.id}.`);
    } catch (e) { notify(e.message, 'error'); }
  };
  $('#arena-list').onchange = (e) => e.target.value && openArena(Number(e.target.value)).catch((err) => notify(err.message, 'error'));
  $('#open-file').onchange = async (e) => {
    const file = e.target.files[0];
    e.target.value = '';  // the same file may be opened again
    if (!file) return;
    try {
      const arena = await api.importFile(await file.text());
      await openArena(arena.id);
      notify(`Opened ${file.name} as arena ${arena.id}.`);
    } catch (err) {
      const detail = err.problems?.length ? ` (${err.problems.filter((p) => p.severity === 'error').slice(0, 3).map((p) => `${p.path}: ${p.message}`).join('; ')})` : '';
      notify(`${file.name}: ${err.message}${detail}`, 'error');
    }
  };
  $('#build').onclick = async () => {
    const name = $('#build-name').value.trim();
    if (!editor.arenaId) return notify('Open or create an arena first.', 'error');
    try {
      await editor.queue;
      const saved = await api.saveBuild(editor.arenaId, name);
      const text = await (await fetch(withToken(`/api/v1/builds/${encodeURIComponent(saved.name)}.argos`))).text();
      const link = create('a', { href: URL.createObjectURL(new Blob([text], { type: 'application/xml' })), download: `${saved.name}.argos` });
      document.body.append(link);
      link.click();
      link.remove();
      notify(`Built ${saved.name}.argos (revision ${saved.revision}, ${editor.doc.demonstrations.length} demonstrations): downloaded and stored on the server.`);
    } catch (e) { notify(e.message, 'error'); }
  };
  $('#build-name').addEventListener('input', () => { buildNameTyped = $('#build-name').value.trim() !== ''; });
  $('#flow-rate').onchange = (e) => { editor.flowRate = e.target.value === '' ? null : Number(e.target.value); };
  $('#flow-by-colour').onchange = (e) => { editor.flowByColour = e.target.checked; };
  $('#demo').onclick = () => {
    if (!editor.doc) return notify(NO_ARENA, 'error');
    const when = parseMoment($('#demo-moment').value);
    if (when.error) {
      notify(when.error, 'error');
      return;
    }
    const saved = editor.saveDemonstration($('#demo-name').value.trim() || `demonstration ${editor.doc.demonstrations.length + 1}`, when.moment);
    if (saved) $('#demo-name').value = '';
  };
  $('#sequence-play').onclick = playSequence;
  $('#undo').onclick = () => editor.undo();
  $('#redo').onclick = () => editor.redo();
  $('#snap').onchange = (e) => { editor.snap = Number(e.target.value); editor.render(); };
}

// Pictures of the panel open twice as large over the page, on white (data-large: the larger one).
function wireEnlarging() {
  const dialog = $('#picture-dialog');
  for (const e of document.querySelectorAll('.enlarge'))
    e.addEventListener('click', (event) => {
      if (!e.dataset.large) return;
      event.preventDefault();
      $('#picture-large').src = e.dataset.large;
      $('#picture-large').alt = e.alt ?? e.textContent;
      dialog.showModal();
    });
  dialog.addEventListener('click', (event) => { if (event.target === dialog) dialog.close(); });
}

// --- start ----------------------------------------------------------------------------------

async function start() {
  const info = await api.info();
  const { presets } = await api.presets();
  live = new Live(info.websocket.port);
  live.onstatus = (s) => { $('#connection').textContent = s; $('#connection').className = s; };
  buildPalette();
  wireCanvas();
  wireKeyboard();
  wireArenaPanel(info);
  wireFiles(presets);
  design = new DesignPanel({
    method: $('#design-method'), budget: $('#design-budget'), iterations: $('#design-iterations'), seed: $('#design-seed'),
    protocol: $('#design-protocol'), featuresOver: $('#design-features-over'), axis: $('#tplot-axis'),
    rewardToggle: $('#reward-toggle'), rewardMap: $('#reward-map'), rewardIteration: $('#reward-iteration'),
    length: $('#design-length'), test: $('#design-test'), evaluate: $('#design-evaluate'), robust: $('#design-robust'), start: $('#design-start'), cancel: $('#design-cancel'), resume: $('#design-resume'), status: $('#design-status'),
    progress: $('#design-progress'), chart: $('#tplot'), best: $('#best-design'), bestScore: $('#best-score'), fsm: $('#best-fsm'), fsmOriginal: $('#best-fsm-original'),
    simulate: $('#simulate-best'), playback: $('#playback'), assess: $('#assess-best'), robustness: $('#robustness'), jobs: $('#jobs'), copy: $('#copy-design'), argos: $('#best-argos'),
    budgetLabel: $('#design-budget-label'), rewardDemo: $('#reward-demo'), designs: $('#design-designs'), designsField: $('#design-designs-field'),
    portfolio: { section: $('#portfolio'), size: $('#portfolio-size'), show: $('#portfolio-show'), table: $('#portfolio-designs'), summary: $('#portfolio-summary') },
    experiment: { section: $('#experiment'), boxplot: $('#experiment-boxplot'), tcurves: $('#experiment-tcurves'), table: $('#experiment-designs'),
                  file: $('#experiment-file') },
  }, editor, live, notify);
  $('#design-method').onchange = () => design.update();
  wireEnlarging();
  editor.onchange(() => {
    renderInspector();
    renderArenaPanel();
    renderDemonstrations();
    renderProblems();
    design.update();
    $('#undo').disabled = !editor.undoStack.length;
    $('#redo').disabled = !editor.redoStack.length;
  });
  await refreshArenaList();
  // The arena the address names, else the last one opened here, else the first screen.
  const { arenas } = await api.arenas();
  const wanted = Number(/arena=(\d+)/.exec(location.hash)?.[1] ?? localStorage.getItem(LAST_ARENA) ?? 0);
  if (wanted && arenas.some((a) => a.id === wanted)) await openArena(wanted);
  else {
    showWelcome(presets, arenas);
    if (/arena=\d+/.test(location.hash)) notify(`There is no arena ${wanted} in this studio's store: start a new one or open another.`, 'error');
  }
  document.body.dataset.ready = 'true';
}

start().catch((e) => notify(`The studio could not start: ${e.message}`, 'error'));
