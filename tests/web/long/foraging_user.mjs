// A user's Foraging, end to end in the browser (a check of minutes, not a ctest): from an empty
// arena, two sources, a nest and the light, a flow demonstrated from the sources to the nest,
// a design with the panel's defaults (Demonstration-Cho, 5 iterations of 1,000 runs); its best
// controller is then scored on the Foraging preset on the 100 held-out seeds 100000-100099.
// Usage: STUDIO=build/studio/studio node tests/web/long/foraging_user.mjs OUT_DIR
import { execFileSync } from 'node:child_process';
import { mkdirSync, writeFileSync } from 'node:fs';
import { clickAt, drawForagingFloor, openBrowser, openStudio, serverArena, setInspectorField, sourceDir, startServer, studioBinary } from '../harness.mjs';

const out = process.argv[2] ?? '/tmp/foraging-user';
mkdirSync(out, { recursive: true });
const server = await startServer();
const browser = await openBrowser();
try {
  const page = await openStudio(browser, server);
  await page.selectOption('#new-preset', '');
  await page.click('#new-arena');
  await page.waitForSelector('#arena .floor');
  const id = Number(/arena=(\d+)/.exec(page.url())[1]);
  await page.click('summary:has-text("Arena")');
  await page.selectOption('#arena-shape', 'dodecagon');
  await page.selectOption('#arena-objective', 'Foraging');
  await page.fill('#arena-length', '250');
  await page.press('#arena-length', 'Enter');
  await serverArena(server, id, (a) => a.arena.mission.length_s === 250);
  await drawForagingFloor(page);
  await page.click('#palette button[data-tool="light"]');
  await clickAt(page, 0, -1.3);
  await setInspectorField(page, 'height', 0.75);
  await setInspectorField(page, 'intensity', 5);
  await page.click('#palette button[data-tool="flow"]');
  await page.check('#flow-by-colour');
  await clickAt(page, 0.75, 0);
  await clickAt(page, 0, -0.9);
  await page.fill('#demo-name', 'carry to the nest');
  await page.click('#demo');
  const arena = await serverArena(server, id, (a) => a.arena.demonstrations.length === 1);
  writeFileSync(`${out}/arena.json`, JSON.stringify(arena.arena, null, 1));
  await page.screenshot({ path: `${out}/arena.png` });

  await page.selectOption('#design-method', 'demo-cho');
  await page.click('#design-start');
  const started = Date.now();
  let job;
  for (;;) {
    await new Promise((r) => setTimeout(r, 5000));
    const jobs = (await server.rest('GET', `/jobs?arena_id=${id}`)).body;
    job = jobs.jobs?.[0] ?? jobs[0];
    if (job && ['finished', 'failed', 'cancelled'].includes(job.status)) break;
  }
  console.log(`job ${job.id}: ${job.status} after ${Math.round((Date.now() - started) / 1000)} s`);
  await page.screenshot({ path: `${out}/design.png` });
  const result = (await server.rest('GET', `/jobs/${job.id}/result`)).body;
  writeFileSync(`${out}/result.json`, JSON.stringify(result, null, 1));
  const fsm = result.best.fsm_config ?? result.best.controller;
  const held = (arenaFile) => execFileSync(studioBinary, ['simulate', arenaFile, '--fsm-config', fsm, '--seed', '100000', '--runs', '100'], { encoding: 'utf8' }).trim().split('\n').pop();
  const onPreset = held(`${sourceDir}assets/missions/foraging.json`);
  const onOwn = held(`${out}/arena.json`);
  const text = `best controller: ${fsm}\non the Foraging preset, seeds 100000-100099: ${onPreset}\non the user's arena, the same seeds: ${onOwn}\n`;
  writeFileSync(`${out}/held-out.txt`, text);
  console.log(text);
  if (page.errors.length) console.log('page errors:', page.errors);
} finally {
  await browser.close();
  await server.stop();
}
