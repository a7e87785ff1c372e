// The browser studio end to end: Debian's chromium against a real `studio serve`.
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { after, before, test } from 'node:test';
import { clickAt, dragFrom, openBrowser, openStudio, serverArena, sourceDir, startServer } from './harness.mjs';

let server, browser;
before(async () => {
  server = await startServer();
  browser = await openBrowser();
});
after(async () => {
  await browser?.close();
  await server?.stop();
});

const newArena = async (body = {}) => (await server.rest('POST', '/arenas', body)).body;
const toolButton = (page, name) => page.locator(`#palette button[data-tool="${name}"]`);

test('the palette places every kind of element where the user clicks, and its menu edits it', async () => {
  const page = await openStudio(browser, server);
  await page.selectOption('#new-preset', '');
  await page.click('#new-arena');
  await page.waitForSelector('#arena .floor');
  const id = Number(/arena=(\d+)/.exec(page.url())[1]);

  await toolButton(page, 'disk').click();
  await clickAt(page, 0.5, 0.3);
  let arena = await serverArena(server, id, (a) => a.arena.patches.length === 1);
  assert.deepEqual(arena.arena.patches[0].center, [0.5, 0.3]);
  assert.equal(arena.arena.patches[0].color, 'black');
  await page.waitForSelector('#arena [data-collection="patches"]');

  // The element's menu: white, larger.
  await page.selectOption('#inspector select[name="color"]', 'white');
  arena = await serverArena(server, id, (a) => a.arena.patches[0].color === 'white');
  await page.fill('#inspector input[name="diameter"]', '0.4');
  await page.press('#inspector input[name="diameter"]', 'Enter');
  arena = await serverArena(server, id, (a) => a.arena.patches[0].diameter === 0.4);

  for (const [tool, collection, at] of [['quad', 'patches', [-0.5, 0.4]], ['spawn-disk', 'spawns', [0, -0.5]], ['spawn-quad', 'spawns', [0.6, -0.5]],
                                        ['obstacle', 'obstacles', [-0.4, -0.3]], ['light', 'lights', [0, 1.0]]]) {
    const before = arena.arena[collection].length;
    await toolButton(page, tool).click();
    await clickAt(page, ...at);
    arena = await serverArena(server, id, (a) => a.arena[collection].length === before + 1);
  }
  assert.equal(arena.arena.patches[1].kind, 'quad');
  assert.equal(arena.arena.spawns[1].kind, 'quad');
  assert.deepEqual(arena.arena.lights[0].position, [0, 1]);
  assert.deepEqual(page.errors, []);
  await page.close();
});

test('drag moves an element; Delete, Ctrl+Z and Ctrl+Shift+Z delete, restore and delete it again', async () => {
  const { id } = await newArena();
  await server.rest('PATCH', `/arenas/${id}`, { patches: [{ kind: 'disk', center: [0.2, 0.2], diameter: 0.3, color: 'black' }] }, { 'If-Match': '"1"' });
  const page = await openStudio(browser, server, id);
  await page.waitForSelector('#arena [data-collection="patches"]');
  await dragFrom(page, [0.2, 0.2], [-0.3, 0.5]);
  let arena = await serverArena(server, id, (a) => a.arena.patches[0].center[0] === -0.3);
  assert.deepEqual(arena.arena.patches[0].center, [-0.3, 0.5]);
  await page.keyboard.press('Delete');
  arena = await serverArena(server, id, (a) => a.arena.patches.length === 0);
  await page.keyboard.press('Control+z');
  arena = await serverArena(server, id, (a) => a.arena.patches.length === 1);
  assert.deepEqual(arena.arena.patches[0].center, [-0.3, 0.5]);
  await page.keyboard.press('Control+z');  // the move, undone
  arena = await serverArena(server, id, (a) => a.arena.patches[0].center[0] === 0.2);
  await page.keyboard.press('Control+Shift+z');
  arena = await serverArena(server, id, (a) => a.arena.patches[0].center[0] === -0.3);
  // Escape leaves a tool and the selection.
  await toolButton(page, 'disk').click();
  await page.keyboard.press('Escape');
  assert.equal(await toolButton(page, 'select').getAttribute('aria-pressed'), 'true');
  assert.equal(await page.locator('#arena .selected').count(), 0);
  await page.close();
});

test('e-pucks placed and saved with Demo become a demonstration; it can be renamed, previewed and deleted', async () => {
  const { id } = await newArena();
  const page = await openStudio(browser, server, id);
  await toolButton(page, 'epuck').click();
  for (const [x, y] of [[0, 0], [0.2, 0], [0, 0.2]]) await clickAt(page, x, y);
  assert.equal(await page.locator('#arena .epuck.pending').count(), 3);
  await page.fill('#demo-name', 'three on the spot');
  await page.click('#demo');
  let arena = await serverArena(server, id, (a) => a.arena.demonstrations.length === 1);
  assert.equal(arena.arena.demonstrations[0].name, 'three on the spot');
  assert.deepEqual(arena.arena.demonstrations[0].robots.map((r) => r.position), [[0, 0], [0.2, 0], [0, 0.2]]);
  await page.waitForFunction(() => document.querySelectorAll('#arena .epuck.pending').length === 0);
  await page.click('#demos li button:has-text("Preview")');
  assert.equal(await page.locator('#arena .epuck.preview').count(), 3);
  await page.fill('#demos li input', 'renamed');
  await page.press('#demos li input', 'Enter');
  arena = await serverArena(server, id, (a) => a.arena.demonstrations[0].name === 'renamed');
  await page.click('#demos li button.danger');
  arena = await serverArena(server, id, (a) => a.arena.demonstrations.length === 0);
  await page.close();
});

