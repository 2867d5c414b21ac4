// What both replays share: the row shown at a time, the legend, the time lines and the player
// (time slider, play/pause, speeds) that sets state.t and calls the page's draw(). Included
// before each replay's own script.
"use strict";
window.GosReplay = (function () {
  // The row drawn at time t: the last sample at or before t (a trace's rows hold the state
  // after each recorded step).
  function rowAt(ts, t) {
    let lo = 0, hi = ts.length - 1;
    if (t <= ts[0]) return 0;
    if (t >= ts[hi]) return hi;
    while (lo < hi) {
      const mid = (lo + hi + 1) >> 1;
      if (ts[mid] <= t + 1e-9) lo = mid; else hi = mid - 1;
    }
    return lo;
  }

  // The legend under the arenas: [colour, label] pairs.
  function legend(entries) {
    const box = document.getElementById("legend");
    for (const [c, what] of entries) {
      const s = document.createElement("span");
      const i = document.createElement("i");
      i.style.background = c;
      s.appendChild(i); s.appendChild(document.createTextNode(what));
      box.appendChild(s);
    }
  }

  // The player over [0, state.tEnd]: draw() shows state.t. Exposes window.replay for the tests
  // and returns seek.
  function player(state, draw) {
    const slider = document.getElementById("slider");
    const playBtn = document.getElementById("play");
    const speedSel = document.getElementById("speed");
    const tEnd = state.tEnd;
    slider.max = String(tEnd);
    function seek(t) {
      state.t = Math.min(Math.max(0, t), tEnd);
      slider.value = String(state.t);
      draw();
    }
    slider.addEventListener("input", () => seek(parseFloat(slider.value)));
    speedSel.addEventListener("change", () => { state.speed = parseFloat(speedSel.value); });
    let last = null;
    function tick(now) {
      if (!state.playing) { last = null; return; }
      if (last !== null) {
        state.t = Math.min(tEnd, state.t + ((now - last) / 1000) * state.speed);
        slider.value = String(state.t);
        draw();
        if (state.t >= tEnd) { setPlaying(false); return; }
      }
      last = now;
      requestAnimationFrame(tick);
    }
    function setPlaying(on) {
      state.playing = on;
      playBtn.textContent = on ? "pause" : "play";
      if (on) { if (state.t >= tEnd) state.t = 0; requestAnimationFrame(tick); }
    }
    playBtn.addEventListener("click", () => setPlaying(!state.playing));
    window.replay = { seek, play: () => setPlaying(true), pause: () => setPlaying(false),
      setSpeed: (s) => { state.speed = s; speedSel.value = String(s); } };
    seek(0);
    state.ready = true;
    return seek;
  }

  // The time lines under the arenas on one time axis [0, tEnd]: a band per entry of bands
  // ({run, label, keys, min, max, step, range, color(m), marks(ctx, TX, y0, h)}; null values
  // break a curve), drawn once into an offscreen canvas. cursor(t) copies it and adds the
  // cursor; timeAt(event) is the time under a click.
  function timeline(canvas, width, bands, tEnd) {
    const BAND_H = 62, LEFT = 150, RIGHT = 10, TOP = 8;
    canvas.width = width;
    canvas.height = TOP + bands.length * BAND_H + 24;
    const still = document.createElement("canvas");
    still.width = canvas.width; still.height = canvas.height;
    const TX = (t) => LEFT + (t / tEnd) * (canvas.width - LEFT - RIGHT);
    const sctx = still.getContext("2d");
    sctx.fillStyle = "#fff"; sctx.fillRect(0, 0, still.width, still.height);
    sctx.font = "11px sans-serif";
    bands.forEach((b, j) => {
      const ctx = sctx;
      const y0 = TOP + j * BAND_H, h = BAND_H - 10;
      const Y = (v) => y0 + h - ((v - b.min) / (b.max - b.min)) * h;
      ctx.fillStyle = "#f4f4f4"; ctx.fillRect(LEFT, y0, still.width - LEFT - RIGHT, h);
      ctx.fillStyle = "#333"; ctx.textAlign = "right";
      ctx.fillText(b.label, LEFT - 6, y0 + h / 2 + 4);
      if (b.range) {
        ctx.fillText(b.max.toFixed(2), LEFT - 6, y0 + 9);
        ctx.fillText(b.min.toFixed(2), LEFT - 6, y0 + h);
      }
      const r = b.run;
      b.marks(ctx, TX, y0, h);
      b.keys.forEach((k, m) => {
        const col = r.cols[k];
        ctx.strokeStyle = b.color(m); ctx.lineWidth = 1;
        ctx.beginPath();
        let started = false;
        for (let i = 0; i < col.length; i++) {
          if (col[i] === null) { started = false; continue; }
          const x = TX(r.t[i]), y = Y(col[i]);
          if (!started) { ctx.moveTo(x, y); started = true; }
          else { if (b.step) ctx.lineTo(x, Y(col[i - 1])); ctx.lineTo(x, y); }
        }
        ctx.stroke();
      });
    });
    sctx.fillStyle = "#333"; sctx.textAlign = "center";
    const yAxis = TOP + bands.length * BAND_H + 12;
    for (let k = 0; k <= 10; k++) {
      const t = (tEnd * k) / 10;
      sctx.fillText(t.toFixed(0) + " s", TX(t), yAxis);
    }
    function cursor(t) {
      const ctx = canvas.getContext("2d");
      ctx.drawImage(still, 0, 0);
      ctx.strokeStyle = "#000"; ctx.lineWidth = 1.5;
      ctx.beginPath(); ctx.moveTo(TX(t), TOP); ctx.lineTo(TX(t), TOP + bands.length * BAND_H); ctx.stroke();
    }
    function timeAt(e) {
      const rect = canvas.getBoundingClientRect();
      const x = (e.clientX - rect.left) * (canvas.width / rect.width);
      return ((x - LEFT) / (canvas.width - LEFT - RIGHT)) * tEnd;
    }
    return { cursor, timeAt };
  }

  return { rowAt, legend, player, timeline };
})();
