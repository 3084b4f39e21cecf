// The replay in a real browser: Debian's Chromium driven by playwright-core, the pages opened from
// file:// URLs with every other request refused and counted. scripts/test-view.sh writes the runs
// first and passes their folder in HYDROLEG_VIEW_DIR, the executable in HYDROLEG.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { spawnSync } from 'node:child_process';
import { chromium } from 'playwright-core';
import { poseAt, transformPoint } from '../src/data.js';

const DIR = process.env.HYDROLEG_VIEW_DIR;
const HYDROLEG = process.env.HYDROLEG;
if (!DIR || !HYDROLEG) throw new Error('run through scripts/test-view.sh (HYDROLEG_VIEW_DIR and HYDROLEG unset)');
const CHROMIUM = process.env.CHROMIUM || '/usr/bin/chromium';
// as root, no GPU, no background traffic; WebGL from SwiftShader (docs/replay.md)
const ARGS = ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking',
  '--disable-component-update', '--disable-sync', '--enable-unsafe-swiftshader', '--use-angle=swiftshader'];

let browser;
before(async () => { browser = await chromium.launch({ executablePath: CHROMIUM, args: ARGS }); });
after(async () => { await browser?.close(); });

/** A page with the network blocked: what it asked for beyond file:// and what it logged as errors. */
async function openPage(file) {
  const context = await browser.newContext({ viewport: { width: 1280, height: 900 } });
  const requests = [], errors = [];
  await context.route('**/*', (route) => {
    const url = route.request().url();
    if (url.startsWith('file://')) return route.continue();
    requests.push(url);
    return route.abort();
  });
  const page = await context.newPage();
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', (e) => errors.push(String(e)));
  const started = Date.now();
  await page.goto(`file://${file}`);
  await page.waitForFunction(() => window.hydroleg && (window.hydroleg.ready || window.hydroleg.error), null, { timeout: 120000 });
  return { page, context, requests, errors, loadMs: Date.now() - started };
}

/** trajectory.csv's row at time t, by column name (read here, not through the page). */
function csvRow(file, t) {
  const lines = fs.readFileSync(file, 'utf8').split('\n');
  const header = lines[0].split(',');
  for (const line of lines.slice(1)) {
    const v = line.split(',');
    if (Math.abs(Number(v[0]) - t) < 5e-7) return Object.fromEntries(header.map((h, i) => [h, Number(v[i])]));
  }
  throw new Error(`${file}: no row at t = ${t}`);
}

const report = {};

/** Each plot's time line, its on-screen position turned back into a time by the plot's own area
 *  and range, within one pixel of t. */
function checkCursors(cursors, t) {
  assert.ok(cursors.length >= 4);
  for (const c of cursors) {
    const at = c.min + ((c.line_px - c.left_px) / c.width_px) * (c.max - c.min);
    assert.ok(Math.abs(at - t) <= (c.max - c.min) / c.width_px, `a plot's line at ${at} s, not ${t}`);
  }
}

/** In the page: press play, and at the first frame ms or more later (after the page's own clock
 *  has advanced in that frame) compare the replay's advance with the wall time since the press. */
async function playFor(ms) {
  const t0 = window.hydroleg.time(), f0 = window.hydroleg.framesPlayed(), w0 = performance.now();
  document.getElementById('play').click();
  const now = await new Promise((resolve) => {
    const check = (ts) => (ts - w0 >= ms ? resolve(ts) : requestAnimationFrame(check));
    requestAnimationFrame(check);
  });
  const dt = window.hydroleg.time() - t0;
  document.getElementById('play').click();
  return { dt, wall: (now - w0) / 1000, frames: window.hydroleg.framesPlayed() - f0 };
}
const walk = path.join(DIR, 'walk');

test('the walk opens offline: no request, no console error, the scene, plots and summary', async () => {
  const { page, context, requests, errors, loadMs } = await openPage(path.join(walk, 'replay.html'));
  report.walk_load_ms = loadMs;
  assert.equal(await page.evaluate(() => window.hydroleg.error ?? null), null);
  assert.equal(await page.evaluate(() => window.hydroleg.webgl), true, 'WebGL');
  assert.deepEqual(requests, []);
  assert.deepEqual(errors, []);
  assert.equal(await page.locator('#summary table.tracking tbody tr').count(), 14);
  assert.match(await page.locator('#run-flags').innerText(), /ran 15\.50 s to the end/);
  assert.ok(await page.locator('#plots canvas').count() >= 5, 'joint, error, ZMP, blends, walk reference');
  await context.close();
});

