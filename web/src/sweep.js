// A sweep's index page: the robustness map (one grid per scenario over the first two keys swept,
// a row over one key, a list otherwise), each cell coloured by its worst max error as
// `hydroleg plot` colours the map, grey where it fell, diverged or did not run, and linked to
// its run's replay when the cell kept its run.

/** The values a key takes over the cells, in first-seen order. */
export function axisValues(cells, key) {
  const out = [];
  for (const c of cells) {
    const v = c.set ? c.set[key] : undefined;
    if (v !== undefined && !out.some((o) => String(o) === String(v))) out.push(v);
  }
  return out;
}

/** The cell's verdict and label: {kind: stood|fell|diverged|not_run|error, text}. */
export function cellVerdict(c) {
  if (c.error) return { kind: 'error', text: 'error' };
  if (c.not_run) return { kind: 'not_run', text: 'not run' };
  if (c.diverged) return { kind: 'diverged', text: 'diverged' };
  if (c.fell) return { kind: 'fell', text: `fell ${Number(c.fall_time_s).toFixed(1)} s` };
  return { kind: 'stood', text: `${(1000 * c.worst_max_abs_error_rad).toFixed(1)} mrad` };
}

/** The map's layout: per scenario, rows × cols of cells (null where no cell). */
export function mapLayout(cells, keys) {
  const scenarios = [...new Set(cells.map((c) => c.scenario))];
  const [kx, ky] = keys;
  const xs = kx ? axisValues(cells, kx) : [null], ys = ky ? axisValues(cells, ky) : [null];
  return scenarios.map((name) => {
    const mine = cells.filter((c) => c.scenario === name);
    if (keys.length > 2 || (keys.length && mine.some((c) => c.sample !== undefined && c.sample !== null)))
      return { name, list: mine };
    const grid = ys.map((y) => xs.map((x) => mine.find((c) => (!kx || String(c.set[kx]) === String(x)) && (!ky || String(c.set[ky]) === String(y))) || null));
    return { name, xs, ys, grid };
  });
}

function colourFor(v, lo, hi) {
  const f = hi > lo ? Math.min(1, Math.max(0, (v - lo) / (hi - lo))) : 0;
  const a = [0.30, 0.72, 0.36], b = [0.95, 0.80, 0.20], c = [0.88, 0.30, 0.22];
  const m = f < 0.5 ? a.map((x, i) => x + (b[i] - x) * 2 * f) : b.map((x, i) => x + (c[i] - x) * (2 * f - 1));
  return `rgb(${m.map((x) => Math.round(255 * x)).join(',')})`;
}

function cellElement(c, lo, hi) {
  const td = document.createElement('td');
  if (!c) { td.className = 'empty'; return td; }
  const v = cellVerdict(c);
  td.className = `cell ${v.kind}`;
  td.dataset.index = c.index;
  if (v.kind === 'stood') td.style.background = colourFor(c.worst_max_abs_error_rad, lo, hi);
  if (c.replay) {
    const a = document.createElement('a');
    a.href = c.replay;
    a.textContent = v.text;
    td.appendChild(a);
  } else {
    td.textContent = v.text;
    td.title = c.replay_missing || 'the cell kept no run (sweep --keep-runs keeps them)';
  }
  return td;
}

export function renderSweep(host, data) {
  const h = document.createElement('h2');
  h.textContent = `sweep: ${data.cells.length} cells${data.keys.length ? ` over ${data.keys.join(', ')}` : ''}`;
  host.appendChild(h);
  const stood = data.cells.filter((c) => cellVerdict(c).kind === 'stood').map((c) => c.worst_max_abs_error_rad);
  const lo = stood.length ? Math.min(...stood) : 0, hi = stood.length ? Math.max(...stood) : 1;
  const note = document.createElement('p');
  note.textContent = `worst joint's max |error|, green ${(1000 * lo).toFixed(1)} → red ${(1000 * hi).toFixed(1)} mrad; grey: fell, diverged or not run. A linked cell opens its replay.`;
  host.appendChild(note);
  for (const m of mapLayout(data.cells, data.keys)) {
    const box = document.createElement('section');
    box.className = 'sweep-map';
    const title = document.createElement('h3');
    title.textContent = m.name;
    box.appendChild(title);
    const table = document.createElement('table');
    if (m.list) {
      const head = table.createTHead().insertRow();
      for (const k of ['cell', ...data.keys, 'result']) { const th = document.createElement('th'); th.textContent = k; head.appendChild(th); }
      const body = table.createTBody();
      for (const c of m.list) {
        const tr = body.insertRow();
        tr.insertCell().textContent = c.index;
        for (const k of data.keys) tr.insertCell().textContent = c.set ? Number(c.set[k]).toPrecision(4) : '';
        tr.appendChild(cellElement(c, lo, hi));
      }
    } else {
      const [kx, ky] = data.keys;
      const head = table.createTHead().insertRow();
      const corner = document.createElement('th');
      corner.textContent = ky ? `${ky} \\ ${kx}` : kx || '';
      head.appendChild(corner);
      for (const x of m.xs) { const th = document.createElement('th'); th.textContent = x === null ? '' : String(x); head.appendChild(th); }
      const body = table.createTBody();
      m.grid.forEach((row, r) => {
        const tr = body.insertRow();
        const th = document.createElement('th');
        th.textContent = m.ys[r] === null ? '' : String(m.ys[r]);
        tr.appendChild(th);
        for (const c of row) tr.appendChild(cellElement(c, lo, hi));
      });
    }
    box.appendChild(table);
    host.appendChild(box);
  }
}
