// The browser's time-left estimate (web/js/run_rate.js), without a browser.
import assert from 'node:assert/strict';
import { test } from 'node:test';
import { MEMORY_SECONDS, RunRate, durationText } from '../../web/js/run_rate.js';

// `pace` runs per second reported every 0.2 s from `from` to `to` seconds; returns the runs done.
const report = (rate, done, pace, from, to) => {
  for (let t = from + 0.2; t <= to + 1e-9; t += 0.2) rate.observe(done + Math.floor(pace * (t - from) + 1e-9), t);
  return done + Math.floor(pace * (to - from) + 1e-9);
};

test('no estimate before the pace is known; a job joined late is not counted from its start', () => {
  const rate = new RunRate();
  assert.equal(rate.secondsLeft(100), null);
  rate.observe(3000, 500);  // the panel subscribed to a job 3,000 runs in
  assert.equal(rate.secondsLeft(100), null);
  report(rate, 3000, 10, 500, 530);
  assert.ok(Math.abs(rate.secondsLeft(100) - 10) < 0.2);
});

test('a pause fades out of the estimate within a few minutes', () => {
  const rate = new RunRate();
  let done = report(rate, 0, 10, 0, 300);
  done += 10;
  rate.observe(done, 900);
  assert.ok(rate.secondsLeft(1000) > 1000);
  done = report(rate, done, 10, 900, 900 + 8 * MEMORY_SECONDS);
  assert.ok(Math.abs(rate.secondsLeft(1000) - 100) < 1.5);
});

test('a quick first report does not set the pace', () => {
  const rate = new RunRate();
  rate.observe(0, 0);
  rate.observe(500, 0.5);  // a batch all done at once
  report(rate, 500, 10, 0.5, 30.5);
  const left = rate.secondsLeft(800);
  assert.ok(left >= 30.5 && left < 80, `${left}`);
});

test('a job that starts again resets the starting point', () => {
  const rate = new RunRate();
  report(rate, 0, 10, 0, 60);
  rate.observe(5, 61);
  report(rate, 5, 2, 61, 400);
  assert.ok(Math.abs(rate.secondsLeft(100) - 50) < 1);
});

test('durations read as people say them', () => {
  assert.equal(durationText(0.2), '1 s');
  assert.equal(durationText(45), '45 s');
  assert.equal(durationText(200), '3 min');
  assert.equal(durationText(7500), '2 h 05 min');
});
