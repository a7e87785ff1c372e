// The first screen says what to do; the page comes back as it was left: the last arena, the
// e-pucks placed but not saved, the design form.
import assert from 'node:assert/strict';
import { test } from 'node:test';
import { clickAt, openStudio, withStudio } from './harness.mjs';

const studio = withStudio();

const artifacts = process.env.ARTIFACTS ?? '/tmp';

test('a first visit shows what to do; Demo with no arena says so; a preset opens from the first screen', async () => {
  const page = await openStudio(studio.browser, studio.server);
  assert.equal(await page.isVisible('#welcome'), true);
  assert.match(await page.textContent('#welcome'), /Start from an empty arena or from one of the thesis's missions/);
  assert.equal(await page.isVisible('#arena'), false);
  assert.equal(await page.textContent('#design-status'), 'open an arena to design for it');
  await page.screenshot({ path: `${artifacts}/first-screen-1280.png` });
  await page.click('#demo');
  await page.waitForFunction(() => /Open or create an arena first/.test(document.querySelector('#toast').textContent));
  await page.click('#welcome-choices button:has-text("AAC")');
  await page.waitForSelector('#arena .floor');
  assert.equal(await page.isVisible('#welcome'), false);
  assert.match(page.url(), /#arena=\d+/);
  assert.deepEqual(page.errors, []);
  await page.context().close();
});

test('a reload reopens the last arena with its placed e-pucks and the design form as they were', async () => {
  const page = await openStudio(studio.browser, studio.server);
  await page.click('#welcome-choices button:has-text("empty")');
  await page.waitForSelector('#arena .floor');
  const id = Number(/arena=(\d+)/.exec(page.url())[1]);
  // A new empty arena has a name of its own in the Open list.
  await page.waitForFunction((n) => [...document.querySelectorAll('#arena-list option')].some((o) => o.value === String(n) && /new arena \d+/.test(o.textContent)), id);
  await page.click('#palette button[data-tool="epuck"]');
  await clickAt(page, 0.1, 0.1);
  await clickAt(page, -0.3, 0.2);
  await page.fill('#design-seed', '7');
  await page.fill('#design-budget', '2500');
  // The Build name follows the mission's name until the user types one.
  await page.click('summary:has-text("Arena")');
  await page.fill('#arena-name', 'Nest run');
  await page.press('#arena-name', 'Enter');
  await page.waitForFunction(() => document.querySelector('#build-name').value === 'Nest_run');
  await page.goto(`${new URL(page.url()).origin}/`);  // the address names no arena: the last one opens
  await page.waitForSelector('body[data-ready="true"]');
  await page.waitForSelector('#arena .floor');
  assert.match(page.url(), new RegExp(`#arena=${id}$`));
  assert.equal(await page.locator('#arena .epuck.pending').count(), 2);
  assert.equal(await page.textContent('#pending-count'), '2 e-pucks placed, not saved yet: press Demo');
  assert.equal(await page.inputValue('#design-seed'), '7');
  assert.equal(await page.inputValue('#design-budget'), '2500');
  assert.equal(await page.inputValue('#build-name'), 'Nest_run');
  // Saved with Demo, they are no longer kept as placed.
  await page.click('#demo');
  await page.waitForFunction(() => document.querySelectorAll('#demos li').length === 1);
  await page.reload();
  await page.waitForSelector('#arena .floor');
  assert.equal(await page.locator('#arena .epuck.pending').count(), 0);
  assert.deepEqual(page.errors, []);
  await page.context().close();
});

test('an address naming an arena the store does not have shows the first screen and says so', async () => {
  const page = await openStudio(studio.browser, studio.server, 999);
  assert.equal(await page.isVisible('#welcome'), true);
  await page.waitForFunction(() => /There is no arena 999/.test(document.querySelector('#toast').textContent));
  assert.deepEqual(page.errors, []);
  await page.context().close();
});
