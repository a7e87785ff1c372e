// A Demonstration-Cho job's most different good designs side by side (GET /jobs/ID/portfolio):
// a column per design with its iteration, t and how far its features are from those before it,
// then each one's score in the design model and in pseudo-reality as its assessment job ends,
// the best in pseudo-reality marked; each controller a click from the clipboard.
import { api } from './api.js';

const count = (n) => Math.round(n).toLocaleString('en-US');

export class PortfolioView {
  // assess(design) resolves to an assessment (POST /assessments' result) of design.fsm_config.
  constructor(elements, assess, notify) {
    this.el = elements;
    this.assess = assess;
    this.notify = notify;
    this.jobId = null;
    this.el.show.onclick = () => this.show().catch((e) => notify(e.message, 'error'));
  }

  update(job) {
    const shown = job?.method === 'demo-cho' && job.status !== 'queued' && (job.event_count ?? 0) > 0;
    this.el.section.hidden = !shown;
    if (job?.id !== this.jobId) {
      this.jobId = job?.id ?? null;
      this.el.table.replaceChildren();
      this.el.summary.textContent = '';
    }
  }

  async show() {
    const jobId = this.jobId;
    const size = Math.max(1, Math.min(6, Number(this.el.size.value) || 3));
    const portfolio = await api.portfolio(jobId, size);
    if (jobId !== this.jobId) return;
    const designs = portfolio.designs.map((d) => ({ ...d, assessment: null }));
    this.render(designs);
    this.el.summary.textContent = `${designs.length} design${designs.length === 1 ? '' : 's'}: assessing each in 10 pseudo-realities...`;
    // One at a time: the server runs two assessments at once, and the page's own button may want one.
    for (const d of designs) {
      d.assessment = await this.assess(d);
      if (jobId !== this.jobId) return;
      this.render(designs);
    }
    const best = designs.reduce((a, b) => (b.assessment.pseudo_reality_median > a.assessment.pseudo_reality_median ? b : a));
    this.el.summary.textContent = `the best in pseudo-reality: design ${designs.indexOf(best) + 1} (median ${count(best.assessment.pseudo_reality_median)}); ` +
      '10 pseudo-realities x 10 runs each';
  }

  render(designs) {
    const row = (head, cells) => {
      const tr = document.createElement('tr');
      const th = document.createElement('th');
      th.textContent = head;
      tr.append(th, ...cells.map((c) => {
        const td = document.createElement('td');
        td.append(c);
        return td;
      }));
      return tr;
    };
    const assessed = (d, value) => (d.assessment ? value(d.assessment) : '...');
    const drop = (a) => `${count(a.drop)}${a.design_model.median !== 0 ? ` (${Math.round((100 * a.drop) / Math.abs(a.design_model.median))}%)` : ''}`;
    const copies = designs.map((d, k) => {
      const button = document.createElement('button');
      button.type = 'button';
      button.textContent = 'Copy';
      button.title = `Copy design ${k + 1}'s --fsm-config`;
      button.onclick = () => navigator.clipboard?.writeText(d.fsm_config).then(() => this.notify(`Design ${k + 1}'s controller copied.`), () => this.notify(d.fsm_config));
      return button;
    });
    const best = designs.every((d) => d.assessment)
      ? designs.reduce((a, b) => (b.assessment.pseudo_reality_median > a.assessment.pseudo_reality_median ? b : a)) : null;
    this.el.table.replaceChildren(
      row('', designs.map((d, k) => `design ${k + 1}`)),
      row('iteration', designs.map((d) => String(d.iteration))),
      row('t', designs.map((d) => d.t.toFixed(3))),
      row('features apart', designs.map((d, k) => (k === 0 ? 'lowest t' : d.distance.toFixed(2)))),
      row('design model', designs.map((d) => assessed(d, (a) => count(a.design_model.median)))),
      row('pseudo-reality', designs.map((d) => assessed(d, (a) => count(a.pseudo_reality_median)))),
      row('drop', designs.map((d) => assessed(d, drop))),
      row('', copies),
    );
    if (best) this.el.table.rows[5].cells[designs.indexOf(best) + 1].classList.add('best');
  }
}
