// Problems are the stored arena's, recomputed after every accepted or refused edit; each names
// the element as the lists do and marks it; placed e-pucks are checked as they are placed.
import assert from 'node:assert/strict';
import { test } from 'node:test';
import { clickAt, dragFrom, openStudio, serverArena, withStudio } from './harness.mjs';

const studio = withStudio();

const newArena = async (body = {}) => (await studio.server.rest('POST', '/arenas', body)).body;
const problems = (page) => page.locator('#problems li').allTextContents();
const noProblems = (page) => page.waitForFunction(() => document.querySelector('#problems').textContent === 'No problems.');

test('a refused edit leaves Problems as the stored arena has them: robots -3, a negative diameter, a patch dragged out and back', async () => {
  const { id } = await newArena({ preset: 'aac' });
  const page = await openStudio(studio.browser, studio.server, id);
  await page.click('summary:has-text("Arena")');
  await page.fill('#arena-robots', '-3');
  await page.press('#arena-robots', 'Enter');
  await page.waitForSelector('#toast.error');
  assert.match(await page.textContent('#toast'), /robots must be 1 to 1000, not -3/);
  await page.waitForFunction(() => document.querySelector('#arena-robots').value === '20');
  await noProblems(page);
  // An emptied field is asked for a number, not refused as 0.
  await page.fill('#arena-robots', '');
  await page.press('#arena-robots', 'Enter');
  await page.waitForFunction(() => /robots: a number, please/.test(document.querySelector('#toast').textContent));
  await noProblems(page);

  await clickAt(page, 0, 0.6);  // the black disc
  assert.equal(await page.textContent('#inspector h3'), 'patch 1');
  await page.fill('#inspector input[name="diameter"]', '-0.5');
  await page.press('#inspector input[name="diameter"]', 'Enter');
  await page.waitForFunction(() => /Not saved: patch 1: /.test(document.querySelector('#toast').textContent));
  await noProblems(page);
  await page.fill('#inspector input[name="diameter"]', '');
  await page.press('#inspector input[name="diameter"]', 'Enter');
  await page.waitForFunction(() => /diameter \(m\): a number, please/.test(document.querySelector('#toast').textContent));

  const before = (await studio.server.rest('GET', `/arenas/${id}`)).body.revision;
  await dragFrom(page, [0, 0.6], [1.5, 1.5]);  // out of the walls: refused
  await page.waitForFunction(() => /Not saved/.test(document.querySelector('#toast').textContent));
  await noProblems(page);
  await dragFrom(page, [0, 0.6], [0.2, 0.5]);
  await serverArena(studio.server, id, (a) => a.revision > before && a.arena.patches[0].center[0] === 0.2);
  await noProblems(page);
  assert.deepEqual(page.errors, []);
  await page.context().close();
});

test('e-pucks outside the walls, on an obstacle and on each other are flagged as they are placed; a refused Demo names each one', async () => {
  const { id } = await newArena({ preset: 'sac' });
  const page = await openStudio(studio.browser, studio.server, id);
  await page.click('#palette button[data-tool="epuck"]');
  await clickAt(page, 0.3, -0.8);   // e-puck 1: fine
  await clickAt(page, 1.45, 0.6);   // e-puck 2: outside the walls
  await page.waitForFunction(() => /e-puck 2 \(placed, not saved\): e-puck 2 at \(1\.45, 0\.6\) is not inside the arena/.test(document.querySelector('#problems').textContent));
  await clickAt(page, 0, -0.155);   // e-puck 3: on the shelter's back wall
  await page.selectOption('#snap', '0');
  await clickAt(page, 0.32, -0.8);  // e-puck 4: on e-puck 1
  const listed = await problems(page);
  assert.deepEqual(listed.map((l) => l.replace(/:.*/, '')), ['e-puck 2 (placed, not saved)', 'e-puck 3 (placed, not saved)', 'e-puck 4 (placed, not saved)']);
  assert.match(listed[1], /e-puck 3 overlaps an obstacle/);
  assert.match(listed[2], /e-puck 4 overlaps e-puck 1/);
  // Every robot at fault is marked, and only those.
  const marked = await page.locator('#arena .epuck.pending.problem').evaluateAll((gs) => gs.map((g) => Number(g.dataset.id)));
  assert.deepEqual(marked, [1, 2, 3]);
  await page.fill('#demo-name', 'three wrong');
  await page.click('#demo');
  await page.waitForSelector('#toast.error');
  const toast = await page.textContent('#toast');
  assert.match(toast, /^Not saved: demonstration 6 \("three wrong"\): robot 2 at \(1\.45, 0\.6\) is not inside the arena/);
  assert.doesNotMatch(toast, /undefined|robot 0/);
  // The e-pucks stay placed, still marked; the stored arena is unchanged.
  assert.equal(await page.locator('#arena .epuck.pending').count(), 4);
  assert.equal(await page.locator('#arena .epuck.pending.problem').count(), 3);
  assert.equal((await studio.server.rest('GET', `/arenas/${id}`)).body.arena.demonstrations.length, 5);
  // A problem of a stored demonstration names it by its place in the list.
  const arena = (await studio.server.rest('GET', `/arenas/${id}`)).body;
  await studio.server.rest('PUT', `/arenas/${id}`, { ...arena.arena, mission: { ...arena.arena.mission, robots: 19 } }, { 'If-Match': `"${arena.revision}"` });
  await page.waitForFunction(() => /demonstration 1 \("packed at the back of the shelter"\): the demonstration places 20 robots/.test(document.querySelector('#problems').textContent));
  assert.doesNotMatch((await problems(page)).join('\n'), /demonstration [67]\b/);
  assert.deepEqual(page.errors, []);
  await page.context().close();
});

test('the Element panel and the refusals use the words of the lists: patch 1, light 1, Objective-Cho', async () => {
  const { id } = await newArena();
  const page = await openStudio(studio.browser, studio.server, id);
  await page.click('#palette button[data-tool="light"]');
  await clickAt(page, 0, 0.5);
  await page.waitForFunction(() => document.querySelector('#inspector h3')?.textContent === 'light 1');
  await page.click('#palette button[data-tool="disk"]');
  await clickAt(page, 0.5, 0);
  await page.waitForFunction(() => document.querySelector('#inspector h3')?.textContent === 'patch 1');
  await page.selectOption('#design-method', 'chocolate');
  await page.click('#design-start');
  await page.waitForSelector('#toast.error');
  assert.match(await page.textContent('#toast'), /Objective-Cho designs for one/);
  assert.deepEqual(page.errors, []);
  await page.context().close();
});
