// Demonstrations at moments in the page: the moment field's text ("60" or "0 - 60", seconds),
// the file's moment ({at_s} or {from_s, to_s}), and the time order the demonstration list and
// the sequence preview follow.

// The moment a field's text names: {moment: null} for an empty field (as the mission says),
// {moment} for "60" or "0 - 60", {error} for anything else.
export function parseMoment(text) {
  const t = text.trim();
  if (t === '') return { moment: null };
  const m = /^(-?\d+(?:\.\d+)?)\s*(?:(?:-|–|to)\s*(-?\d+(?:\.\d+)?))?\s*s?$/.exec(t);
  if (!m) return { error: `"${t}" is not a moment: write seconds (60) or a window (0 - 60)` };
  const from = Number(m[1]), to = m[2] === undefined ? from : Number(m[2]);
  return { moment: from === to ? { at_s: from } : { from_s: from, to_s: to } };
}

const seconds = (v) => String(Number(v.toFixed(3)));

// "60" or "0 - 60": what the field shows.
export function momentField(moment) {
  if (!moment) return '';
  return moment.at_s !== undefined ? seconds(moment.at_s) : `${seconds(moment.from_s)} - ${seconds(moment.to_s)}`;
}

// "at 60 s", "0 - 60 s", or "as the mission says".
export function momentText(moment) {
  if (!moment) return 'as the mission says';
  return moment.at_s !== undefined ? `at ${seconds(moment.at_s)} s` : `${seconds(moment.from_s)} - ${seconds(moment.to_s)} s`;
}

const start = (m) => (m.at_s !== undefined ? m.at_s : m.from_s);
const end = (m) => (m.at_s !== undefined ? m.at_s : m.to_s);

// The demonstrations' indices in time order: those without a moment first, as they are listed,
// then by moment (start, then end), ties in list order.
export function timeOrder(demonstrations) {
  const keyed = demonstrations.map((d, k) => ({ k, m: d.moment }));
  keyed.sort((a, b) => {
    if (!a.m || !b.m) return (a.m ? 1 : 0) - (b.m ? 1 : 0) || a.k - b.k;
    return start(a.m) - start(b.m) || end(a.m) - end(b.m) || a.k - b.k;
  });
  return keyed.map((e) => e.k);
}

// The sequence a preview plays: one step per distinct moment, earliest first, each with the
// demonstrations of that moment (those that place robots).
export function sequenceSteps(demonstrations) {
  const steps = [];
  for (const k of timeOrder(demonstrations)) {
    const d = demonstrations[k];
    if (!d.moment || !d.robots.length) continue;
    const text = momentText(d.moment);
    const last = steps[steps.length - 1];
    if (last && last.text === text) last.demonstrations.push(k);
    else steps.push({ text, demonstrations: [k] });
  }
  return steps;
}
