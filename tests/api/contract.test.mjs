// The REST API against docs/openapi.yaml: a real `studio serve` (port 0, its own store) is
// driven through every described operation, and each answer must be one the description
// gives -- its status listed for the operation, its content type, and a JSON body valid under
// the status's schema (ajv, JSON Schema 2020-12 as OpenAPI 3.1 uses). The server's own list
// of routes (GET /api/v1/info) must equal the description's operations, so a route added
// without its description, or a description left after its route, fails here.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import Ajv2020 from 'ajv/dist/2020.js';
import addFormats from 'ajv-formats';
import YAML from 'yaml';

import { sourceDir, startStudio } from '../support/studio_server.mjs';
const specText = readFileSync(join(sourceDir, 'docs/openapi.yaml'), 'utf8');
const spec = YAML.parse(specText);
const methods = ['get', 'post', 'put', 'patch', 'delete'];

// ---------------------------------------------------------------- the description

// The description's schemas as the $defs of one schema with an $id, so that the schemas of
// any operation refer to them there.
function withComponentsId(node) {
  if (Array.isArray(node)) return node.map(withComponentsId);
  if (node && typeof node === 'object') {
    const out = {};
    for (const [key, value] of Object.entries(node))
      out[key] = key === '$ref' && typeof value === 'string' ? value.replace(/^#\/components\/schemas\//, 'openapi#/$defs/') : withComponentsId(value);
    return out;
  }
  return node;
}
const ajv = new Ajv2020({ strict: true, strictTypes: false, allErrors: true });
addFormats(ajv);
ajv.addSchema({ $id: 'openapi', $defs: withComponentsId(spec.components.schemas) });

function resolve(node) {
  while (node && node.$ref) node = node.$ref.replace(/^#\//, '').split('/').reduce((at, key) => at[key], spec);
  return node;
}

// Each operation: its method, path template, a regular expression of its concrete paths.
const operations = [];
for (const [path, item] of Object.entries(spec.paths)) {
  for (const method of methods) {
    if (!item[method]) continue;
    const pattern = new RegExp('^' + path.replace(/\./g, '\\.').replace(/\{[a-z_]+\}/g, '([^/]+)') + '$');
    operations.push({ method: method.toUpperCase(), path, pattern, operation: item[method], seen: new Set() });
  }
}
// Concrete paths first, as OpenAPI matches them (/revisions before /{collection}).
operations.sort((a, b) => (a.path.match(/\{/g) ?? []).length - (b.path.match(/\{/g) ?? []).length);
const validators = new Map();
function validatorFor(schema) {
  const key = JSON.stringify(schema);
  if (!validators.has(key)) validators.set(key, ajv.compile(withComponentsId(schema)));
  return validators.get(key);
}

// Checks one answer against the description; returns its body (parsed when JSON).
function checkAnswer(method, url, status, contentType, text) {
  const path = new URL(url).pathname;
  const op = operations.find((o) => o.method === method && o.pattern.test(path));
  assert.ok(op, `${method} ${path} is not described in docs/openapi.yaml`);
  const response = resolve(op.operation.responses[String(status)]);
  assert.ok(response, `${method} ${op.path} answered ${status}, which docs/openapi.yaml does not list for it (${text.slice(0, 300)})`);
  op.seen.add(status);
  const media = (contentType ?? '').split(';')[0].trim();
  const content = response.content ?? {};
  if (Object.keys(content).length === 0) return text;
  assert.ok(content[media], `${method} ${op.path} ${status} came as '${media}', described as ${Object.keys(content).join(', ')}`);
  if (media !== 'application/json') return text;
  const body = JSON.parse(text);
  const validate = validatorFor(content[media].schema);
  assert.ok(validate(body), `${method} ${op.path} ${status}: the body does not match its schema: ${ajv.errorsText(validate.errors)}\n${text.slice(0, 600)}`);
  return body;
}

// ---------------------------------------------------------------- a server

async function startServer(extra = []) {
  const server = await startStudio(extra, 1);
  const base = `${server.base}/api/v1`;
  return {
    // A request whose answer is checked against the description; `expect` is the status wanted.
    async call(method, path, { body, raw, headers = {}, expect } = {}) {
      const url = base + path;
      const response = await fetch(url, { method, headers, body: raw ?? (body === undefined ? (method === 'GET' ? undefined : '') : JSON.stringify(body)) });
      const text = Buffer.from(await response.arrayBuffer()).toString(response.headers.get('content-type')?.startsWith('image/') ? 'latin1' : 'utf8');
      const parsed = checkAnswer(method, url, response.status, response.headers.get('content-type'), text);
      if (expect !== undefined) assert.equal(response.status, expect, `${method} ${path}: ${text.slice(0, 400)}`);
      return { status: response.status, body: parsed, headers: response.headers, text };
    },
    stop: () => server.stop(),
  };
}

let server;
before(async () => { server = await startServer(); });
after(async () => { await server?.stop(); });

const match = (revision) => ({ 'If-Match': `"${revision}"` });

// ---------------------------------------------------------------- the operations

test('the server has exactly the routes docs/openapi.yaml describes, and serves the description', async () => {
  const info = await server.call('GET', '/info', { expect: 200 });
  const served = info.body.routes.map((r) => `${r.method} ${r.path}`).sort();
  const described = operations.map((o) => `${o.method} ${o.path}`).sort();
  assert.deepEqual(served.filter((r) => !described.includes(r)), [], 'routes of the server that docs/openapi.yaml does not describe');
  assert.deepEqual(described.filter((r) => !served.includes(r)), [], 'operations docs/openapi.yaml describes that the server does not have');
  const yaml = await server.call('GET', '/openapi.yaml', { expect: 200 });
  assert.equal(yaml.text, specText);
  await server.call('GET', '/presets', { expect: 200 });
});

test('arenas: create, read, replace, patch, revisions, files, builds, import, delete, and their refusals', async () => {
  const aac = await server.call('POST', '/arenas', { body: { preset: 'aac' }, expect: 201 });
  const id = aac.body.id;
  assert.equal(aac.headers.get('etag'), '"1"');
  await server.call('POST', '/arenas', { body: {}, expect: 201 });
  await server.call('POST', '/arenas', { body: { preset: 'atlantis' }, expect: 404 });
  await server.call('POST', '/arenas', { raw: '{"preset": ', expect: 400 });
  await server.call('POST', '/arenas', { body: { arena: { format: 'x' } }, expect: 422 });
  await server.call('POST', '/arenas', { body: { arena: aac.body.arena, name: 'copy' }, expect: 201 });
  await server.call('POST', '/arenas', { body: aac.body.arena, expect: 201 });
  await server.call('GET', '/arenas', { expect: 200 });
  await server.call('GET', `/arenas/${id}`, { expect: 200 });
  await server.call('GET', '/arenas/999999', { expect: 404 });

  await server.call('PUT', `/arenas/${id}`, { body: aac.body.arena, expect: 428 });
  await server.call('PUT', `/arenas/${id}`, { body: aac.body.arena, headers: match('x'), expect: 400 });
  const replaced = await server.call('PUT', `/arenas/${id}`, { body: aac.body.arena, headers: match(1), expect: 200 });
  await server.call('PUT', `/arenas/${id}`, { body: aac.body.arena, headers: match(1), expect: 409 });
  await server.call('PUT', `/arenas/${id}`, { body: {}, headers: match(replaced.body.revision), expect: 422 });
  const patched = await server.call('PATCH', `/arenas/${id}?revision=${replaced.body.revision}`, { body: { mission: { robots: 20, length_s: 4 } }, expect: 200 });
  await server.call('PATCH', `/arenas/${id}`, { raw: '{"mission": {"length_s": 1e400}}', headers: match(patched.body.revision), expect: 422 });
  await server.call('PATCH', '/arenas/999999', { body: {}, headers: match(1), expect: 404 });

  await server.call('GET', `/arenas/${id}/revisions`, { expect: 200 });
  await server.call('GET', `/arenas/${id}/revisions/1`, { expect: 200 });
  await server.call('GET', `/arenas/${id}/revisions/99`, { expect: 404 });
  await server.call('GET', '/arenas/999999/revisions', { expect: 404 });

  const argos = await server.call('GET', `/arenas/${id}/export.argos?fsm_config=${encodeURIComponent('--nstates 1 --s0 0 --rwm0 50')}`, { expect: 200 });
  assert.match(argos.text, /^<\?xml/);
  await server.call('GET', `/arenas/${id}/export.argos?fsm_config=--nstates%20zero`, { expect: 422 });
  await server.call('GET', '/arenas/999999/export.argos', { expect: 404 });
  await server.call('GET', `/arenas/${id}/export.json`, { expect: 200 });
  await server.call('GET', '/arenas/999999/export.json', { expect: 404 });

  const build = await server.call('POST', `/arenas/${id}/builds`, { body: { name: 'contract_arena' }, expect: 201 });
  await server.call('POST', `/arenas/${id}/builds`, { body: { name: '.hidden' }, expect: 422 });
  await server.call('POST', '/arenas/999999/builds', { body: { name: 'x' }, expect: 404 });
  await server.call('GET', '/builds', { expect: 200 });
  await server.call('GET', build.body.url.replace('/api/v1', ''), { expect: 200 });
  await server.call('GET', '/builds/nothing_here.argos', { expect: 404 });

  const imported = await server.call('POST', '/import', { raw: argos.text, expect: 201 });
  await server.call('POST', '/import', { raw: JSON.stringify(aac.body.arena), expect: 201 });
  await server.call('POST', '/import', { raw: '', expect: 400 });
  await server.call('POST', '/import', { raw: '<argos-configuration><arena size="x"/>', expect: 422 });

  await server.call('DELETE', `/arenas/${imported.body.id}`, { expect: 428 });
  await server.call('DELETE', `/arenas/${imported.body.id}`, { headers: match(2), expect: 409 });
  await server.call('DELETE', `/arenas/${imported.body.id}`, { headers: match(1), expect: 200 });
  await server.call('DELETE', `/arenas/${imported.body.id}`, { headers: match(1), expect: 404 });
});

test('elements: add, replace, patch and delete in every collection, and their refusals', async () => {
  const arena = await server.call('POST', '/arenas', { body: { preset: 'aac' }, expect: 201 });
  const id = arena.body.id;
  let revision = arena.body.revision;
  const elements = {
    patches: [{ kind: 'disk', center: [0.5, 0], diameter: 0.3, color: 'black' }, { center: [0.4, 0.1] }],
    spawns: [{ kind: 'quad', center: [0, 0], width: 0.5, height: 0.5, orientation_deg: 0 }, { width: 0.6 }],
    obstacles: [{ center: [0.3, 0], length: 0.5, orientation_deg: 90, thickness: 0.01, height: 0.08 }, { length: 0.4 }],
    lights: [{ position: [0, 1.5], height: 0.4, intensity: 2 }, { intensity: 1 }],
    demonstrations: [{ name: 'one', robots: arena.body.arena.demonstrations[0].robots }, { name: 'renamed' }],
  };
  for (const [collection, [element, change]] of Object.entries(elements)) {
    const added = await server.call('POST', `/arenas/${id}/${collection}`, { body: element, headers: match(revision), expect: 201 });
    const elementId = added.body.element.id;
    const replaced = await server.call('PUT', `/arenas/${id}/${collection}/${elementId}`, { body: element, headers: match(added.body.revision), expect: 200 });
    const patched = await server.call('PATCH', `/arenas/${id}/${collection}/${elementId}`, { body: change, headers: match(replaced.body.revision), expect: 200 });
    const deleted = await server.call('DELETE', `/arenas/${id}/${collection}/${elementId}`, { headers: match(patched.body.revision), expect: 200 });
    revision = deleted.body.revision;
  }
  await server.call('POST', `/arenas/${id}/patches`, { body: { kind: 'disk', center: [0, 0], diameter: -1, color: 'black' }, headers: match(revision), expect: 422 });
  await server.call('POST', `/arenas/${id}/patches`, { body: { kind: 'disk', center: [0, 0], diameter: 0.2, color: 'blue' }, headers: match(revision), expect: 422 });
  await server.call('POST', `/arenas/${id}/robots`, { body: {}, headers: match(revision), expect: 404 });
  await server.call('POST', `/arenas/${id}/patches`, { body: elements.patches[0], headers: match(revision - 1), expect: 409 });
  await server.call('POST', `/arenas/${id}/patches`, { body: elements.patches[0], expect: 428 });
  await server.call('PUT', `/arenas/${id}/patches/999`, { body: elements.patches[0], headers: match(revision), expect: 404 });
  await server.call('PATCH', `/arenas/${id}/lights/999`, { body: {}, headers: match(revision), expect: 404 });
  await server.call('DELETE', `/arenas/${id}/spawns/999`, { headers: match(revision), expect: 404 });
  await server.call('PATCH', `/arenas/${id}/patches/1`, { raw: '[1]', headers: match(revision), expect: 400 });
});

test('pictures, simulations and design jobs, and their refusals', async () => {
  const arena = await server.call('POST', '/arenas', { body: { preset: 'aac' }, expect: 201 });
  const id = arena.body.id;
  const short = await server.call('PATCH', `/arenas/${id}`, { body: { mission: { length_s: 3 } }, headers: match(1), expect: 200 });
  const png = await server.call('GET', `/arenas/${id}/snapshot.png?width=200&height=200&demo=1&ids=1`, { expect: 200 });
  assert.equal(png.text.slice(1, 4), 'PNG');
  await server.call('GET', `/arenas/${id}/snapshot.png?revision=1`, { expect: 200 });
  await server.call('GET', `/arenas/${id}/snapshot.png?width=1`, { expect: 422 });
  await server.call('GET', `/arenas/${id}/snapshot.png?demo=99`, { expect: 422 });
  await server.call('GET', '/arenas/999999/snapshot.png', { expect: 404 });

  const explore = '--nstates 1 --s0 0 --rwm0 50';
  await server.call('POST', '/simulate', { body: { arena_id: id, fsm_config: explore, runs: 2, seed: 3 }, expect: 200 });
  await server.call('POST', '/simulate', { body: { arena: short.body.arena, fsm_config: explore, length_s: 0.5, robots: 3, trace: true }, expect: 200 });
  const unscored = structuredClone(short.body.arena);
  unscored.mission.objective = '';
  const free = await server.call('POST', '/simulate', { body: { arena: unscored, fsm_config: explore, length_s: 0.5 }, expect: 200 });
  assert.equal(free.body.runs[0].score, undefined);
  // An arena with a demonstrated flow: each run counts its trips, and an item is a trip on Foraging.
  const foraging = await server.call('POST', '/arenas', { body: { preset: 'foraging' }, expect: 201 });
  const trips = await server.call('POST', '/simulate', { body: { arena_id: foraging.body.id, fsm_config: explore, length_s: 60, seed: 2 }, expect: 200 });
  assert.equal(trips.body.runs[0].trips.length, 1);
  assert.equal(trips.body.runs[0].trips[0], trips.body.runs[0].score);
  await server.call('POST', '/simulate', { body: { arena_id: id }, expect: 422 });
  await server.call('POST', '/simulate', { body: { arena_id: id, fsm_config: explore, runs: 1000 }, expect: 422 });
  await server.call('POST', '/simulate', { raw: '{"arena_id": 1,', expect: 400 });
  // A controller assessed in pseudo-realities: the same seeds, the drop, a model refused at its field.
  const assessed = await server.call('POST', '/assess', { body: { arena_id: id, fsm_config: explore, realities: 2, runs: 2, length_s: 5 }, expect: 200 });
  assert.equal(assessed.body.pseudo_realities.length, 2);
  assert.equal(assessed.body.design_model.scores.length, 2);
  assert.equal(typeof assessed.body.pseudo_realities[0].parameters.rab_loss, 'number');
  const fixed = { format: 'swarm-mission-studio/reality-model', version: 1, parameters: {} };
  const same = await server.call('POST', '/assess', { body: { arena_id: id, fsm_config: explore, realities: 1, runs: 2, length_s: 5, model: fixed }, expect: 200 });
  assert.deepEqual(same.body.pseudo_realities[0].scores, same.body.design_model.scores);
  assert.equal(same.body.drop, 0);
  const wrong = { format: 'swarm-mission-studio/reality-model', version: 1, parameters: { rab_loss: { low: 0.9, high: 0.8 } } };
  const refused = await server.call('POST', '/assess', { body: { arena_id: id, fsm_config: explore, model: wrong }, expect: 422 });
  assert.equal(refused.body.error.path, '/model/parameters/rab_loss');
  await server.call('POST', '/assess', { body: { arena_id: id, fsm_config: explore, realities: 1000, runs: 100 }, expect: 422 });
  await server.call('POST', '/assess', { body: { arena_id: id }, expect: 422 });
  // The same as a job: checked at once, then its progress and result.
  const started = await server.call('POST', '/assessments', { body: { arena_id: id, fsm_config: explore, realities: 2, runs: 2, length_s: 5 }, expect: 202 });
  assert.equal(started.body.topic, `assessment:${started.body.id}`);
  assert.equal(started.body.progress.planned, 6);
  let assessment = started;
  for (let k = 0; k < 300 && assessment.body.status === 'running'; k += 1) {
    await new Promise((done) => setTimeout(done, 50));
    assessment = await server.call('GET', `/assessments/${started.body.id}`, { expect: 200 });
  }
  assert.equal(assessment.body.status, 'finished');
  assert.deepEqual(assessment.body.result.design_model.scores, assessed.body.design_model.scores);
  await server.call('POST', `/assessments/${started.body.id}/cancel`, { expect: 409 });
  await server.call('GET', '/assessments/999999', { expect: 404 });
  const lengthy = await server.call('POST', '/assessments', { body: { arena_id: id, fsm_config: explore, realities: 50, runs: 100 }, expect: 202 });
  await server.call('POST', `/assessments/${lengthy.body.id}/cancel`, { expect: 202 });
  let stopped = lengthy;
  for (let k = 0; k < 300 && stopped.body.status === 'running'; k += 1) {
    await new Promise((done) => setTimeout(done, 50));
    stopped = await server.call('GET', `/assessments/${lengthy.body.id}`, { expect: 200 });
  }
  assert.equal(stopped.body.status, 'cancelled');
  assert.ok(stopped.body.progress.used < stopped.body.progress.planned);
  await server.call('POST', '/assessments', { body: { arena_id: id, fsm_config: explore, realities: 'ten' }, expect: 422 });

  await server.call('POST', '/jobs', { body: { method: 'magic', arena_id: id }, expect: 422 });
  await server.call('POST', '/jobs', { body: { method: 'demo-cho', arena_id: id, warm_start: 'fresh' }, expect: 422 });
  await server.call('GET', '/jobs/999999', { expect: 404 });
  const demo = await server.call('POST', '/jobs', { body: { method: 'demo-cho', arena_id: id, iterations: 2, budget: 120, evaluate: 2, restarts: 2, robust: true }, expect: 202 });
  const jobId = demo.body.id;
  let job = demo;
  for (let k = 0; k < 600 && !['finished', 'failed'].includes(job.body.status); k += 1) {
    await new Promise((done) => setTimeout(done, 100));
    job = await server.call('GET', `/jobs/${jobId}`, { expect: 200 });
  }
  assert.equal(job.body.status, 'finished', JSON.stringify(job.body).slice(0, 400));
  assert.equal(job.body.settings.restarts, 2);
  assert.equal(job.body.settings.robust, true);
  assert.match((await server.call('GET', `/jobs/${jobId}/result`, { expect: 200 })).body.robust.reality_digest, /^[0-9a-f]{16}$/);
  await server.call('GET', '/jobs', { expect: 200 });
  const listed = await server.call('GET', `/jobs?arena_id=${id}`, { expect: 200 });
  assert.equal(listed.body.jobs.find((j) => j.id === jobId).ending.end, job.body.ending.end);
  await server.call('GET', '/jobs?arena_id=0', { expect: 422 });
  assert.match(await server.call('GET', `/jobs/${jobId}/export.argos`, { expect: 200 }).then((r) => r.body), /<argos-configuration/);
  await server.call('GET', `/jobs/${jobId}/result`, { expect: 200 });
  const portfolio = await server.call('GET', `/jobs/${jobId}/portfolio?size=2`, { expect: 200 });
  assert.ok(portfolio.body.designs.length >= 1 && portfolio.body.designs.length <= 2);
  assert.equal(portfolio.body.designs[0].distance, 0);
  await server.call('GET', `/jobs/${jobId}/portfolio?size=0`, { expect: 422 });
  await server.call('GET', `/jobs/${jobId}/tplot.png?x=simulations&width=300&height=200`, { expect: 200 });
  await server.call('GET', `/jobs/${jobId}/tplot.png?x=seconds`, { expect: 422 });
  await server.call('GET', `/jobs/${jobId}/fsm.png`, { expect: 200 });
  await server.call('GET', `/jobs/${jobId}/fsm.png?simplify=1&usage=1&runs=2&width=300&height=240`, { expect: 200 });
  await server.call('GET', `/jobs/${jobId}/fsm.png?usage=1&runs=500`, { expect: 422 });
  await server.call('GET', `/jobs/${jobId}/reward.png?iteration=1&width=300&height=240`, { expect: 200 });
  await server.call('GET', `/jobs/${jobId}/reward.png?iteration=99`, { expect: 422 });
  await server.call('POST', `/jobs/${jobId}/restart`, { expect: 409 });
  await server.call('GET', '/jobs/999999/result', { expect: 404 });
  await server.call('GET', '/jobs/999999/tplot.png', { expect: 404 });
  await server.call('GET', '/jobs/999999/fsm.png', { expect: 404 });
  await server.call('GET', '/jobs/999999/reward.png', { expect: 404 });
  await server.call('GET', `/jobs/${jobId}/boxplot.png`, { expect: 422 });
  await server.call('GET', '/jobs/999999/boxplot.png', { expect: 404 });

  // An experiment: one design of two methods, its designs as events, its experiment.json and box plots.
  await server.call('POST', '/jobs', { body: { method: 'experiment', arena_id: id, methods: ['chocolate', 'chocolate'] }, expect: 422 });
  await server.call('POST', '/jobs', { body: { method: 'chocolate', arena_id: id, designs: 2 }, expect: 422 });
  await server.call('POST', '/jobs', { body: { method: 'experiment', arena_id: id, robust: true }, expect: 422 });
  await server.call('POST', '/jobs', { body: { method: 'chocolate', arena_id: id, robust: 'yes' }, expect: 422 });
  const experiment = await server.call('POST', '/jobs', {
    body: { method: 'experiment', arena_id: id, designs: 1, methods: ['demo-cho', 'evostick'], budget: 120, iterations: 1, evaluation_runs: 2 }, expect: 202 });
  job = experiment;
  for (let k = 0; k < 600 && !['finished', 'failed'].includes(job.body.status); k += 1) {
    await new Promise((done) => setTimeout(done, 100));
    job = await server.call('GET', `/jobs/${experiment.body.id}`, { expect: 200 });
  }
  assert.equal(job.body.status, 'finished', JSON.stringify(job.body).slice(0, 400));
  assert.equal(job.body.ending.end, 'designs');
  assert.equal(job.body.events.length, 2);
  assert.equal((await server.call('GET', `/jobs/${experiment.body.id}/result`, { expect: 200 })).body.format, 'swarm-mission-studio/experiment');
  await server.call('GET', `/jobs/${experiment.body.id}/boxplot.png?width=400&height=300`, { expect: 200 });
  await server.call('GET', `/jobs/${experiment.body.id}/tplot.png`, { expect: 200 });
  await server.call('GET', `/jobs/${experiment.body.id}/fsm.png`, { expect: 422 });

  // A long job: nothing drawn or stored yet, then cancelled, restarted and cancelled again.
  const evo = await server.call('POST', '/jobs', { body: { method: 'evostick', arena_id: id, budget: 10000000 }, expect: 202 });
  await server.call('GET', `/jobs/${evo.body.id}/result`, { expect: 409 });
  await server.call('GET', `/jobs/${evo.body.id}/tplot.png`, { expect: 409 });
  const long = await server.call('POST', '/jobs', { body: { method: 'experiment', arena_id: id, methods: ['evostick'], budget: 10000000 }, expect: 202 });
  await server.call('GET', `/jobs/${long.body.id}/boxplot.png`, { expect: 409 });
  await server.call('POST', `/jobs/${long.body.id}/cancel`, { expect: 202 });
  await server.call('POST', `/jobs/${evo.body.id}/cancel`, { expect: 202 });
  for (let k = 0; k < 100 && (await server.call('GET', `/jobs/${evo.body.id}`)).body.status !== 'cancelled'; k += 1)
    await new Promise((done) => setTimeout(done, 100));
  await server.call('GET', `/jobs/${evo.body.id}/fsm.png`, { expect: 422 });
  await server.call('GET', `/jobs/${evo.body.id}/export.argos`, { expect: 422 });
  await server.call('GET', `/jobs/${evo.body.id}/reward.png`, { expect: 422 });
  const again = await server.call('POST', `/jobs/${evo.body.id}/restart`, { expect: 202 });
  assert.equal(again.body.restarted_from, evo.body.id);
  await server.call('POST', `/jobs/${again.body.id}/cancel`, { expect: 202 });
  await server.call('POST', '/jobs/999999/cancel', { expect: 404 });
  await server.call('POST', '/jobs/999999/restart', { expect: 404 });
});

test('a server with a token, a small body limit and a foreign page gets the described refusals', async () => {
  const guarded = await startServer(['--token', 'contract-secret', '--max-body', '2000']);
  try {
    await guarded.call('GET', '/info', { expect: 401 });
    await guarded.call('GET', '/arenas', { expect: 401 });
    const bearer = { Authorization: 'Bearer contract-secret' };
    await guarded.call('GET', '/info', { headers: bearer, expect: 200 });
    await guarded.call('POST', '/arenas', { body: { preset: 'aac' }, headers: { ...bearer, Origin: 'http://elsewhere.example' }, expect: 403 });
    await guarded.call('POST', '/arenas', { raw: JSON.stringify({ name: 'x'.repeat(5000) }), headers: bearer, expect: 413 });
  } finally {
    await guarded.stop();
  }
});

test('every described operation was exercised, and answered with success', () => {
  const missing = operations.filter((o) => ![...o.seen].some((s) => s >= 200 && s < 300)).map((o) => `${o.method} ${o.path}`);
  assert.deepEqual(missing, [], 'operations this test never saw succeed: exercise them above');
});
