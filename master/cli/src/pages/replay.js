// Replay of one trial and task of the wheeled experiment: every setup's arena side by side,
// the time lines below on one time axis. The data is the page's own JSON block (browsers refuse
// fetch() of local files). The drawn state is window.replayState (read by the browser tests).
"use strict";
(function () {
  const data = JSON.parse(document.getElementById("replay-data").textContent);
  const runs = data.runs;
  const { rowAt, legend, player, timeline: timeLines } = window.GosReplay;
  const timeLabel = document.getElementById("time");
  const arenas = document.getElementById("arenas");
  const timeline = document.getElementById("timeline");
  const WHEEL_COLORS = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#8c564b", "#e377c2"];

  // Per run: its time column, the events (goals reached, reversals) and a canvas.
  let tEnd = 0;
  for (const r of runs) {
    r.t = r.cols.time;
    tEnd = Math.max(tEnd, r.t[r.t.length - 1]);
    r.goalTimes = [];
    r.reversals = [];
    const g = r.cols.goals, v = r.cols.forward_speed;
    for (let i = 1; i < r.t.length; i++) {
      if (g[i] > g[i - 1]) r.goalTimes.push(r.t[i]);
    }
    if (v) {
      // A reversal: the forward speed falls from clearly positive to clearly negative.
      let sign = 0;
      for (let i = 0; i < r.t.length; i++) {
        const s = v[i] > 0.05 ? 1 : v[i] < -0.05 ? -1 : 0;
        if (s === -1 && sign === 1) r.reversals.push(r.t[i]);
        if (s !== 0) sign = s;
      }
    }
    const box = document.createElement("div");
    box.className = "arena";
    const h = document.createElement("h3");
    h.textContent = r.setup + ": " + r.goals + " goals" +
      (r.defect ? ", wheel " + r.defect_wheel + " reversed" : "");
    const c = document.createElement("canvas");
    c.width = 380; c.height = 380;
    c.dataset.setup = r.setup;
    box.appendChild(h); box.appendChild(c);
    const info = document.createElement("div");
    info.className = "readout";
    box.appendChild(info);
    arenas.appendChild(box);
    r.canvas = c; r.info = info;
  }

  function drawArena(r, i) {
    const c = r.canvas, ctx = c.getContext("2d");
    const a = r.arena, half = a.arena_size / 2, pad = 12;
    const scale = (c.width - 2 * pad) / a.arena_size;
    const X = (x) => pad + (x + half) * scale;
    const Y = (y) => c.height - pad - (y + half) * scale;
    ctx.clearRect(0, 0, c.width, c.height);
    ctx.fillStyle = "#fafafa";
    ctx.fillRect(X(-half), Y(half), a.arena_size * scale, a.arena_size * scale);
    ctx.strokeStyle = "#333"; ctx.lineWidth = 3;
    ctx.strokeRect(X(-half), Y(half), a.arena_size * scale, a.arena_size * scale);
    const drawnBoxes = [];
    if (r.obstacles) {
      ctx.fillStyle = "#8d6e63";
      for (const b of a.obstacle_boxes) {
        // [centre x, centre y, half x, half y]
        const px = X(b[0] - b[2]), py = Y(b[1] + b[3]), w = 2 * b[2] * scale, hh = 2 * b[3] * scale;
        ctx.fillRect(px, py, w, hh);
        drawnBoxes.push({ x: b[0], y: b[1], size_x: 2 * b[2], size_y: 2 * b[3], px, py, w, h: hh });
      }
    }
    const gi = r.cols.goal_index[i];
    const visits = a.goals.map(() => 0);
    // Visits per goal up to now: each increment of `goals` is a visit of the goal active before it.
    const g = r.cols.goals;
    for (let k = 1; k <= i; k++) {
      if (g[k] > g[k - 1]) visits[r.cols.goal_index[k - 1] | 0] += g[k] - g[k - 1];
    }
    a.goals.forEach((p, k) => {
      ctx.beginPath();
      ctx.arc(X(p[0]), Y(p[1]), a.goal_radius * scale, 0, 2 * Math.PI);
      ctx.fillStyle = k === gi ? "rgba(46,125,50,0.55)" : "rgba(46,125,50,0.12)";
      ctx.fill();
      ctx.strokeStyle = "#2e7d32"; ctx.lineWidth = k === gi ? 3 : 1; ctx.stroke();
      ctx.fillStyle = "#1b5e20"; ctx.font = "12px sans-serif"; ctx.textAlign = "center";
      ctx.fillText("G" + (k + 1) + " ×" + visits[k], X(p[0]), Y(p[1]) + 4);
    });
    // Trail up to now.
    ctx.strokeStyle = "rgba(21,101,192,0.6)"; ctx.lineWidth = 1.2;
    ctx.beginPath();
    for (let k = 0; k <= i; k++) {
      const x = X(r.cols.x[k]), y = Y(r.cols.y[k]);
      if (k === 0) ctx.moveTo(x, y); else ctx.lineTo(x, y);
    }
    ctx.stroke();
    // Body (schematic capsule) and heading arrow.
    const x = r.cols.x[i], y = r.cols.y[i], th = r.cols.heading[i];
    ctx.save();
    ctx.translate(X(x), Y(y));
    // The plant's heading is in degrees, counter-clockwise from +x (y up; the canvas's y is down).
    ctx.rotate(-th * Math.PI / 180);
    // A schematic body twice the plant's size (about 0.9 m × 0.5 m), so it is seen in a 32 m arena.
    const L = 0.4 * scale, W = 0.5 * scale;
    ctx.fillStyle = r.cols.collision && r.cols.collision[i] > 0 ? "#e53935" : "#1565c0";
    ctx.beginPath();
    ctx.moveTo(-L, -W); ctx.lineTo(L, -W); ctx.arc(L, 0, W, -Math.PI / 2, Math.PI / 2);
    ctx.lineTo(-L, W); ctx.arc(-L, 0, W, Math.PI / 2, 3 * Math.PI / 2);
    ctx.fill();
    ctx.strokeStyle = "#fff"; ctx.lineWidth = 2;
    ctx.beginPath(); ctx.moveTo(0, 0); ctx.lineTo(L + W, 0); ctx.stroke();
    ctx.restore();
    return { x, y, heading: th, px: X(x), py: Y(y), goalIndex: gi, visits, boxes: drawnBoxes };
  }

  // The time lines: per run, motor commands, p, q, state and action as stacked bands.
  function bands() {
    const out = [];
    for (const r of runs) {
      const motors = Object.keys(r.cols).filter((k) => k.startsWith("motor["));
      const ps = Object.keys(r.cols).filter((k) => k.startsWith("p["));
      const qs = Object.keys(r.cols).filter((k) => k.startsWith("q["));
      out.push({ run: r, label: r.setup + ": motor", keys: motors, lo: -1, hi: 1 });
      if (ps.length) {
        out.push({ run: r, label: r.setup + ": p", keys: ps, lo: 0, hi: null });
        out.push({ run: r, label: r.setup + ": q", keys: qs, lo: null, hi: null });
        out.push({ run: r, label: r.setup + ": state, action", keys: ["state", "action"], lo: -1, hi: null, step: true });
      }
    }
    for (const b of out) {
      let lo = Infinity, hi = -Infinity;
      for (const k of b.keys) for (const v of b.run.cols[k]) { if (v !== null) { lo = Math.min(lo, v); hi = Math.max(hi, v); } }
      if (b.lo !== null) lo = Math.min(lo, b.lo);
      if (b.hi !== null) hi = Math.max(hi, b.hi);
      if (!(hi > lo)) { hi = lo + 1; }
      b.min = lo; b.max = hi;
    }
    return out;
  }
  const bandList = bands();
  // The colours of the wheels in every band (state: first colour, action: second).
  const wheels = runs.reduce((n, r) => Math.max(n, r.wheels | 0), 0);
  legend([
    ...Array.from({ length: wheels }, (_, k) => [WHEEL_COLORS[k % WHEEL_COLORS.length], "wheel " + (k + 1)]),
    ["rgba(46,125,50,0.8)", "goal reached"],
    ["rgba(239,108,0,0.8)", "reversal"],
  ]);
  for (const b of bandList) {
    b.range = true;
    b.color = (m) => WHEEL_COLORS[m % WHEEL_COLORS.length];
    b.marks = (ctx, TX, y0, h) => {
      for (const t of b.run.goalTimes) { ctx.fillStyle = "rgba(46,125,50,0.6)"; ctx.fillRect(TX(t) - 0.5, y0, 1.5, h); }
      for (const t of b.run.reversals) { ctx.fillStyle = "rgba(239,108,0,0.5)"; ctx.fillRect(TX(t) - 0.5, y0 + h - 8, 1.5, 8); }
    };
  }
  const lines = timeLines(timeline, Math.max(800, arenas.clientWidth || 900), bandList, tEnd);

  const state = {
    t: 0, tEnd, playing: false, speed: 10, frames: 0, trial: data.trial, task: data.task,
    runs: [], robot: null, goalCount: 0,
  };
  window.replayState = state;

  function draw() {
    const t = state.t;
    state.runs = runs.map((r) => {
      const i = rowAt(r.t, t);
      const s = drawArena(r, i);
      const goals = r.cols.goals[i];
      r.info.textContent = "t " + r.t[i].toFixed(1) + " s · goals " + goals +
        " · goal G" + ((r.cols.goal_index[i] | 0) + 1) +
        (r.cols.state ? " · state " + r.cols.state[i] + " action " + r.cols.action[i] : "");
      return Object.assign(s, { setup: r.setup, row: i, time: r.t[i], goals, total: r.goals });
    });
    // The first run's robot as the page's robot; every run is in state.runs.
    state.robot = state.runs[0];
    state.goalCount = state.runs[0].goals;
    lines.cursor(t);
    timeLabel.textContent = "t = " + t.toFixed(1) + " s";
    state.frames++;
  }

  const seek = player(state, draw);
  timeline.addEventListener("click", (e) => seek(lines.timeAt(e)));
})();
