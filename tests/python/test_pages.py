"""The result pages in a real browser: the experiment page, the wheeled replay and the signal viewer
open from file:// with no console error, no failed request and no request leaving the machine, and
show what the run's files hold.

The browser is the Chromium of the pinned npm package @sparticuz/chromium (tests/browser/), which
`cargo xtask browser` (and `cargo xtask test`) installs into target/browser and unpacks; Playwright
drives it through executable_path. Screenshots go to target/pages/ (copies in docs/ are made by
hand from there).
"""

import csv
import json
import math
import pathlib
import subprocess

import pytest
from playwright.sync_api import sync_playwright

from browser import launch
from conftest import MASTER, SSP_DIR, TARGET, FMU_DIR

SHOTS = TARGET / "pages"
# A short protocol: long enough for the framework to reach goals, short enough for CI.
SHORT = ["--adapt", "5", "--learn", "60", "--task", "120", "--setups", "framework,direct"]
BOXES = ["--set", "plant.obstacle_size=1", "--set", "plant.obstacle_offset=1"]


@pytest.fixture(scope="module")
def browser():
    with sync_playwright() as p:
        b = launch(p)
        yield b
        b.close()


class Watched:
    """A page whose console errors, failed requests and requests other than file:// are kept."""

    def __init__(self, browser):
        self.context = browser.new_context(viewport={"width": 1300, "height": 1000})
        self.errors, self.failed, self.outside = [], [], []
        self.context.route("**/*", self._route)
        self.page = self.context.new_page()
        self.page.on("console", lambda m: m.type == "error" and self.errors.append(m.text))
        self.page.on("pageerror", lambda e: self.errors.append(str(e)))
        self.page.on("requestfailed", lambda r: self.failed.append(r.url))

    def _route(self, route):
        url = route.request.url
        if url.startswith("file://") or url.startswith("data:"):
            route.continue_()
        else:
            self.outside.append(url)
            route.abort()

    def open(self, path: pathlib.Path, ready: str):
        self.page.goto(path.resolve().as_uri())
        self.page.wait_for_function(ready)
        return self.page

    def check_clean(self):
        assert self.errors == [], self.errors
        assert self.failed == [], self.failed
        assert self.outside == [], self.outside

    def shot(self, name: str):
        SHOTS.mkdir(parents=True, exist_ok=True)
        self.page.screenshot(path=str(SHOTS / name), full_page=True)

    def close(self):
        self.context.close()


@pytest.fixture
def watched(browser):
    w = Watched(browser)
    yield w
    w.close()


def run_master(*args):
    p = subprocess.run([str(MASTER), *args], capture_output=True, text=True, timeout=600)
    assert p.returncode == 0, p.stderr
    return p


@pytest.fixture(scope="module")
def wheeled(tmp_path_factory):
    out = tmp_path_factory.mktemp("pages") / "wheeled"
    run_master("experiment", "wheeled", "--trials", "2", *SHORT, *BOXES,
               "--systems", str(SSP_DIR), "--out", str(out))
    return out


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], rows[1:]


