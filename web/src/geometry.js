// Ground overlays computed from recorded poses and contacts: colours by gain blend (as
// src/render/scene.cpp), the support polygon's hull, the footprints the soles left, and the
// scheduler's boundaries on the floor. Pure functions, unit-tested under node.

/** a + (b − a)·t per channel (scene.cpp's mix). */
export function mix(a, b, t) {
  return [a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t, a[2] + (b[2] - a[2]) * t];
}

const LOW = [0.22, 0.42, 0.88], MIDDLE = [0.30, 0.72, 0.36], HIGH = [0.88, 0.30, 0.22];
/** The frames' leg colour for a blend in [−1, 1]: blue low, green middle, red high. */
export function gainModeColor(blend) {
  const b = Math.max(-1, Math.min(1, Number.isFinite(blend) ? blend : 0));
  return b < 0 ? mix(MIDDLE, LOW, -b) : mix(MIDDLE, HIGH, b);
}
/** A tinted leg's joint housings: a darker shade of the leg's colour. */
export function jointColor(legColor) { return mix(legColor, [0.15, 0.15, 0.18], 0.45); }

/** Convex hull of 2-D points (Andrew's monotone chain), counter-clockwise, no collinear points. */
export function convexHull(points) {
  const p = points.map((q) => [q[0], q[1]]).sort((a, b) => a[0] - b[0] || a[1] - b[1]);
  if (p.length < 3) return p;
  const cross = (o, a, b) => (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
  const lower = [], upper = [];
  for (const q of p) {
    while (lower.length >= 2 && cross(lower[lower.length - 2], lower[lower.length - 1], q) <= 1e-12) lower.pop();
    lower.push(q);
  }
  for (let i = p.length - 1; i >= 0; i--) {
    const q = p[i];
    while (upper.length >= 2 && cross(upper[upper.length - 2], upper[upper.length - 1], q) <= 1e-12) upper.pop();
    upper.push(q);
  }
  return lower.slice(0, -1).concat(upper.slice(0, -1));
}

/** The sole points whose bit is set in a touch mask (poses.csv's l_touch / r_touch). */
export function touchingPoints(mask, points) {
  const out = [];
  let m = Math.round(mask);
  for (let k = 0; k < points.length && m > 0; k++, m = Math.floor(m / 2)) if (m % 2 === 1) out.push(points[k]);
  return out;
}

/**
 * Footprints up to t, as the frames remember them (src/render/frame_recorder.cpp): a sole that has
 * stood 0.1 s leaves its centre. time, contact, x, y: per sample; returns [{t, x, y}].
 */
export function footprints(time, contact, x, y) {
  const out = [];
  let was = true, landed = 0, printed = false;
  for (let i = 0; i < time.length; i++) {
    const on = contact[i] > 0.5;
    if (on && !was) landed = time[i], printed = false;
    if (on && !printed && time[i] - landed >= 0.1 - 1e-9) {
      out.push({ t: time[i], x: x[i], y: y[i] });
      printed = true;
    }
    was = on;
  }
  return out;
}

/** The scheduler's boundaries (−0.8 D, 0, +0.8 D) as segments on the floor: ZMP frame origin, yaw, D. */
export function boundarySegments(ox, oy, yaw, D, fraction = 0.8, halfLength = 0.2) {
  if (![ox, oy, yaw, D].every(Number.isFinite)) return [];
  const ax = [Math.cos(yaw), Math.sin(yaw)], ay = [-Math.sin(yaw), Math.cos(yaw)];
  return [-fraction * D, 0, fraction * D].map((b) => {
    const c = [ox + b * ay[0], oy + b * ay[1]];
    return [[c[0] - halfLength * ax[0], c[1] - halfLength * ax[1]], [c[0] + halfLength * ax[0], c[1] + halfLength * ax[1]]];
  });
}
