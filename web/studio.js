// The studio's start page: the stored arenas and jobs, new arenas from a preset or a file.
// Talks only to this server's REST API (docs/api.md).
const api = (path, options = {}) => fetch(`/api/v1${path}`, options).then(async (response) => {
  const body = await response.json().catch(() => null);
  if (!response.ok) throw new Error(body?.error?.message ?? `HTTP ${response.status}`);
  return body;
});

const message = document.querySelector('#message');
const say = (text, isError = false) => { message.textContent = text; message.className = isError ? 'error' : ''; };

function cell(row, content) {
  const td = row.insertCell();
  if (content instanceof Node) td.append(content); else td.textContent = content;
  return td;
}

function link(text, href, download) {
  const a = document.createElement('a');
  a.textContent = text;
  a.href = href;
  if (download) a.download = download;
  return a;
}

async function showArenas() {
  const { arenas } = await api('/arenas');
  const body = document.querySelector('#arenas tbody');
  body.replaceChildren();
  for (const arena of arenas) {
    const row = body.insertRow();
    cell(row, String(arena.id));
    cell(row, arena.name);
    cell(row, String(arena.revision));
    cell(row, arena.updated_at.replace('T', ' ').slice(0, 19));
    const errors = arena.problems?.filter((p) => p.severity === 'error').length ?? 0;
    cell(row, errors ? `${errors} error(s)` : 'none');
    const actions = document.createElement('span');
    actions.append(link('.argos', `/api/v1/arenas/${arena.id}/export.argos`, `arena-${arena.id}.argos`), ' ',
      link('.json', `/api/v1/arenas/${arena.id}/export.json`, `arena-${arena.id}.json`), ' ');
    const remove = document.createElement('button');
    remove.textContent = 'Delete';
    remove.onclick = async () => {
      try {
        await api(`/arenas/${arena.id}`, { method: 'DELETE', headers: { 'If-Match': `"${arena.revision}"` } });
        say(`Deleted arena ${arena.id}.`);
      } catch (e) { say(e.message, true); }
      refresh();
    };
    actions.append(remove);
    cell(row, actions);
  }
}

async function showJobs() {
  const { jobs } = await api('/jobs');
  const body = document.querySelector('#jobs tbody');
  body.replaceChildren();
  for (const job of jobs) {
    const row = body.insertRow();
    cell(row, String(job.id));
    cell(row, job.method);
    cell(row, String(job.arena_id));
    cell(row, job.status + (job.error ? ` (${job.error})` : ''));
    cell(row, job.progress.planned ? `${job.progress.used} / ${job.progress.planned} runs` : '');
    cell(row, job.status === 'queued' || job.status === 'running' ? '' : link('result', `/api/v1/jobs/${job.id}/result`));
  }
}

const refresh = () => Promise.all([showArenas(), showJobs()]).catch((e) => say(e.message, true));

async function start() {
  const info = await api('/info');
  document.querySelector('#server-info').textContent = `version ${info.version}`;
  const { presets } = await api('/presets');
  const select = document.querySelector('#preset');
  for (const p of presets) select.add(new Option(`${p.key.toUpperCase()}: ${p.title}`, p.key));
  document.querySelector('#create-form').onsubmit = async (event) => {
    event.preventDefault();
    try {
      const body = select.value ? { preset: select.value } : {};
      const arena = await api('/arenas', { method: 'POST', headers: { 'Content-Type': 'application/json' }, body: JSON.stringify(body) });
      say(`Created arena ${arena.id} (${arena.name}).`);
    } catch (e) { say(e.message, true); }
    refresh();
  };
  document.querySelector('#import-file').onchange = async (event) => {
    const file = event.target.files[0];
    if (!file) return;
    try {
      const arena = await api('/import', { method: 'POST', body: await file.text() });
      say(`Imported ${file.name} as arena ${arena.id}.`);
    } catch (e) { say(`${file.name}: ${e.message}`, true); }
    event.target.value = '';
    refresh();
  };
  refresh();
}

start().catch((e) => say(`The studio server does not answer: ${e.message}`, true));
