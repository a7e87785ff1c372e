// A finished design's robustness, as a user asks for it: "Assess robustness" scores the best
// design in pseudo-realities (an assessment job, its progress shown as it comes) and says how
// much it may lose on real robots; the text goes when another design is shown. A robust design
// is asked for on the form.
import assert from 'node:assert/strict';
import { test } from 'node:test';
import { finishedJob, openStudio, withStudio } from './harness.mjs';

const studio = withStudio();
const artifacts = process.env.ARTIFACTS ?? '/tmp';

const designed = (arenaId) => finishedJob(studio.server, { method: 'chocolate', arena_id: arenaId, budget: 60, length_s: 10, seed: 3 });

test('Assess robustness says how much the best design may lose in pseudo-realities, on the design\'s own run length', async () => {
  const { id } = (await studio.server.rest('POST', '/arenas', { preset: 'aac' })).body;
  const job = await designed(id);
  const page = await openStudio(studio.browser, studio.server, id);
  const consoleErrors = [];
  page.on('console', (m) => { if (m.type() === 'error') consoleErrors.push(m.text()); });
  await page.waitForFunction((j) => new RegExp(`^job ${j}: finished`).test(document.querySelector('#design-status').textContent), job.id);
  assert.equal(await page.locator('#assess-best').isDisabled(), false);
  // Every text the line shows on the way: the assessment job's progress comes before its end.
  await page.evaluate(() => {
    window.robustnessTexts = [];
    new MutationObserver(() => window.robustnessTexts.push(document.querySelector('#robustness').textContent))
      .observe(document.querySelector('#robustness'), { childList: true, characterData: true, subtree: true });
  });
  await page.click('#assess-best');
  await page.waitForFunction(() => /in 10 pseudo-realities against/.test(document.querySelector('#robustness').textContent), null, { timeout: 60000 });
  const text = await page.locator('#robustness').textContent();
  const shown = await page.evaluate(() => window.robustnessTexts);
  assert.ok(shown.some((t) => /^assessing in 10 pseudo-realities: \d+ of 110 runs$/.test(t)), shown.join(' | '));
  assert.match(text, /^(may lose \d+% on real robots|gained \d+% in pseudo-reality|lost nothing in pseudo-reality): median [\d,]+ in 10 pseudo-realities against [\d,]+ in the design model \(10 runs each\)$/);
  // The same request the page made, through the API: the page shows its numbers.
  const best = job.best.fsm_config;
  const a = (await studio.server.rest('POST', '/assess', { arena_id: id, fsm_config: best, realities: 10, runs: 10, seed: 1, length_s: 10 })).body;
  assert.ok(text.includes(`against ${Math.round(a.design_model.median).toLocaleString('en-US')} in the design model`), `${text} / ${a.design_model.median}`);
  await page.screenshot({ path: `${artifacts}/robustness.png` });
  assert.deepEqual(consoleErrors, []);
});

test('a robust design asked for on the form runs in pseudo-realities, says so in the list, and the box stays ticked after a reload', async () => {
  const { id } = (await studio.server.rest('POST', '/arenas', { preset: 'sac' })).body;
  const page = await openStudio(studio.browser, studio.server, id);
  await page.selectOption('#design-method', 'chocolate');
  for (const [field, value] of Object.entries({ budget: 60, length: 10, seed: 4 })) await page.fill(`#design-${field}`, String(value));
  await page.check('#design-robust');
  await page.click('#design-start');
  await page.waitForFunction(() => /^job \d+: finished/.test(document.querySelector('#design-status').textContent), null, { timeout: 60000 });
  const job = Number((await page.textContent('#design-status')).match(/^job (\d+)/)[1]);
  assert.match(await page.locator(`#jobs li[data-job="${job}"]`).textContent(), /robust \(in pseudo-realities\)/);
  const stored = (await studio.server.rest('GET', `/jobs/${job}`)).body;
  assert.equal(stored.settings.robust, true);
  const result = (await studio.server.rest('GET', `/jobs/${job}/result`)).body;
  assert.match(result.robust.reality_digest, /^[0-9a-f]{16}$/);
  // An experiment's designs are plain: the box does not apply to one.
  await page.selectOption('#design-method', 'experiment');
  assert.equal(await page.locator('#design-robust').isDisabled(), true);
  await page.selectOption('#design-method', 'chocolate');
  await page.reload();
  await page.waitForSelector('body[data-ready="true"]');
  assert.equal(await page.locator('#design-robust').isChecked(), true);
  assert.deepEqual(page.errors, []);
  await page.context().close();
});

test('a Demonstration-Cho job\'s most different designs side by side, each with its score in the design model and in pseudo-reality', async () => {
  const { id } = (await studio.server.rest('POST', '/arenas', { preset: 'sac' })).body;
  const job = await finishedJob(studio.server, { method: 'demo-cho', arena_id: id, iterations: 4, budget: 120, length_s: 10, seed: 2 });
  const page = await openStudio(studio.browser, studio.server, id);
  await page.waitForFunction((j) => new RegExp(`^job ${j}: finished`).test(document.querySelector('#design-status').textContent), job.id);
  assert.equal(await page.isVisible('#portfolio'), true);
  await page.fill('#portfolio-size', '2');
  await page.click('#portfolio-show');
  await page.waitForFunction(() => /^the best in pseudo-reality: design \d/.test(document.querySelector('#portfolio-summary').textContent), null, { timeout: 90000 });
  const { designs } = (await studio.server.rest('GET', `/jobs/${job.id}/portfolio?size=2`)).body;
  const header = await page.locator('#portfolio-designs tr').first().locator('td').allTextContents();
  assert.deepEqual(header, designs.map((d, k) => `design ${k + 1}`));
  const iterations = await page.locator('#portfolio-designs tr').nth(1).locator('td').allTextContents();
  assert.deepEqual(iterations, designs.map((d) => String(d.iteration)));
  // Each column's pseudo-reality median is its assessment's, run for run the API's.
  const first = (await studio.server.rest('POST', '/assess', { arena_id: id, fsm_config: designs[0].fsm_config, realities: 10, runs: 10, seed: 1, length_s: 10 })).body;
  const pseudo = await page.locator('#portfolio-designs tr').nth(5).locator('td').allTextContents();
  assert.equal(pseudo[0], Math.round(first.pseudo_reality_median).toLocaleString('en-US'));
  assert.equal(await page.locator('#portfolio-designs td.best').count(), 1);
  await page.locator('#portfolio').scrollIntoViewIfNeeded();
  await page.screenshot({ path: `${artifacts}/portfolio.png` });
  // Another method's job has no portfolio.
  await page.selectOption('#design-method', 'chocolate');
  assert.deepEqual(page.errors, []);
  await page.context().close();
});
