#!/usr/bin/env python3
"""Benchmark of the result pages in the headless Chromium of the page tests (tests/python/browser.py):

  1. the experiment page (index.html) of the paper's 25-trial wheeled run: time from navigation until it is
     drawn (load event and the next two animation frames);
  2. one replay page (trial 0, normal task, framework and direct side by side): the same time;
  3. the replay's frame rate while playing at 100× (with --hand, also the 3D hand replay's);
  4. the signal viewer of a CSV of ROWS × COLS values (default 10^6 × 20): time until drawn, the
     drawing alone (window.viewerState.drawMs), and the cursor's time per mouse move;
  5. the sizes of the pages.

Goals (issue 22): pages drawn in under 1 s, the replay at 60 frames per second, the viewer under 2 s;
(issue 31) the 3D hand at 60 frames per second, the viewer's cursor under 16 ms per mouse move.
How to run (after `cargo xtask browser` and the release build):

    target/venv/bin/python tests/bench/bench_pages.py                    # runs the 25-trial experiment if needed
    target/venv/bin/python tests/bench/bench_pages.py --rows 100000
    target/venv/bin/python tests/bench/bench_pages.py --hand results/hand  # a hand run's folder too
"""

import argparse
import pathlib
import subprocess
import sys
import tempfile
import time

import numpy as np
from playwright.sync_api import sync_playwright

HERE = pathlib.Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parents[0] / "python"))

from browser import launch  # noqa: E402
from conftest import MASTER, SSP_DIR, TARGET  # noqa: E402

# Resolves once the page has painted twice after its load event: what a person sees.
DRAWN = "() => new Promise(r => requestAnimationFrame(() => requestAnimationFrame(() => r(performance.now()))))"


def timed_open(page, path: pathlib.Path, ready: str) -> float:
    t0 = time.perf_counter()
    page.goto(path.resolve().as_uri())
    page.wait_for_function(ready, timeout=120_000)
    page.evaluate(DRAWN)
    return time.perf_counter() - t0


