// The page's data: what `hydroleg view` packed into the HTML (docs/replay.md), decoded into typed
// arrays, and looked up by time. No DOM, no three.js: unit-tested under node (web/test/).

/** Bytes of a base64 string (RFC 4648, padded). */
export function base64Bytes(b64) {
  if (typeof atob === 'function') {
    const s = atob(b64);
    const out = new Uint8Array(s.length);
    for (let i = 0; i < s.length; i++) out[i] = s.charCodeAt(i);
    return out;
  }
  return new Uint8Array(Buffer.from(b64, 'base64'));
}

/** Little-endian float32 (or float64) numbers of a base64 string. */
export function decodeFloats(b64, float64 = false) {
  const bytes = base64Bytes(b64);
  const size = float64 ? 8 : 4;
  if (bytes.length % size !== 0) throw new Error(`packed numbers: ${bytes.length} bytes is not a whole number of ${size}-byte values`);
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const n = bytes.length / size;
  const out = float64 ? new Float64Array(n) : new Float32Array(n);
  for (let i = 0; i < n; i++) out[i] = float64 ? view.getFloat64(i * 8, true) : view.getFloat32(i * 4, true);
  return out;
}

/** A table of columns over a time axis: {time, rows, names, column(name)}. Throws naming what is missing. */
export function decodeTable(packed, what) {
  for (const key of ['rows', 'columns', 'time', 'data'])
    if (!(key in packed)) throw new Error(`${what}: no "${key}" in the page's data`);
  const time = decodeFloats(packed.time, true);
  const data = decodeFloats(packed.data);
  const rows = packed.rows, names = packed.columns;
  if (time.length !== rows) throw new Error(`${what}: ${time.length} times for ${rows} rows`);
  if (data.length !== rows * names.length) throw new Error(`${what}: ${data.length} values for ${rows} rows × ${names.length} columns`);
  const index = new Map(names.map((n, i) => [n, i]));
  return {
    time, rows, names,
    has: (name) => index.has(name),
    column(name) {
      const i = index.get(name);
      if (i === undefined) throw new Error(`${what}: no column "${name}"`);
      return data.subarray(i * rows, (i + 1) * rows);
    },
  };
}

/** Index of the last time ≤ t (0 before the first). */
export function indexAtOrBefore(times, t) {
  let lo = 0, hi = times.length - 1;
  if (hi < 0 || t <= times[0]) return 0;
  if (t >= times[hi]) return hi;
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (times[mid] <= t) lo = mid; else hi = mid;
  }
  return lo;
}

/** Where t falls between two samples: {i, j, f} with value = (1 − f)·v[i] + f·v[j]. */
export function bracket(times, t) {
  const i = indexAtOrBefore(times, t);
  const j = Math.min(i + 1, times.length - 1);
  const span = times[j] - times[i];
  const f = span > 0 ? Math.min(1, Math.max(0, (t - times[i]) / span)) : 0;
  return { i, j, f };
}

/** A column's value at t, linear between samples (NaN stays NaN: no ZMP in the air). */
export function sampleAt(times, column, t) {
  const { i, j, f } = bracket(times, t);
  return f === 0 ? column[i] : (1 - f) * column[i] + f * column[j];
}

/** A body's pose at t from the poses table: position lerped, quaternion nlerped on the short arc. */
export function poseAt(poses, link, t) {
  const { i, j, f } = bracket(poses.time, t);
  const c = (s) => poses.column(`${link}_${s}`);
  const lerp = (col) => (1 - f) * col[i] + f * col[j];
  const p = [lerp(c('x')), lerp(c('y')), lerp(c('z'))];
  const qa = ['qw', 'qx', 'qy', 'qz'].map((s) => c(s)[i]);
  let qb = ['qw', 'qx', 'qy', 'qz'].map((s) => c(s)[j]);
  if (qa[0] * qb[0] + qa[1] * qb[1] + qa[2] * qb[2] + qa[3] * qb[3] < 0) qb = qb.map((v) => -v);
  const q = qa.map((v, k) => (1 - f) * v + f * qb[k]);
  const n = Math.hypot(...q) || 1;
  return { p, q: q.map((v) => v / n) };
}

/** A point given in a body's frame, in the world: p + R(q)·v, q = [w, x, y, z]. */
export function transformPoint(pose, v) {
  const [w, x, y, z] = pose.q;
  // v' = v + 2w(u × v) + 2u × (u × v), u = (x, y, z)
  const cx = y * v[2] - z * v[1], cy = z * v[0] - x * v[2], cz = x * v[1] - y * v[0];
  const dx = y * cz - z * cy, dy = z * cx - x * cz, dz = x * cy - y * cx;
  return [pose.p[0] + v[0] + 2 * (w * cx + dx), pose.p[1] + v[1] + 2 * (w * cy + dy), pose.p[2] + v[2] + 2 * (w * cz + dz)];
}

/** The joints with <name>_des and <name>_pos columns, in column order. */
export function jointsOf(table) {
  const out = [];
  for (const n of table.names)
    if (n.endsWith('_des') && table.has(n.slice(0, -4) + '_pos')) out.push(n.slice(0, -4));
  return out;
}
