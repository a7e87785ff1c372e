// The browser studio end to end: Debian's chromium against a real `studio serve`.
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { test } from 'node:test';
import { clickAt, dragFrom, openStudio, serverArena, sourceDir, withStudio } from './harness.mjs';

const studio = withStudio();

const newArena = async (body = {}) => (await studio.server.rest('POST', '/arenas', body)).body;
const toolButton = (page, name) => page.locator(`#palette button[data-tool="${name}"]`);

const artifacts = process.env.ARTIFACTS ?? '/tmp';
const shot = (page, name) => page.screenshot({ path: `${artifacts}/${name}.png` });

test('AAC built from an empty arena by clicks, with two 20-robot demonstrations, survives Build and import', async () => {
  const page = await openStudio(studio.browser, studio.server);
  await page.selectOption('#new-preset', '');
  await page.click('#new-arena');
  await page.waitForSelector('#arena .floor');
  const id = Number(/arena=(\d+)/.exec(page.url())[1]);
  await page.click('summary:has-text("Arena")');
  await page.selectOption('#arena-shape', 'dodecagon');
  await page.fill('#arena-name', 'AAC by hand');
  await page.press('#arena-name', 'Enter');
  await page.selectOption('#arena-objective', 'AAC');
  await serverArena(studio.server, id, (a) => a.arena.mission.objective === 'AAC' && a.arena.mission.name === 'AAC by hand');

  // Two disks, black north and white south, 0.6 m across; a light south of the walls.
  for (const [y, colour] of [[0.6, 'black'], [-0.6, 'white']]) {
    await page.click('#palette button[data-tool="disk"]');
    await clickAt(page, 0, y);
    await page.selectOption('#inspector select[name="color"]', colour);
    await page.fill('#inspector input[name="diameter"]', '0.6');
    await page.press('#inspector input[name="diameter"]', 'Enter');
  }
  await page.click('#palette button[data-tool="light"]');
  await clickAt(page, 0, -1.5);
  await page.fill('#inspector input[name="intensity"]', '3');
  await page.press('#inspector input[name="intensity"]', 'Enter');
  let arena = await serverArena(studio.server, id, (a) => a.arena.lights[0]?.intensity === 3 && a.arena.patches.length === 2 &&
                                                   a.arena.patches[1].color === 'white' && a.arena.patches[1].diameter === 0.6);
  assert.deepEqual(arena.arena.patches.map((p) => [p.center, p.diameter, p.color]), [[[0, 0.6], 0.6, 'black'], [[0, -0.6], 0.6, 'white']]);
  assert.deepEqual(arena.arena.lights[0].position, [0, -1.5]);

  // Two demonstrations of 20 e-pucks: packed on the black disc, then spread on it.
  await page.selectOption('#snap', '0.01');
  for (const [name, spacing] of [['packed on black', 0.08], ['spread on black', 0.1]]) {
    await page.click('#palette button[data-tool="epuck"]');
    for (let k = 0; k < 20; k++) await clickAt(page, (k % 5 - 2) * spacing, 0.6 + (Math.floor(k / 5) - 1.5) * spacing);
    assert.equal(await page.locator('#arena .epuck.pending').count(), 20);
    if (name === 'packed on black') await shot(page, 'aac-before-demo');
    await page.fill('#demo-name', name);
    await page.click('#demo');
    await serverArena(studio.server, id, (a) => a.arena.demonstrations.some((d) => d.name === name));
  }
  arena = await serverArena(studio.server, id, (a) => a.arena.demonstrations.length === 2);
  assert.deepEqual(arena.arena.demonstrations.map((d) => d.robots.length), [20, 20]);
  assert.equal(arena.problems.filter((p) => p.severity === 'error').length, 0);

  await page.fill('#build-name', 'aac_by_hand');
  const [download] = await Promise.all([page.waitForEvent('download'), page.click('#build')]);
  const text = readFileSync(await download.path(), 'utf8');
  const imported = await fetch(`${studio.server.base}/api/v1/import`, { method: 'POST', body: text }).then((r) => r.json());
  const strip = (list) => list.map(({ id: _, ...rest }) => rest);
  assert.deepEqual(strip(imported.arena.patches), strip(arena.arena.patches));
  assert.deepEqual(strip(imported.arena.lights), strip(arena.arena.lights));
  assert.deepEqual(strip(imported.arena.demonstrations), strip(arena.arena.demonstrations));
  assert.equal(imported.arena.mission.objective, 'AAC');
  await page.click('#demos li button:has-text("Preview")');
  await shot(page, 'aac-built');
  assert.deepEqual(page.errors, []);
  await page.close();
});

