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
    c.width = 520; c.height = 340;
    box.appendChild(h); box.appendChild(c);
    const info = document.createElement("div");
    info.className = "readout";
    box.appendChild(info);
    arenas.appendChild(box);
    r.canvas = c; r.info = info;
  }

  // The hand from above: the palm, the digits as chains whose segments shorten with the cosine
  // of the curl accumulated along the digit (joint angle 0..90° from the normalized -1..1).
  function drawHand(r, i) {
    const c = r.canvas, ctx = c.getContext("2d");
    ctx.clearRect(0, 0, c.width, c.height);
    const cx = 170, cy = 230, S = 60;
    ctx.fillStyle = "#ffe0b2"; ctx.strokeStyle = "#8d6e63"; ctx.lineWidth = 2;
    // The palm: x and z from -0.9 to 0.9 (the plant's variable descriptions), +z towards the fingers.
    ctx.fillRect(cx - 0.9 * S, cy - 0.9 * S, 1.8 * S, 1.8 * S);
    ctx.strokeRect(cx - 0.9 * S, cy - 0.9 * S, 1.8 * S, 1.8 * S);
    const angles = r.angles.map((k) => r.cols[k][i]);
    const bases = [[-0.9, 0.3, Math.PI], [-0.675, -0.9, -Math.PI / 2], [-0.225, -0.9, -Math.PI / 2],
      [0.225, -0.9, -Math.PI / 2], [0.675, -0.9, -Math.PI / 2]];
    for (let d = 0; d < 5 && 3 * d + 2 < angles.length; d++) {
      let [x, y, dir] = bases[d];
      let px = cx + x * S, py = cy + y * S, curl = 0;
      ctx.strokeStyle = COLORS[d]; ctx.lineWidth = 9; ctx.lineCap = "round";
      ctx.beginPath(); ctx.moveTo(px, py);
      for (let j = 0; j < 3; j++) {
        curl += ((angles[3 * d + j] + 1) / 2) * (Math.PI / 2);
        const len = 0.55 * S * Math.max(0.05, Math.cos(Math.min(curl, Math.PI / 2)));
        px += Math.cos(dir) * len; py += Math.sin(dir) * len;
        ctx.lineTo(px, py);
      }
      ctx.stroke();
    }
    const present = r.cols.object_present[i] > 0;
    const hasPos = !!r.cols.object_x;
    const inPlay = hasPos ? r.cols.object_in_play[i] > 0 : present;
    let ball = null;
    if (inPlay) {
      // From above at the recorded centre (x, z); the higher, the larger (a cue for its height y).
      const x = hasPos ? r.cols.object_x[i] : 0, y = hasPos ? r.cols.object_y[i] : 0.5, z = hasPos ? r.cols.object_z[i] : 0;
      const rad = S * 0.3 * (1 + 0.25 * Math.max(0, y));
      ctx.beginPath(); ctx.arc(cx + x * S, cy - z * S, rad, 0, 2 * Math.PI);
      ctx.fillStyle = present ? "rgba(198,40,40,0.8)" : "rgba(120,120,120,0.6)"; ctx.fill();
      ball = { x, y, z, px: cx + x * S, py: cy - z * S };
    }
    // The 15 joint angles as bars (−1 .. 1).
    const bx = 330, by = 20, bw = 170, bh = 18;
    ctx.font = "11px sans-serif"; ctx.textAlign = "right";
    angles.forEach((a, k) => {
      const y = by + k * (bh + 2);
      ctx.fillStyle = "#eee"; ctx.fillRect(bx, y, bw, bh);
      ctx.fillStyle = COLORS[Math.floor(k / 3) % COLORS.length];
      const mid = bx + bw / 2, w = (Math.max(-1.2, Math.min(1.2, a)) * bw) / 2.4;
      ctx.fillRect(Math.min(mid, mid + w), y + 3, Math.abs(w), bh - 6);
      ctx.fillStyle = "#333";
      ctx.fillText(DIGITS[Math.floor(k / 3)] + " " + (k % 3 + 1), bx - 4, y + 13);
    });
    return { present, inPlay, objectDrawn: ball !== null, ball, angles };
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
      const s = drawHand(r, i);
      const dropped = r.cols.objects_dropped[i], placed = r.cols.objects_placed[i];
      r.info.textContent = "t " + r.t[i].toFixed(2) + " s · dropped " + dropped + " · placed " + placed +
        (s.present ? " · object in the hand" : "") + (s.ball ? " · height " + s.ball.y.toFixed(2) : "") + (r.cols.p ? " · p " + r.cols.p[i] + " q " + r.cols.q[i] : "");
      return Object.assign(s, { setup: r.setup, row: i, time: r.t[i], dropped, placed });
    });
    lines.cursor(t);
    timeLabel.textContent = "t = " + t.toFixed(2) + " s";
    state.frames++;
  }
  player(state, draw);
})();
