// Foraging built in the browser from an empty arena and demonstrated with a flow: the Flow tool
// draws an arrow from the sources to the nest, Demo saves it, Preview shows it, the stored
// arena has it; a flow from a region to itself, and a rate the robots cannot reach, are refused
// where they are made, and nothing drawn is lost.
import assert from 'node:assert/strict';
import { test } from 'node:test';
import { clickAt, drawForagingFloor, openStudio, serverArena, withStudio } from './harness.mjs';

const studio = withStudio();
const artifacts = process.env.ARTIFACTS ?? '/tmp';

test('Foraging from an empty arena: two sources, a nest, a flow drawn between them and saved by Demo', async () => {
  const page = await openStudio(studio.browser, studio.server);
  await page.selectOption('#new-preset', '');
  await page.click('#new-arena');
  await page.waitForSelector('#arena .floor');
  const id = Number(/arena=(\d+)/.exec(page.url())[1]);
  await page.click('summary:has-text("Arena")');
  await page.selectOption('#arena-shape', 'dodecagon');
  await page.selectOption('#arena-objective', 'Foraging');
  await serverArena(studio.server, id, (a) => a.arena.mission.objective === 'Foraging');
  await drawForagingFloor(page);
  const arena = await serverArena(studio.server, id, (a) => a.arena.patches.length === 3 && a.arena.patches[2].width === 2.2 && a.arena.patches[2].height === 0.6);
  assert.equal(arena.arena.patches[2].color, 'white');

  // A flow from a source to itself is refused at once, and draws nothing.
  await page.click('#palette button[data-tool="flow"]');
  await clickAt(page, 0.75, 0);
  await clickAt(page, 0.75, 0.02);
  await page.waitForFunction(() => /A flow needs two regions: this one starts and ends at patch 1/.test(document.querySelector('#toast').textContent));
  assert.equal(await page.locator('#arena .flow').count(), 0);

  // Every black patch to every white one (the nest), as often as they can.
  await page.check('#flow-by-colour');
  await clickAt(page, 0.75, 0);
  assert.equal(await page.locator('#arena .flow-start').count(), 2);  // both sources are the region
  await clickAt(page, 0, -0.9);
  assert.equal(await page.locator('#arena .flow.pending').count(), 1);
  assert.equal(await page.locator('#arena .flow.pending line').count(), 2);  // one arrow from each source
  assert.match(await page.textContent('#pending-flows'), /the black patches → the white patches/);
  assert.match(await page.textContent('#pending-flows-count'), /1 flow drawn, saved with Demo/);

  // A rate the robots cannot reach is refused by the server at the flow, and the flow stays drawn.
  await page.fill('#pending-flows input', '20');
  await page.press('#pending-flows input', 'Enter');
  await page.fill('#demo-name', 'too fast');
  await page.click('#demo');
  await page.waitForFunction(() => /trips per robot per minute .* is more than the robots can make: at most/.test(document.querySelector('#toast').textContent));
  assert.equal(await page.locator('#arena .flow.pending').count(), 1);
  assert.equal((await studio.server.rest('GET', `/arenas/${id}`)).body.arena.demonstrations.length, 0);

  // As often as they can: saved.
  await page.fill('#pending-flows input', '');
  await page.press('#pending-flows input', 'Enter');
  await page.fill('#demo-name', 'carry to the nest');
  await page.click('#demo');
  const stored = await serverArena(studio.server, id, (a) => a.arena.demonstrations.length === 1);
  assert.deepEqual(stored.arena.demonstrations[0].flows, [{ from: { color: 'black' }, to: { color: 'white' }, rate: 'as often as they can' }]);
  assert.deepEqual(stored.arena.demonstrations[0].robots, []);
  assert.equal(stored.arena.version, 2);
  assert.deepEqual(stored.problems, []);
  assert.equal(await page.locator('#arena .flow.pending').count(), 0);
  assert.match(await page.textContent('#demos'), /1 flow/);
  await page.click('#demos button:has-text("Preview")');
  assert.equal(await page.locator('#arena .flow.preview line').count(), 2);
  await page.screenshot({ path: `${artifacts}/foraging-flow.png` });
  // The server draws it too.
  const snapshot = await studio.server.rest('GET', `/arenas/${id}/snapshot.png?demo=1&width=300&height=300`);
  assert.equal(snapshot.status, 200);
  assert.deepEqual(page.errors, []);
  await page.context().close();
});

test('a flow drawn and not saved survives a reload, and selects and deletes like an element', async () => {
  const { id } = (await studio.server.rest('POST', '/arenas', { preset: 'foraging' })).body;
  const page = await openStudio(studio.browser, studio.server, id);
  await page.click('#palette button[data-tool="flow"]');
  await clickAt(page, 0.75, 0);
  await clickAt(page, 0, -0.9);
  assert.equal(await page.locator('#arena .flow.pending').count(), 1);
  await page.reload();
  await page.waitForSelector('body[data-ready="true"]');
  assert.equal(await page.locator('#arena .flow.pending').count(), 1);
  assert.match(await page.textContent('#pending-flows'), /patch 1 → patch 3/);
  await page.click('#palette button[data-tool="select"]');
  // On the arrow, halfway between the source and the nest.
  const [x1, y1, x2, y2] = await page.evaluate(() => ['x1', 'y1', 'x2', 'y2'].map((a) => Number(document.querySelector('#arena .flow line').getAttribute(a))));
  await clickAt(page, (x1 + x2) / 2, (y1 + y2) / 2);
  assert.match(await page.textContent('#inspector h3'), /^flow 1 \(not saved: press Demo\): patch 1 → patch 3, as often as they can/);
  await page.keyboard.press('Delete');
  assert.equal(await page.locator('#arena .flow.pending').count(), 0);
  await page.keyboard.press('Control+z');
  assert.equal(await page.locator('#arena .flow.pending').count(), 1);
  assert.deepEqual(page.errors, []);
  await page.context().close();
});
