// The open arena's design jobs, newest first, each with its method, settings, progress and why
// it ended. A click opens one in the design panel.
import { api } from './api.js';
import { METHOD_TITLES, jobSummary, settingsText } from './job_text.js';

export class JobList {
  constructor(list, onOpen) {
    this.list = list;
    this.onOpen = onOpen;
    this.jobs = [];
    this.shown = null;
  }

  async load(arenaId) {
    this.arenaId = arenaId;
    this.jobs = arenaId ? (await api.jobs(arenaId)).jobs : [];
    this.render();
    return this.jobs;
  }

  // A job's new status (or a new job of this arena), newest first.
  update(job) {
    if (job.arena_id !== this.arenaId) return;
    const k = this.jobs.findIndex((j) => j.id === job.id);
    if (k >= 0) this.jobs[k] = { ...this.jobs[k], ...job };
    else this.jobs.unshift(job);
    this.jobs.sort((a, b) => b.id - a.id);
    this.render();
  }

  show(id) {
    this.shown = id;
    this.render();
  }

  render() {
    this.list.replaceChildren();
    if (!this.jobs.length) {
      const empty = document.createElement('li');
      empty.className = 'hint';
      empty.textContent = this.arenaId ? 'No design of this arena yet: choose a method and press Start.' : '';
      this.list.append(empty);
      return;
    }
    for (const job of this.jobs) {
      const item = document.createElement('li');
      item.dataset.job = job.id;
      item.tabIndex = 0;
      if (job.id === this.shown) item.setAttribute('aria-current', 'true');
      const title = document.createElement('strong');
      title.textContent = `job ${job.id}: ${METHOD_TITLES[job.method] ?? job.method}`;
      const detail = document.createElement('span');
      detail.textContent = ` · ${settingsText(job)} · ${jobSummary(job)}`;
      item.append(title, detail);
      item.onclick = () => this.onOpen(job);
      item.onkeydown = (e) => { if (e.key === 'Enter') this.onOpen(job); };
      this.list.append(item);
    }
  }
}
