// The run's summary beside the scene: its flags (fell, interrupted, diverged, a failed write) and
// the tracking table next to the paper's (summary.json's joints and paper blocks).

function el(tag, cls, text) {
  const e = document.createElement(tag);
  if (cls) e.className = cls;
  if (text !== undefined) e.textContent = text;
  return e;
}

/** The flags a run ended with, as [{kind, text}] (kind: ok, fell, warn). */
export function runFlags(s) {
  if (!s) return [{ kind: 'warn', text: 'no summary.json: the run did not finish writing it; its flags are unknown' }];
  const out = [];
  if (s.fell) out.push({ kind: 'fell', text: `fell at ${Number(s.fall_time_s).toFixed(2)} s${s.fall_reason ? ` (${s.fall_reason})` : ''}` });
  if (s.interrupted) out.push({ kind: 'warn', text: `interrupted at ${Number(s.duration_s).toFixed(2)} s` });
  if (s.diverged) out.push({ kind: 'fell', text: `diverged at ${Number(s.diverge_time_s).toFixed(3)} s: ${s.diverge_reason}` });
  if (s.output_error) out.push({ kind: 'fell', text: `a write failed: ${s.output_error}` });
  if (s.wall_limited) out.push({ kind: 'warn', text: 'stopped by its wall-time limit' });
  if (!out.length) out.push({ kind: 'ok', text: `ran ${Number(s.duration_s).toFixed(2)} s to the end` });
  return out;
}

/** Rows of the tracking table: joint, max, mean [rad], and the paper's where it has them. */
export function trackingRows(s) {
  if (!s || !s.joints) return [];
  const paper = (s.paper && s.paper.joints) || {};
  return Object.entries(s.joints).map(([name, j]) => ({
    joint: name, max: j.max_abs_error_rad, mean: j.mean_abs_error_rad,
    paper_max: paper[name] ? paper[name].max_abs_error_rad ?? paper[name].max : undefined,
    paper_mean: paper[name] ? paper[name].mean_abs_error_rad ?? paper[name].mean : undefined,
  }));
}

export function renderSummary(host, summary) {
  host.appendChild(el('h2', null, summary ? summary.scenario : 'run'));
  const flags = el('ul', 'flags');
  flags.id = 'run-flags';
  for (const f of runFlags(summary)) flags.appendChild(el('li', `flag ${f.kind}`, f.text));
  host.appendChild(flags);
  const rows = trackingRows(summary);
  if (!rows.length) return;
  const hasPaper = rows.some((r) => r.paper_max !== undefined);
  const table = el('table', 'tracking');
  const head = table.createTHead().insertRow();
  for (const h of ['joint', 'max', 'mean', ...(hasPaper ? ['paper max', 'paper mean'] : [])]) head.appendChild(el('th', null, h));
  const fmt = (v) => (v === undefined || v === null ? '' : Number(v).toFixed(4));
  const body = table.createTBody();
  for (const r of rows) {
    const tr = body.insertRow();
    tr.appendChild(el('td', null, r.joint));
    for (const v of [r.max, r.mean, ...(hasPaper ? [r.paper_max, r.paper_mean] : [])]) tr.appendChild(el('td', 'num', fmt(v)));
    if (hasPaper && r.paper_max !== undefined && r.max > r.paper_max) tr.className = 'over';
  }
  const cap = table.createCaption();
  cap.textContent = `tracking error over the motion phase [rad]${summary.paper ? ` — paper: ${summary.paper.title}` : ''}`;
  host.appendChild(table);
}