def test_experiment_page_shows_the_summary_the_trials_and_links_to_replays(watched, wheeled):
    page = watched.open(wheeled / "index.html", "document.readyState === 'complete'")
    summary = json.loads((wheeled / "summary.json").read_text())
    cells = page.eval_on_selector_all(
        "#summary td.stat",
        "tds => tds.map(td => [td.parentElement.dataset.setup, td.dataset.col,"
        " td.dataset.mean, td.dataset.std, td.dataset.sem, td.textContent])")
    assert len(cells) == 2 * 3
    for setup, col, mean, std, sem, text in cells:
        s = summary["results"][setup][col]
        assert float(mean) == s["mean"] and float(std) == s["std"] and float(sem) == s["sem"]
        assert text == f"{s['mean']:.2f} ± {s['std']:.2f} ({s['sem']:.2f})"
    header, rows = read_csv(wheeled / "goals.csv")
    shown_header = page.eval_on_selector_all("#trials thead th", "ths => ths.map(t => t.textContent)")
    shown = page.eval_on_selector_all(
        "#trials tbody tr", "trs => trs.map(tr => [...tr.cells].map(c => c.textContent))")
    assert shown_header == header and shown == rows
    # The settings name the --sets; every figure is shown; every replay link leads to a page.
    settings = page.eval_on_selector_all("#settings tr", "trs => trs.map(tr => tr.textContent)")
    assert any("plant.obstacle_size=1 plant.obstacle_offset=1" in s for s in settings), settings
    imgs = page.eval_on_selector_all("img", "is => is.map(i => [i.getAttribute('src'), i.naturalWidth])")
    assert sorted(s for s, _ in imgs) == sorted(p.name for p in wheeled.glob("*.png"))
    assert all(w > 0 for _, w in imgs)
    links = page.eval_on_selector_all("a.replay", "as => as.map(a => a.getAttribute('href'))")
    assert len(links) == len(rows) * 3
    assert all((wheeled / h).is_file() for h in links)
    watched.shot("experiment.png")
    watched.check_clean()


def csv_columns(path):
    header, rows = read_csv(path)
    return {h: [float(r[j]) for r in rows] for j, h in enumerate(header)}


def row_at(ts, t):
    """The last row at or before t, as the replay draws it."""
    i = 0
    for k, x in enumerate(ts):
        if x <= t + 1e-9:
            i = k
    return i


def test_replay_draws_the_robot_where_the_csv_puts_it_and_the_boxes_of_the_settings(watched, wheeled):
    page = watched.open(wheeled / "replay" / "trial00_obstacle.html", "window.replayState && window.replayState.ready")
    runs = page.evaluate("window.replayState.runs.map(r => r.setup)")
    assert sorted(runs) == ["direct", "framework"]
    data = {s: csv_columns(wheeled / "trials" / f"{s}_trial00_obstacle.csv") for s in runs}
    for t in [0.0, 12.5, 33.3, 61.0, 119.9, 120.0]:
        # Through the slider, as a person moves it.
        page.eval_on_selector("#slider", "(s, t) => { s.value = String(t); s.dispatchEvent(new Event('input')); }", t)
        state = page.evaluate("window.replayState")
        assert abs(state["t"] - t) < 1e-9
        for r in state["runs"]:
            d = data[r["setup"]]
            i = row_at(d["time"], t)
            assert r["row"] == i and r["time"] == pytest.approx(d["time"][i], abs=5e-4)
            assert r["x"] == pytest.approx(d["x"][i], abs=1e-4)
            assert r["y"] == pytest.approx(d["y"][i], abs=1e-4)
            assert r["heading"] == pytest.approx(d["heading"][i], abs=1e-4)
            assert r["goals"] == d["goals"][i]
    # The boxes as --set gave them: side 1, shifted 1 from the goal square's side midpoints.
    record = json.loads((wheeled / "trials" / "framework_trial00.json").read_text())
    half = record["arena"]["goal_square"] / 2
    assert record["arena"]["obstacle_size"] == 1 and record["arena"]["obstacle_offset"] == 1
    boxes = page.evaluate("window.replayState.runs[0].boxes")
    assert len(boxes) == 4
    for b in boxes:
        assert b["size_x"] == 1 and b["size_y"] == 1
        assert sorted([abs(b["x"]), abs(b["y"])]) == pytest.approx([0, half - 1])
    watched.shot("replay.png")
    watched.check_clean()


def test_replay_plays_and_ends_at_the_trials_goal_count(watched, wheeled):
    page = watched.open(wheeled / "replay" / "trial00_normal.html", "window.replayState && window.replayState.ready")
    page.select_option("#speed", "100")
    page.click("#play")
    page.wait_for_function("window.replayState.t > 1")
    page.wait_for_function("!window.replayState.playing", timeout=10_000)
    state = page.evaluate("window.replayState")
    assert state["t"] == state["tEnd"] == 120
    _, rows = read_csv(wheeled / "goals.csv")
    expected = {r[0]: float(r[4]) for r in rows if r[1] == "0"}  # setup → goals of the normal task
    assert {r["setup"]: r["goals"] for r in state["runs"]} == expected
    assert state["goalCount"] == state["runs"][0]["goals"]
    watched.check_clean()