test('the palette places every kind of element where the user clicks, and its menu edits it', async () => {
  const page = await openStudio(studio.browser, studio.server);
  await page.selectOption('#new-preset', '');
  await page.click('#new-arena');
  await page.waitForSelector('#arena .floor');
  const id = Number(/arena=(\d+)/.exec(page.url())[1]);

  await toolButton(page, 'disk').click();
  await clickAt(page, 0.5, 0.3);
  let arena = await serverArena(studio.server, id, (a) => a.arena.patches.length === 1);
  assert.deepEqual(arena.arena.patches[0].center, [0.5, 0.3]);
  assert.equal(arena.arena.patches[0].color, 'black');
  await page.waitForSelector('#arena [data-collection="patches"]');

  // The element's menu: white, larger.
  await page.selectOption('#inspector select[name="color"]', 'white');
  arena = await serverArena(studio.server, id, (a) => a.arena.patches[0].color === 'white');
  await page.fill('#inspector input[name="diameter"]', '0.4');
  await page.press('#inspector input[name="diameter"]', 'Enter');
  arena = await serverArena(studio.server, id, (a) => a.arena.patches[0].diameter === 0.4);

  for (const [tool, collection, at] of [['quad', 'patches', [-0.5, 0.4]], ['spawn-disk', 'spawns', [0, -0.5]], ['spawn-quad', 'spawns', [0.6, -0.5]],
                                        ['obstacle', 'obstacles', [-0.4, -0.3]], ['light', 'lights', [0, 1.0]]]) {
    const before = arena.arena[collection].length;
    await toolButton(page, tool).click();
    await clickAt(page, ...at);
    arena = await serverArena(studio.server, id, (a) => a.arena[collection].length === before + 1);
  }
  assert.equal(arena.arena.patches[1].kind, 'quad');
  assert.equal(arena.arena.spawns[1].kind, 'quad');
  assert.deepEqual(arena.arena.lights[0].position, [0, 1]);
  assert.deepEqual(page.errors, []);
  await page.close();
});

test('drag moves an element; Delete, Ctrl+Z and Ctrl+Shift+Z delete, restore and delete it again', async () => {
  const { id } = await newArena();
  await studio.server.rest('PATCH', `/arenas/${id}`, { patches: [{ kind: 'disk', center: [0.2, 0.2], diameter: 0.3, color: 'black' }] }, { 'If-Match': '"1"' });
  const page = await openStudio(studio.browser, studio.server, id);
  await page.waitForSelector('#arena [data-collection="patches"]');
  await dragFrom(page, [0.2, 0.2], [-0.3, 0.5]);
  let arena = await serverArena(studio.server, id, (a) => a.arena.patches[0].center[0] === -0.3);
  assert.deepEqual(arena.arena.patches[0].center, [-0.3, 0.5]);
  await page.keyboard.press('Delete');
  arena = await serverArena(studio.server, id, (a) => a.arena.patches.length === 0);
  await page.keyboard.press('Control+z');
  arena = await serverArena(studio.server, id, (a) => a.arena.patches.length === 1);
  assert.deepEqual(arena.arena.patches[0].center, [-0.3, 0.5]);
  await page.keyboard.press('Control+z');  // the move, undone
  arena = await serverArena(studio.server, id, (a) => a.arena.patches[0].center[0] === 0.2);
  await page.keyboard.press('Control+Shift+z');
  arena = await serverArena(studio.server, id, (a) => a.arena.patches[0].center[0] === -0.3);
  // Escape leaves a tool and the selection.
  await toolButton(page, 'disk').click();
  await page.keyboard.press('Escape');
  assert.equal(await toolButton(page, 'select').getAttribute('aria-pressed'), 'true');
  assert.equal(await page.locator('#arena .selected').count(), 0);
  await page.close();
});

test('e-pucks placed and saved with Demo become a demonstration; it can be renamed, previewed and deleted', async () => {
  const { id } = await newArena();
  const page = await openStudio(studio.browser, studio.server, id);
  await toolButton(page, 'epuck').click();
  for (const [x, y] of [[0, 0], [0.2, 0], [0, 0.2]]) await clickAt(page, x, y);
  assert.equal(await page.locator('#arena .epuck.pending').count(), 3);
  await page.fill('#demo-name', 'three on the spot');
  await page.click('#demo');
  let arena = await serverArena(studio.server, id, (a) => a.arena.demonstrations.length === 1);
  assert.equal(arena.arena.demonstrations[0].name, 'three on the spot');
  assert.deepEqual(arena.arena.demonstrations[0].robots.map((r) => r.position), [[0, 0], [0.2, 0], [0, 0.2]]);
  await page.waitForFunction(() => document.querySelectorAll('#arena .epuck.pending').length === 0);
  await page.click('#demos li button:has-text("Preview")');
  assert.equal(await page.locator('#arena .epuck.preview').count(), 3);
  await page.fill('#demos li input', 'renamed');
  await page.press('#demos li input', 'Enter');
  arena = await serverArena(studio.server, id, (a) => a.arena.demonstrations[0].name === 'renamed');
  await page.click('#demos li button.danger');
  arena = await serverArena(studio.server, id, (a) => a.arena.demonstrations.length === 0);
  await page.close();
});

