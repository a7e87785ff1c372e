// The design panel: start a design job on the open arena, watch its t-plot (or its best score)
// grow over the WebSocket, cancel it and resume it, see the best PFSM as text and picture, and
// play a run of it back in the arena view. The arena's jobs are listed; opening the arena (or
// reloading the page) follows its running job again, or shows its latest.
import { api, withToken } from './api.js';
import { ExperimentView } from './experiment_view.js';
import { PortfolioView } from './portfolio_view.js';
import { JobList } from './job_list.js';
import { momentText } from './moments.js';
import { designsDone, jobSummary } from './job_text.js';
import { RunRate, durationText } from './run_rate.js';

// The form's fields a reload keeps (the browser's local storage).
const KEPT_FIELDS = ['method', 'budget', 'iterations', 'seed', 'protocol', 'length', 'test', 'evaluate', 'axis', 'designs'];
const FORM_KEY = 'studio.design-form';

const SVG = 'http://www.w3.org/2000/svg';

// The behaviour of each state of an --fsm-config ("--s2 0" makes state 2 exploration).
const BEHAVIOURS = ['exploration', 'stop', 'phototaxis', 'anti-phototaxis', 'attraction', 'repulsion'];
export function stateNames(fsmConfig = '') {
  const names = new Map();
  for (const [, state, behaviour] of fsmConfig.matchAll(/--s(\d+) (\d+)/g)) names.set(Number(state), BEHAVIOURS[Number(behaviour)] ?? `behaviour ${behaviour}`);
  return names;
}

// Ticks for an axis from 0 to max: whole numbers, at most about six of them.
export function xTicks(max) {
  const step = Math.max(1, [1, 2, 5, 10, 20, 50, 100, 200, 500, 1000, 2000, 5000, 10000, 20000, 50000].find((s) => max / s <= 6) ?? Math.ceil(max / 6));
  const ticks = [];
  for (let x = 0; x <= max; x += step) ticks.push(x);
  if (ticks.at(-1) !== max) ticks.push(max);
  return ticks;
}

const count = (v) => Math.round(v).toLocaleString('en-US');

// What an assessment says, in the words the panel uses.
export function robustnessText(a) {
  const design = a.design_model.median, pseudo = a.pseudo_reality_median, n = a.pseudo_realities.length;
  const share = design !== 0 ? ` ${Math.round((100 * Math.abs(a.drop)) / Math.abs(design))}%` : ` ${count(Math.abs(a.drop))}`;
  const verdict = a.drop > 0 ? `may lose${share} on real robots` : a.drop < 0 ? `gained${share} in pseudo-reality` : 'lost nothing in pseudo-reality';
  return `${verdict}: median ${count(pseudo)} in ${n} pseudo-realities against ${count(design)} in the design model (${a.runs} runs each)`;
}

export class DesignPanel {
  constructor(elements, editor, live, notify) {
    this.el = elements;
    this.editor = editor;
    this.live = live;
    this.notify = notify;
    this.job = null;
    this.points = [];
    this.best = null;
    this.rate = new RunRate();
    this.el.start.onclick = () => this.start().catch((e) => notify(e.message, 'error'));
    this.el.cancel.onclick = () => this.job && api.cancelJob(this.job.id).catch((e) => notify(e.message, 'error'));
    this.el.resume.onclick = () => this.resume().catch((e) => notify(e.message, 'error'));
    this.el.simulate.onclick = () => this.simulateBest().catch((e) => notify(e.message, 'error'));
    this.el.assess.onclick = () => this.assessBest().catch((e) => {
      this.el.robustness.textContent = '';
      notify(e.message, 'error');
    });
    this.el.axis.onchange = () => this.update();
    // The timing follows the protocol and the arena's demonstrations (as the server's default)
    // until the user chooses one; choosing a protocol sets its default again.
    this.timingChosen = false;
    this.el.featuresOver.onchange = () => { this.timingChosen = true; };
    this.el.protocol.onchange = () => { this.timingChosen = false; this.update(); };
    this.el.rewardToggle.onchange = () => this.update();
    this.el.rewardDemo.onchange = () => this.update();
    this.el.copy.onclick = () => this.copyDesign();
    this.jobList = new JobList(this.el.jobs, (job) => this.follow(job));
    this.experiment = new ExperimentView(this.el.experiment, notify);
    this.portfolio = new PortfolioView(this.el.portfolio, (d) => this.assessController({ fsm_config: d.fsm_config }, () => {}), notify);
    this.restoreForm();
    for (const name of KEPT_FIELDS) for (const type of ['input', 'change']) this.el[name].addEventListener(type, () => this.keepForm());
    this.el.robust.addEventListener('change', () => this.keepForm());
    this.update();
  }