test('seek to 4.3 s through the time box: pelvis and feet where trajectory.csv has them, cursor, hash', async () => {
  const { page, context } = await openPage(path.join(walk, 'replay.html'));
  await page.fill('#time-input', '4.3');
  await page.press('#time-input', 'Enter');
  const got = await page.evaluate(() => ({ t: window.hydroleg.time(), probe: window.hydroleg.probe(), cursors: window.hydroleg.cursorInfo(), hash: location.hash, label: document.getElementById('time-label').textContent }));
  const row = csvRow(path.join(walk, 'trajectory.csv'), 4.3);
  assert.equal(got.t, 4.3);
  const mm = (a, b, what) => assert.ok(Math.abs(a - b) <= 1e-3, `${what}: scene ${a} vs CSV ${b}`);
  mm(got.probe.pelvis[0], row.pelvis_x, 'pelvis x'); mm(got.probe.pelvis[1], row.pelvis_y, 'pelvis y'); mm(got.probe.pelvis[2], row.pelvis_z, 'pelvis z');
  mm(got.probe.l_sole[0], row.l_foot_x, 'left sole x'); mm(got.probe.l_sole[1], row.l_foot_y, 'left sole y');
  mm(got.probe.r_sole[0], row.r_foot_x, 'right sole x'); mm(got.probe.r_sole[1], row.r_foot_y, 'right sole y');
  report.seek_residual_m = Math.max(...[[got.probe.pelvis[0], row.pelvis_x], [got.probe.pelvis[1], row.pelvis_y], [got.probe.pelvis[2], row.pelvis_z],
    [got.probe.l_sole[0], row.l_foot_x], [got.probe.l_sole[1], row.l_foot_y], [got.probe.r_sole[0], row.r_foot_x], [got.probe.r_sole[1], row.r_foot_y]].map(([a, b]) => Math.abs(a - b)));
  checkCursors(got.cursors, 4.3);
  assert.equal(got.hash, '#t=4.3');
  assert.equal(got.label, '4.300 s');
  // keyboard: one tick, then 0.1 s
  await page.locator('#scene').click({ position: { x: 5, y: 5 } });
  await page.keyboard.press('ArrowRight');
  assert.ok(Math.abs((await page.evaluate(() => window.hydroleg.time())) - 4.301) < 1e-9);
  await page.keyboard.press('Shift+ArrowLeft');
  assert.ok(Math.abs((await page.evaluate(() => window.hydroleg.time())) - 4.201) < 1e-9);
  // a click on a plot seeks there
  const box = await page.locator('#plots .plot .u-over').first().boundingBox();
  await page.mouse.click(box.x + box.width / 2, box.y + box.height / 2);
  const mid = await page.evaluate(() => window.hydroleg.time());
  assert.ok(Math.abs(mid - 15.5 / 2) < 0.05, `a click midway seeks to ${mid}`);
  await context.close();
});

test('a link with #t=4.3 opens at that instant, the plots\' lines there once laid out', async () => {
  const { page, context } = await openPage(`${path.join(walk, 'replay.html')}#t=4.3`);
  assert.equal(await page.evaluate(() => window.hydroleg.time()), 4.3);
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  checkCursors(await page.evaluate(() => window.hydroleg.cursorInfo()), 4.3);
  await context.close();
});

test('play 1 s of page time at 1×: the replay advances 1 s ± 10 %; the frame rate', async () => {
  const { page, context } = await openPage(path.join(walk, 'replay.html'));
  await page.fill('#time-input', '4.3');
  await page.press('#time-input', 'Enter');
  await page.selectOption('#speed', '1');
  const r = await page.evaluate(playFor, 1000);
  report.walk_play = r;
  assert.ok(Math.abs(r.dt - r.wall) <= 0.1 * r.wall, `advanced ${r.dt} s in ${r.wall} s`);
  await context.close();
});