def test_merged_parts_have_the_one_process_pages(wheeled, tmp_path):
    parts = []
    for r in ["1..2", "0..1"]:
        p = tmp_path / f"part{r}"
        run_master("experiment", "wheeled", "--trial-range", r, *SHORT, *BOXES,
                   "--systems", str(SSP_DIR), "--out", str(p))
        parts.append(str(p))
    merged = tmp_path / "merged"
    run_master("experiment", "merge", *parts, "--out", str(merged))
    pages = sorted(p.relative_to(wheeled) for p in wheeled.rglob("*.html"))
    assert pages == sorted(p.relative_to(merged) for p in merged.rglob("*.html"))
    for p in pages:
        assert (wheeled / p).read_bytes() == (merged / p).read_bytes(), p


def test_sweep_page_links_every_point(watched, tmp_path):
    out = tmp_path / "sweep"
    run_master("sweep", "wheeled", "--vary", "plant.obstacle_size=1,2", "--trials", "1",
               "--adapt", "2", "--learn", "2", "--task", "5", "--setups", "framework",
               "--systems", str(SSP_DIR), "--out", str(out))
    page = watched.open(out / "index.html", "document.readyState === 'complete'")
    _, rows = read_csv(out / "sweep.csv")
    shown = page.eval_on_selector_all("#sweep tbody tr", "trs => trs.map(tr => [...tr.cells].slice(1).map(c => c.textContent))")
    assert shown == rows
    links = page.eval_on_selector_all("#sweep a", "as => as.map(a => a.getAttribute('href'))")
    assert sorted(set(links)) == ["point00/index.html", "point01/index.html"]
    assert all((out / h).is_file() for h in links)
    watched.check_clean()


def write_signals(path, n, phase):
    with open(path, "w") as f:
        f.write('"time","a","b","c"\n')
        for i in range(n):
            t = i * 0.01
            f.write(f"{t!r},{math.sin(t + phase)!r},{math.cos(3 * t)!r},{i % 7}\n")


def test_viewer_draws_one_trace_per_chosen_column_and_reads_the_csv_under_the_cursor(watched, tmp_path):
    a, b = tmp_path / "a.csv", tmp_path / "b.csv"
    write_signals(a, 5000, 0.0)
    write_signals(b, 3000, 1.0)
    out = tmp_path / "view.html"
    run_master("report", str(a), str(b), "-o", str(out))
    page = watched.open(out, "window.viewerState && window.viewerState.ready")
    # Every column chosen at first: one trace per run and column.
    assert len(page.evaluate("window.viewerState.traces")) == 2 * 3
    page.evaluate("window.viewer.choose(['a', 'c'])")
    traces = page.evaluate("window.viewerState.traces")
    assert sorted((t["run"], t["column"]) for t in traces) == [
        ("a.csv", "a"), ("a.csv", "c"), ("b.csv", "a"), ("b.csv", "c")]
    # The checkbox does the same as the script.
    page.uncheck("input[data-var='c']")
    assert [t["column"] for t in page.evaluate("window.viewerState.traces")] == ["a", "a"]
    page.check("input[data-var='c']")
    ca, cb = csv_columns(a), csv_columns(b)
    for t in [0.0, 3.333, 17.505, 29.995, 45.0]:
        page.evaluate(f"window.viewer.setCursor({t})")
        values = page.evaluate("window.viewerState.cursor.values")
        for label, cols in [("a.csv", ca), ("b.csv", cb)]:
            i = row_at(cols["time"], t)
            v = values[label]
            assert v["row"] == i and v["time"] == cols["time"][i]
            assert v["a"] == cols["a"][i] and v["c"] == cols["c"][i]
    # Zoom: the traces cover only the rows in view.
    page.evaluate("window.viewer.zoom(10, 11)")
    rows = {t["run"]: t["rows"] for t in page.evaluate("window.viewerState.traces")}
    assert 100 <= rows["a.csv"] <= 103
    page.mouse.move(600, 150)
    assert "a.csv @" in page.inner_text("#readout")
    page.evaluate("window.viewer.zoom(0, 50)")
    watched.shot("viewer.png")
    watched.check_clean()


