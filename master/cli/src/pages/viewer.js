// Signal viewer: every column of one or more result CSVs against time. The data is the page's
// own JSON block with each column as base64 little-endian floats. Drawing keeps, per pixel
// column, the minimum and maximum of the rows it covers; the traces are drawn once per view, the
// cursor on a canvas of its own above them. The drawn state is window.viewerState.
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
  const state = { traces: [], cursor: null, drawMs: 0, loadMs: 0, view, chosen: [], vars, draws: 0, axes: null };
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
  // Readable ticks over [lo, hi]: steps of 1, 2 or 5 times a power of ten, about n of them.
  function ticks(lo, hi, n) {
    const raw = (hi - lo) / Math.max(1, n);
    const p = Math.pow(10, Math.floor(Math.log10(raw)));
    const step = [1, 2, 5, 10].map((m) => m * p).find((s) => s >= raw) || 10 * p;
    const out = [];
    for (let v = Math.ceil(lo / step) * step; v <= hi + step * 1e-9; v += step) out.push(Math.abs(v) < step * 1e-9 ? 0 : v);
    return { step, values: out };
  }
  // A tick's label: as many decimals as the step needs.
  function tickLabel(v, step) {
    const d = Math.max(0, -Math.floor(Math.log10(step) + 1e-9));
    return Math.abs(v) >= 1e6 || (Math.abs(v) > 0 && Math.abs(v) < 1e-4) ? v.toPrecision(3) : v.toFixed(Math.min(d, 12));
  }
  const LEFT = 70, RIGHT = 12, PANEL = 120, GAP = 14, TOP = 6;
  // The cursor and the drag selection are drawn on their own canvas over the plot, so a mouse
  // move redraws only them.
  const layer = document.getElementById("cursor");
  const lctx = layer.getContext("2d");
  let panelBoxes = [];
  const panels = () => vars.filter((v) => chosen.has(v));
  const TX = (t) => LEFT + ((t - view.t0) / (view.t1 - view.t0)) * (plot.width - LEFT - RIGHT);
  const XT = (x) => view.t0 + ((x - LEFT) / (plot.width - LEFT - RIGHT)) * (view.t1 - view.t0);

  function draw() {
    const start = performance.now();
    state.draws++;
    const ps = panels();
    plot.width = Math.max(600, plot.parentElement.clientWidth - 10);
    plot.height = Math.max(200, TOP + ps.length * (PANEL + GAP) + 30);
    layer.width = plot.width; layer.height = plot.height;
    const axes = { time: null, panels: [] };
    panelBoxes = [];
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
      // The value axis: ticks, their labels and grid lines.
      const vt = ticks(lo, hi, 4);
      ctx.font = "11px sans-serif"; ctx.textAlign = "right"; ctx.strokeStyle = "#ddd"; ctx.lineWidth = 1;
      ctx.beginPath();
      for (const v of vt.values) { const y = Math.round(Y(v)) + 0.5; ctx.moveTo(LEFT - 3, y); ctx.lineTo(LEFT + W, y); }
      ctx.stroke();
      ctx.fillStyle = "#333";
      for (const v of vt.values) ctx.fillText(tickLabel(v, vt.step), LEFT - 5, Y(v) + 4);
      axes.panels.push({ name, ticks: vt.values, labels: vt.values.map((v) => tickLabel(v, vt.step)) });
      panelBoxes.push({ name, y0, Y });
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
    // The time axis: ticks under the last panel, grid lines through every panel.
    const bottom = TOP + ps.length * (PANEL + GAP) - GAP;
    const tt = ticks(view.t0, view.t1, Math.max(2, Math.floor(W / 90)));
    ctx.strokeStyle = "rgba(0,0,0,0.08)"; ctx.beginPath();
    for (const t of tt.values) { const x = Math.round(TX(t)) + 0.5; ctx.moveTo(x, TOP); ctx.lineTo(x, bottom + 4); }
    ctx.stroke();
    ctx.fillStyle = "#333"; ctx.textAlign = "center";
    for (const t of tt.values) ctx.fillText(tickLabel(t, tt.step), TX(t), bottom + 16);
    ctx.fillText("time", LEFT + W / 2, bottom + 28);
    axes.time = { ticks: tt.values, labels: tt.values.map((t) => tickLabel(t, tt.step)) };
    state.axes = axes;
    state.traces = traces;
    state.chosen = ps;
    state.drawMs = performance.now() - start;
    drawCursor();
  }

  // The layer: the cursor line, each run's value under it as a dot and its number, the drag
  // selection.
  function drawCursor() {
    lctx.clearRect(0, 0, layer.width, layer.height);
    const bottom = TOP + panelBoxes.length * (PANEL + GAP) - GAP;
    if (selection) {
      const a = TX(Math.min(selection.a, selection.b)), b = TX(Math.max(selection.a, selection.b));
      lctx.fillStyle = "rgba(21,101,192,0.15)"; lctx.fillRect(a, TOP, b - a, bottom - TOP);
    }
    const c = state.cursor;
    if (!c || c.t < view.t0 || c.t > view.t1) return;
    const x = Math.round(TX(c.t)) + 0.5;
    lctx.strokeStyle = "#000"; lctx.lineWidth = 1;
    lctx.beginPath(); lctx.moveTo(x, TOP); lctx.lineTo(x, bottom); lctx.stroke();
    lctx.font = "11px sans-serif"; lctx.textAlign = "left";
    for (const p of panelBoxes) {
      runs.forEach((r, k) => {
        const v = c.values[r.label] && c.values[r.label][p.name];
        if (v === undefined || v !== v) return;
        const y = p.Y(v), color = COLORS[k % COLORS.length];
        lctx.fillStyle = color;
        lctx.beginPath(); lctx.arc(x, y, 3, 0, 2 * Math.PI); lctx.fill();
        lctx.fillText(String(+v.toPrecision(6)), x + 5, p.y0 + 24 + 12 * k);
      });
    }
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
    drawCursor();
  }
  function zoom(a, b) {
    if (!(b > a)) return;
    view.t0 = a; view.t1 = b; draw();
  }
  layer.addEventListener("wheel", (e) => {
    e.preventDefault();
    const rect = layer.getBoundingClientRect();
    const t = XT((e.clientX - rect.left) * (layer.width / rect.width));
    const f = e.deltaY < 0 ? 0.8 : 1.25;
    zoom(Math.max(tMin, t - (t - view.t0) * f), Math.min(tMax, t + (view.t1 - t) * f));
  }, { passive: false });
  // Drag: select a time range and zoom into it on release; shift-drag: pan.
  let drag = null, selection = null;
  const eventTime = (e) => {
    const rect = layer.getBoundingClientRect();
    return XT((e.clientX - rect.left) * (layer.width / rect.width));
  };
  layer.addEventListener("mousedown", (e) => {
    drag = { x: e.clientX, t: eventTime(e), t0: view.t0, t1: view.t1, pan: e.shiftKey };
    if (!drag.pan) selection = { a: drag.t, b: drag.t };
  });
  window.addEventListener("mouseup", () => {
    if (selection && Math.abs(TX(selection.b) - TX(selection.a)) > 3) {
      const a = Math.max(tMin, Math.min(selection.a, selection.b)), b = Math.min(tMax, Math.max(selection.a, selection.b));
      selection = null; zoom(a, b);
    } else if (selection) { selection = null; drawCursor(); }
    drag = null;
  });
  layer.addEventListener("mousemove", (e) => {
    if (drag && drag.pan) {
      const rect = layer.getBoundingClientRect();
      const dt = ((e.clientX - drag.x) * (layer.width / rect.width) / (plot.width - LEFT - RIGHT)) * (drag.t1 - drag.t0);
      const span = drag.t1 - drag.t0;
      let a = drag.t0 - dt; a = Math.max(tMin, Math.min(tMax - span, a));
      zoom(a, a + span);
      return;
    }
    if (selection) selection.b = eventTime(e);
    setCursor(eventTime(e));
  });
  layer.addEventListener("dblclick", () => zoom(tMin, tMax));
  window.viewer = {
    zoom, setCursor, reset: () => zoom(tMin, tMax),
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