test('screenshot at 4.3 s: the robot covers a plausible share of the scene', async () => {
  const { page, context } = await openPage(`${path.join(walk, 'replay.html')}#t=4.3`);
  const share = await page.evaluate(() => {
    // pixels of the canvas whose hue is a leg's (blue to red through green) and saturated
    const src = document.getElementById('scene');
    const c = document.createElement('canvas');
    c.width = src.width; c.height = src.height;
    const g = c.getContext('2d');
    g.drawImage(src, 0, 0);
    const px = g.getImageData(0, 0, c.width, c.height).data;
    let robot = 0, drawn = 0;
    for (let i = 0; i < px.length; i += 4) {
      const [r, gg, b] = [px[i], px[i + 1], px[i + 2]];
      const max = Math.max(r, gg, b), min = Math.min(r, gg, b);
      if (max > 0) drawn++;
      if (max - min > 60) robot++;  // the floor, sky and grid are greys and pale blues
    }
    return { robot: robot / (px.length / 4), drawn: drawn / (px.length / 4) };
  });
  report.robot_pixel_share = share.robot;
  assert.ok(share.drawn > 0.99, 'the canvas is drawn');
  assert.ok(share.robot > 0.01 && share.robot < 0.4, `robot colours cover ${share.robot}`);
  await page.screenshot({ path: path.join(DIR, 'replay_walking_ground_4.3.png') });
  await context.close();
});

test('a 60 s side to side stays responsive: load time and frame rate', async () => {
  const { page, context, errors, loadMs } = await openPage(path.join(DIR, 'side60', 'replay.html'));
  report.side60_load_ms = loadMs;
  assert.deepEqual(errors, []);
  const r = await page.evaluate(playFor, 2000);
  report.side60_play = r;
  assert.ok(Math.abs(r.dt - r.wall) <= 0.1 * r.wall, `advanced ${r.dt} s in ${r.wall} s`);
  assert.ok(r.frames / r.wall >= 5, `${r.frames / r.wall} frames/s`);
  await context.close();
});