def test_simulate_writes_the_viewer_of_its_result(watched, tmp_path):
    out, page_path = tmp_path / "r.csv", tmp_path / "r.html"
    run_master("simulate", str(FMU_DIR / "WheeledRobot.fmu"), "--stop-time", "2", "-o", str(out),
               "--report", str(page_path))
    page = watched.open(page_path, "window.viewerState && window.viewerState.ready")
    header, rows = read_csv(out)
    assert page.evaluate("window.viewerState.vars") == header[1:]
    assert len(page.evaluate("window.viewerState.traces")) == min(8, len(header) - 1)
    watched.check_clean()


@pytest.fixture(scope="module")
def hand(tmp_path_factory):
    # The paper's settling (300 s): the direct hand then loses objects, so there are losses to see.
    out = tmp_path_factory.mktemp("pages") / "hand"
    run_master("experiment", "hand", "--trials", "1", "--objects", "10", "--window", "3",
               "--systems", str(SSP_DIR), "--out", str(out))
    return out


def test_hand_experiment_page_shows_the_summary_and_the_placements(watched, hand):
    out = hand
    page = watched.open(out / "index.html", "document.readyState === 'complete'")
    summary = json.loads((out / "summary.json").read_text())
    cells = page.eval_on_selector_all(
        "#summary td.stat", "tds => tds.map(td => [td.parentElement.dataset.setup, td.dataset.col, td.dataset.mean])")
    assert sorted((s, c, float(m)) for s, c, m in cells) == sorted(
        (s, "placed", summary["results"][s]["placed"]["mean"]) for s in ("framework", "direct"))
    header, rows = read_csv(out / "placements.csv")
    shown = page.eval_on_selector_all(
        "#trials tbody tr", "trs => trs.map(tr => [...tr.cells].map(c => c.textContent))")
    assert shown == rows
    assert page.eval_on_selector_all("img", "is => is.map(i => i.naturalWidth > 0)") == [True]
    links = page.eval_on_selector_all("a.replay", "as => as.map(a => a.getAttribute('href'))")
    assert links == ["replay/hand_trial00.html"] * 2
    # The transparency run opens in the signal viewer, with the CSV's values under the cursor.
    links = page.eval_on_selector_all("#transparency a", "as => as.map(a => a.getAttribute('href'))")
    assert links == ["replay/transparency_trial00.html"]
    page = watched.open(out / links[0], "window.viewerState && window.viewerState.ready")
    cols = csv_columns(out / "transparency_trial00.csv")
    name = list(cols)[1]
    page.evaluate(f"window.viewer.setCursor({cols['time'][7]})")
    assert page.evaluate("window.viewerState.cursor.values")["transparency_trial00.csv"][name] == cols[name][7]
    watched.check_clean()


def losses(cols):
    """The rows where the plant counted a loss (objects_lost: the ball fell below the palm)."""
    t, lost = cols["time"], cols["objects_lost"]
    return [(i, t[i]) for i in range(1, len(t)) if lost[i] > lost[i - 1]]


