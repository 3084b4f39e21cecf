// web/src/data.js against hand values: RFC 4648's base64 vectors, IEEE 754 bit patterns, linear
// interpolation, and rotations whose results are known in closed form.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { base64Bytes, decodeFloats, decodeTable, indexAtOrBefore, bracket, sampleAt, poseAt, transformPoint, jointsOf } from '../src/data.js';

const near = (a, b, tol, what) => assert.ok(Math.abs(a - b) <= tol, `${what}: ${a} vs ${b} (tol ${tol})`);

test('base64 decodes RFC 4648 section 10 vectors', () => {
  const text = (b64) => String.fromCharCode(...base64Bytes(b64));
  assert.equal(text('Zg=='), 'f');
  assert.equal(text('Zm8='), 'fo');
  assert.equal(text('Zm9v'), 'foo');
  assert.equal(text('Zm9vYmFy'), 'foobar');
});

test('float32 and float64 little-endian bit patterns', () => {
  // 1.0f = 0x3f800000 (bytes 00 00 80 3f), -2.5f = 0xc0200000; 1.0 = 0x3ff0000000000000
  assert.deepEqual(Array.from(decodeFloats(Buffer.from([0, 0, 0x80, 0x3f, 0, 0, 0x20, 0xc0]).toString('base64'))), [1, -2.5]);
  assert.deepEqual(Array.from(decodeFloats(Buffer.from([0, 0, 0, 0, 0, 0, 0xf0, 0x3f]).toString('base64'), true)), [1]);
  assert.ok(Number.isNaN(decodeFloats(Buffer.from([0, 0, 0xc0, 0x7f]).toString('base64'))[0]));
  assert.throws(() => decodeFloats(Buffer.from([1, 2, 3]).toString('base64')), /not a whole number/);
});

const pack = (arr, f64) => {
  const t = f64 ? new Float64Array(arr) : new Float32Array(arr);
  return Buffer.from(t.buffer).toString('base64');
};

test('a table names what is missing', () => {
  const table = decodeTable({ rows: 2, columns: ['a', 'b'], time: pack([0, 1], true), data: pack([1, 2, 3, 4]) }, 'x.csv');
  assert.deepEqual(Array.from(table.column('b')), [3, 4]);
  assert.throws(() => table.column('c'), /x.csv: no column "c"/);
  assert.throws(() => decodeTable({ rows: 3, columns: ['a'], time: pack([0, 1], true), data: pack([1, 2]) }, 'y.csv'), /y.csv: 2 times for 3 rows/);
  assert.throws(() => decodeTable({ rows: 2, columns: ['a'] }, 'z.csv'), /z.csv: no "time"/);
});

test('lookup by time: bracket and linear interpolation', () => {
  const t = Float64Array.from([0, 0.01, 0.02, 0.03]);
  assert.equal(indexAtOrBefore(t, -1), 0);
  assert.equal(indexAtOrBefore(t, 0.015), 1);
  assert.equal(indexAtOrBefore(t, 0.02), 2);
  assert.equal(indexAtOrBefore(t, 9), 3);
  const b = bracket(t, 0.0125);
  assert.equal(b.i, 1);
  near(b.f, 0.25, 1e-12, 'fraction');
  near(sampleAt(t, [0, 10, 30, 60], 0.015), 20, 1e-9, 'midway 10..30');
  assert.ok(Number.isNaN(sampleAt(t, [NaN, NaN, 1, 1], 0.005)));
});

test('poses: lerp of positions, nlerp of quaternions (45° midway between 0° and 90° about z)', () => {
  const c = Math.SQRT1_2;
  const cols = { b_x: [0, 2], b_y: [0, 0], b_z: [1, 1], b_qw: [1, c], b_qx: [0, 0], b_qy: [0, 0], b_qz: [0, c] };
  const poses = { time: Float64Array.from([0, 1]), column: (n) => cols[n] };
  const p = poseAt(poses, 'b', 0.5);
  near(p.p[0], 1, 1e-12, 'x');
  const angle = 2 * Math.atan2(p.q[3], p.q[0]);
  near(angle, Math.PI / 4, 1e-12, 'angle');
  // the short arc: −q is the same rotation
  const flipped = { ...cols, b_qw: [1, -c], b_qz: [0, -c] };
  const q = poseAt({ time: poses.time, column: (n) => flipped[n] }, 'b', 0.5).q;
  near(2 * Math.atan2(q[3], q[0]), Math.PI / 4, 1e-12, 'short arc');
});

test('a point in a body frame: 90° about z takes x to y', () => {
  const c = Math.SQRT1_2;
  const w = transformPoint({ p: [1, 2, 3], q: [c, 0, 0, c] }, [1, 0, 0.5]);
  near(w[0], 1, 1e-12, 'x');
  near(w[1], 3, 1e-12, 'y');
  near(w[2], 3.5, 1e-12, 'z');
  // 180° about x: y → −y, z → −z
  const v = transformPoint({ p: [0, 0, 0], q: [0, 1, 0, 0] }, [0.3, 0.2, 0.1]);
  near(v[1], -0.2, 1e-12, 'y'); near(v[2], -0.1, 1e-12, 'z');
});

test('joints are the columns with _des and _pos', () => {
  assert.deepEqual(jointsOf({ names: ['time', 'a_des', 'a_pos', 'a_vel', 'b_des', 'c_pos'], has: (n) => ['a_pos'].includes(n) }), ['a']);
});