test('the sweep index: every cell of the map, and a cell opens its replay', async () => {
  const sweep = JSON.parse(fs.readFileSync(path.join(DIR, 'sweep', 'sweep.json'), 'utf8'));
  const { page, context, requests, errors } = await openPage(path.join(DIR, 'sweep', 'index.html'));
  assert.deepEqual(requests, []);
  assert.deepEqual(errors, []);
  const indices = await page.locator('td.cell').evaluateAll((tds) => tds.map((td) => Number(td.dataset.index)).sort((a, b) => a - b));
  assert.deepEqual(indices, sweep.cells.map((c) => c.index).sort((a, b) => a - b));
  assert.equal(await page.locator('td.cell a').count(), sweep.cells.length, 'every kept cell links');
  await page.screenshot({ path: path.join(DIR, 'replay_sweep_index.png') });
  await page.locator('td.cell[data-index="3"] a').click();
  await page.waitForFunction(() => window.hydroleg && window.hydroleg.kind === 'run' && window.hydroleg.ready, null, { timeout: 60000 });
  assert.match(page.url(), /runs\/0003\/replay\.html(#.*)?$/);
  await context.close();
});

test('between the 100 Hz pose rows the page interpolates within 1 mm of every 1 kHz tick', () => {
  const read = (f) => {
    const lines = fs.readFileSync(f, 'utf8').trim().split('\n');
    const h = lines[0].split(',');
    const cols = h.map(() => []);
    for (const line of lines.slice(1)) line.split(',').forEach((v, i) => cols[i].push(Number(v)));
    return (n) => cols[h.indexOf(n)];
  };
  const P = read(path.join(walk, 'poses.csv')), T = read(path.join(walk, 'trajectory.csv'));
  const scene = JSON.parse(fs.readFileSync(path.join(walk, 'scene.json'), 'utf8'));
  const poses = { time: P('time'), column: P };
  let pelvis = 0, soles = 0;
  const t = T('time');
  for (let i = 0; i < t.length; i++) {
    const p = poseAt(poses, 'pelvis', t[i]).p;
    pelvis = Math.max(pelvis, Math.hypot(p[0] - T('pelvis_x')[i], p[1] - T('pelvis_y')[i], p[2] - T('pelvis_z')[i]));
    for (const s of ['l', 'r']) {
      const c = transformPoint(poseAt(poses, `${s}_foot`, t[i]), scene.sole_centre);
      soles = Math.max(soles, Math.hypot(c[0] - T(`${s}_foot_x`)[i], c[1] - T(`${s}_foot_y`)[i]));
    }
  }
  report.interpolation_worst_m = { pelvis, soles, ticks: t.length };
  assert.ok(pelvis < 1e-3 && soles < 1e-3, `pelvis ${pelvis} m, soles ${soles} m`);  // observed 0.05 and 0.23 mm
});

function view(dir) {
  return spawnSync(HYDROLEG, ['view', dir], { encoding: 'utf8' });
}
function copyRun(name) {
  const to = path.join(DIR, 'bad', name);
  fs.rmSync(to, { recursive: true, force: true });
  fs.mkdirSync(to, { recursive: true });
  for (const f of ['trajectory.csv', 'summary.json', 'scene.json', 'poses.csv']) fs.copyFileSync(path.join(walk, f), path.join(to, f));
  return to;
}

test('bad input: exit 2 naming the file, and no page written', () => {
  const empty = path.join(DIR, 'bad', 'empty');
  fs.mkdirSync(empty, { recursive: true });
  let r = view(empty);
  assert.equal(r.status, 2, r.stderr);
  assert.match(r.stderr, /empty: no run here/);

  const cut = copyRun('cut');
  const csv = fs.readFileSync(path.join(cut, 'trajectory.csv'), 'utf8');
  fs.writeFileSync(path.join(cut, 'trajectory.csv'), csv.slice(0, csv.length - 400));  // mid-row
  r = view(cut);
  assert.equal(r.status, 2, r.stderr);
  const lines = csv.slice(0, csv.length - 400).split('\n').length;
  assert.match(r.stderr, new RegExp(`cut/trajectory\\.csv:${lines}: \\d+ values, the header has \\d+`));

  const old = copyRun('old');
  fs.rmSync(path.join(old, 'poses.csv'));
  r = view(old);
  assert.equal(r.status, 2, r.stderr);
  assert.match(r.stderr, /old\/poses\.csv: missing — the run was recorded without the replay's poses/);

  const cols = copyRun('columns');  // a poses.csv without the feet's columns
  const poses = fs.readFileSync(path.join(cols, 'poses.csv'), 'utf8').split('\n');
  const header = poses[0].split(',');
  const keep = header.map((h, i) => (h.startsWith('r_foot_') ? -1 : i)).filter((i) => i >= 0);
  fs.writeFileSync(path.join(cols, 'poses.csv'), poses.filter((l) => l).map((l) => keep.map((i) => l.split(',')[i]).join(',')).join('\n') + '\n');
  r = view(cols);
  assert.equal(r.status, 2, r.stderr);
  assert.match(r.stderr, /columns\/poses\.csv:1: no column 'r_foot_x'/);
  for (const d of [empty, cut, old, cols]) assert.ok(!fs.existsSync(path.join(d, 'replay.html')), `${d}: no page`);
});

test('a page whose data is broken says what is missing, never blank', async () => {
  const html = fs.readFileSync(path.join(walk, 'replay.html'), 'utf8');
  const broken = html.replace(/<script type="application\/json" id="hydroleg-data">[^<]*<\/script>/,
    '<script type="application/json" id="hydroleg-data">{"format":1,"kind":"run","scene":{"bodies":[],"pelvis":"pelvis","feet":[]},"poses":{"rows":1}}</script>');
  assert.notEqual(broken, html);
  const file = path.join(DIR, 'bad', 'broken.html');
  fs.writeFileSync(file, broken);
  const { page, context } = await openPage(file);
  const text = await page.locator('#hydroleg-error').innerText();
  assert.match(text, /cannot be shown/);
  assert.match(text, /poses\.csv: no "columns"/);
  await context.close();
});

after(() => {
  fs.writeFileSync(path.join(DIR, 'view_report.json'), JSON.stringify(report, null, 1) + '\n');
  console.log(`view report: ${JSON.stringify(report)}`);
});
