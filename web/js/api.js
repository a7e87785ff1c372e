// The studio's REST API (docs/api.md) as async functions. Every failure becomes an ApiError
// carrying the server's code, message, path and problems.
export class ApiError extends Error {
  constructor(status, error = {}) {
    super(error.message ?? `HTTP ${status}`);
    this.status = status;
    this.code = error.code ?? 'network';
    this.path = error.path ?? '';
    this.problems = error.problems ?? [];
    this.currentRevision = error.current_revision;
  }
}

const token = new URLSearchParams(location.search).get('token');
export const clientId = `editor-${Math.random().toString(36).slice(2, 10)}`;

export async function request(method, path, { body, revision, raw = false } = {}) {
  const headers = { 'X-Client-Id': clientId };
  if (token) headers.Authorization = `Bearer ${token}`;
  if (revision !== undefined) headers['If-Match'] = `"${revision}"`;
  let payload;
  if (body !== undefined) {
    payload = typeof body === 'string' ? body : JSON.stringify(body);
    headers['Content-Type'] = 'application/json';
  }
  let response;
  try {
    response = await fetch(`/api/v1${path}`, { method, headers, body: payload });
  } catch (e) {
    throw new ApiError(0, { code: 'network', message: `the studio server does not answer (${e.message})` });
  }
  if (raw && response.ok) return response;
  const data = await response.json().catch(() => null);
  if (!response.ok) throw new ApiError(response.status, data?.error);
  return data;
}

export const api = {
  info: () => request('GET', '/info'),
  presets: () => request('GET', '/presets'),
  arenas: () => request('GET', '/arenas'),
  arena: (id) => request('GET', `/arenas/${id}`),
  createArena: (body) => request('POST', '/arenas', { body }),
  importFile: (text) => request('POST', '/import', { body: text }),
  replaceArena: (id, revision, doc) => request('PUT', `/arenas/${id}`, { body: doc, revision }),
  deleteArena: (id, revision) => request('DELETE', `/arenas/${id}`, { revision }),
  exportArgos: async (id) => (await request('GET', `/arenas/${id}/export.argos`, { raw: true })).text(),
  simulate: (body) => request('POST', '/simulate', { body }),
  assess: (body) => request('POST', '/assess', { body }),
  startAssessment: (body) => request('POST', '/assessments', { body }),
  assessment: (id) => request('GET', `/assessments/${id}`),
  portfolio: (jobId, size) => request('GET', `/jobs/${jobId}/portfolio?size=${size}`),
  createJob: (body) => request('POST', '/jobs', { body }),
  jobs: (arenaId) => request('GET', `/jobs?arena_id=${arenaId}`),
  job: (id) => request('GET', `/jobs/${id}`),
  jobResult: (id) => request('GET', `/jobs/${id}/result`),
  cancelJob: (id) => request('POST', `/jobs/${id}/cancel`, { body: {} }),
  restartJob: (id) => request('POST', `/jobs/${id}/restart`, { body: {} }),
  saveBuild: (id, name) => request('POST', `/arenas/${id}/builds`, { body: { name } }),
};

export function withToken(url) {
  if (!token) return url;
  return `${url}${url.includes('?') ? '&' : '?'}token=${encodeURIComponent(token)}`;
}