def test_hand_replay_drops_the_object_exactly_at_the_recorded_losses(watched, hand):
    page = watched.open(hand / "replay" / "hand_trial00.html", "window.replayState && window.replayState.ready")
    events = {e["setup"]: e["events"] for e in page.evaluate("window.replayState.events")}
    assert sorted(events) == ["direct", "framework"]
    n_lost = 0
    for setup in events:
        cols = csv_columns(hand / "trials" / f"placement_{setup}_trial00.csv")
        lost = losses(cols)
        assert [e["t"] for e in events[setup] if e["kind"] == "lost"] == pytest.approx([t for _, t in lost], abs=5e-4)
        drops = [e for e in events[setup] if e["kind"] == "drop"]
        assert len(drops) == cols["objects_dropped"][-1]
        placed = [e for e in events[setup] if e["kind"] == "placed"]
        assert len(placed) == cols["objects_placed"][-1]
        k = [r["setup"] for r in page.evaluate("window.replayState.runs")].index(setup)
        for i, t in lost:
            # Drawn at its recorded centre on the row before, gone at the loss's own time.
            page.evaluate(f"window.replay.seek({cols['time'][i - 1]})")
            ball = page.evaluate(f"window.replayState.runs[{k}].ball")
            assert ball["x"] == pytest.approx(cols["object_x"][i - 1], abs=5e-4)
            assert ball["z"] == pytest.approx(cols["object_z"][i - 1], abs=5e-4)
            page.evaluate(f"window.replay.seek({t})")
            r = page.evaluate(f"window.replayState.runs[{k}]")
            assert r["objectDrawn"] is False and r["time"] == pytest.approx(t, abs=5e-4)
        n_lost += len(lost)
    assert n_lost > 0, "no loss to check: the direct hand placed every object"
    page.evaluate("window.replay.seek(330)")
    watched.shot("hand.png")
    watched.check_clean()


def rgba_at(page, selector, k, x, y):
    """The colour of pixel (x, y) of the k-th canvas matching selector."""
    return page.evaluate(
        "([s, k, x, y]) => Array.from(document.querySelectorAll(s)[k].getContext('2d')"
        ".getImageData(Math.round(x), Math.round(y), 1, 1).data)", [selector, k, x, y])


def hex_rgb(h):
    return [int(h[i:i + 2], 16) for i in (1, 3, 5)]


def frames_per_second(page, seconds=1.0):
    """Frames the replay drew per second of wall time while playing at 100x."""
    page.evaluate("window.replay.seek(0); window.replay.setSpeed(100)")
    page.click("#play")
    f0, w0 = page.evaluate("[window.replayState.frames, performance.now()]")
    page.wait_for_timeout(seconds * 1000)
    f1, w1 = page.evaluate("[window.replayState.frames, performance.now()]")
    page.evaluate("window.replay.pause()")
    return (f1 - f0) / ((w1 - w0) / 1000)