test('Build saves the arena as a named .argos file, downloaded and stored on the server; Open file reads one', async () => {
  const { id } = await newArena({ preset: 'sac' });
  const page = await openStudio(studio.browser, studio.server, id);
  await page.fill('#build-name', 'my_shelter');
  const [download] = await Promise.all([page.waitForEvent('download'), page.click('#build')]);
  assert.equal(download.suggestedFilename(), 'my_shelter.argos');
  const text = readFileSync(await download.path(), 'utf8');
  assert.match(text, /<argos-configuration>/);
  assert.match(text, /<demonstration /);
  const builds = (await studio.server.rest('GET', '/builds')).body.builds;
  assert.ok(builds.some((b) => b.name === 'my_shelter' && b.arena_id === id));

  await page.setInputFiles('#open-file', `${sourceDir}assets/missions/cfa.argos`);
  await page.waitForFunction(() => /Opened cfa\.argos/.test(document.querySelector('#toast').textContent));
  assert.equal(await page.inputValue('#arena-name'), 'CFA');
  assert.equal(await page.inputValue('#arena-demonstrations-hold'), 'at-the-end');  // CFA looks at the final state
  // A file that is not an arena: a clear message, nothing opened.
  await page.setInputFiles('#open-file', { name: 'broken.argos', mimeType: 'application/xml', buffer: Buffer.from('<argos-configuration><arena') });
  await page.waitForSelector('#toast.error');
  assert.match(await page.textContent('#toast'), /broken\.argos/);
  await page.close();
});

test('an impossible element is refused with the problem shown, and nothing is saved', async () => {
  const { id } = await newArena();
  const page = await openStudio(studio.browser, studio.server, id);
  await toolButton(page, 'disk').click();
  await clickAt(page, 1.3, 1.2);  // in the view, outside the walls
  await page.waitForSelector('#toast.error');
  // The refusal names the element as the lists do; Problems stays the stored arena's.
  assert.match(await page.textContent('#toast'), /^Not saved: patch 1: /);
  await page.waitForFunction(() => document.querySelector('#problems').textContent === 'No problems.');
  const arena = (await studio.server.rest('GET', `/arenas/${id}`)).body;
  assert.equal(arena.revision, 1);
  assert.equal(arena.arena.patches.length, 0);
  await page.close();
});

test('two editors of one arena see each other live; a stale edit is merged, an edit of a deleted element refused', async () => {
  const { id } = await newArena();
  let withhold = false;
  const alice = await openStudio(studio.browser, studio.server, id);
  const bob = await openStudio(studio.browser, studio.server, id, { withholding: () => withhold });
  await toolButton(alice, 'obstacle').click();
  await clickAt(alice, 0.3, 0.3);
  await bob.waitForSelector('#arena [data-collection="obstacles"]');
  assert.match(await bob.textContent('#toast'), /changed by editor-/);

  // A script edits while Bob has not heard of it: Bob's next edit is stale, and merged.
  withhold = true;
  let current = (await studio.server.rest('GET', `/arenas/${id}`)).body;
  await studio.server.rest('PATCH', `/arenas/${id}`, { mission: { name: 'renamed by a script' } }, { 'If-Match': `"${current.revision}"` });
  await toolButton(bob, 'light').click();
  await clickAt(bob, -0.5, 0.5);
  const merged = await serverArena(studio.server, id, (a) => a.arena.lights.length === 1);
  assert.equal(merged.arena.mission.name, 'renamed by a script');
  assert.equal(merged.arena.obstacles.length, 1);
  await bob.waitForFunction(() => /merged/.test(document.querySelector('#toast').textContent));
  await alice.waitForSelector('#arena [data-collection="lights"]');

  // The script deletes the obstacle; Bob, still unaware, moves it: refused, and said so.
  current = (await studio.server.rest('GET', `/arenas/${id}`)).body;
  await studio.server.rest('PATCH', `/arenas/${id}`, { obstacles: [] }, { 'If-Match': `"${current.revision}"` });
  await toolButton(bob, 'select').click();
  await dragFrom(bob, [0.3, 0.3], [0.1, 0.1]);
  await bob.waitForFunction(() => /refused/.test(document.querySelector('#toast').textContent));
  const after = (await studio.server.rest('GET', `/arenas/${id}`)).body;
  assert.equal(after.arena.obstacles.length, 0);
  assert.equal(after.arena.lights.length, 1);
  await alice.close();
  await bob.close();
});