  restoreForm() {
    let kept = {};
    try { kept = JSON.parse(localStorage.getItem(FORM_KEY) ?? '{}') ?? {}; } catch { kept = {}; }
    for (const name of KEPT_FIELDS) if (typeof kept[name] === 'string' && kept[name] !== '') this.el[name].value = kept[name];
    if (typeof kept.robust === 'boolean') this.el.robust.checked = kept.robust;
  }

  keepForm() {
    const kept = Object.fromEntries(KEPT_FIELDS.map((name) => [name, this.el[name].value]));
    kept.robust = this.el.robust.checked;
    try { localStorage.setItem(FORM_KEY, JSON.stringify(kept)); } catch { /* private mode: the form is not kept */ }
  }

  // A newly opened arena: its jobs, and the one to show (a running or queued one first, else the latest).
  async openArena(arenaId) {
    this.unfollow();
    const jobs = await this.jobList.load(arenaId);
    const shown = jobs.find((j) => j.status === 'running' || j.status === 'queued') ?? jobs[0];
    if (shown) this.follow(shown);
    else this.update();
  }

  unfollow() {
    if (this.job) this.live.unsubscribe(`job:${this.job.id}`);
    this.job = null;
    this.points = [];
    this.best = null;
    this.heldOut = null;
    this.experiment.reset();
    this.jobList.show(null);
  }

  async copyDesign() {
    const text = this.el.best.textContent;
    if (!text) return;
    try {
      await navigator.clipboard.writeText(text);
      this.notify('The controller is on the clipboard.');
    } catch {
      // No clipboard (an insecure origin): select the text for Ctrl+C instead.
      const range = document.createRange();
      range.selectNodeContents(this.el.best);
      getSelection().removeAllRanges();
      getSelection().addRange(range);
      this.notify('Press Ctrl+C to copy the selected controller.');
    }
  }

  async start() {
    const method = this.el.method.value;
    const body = { method, arena_id: this.editor.arenaId, budget: Number(this.el.budget.value), seed: Number(this.el.seed.value) };
    if (method === 'experiment') {
      body.designs = Number(this.el.designs.value);
      body.iterations = Number(this.el.iterations.value);
    }
    if (method === 'demo-cho') {
      body.iterations = Number(this.el.iterations.value);
      body.protocol = this.el.protocol.value;
      body.features_over = this.el.featuresOver.value;
    }
    if (method !== 'evostick') body.test_type = this.el.test.value;
    if (Number(this.el.length.value) > 0) body.length_s = Number(this.el.length.value);
    if (Number(this.el.evaluate.value) > 0 && method !== 'experiment') body.evaluate = Number(this.el.evaluate.value);
    if (this.el.robust.checked && method !== 'experiment') body.robust = true;
    const job = await api.createJob(body);
    this.jobList.update(job);
    this.follow(job);
  }

  // The server queues the job again as a new one; a Demonstration-Cho job's new history starts
  // with the iterations the old one made, which the subscription replays into the t-plot.
  async resume() {
    if (!this.job) return;
    const job = await api.restartJob(this.job.id);
    this.jobList.update(job);
    this.follow(job);
  }

  follow(job) {
    this.unfollow();
    this.job = job;
    this.rewardIteration = null;  // null: the best design's, redrawn as the design goes on
    this.rate = new RunRate();
    this.jobList.show(job.id);
    this.live.subscribe(`job:${this.job.id}`, (m) => this.onMessage(m));
    this.update();
  }