def size(path: pathlib.Path) -> str:
    n = path.stat().st_size
    return f"{n / 1e6:.2f} MB" if n >= 1e5 else f"{n / 1e3:.1f} kB"


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--experiment", type=pathlib.Path, default=TARGET / "bench-pages" / "wheeled",
                    help="a wheeled experiment folder (run with the defaults into it when it has no index.html)")
    ap.add_argument("--hand", type=pathlib.Path, default=None,
                    help="a hand experiment folder: its first replay's frame rate at 100x (the 3D hand)")
    ap.add_argument("--rows", type=int, default=1_000_000)
    ap.add_argument("--cols", type=int, default=20)
    ap.add_argument("--play-seconds", type=float, default=3.0)
    ap.add_argument("--shots", type=pathlib.Path, default=TARGET / "pages",
                    help="folder for screenshots of the three pages (the README's are copies in docs/)")
    a = ap.parse_args()

    exp = a.experiment
    if not (exp / "index.html").is_file():
        print(f"running the 25-trial wheeled experiment into {exp} ...", flush=True)
        subprocess.run([str(MASTER), "experiment", "wheeled", "--systems", str(SSP_DIR), "--out", str(exp)],
                       check=True, capture_output=True)
    replay = exp / "replay" / "trial00_normal.html"

    with tempfile.TemporaryDirectory() as tmp:
        csv = pathlib.Path(tmp) / "big.csv"
        t = np.arange(a.rows) * 1e-3
        cols = [t] + [np.sin(t * (k + 1)) + 0.01 * k for k in range(a.cols)]
        header = ",".join(['"time"'] + [f'"v{k + 1}"' for k in range(a.cols)])
        t0 = time.perf_counter()
        np.savetxt(csv, np.column_stack(cols), delimiter=",", header=header, comments="", fmt="%.9g")
        viewer = pathlib.Path(tmp) / "viewer.html"
        subprocess.run([str(MASTER), "report", str(csv), "-o", str(viewer)], check=True)
        written = time.perf_counter() - t0

        with sync_playwright() as p:
            b = launch(p)
            ctx = b.new_context(viewport={"width": 1300, "height": 1000})
            page = ctx.new_page()
            t_index = timed_open(page, exp / "index.html", "document.readyState === 'complete'")
            a.shots.mkdir(parents=True, exist_ok=True)
            page.screenshot(path=str(a.shots / "experiment-25.png"))
            t_replay = timed_open(page, replay, "window.replayState && window.replayState.ready")
            shot = b.new_page(viewport={"width": 1300, "height": 1150})
            shot.goto((exp / "replay" / "trial00_defective.html").resolve().as_uri())
            shot.wait_for_function("window.replayState && window.replayState.ready")
            shot.evaluate("window.replay.seek(300)")
            shot.screenshot(path=str(a.shots / "replay-25.png"))
            shot.close()
            page.select_option("#speed", "100")
            f0 = page.evaluate("window.replayState.frames")
            t0 = time.perf_counter()
            page.click("#play")
            page.wait_for_timeout(a.play_seconds * 1000)
            f1 = page.evaluate("window.replayState.frames")
            elapsed = time.perf_counter() - t0
            fps = (f1 - f0) / elapsed
            playing = page.evaluate("window.replayState.playing")
            page.click("#play")
            hand = None
            if a.hand is not None:
                hand_page = sorted((a.hand / "replay").glob("hand_trial*.html"))[0]
                t_hand = timed_open(page, hand_page, "window.replayState && window.replayState.ready")
                page.select_option("#speed", "100")
                h0 = page.evaluate("window.replayState.frames")
                t0 = time.perf_counter()
                page.click("#play")
                page.wait_for_timeout(a.play_seconds * 1000)
                hand_fps = (page.evaluate("window.replayState.frames") - h0) / (time.perf_counter() - t0)
                page.click("#play")
                page.evaluate("window.replay.seek(337)")
                page.screenshot(path=str(a.shots / "hand-3d.png"))
                hand = (hand_page, t_hand, hand_fps)
            t_viewer = timed_open(page, viewer, "window.viewerState && window.viewerState.ready")
            page.screenshot(path=str(a.shots / "viewer-1e6.png"))
            # A real run for the README: the framework system, 120 s, every output.
            sim = pathlib.Path(tmp) / "wheeled_framework.csv"
            sim_page = pathlib.Path(tmp) / "wheeled_framework.html"
            subprocess.run([str(MASTER), "simulate", str(SSP_DIR / "wheeled_framework.ssp"), "--stop-time", "120",
                            "-q", "-o", str(sim), "--report", str(sim_page)], check=True)
            shot = b.new_page(viewport={"width": 1300, "height": 900})
            shot.goto(sim_page.resolve().as_uri())
            shot.wait_for_function("window.viewerState && window.viewerState.ready")
            shot.evaluate("window.viewer.choose(['plant.x', 'plant.y', 'plant.goals_reached', 'post.p[1]', 'post.state'])")
            shot.evaluate("window.viewer.setCursor(60)")
            shot.screenshot(path=str(a.shots / "viewer-simulate.png"))
            shot.close()
            vs = page.evaluate("({draw: window.viewerState.drawMs, load: window.viewerState.loadMs,"
                               " traces: window.viewerState.traces.length})")
            # Every column chosen: 20 traces of 10^6 rows.
            page.evaluate("document.getElementById('all').click()")
            all_draw = page.evaluate("window.viewerState.drawMs")
            n_traces = page.evaluate("window.viewerState.traces.length")
            # Cursor: 200 mouse moves across the 20 traces, each timed in the page from the event
            # to the end of its handler (the layer's drawing included); the traces stay drawn.
            cursor_ms = page.evaluate("""() => {
                const layer = document.getElementById('cursor'), r = layer.getBoundingClientRect();
                const draws = window.viewerState.draws, ms = [];
                for (let k = 0; k < 200; k++) {
                    const e = new MouseEvent('mousemove', {clientX: r.left + 80 + k * (r.width - 100) / 200,
                                                           clientY: r.top + 50, bubbles: true});
                    const t = performance.now(); layer.dispatchEvent(e); ms.push(performance.now() - t);
                }
                ms.sort((a, b) => a - b);
                return {median: ms[100], max: ms[199], redraws: window.viewerState.draws - draws};
            }""")
            b.close()

        replays = sorted((exp / "replay").glob("*.html"))
        total = sum(p.stat().st_size for p in replays)
        print(f"experiment page ({exp.name}, {len(replays)} replays): drawn in {t_index:.3f} s, {size(exp / 'index.html')}")
        print(f"replay page trial00_normal: drawn in {t_replay:.3f} s, {size(replay)}; "
              f"all {len(replays)} replay pages {total / 1e6:.1f} MB")
        print(f"replay at 100x: {fps:.1f} frames/s over {elapsed:.1f} s (still playing: {playing})")
        if hand is not None:
            pages = sorted((a.hand / "replay").glob("hand_trial*.html"))
            print(f"hand replay (3D) {hand[0].name}: drawn in {hand[1]:.3f} s, {size(hand[0])}; at 100x "
                  f"{hand[2]:.1f} frames/s; all {len(pages)} hand replay pages "
                  f"{sum(p.stat().st_size for p in pages) / 1e6:.1f} MB")
        print(f"viewer {a.rows} x {a.cols}: drawn in {t_viewer:.3f} s after navigation "
              f"(script {vs['load']:.0f} ms, first drawing of {vs['traces']} traces {vs['draw']:.0f} ms, "
              f"all {n_traces} traces {all_draw:.0f} ms); page {size(viewer)} (CSV {size(csv)}, "
              f"CSV + page written in {written:.1f} s)")
        print(f"viewer cursor, {n_traces} traces of {a.rows} rows: {cursor_ms['median']:.2f} ms per mouse move "
              f"(median of 200, max {cursor_ms['max']:.2f} ms; traces redrawn {cursor_ms['redraws']} times)")


if __name__ == "__main__":
    main()
