// The replay's clock: the time shown, play and pause at a speed, steps of a tick and of 0.1 s, and
// the URL hash (#t=4.3) that holds the time. Pure: the page drives it (main.js), node tests it.

export const SPEEDS = [0.1, 0.25, 0.5, 1, 2, 4];

export class Timeline {
  /** t0, t1: the replay's first and last time; tick: one control tick [s]. */
  constructor(t0, t1, tick) {
    this.t0 = t0;
    this.t1 = t1;
    this.tick = tick;
    this.t = t0;
    this.speed = 1;
    this.playing = false;
    this.listeners = [];
  }
  onChange(fn) { this.listeners.push(fn); }
  emit() { for (const fn of this.listeners) fn(this.t); }
  /** Jumps to t, clamped to the run; snapped to the tick grid so a seek lands on a tick. */
  seek(t) {
    if (!Number.isFinite(t)) return;
    const k = Math.round((t - this.t0) / this.tick);
    this.t = Math.min(this.t1, Math.max(this.t0, this.t0 + k * this.tick));
    this.emit();
  }
  /** n ticks forward (negative: back). */
  stepTicks(n) { this.seek(this.t + n * this.tick); }
  play() { if (this.t >= this.t1) this.t = this.t0; this.playing = true; this.emit(); }
  pause() { this.playing = false; this.emit(); }
  toggle() { this.playing ? this.pause() : this.play(); }
  setSpeed(s) { if (SPEEDS.includes(s)) { this.speed = s; this.emit(); } }
  /** Advances by wall seconds while playing (no tick snap: smooth); stops at the end. */
  advance(wall_s) {
    if (!this.playing) return;
    this.t = Math.min(this.t1, this.t + wall_s * this.speed);
    if (this.t >= this.t1) this.playing = false;
    this.emit();
  }
}

/** The time in a URL hash "#t=4.3" (also "#4.3"), or null. */
export function parseHash(hash) {
  const m = /^#?(?:t=)?(-?\d+(?:\.\d+)?(?:[eE][-+]?\d+)?)$/.exec(hash || '');
  return m ? Number(m[1]) : null;
}

/** "#t=4.3": the time to the millisecond, no trailing zeros. */
export function formatHash(t) {
  return `#t=${Number(t.toFixed(3))}`;
}

/** "4.300 s". */
export function formatTime(t) {
  return `${t.toFixed(3)} s`;
}
