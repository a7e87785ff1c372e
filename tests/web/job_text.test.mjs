// A design job in the page's words (web/js/job_text.js), without a browser.
import assert from 'node:assert/strict';
import { test } from 'node:test';
import { endingText, jobSummary, queueText, settingsText } from '../../web/js/job_text.js';

const demoCho = { id: 4, method: 'demo-cho', settings: { iterations: 5, budget: 1000, seed: 1, protocol: 'incremental', patience: 3, length_s: 0 } };

test('the settings read as the design form names them: the budget is per iteration', () => {
  assert.equal(settingsText(demoCho), '5 iterations × 1,000 runs, seed 1, incremental');
  assert.equal(settingsText({ method: 'chocolate', settings: { budget: 2000, seed: 7, length_s: 60 } }), '2,000 runs, seed 7, 60 s runs');
});

test('a design the stop rule ended says so, with the iterations and runs it made against its budget', () => {
  const job = { ...demoCho, status: 'finished', ending: { end: 'no-progress', iterations: 3, runs_used: 1986 } };
  assert.equal(endingText(job), ' after 3 of its 5 iterations: t fell no further for 3 iterations in a row (the stop rule); it made 1,986 runs for a budget of 5 × 1,000');
  assert.equal(jobSummary(job), `finished${endingText(job)}`);
  const all = { ...demoCho, status: 'finished', ending: { end: 'iterations', iterations: 5, runs_used: 5010 } };
  assert.equal(jobSummary(all), 'finished after 5 of its 5 iterations; it made 5,010 runs for a budget of 5 × 1,000');
  const objective = { method: 'evostick', settings: { budget: 500, seed: 2 }, status: 'finished', ending: { end: 'budget', runs_used: 500 } };
  assert.equal(jobSummary(objective), 'finished; it made 500 runs for a budget of 500');
});

test('a queued job says where it stands and what it waits for', () => {
  const job = { ...demoCho, status: 'queued', queue_position: 2, waits_for: [{ id: 2, status: 'running' }, { id: 3, status: 'queued' }] };
  assert.equal(queueText(job), ', 2nd in line: waits for job 2 (running), job 3 (queued)');
  assert.equal(jobSummary(job), 'queued, 2nd in line: waits for job 2 (running), job 3 (queued)');
  assert.equal(queueText({ ...job, queue_position: 11, waits_for: [] }), ', 11th in line');
  assert.equal(jobSummary({ ...demoCho, status: 'running', progress: { used: 322, planned: 5010 } }), 'running, 322 of 5,010 runs');
  assert.equal(jobSummary({ ...demoCho, status: 'cancelled', error: 'cancelled before it started' }), 'cancelled (cancelled before it started)');
});

test('an experiment names its designs per method and says how many are done and why it ended', () => {
  const job = { id: 6, method: 'experiment', settings: { designs: 2, methods: ['demo-cho', 'chocolate'], budget: 300, iterations: 4, seed: 5, length_s: 0 } };
  assert.equal(settingsText(job), '2 designs of Demonstration-Cho, Objective-Cho, 300 runs each (per iteration, 4 iterations, for Demonstration-Cho), seed 5');
  assert.equal(settingsText({ ...job, settings: { ...job.settings, designs: 1, methods: ['evostick'] } }), '1 design of Objective-Evo, 300 runs each, seed 5');
  assert.equal(jobSummary({ ...job, status: 'running', event_count: 3, progress: { used: 900, planned: 1500 } }), 'running, 3 of 4 designs done, 900 of 1,500 runs');
  assert.equal(jobSummary({ ...job, status: 'finished', ending: { end: 'designs', designs: 4, runs_used: 2412 } }),
               'finished: all 4 designs done, which made 2,412 runs');
  assert.equal(endingText({ ...job, ending: { end: 'stopped', designs: 1, runs_used: 300 } }), ': stopped after 1 design, which made 300 runs');
});
