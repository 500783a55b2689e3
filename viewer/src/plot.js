// A small 2D plot of the scalar channels of the loaded trajectories (each normalised to its own
// range, one line per channel and env) with a cursor at the current time.
const COLORS = ['#d62728', '#1f77b4', '#2ca02c', '#ff7f0e', '#9467bd', '#8c564b', '#e377c2', '#17becf'];

export class ChannelPlot {
  constructor(canvas) {
    this.canvas = canvas;
    this.series = [];
    this.duration = 0;
  }

  setTrajectories(trajectories) {
    this.series = [];
    this.duration = 0;
    for (const t of trajectories) {
      this.duration = Math.max(this.duration, (t.frameCount - 1) * (t.frameDt || 1 / 30));
      t.channels.forEach((c, ci) => {
        for (let e = 0; e < t.envCount; e++) {
          const values = Array.from({ length: t.frameCount }, (_, f) => c.values[f * t.envCount + e]);
          const finite = values.filter(Number.isFinite);
          this.series.push({ label: `${c.name}${t.envCount > 1 ? ' env ' + e : ''}`, values, dt: t.frameDt || 1 / 30,
            min: Math.min(...finite), max: Math.max(...finite), color: COLORS[(this.series.length) % COLORS.length], channel: ci });
        }
      });
    }
    this.canvas.style.display = this.series.length ? 'block' : 'none';
  }

  draw(time) {
    if (!this.series.length) return;
    const c = this.canvas;
    const w = (c.width = c.clientWidth), h = (c.height = c.clientHeight);
    const g = c.getContext('2d');
    g.clearRect(0, 0, w, h);
    const x = (t) => 40 + (w - 50) * (this.duration > 0 ? t / this.duration : 0);
    this.series.forEach((s, i) => {
      const span = s.max - s.min || 1;
      g.strokeStyle = s.color;
      g.beginPath();
      s.values.forEach((v, f) => {
        const y = h - 8 - (h - 16) * ((v - s.min) / span);
        if (f === 0) g.moveTo(x(f * s.dt), y); else g.lineTo(x(f * s.dt), y);
      });
      g.stroke();
      g.fillStyle = s.color;
      g.fillText(`${s.label} [${s.min.toPrecision(3)}, ${s.max.toPrecision(3)}]`, 44 + (i % 4) * 200, 12 + 12 * Math.floor(i / 4));
    });
    g.strokeStyle = '#000';
    g.beginPath();
    g.moveTo(x(time), 0);
    g.lineTo(x(time), h);
    g.stroke();
  }
}
