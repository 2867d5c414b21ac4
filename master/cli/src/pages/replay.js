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
  // How the robot is drawn (colours, and the zoomed view's width in body lengths).
  const WHEEL_FILL = "#212121", DEFECT_COLOR = "#ff1744", ZOOM_LENGTHS = 5;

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
    // Beside the arena: a view that follows the robot, a few body lengths across.
    const z = document.createElement("canvas");
    z.width = 220; z.height = 380;
    z.className = "zoom";
    box.appendChild(h); box.appendChild(c); box.appendChild(z);
    const info = document.createElement("div");
    info.className = "readout";
    box.appendChild(info);
    arenas.appendChild(box);
    r.canvas = c; r.zoom = z; r.info = info;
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
    const pose = poseAt(r, i);
    const robot = drawRobot(ctx, r, i, pose, X, Y, scale);
    return { x: pose.x, y: pose.y, heading: r.cols.heading[i], yaw: pose.yaw, px: X(pose.x), py: Y(pose.y),
      goalIndex: gi, visits, boxes: drawnBoxes, wheels: robot.wheels };
  }

  // The body's pose at row i: position and the yaw of its orientation quaternion (w, x, y, z in
  // the frame x, y, up), or the heading where a trace has no quaternion.
  function poseAt(r, i) {
    const c = r.cols, x = c.x[i], y = c.y[i];
    if (c["orientation[1]"]) {
      const w = c["orientation[1]"][i], qx = c["orientation[2]"][i], qy = c["orientation[3]"][i], qz = c["orientation[4]"][i];
      const yaw = Math.atan2(2 * (w * qz + qx * qy), 1 - 2 * (qy * qy + qz * qz));
      return { x, y, yaw };
    }
    return { x, y, yaw: c.heading[i] * Math.PI / 180 };
  }

  // The robot at its true size from the plant's geometry (arena.body, wheel_radius,
  // wheel_offsets) at `pose`, mapped by X, Y (metres to pixels, `scale` pixels per metre): the
  // body capsule, the wheels (the defective one ringed red), on each wheel the point of its rim
  // that its rotation has carried (filled while on the upper half), and the heading.
  function drawRobot(ctx, r, i, pose, X, Y, scale) {
    const a = r.arena, [L, W] = a.body, rw = a.wheel_radius;
    const cos = Math.cos(pose.yaw), sin = Math.sin(pose.yaw);
    const world = (f, l) => [pose.x + f * cos - l * sin, pose.y + f * sin + l * cos];
    const wheels = a.wheel_offsets.map((o, k) => {
      const [wx, wy] = world(o[0], o[1]);
      const col = r.cols["wheel_angle[" + (k + 1) + "]"];
      const angle = col ? col[i] * Math.PI / 180 : 0;
      return { x: wx, y: wy, px: X(wx), py: Y(wy), angle, defective: r.defect && r.defect_wheel === k + 1,
        motor: r.cols["motor[" + (k + 1) + "]"] ? r.cols["motor[" + (k + 1) + "]"][i] : 0 };
    });
    ctx.save();
    ctx.translate(X(pose.x), Y(pose.y));
    ctx.rotate(-pose.yaw);
    const hl = (L - W) / 2 * scale, hw = W / 2 * scale;
    ctx.fillStyle = r.cols.collision && r.cols.collision[i] > 0 ? "#e53935" : "#1565c0";
    ctx.beginPath();
    ctx.moveTo(-hl, -hw); ctx.lineTo(hl, -hw); ctx.arc(hl, 0, hw, -Math.PI / 2, Math.PI / 2);
    ctx.lineTo(-hl, hw); ctx.arc(-hl, 0, hw, Math.PI / 2, 3 * Math.PI / 2);
    ctx.fill();
    ctx.strokeStyle = "#fff"; ctx.lineWidth = Math.max(1, 0.04 * scale);
    ctx.beginPath(); ctx.moveTo(0, 0); ctx.lineTo(L / 2 * scale, 0); ctx.stroke();
    ctx.restore();
    for (const w of wheels) {
      ctx.beginPath(); ctx.arc(w.px, w.py, Math.max(1.5, rw * scale), 0, 2 * Math.PI);
      ctx.fillStyle = WHEEL_FILL; ctx.fill();
      if (w.defective) { ctx.strokeStyle = DEFECT_COLOR; ctx.lineWidth = Math.max(3, 0.08 * scale); ctx.stroke(); }
      // A point of the rim about the axle, seen from above: rw * sin(angle) along the heading.
      const f = rw * Math.sin(w.angle) * scale, up = Math.cos(w.angle) > 0;
      const mx = w.px + f * cos, my = w.py - f * sin;
      const mr = Math.max(1, 0.25 * rw * scale);
      ctx.beginPath(); ctx.arc(mx, my, mr, 0, 2 * Math.PI);
      if (up) { ctx.fillStyle = "#fff"; ctx.fill(); } else { ctx.strokeStyle = "#fff"; ctx.lineWidth = 1; ctx.stroke(); }
    }
    return { wheels };
  }

  // The view that follows the robot: centred on it, ZOOM_LENGTHS body lengths across.
  function drawZoom(r, i) {
    const c = r.zoom, ctx = c.getContext("2d");
    const a = r.arena, pose = poseAt(r, i);
    const scale = c.width / (ZOOM_LENGTHS * a.body[0]);
    const cx = c.width / 2, cy = c.height / 2;
    const X = (x) => cx + (x - pose.x) * scale, Y = (y) => cy - (y - pose.y) * scale;
    const half = a.arena_size / 2;
    ctx.fillStyle = "#e0e0e0"; ctx.fillRect(0, 0, c.width, c.height);
    ctx.fillStyle = "#fafafa"; ctx.fillRect(X(-half), Y(half), a.arena_size * scale, a.arena_size * scale);
    // A 1 m grid, so that motion shows though the view follows the robot.
    ctx.strokeStyle = "#e6e6e6"; ctx.lineWidth = 1; ctx.beginPath();
    const span = c.height / scale / 2 + 1;
    for (let g = Math.ceil(pose.x - span); g <= pose.x + span; g++) { ctx.moveTo(X(g), 0); ctx.lineTo(X(g), c.height); }
    for (let g = Math.ceil(pose.y - span); g <= pose.y + span; g++) { ctx.moveTo(0, Y(g)); ctx.lineTo(c.width, Y(g)); }
    ctx.stroke();
    if (r.obstacles) {
      ctx.fillStyle = "#8d6e63";
      for (const b of a.obstacle_boxes) ctx.fillRect(X(b[0] - b[2]), Y(b[1] + b[3]), 2 * b[2] * scale, 2 * b[3] * scale);
    }
    a.goals.forEach((p) => {
      ctx.beginPath(); ctx.arc(X(p[0]), Y(p[1]), a.goal_radius * scale, 0, 2 * Math.PI);
      ctx.fillStyle = "rgba(46,125,50,0.15)"; ctx.fill();
    });
    ctx.strokeStyle = "rgba(21,101,192,0.6)"; ctx.lineWidth = 1.5;
    ctx.beginPath();
    for (let k = Math.max(0, i - 600); k <= i; k++) {
      const x = X(r.cols.x[k]), y = Y(r.cols.y[k]);
      if (k === Math.max(0, i - 600)) ctx.moveTo(x, y); else ctx.lineTo(x, y);
    }
    ctx.stroke();
    const robot = drawRobot(ctx, r, i, pose, X, Y, scale);
    // Each wheel's motor command as a bar along the heading (forward positive).
    ctx.font = "11px sans-serif"; ctx.fillStyle = "#333"; ctx.textAlign = "left";
    robot.wheels.forEach((w, k) => {
      ctx.fillText("wheel " + (k + 1) + (w.defective ? " (defective)" : "") + ": motor " + w.motor.toFixed(2),
        6, c.height - 8 - 14 * (robot.wheels.length - 1 - k));
    });
    ctx.strokeStyle = "#333"; ctx.strokeRect(0.5, 0.5, c.width - 1, c.height - 1);
    return { scale, cx, cy, wheels: robot.wheels.map((w) => ({ x: w.x, y: w.y, px: X(w.x), py: Y(w.y), angle: w.angle, defective: w.defective })) };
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
      s.zoom = drawZoom(r, i);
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
