// Edits of an arena document as data, so that one edit can be applied to the document it was
// made on, re-applied to a newer one (merging with another editor's change), and undone.
//   {collection, id, before, after}: an element added (before null), changed, or deleted
//   (after null); id is null until the server has given an added element its id.
//   {field: 'shape' | 'mission', before, after}: the arena's shape or mission settings.
export function applyEdit(doc, edit) {
  const next = structuredClone(doc);
  if (edit.field) {
    next[edit.field] = structuredClone(edit.after);
    return next;
  }
  const items = next[edit.collection];
  const index = edit.id === null ? -1 : items.findIndex((e) => e.id === edit.id);
  if (edit.after === null) {
    if (index < 0) throw new EditConflict(`the element was already deleted by another editor`);
    items.splice(index, 1);
  } else if (edit.before === null && index < 0) {
    const added = structuredClone(edit.after);
    if (edit.id === null) delete added.id;
    else added.id = edit.id;
    items.push(added);
  } else {
    if (index < 0) throw new EditConflict(`another editor deleted the element this change was for`);
    items[index] = { ...structuredClone(edit.after), id: edit.id };
  }
  return next;
}

export const inverse = (edit) => ({ ...edit, before: edit.after, after: edit.before });

export class EditConflict extends Error {}

// What the user sees an element called: "patch 2", "light 1", "demonstration 2 (at the nest)":
// its place in its list, counted from 1, never its id.
export const SINGULAR = { patches: 'patch', spawns: 'spawn area', obstacles: 'obstacle', lights: 'light', demonstrations: 'demonstration' };
export function elementLabel(doc, collection, id) {
  const items = doc[collection] ?? [];
  const k = items.findIndex((e) => e.id === id);
  if (k < 0) return `${SINGULAR[collection] ?? collection} (new)`;
  const name = collection === 'demonstrations' && items[k].name ? ` ("${items[k].name}")` : '';
  return `${SINGULAR[collection] ?? collection} ${k + 1}${name}`;
}

// The problems of a validation, each tied to the element its JSON pointer names (by id), named
// as the lists name it, and given a place to show it: a demonstration's robot where it stands.
export function placeProblems(doc, problems) {
  return problems.map((p) => {
    const match = /^\/(patches|spawns|obstacles|lights|demonstrations)\/(\d+)(?:\/robots\/(\d+))?/.exec(p.path);
    const out = { ...p };
    if (!match) return out;
    const k = Number(match[2]);
    const element = doc[match[1]]?.[k];
    if (!element) return out;
    const robot = match[3] === undefined ? null : element.robots?.[Number(match[3])];
    if (element.id !== undefined) out.element = `${match[1]}:${element.id}`;
    out.at = robot?.position ?? element.center ?? element.position ?? element.robots?.[0]?.position ?? null;
    const name = match[1] === 'demonstrations' && element.name ? ` ("${element.name}")` : '';
    out.label = `${SINGULAR[match[1]]} ${k + 1}${name}`;  // a robot's message names the robot
    return out;
  });
}