test('a cancelled Demonstration-Cho job resumes from the panel: the t-plot keeps its iterations and the design ends as one run through', async () => {
  const { id } = await newArena({ preset: 'aac' });
  const page = await openStudio(studio.browser, studio.server, id);
  await page.selectOption('#design-method', 'demo-cho');
  await page.fill('#design-budget', '1500');
  await page.fill('#design-iterations', '3');
  await page.fill('#design-length', '8');
  await page.fill('#design-seed', '6');
  assert.equal(await page.isDisabled('#design-resume'), true);  // no job yet
  await page.click('#design-start');
  await page.waitForFunction(() => document.querySelectorAll('#tplot circle').length >= 2, null, { timeout: 120000 });
  assert.equal(await page.isDisabled('#design-resume'), true);  // running
  await page.click('#design-cancel');
  await page.waitForFunction(() => /cancelled/.test(document.querySelector('#design-status').textContent), null, { timeout: 60000 });
  const cancelled = Number((await page.textContent('#design-status')).match(/^job (\d+)/)[1]);
  const kept = await page.locator('#tplot circle').count();
  assert.ok(kept >= 2 && kept < 4, `${kept} iterations before the cancel`);
  assert.equal(await page.textContent('#design-resume'), 'Resume');
  await page.click('#design-resume');
  await page.waitForFunction(() => /finished/.test(document.querySelector('#design-status').textContent), null, { timeout: 120000 });
  const resumed = Number((await page.textContent('#design-status')).match(/^job (\d+)/)[1]);
  assert.ok(resumed > cancelled);
  assert.equal(await page.locator('#tplot circle').count(), 4);
  assert.equal(await page.isDisabled('#design-resume'), true);  // finished
  // Over simulations the t-plot's x axis ends at the runs the last iteration had cost.
  const last = (await studio.server.rest('GET', `/jobs/${resumed}/result`)).body.t_curve.at(-1);
  await page.selectOption('#tplot-axis', 'simulations');
  const ticks = await page.locator('#tplot text.tick').allTextContents();
  assert.ok(ticks.includes(String(last.runs_used)), `${ticks} has no tick at ${last.runs_used}`);
  assert.ok((await page.locator('#tplot text.axis-label').allTextContents()).includes('simulations'));
  assert.match(await page.textContent('#design-status'), /% of the evaluations from the run cache$/);
  await page.selectOption('#tplot-axis', 'iteration');
  assert.ok((await page.locator('#tplot text.tick').allTextContents()).includes('3'));
  const job = (await studio.server.rest('GET', `/jobs/${resumed}`)).body;
  assert.equal(job.restarted_from, cancelled);
  const old = (await studio.server.rest('GET', `/jobs/${cancelled}`)).body;
  assert.deepEqual(job.events.slice(0, old.events.length).map((e) => e.event), old.events.map((e) => e.event));
  // The same design as a job run through without a stop.
  const through = (await studio.server.rest('POST', '/jobs', { method: 'demo-cho', arena_id: id, budget: 1500, iterations: 3, length_s: 8, seed: 6 })).body;
  let end;
  for (let k = 0; k < 1200 && !['finished', 'failed'].includes((end = (await studio.server.rest('GET', `/jobs/${through.id}`)).body).status); ++k)
    await new Promise((r) => setTimeout(r, 100));
  assert.equal(end.status, 'finished');
  const [a, b] = [(await studio.server.rest('GET', `/jobs/${resumed}/result`)).body, (await studio.server.rest('GET', `/jobs/${through.id}/result`)).body];
  assert.deepEqual(a.t_curve.map((e) => [e.design, e.t]), b.t_curve.map((e) => [e.design, e.t]));
  assert.deepEqual(a.best, b.best);
  assert.deepEqual(page.errors, []);
  await page.close();
});

