// What both replays share: the row shown at a time, the legend, and the player (time slider,
// play/pause, speeds) that sets state.t and calls the page's draw(). Included before each
// replay's own script.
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

  return { rowAt, legend, player };
})();
