// An experiment job in the design panel: each finished design as a row (its method, number,
// score on the objective and simulations, its controller a click from the clipboard), the
// notched box plots of the scores per method and the Demonstration-Cho designs' t-curves, both
// drawn by the server from the designs so far, and the experiment.json to download.
import { withToken } from './api.js';
import { METHOD_TITLES } from './job_text.js';

const count = (n) => Number(n).toLocaleString('en-US');

export class ExperimentView {
  constructor(elements, notify) {
    this.el = elements;
    this.notify = notify;
    this.designs = [];
  }

  reset() { this.designs = []; }

  // A job.event of an experiment job: one finished design (seq: its place in the job's history).
  add(seq, design) {
    if (this.designs.some((d) => d.seq === seq)) return;
    this.designs.push({ seq, ...design });
    this.designs.sort((a, b) => a.seq - b.seq);
  }

  update(job, axis) {
    const shown = job?.method === 'experiment';
    this.el.section.hidden = !shown;
    if (!shown) return;
    this.renderTable();
    const some = this.designs.length > 0;
    // The pictures change with every design: the count in the address fetches the new one.
    const picture = (img, path, visible) => {
      img.hidden = !visible;
      if (!visible) return;
      const url = (size) => withToken(`/api/v1/jobs/${job.id}/${path}width=${size}&height=${Math.round(size * 0.75)}&v=${this.designs.length}`);
      if (img.dataset.src !== url(520)) {
        img.dataset.src = url(520);
        img.src = url(520);
      }
      img.dataset.large = url(1040);
    };
    picture(this.el.boxplot, 'boxplot.png?', some);
    const curves = this.designs.some((d) => d.t_curve?.length);
    picture(this.el.tcurves, `tplot.png?x=${axis === 'simulations' ? 'simulations' : 'iterations'}&`, curves);
    this.el.file.hidden = !some;
    this.el.file.href = withToken(`/api/v1/jobs/${job.id}/result`);
    this.el.file.download = `experiment-job-${job.id}.json`;
  }

  renderTable() {
    const body = this.el.table.tBodies[0];
    body.replaceChildren(...this.designs.map((d) => {
      const row = document.createElement('tr');
      const cell = (text, number) => {
        const td = document.createElement('td');
        td.textContent = text;
        if (number) td.className = 'number';
        row.append(td);
      };
      cell(METHOD_TITLES[d.method] ?? d.method);
      cell(String(d.design), true);
      cell(Number(d.score).toFixed(1), true);
      cell(count(d.runs ?? 0), true);
      const copy = document.createElement('button');
      copy.type = 'button';
      copy.textContent = 'Copy';
      copy.title = `Copy design ${d.design}'s controller (${d.method === 'evostick' ? 'EvoStick\'s weights' : 'an AutoMoDe --fsm-config'})`;
      copy.onclick = () => navigator.clipboard.writeText(d.controller)
        .then(() => this.notify(`The controller of ${METHOD_TITLES[d.method] ?? d.method} design ${d.design} is on the clipboard.`))
        .catch(() => this.notify('The clipboard is not available here (an insecure origin): the controllers are in experiment.json.', 'error'));
      const td = document.createElement('td');
      td.append(copy);
      row.append(td);
      return row;
    }));
    this.el.table.hidden = !this.designs.length;
  }
}
