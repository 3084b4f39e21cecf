// The linked plots under the scene (uPlot): per joint desired against actual and the error, the
// ZMP with the scheduler's boundaries, the blends, the walk's ZMP reference. A cursor line follows
// the replay's time; a click on a plot seeks there.
import uPlot from 'uplot';
import { jointsOf } from './data.js';

const COLORS = { des: '#555d69', act: '#d1495b', err: '#1b6ca8', zmp: '#c2188b', ref: '#333a44', left: '#2e86ab', right: '#e07a1f', bound: '#9aa3ad' };

/** The replay-time line: an element over the plot moved by CSS, so following the replay costs no
 *  redraw of the plot's canvas. */
function placeCursor(u, t) {
  if (!u.timeLine) {
    u.timeLine = document.createElement('div');
    u.timeLine.className = 'time-line';
    u.over.appendChild(u.timeLine);
  }
  const x = u.valToPos(t, 'x');  // CSS pixels from the plotting area's left
  u.timeLine.style.display = Number.isFinite(x) ? '' : 'none';
  if (Number.isFinite(x)) u.timeLine.style.transform = `translateX(${x}px)`;
  u.timeLinePx = x;
}

export class LinkedPlots {
  /** host: the element to fill; data: decoded page data; seek(t): what a click does. */
  constructor(host, data, seek) {
    this.host = host;
    this.data = data;
    this.seek = seek;
    this.t = data.plots.time[0];
    this.charts = [];
    const pl = data.plots;
    this.time = Array.from(pl.time);
    this.joints = jointsOf(pl);
    const bar = document.createElement('div');
    bar.className = 'plot-bar';
    const label = document.createElement('label');
    label.textContent = 'joint ';
    this.select = document.createElement('select');
    this.select.id = 'joint-select';
    for (const j of this.joints) {
      const o = document.createElement('option');
      o.value = o.textContent = j;
      this.select.appendChild(o);
    }
    label.appendChild(this.select);
    bar.appendChild(label);
    host.appendChild(bar);
    this.grid = document.createElement('div');
    this.grid.className = 'plot-grid';
    host.appendChild(this.grid);
    this.select.addEventListener('change', () => this.build());
    const pick = this.worstJoint();
    if (pick) this.select.value = pick;
    this.build();
  }

  worstJoint() {
    const j = this.data.summary && this.data.summary.joints;
    if (!j) return this.joints[0];
    let best = null, v = -1;
    for (const [name, s] of Object.entries(j)) if (s.max_abs_error_rad > v && this.joints.includes(name)) best = name, v = s.max_abs_error_rad;
    return best || this.joints[0];
  }

  width() { return Math.max(280, Math.floor((this.grid.clientWidth || 900) / 2) - 16); }

  chart(title, series, columns) {
    const box = document.createElement('div');
    box.className = 'plot';
    this.grid.appendChild(box);
    const opts = {
      title, width: this.width(), height: 180,
      scales: { x: { time: false } },
      axes: [{ label: 't [s]' }, {}],
      cursor: { drag: { x: false, y: false } },
      legend: { live: false },
      series: [{ label: 't' }, ...series],
      // uPlot sizes its axes on its first draw, after this: the line follows every layout change
      hooks: { draw: [(u) => placeCursor(u, this.t)], setSize: [(u) => placeCursor(u, this.t)] },
    };
    const u = new uPlot(opts, [this.time, ...columns], box);
    u.over.addEventListener('click', (e) => {
      const rect = u.over.getBoundingClientRect();
      this.seek(u.posToVal(e.clientX - rect.left, 'x'));
    });
    this.charts.push(u);
    placeCursor(u, this.t);
    return u;
  }

  build() {
    for (const u of this.charts) u.destroy();
    this.charts = [];
    this.grid.textContent = '';
    const pl = this.data.plots, col = (n) => Array.from(pl.column(n));
    const j = this.select.value;
    if (j) {
      const des = col(`${j}_des`), act = col(`${j}_pos`);
      this.chart(`${j}: desired and actual [rad]`, [{ label: 'desired', stroke: COLORS.des, dash: [6, 4] }, { label: 'actual', stroke: COLORS.act }], [des, act]);
      this.chart(`${j}: error desired − actual [rad]`, [{ label: 'error', stroke: COLORS.err }], [des.map((d, i) => d - act[i])]);
    }
    if (pl.has('zmp_y')) {
      const b = this.data.summary && this.data.summary.zmp_boundaries_m;
      const series = [{ label: 'ZMP y', stroke: COLORS.zmp }], cols = [col('zmp_y')];
      if (Array.isArray(b) && b.length === 3)
        b.forEach((v, k) => { series.push({ label: k === 1 ? 'centre' : `boundary ${v.toFixed(3)}`, stroke: COLORS.bound, dash: [4, 4] }); cols.push(this.time.map(() => v)); });
      if (pl.has('zmp_y_ref')) { series.push({ label: 'reference', stroke: COLORS.ref }); cols.push(col('zmp_y_ref')); }
      this.chart('ZMP y in the ZMP frame [m], switching boundaries', series, cols);
    }
    if (pl.has('l_blend'))
      this.chart('gain blend (−1 low, 0 middle, +1 high)', [{ label: 'left', stroke: COLORS.left }, { label: 'right', stroke: COLORS.right }], [col('l_blend'), col('r_blend')]);
    if (pl.has('zmp_ref_y') && pl.column('zmp_ref_y').some(Number.isFinite))
      this.chart("walk: world ZMP y against the preview's reference [m]", [{ label: 'reference', stroke: COLORS.ref, dash: [6, 4] }, { label: 'measured', stroke: COLORS.zmp }], [col('zmp_ref_y'), col('zmp_world_y')]);
  }

  /** Moves the cursor line to t. */
  update(t) {
    this.t = t;
    for (const u of this.charts) placeCursor(u, t);
  }

  /** Per chart, where its time line is on screen and where the plotting area's ends are, in CSS
   *  pixels, with the x range: the tests turn the line's position back into a time themselves. */
  cursorInfo() {
    return this.charts.map((u) => {
      const line = u.timeLine.getBoundingClientRect(), area = u.over.getBoundingClientRect();
      return { line_px: line.left + 0.5 * line.width, left_px: area.left, width_px: area.width, min: u.scales.x.min, max: u.scales.x.max };
    });
  }

  resize() { for (const u of this.charts) { u.setSize({ width: this.width(), height: 180 }); placeCursor(u, this.t); } }
}
