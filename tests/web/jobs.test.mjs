// Design jobs belong to their arena and outlive the page: a reload, a second browser or the next
// day finds the running job (its t-plot replayed) and every finished one with its results.
import assert from 'node:assert/strict';
import { test } from 'node:test';
import { openStudio, withStudio } from './harness.mjs';

const studio = withStudio();

const newArena = async (body = {}) => (await studio.server.rest('POST', '/arenas', body)).body;
const artifacts = process.env.ARTIFACTS ?? '/tmp';
const status = (page) => page.textContent('#design-status');

async function jobEnded(id, timeout = 120000) {
  const end = Date.now() + timeout;
  for (;;) {
    const job = (await studio.server.rest('GET', `/jobs/${id}`)).body;
    if (!['queued', 'running'].includes(job.status)) return job;
    if (Date.now() > end) throw new Error(`job ${id} is still ${job.status}`);
    await new Promise((r) => setTimeout(r, 100));
  }
}

// A design long enough to be reloaded in the middle of (it is cancelled at the end).
const longDesign = { method: 'demo-cho', budget: 500, iterations: 20, protocol: 'thesis', length_s: 30, seed: 3 };

test('a reload in the middle of a design finds it running, its t-plot replayed and Cancel at hand; a second browser too', async () => {
  const { id } = await newArena({ preset: 'aac' });
  const page = await openStudio(studio.browser, studio.server, id);
  assert.equal(await status(page), 'no design yet');
  for (const [field, value] of Object.entries({ budget: 500, iterations: 20, length: 30, seed: 3 })) await page.fill(`#design-${field}`, String(value));
  await page.selectOption('#design-protocol', 'thesis');
  await page.click('#design-start');
  await page.waitForFunction(() => document.querySelectorAll('#tplot circle').length >= 1, null, { timeout: 60000 });
  const job = Number((await status(page)).match(/^job (\d+)/)[1]);
  await page.reload();
  await page.waitForSelector('body[data-ready="true"]');
  await page.waitForFunction(() => /^job \d+: running/.test(document.querySelector('#design-status').textContent), null, { timeout: 30000 });
  assert.match(await status(page), new RegExp(`^job ${job}: running, [\\d,]+ of [\\d,]+ runs planned`));
  await page.waitForFunction(() => document.querySelectorAll('#tplot circle').length >= 1);
  assert.equal(await page.isDisabled('#design-cancel'), false);
  assert.equal(await page.isDisabled('#design-start'), true);
  // The form kept what the user typed.
  assert.equal(await page.inputValue('#design-seed'), '3');
  assert.equal(await page.inputValue('#design-iterations'), '20');
  const listed = page.locator(`#jobs li[data-job="${job}"]`);
  assert.equal(await listed.getAttribute('aria-current'), 'true');
  assert.match(await listed.textContent(), /Demonstration-Cho · 20 iterations × 500 runs, seed 3, thesis protocol, 30 s runs · running/);
  await page.screenshot({ path: `${artifacts}/job-after-reload.png` });

  const other = await openStudio(studio.browser, studio.server, id);
  await other.waitForFunction(() => /^job \d+: running/.test(document.querySelector('#design-status').textContent), null, { timeout: 30000 });
  assert.ok(await other.locator('#tplot circle').count() >= 1);
  await other.click('#design-cancel');
  await page.waitForFunction(() => /cancelled/.test(document.querySelector('#design-status').textContent), null, { timeout: 60000 });
  assert.equal(await page.isDisabled('#design-resume'), false);
  assert.deepEqual(page.errors, []);
  assert.deepEqual(other.errors, []);
  await other.context().close();
  await page.context().close();
});

