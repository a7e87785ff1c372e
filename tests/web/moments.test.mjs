// Demonstrations at moments in the browser: the moment field reads seconds or a window, the list
// shows the sequence in time order, Preview sequence steps through its configurations, Demo saves
// a moment with the placed e-pucks, and a moment outside the run is refused where it was typed.
import assert from 'node:assert/strict';
import { test } from 'node:test';
import { parseMoment, sequenceSteps, timeOrder } from '../../web/js/moments.js';
import { clickAt, openStudio, serverArena, withStudio } from './harness.mjs';

test('the moment field reads a moment or a window, and the list and the sequence follow time', () => {
  assert.deepEqual(parseMoment(' 60 '), { moment: { at_s: 60 } });
  assert.deepEqual(parseMoment('0 - 60'), { moment: { from_s: 0, to_s: 60 } });
  assert.deepEqual(parseMoment('12.5-20 s'), { moment: { from_s: 12.5, to_s: 20 } });
  assert.deepEqual(parseMoment('30 - 30'), { moment: { at_s: 30 } });
  assert.deepEqual(parseMoment(''), { moment: null });
  assert.match(parseMoment('soon').error, /"soon" is not a moment: write seconds \(60\) or a window \(0 - 60\)/);
  const demos = [{ moment: { at_s: 90 }, robots: [1] }, { robots: [1] }, { moment: { from_s: 0, to_s: 60 }, robots: [1] },
                 { moment: { at_s: 90 }, robots: [1] }, { moment: { at_s: 10 }, robots: [] }];
  assert.deepEqual(timeOrder(demos), [1, 2, 4, 0, 3]);
  // A moment without robots is no step; demonstrations of one moment are one step.
  assert.deepEqual(sequenceSteps(demos), [{ text: '0 - 60 s', demonstrations: [2] }, { text: 'at 90 s', demonstrations: [0, 3] }]);
});

const studio = withStudio();
const artifacts = process.env.ARTIFACTS ?? '/tmp';

const momentField = (page, k) => page.locator(`#demos input[aria-label="moment of demonstration ${k}"]`);

test('Shift in the browser: its sequence in time order, previewed step by step, moments edited, refused and saved', async () => {
  const { id } = (await studio.server.rest('POST', '/arenas', { preset: 'shift' })).body;
  const page = await openStudio(studio.browser, studio.server, id);
  assert.equal(await momentField(page, 1).inputValue(), '0 - 60');
  assert.equal(await momentField(page, 4).inputValue(), '60 - 120');
  assert.equal(await page.textContent('#sequence-text'), 'Sequence: 0 - 60 s (1, 2) → 60 - 120 s (3, 4)');

  await page.click('#sequence-play');
  await page.waitForFunction(() => /^1\/2: 0 - 60 s, on the white disc/.test(document.querySelector('#sequence-step').textContent));
  assert.equal(await page.locator('#arena .epuck.preview').count(), 20);
  await page.waitForFunction(() => /^2\/2: 60 - 120 s, on the black disc/.test(document.querySelector('#sequence-step').textContent));
  await page.screenshot({ path: `${artifacts}/shift-sequence.png` });
  await page.waitForFunction(() => document.querySelector('#sequence-step').textContent === '', null, { timeout: 10000 });
  assert.equal(await page.locator('#arena .epuck.preview').count(), 0);

  // Past the run's 120 s: the server refuses it at the moment, the field goes back, nothing is lost.
  await momentField(page, 4).fill('100 - 130');
  await momentField(page, 4).press('Enter');
  await page.waitForFunction(() => /the window 100 - 130 s is outside the run, which lasts 120 s/.test(document.querySelector('#toast').textContent));
  await page.waitForFunction(() => document.querySelector('#demos input[aria-label="moment of demonstration 4"]').value === '60 - 120');
  let stored = (await studio.server.rest('GET', `/arenas/${id}`)).body;
  assert.deepEqual(stored.arena.demonstrations[3].moment, { from_s: 60, to_s: 120 });
  // Text that is no moment is refused in the page.
  await momentField(page, 2).fill('later');
  await momentField(page, 2).press('Enter');
  await page.waitForFunction(() => /"later" is not a moment/.test(document.querySelector('#toast').textContent));

  // Emptied: demonstration 1 holds as the mission says, and comes first in the list.
  await momentField(page, 1).fill('');
  await momentField(page, 1).press('Enter');
  stored = await serverArena(studio.server, id, (a) => a.arena.demonstrations[0].moment === undefined);
  assert.deepEqual(stored.problems, []);
  await page.waitForFunction(() => document.querySelector('#demos li .index').textContent === '1.');

  // Demo saves the placed e-pucks with the moment typed beside it.
  await page.click('#palette button[data-tool="epuck"]');
  await clickAt(page, 0, 0.6);
  await page.fill('#demo-moment', 'soon');
  await page.click('#demo');
  await page.waitForFunction(() => /"soon" is not a moment/.test(document.querySelector('#toast').textContent));
  assert.equal(await page.locator('#arena .epuck.pending').count(), 1);
  await page.fill('#demo-moment', '90');
  await page.fill('#demo-name', 'one at 90 s');
  await page.click('#demo');
  stored = await serverArena(studio.server, id, (a) => a.arena.demonstrations.length === 5);
  assert.deepEqual(stored.arena.demonstrations[4].moment, { at_s: 90 });
  await page.waitForFunction(() => document.querySelector('#sequence-text').textContent === 'Sequence: 0 - 60 s (2) → 60 - 120 s (3, 4) → at 90 s (5)');
  assert.deepEqual(page.errors, []);
  await page.context().close();
});