def test_wheeled_replay_draws_the_wheels_at_the_recorded_pose_and_marks_the_defective_one(watched, wheeled):
    """The robot from the plant's exported geometry (the record's arena: body, wheel_radius,
    wheel_offsets) at the trace's pose (x, y and the orientation quaternion): each wheel's centre
    in the world and in the zoomed view's pixels, drawn there, the defective wheel ringed."""
    page = watched.open(wheeled / "replay" / "trial00_defective.html", "window.replayState && window.replayState.ready")
    record = json.loads((wheeled / "trials" / "framework_trial00.json").read_text())
    arena, defect = record["arena"], record["defect_wheel"]
    setups = page.evaluate("window.replayState.runs.map(r => r.setup)")
    rw = arena["wheel_radius"]
    assert arena["body"][0] > 0 and len(arena["wheel_offsets"]) == 4 and rw > 0
    for t in [0.0, 17.3, 64.0, 119.5]:
        page.evaluate(f"window.replay.seek({t})")
        for k, setup in enumerate(setups):
            d = csv_columns(wheeled / "trials" / f"{setup}_trial00_defective.csv")
            i = row_at(d["time"], t)
            w, qx, qy, qz = (d[f"orientation[{j}]"][i] for j in range(1, 5))
            yaw = math.atan2(2 * (w * qz + qx * qy), 1 - 2 * (qy * qy + qz * qz))
            # The quaternion and the heading output agree (to the rounding of the trace).
            assert math.degrees(yaw) == pytest.approx(d["heading"][i], abs=0.05)
            r = page.evaluate(f"window.replayState.runs[{k}]")
            z = r["zoom"]
            for j, (f, l, _) in enumerate(arena["wheel_offsets"]):
                wx = d["x"][i] + f * math.cos(yaw) - l * math.sin(yaw)
                wy = d["y"][i] + f * math.sin(yaw) + l * math.cos(yaw)
                drawn = r["wheels"][j]
                assert (drawn["x"], drawn["y"]) == (pytest.approx(wx, abs=1e-3), pytest.approx(wy, abs=1e-3))
                assert drawn["angle"] == pytest.approx(math.radians(d[f"wheel_angle[{j + 1}]"][i]), abs=1e-4)
                assert drawn["defective"] == (j + 1 == defect)
                # In the zoomed view (centred on the robot): the wheel's colour beside its centre
                # (across the heading, where the rim point never is), the ring on its rim.
                px = z["cx"] + (wx - d["x"][i]) * z["scale"]
                py = z["cy"] - (wy - d["y"][i]) * z["scale"]
                assert (z["wheels"][j]["px"], z["wheels"][j]["py"]) == (pytest.approx(px, abs=0.05), pytest.approx(py, abs=0.05))
                side = 0.6 * rw * z["scale"]
                sx, sy = px - side * math.sin(yaw), py - side * math.cos(yaw)
                assert rgba_at(page, "canvas.zoom", k, sx, sy)[:3] == hex_rgb("#212121"), (setup, t, j)
                rim = rw * z["scale"]
                ring = rgba_at(page, "canvas.zoom", k, px + rim * math.sin(yaw), py + rim * math.cos(yaw))[:3]
                assert (ring == hex_rgb("#ff1744")) == (j + 1 == defect), (setup, t, j, ring)
    # Playing moves the picture; the frame rate at 100x (the benchmark's figure).
    before = page.evaluate("document.querySelectorAll('canvas.zoom')[0].toDataURL()")
    fps = frames_per_second(page)
    print(f"\nwheeled replay ({len(setups)} setups): {fps:.1f} frames per second at 100x")
    assert fps >= 20
    assert page.evaluate("window.replayState.t") > 5
    assert page.evaluate("document.querySelectorAll('canvas.zoom')[0].toDataURL()") != before
    watched.check_clean()


def quat_rotate(q, v):
    w, x, y, z = q
    t = [2 * (y * v[2] - z * v[1]), 2 * (z * v[0] - x * v[2]), 2 * (x * v[1] - y * v[0])]
    return [v[0] + w * t[0] + (y * t[2] - z * t[1]),
            v[1] + w * t[1] + (z * t[0] - x * t[2]),
            v[2] + w * t[2] + (x * t[1] - y * t[0])]


def project(cam, p):
    """The page's camera, written again: yaw about y, pitch about x, perspective."""
    v = [p[k] - cam["target"][k] for k in range(3)]
    cy, sy, cp, sp = math.cos(cam["yaw"]), math.sin(cam["yaw"]), math.cos(cam["pitch"]), math.sin(cam["pitch"])
    x1, z1, y1 = cy * v[0] + sy * v[2], -sy * v[0] + cy * v[2], v[1]
    y2, z2 = cp * y1 - sp * z1, sp * y1 + cp * z1
    d = cam["dist"] - z2
    return cam["cx"] + cam["focal"] * x1 / d, cam["cy"] - cam["focal"] * y2 / d


HAND_COLORS = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#8c564b"]


