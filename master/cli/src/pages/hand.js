// Replay of one placement trial of the hand experiment: every setup side by side, the time
// lines below on one time axis. The data is the page's own JSON block. The drawn state is
// window.replayState (read by the browser tests).
"use strict";
(function () {
  const data = JSON.parse(document.getElementById("replay-data").textContent);
  const runs = data.runs;
  const { rowAt, legend, player, timeline: timeLines } = window.GosReplay;
  const timeLabel = document.getElementById("time");
  const arenas = document.getElementById("arenas");
  const timeline = document.getElementById("timeline");
  const DIGITS = ["thumb", "index", "middle", "ring", "little"];
  const COLORS = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#8c564b"];
  const EVENT_COLORS = { drop: "#1565c0", placed: "#2e7d32", lost: "#c62828", removed: "#9e9e9e" };

  let tEnd = 0;
  for (const r of runs) {
    r.t = r.cols.time;
    tEnd = Math.max(tEnd, r.t[r.t.length - 1]);
    r.angles = Object.keys(r.cols).filter((k) => k.startsWith("angle["));
    // Events from the recorded counts and object_in_play, row by row (rows are written at every
    // step where one of them changed, so each event has the time of its step).
    r.events = [];
    const dropped = r.cols.objects_dropped, placed = r.cols.objects_placed;
    const lost = r.cols.objects_lost, inPlay = r.cols.object_in_play;
    for (let i = 1; i < r.t.length; i++) {
      if (dropped[i] > dropped[i - 1]) r.events.push({ kind: "drop", t: r.t[i] });
      if (placed[i] > placed[i - 1]) r.events.push({ kind: "placed", t: r.t[i] });
      // The plant counts the losses (a ball below the palm) and says when a ball is in play.
      if (lost[i] > lost[i - 1]) r.events.push({ kind: "lost", t: r.t[i] });
      else if (inPlay[i - 1] > 0 && !(inPlay[i] > 0)) r.events.push({ kind: "removed", t: r.t[i] });
    }
    const box = document.createElement("div");
    box.className = "arena";
    const h = document.createElement("h3");
    h.textContent = r.setup + ": " + r.placed + " of " + r.dropped + " placed";
    const c = document.createElement("canvas");
    c.width = 560; c.height = 360;
    c.title = "drag to turn, wheel to zoom";
    box.appendChild(h); box.appendChild(c);
    const info = document.createElement("div");
    info.className = "readout";
    box.appendChild(info);
    arenas.appendChild(box);
    r.canvas = c; r.info = info;
  }

  // Per run: the geometry the plant exported (r.geometry, by variable name), the rows that carry
  // the segments' poses (at their own times, fewer than the trace's rows), and the camera.
  for (const r of runs) {
    const g = r.geometry, n = r.angles.length;
    const G = (name, k) => g[name + "[" + (k + 1) + "]"];
    r.digits = [];
    for (let d = 0; 3 * d < n; d++) {
      r.digits.push({ base: [G("digit_base_x", d), G("digit_base_y", d), G("digit_base_z", d)],
        axis: [G("digit_axis_x", d), G("digit_axis_y", d), G("digit_axis_z", d)] });
    }
    r.lengths = Array.from({ length: n }, (_, k) => G("segment_length", k));
    r.palm = [g.palm_size_x / 2, g.palm_size_y / 2, g.palm_size_z / 2];
    // The poses at their own times (in 1/scale units): the replay interpolates between them.
    const poses = r.poses || { scale: 1, time: [] };
    r.poseT = poses.time;
    r.pose = Object.fromEntries(Object.entries(poses).filter(([k]) => k.startsWith("segment_"))
      .map(([k, v]) => [k, v.map((x) => x / poses.scale)]));
    // The camera looks at the middle of the straight hand's bounding box.
    const pts = [[-r.palm[0], -r.palm[1], -r.palm[2]], [r.palm[0], r.palm[1], r.palm[2]]];
    r.digits.forEach((dg, d) => {
      const len = r.lengths.slice(3 * d, 3 * d + 3).reduce((x, y) => x + y, 0);
      pts.push(dg.axis.map((a, k) => dg.base[k] + a * len));
    });
    const lo = [0, 1, 2].map((k) => Math.min(...pts.map((p) => p[k])));
    const hi = [0, 1, 2].map((k) => Math.max(...pts.map((p) => p[k])));
    const size = Math.hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]);
    r.camera = { target: [0, 1, 2].map((k) => (lo[k] + hi[k]) / 2), yaw: 0.6, pitch: 0.75, dist: 1.25 * size,
      focal: 1.1 * 360, cx: 185, cy: 180 };
    attachMouse(r);
  }

  // Mouse: drag turns the camera about the hand, the wheel zooms.
  function attachMouse(r) {
    let drag = null;
    r.canvas.addEventListener("mousedown", (e) => { drag = [e.clientX, e.clientY, r.camera.yaw, r.camera.pitch]; });
    window.addEventListener("mouseup", () => { drag = null; });
    window.addEventListener("mousemove", (e) => {
      if (!drag) return;
      r.camera.yaw = drag[2] + (e.clientX - drag[0]) * 0.01;
      r.camera.pitch = Math.max(-1.5, Math.min(1.5, drag[3] + (e.clientY - drag[1]) * 0.01));
      redraw();
    });
    r.canvas.addEventListener("wheel", (e) => {
      e.preventDefault();
      r.camera.dist *= Math.exp(e.deltaY * 0.001);
      redraw();
    }, { passive: false });
  }

  // A point of the world (y up) in the camera: turned by yaw about y and pitch about x, then the
  // perspective division; d is the depth (larger is farther).
  function project(cam, p) {
    const v = [p[0] - cam.target[0], p[1] - cam.target[1], p[2] - cam.target[2]];
    const cy = Math.cos(cam.yaw), sy = Math.sin(cam.yaw), cp = Math.cos(cam.pitch), sp = Math.sin(cam.pitch);
    const x1 = cy * v[0] + sy * v[2], z1 = -sy * v[0] + cy * v[2], y1 = v[1];
    const y2 = cp * y1 - sp * z1, z2 = sp * y1 + cp * z1;
    const d = cam.dist - z2;
    return [cam.cx + (cam.focal * x1) / d, cam.cy - (cam.focal * y2) / d, d];
  }

  // q (w, x, y, z) applied to v.
  function rotate(q, v) {
    const [w, x, y, z] = q;
    const tx = 2 * (y * v[2] - z * v[1]), ty = 2 * (z * v[0] - x * v[2]), tz = 2 * (x * v[1] - y * v[0]);
    return [v[0] + w * tx + (y * tz - z * ty), v[1] + w * ty + (z * tx - x * tz), v[2] + w * tz + (x * ty - y * tx)];
  }

  // Segment k's pose at time t: between the pose rows around it, the position linear and the
  // quaternion normalized-linear (the same hemisphere first).
  function segmentPose(r, k, t) {
    const ts = r.poseT, c = r.pose, n = "[" + (k + 1) + "]";
    const get = (i) => ({ p: ["segment_x", "segment_y", "segment_z"].map((a) => c[a + n][i]),
      q: ["segment_qw", "segment_qx", "segment_qy", "segment_qz"].map((a) => c[a + n][i]) });
    let lo = 0, hi = ts.length - 1;
    if (t <= ts[0]) return get(0);
    if (t >= ts[hi]) return get(hi);
    while (hi - lo > 1) { const m = (lo + hi) >> 1; if (ts[m] <= t) lo = m; else hi = m; }
    const a = get(lo), b = get(hi);
    const f = (t - ts[lo]) / (ts[hi] - ts[lo]);
    const dot = a.q.reduce((s, x, j) => s + x * b.q[j], 0), sgn = dot < 0 ? -1 : 1;
    const q = a.q.map((x, j) => x + (sgn * b.q[j] - x) * f), nq = Math.hypot(...q);
    return { p: a.p.map((x, j) => x + (b.p[j] - x) * f), q: q.map((x) => x / nq) };
  }

  // The hand in 3D at time t (row i for the ball and the angles): the palm box, the 15 segments
  // as capsules from their recorded poses along the digit's axis, the ball; far to near.
  function drawHand(r, i, t) {
    const c = r.canvas, ctx = c.getContext("2d"), cam = r.camera, g = r.geometry;
    ctx.fillStyle = "#fff"; ctx.fillRect(0, 0, c.width, c.height);
    const items = [];
    const segments = [];
    if (r.poseT.length) r.digits.forEach((dg, d) => {
      for (let s = 0; s < 3; s++) {
        const k = 3 * d + s, pose = segmentPose(r, k, t);
        const off = rotate(pose.q, dg.axis.map((x) => x * r.lengths[k]));
        const a = pose.p, b = a.map((x, j) => x + off[j]);
        const pa = project(cam, a), pb = project(cam, b);
        segments.push({ a, b, pa: [pa[0], pa[1]], pb: [pb[0], pb[1]] });
        items.push({ d: (pa[2] + pb[2]) / 2, draw: () => {
          ctx.strokeStyle = COLORS[d % COLORS.length]; ctx.lineCap = "round";
          ctx.lineWidth = (2 * g.segment_radius * cam.focal) / ((pa[2] + pb[2]) / 2);
          ctx.beginPath(); ctx.moveTo(pa[0], pa[1]); ctx.lineTo(pb[0], pb[1]); ctx.stroke();
          // The joint, darker, so the segments read as a chain.
          ctx.fillStyle = "rgba(0,0,0,0.35)";
          ctx.beginPath(); ctx.arc(pa[0], pa[1], Math.max(1.5, ctx.lineWidth * 0.18), 0, 2 * Math.PI); ctx.fill();
        } });
      }
    });
    const present = r.cols.object_present[i] > 0;
    const inPlay = r.cols.object_in_play[i] > 0;
    let ball = null;
    if (inPlay) {
      const p = [r.cols.object_x[i], r.cols.object_y[i], r.cols.object_z[i]];
      const pp = project(cam, p);
      ball = { x: p[0], y: p[1], z: p[2], px: pp[0], py: pp[1] };
      items.push({ d: pp[2], draw: () => {
        ctx.beginPath(); ctx.arc(pp[0], pp[1], (g.ball_radius * cam.focal) / pp[2], 0, 2 * Math.PI);
        ctx.fillStyle = present ? "rgba(198,40,40,0.9)" : "rgba(120,120,120,0.8)"; ctx.fill();
      } });
    }
    // The palm: its faces that face the camera. Everything else is above its top face or at its
    // edges, so it is drawn first when the camera is above the top face and last when below.
    const [hx, hy, hz] = r.palm;
    const corner = (sx, sy, sz) => project(cam, [sx * hx, sy * hy, sz * hz]);
    const faces = [
      [[-1, 1, -1], [1, 1, -1], [1, 1, 1], [-1, 1, 1]], [[-1, -1, -1], [-1, -1, 1], [1, -1, 1], [1, -1, -1]],
      [[-1, -1, 1], [-1, 1, 1], [1, 1, 1], [1, -1, 1]], [[-1, -1, -1], [1, -1, -1], [1, 1, -1], [-1, 1, -1]],
      [[1, -1, -1], [1, -1, 1], [1, 1, 1], [1, 1, -1]], [[-1, -1, -1], [-1, 1, -1], [-1, 1, 1], [-1, -1, 1]],
    ];
    const drawPalm = () => {
      for (const f of faces) {
        const p = f.map((v) => corner(...v));
        const area = p.reduce((s, a, j) => { const b = p[(j + 1) % p.length]; return s + a[0] * b[1] - b[0] * a[1]; }, 0);
        if (area >= 0) continue;
        ctx.beginPath(); p.forEach((a, j) => (j ? ctx.lineTo(a[0], a[1]) : ctx.moveTo(a[0], a[1])));
        ctx.closePath(); ctx.fillStyle = f[0][1] === f[2][1] ? (f[0][1] > 0 ? "#ffe0b2" : "#d7b58f") : "#f0c890";
        ctx.fill(); ctx.strokeStyle = "#8d6e63"; ctx.lineWidth = 1; ctx.stroke();
      }
    };
    const camHeight = cam.target[1] + cam.dist * Math.sin(cam.pitch);
    const above = camHeight > hy;
    if (above) drawPalm();
    items.sort((a, b) => b.d - a.d).forEach((it) => it.draw());
    if (!above) drawPalm();
    // The 15 joint angles as bars (−1 .. 1).
    const angles = r.angles.map((k) => r.cols[k][i]);
    const bx = 380, by = 24, bw = 150, bh = 18;
    ctx.font = "11px sans-serif"; ctx.textAlign = "right";
    angles.forEach((a, k) => {
      const y = by + k * (bh + 3);
      ctx.fillStyle = "#eee"; ctx.fillRect(bx, y, bw, bh);
      ctx.fillStyle = COLORS[Math.floor(k / 3) % COLORS.length];
      const mid = bx + bw / 2, w = (Math.max(-1.2, Math.min(1.2, a)) * bw) / 2.4;
      ctx.fillRect(Math.min(mid, mid + w), y + 3, Math.abs(w), bh - 6);
      ctx.fillStyle = "#333";
      ctx.fillText(DIGITS[Math.floor(k / 3)] + " " + (k % 3 + 1), bx - 4, y + 13);
    });
    return { present, inPlay, objectDrawn: ball !== null, ball, angles, segments,
      camera: Object.assign({}, cam) };
  }

  const bands = [];
  for (const r of runs) {
    bands.push({ run: r, label: r.setup + ": angles", keys: r.angles, min: -1.2, max: 1.2 });
    if (r.cols.p) {
      bands.push({ run: r, label: r.setup + ": p, q", keys: ["p", "q"], min: -1, max: 1.1 });
    }
    bands.push({ run: r, label: r.setup + ": in hand", keys: ["object_present"], min: -0.1, max: 1.1, step: true });
  }
  legend(Object.entries(EVENT_COLORS).map(([kind, c]) => [c, kind]));
  for (const b of bands) {
    b.color = (m) => (b.keys.length > 2 ? COLORS[Math.floor(m / 3) % COLORS.length] : COLORS[m]);
    b.marks = (ctx, TX, y0, h) => {
      for (const e of b.run.events) { ctx.fillStyle = EVENT_COLORS[e.kind]; ctx.fillRect(TX(e.t) - 1, y0, 2, h); }
    };
  }
  const lines = timeLines(timeline, Math.max(800, arenas.clientWidth || 900), bands, tEnd);

  const state = { t: 0, tEnd, playing: false, speed: 10, frames: 0, trial: data.trial, runs: [],
    events: runs.map((r) => ({ setup: r.setup, events: r.events })) };
  window.replayState = state;

  function draw() {
    const t = state.t;
    state.runs = runs.map((r) => {
      const i = rowAt(r.t, t);
      const s = drawHand(r, i, t);
      const dropped = r.cols.objects_dropped[i], placed = r.cols.objects_placed[i];
      r.info.textContent = "t " + r.t[i].toFixed(2) + " s · dropped " + dropped + " · placed " + placed +
        (s.present ? " · object in the hand" : "") + (s.ball ? " · height " + s.ball.y.toFixed(2) : "") + (r.cols.p ? " · p " + r.cols.p[i] + " q " + r.cols.q[i] : "");
      return Object.assign(s, { setup: r.setup, row: i, time: r.t[i], dropped, placed });
    });
    lines.cursor(t);
    timeLabel.textContent = "t = " + t.toFixed(2) + " s";
    state.frames++;
  }
  function redraw() { if (state.ready) draw(); }
  player(state, draw);
})();
