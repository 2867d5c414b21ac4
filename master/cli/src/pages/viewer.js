// Signal viewer: every column of one or more result CSVs against time. The data is the page's
// own JSON block with each column as base64 little-endian floats. Drawing keeps, per pixel
// column, the minimum and maximum of the rows it covers. The drawn state is window.viewerState.
"use strict";
(function () {
  const t0 = performance.now();
  const raw = JSON.parse(document.getElementById("viewer-data").textContent);
  function decode(b64, f64) {
    const s = atob(b64);
    const bytes = new Uint8Array(s.length);
    for (let i = 0; i < s.length; i++) bytes[i] = s.charCodeAt(i);
    return f64 ? new Float64Array(bytes.buffer) : new Float32Array(bytes.buffer);
  }
  const runs = raw.runs.map((r) => ({
    label: r.label,
    rows: r.rows,
    names: r.names,
    cols: r.columns.map((c, j) => decode(c, j === 0 || r.encoding === "f64")),
  }));
  const COLORS = ["#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b", "#e377c2", "#17becf"];
  // Variables: every column but time, in the order of the first run that has it.
  const vars = [];
  for (const r of runs) for (const n of r.names.slice(1)) if (!vars.includes(n)) vars.push(n);
  const chosen = new Set(vars.slice(0, 8));
  let tMin = Infinity, tMax = -Infinity;
  for (const r of runs) {
    if (r.rows) { tMin = Math.min(tMin, r.cols[0][0]); tMax = Math.max(tMax, r.cols[0][r.rows - 1]); }
  }
  if (!(tMax > tMin)) { tMin = isFinite(tMin) ? tMin : 0; tMax = tMin + 1; }
  const view = { t0: tMin, t1: tMax };
  const plot = document.getElementById("plot");
  const readout = document.getElementById("readout");
  const varsBox = document.getElementById("vars");
  // One colour per run (every panel overlays the runs).
  const legend = document.getElementById("legend");
  runs.forEach((r, k) => {
    const s = document.createElement("span");
    const i = document.createElement("i");
    i.style.background = COLORS[k % COLORS.length];
    s.appendChild(i); s.appendChild(document.createTextNode(r.label + " (" + r.rows + " rows)"));
    legend.appendChild(s);
  });
  const state = { traces: [], cursor: null, drawMs: 0, loadMs: 0, view, chosen: [], vars };
  window.viewerState = state;

  vars.forEach((n) => {
    const l = document.createElement("label");
    const c = document.createElement("input");
    c.type = "checkbox"; c.checked = chosen.has(n); c.dataset.var = n;
    c.addEventListener("change", () => { if (c.checked) chosen.add(n); else chosen.delete(n); draw(); });
    l.appendChild(c); l.appendChild(document.createTextNode(" " + n));
    varsBox.appendChild(l);
  });
  function setAll(on) {
    for (const c of varsBox.querySelectorAll("input")) { c.checked = on; if (on) chosen.add(c.dataset.var); else chosen.delete(c.dataset.var); }
    draw();
  }
  document.getElementById("all").addEventListener("click", () => setAll(true));
  document.getElementById("none").addEventListener("click", () => setAll(false));
  document.getElementById("reset").addEventListener("click", () => zoom(tMin, tMax));

  // First row with time >= t.
  function lowerBound(ts, n, t) {
    let lo = 0, hi = n;
    while (lo < hi) { const m = (lo + hi) >> 1; if (ts[m] < t) lo = m + 1; else hi = m; }
    return lo;
  }
  const LEFT = 70, RIGHT = 12, PANEL = 120, GAP = 14, TOP = 6;
  const panels = () => vars.filter((v) => chosen.has(v));
  const TX = (t) => LEFT + ((t - view.t0) / (view.t1 - view.t0)) * (plot.width - LEFT - RIGHT);
  const XT = (x) => view.t0 + ((x - LEFT) / (plot.width - LEFT - RIGHT)) * (view.t1 - view.t0);

  function draw() {
    const start = performance.now();
    const ps = panels();
    plot.width = Math.max(600, plot.parentElement.clientWidth - 10);
    plot.height = Math.max(200, TOP + ps.length * (PANEL + GAP) + 24);
    const ctx = plot.getContext("2d");
    ctx.fillStyle = "#fff"; ctx.fillRect(0, 0, plot.width, plot.height);
    const W = plot.width - LEFT - RIGHT;
    const traces = [];
    ps.forEach((name, p) => {
      const y0 = TOP + p * (PANEL + GAP);
      // Per run: the visible rows' min/max per pixel column, then the panel's value range.
      const env = [];
      let lo = Infinity, hi = -Infinity;
      runs.forEach((r, k) => {
        const j = r.names.indexOf(name);
        if (j < 1) return;
        const ts = r.cols[0], vs = r.cols[j];
        const a = Math.max(0, lowerBound(ts, r.rows, view.t0) - 1);
        const b = Math.min(r.rows, lowerBound(ts, r.rows, view.t1) + 1);
        const mn = new Float64Array(W).fill(Infinity), mx = new Float64Array(W).fill(-Infinity);
        const scale = W / (view.t1 - view.t0);
        for (let i = a; i < b; i++) {
          const v = vs[i];
          if (v !== v) continue;
          let x = Math.floor((ts[i] - view.t0) * scale);
          if (x < 0) x = 0; else if (x >= W) x = W - 1;
          if (v < mn[x]) mn[x] = v;
          if (v > mx[x]) mx[x] = v;
        }
        for (let x = 0; x < W; x++) if (mn[x] <= mx[x]) { if (mn[x] < lo) lo = mn[x]; if (mx[x] > hi) hi = mx[x]; }
        env.push({ k, r, mn, mx, rows: b - a });
      });
      if (!(hi >= lo)) { lo = 0; hi = 1; }
      if (hi === lo) { hi += 0.5; lo -= 0.5; }
      const Y = (v) => y0 + PANEL - ((v - lo) / (hi - lo)) * PANEL;
      ctx.fillStyle = "#f6f6f6"; ctx.fillRect(LEFT, y0, W, PANEL);
      ctx.fillStyle = "#333"; ctx.font = "11px sans-serif"; ctx.textAlign = "right";
      ctx.fillText(hi.toPrecision(4), LEFT - 4, y0 + 10);
      ctx.fillText(lo.toPrecision(4), LEFT - 4, y0 + PANEL);
      ctx.textAlign = "left"; ctx.fillText(name, LEFT + 4, y0 + 12);
      for (const e of env) {
        ctx.strokeStyle = COLORS[e.k % COLORS.length]; ctx.lineWidth = 1;
        ctx.beginPath();
        let prev = null, columns = 0;
        for (let x = 0; x < W; x++) {
          if (!(e.mn[x] <= e.mx[x])) continue;
          const px = LEFT + x + 0.5, a = Y(e.mn[x]), b = Y(e.mx[x]);
          // Joined to the previous column, then the column's own extent.
          if (prev === null) ctx.moveTo(px, a); else ctx.lineTo(px, Math.max(Math.min(prev, a), b));
          ctx.lineTo(px, a); ctx.lineTo(px, b);
          prev = (a + b) / 2; columns++;
        }
        ctx.stroke();
        traces.push({ run: e.r.label, column: name, columns, rows: e.rows, min: lo, max: hi, color: COLORS[e.k % COLORS.length] });
      }
    });
    ctx.fillStyle = "#333"; ctx.textAlign = "center";
    const ya = TOP + ps.length * (PANEL + GAP) + 10;
    for (let k = 0; k <= 8; k++) { const t = view.t0 + ((view.t1 - view.t0) * k) / 8; ctx.fillText(t.toPrecision(5), TX(t), ya); }
    if (state.cursor) {
      ctx.strokeStyle = "#000"; ctx.beginPath(); ctx.moveTo(TX(state.cursor.t), TOP); ctx.lineTo(TX(state.cursor.t), ya - 10); ctx.stroke();
    }
    state.traces = traces;
    state.chosen = ps;
    state.drawMs = performance.now() - start;
  }

  // The readout at time t: every run's row at or before t, its values of the chosen variables.
  function setCursor(t) {
    const values = {};
    const lines = [];
    runs.forEach((r) => {
      if (!r.rows) return;
      let i = lowerBound(r.cols[0], r.rows, t);
      if (i >= r.rows || r.cols[0][i] > t) i -= 1;
      if (i < 0) i = 0;
      const row = { row: i, time: r.cols[0][i] };
      const parts = [r.label + " @ " + r.cols[0][i]];
      for (const n of panels()) {
        const j = r.names.indexOf(n);
        if (j < 1) continue;
        row[n] = r.cols[j][i];
        parts.push(n + " = " + r.cols[j][i]);
      }
      values[r.label] = row;
      lines.push(parts.join(" · "));
    });
    state.cursor = { t, values };
    readout.textContent = lines.join("\n");
    draw();
  }
  function zoom(a, b) {
    if (!(b > a)) return;
    view.t0 = a; view.t1 = b; draw();
  }
  plot.addEventListener("wheel", (e) => {
    e.preventDefault();
    const rect = plot.getBoundingClientRect();
    const t = XT((e.clientX - rect.left) * (plot.width / rect.width));
    const f = e.deltaY < 0 ? 0.8 : 1.25;
    zoom(Math.max(tMin, t - (t - view.t0) * f), Math.min(tMax, t + (view.t1 - t) * f));
  }, { passive: false });
  let drag = null;
  plot.addEventListener("mousedown", (e) => { drag = { x: e.clientX, t0: view.t0, t1: view.t1 }; });
  window.addEventListener("mouseup", () => { drag = null; });
  plot.addEventListener("mousemove", (e) => {
    const rect = plot.getBoundingClientRect();
    const sx = plot.width / rect.width;
    if (drag) {
      const dt = ((e.clientX - drag.x) * sx / (plot.width - LEFT - RIGHT)) * (drag.t1 - drag.t0);
      const span = drag.t1 - drag.t0;
      let a = drag.t0 - dt; a = Math.max(tMin, Math.min(tMax - span, a));
      zoom(a, a + span);
    } else {
      setCursor(XT((e.clientX - rect.left) * sx));
    }
  });
  plot.addEventListener("dblclick", () => zoom(tMin, tMax));
  window.viewer = {
    zoom, setCursor,
    choose: (names) => {
      chosen.clear(); for (const n of names) chosen.add(n);
      for (const c of varsBox.querySelectorAll("input")) c.checked = chosen.has(c.dataset.var);
      draw();
    },
  };
  draw();
  state.loadMs = performance.now() - t0;
  state.ready = true;
})();