test('a finished job opens with every result: t-plot, PFSM, controller, .argos; the arena lists its jobs', async () => {
  const { id } = await newArena({ preset: 'aac' });
  const first = (await studio.server.rest('POST', '/jobs', { method: 'demo-cho', arena_id: id, budget: 60, iterations: 2, length_s: 10, seed: 1, protocol: 'thesis' })).body;
  const done = await jobEnded(first.id);
  assert.equal(done.status, 'finished');
  assert.equal(done.ending.end, 'iterations');
  const second = (await studio.server.rest('POST', '/jobs', { method: 'chocolate', arena_id: id, budget: 200, length_s: 5, seed: 2 })).body;
  assert.equal((await jobEnded(second.id)).status, 'finished');
  // The REST API lists the arena's jobs alone, with why each ended.
  const other = await newArena({ preset: 'sac' });
  await studio.server.rest('POST', '/jobs', { method: 'chocolate', arena_id: other.id, budget: 20, length_s: 2 });
  const listed = (await studio.server.rest('GET', `/jobs?arena_id=${id}`)).body.jobs;
  assert.deepEqual(listed.map((j) => j.id), [second.id, first.id]);
  assert.equal(listed[1].ending.iterations, 2);
  assert.equal((await studio.server.rest('GET', '/jobs?arena_id=x')).status, 422);

  const page = await openStudio(studio.browser, studio.server, id);
  // The latest job is shown; the list has both.
  await page.waitForFunction((j) => new RegExp(`^job ${j}: finished`).test(document.querySelector('#design-status').textContent), second.id);
  assert.equal(await page.locator('#jobs li').count(), 2);
  assert.match(await page.textContent(`#jobs li[data-job="${second.id}"]`), /Objective-Cho · 200 runs, seed 2, 5 s runs · finished; it made \d+ runs for a budget of 200/);
  await page.click(`#jobs li[data-job="${first.id}"]`);
  await page.waitForFunction((j) => new RegExp(`^job ${j}: finished after 2 of its 2 iterations`).test(document.querySelector('#design-status').textContent), first.id);
  await page.waitForFunction(() => document.querySelectorAll('#tplot circle').length === 3);
  const result = (await studio.server.rest('GET', `/jobs/${first.id}/result`)).body;
  assert.equal(await page.textContent('#best-design'), result.best.fsm_config);
  await page.waitForFunction(() => { const img = document.querySelector('#best-fsm'); return !img.hidden && img.complete && img.naturalWidth > 0; });
  assert.equal(await page.isDisabled('#copy-design'), false);
  // The .argos of the arena as designed, every e-puck running the design.
  const argos = await page.getAttribute('#best-argos', 'href');
  const text = await (await fetch(`${studio.server.base}${argos}`)).text();
  assert.ok(text.includes(result.best.fsm_config), 'the .argos carries the controller');
  assert.match(text, /<argos-configuration/);
  await page.check('#reward-toggle');
  await page.waitForFunction(() => { const img = document.querySelector('#reward-map'); return !img.hidden && img.complete && img.naturalWidth > 0; }, null, { timeout: 60000 });
  await page.screenshot({ path: `${artifacts}/finished-job.png` });
  assert.deepEqual(page.errors, []);
  await page.context().close();
});

test('a queued job says what it waits for, and moves up when the job ahead of it ends', async () => {
  const { id } = await newArena({ preset: 'aac' });
  const running = (await studio.server.rest('POST', '/jobs', { ...longDesign, arena_id: id })).body;
  const queued = (await studio.server.rest('POST', '/jobs', { ...longDesign, arena_id: id, seed: 4 })).body;
  assert.equal(queued.queue_position, 1);
  assert.deepEqual(queued.waits_for, [{ id: running.id, status: 'running' }]);
  const page = await openStudio(studio.browser, studio.server, id);
  await page.click(`#jobs li[data-job="${queued.id}"]`);
  await page.waitForFunction((j) => document.querySelector('#design-status').textContent === `job ${j[1]}: queued, 1st in line: waits for job ${j[0]} (running)`,
                             [running.id, queued.id], { timeout: 30000 });
  await studio.server.rest('POST', `/jobs/${running.id}/cancel`, {});
  await page.waitForFunction((j) => new RegExp(`^job ${j}: running`).test(document.querySelector('#design-status').textContent), queued.id, { timeout: 60000 });
  await page.click('#design-cancel');
  await page.waitForFunction(() => /cancelled/.test(document.querySelector('#design-status').textContent), null, { timeout: 60000 });
  assert.deepEqual(page.errors, []);
  await page.context().close();
});
