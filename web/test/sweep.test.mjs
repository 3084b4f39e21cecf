// web/src/sweep.js: the map's layout and each cell's verdict.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { axisValues, cellVerdict, mapLayout } from '../src/sweep.js';

const cell = (index, scenario, f, a, extra = {}) => ({ index, scenario, set: { f, a }, fell: false, worst_max_abs_error_rad: 0.001 * (index + 1), ...extra });

test('two keys: one grid per scenario, every cell in its place', () => {
  const cells = [cell(0, 's', 0.3, 0.08), cell(1, 's', 0.3, 0.12), cell(2, 's', 0.5, 0.08), cell(3, 's', 0.5, 0.12), cell(4, 'u', 0.3, 0.08)];
  const maps = mapLayout(cells, ['f', 'a']);
  assert.equal(maps.length, 2);
  assert.deepEqual(maps[0].xs, [0.3, 0.5]);
  assert.deepEqual(maps[0].ys, [0.08, 0.12]);
  assert.equal(maps[0].grid[1][0].index, 1);  // a = 0.12 (row), f = 0.3 (column)
  assert.equal(maps[0].grid[0][1].index, 2);
  assert.equal(maps[1].grid[0][0].index, 4);
  assert.equal(maps[1].grid[1][1], null);
  assert.deepEqual(axisValues(cells, 'a'), [0.08, 0.12]);
});

test('verdicts: the error in mrad, or what happened', () => {
  assert.deepEqual(cellVerdict({ worst_max_abs_error_rad: 0.00271 }), { kind: 'stood', text: '2.7 mrad' });
  assert.deepEqual(cellVerdict({ fell: true, fall_time_s: 5.84 }), { kind: 'fell', text: 'fell 5.8 s' });
  assert.equal(cellVerdict({ diverged: true }).kind, 'diverged');
  assert.equal(cellVerdict({ not_run: true }).kind, 'not_run');
  assert.equal(cellVerdict({ error: 'x' }).kind, 'error');
});

test('Monte Carlo cells and three keys are listed, not gridded', () => {
  const cells = [cell(0, 's', 1, 2, { sample: 0 }), cell(1, 's', 1, 2, { sample: 1 })];
  assert.equal(mapLayout(cells, ['f', 'a'])[0].list.length, 2);
});
