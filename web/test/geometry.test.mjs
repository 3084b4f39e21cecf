// web/src/geometry.js against hand values and src/render/scene.cpp's colours.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { gainModeColor, jointColor, mix, convexHull, touchingPoints, footprints, boundarySegments } from '../src/geometry.js';

const close = (a, b, tol = 1e-6) => a.every((v, i) => Math.abs(v - b[i]) <= tol);

test('leg colours are scene.cpp gainModeColor: blue low, green middle, red high, blended', () => {
  assert.ok(close(gainModeColor(-1), [0.22, 0.42, 0.88]));
  assert.ok(close(gainModeColor(0), [0.30, 0.72, 0.36]));
  assert.ok(close(gainModeColor(1), [0.88, 0.30, 0.22]));
  assert.ok(close(gainModeColor(0.5), [0.59, 0.51, 0.29]));
  assert.ok(close(gainModeColor(-0.25), [0.28, 0.645, 0.49]));
  assert.ok(close(gainModeColor(NaN), gainModeColor(0)));
  assert.ok(close(jointColor([1, 1, 1]), mix([1, 1, 1], [0.15, 0.15, 0.18], 0.45)));
  assert.ok(close(jointColor([1, 1, 1]), [0.6175, 0.6175, 0.631]));
});

test('convex hull of a sole: its four corners, counter-clockwise, interior points dropped', () => {
  const pts = [[0, 0], [0.3, 0], [0.3, 0.1], [0, 0.1], [0.1, 0.05], [0.15, 0], [0.2, 0.1]];
  const h = convexHull(pts);
  assert.deepEqual(h, [[0, 0], [0.3, 0], [0.3, 0.1], [0, 0.1]]);
  let area = 0;
  for (let k = 0; k < h.length; k++) area += h[k][0] * h[(k + 1) % h.length][1] - h[(k + 1) % h.length][0] * h[k][1];
  assert.ok(Math.abs(area / 2 - 0.03) < 1e-12, 'ccw, 0.3 × 0.1 m');
  assert.equal(convexHull([[0, 0], [1, 1]]).length, 2);
});

test('touch masks pick the sole points by bit', () => {
  const pts = ['p0', 'p1', 'p2', 'p3', 'p4'];
  assert.deepEqual(touchingPoints(0b10101, pts), ['p0', 'p2', 'p4']);
  assert.deepEqual(touchingPoints(0, pts), []);
  assert.deepEqual(touchingPoints(255, pts.slice(0, 3)), ['p0', 'p1', 'p2']);
});

test('footprints: a sole that stood 0.1 s leaves one, a touch that lifts sooner none', () => {
  const time = [], contact = [], x = [], y = [];
  for (let i = 0; i <= 100; i++) {
    const t = i * 0.01;
    time.push(t);
    // on from the start (a print at 0.1 s); off 0.3–0.4; a 0.05 s touch at 0.4–0.45; on again from 0.6
    contact.push(t < 0.3 || (t >= 0.4 && t < 0.45) || t >= 0.6 ? 1 : 0);
    x.push(t); y.push(0);
  }
  const prints = footprints(time, contact, x, y);
  assert.equal(prints.length, 2);
  assert.ok(Math.abs(prints[0].t - 0.1) < 1e-9);
  assert.ok(Math.abs(prints[1].t - 0.7) < 1e-9);
});

test('the scheduler boundaries sit at −0.8 D, 0, +0.8 D across the ZMP frame', () => {
  const segs = boundarySegments(1, 2, 0, 0.1);
  assert.equal(segs.length, 3);
  assert.ok(close(segs[0][0], [0.8, 1.92]) && close(segs[0][1], [1.2, 1.92]));
  assert.ok(close(segs[2][0], [0.8, 2.08]));
  const turned = boundarySegments(0, 0, Math.PI / 2, 0.1);  // facing +y: left is −x
  assert.ok(close(turned[2][0], [-0.08, -0.2]));
  assert.deepEqual(boundarySegments(NaN, 0, 0, 0.1), []);
});