def test_hand_replay_draws_the_segments_at_their_recorded_poses_in_3d(watched, hand):
    """The 15 capsules from the plant's geometry (the placement record's `geometry`) at the
    pose CSV's poses (segment_x/y/z, segment_qw/qx/qy/qz): each segment's ends against the CSV, its
    middle drawn in its digit's colour where the camera puts it; drag turns the view, the wheel
    zooms, playing moves the fingers."""
    page = watched.open(hand / "replay" / "hand_trial00.html", "window.replayState && window.replayState.ready")
    setups = page.evaluate("window.replayState.runs.map(r => r.setup)")
    for k, setup in enumerate(setups):
        geo = json.loads((hand / "trials" / f"placement_{setup}_trial00.json").read_text())["geometry"]
        trace = csv_columns(hand / "trials" / f"placement_{setup}_trial00.csv")
        cols = csv_columns(hand / "trials" / f"placement_{setup}_trial00_poses.csv")
        assert len(cols["time"]) > 100
        # Every pose row is a row of the trace (every 2nd one): at[i] is its row there.
        row_of = {t: j for j, t in enumerate(trace["time"])}
        at = [row_of[t] for t in cols["time"]]
        # Straight at the start; a row with the fingers curled (the largest mean angle).
        curled = max(range(len(at)), key=lambda i: sum(trace[f"angle[{j}]"][at[i]] for j in range(1, 16)))
        for i in [0, curled]:
            page.evaluate(f"window.replay.seek({cols['time'][i]})")
            r = page.evaluate(f"window.replayState.runs[{k}]")
            assert r["row"] == at[i]
            matched = [0] * 5
            for s in range(15):
                d = s // 3
                a = [cols[f"segment_{c}[{s + 1}]"][i] for c in "xyz"]
                q = [cols[f"segment_q{c}[{s + 1}]"][i] for c in "wxyz"]
                axis = [geo[f"digit_axis_{c}[{d + 1}]"] for c in "xyz"]
                off = quat_rotate(q, [x * geo[f"segment_length[{s + 1}]"] for x in axis])
                b = [a[j] + off[j] for j in range(3)]
                seg = r["segments"][s]
                assert seg["a"] == pytest.approx(a, abs=2e-3) and seg["b"] == pytest.approx(b, abs=3e-3)
                pa, pb = project(r["camera"], a), project(r["camera"], b)
                assert seg["pa"] == pytest.approx(list(pa), abs=0.5) and seg["pb"] == pytest.approx(list(pb), abs=0.5)
                mid = ((pa[0] + pb[0]) / 2, (pa[1] + pb[1]) / 2)
                matched[d] += rgba_at(page, "#arenas canvas", k, *mid)[:3] == hex_rgb(HAND_COLORS[d])
            # Straight, every segment is seen; curled, a digit's distal segments fold over its
            # proximal one, but every digit shows.
            if i == 0:
                assert matched == [3] * 5, (setup, i, matched)
            else:
                assert min(matched) >= 1 and sum(matched) >= 8, (setup, i, matched)
            if i == curled:
                tips = [r["segments"][3 * d + 2]["b"][1] for d in range(1, 5)]
                assert max(tips) > 0.3, tips
    # Drag turns, the wheel zooms (the first run's view).
    box = page.eval_on_selector("#arenas canvas", "c => { const b = c.getBoundingClientRect(); return [b.x, b.y]; }")
    cam0 = page.evaluate("window.replayState.runs[0].camera")
    page.mouse.move(box[0] + 150, box[1] + 150)
    page.mouse.down()
    page.mouse.move(box[0] + 230, box[1] + 120, steps=4)
    page.mouse.up()
    cam1 = page.evaluate("window.replayState.runs[0].camera")
    assert cam1["yaw"] == pytest.approx(cam0["yaw"] + 0.8) and cam1["pitch"] == pytest.approx(cam0["pitch"] - 0.3)
    page.mouse.wheel(0, -200)
    page.wait_for_function(f"window.replayState.runs[0].camera.dist < {cam1['dist']}")
    before = page.evaluate("window.replayState.runs.map(r => r.segments.map(s => s.pb))")
    fps = frames_per_second(page)
    print(f"\nhand replay (3D, {len(setups)} setups): {fps:.1f} frames per second at 100x")
    assert fps >= 20
    assert page.evaluate("window.replayState.runs.map(r => r.segments.map(s => s.pb))") != before
    page.evaluate("window.replay.seek(337)")
    watched.shot("hand3d.png")
    watched.check_clean()