test('the design panel runs Demonstration-Cho, draws its t-plot live, shows the best PFSM and plays a run back', async () => {
  const { id } = await newArena({ preset: 'aac' });
  const page = await openStudio(studio.browser, studio.server, id);
  await page.selectOption('#design-method', 'evostick');
  assert.equal(await page.isDisabled('#design-test'), true);  // EvoStick does not race
  await page.selectOption('#design-method', 'demo-cho');
  assert.equal(await page.isDisabled('#design-test'), false);
  await page.fill('#design-budget', '60');
  await page.fill('#design-iterations', '2');
  await page.fill('#design-length', '10');
  await page.fill('#design-evaluate', '3');
  await page.selectOption('#design-test', 't-test');
  // Each protocol brings its default timing of the features: over the run, at the end for the thesis's.
  assert.equal(await page.inputValue('#design-features-over'), 'run');
  // ... and the arena's demonstrations: those that hold at the end take the run's second half.
  await page.click('summary:has-text("Arena")');
  await page.selectOption('#arena-demonstrations-hold', 'at-the-end');
  await serverArena(studio.server, id, (a) => a.arena.mission.demonstrations_hold === 'at-the-end');
  assert.equal(await page.inputValue('#design-features-over'), 'late');
  await page.selectOption('#design-protocol', 'thesis');
  assert.equal(await page.inputValue('#design-features-over'), 'end');
  await page.selectOption('#design-features-over', 'run');
  await page.click('#design-start');
  await page.waitForFunction(() => /finished/.test(document.querySelector('#design-status').textContent), null, { timeout: 120000 });
  // The runs it made against those it planned; no time left once it is done.
  assert.match(await page.textContent('#design-status'), /^job \d+: finished after 2 of its 2 iterations; it made [\d,]+ runs for a budget of 2 × 60$/);
  // The held-out score the job was asked for, as the stored result has it.
  await page.waitForFunction(() => /held-out score/.test(document.querySelector('#best-score').textContent));
  const jobId = Number((await page.textContent('#design-status')).match(/^job (\d+)/)[1]);
  const stored = (await studio.server.rest('GET', `/jobs/${jobId}/result`)).body;
  assert.equal(stored.held_out.runs, 3);
  assert.equal(stored.test_type, 't-test');
  assert.equal(stored.protocol, 'thesis');
  assert.equal(stored.features_over, 'run');
  assert.match(await page.textContent('#best-score'), new RegExp(`^held-out score ${stored.held_out.mean.toFixed(1)} \\(sd ${stored.held_out.sd.toFixed(1)}\\) over 3 runs, t `));
  assert.equal(await page.locator('#tplot circle').count(), 3);
  // The reward map: the best design's iteration, then the one whose t-plot point is clicked.
  assert.equal(await page.isHidden('#reward-map'), true);
  await page.check('#reward-toggle');
  await page.waitForFunction(() => { const img = document.querySelector('#reward-map'); return !img.hidden && img.complete && img.naturalWidth === 520; }, null, { timeout: 60000 });
  assert.match(await page.textContent('#reward-iteration'), /best design/);
  await page.locator('#tplot circle').first().dispatchEvent('click');
  assert.match(await page.getAttribute('#reward-map', 'src'), /iteration=0/);
  assert.equal(await page.textContent('#reward-iteration'), '(iteration 0)');
  await page.waitForFunction(() => { const img = document.querySelector('#reward-map'); return img.complete && img.naturalWidth === 520; }, null, { timeout: 60000 });
  assert.match(await page.textContent('#best-design'), /^--nstates/);
  await page.waitForFunction(() => { const img = document.querySelector('#best-fsm'); return !img.hidden && img.complete && img.naturalWidth === 520; });
  // The PFSM shown is simplified for the arena and filled by its use; the one designed is a link away.
  assert.match(await page.getAttribute('#best-fsm', 'src'), /simplify=1&usage=1/);
  const original = await page.getAttribute('#best-fsm-original', 'href');
  assert.doesNotMatch(original, /simplify/);
  assert.equal((await studio.server.rest('GET', original.replace(/^\/api\/v1/, ''))).status, 200);
  await page.click('#simulate-best');
  await page.waitForFunction(() => /played/.test(document.querySelector('#playback').textContent), null, { timeout: 60000 });
  assert.equal(await page.locator('#arena .epuck.playback').count(), 20);
  // Every robot coloured by the PFSM state it ended in, as the run's trace gives them.
  const run = (await studio.server.rest('POST', '/simulate', { arena_id: id, fsm_config: stored.best.fsm_config, seed: 1, trace: true })).body;
  const lastStates = run.trace.ticks[run.trace.ticks.length - 1].states;
  for (let r = 0; r < 20; r += 1)
    assert.equal(await page.locator(`#arena .epuck.playback >> nth=${r}`).getAttribute('class'), `epuck playback state-${lastStates[r] % 4}`);
  assert.match(await page.textContent('#playback'), /^played/);
  await shot(page, 'design-panel');
  assert.deepEqual(page.errors, []);
  await page.close();
});