  onMessage(m) {
    if (m.topic !== `job:${this.job?.id}`) return;
    if (m.type === 'job.status') {
      this.job = { ...this.job, ...m.job };
      this.jobList.update(this.job);
      if (m.job.best) this.best = m.job.best;
      if (m.job.status === 'finished' && m.job.settings?.evaluate > 0) this.fetchHeldOut(m.job.id).catch((e) => this.notify(e.message, 'error'));
    } else if (m.type === 'job.event' && this.job.method === 'experiment') {
      this.experiment.add(m.seq, m.event);
      // Each design is an event: the list's "designs done" counts them as they come.
      this.job = { ...this.job, event_count: Math.max(this.job.event_count ?? 0, this.experiment.designs.length) };
      this.jobList.update(this.job);
    } else if (m.type === 'job.event') {
      if (this.points.some((p) => p.seq === m.seq)) return;
      const e = m.event;
      const value = e.t ?? e.elites?.[0]?.mean_score;
      // Where the point is on a simulations axis: every run so far (Demonstration-Cho), the budget used (the others).
      this.points.push({ seq: m.seq, iteration: e.iteration, simulations: e.runs_used ?? e.budget_used, value, hits: e.cache_hits ?? 0,
                         evaluations: e.evaluations ?? 0 });
      this.best = e.best_design !== undefined ? { fsm_config: e.best_design, t: e.best_t, true_score: e.best_true_score }
                                              : { ...e.elites?.[0] };
    } else if (m.type === 'job.progress') {
      this.job = { ...this.job, progress: { used: m.used, planned: m.planned } };
      this.rate.observe(m.used, performance.now() / 1000);
    }
    this.update();
  }

  // The server's default for this protocol and the open arena's demonstrations.
  defaultTiming() {
    if (this.el.protocol.value === 'thesis') return 'end';
    return this.editor.doc?.mission?.demonstrations_hold === 'at-the-end' ? 'late' : 'run';
  }

  update() {
    const job = this.job;
    const running = job && (job.status === 'queued' || job.status === 'running');
    this.el.start.disabled = !this.editor.arenaId || running;
    this.el.cancel.disabled = !running;
    this.el.resume.disabled = !job || !['cancelled', 'interrupted', 'failed'].includes(job.status);
    const resumes = ['demo-cho', 'experiment'];
    this.el.resume.textContent = resumes.includes(job?.method) || (!job && resumes.includes(this.el.method.value)) ? 'Resume' : 'Run again';
    const method = this.el.method.value;
    this.el.iterations.disabled = method !== 'demo-cho' && method !== 'experiment';
    this.el.protocol.disabled = method !== 'demo-cho';
    this.el.featuresOver.disabled = method !== 'demo-cho';
    this.el.designsField.hidden = method !== 'experiment';
    this.el.evaluate.disabled = method === 'experiment';
    this.el.robust.disabled = method === 'experiment';
    if (!this.timingChosen) this.el.featuresOver.value = this.defaultTiming();
    this.el.test.disabled = this.el.method.value === 'evostick';
    const p = job?.progress;
    this.el.budgetLabel.textContent = { 'demo-cho': 'budget (runs per iteration)', experiment: 'budget (runs per design; per iteration for Demonstration-Cho)' }[method] ?? 'budget (runs)';
    this.el.status.textContent = this.statusText(job);
    this.el.progress.value = p && p.planned ? p.used / p.planned : 0;
    // One design's t-plot; an experiment's curves are the server's picture (an SVG element has no .hidden).
    this.el.chart.style.display = job?.method === 'experiment' ? 'none' : '';
    this.drawChart();
    this.experiment.update(job, this.el.axis.value);
    this.portfolio.update(job);
    // A single design's results; an experiment's are its table and pictures.
    for (const e of [this.el.rewardToggle.closest('label'), this.el.copy.closest('p'), this.el.simulate.closest('p'), this.el.assess.closest('p')])
      e.hidden = job?.method === 'experiment';
    const best = this.best;
    this.el.best.textContent = best ? (best.fsm_config ?? best.weights ?? '') : '';
    this.el.bestScore.textContent = best ? this.scoreText(best) : '';
    this.el.simulate.disabled = !best?.fsm_config;
    this.el.assess.disabled = !(best?.fsm_config || best?.weights) || !this.editor.arenaId;
    // An assessment belongs to the design it was made of.
    const controller = best ? (best.fsm_config ?? best.weights ?? '') : '';
    if (this.el.robustness.dataset.controller !== controller) {
      this.el.robustness.dataset.controller = controller;
      this.el.robustness.textContent = '';
    }
    this.el.copy.disabled = !this.el.best.textContent;
    this.el.argos.hidden = !(best?.fsm_config && job);
    if (best?.fsm_config && job) this.el.argos.href = withToken(`/api/v1/jobs/${job.id}/export.argos`);
    if (best?.fsm_config && job) {
      // Simplified for the arena (what can play a part there), and once the job is done filled by
      // how ten runs use it; the PFSM as designed is one click away.
      // Drawn at 520 x 520 and scaled to the panel; a click shows it twice as large.
      const path = (size, simplified) => withToken(`/api/v1/jobs/${job.id}/fsm.png?width=${size}&height=${size}&v=${this.points.length}` +
                                                   (simplified ? `&simplify=1${job.status === 'finished' ? '&usage=1' : ''}` : ''));
      const url = path(520, true);
      if (this.el.fsm.dataset.src !== url) {
        this.el.fsm.dataset.src = url;
        this.el.fsm.src = url;
      }
      this.el.fsm.dataset.large = path(1040, true);
      this.el.fsmOriginal.dataset.large = path(1040, false);
      this.el.fsmOriginal.href = path(1040, false);
      this.el.fsm.hidden = this.el.fsmOriginal.hidden = false;
    } else this.el.fsm.hidden = this.el.fsmOriginal.hidden = true;
    this.updateRewardMap();
  }

