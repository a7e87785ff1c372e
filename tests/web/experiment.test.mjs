// An experiment run from the page: K designs of every method, each design's score in a table,
// the box plots and t-curves the server draws, and all of it found again after a reload.
import assert from 'node:assert/strict';
import { test } from 'node:test';
import { openStudio, withStudio } from './harness.mjs';

const studio = withStudio();
const artifacts = process.env.ARTIFACTS ?? '/tmp';
const status = (page) => page.textContent('#design-status');
const loaded = (page, selector) => page.waitForFunction((s) => {
  const img = document.querySelector(s);
  return img && !img.hidden && img.complete && img.naturalWidth > 0;
}, selector, { timeout: 60000 });

test('an experiment started from the page shows each design, its box plots and t-curves, and a reload finds them', async () => {
  const { id } = (await studio.server.rest('POST', '/arenas', { preset: 'sac' })).body;
  const page = await openStudio(studio.browser, studio.server, id);
  assert.equal(await page.isVisible('#design-designs'), false);  // a design job has one design
  await page.selectOption('#design-method', 'experiment');
  assert.equal(await page.isVisible('#design-designs'), true);
  assert.equal(await page.textContent('#design-budget-label'), 'budget (runs per design; per iteration for Demonstration-Cho)');
  for (const [field, value] of Object.entries({ designs: 1, budget: 150, iterations: 1, length: 6, seed: 2 })) await page.fill(`#design-${field}`, String(value));
  await page.click('#design-start');
  await page.waitForFunction(() => /^job \d+: finished/.test(document.querySelector('#design-status').textContent), null, { timeout: 120000 });
  const job = Number((await status(page)).match(/^job (\d+)/)[1]);
  assert.match(await status(page), /finished: all 4 designs done, which made [\d,]+ runs/);
  const rows = page.locator('#experiment-designs tbody tr');
  assert.equal(await rows.count(), 4);
  assert.deepEqual(await rows.locator('td:first-child').allTextContents(),
                   ['Demonstration-Cho', 'Demonstration-Cho (thesis)', 'Objective-Cho', 'Objective-Evo']);
  await loaded(page, '#experiment-boxplot');
  await loaded(page, '#experiment-tcurves');
  assert.equal(await page.isVisible('#tplot'), false);  // the design t-plot is a single design's
  assert.equal(await page.isVisible('#best-fsm'), false);
  assert.equal(await page.isVisible('#simulate-best'), false);
  assert.equal(await page.isVisible('#reward-toggle'), false);
  assert.match(await page.getAttribute('#experiment-file', 'href'), new RegExp(`/api/v1/jobs/${job}/result`));
  assert.match(await page.locator(`#jobs li[data-job="${job}"]`).textContent(),
               /Experiment · 1 design of Demonstration-Cho, Demonstration-Cho \(thesis\), Objective-Cho, Objective-Evo, 150 runs each/);
  // The box plot opens large.
  await page.click('#experiment-boxplot');
  await page.waitForFunction(() => document.querySelector('#picture-dialog').open && document.querySelector('#picture-large').naturalWidth === 1040);
  await page.keyboard.press('Escape');
  await page.locator('#experiment-designs').scrollIntoViewIfNeeded();
  await page.screenshot({ path: `${artifacts}/experiment.png` });

  await page.reload();
  await page.waitForSelector('body[data-ready="true"]');
  await page.waitForFunction((j) => new RegExp(`^job ${j}: finished`).test(document.querySelector('#design-status').textContent), job);
  await page.waitForFunction(() => document.querySelectorAll('#experiment-designs tbody tr').length === 4);
  await loaded(page, '#experiment-boxplot');
  assert.deepEqual(page.errors, []);
  await page.context().close();
});
