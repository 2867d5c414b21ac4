"""The Dask runner (python/gos_dask) on a LocalCluster over loopback: its merged results are the
one-process run's files byte for byte, also when a worker process is killed while it runs a
chunk (Dask re-runs the chunk), a sweep's points are the separate experiments, and bad input
gets one line and exit status 1. A shortened protocol (--adapt/--learn/--task) keeps it fast."""

import json
import os
import pathlib
import signal
import socket
import subprocess
import sys
import time

import psutil
import pytest

from conftest import MASTER, ROOT, SSP_DIR

PY = [sys.executable, "-m", "gos_dask"]
ENV = dict(os.environ, PYTHONPATH=str(ROOT / "python"), GOS_MASTER=str(MASTER))
SHORT = ["--adapt", "5", "--learn", "10", "--task", "30", "--setups", "framework,direct"]
TIMEOUT = 240


def runner(*args, **kw):
    return subprocess.run([*PY, *args], env=ENV, capture_output=True, text=True, timeout=TIMEOUT, **kw)


def master(*args):
    p = subprocess.run([str(MASTER), *args, "--systems", str(SSP_DIR)], capture_output=True, text=True,
                       timeout=TIMEOUT)
    assert p.returncode == 0, p.stderr
    return p


def files(d: pathlib.Path) -> dict:
    """Every file under d but run.json (wall time and how the work was split)."""
    return {p.relative_to(d): p.read_bytes() for p in sorted(d.rglob("*"))
            if p.is_file() and p.name != "run.json"}


def assert_same(a: pathlib.Path, b: pathlib.Path):
    fa, fb = files(a), files(b)
    assert sorted(fa) == sorted(fb)
    assert pathlib.Path("summary.json") in fa and pathlib.Path("fig2.png") in fa
    differ = [str(k) for k in fa if fa[k] != fb[k]]
    assert not differ, f"differ: {differ}"


def one_error_line(p):
    assert p.returncode == 1, p.stderr
    lines = [l for l in p.stderr.splitlines() if l.strip()]
    assert len(lines) == 1 and lines[0].startswith("error: "), p.stderr
    return lines[0]


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    """One `master experiment` process over the same 4 trials."""
    out = tmp_path_factory.mktemp("ref") / "wheeled"
    master("experiment", "wheeled", "--trials", "4", *SHORT, "--out", str(out))
    return out


def test_local_cluster_reproduces_the_one_process_run(reference, tmp_path):
    out = tmp_path / "dask"
    p = runner("--local", "2", "experiment", "wheeled", "--trials", "4", *SHORT, "--out", str(out))
    assert p.returncode == 0, p.stderr
    assert_same(reference, out)
    run = json.loads((out / "run.json").read_text())
    assert run["workers"] == 2 and run["chunks"] == 4
    assert [c["trials"] for c in run["per_chunk"]] == [[0, 1], [1, 2], [2, 3], [3, 4]]
    assert not list(tmp_path.glob(".*parts*")), "staging folder left behind"


def test_a_killed_worker_s_chunk_runs_again_with_the_same_result(reference, tmp_path):
    out = tmp_path / "dask"
    proc = subprocess.Popen([*PY, "--local", "2", "experiment", "wheeled", "--trials", "4", *SHORT,
                             "--out", str(out)], env=ENV, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            text=True)
    killed = None
    deadline = time.monotonic() + 120
    try:
        # Kill the worker process that runs a chunk's master, while it runs (SIGKILL: no clean-up).
        while killed is None and time.monotonic() < deadline and proc.poll() is None:
            for c in psutil.Process(proc.pid).children(recursive=True):
                try:
                    cmd = c.cmdline()
                    if cmd and cmd[0].endswith("master") and "--trial-range" in cmd:
                        worker = c.parent()
                        assert worker.pid != proc.pid
                        worker.send_signal(signal.SIGKILL)
                        killed = (c, cmd[cmd.index("--trial-range") + 1])
                        break
                except psutil.NoSuchProcess:
                    continue
            time.sleep(0.05)
        _, err = proc.communicate(timeout=TIMEOUT)
    finally:
        if proc.poll() is None:
            proc.kill()
    assert killed is not None, "no chunk was seen running"
    # The killed worker's master did not run on as an orphan.
    try:
        killed[0].wait(timeout=10)
    except psutil.TimeoutExpired:
        pytest.fail(f"the master of chunk {killed[1]} outlived its worker")
    assert proc.returncode == 0, err
    assert_same(reference, out)


def test_a_2x2_sweep_gives_the_four_separate_experiments(tmp_path):
    out = tmp_path / "sweep"
    short = ["--adapt", "5", "--learn", "10", "--task", "20", "--setups", "framework"]
    p = runner("--local", "2", "sweep", "wheeled", "--vary", "plant.obstacle_size=1,2",
               "--vary", "plant.goal_radius=1,1.5", "--trials", "2", *short, "--out", str(out))
    assert p.returncode == 0, p.stderr
    rows = (out / "sweep.csv").read_text().splitlines()
    assert rows[0].startswith('"point","plant.obstacle_size","plant.goal_radius","setup","task"')
    assert len(rows) == 1 + 4 * 3
    k = 0
    for size in ["1", "2"]:
        for radius in ["1", "1.5"]:
            single = tmp_path / f"single{k}"
            master("experiment", "wheeled", "--trials", "2", *short,
                   "--set", f"plant.obstacle_size={size}", "--set", f"plant.goal_radius={radius}",
                   "--out", str(single))
            summary = json.loads((single / "summary.json").read_text())
            for ti, task in enumerate(["normal", "obstacle", "defective"]):
                r = summary["results"]["framework"][task]
                row = rows[1 + 3 * k + ti].split(",")
                assert row[:5] == [str(k), f'"{size}"', f'"{radius}"', "framework", task]
                assert [float(x) for x in row[6:9]] == [r["mean"], r["std"], r["sem"]]
                assert [float(x) for x in row[9].strip('"').split()] == r["per_trial"]
            assert files(single) == files(out / f"point{k:02}"), f"point {k}"
            k += 1
    assert (out / "sweep.png").is_file() and (out / "sweep.svg").is_file()


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.mark.parametrize("where, args, needle", [
    (["--local", "1"], ["sweep", "wheeled", "--vary", "plant.obstacle_sise=1,2"], "obstacle_sise"),
    (["--local", "1"], ["sweep", "wheeled", "--vary", "plant.obstacle_size="], "empty value list"),
    (None, ["experiment", "wheeled", "--trials", "1"], "cannot reach the Dask scheduler"),
])
def test_bad_input_is_one_line_and_exit_1(tmp_path, where, args, needle):
    out = tmp_path / "out"
    if where is None:
        where = ["--scheduler", f"tcp://127.0.0.1:{free_port()}", "--connect-timeout", "2"]
    t0 = time.monotonic()
    p = runner(*where, *args, "--out", str(out))
    line = one_error_line(p)
    assert needle in line, line
    assert not out.exists(), "nothing may be written"
    assert not list(tmp_path.iterdir()), list(tmp_path.iterdir())
    assert time.monotonic() - t0 < 60