  // "job 4: running, 3,100 of 10,010 runs planned, about 2 min left"; otherwise the job's
  // summary: its place in the queue, or why it ended.
  statusText(job) {
    if (!job) return this.editor.arenaId ? 'no design yet' : 'open an arena to design for it';
    if (job.status !== 'running') return `job ${job.id}: ${jobSummary(job)}${this.cacheText()}`;
    const designs = job.method === 'experiment' ? `, ${designsDone(job)}` : '';
    return `job ${job.id}: running${designs}${this.progressText(job)}${this.cacheText()}`;
  }

  // The time left follows the pace of the last minute. The incremental protocol's stop rule may
  // end a design before its plan, so its time left is an upper bound.
  progressText(job) {
    const p = job.progress;
    if (!p?.planned) return '';
    const left = this.rate.secondsLeft(p.planned - p.used);
    // An experiment's Demonstration-Cho designs use the incremental protocol's stop rule too.
    const bound = (job.method === 'demo-cho' && job.settings?.protocol !== 'thesis') || job.method === 'experiment' ? 'at most ' : '';
    const time = left !== null && p.used < p.planned ? `, ${bound}about ${durationText(left)} left` : '';
    return `, ${p.used.toLocaleString('en-US')} of ${p.planned.toLocaleString('en-US')} runs planned${time}`;
  }

  // "; 12% of the evaluations from the run cache" (an incremental Demonstration-Cho design).
  cacheText() {
    const hits = this.points.reduce((n, p) => n + p.hits, 0), evaluations = this.points.reduce((n, p) => n + p.evaluations, 0);
    return hits > 0 && evaluations > 0 ? `; ${Math.round((100 * hits) / evaluations)}% of the evaluations from the run cache` : '';
  }

  // The result's held-out score (the job asked for one): the figure to trust over the estimate.
  async fetchHeldOut(jobId) {
    const result = await api.jobResult(jobId);
    if (this.job?.id !== jobId || !result.held_out) return;
    this.heldOut = result.held_out;
    this.update();
  }

  // The reward map of the chosen iteration (a clicked t-plot point), or of the best design's.
  updateRewardMap() {
    const job = this.job;
    const shown = this.el.rewardToggle.checked && job?.method === 'demo-cho' && this.points.length > 0;
    this.el.rewardToggle.disabled = !(job?.method === 'demo-cho');
    this.el.rewardMap.hidden = !shown;
    this.el.rewardDemo.hidden = !shown;
    const demos = this.editor.doc?.demonstrations ?? [];
    // The map is that of the chosen demonstration's moment: choosing one of each moment shows each.
    const labels = demos.map((d, k) => `over demonstration ${k + 1}${d.name ? ` (${d.name})` : ''}${d.moment ? `, ${momentText(d.moment)}` : ''}`);
    if ([...this.el.rewardDemo.options].map((o) => o.text).join('\n') !== labels.join('\n')) {
      const kept = this.el.rewardDemo.value;
      this.el.rewardDemo.replaceChildren(...labels.map((label, k) => new Option(label, String(k + 1))));
      if (kept && Number(kept) <= demos.length) this.el.rewardDemo.value = kept;
    }
    this.el.rewardIteration.textContent = shown ? (this.rewardIteration === null ? '(the best design\'s iteration)' : `(iteration ${this.rewardIteration})`) : '';
    if (!shown) return;
    const which = this.rewardIteration === null ? `v=${this.points.length}` : `iteration=${this.rewardIteration}`;
    const demo = Number(this.el.rewardDemo.value) || 1;
    const path = (w, h) => withToken(`/api/v1/jobs/${job.id}/reward.png?width=${w}&height=${h}&demo=${demo}&${which}`);
    const url = path(520, 420);
    if (this.el.rewardMap.dataset.src !== url) {
      this.el.rewardMap.dataset.src = url;
      this.el.rewardMap.src = url;
    }
    this.el.rewardMap.dataset.large = path(1040, 840);
  }

