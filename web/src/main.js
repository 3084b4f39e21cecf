// The page's entry: reads the data `hydroleg view` embedded (#hydroleg-data), then lays out a
// run's replay (scene, timeline, plots, summary) or a sweep's index. Whatever fails is said on the
// page, never a blank one. window.hydroleg is the page's handle for the browser tests.
import 'uplot/dist/uPlot.min.css';
import './style.css';
import { decodeTable } from './data.js';
import { Timeline, SPEEDS, parseHash, formatHash, formatTime } from './timeline.js';
import { RobotView } from './scene3d.js';
import { LinkedPlots } from './plots.js';
import { renderSummary } from './summary.js';
import { renderSweep } from './sweep.js';

function el(tag, attrs = {}, text) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  if (text !== undefined) e.textContent = text;
  return e;
}

function showError(app, message) {
  app.textContent = '';
  const box = el('div', { id: 'hydroleg-error', class: 'error' });
  box.appendChild(el('h2', {}, 'This replay cannot be shown'));
  box.appendChild(el('p', {}, message));
  app.appendChild(box);
  window.hydroleg = { ready: false, error: message };
}

function runPage(app, raw) {
  const data = {
    scene: raw.scene, summary: raw.summary,
    poses: decodeTable(raw.poses, 'poses.csv'), plots: decodeTable(raw.plots, 'trajectory.csv'),
  };
  for (const link of [raw.scene.pelvis, ...raw.scene.feet])
    if (!raw.scene.bodies.some((b) => b.link === link)) throw new Error(`scene.json: no body "${link}"`);
  app.textContent = '';
  const top = el('div', { class: 'top' });
  const stage = el('div', { class: 'stage' });
  const canvas = el('canvas', { id: 'scene' });
  stage.appendChild(canvas);
  const side = el('aside', { class: 'summary', id: 'summary' });
  top.append(stage, side);
  const controls = el('div', { class: 'controls' });
  const plotsHost = el('div', { class: 'plots', id: 'plots' });
  app.append(top, controls, plotsHost);
  renderSummary(side, data.summary);

  const t0 = data.poses.time[0], t1 = Math.max(data.poses.time[data.poses.rows - 1], data.plots.time[data.plots.rows - 1]);
  const rate = raw.summary && raw.summary.control_ticks > 1 ? (raw.summary.control_ticks - 1) / raw.summary.duration_s : 1000;
  const timeline = new Timeline(t0, t1, 1 / Math.round(rate));

  let view;
  try {
    view = new RobotView(canvas, data);
  } catch (e) {
    stage.textContent = '';
    stage.appendChild(el('p', { class: 'error', id: 'hydroleg-error' }, `The 3-D view needs WebGL, which this browser did not give: ${e.message}. The plots and the summary still work.`));
  }
  const plots = new LinkedPlots(plotsHost, data, (t) => timeline.seek(t));

  const play = el('button', { id: 'play', type: 'button', title: 'play / pause (space)' }, '▶');
  const slider = el('input', { id: 'time-slider', type: 'range', min: String(t0), max: String(t1), step: String(timeline.tick), value: String(t0) });
  const timeBox = el('input', { id: 'time-input', type: 'number', min: String(t0), max: String(t1), step: '0.001', value: t0.toFixed(3), title: 'type a time and press Enter' });
  const clock = el('span', { id: 'time-label', class: 'clock' }, formatTime(t0));
  const speed = el('select', { id: 'speed', title: 'speed' });
  for (const s of SPEEDS) speed.appendChild(el('option', { value: String(s) }, `${s}×`));
  speed.value = '1';
  const follow = el('input', { id: 'follow', type: 'checkbox' });
  follow.checked = true;
  const followLabel = el('label', {}, ' follow the pelvis');
  followLabel.prepend(follow);
  const help = el('span', { class: 'help' }, '←/→ one tick, Shift+←/→ 0.1 s, space play');
  controls.append(play, slider, timeBox, clock, speed, followLabel, help);

  let hashTimer = null;
  timeline.onChange((t) => {
    slider.value = String(t);
    if (document.activeElement !== timeBox) timeBox.value = t.toFixed(3);
    clock.textContent = formatTime(t);
    play.textContent = timeline.playing ? '❚❚' : '▶';
    if (view) view.update(t);
    plots.update(t);
    const write = () => history.replaceState(null, '', formatHash(timeline.t));
    if (timeline.playing) { if (!hashTimer) hashTimer = setTimeout(() => { hashTimer = null; write(); }, 250); } else write();
  });
  let last = null, frames = 0;  // the wall clock of the last advance; frames drawn while playing
  const toggle = () => { timeline.toggle(); last = timeline.playing ? performance.now() : null; };
  play.addEventListener('click', toggle);
  slider.addEventListener('input', () => timeline.seek(Number(slider.value)));
  timeBox.addEventListener('change', () => timeline.seek(Number(timeBox.value)));
  timeBox.addEventListener('keydown', (e) => { if (e.key === 'Enter') { timeline.seek(Number(timeBox.value)); timeBox.blur(); } });
  speed.addEventListener('change', () => timeline.setSpeed(Number(speed.value)));
  follow.addEventListener('change', () => { if (view) { view.follow = follow.checked; view.update(timeline.t); } });
  window.addEventListener('keydown', (e) => {
    if (e.target === timeBox || e.target.tagName === 'SELECT') return;
    if (e.key === 'ArrowRight' || e.key === 'ArrowLeft') {
      e.preventDefault();
      const sign = e.key === 'ArrowRight' ? 1 : -1;
      e.shiftKey ? timeline.seek(timeline.t + sign * 0.1) : timeline.stepTicks(sign);
    } else if (e.key === ' ') {
      e.preventDefault();
      toggle();
    }
  });
  window.addEventListener('hashchange', () => { const t = parseHash(location.hash); if (t !== null) timeline.seek(t); });

  const fit = () => {
    if (view) view.resize(stage.clientWidth, stage.clientHeight);
    plots.resize();
  };
  window.addEventListener('resize', fit);
  fit();

  // the clock: wall time while playing, one frame at a time (from the click, not the first frame)
  const loop = (now) => {
    if (timeline.playing) {
      if (last !== null && now > last) timeline.advance((now - last) / 1000);
      frames++;
      last = Math.max(now, last ?? now);
    } else {
      last = null;
    }
    requestAnimationFrame(loop);
  };
  requestAnimationFrame(loop);

  const start = parseHash(location.hash);
  timeline.seek(start === null ? t0 : start);
  window.hydroleg = {
    ready: true, kind: 'run', timeline,
    time: () => timeline.t,
    probe: () => (view ? view.probe() : null),
    cursorInfo: () => plots.cursorInfo(),
    framesPlayed: () => frames,
    webgl: !!view,
    gpu: view ? view.gpu : null,
  };
}

function main() {
  const app = document.getElementById('hydroleg-app');
  try {
    const node = document.getElementById('hydroleg-data');
    if (!node) throw new Error('the page carries no data (#hydroleg-data): it was not written by hydroleg view');
    let raw;
    try {
      raw = JSON.parse(node.textContent);
    } catch (e) {
      throw new Error(`the page's data is not JSON (${e.message}); write the page again with hydroleg view`);
    }
    if (raw.format !== 1) throw new Error(`the page's data is format ${raw.format}; this page reads format 1`);
    if (raw.kind === 'sweep') {
      app.textContent = '';
      renderSweep(app, raw);
      window.hydroleg = { ready: true, kind: 'sweep', cells: raw.cells.length };
    } else if (raw.kind === 'run') {
      runPage(app, raw);
    } else {
      throw new Error(`unknown page kind "${raw.kind}"`);
    }
  } catch (e) {
    showError(app, e.message);
    console.error(e);  // eslint-disable-line no-console
  }
}

main();
