// A design job in words: its method, its settings as the design form named them, its place in
// the queue, its progress and why it ended.

export const METHOD_TITLES = {
  'demo-cho': 'Demonstration-Cho', 'demo-cho-thesis': 'Demonstration-Cho (thesis)', chocolate: 'Objective-Cho', evostick: 'Objective-Evo',
  experiment: 'Experiment',
};
const runsDemoCho = (s) => (s.methods ?? []).some((m) => m.startsWith('demo-cho'));

const count = (n) => Number(n).toLocaleString('en-US');
const ordinal = (n) => `${n}${n % 10 === 1 && n % 100 !== 11 ? 'st' : n % 10 === 2 && n % 100 !== 12 ? 'nd' : n % 10 === 3 && n % 100 !== 13 ? 'rd' : 'th'}`;

// "5 iterations × 1,000 runs, seed 1, incremental": what the form said when the job was made.
export function settingsText(job) {
  const s = job.settings ?? {};
  if (job.method === 'experiment') {
    const parts = [`${s.designs} design${s.designs === 1 ? '' : 's'} of ${(s.methods ?? []).map((m) => METHOD_TITLES[m] ?? m).join(', ')}`,
                   runsDemoCho(s) ? `${count(s.budget)} runs each (per iteration, ${s.iterations} iteration${s.iterations === 1 ? '' : 's'}, for Demonstration-Cho)` : `${count(s.budget)} runs each`,
                   `seed ${s.seed}`];
    if (s.length_s > 0) parts.push(`${s.length_s} s runs`);
    return parts.join(', ');
  }
  const parts = [job.method === 'demo-cho' ? `${s.iterations} iterations × ${count(s.budget)} runs` : `${count(s.budget)} runs`, `seed ${s.seed}`];
  if (job.method === 'demo-cho') parts.push(s.protocol === 'thesis' ? 'thesis protocol' : 'incremental');
  if (s.length_s > 0) parts.push(`${s.length_s} s runs`);
  if (s.robust) parts.push('robust (in pseudo-realities)');
  return parts.join(', ');
}

// Why a design ended, from its result's end rule.
export function endingText(job) {
  const e = job.ending;
  if (!e) return '';
  const s = job.settings ?? {};
  if (job.method === 'experiment') {
    const runs = e.runs_used !== undefined ? `, which made ${count(e.runs_used)} runs` : '';
    return e.end === 'stopped' ? `: stopped after ${e.designs} design${e.designs === 1 ? '' : 's'}${runs}` : `: all ${e.designs} designs done${runs}`;
  }
  const made = e.iterations !== undefined && job.method === 'demo-cho' ? ` after ${e.iterations} of its ${s.iterations} iterations` : '';
  const why = {
    iterations: '',
    matched: ': the designs matched the demonstrations (t = 0)',
    converged: ': t came within the demonstrations\' own spread (the stop rule)',
    'no-progress': `: t fell no further for ${s.patience ?? 3} iterations in a row (the stop rule)`,
    budget: '',
    stopped: ': stopped before its end',
  }[e.end] ?? ` (${e.end})`;
  const budget = job.method === 'demo-cho' ? `${s.iterations} × ${count(s.budget)}` : count(s.budget);
  const runs = e.runs_used !== undefined ? `; it made ${count(e.runs_used)} runs for a budget of ${budget}` : '';
  return `${made}${why}${runs}`;
}

// "queued, 2nd in line: waits for job 3 (running)".
export function queueText(job) {
  if (job.status !== 'queued' || !job.queue_position) return '';
  const waits = (job.waits_for ?? []).map((j) => `job ${j.id} (${j.status})`).join(', ');
  return `, ${ordinal(job.queue_position)} in line${waits ? `: waits for ${waits}` : ''}`;
}

// "3 of 8 designs done": an experiment's designs so far (each is one of its events).
export function designsDone(job) {
  const s = job.settings ?? {};
  return `${job.event_count ?? 0} of ${(s.designs ?? 0) * (s.methods?.length ?? 0)} designs done`;
}

export function jobSummary(job) {
  const p = job.progress;
  const designs = job.method === 'experiment' && job.status === 'running' ? `, ${designsDone(job)}` : '';
  const running = job.status === 'running' && p?.planned ? `${designs}, ${count(p.used)} of ${count(p.planned)} runs` : designs;
  const status = job.status === 'finished' ? `finished${endingText(job)}` : `${job.status}${queueText(job)}${running}`;
  return `${status}${job.error && job.status !== 'finished' ? ` (${job.error})` : ''}`;
}