  scoreText(best) {
    const parts = [];
    const h = this.heldOut;
    if (h) parts.push(`held-out score ${Number(h.mean).toFixed(1)} (sd ${Number(h.sd).toFixed(1)}) over ${h.runs} runs`);
    if (best.t !== undefined) parts.push(`t ${Number(best.t).toFixed(4)}`);
    if (best.true_score !== undefined && best.true_score !== null) parts.push(`score on the objective ${Number(best.true_score).toFixed(1)}`);
    if (best.mean_score !== undefined) parts.push(`estimated score ${Number(best.mean_score).toFixed(1)} over ${best.runs} runs`);
    return parts.join(', ');
  }

  drawChart() {
    const svg = this.el.chart, w = 360, h = 200, m = { l: 44, r: 10, t: 12, b: 28 };
    svg.setAttribute('viewBox', `0 0 ${w} ${h}`);
    svg.replaceChildren();
    const add = (name, attrs, text) => {
      const e = document.createElementNS(SVG, name);
      for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
      if (text !== undefined) e.textContent = text;
      svg.append(e);
      return e;
    };
    const demo = this.job?.method === 'demo-cho' || this.el.method.value === 'demo-cho';
    add('text', { x: 4, y: 10, class: 'axis-label' }, demo ? 't' : 'best estimated score');
    const axis = this.el.axis.value;  // 'iteration' or 'simulations'
    add('text', { x: w - 4, y: h - 4, 'text-anchor': 'end', class: 'axis-label' }, axis);
    add('rect', { x: m.l, y: m.t, width: w - m.l - m.r, height: h - m.t - m.b, class: 'frame' });
    const pts = this.points.filter((p) => Number.isFinite(p.value)).map((p) => ({ ...p, x: axis === 'simulations' ? p.simulations ?? 0 : p.iteration }));
    if (!pts.length) return;
    const maxX = Math.max(1, ...pts.map((p) => p.x)), maxY = Math.max(...pts.map((p) => p.value)) * 1.05 || 1;
    const minY = Math.min(0, ...pts.map((p) => p.value));
    const sx = (x) => m.l + (x / maxX) * (w - m.l - m.r), sy = (y) => h - m.b - ((y - minY) / (maxY - minY)) * (h - m.t - m.b);
    for (const v of [minY, (minY + maxY) / 2, maxY]) add('text', { x: m.l - 4, y: sy(v) + 4, 'text-anchor': 'end', class: 'tick' }, v.toPrecision(3));
    for (const x of xTicks(maxX)) add('text', { x: sx(x), y: h - m.b + 14, 'text-anchor': 'middle', class: 'tick' }, String(x));
    add('polyline', { points: pts.map((p) => `${sx(p.x)},${sy(p.value)}`).join(' '), class: 'curve' });
    for (const p of pts) {
      const chosen = demo && this.rewardIteration === p.iteration;
      const dot = add('circle', { cx: sx(p.x), cy: sy(p.value), r: chosen ? 6 : 3.5, class: chosen ? 'dot chosen' : 'dot', 'data-iteration': p.iteration });
      if (demo) dot.onclick = () => { this.rewardIteration = p.iteration; this.el.rewardToggle.checked = true; this.update(); };
    }
  }

