// Live plots on a 2-D canvas: the paper's P = (P_x, P_y, P_z) over time against the range the
// parameter table was optimised over (Lee & Kwon 2017 §4.1: |P_x| in [0, 0.2] m, P_y in
// [-0.2, 0] m, P_z in [-0.2, 0.2] m; values outside are clamped to it), the blended θ (§5) and the
// pelvis height.

const WINDOW_S = 10;  // s of history shown

const PANELS = [
  { key: 'px', label: '|P_x| lateral (m)', range: [0, 0.2], fixed: [-0.02, 0.25], colour: '#c2410c' },
  { key: 'py', label: 'P_y pelvis offset (m)', range: [-0.2, 0], fixed: [-0.25, 0.03], colour: '#15803d' },
  { key: 'pz', label: 'P_z sagittal (m)', range: [-0.2, 0.2], fixed: [-0.25, 0.25], colour: '#1d4ed8' },
  { key: 'theta', label: 'blended θ (each component)', multi: true },
  { key: 'pelvis', label: 'pelvis height (m)', colour: '#7c3aed' },
];

const THETA_COLOURS = ['#e11d48', '#2563eb', '#16a34a', '#d97706', '#7c3aed', '#0891b2', '#db2777',
  '#65a30d', '#9333ea', '#ea580c', '#0d9488', '#4f46e5'];

export class Plots {
  constructor(canvas) {
    this.canvas = canvas;
    this.ctx = canvas.getContext('2d');
    this.samples = [];  // {t, px, py, pz, theta: [...], pelvis}
    this.dirty = true;
    this.draws = 0;
  }

  // one state, plotted at the time it arrived (the simulation's own clock starts over at each
  // reset and fall; the page's does not)
  add(state, nowS = performance.now() / 1000) {
    const P = state.P || [0, 0, 0];
    this.samples.push({ t: nowS, px: Math.abs(P[0] ?? 0), py: P[1] ?? 0, pz: P[2] ?? 0,
      theta: state.theta || [], pelvis: state.pelvis_height ?? 0 });
    while (this.samples.length && this.samples[0].t < nowS - WINDOW_S) this.samples.shift();
    this.dirty = true;
  }

  draw() {
    if (!this.dirty) return;
    this.dirty = false;
    this.draws += 1;
    const { ctx, canvas } = this;
    const W = canvas.width, H = canvas.height;
    ctx.clearRect(0, 0, W, H);
    ctx.font = '11px system-ui, sans-serif';
    const ph = H / PANELS.length;
    const t1 = this.samples.length ? this.samples[this.samples.length - 1].t : WINDOW_S;
    const t0 = t1 - WINDOW_S;
    PANELS.forEach((panel, i) => this.panel(panel, 0, i * ph, W, ph, t0, t1));
  }

  panel(panel, x, y, w, h, t0, t1) {
    const { ctx } = this;
    const left = x + 44, right = x + w - 6, top = y + 16, bottom = y + h - 8;
    const series = panel.multi
      ? (this.samples[0]?.theta || []).map((_, k) => this.samples.map((s) => s.theta[k] ?? 0))
      : [this.samples.map((s) => s[panel.key])];
    let [lo, hi] = panel.fixed || [Infinity, -Infinity];
    if (!panel.fixed) {
      for (const ser of series) for (const v of ser) if (Number.isFinite(v)) { lo = Math.min(lo, v); hi = Math.max(hi, v); }
      if (!Number.isFinite(lo)) { lo = 0; hi = 1; }
      const pad = Math.max(1e-3, 0.1 * (hi - lo));
      lo -= pad; hi += pad;
    }
    const X = (t) => left + ((t - t0) / (t1 - t0)) * (right - left);
    const Y = (v) => bottom - ((v - lo) / (hi - lo)) * (bottom - top);
    ctx.fillStyle = '#fafbfc';
    ctx.fillRect(left, top, right - left, bottom - top);
    if (panel.range) {  // the optimised range
      ctx.fillStyle = '#e2ecf9';
      const a = Y(panel.range[1]), b = Y(panel.range[0]);
      ctx.fillRect(left, a, right - left, b - a);
    }
    ctx.strokeStyle = '#c5ccd6';
    ctx.strokeRect(left, top, right - left, bottom - top);
    ctx.fillStyle = '#333';
    ctx.fillText(panel.label, left, y + 12);
    ctx.fillText(hi.toFixed(2), x + 2, top + 8);
    ctx.fillText(lo.toFixed(2), x + 2, bottom);
    series.forEach((ser, k) => {
      ctx.strokeStyle = panel.multi ? THETA_COLOURS[k % THETA_COLOURS.length] : panel.colour;
      ctx.lineWidth = 1.5;
      ctx.beginPath();
      ser.forEach((v, j) => {
        const px = X(this.samples[j].t), py = Y(Math.min(hi, Math.max(lo, v)));
        if (j === 0) ctx.moveTo(px, py); else ctx.lineTo(px, py);
      });
      ctx.stroke();
    });
    if (!panel.multi && series[0].length) {
      const v = series[0][series[0].length - 1];
      ctx.fillStyle = panel.colour;
      ctx.fillText(v.toFixed(3), right - 40, y + 12);
    }
  }
}