test('Build saves the arena as a named .argos file, downloaded and stored on the server; Open file reads one', async () => {
  const { id } = await newArena({ preset: 'sac' });
  const page = await openStudio(browser, server, id);
  await page.fill('#build-name', 'my_shelter');
  const [download] = await Promise.all([page.waitForEvent('download'), page.click('#build')]);
  assert.equal(download.suggestedFilename(), 'my_shelter.argos');
  const text = readFileSync(await download.path(), 'utf8');
  assert.match(text, /<argos-configuration>/);
  assert.match(text, /<demonstration /);
  const builds = (await server.rest('GET', '/builds')).body.builds;
  assert.ok(builds.some((b) => b.name === 'my_shelter' && b.arena_id === id));

  await page.setInputFiles('#open-file', `${sourceDir}assets/missions/cfa.argos`);
  await page.waitForFunction((old) => !location.hash.endsWith(`=${old}`), id);
  assert.equal(await page.inputValue('#arena-name'), 'CFA');
  // A file that is not an arena: a clear message, nothing opened.
  await page.setInputFiles('#open-file', { name: 'broken.argos', mimeType: 'application/xml', buffer: Buffer.from('<argos-configuration><arena') });
  await page.waitForSelector('#toast.error');
  assert.match(await page.textContent('#toast'), /broken\.argos/);
  await page.close();
});

test('an impossible element is refused with the problem shown, and nothing is saved', async () => {
  const { id } = await newArena();
  const page = await openStudio(browser, server, id);
  await toolButton(page, 'disk').click();
  await clickAt(page, 1.3, 1.2);  // in the view, outside the walls
  await page.waitForSelector('#toast.error');
  assert.match(await page.textContent('#toast'), /Not saved/);
  await page.waitForSelector('#problems li.error');
  const arena = (await server.rest('GET', `/arenas/${id}`)).body;
  assert.equal(arena.revision, 1);
  assert.equal(arena.arena.patches.length, 0);
  await page.close();
});

test('two editors of one arena see each other live; a stale edit is merged, an edit of a deleted element refused', async () => {
  const { id } = await newArena();
  let withhold = false;
  const alice = await openStudio(browser, server, id);
  const bob = await openStudio(browser, server, id, { withholding: () => withhold });
  await toolButton(alice, 'obstacle').click();
  await clickAt(alice, 0.3, 0.3);
  await bob.waitForSelector('#arena [data-collection="obstacles"]');
  assert.match(await bob.textContent('#toast'), /changed by editor-/);

  // A script edits while Bob has not heard of it: Bob's next edit is stale, and merged.
  withhold = true;
  let current = (await server.rest('GET', `/arenas/${id}`)).body;
  await server.rest('PATCH', `/arenas/${id}`, { mission: { name: 'renamed by a script' } }, { 'If-Match': `"${current.revision}"` });
  await toolButton(bob, 'light').click();
  await clickAt(bob, -0.5, 0.5);
  const merged = await serverArena(server, id, (a) => a.arena.lights.length === 1);
  assert.equal(merged.arena.mission.name, 'renamed by a script');
  assert.equal(merged.arena.obstacles.length, 1);
  await bob.waitForFunction(() => /merged/.test(document.querySelector('#toast').textContent));
  await alice.waitForSelector('#arena [data-collection="lights"]');

  // The script deletes the obstacle; Bob, still unaware, moves it: refused, and said so.
  current = (await server.rest('GET', `/arenas/${id}`)).body;
  await server.rest('PATCH', `/arenas/${id}`, { obstacles: [] }, { 'If-Match': `"${current.revision}"` });
  await toolButton(bob, 'select').click();
  await dragFrom(bob, [0.3, 0.3], [0.1, 0.1]);
  await bob.waitForFunction(() => /refused/.test(document.querySelector('#toast').textContent));
  const after = (await server.rest('GET', `/arenas/${id}`)).body;
  assert.equal(after.arena.obstacles.length, 0);
  assert.equal(after.arena.lights.length, 1);
  await alice.close();
  await bob.close();
});

test('the design panel runs Demonstration-Cho, draws its t-plot live, shows the best PFSM and plays a run back', async () => {
  const { id } = await newArena({ preset: 'aac' });
  const page = await openStudio(browser, server, id);
  await page.selectOption('#design-method', 'demo-cho');
  await page.fill('#design-budget', '60');
  await page.fill('#design-iterations', '2');
  await page.fill('#design-length', '10');
  await page.click('#design-start');
  await page.waitForFunction(() => /finished/.test(document.querySelector('#design-status').textContent), null, { timeout: 120000 });
  assert.equal(await page.locator('#tplot circle').count(), 3);
  assert.match(await page.textContent('#best-design'), /^--nstates/);
  await page.waitForFunction(() => { const img = document.querySelector('#best-fsm'); return !img.hidden && img.complete && img.naturalWidth === 520; });
  await page.click('#simulate-best');
  await page.waitForFunction(() => /played/.test(document.querySelector('#playback').textContent), null, { timeout: 60000 });
  assert.equal(await page.locator('#arena .epuck.playback').count(), 20);
  await page.screenshot({ path: process.env.SCREENSHOT ?? '/tmp/sms-editor.png' });
  assert.deepEqual(page.errors, []);
  await page.close();
});