  // "● S2 exploration (5)" and so on: the robots in each state at this tick, named and coloured
  // as the PFSM pictures name and colour the state.
  stateKey(states = [], names = new Map()) {
    const counts = new Map();
    for (const s of states) if (s >= 0) counts.set(s, (counts.get(s) ?? 0) + 1);
    return [...counts.keys()].sort((a, b) => a - b).flatMap((s) => {
      const key = document.createElement('span');
      key.className = `state-key state-${s % 4}`;
      return [' ', key, ` S${s}${names.has(s) ? ` ${names.get(s)}` : ''} (${counts.get(s)})`];
    });
  }

  // The best design in the design model and in pseudo-realities (docs/reality.md), on the
  // design's own run length: "may lose 73% on real robots (median 3,128 in 10 pseudo-realities
  // against 11,741)".
  async assessBest() {
    const best = this.best, realities = 10;
    const controller = best.fsm_config ? { fsm_config: best.fsm_config } : { weights: best.weights };
    const shown = () => (best.fsm_config ?? best.weights) === (this.best?.fsm_config ?? this.best?.weights);
    this.el.robustness.textContent = `assessing in ${realities} pseudo-realities...`;
    const progress = (used, planned) => {
      if (shown()) this.el.robustness.textContent = `assessing in ${realities} pseudo-realities: ${used} of ${planned} runs`;
    };
    const a = await this.assessController(controller, progress);
    if (!shown()) return;  // another design is shown now
    this.el.robustness.textContent = robustnessText(a);
  }

  // A controller of the shown job assessed in 10 pseudo-realities x 10 runs on the design's own
  // run length, from the form's seed.
  async assessController(controller, progress) {
    const length = this.job?.settings?.length_s;
    const started = await api.startAssessment({ arena_id: this.editor.arenaId, ...controller, realities: 10, runs: 10, seed: Number(this.el.seed.value),
                                                ...(length > 0 ? { length_s: length } : {}) });
    return this.assessmentEnd(started, progress);
  }

  // An assessment job's result: its progress from its topic as it comes, its end from the topic
  // or, should the socket be down, from polling.
  assessmentEnd(started, progress) {
    return new Promise((resolve, reject) => {
      let ended = false;
      const end = (view) => {
        if (ended || view.status === 'running') return;
        ended = true;
        clearInterval(poll);
        this.live.unsubscribe(started.topic);
        if (view.status === 'finished') resolve(view.result);
        else reject(new Error(`the assessment was ${view.status}${view.error ? `: ${view.error}` : ''}`));
      };
      this.live.subscribe(started.topic, (m) => {
        if (m.type === 'assessment.progress') progress(m.used, m.planned);
        if (m.type === 'assessment.status') {
          progress(m.progress.used, m.progress.planned);
          end(m);
        }
      });
      const poll = setInterval(() => api.assessment(started.id).then(end, (e) => { if (!ended) { ended = true; clearInterval(poll); reject(e); } }), 2000);
    });
  }

  async simulateBest() {
    const result = await api.simulate({ arena_id: this.editor.arenaId, fsm_config: this.best.fsm_config, seed: Number(this.el.seed.value), trace: true });
    const ticks = result.trace.ticks;
    const names = stateNames(this.best.fsm_config);
    // Each robot with the PFSM state it is in at that tick: playback colours them by it.
    const toRobots = (tick) => tick.poses.map(([x, y, h], r) => ({ position: [x, y], heading_deg: h, state: tick.states?.[r] }));
    const score = result.runs[0].score;
    this.notify(`Run of the best design: score ${score === null || score === undefined ? '(no objective)' : score}. Playing it back.`, 'info');
    const started = performance.now(), speed = 10 * result.trace.ticks_per_second;  // ten times real time
    const step = () => {
      const k = Math.min(ticks.length - 1, Math.floor(((performance.now() - started) / 1000) * speed));
      this.editor.playback = toRobots(ticks[k]);
      this.editor.render();
      this.el.playback.replaceChildren(`playback ${(k / result.trace.ticks_per_second).toFixed(1)} s, robots by state:`, ...this.stateKey(ticks[k].states, names));
      if (k < ticks.length - 1) requestAnimationFrame(step);
      else this.el.playback.textContent = `played ${(ticks.length / result.trace.ticks_per_second).toFixed(0)} s (the robots stay shown; Escape clears)`;
    };
    requestAnimationFrame(step);
  }
}
