// web/src/timeline.js: seeks land on ticks, play advances by wall time × speed, the hash round-trips.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { Timeline, parseHash, formatHash, formatTime } from '../src/timeline.js';

test('seek snaps to the tick grid and clamps to the run', () => {
  const tl = new Timeline(0, 15.5, 0.001);
  tl.seek(4.30004);
  assert.equal(tl.t, 4.3);
  tl.seek(99);
  assert.equal(tl.t, 15.5);
  tl.seek(-1);
  assert.equal(tl.t, 0);
  tl.seek(NaN);
  assert.equal(tl.t, 0);
});

test('steps of a tick and of 0.1 s', () => {
  const tl = new Timeline(0, 10, 0.001);
  tl.seek(4.3);
  tl.stepTicks(1);
  assert.ok(Math.abs(tl.t - 4.301) < 1e-12);
  tl.stepTicks(-2);
  assert.ok(Math.abs(tl.t - 4.299) < 1e-12);
  tl.seek(tl.t + 0.1);
  assert.ok(Math.abs(tl.t - 4.399) < 1e-12);
});

test('play advances wall time × speed and stops at the end', () => {
  const tl = new Timeline(0, 2, 0.001);
  let seen = 0;
  tl.onChange(() => seen++);
  tl.advance(1);
  assert.equal(tl.t, 0, 'paused: no advance');
  tl.play();
  tl.advance(0.5);
  assert.equal(tl.t, 0.5);
  tl.setSpeed(4);
  tl.advance(0.25);
  assert.equal(tl.t, 1.5);
  tl.setSpeed(3);  // not one of the offered speeds
  assert.equal(tl.speed, 4);
  tl.advance(1);
  assert.equal(tl.t, 2);
  assert.equal(tl.playing, false);
  tl.play();  // from the end: starts again
  assert.equal(tl.t, 0);
  assert.ok(seen >= 6);
});

test('the URL hash holds the time', () => {
  assert.equal(parseHash('#t=4.3'), 4.3);
  assert.equal(parseHash('#4.3'), 4.3);
  assert.equal(parseHash('#t=12'), 12);
  assert.equal(parseHash(''), null);
  assert.equal(parseHash('#t=abc'), null);
  assert.equal(formatHash(4.3), '#t=4.3');
  assert.equal(formatHash(4.2999999), '#t=4.3');
  assert.equal(formatHash(0.1234567), '#t=0.123');
  assert.equal(parseHash(formatHash(7.25)), 7.25);
  assert.equal(formatTime(4.3), '4.300 s');
});