def test_viewer_axes_have_readable_ticks_drag_zooms_and_the_cursor_layer_shows_the_csv(watched, tmp_path):
    """Ticks of 1, 2 or 5 times a power of ten on the time axis and every value axis; a mouse
    move sets the cursor (values of the CSV's row at or before its time) without redrawing the
    traces; a drag zooms into the time range dragged over; reset shows the whole run again."""
    a = tmp_path / "a.csv"
    write_signals(a, 5000, 0.0)
    out = tmp_path / "view.html"
    run_master("report", str(a), "-o", str(out))
    page = watched.open(out, "window.viewerState && window.viewerState.ready")

    def nice(ticks):
        step = ticks[1] - ticks[0]
        m = step / 10 ** math.floor(math.log10(step) + 1e-9)
        return len(ticks) >= 3 and any(abs(m - x) < 1e-6 for x in (1, 2, 5)) and all(
            abs((ticks[k + 1] - ticks[k]) - step) < 1e-6 * step for k in range(len(ticks) - 1))

    axes = page.evaluate("window.viewerState.axes")
    assert nice(axes["time"]["ticks"]) and axes["time"]["ticks"][0] >= 0 and axes["time"]["ticks"][-1] <= 49.99
    assert [float(x) for x in axes["time"]["labels"]] == pytest.approx(axes["time"]["ticks"])
    traces = {t["column"]: t for t in page.evaluate("window.viewerState.traces")}
    for p in axes["panels"]:
        assert nice(p["ticks"]), p
        lo, hi = traces[p["name"]]["min"], traces[p["name"]]["max"]
        assert lo - 1e-9 <= p["ticks"][0] and p["ticks"][-1] <= hi + 1e-9
    cols = csv_columns(a)
    box = page.eval_on_selector("#cursor", "c => { const b = c.getBoundingClientRect(); return [b.x, b.y, b.width]; }")
    draws = page.evaluate("window.viewerState.draws")
    for fx in [0.2, 0.47, 0.9]:
        page.mouse.move(box[0] + fx * box[2], box[1] + 60)
        c = page.evaluate("window.viewerState.cursor")
        i = row_at(cols["time"], c["t"])
        v = c["values"]["a.csv"]
        assert v["row"] == i and v["a"] == cols["a"][i] and v["b"] == cols["b"][i] and v["c"] == cols["c"][i]
    assert page.evaluate("window.viewerState.draws") == draws, "a mouse move redrew the traces"
    # Drag from 30 % to 60 % of the width: the view is the times under the two ends.
    page.mouse.move(box[0] + 0.3 * box[2], box[1] + 60)
    t_a = page.evaluate("window.viewerState.cursor.t")
    page.mouse.down()
    page.mouse.move(box[0] + 0.6 * box[2], box[1] + 60, steps=5)
    t_b = page.evaluate("window.viewerState.cursor.t")
    page.mouse.up()
    view = page.evaluate("window.viewerState.view")
    assert (view["t0"], view["t1"]) == (pytest.approx(t_a), pytest.approx(t_b))
    assert nice(page.evaluate("window.viewerState.axes.time.ticks"))
    page.click("#reset")
    view = page.evaluate("window.viewerState.view")
    assert (view["t0"], view["t1"]) == (0, cols["time"][-1])
    # The cursor's time per mouse move (the benchmark's figure at 10^6 x 20 is bench_pages.py's).
    ms = page.evaluate("""() => {
        const layer = document.getElementById('cursor'), r = layer.getBoundingClientRect(), ms = [];
        for (let k = 0; k < 100; k++) {
            const t = performance.now();
            layer.dispatchEvent(new MouseEvent('mousemove', {clientX: r.left + 80 + k * 5, clientY: r.top + 50}));
            ms.push(performance.now() - t);
        }
        return ms.sort((a, b) => a - b)[50];
    }""")
    print(f"\nviewer cursor (3 traces of 5000 rows): {ms:.2f} ms per mouse move (median)")
    assert ms < 16
    page.mouse.move(box[0] + 0.47 * box[2], box[1] + 60)
    watched.shot("viewer_axes.png")
    watched.check_clean()
