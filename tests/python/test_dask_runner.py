"""The Dask runner `python -m gos_fmi.dask` as a user runs it: the client is a fresh venv with
only the gos-fmi wheel and the pinned dask, distributed (and their pinned dependencies), run
from an empty folder; the scheduler and two workers are separate `dask scheduler` and `dask
worker` processes of the pinned test venv, each started in its own empty folder, with neither
PYTHONPATH nor gos-fmi (nor any GOS_* variable), so the runner's code and the master and
systems must reach them from the client. Its merged results are the one-process run's files
byte for byte, also when a worker is killed (SIGKILL) while it runs a chunk, with no nanny to
restart it; a sweep's points are the separate experiments; bad input gets one line and exit
status 1. A shortened protocol (--adapt/--learn/--task) keeps it fast."""

import contextlib
import hashlib
import json
import os
import pathlib
import re
import shutil
import signal
import socket
import subprocess
import sys
import time

import psutil
import pytest

import xcheck
from conftest import MASTER, ROOT, SSP_DIR, TARGET

WHEELS = sorted((TARGET / "dist").glob("gos_fmi-*.whl"), key=lambda p: p.stat().st_mtime)
# No wheel is an error, not a skip: `cargo xtask test` builds it before the tests run.
assert WHEELS, f"no gos-fmi wheel in {TARGET / 'dist'}: `cargo xtask dist` builds it (`cargo xtask test` does)"
WHEEL = WHEELS[-1]
REQUIREMENTS = ROOT / "tests" / "python" / "requirements.txt"
DASK = pathlib.Path(sys.executable).parent / "dask"
SHORT = ["--adapt", "5", "--learn", "10", "--task", "30", "--setups", "framework,direct"]
TIMEOUT = 300


def clean_env():
    """The environment without PYTHONPATH and the repository's GOS_* variables."""
    return {k: v for k, v in os.environ.items() if k != "PYTHONPATH" and not k.startswith("GOS_")}


@pytest.fixture(scope="session")
def wheel_python():
    """The python of a venv with only the wheel and its `dask` extra, the other dependencies held
    to the pinned set (made once, again when the wheel or the pins change)."""
    venv = TARGET / "wheel-venv-dask"
    stamp = venv / "installed.sha256"
    want = hashlib.sha256(WHEEL.read_bytes() + REQUIREMENTS.read_bytes()).hexdigest()
    python = venv / "bin" / "python"
    if not python.exists() or not stamp.exists() or stamp.read_text() != want:
        shutil.rmtree(venv, ignore_errors=True)
        subprocess.run([sys.executable, "-m", "venv", str(venv)], check=True, timeout=300)
        p = subprocess.run([str(python), "-m", "pip", "install", "--quiet", "--disable-pip-version-check",
                            f"{WHEEL}[dask]", "-c", str(REQUIREMENTS)],
                           capture_output=True, text=True, timeout=1200)
        assert p.returncode == 0, p.stderr
        stamp.write_text(want)
    return python


@pytest.fixture
def client_dir(tmp_path_factory):
    """An empty folder to run the client from."""
    return tmp_path_factory.mktemp("client")


def runner(python, cwd, *args, **kw):
    return subprocess.run([str(python), "-m", "gos_fmi.dask", *args], cwd=cwd, env=clean_env(),
                          capture_output=True, text=True, timeout=TIMEOUT, **kw)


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


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class Cluster:
    """`dask scheduler` and two `dask worker` processes, each in its own empty folder."""

    def __init__(self, base: pathlib.Path, nanny: bool, dask: pathlib.Path):
        self.address = f"tcp://127.0.0.1:{free_port()}"
        self.logs = base / "logs"
        self.logs.mkdir(parents=True)
        self.procs = []
        env = clean_env()
        if dask == DASK:
            # The claim: nothing of gos-fmi is importable where the scheduler and the workers run.
            probe = subprocess.run([str(DASK.parent / "python"), "-c",
                                    "import importlib.util as u; print(u.find_spec('gos_fmi') is None)"],
                                   cwd=base, env=env, capture_output=True, text=True, timeout=120)
            assert probe.stdout.strip() == "True", f"gos_fmi is importable by {DASK.parent / 'python'}"
        self._start(base, "scheduler", [str(dask), "scheduler", "--host", "127.0.0.1",
                                        "--port", self.address.rsplit(":", 1)[1], "--no-dashboard"], env)
        self.workers = []
        for i in range(2):
            self.workers.append(self._start(base, f"worker{i}", [
                str(dask), "worker", self.address, "--host", "127.0.0.1", "--nthreads", "1",
                "--no-dashboard", *([] if nanny else ["--no-nanny"])], env))
        from distributed import Client

        with Client(self.address, timeout=60) as c:
            c.wait_for_workers(2, timeout=60)

    def _start(self, base, name, cmd, env):
        cwd = base / name
        cwd.mkdir()
        log = open(self.logs / f"{name}.log", "w")
        p = subprocess.Popen(cmd, cwd=cwd, env=env, stdout=log, stderr=subprocess.STDOUT)
        self.procs.append((p, log))
        return p

    def log_text(self) -> str:
        return "".join(f"--- {p.name}\n{p.read_text()}" for p in sorted(self.logs.iterdir()))

    def close(self):
        for p, _ in reversed(self.procs):
            if p.poll() is None:
                p.terminate()
        for p, log in reversed(self.procs):
            try:
                p.wait(timeout=20)
            except subprocess.TimeoutExpired:
                p.kill()
                p.wait(timeout=20)
            log.close()


@contextlib.contextmanager
def cluster(base, nanny=True, dask=DASK):
    c = Cluster(base, nanny, dask)
    try:
        yield c
    finally:
        c.close()
    log = c.log_text()
    for bad in ("ModuleNotFoundError", "Error during deserialization", "lose scattered data"):
        assert bad not in log, log


@pytest.fixture(scope="module")
def shared_cluster(tmp_path_factory):
    with cluster(tmp_path_factory.mktemp("cluster")) as c:
        yield c


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    """One `master experiment` process over the same 4 trials."""
    out = tmp_path_factory.mktemp("ref") / "wheeled"
    master("experiment", "wheeled", "--trials", "4", *SHORT, "--out", str(out))
    return out


def test_two_dask_worker_processes_reproduce_the_one_process_run(reference, shared_cluster, wheel_python,
                                                                 client_dir, tmp_path):
    out = tmp_path / "dask"
    p = runner(wheel_python, client_dir, "--scheduler", shared_cluster.address, "experiment", "wheeled",
               "--trials", "4", *SHORT, "--out", str(out))
    assert p.returncode == 0, p.stderr + shared_cluster.log_text()
    assert_same(reference, out)
    run = json.loads((out / "run.json").read_text())
    assert run["workers"] == 2 and run["chunks"] == 4 and run["files"] == "upload"
    assert [c["trials"] for c in run["per_chunk"]] == [[0, 1], [1, 2], [2, 3], [3, 4]]
    assert len({c["host"] for c in run["per_chunk"]}) == 1  # one machine, loopback
    assert not list(tmp_path.glob(".*parts*")), "staging folder left behind"
    assert not list(client_dir.iterdir()), "the client wrote into its working folder"


@pytest.mark.parametrize("nanny", [False, True], ids=["no-nanny", "nanny"])
def test_a_killed_worker_s_chunk_runs_again_with_the_same_result(reference, wheel_python, client_dir,
                                                                tmp_path, nanny):
    """The worker process that runs a chunk is killed. No nanny: it stays dead, the run ends on
    the other worker. A nanny: it restarts the worker, which gets the upload again. Every
    worker got the master and systems (the worker plugin, not scattered data held by one), so
    killing any one of them loses nothing."""
    out = tmp_path / "dask"
    with cluster(tmp_path / "cluster", nanny=nanny) as c:
        proc = subprocess.Popen([str(wheel_python), "-m", "gos_fmi.dask", "--scheduler", c.address,
                                 "experiment", "wheeled", "--trials", "4", *SHORT, "--out", str(out)],
                                cwd=client_dir, env=clean_env(), stdout=subprocess.PIPE,
                                stderr=subprocess.PIPE, text=True)
        killed = None
        deadline = time.monotonic() + 120
        try:
            # Kill the worker process that runs a chunk's master, while it runs (SIGKILL: no clean-up).
            while killed is None and time.monotonic() < deadline and proc.poll() is None:
                for w in c.workers:
                    for m in psutil.Process(w.pid).children(recursive=True):
                        try:
                            cmd = m.cmdline()
                            if cmd and cmd[0].endswith("master") and "--trial-range" in cmd:
                                worker = m.parent()
                                assert (worker.pid == w.pid) != nanny
                                worker.send_signal(signal.SIGKILL)
                                killed = (m, cmd[cmd.index("--trial-range") + 1], worker)
                                break
                        except psutil.NoSuchProcess:
                            continue
                    if killed:
                        break
                time.sleep(0.05)
            _, err = proc.communicate(timeout=TIMEOUT)
        finally:
            if proc.poll() is None:
                proc.kill()
        assert killed is not None, "no chunk was seen running"
        killed[2].wait(timeout=10)
        # The killed worker's master did not run on as an orphan.
        try:
            killed[0].wait(timeout=10)
        except psutil.TimeoutExpired:
            pytest.fail(f"the master of chunk {killed[1]} outlived its worker")
        assert proc.returncode == 0, err + c.log_text()
    assert_same(reference, out)
    run = json.loads((out / "run.json").read_text())
    lo, hi = (int(x) for x in killed[1].split(".."))
    again = [c for c in run["per_chunk"] if c["trials"] == [lo, hi]]
    assert len(again) == 1 and again[0]["pid"] != killed[2].pid, "the killed chunk ran again elsewhere"


def test_a_2x2_sweep_gives_the_four_separate_experiments(shared_cluster, wheel_python, client_dir, tmp_path):
    out = tmp_path / "sweep"
    short = ["--adapt", "5", "--learn", "10", "--task", "20", "--setups", "framework"]
    p = runner(wheel_python, client_dir, "--scheduler", shared_cluster.address, "sweep", "wheeled",
               "--vary", "plant.obstacle_size=1,2", "--vary", "plant.goal_radius=1,1.5", "--trials", "2",
               *short, "--out", str(out))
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


def test_installed_without_gos_fmi_on_the_workers_is_one_line(shared_cluster, wheel_python, client_dir,
                                                              tmp_path):
    out = tmp_path / "out"
    p = runner(wheel_python, client_dir, "--scheduler", shared_cluster.address, "--installed",
               "--retries", "0", "experiment", "wheeled", "--trials", "1", *SHORT, "--out", str(out))
    line = xcheck.one_error_line(p)
    assert "gos-fmi is not installed on this worker" in line, line
    assert not out.exists()


def test_installed_workers_run_their_own_gos_fmi(reference, wheel_python, client_dir, tmp_path):
    """Workers of the wheel's venv: `--installed` uploads nothing and runs their package's
    master and systems (the client's files, by hash)."""
    out = tmp_path / "dask"
    with cluster(tmp_path / "cluster", dask=wheel_python.parent / "dask") as c:
        p = runner(wheel_python, client_dir, "--scheduler", c.address, "--installed", "experiment",
                   "wheeled", "--trials", "4", *SHORT, "--out", str(out))
        assert p.returncode == 0, p.stderr + c.log_text()
    assert_same(reference, out)
    run = json.loads((out / "run.json").read_text())
    assert run["files"] == "installed" and run["upload_bytes"] == 0


@pytest.mark.parametrize("where, args, needle", [
    # A LocalCluster here: these fail at the plan, before any worker runs; no cluster claim.
    (["--local", "1"], ["sweep", "wheeled", "--vary", "plant.obstacle_sise=1,2"], "obstacle_sise"),
    (["--local", "1"], ["sweep", "wheeled", "--vary", "plant.obstacle_size="], "empty value list"),
    (None, ["experiment", "wheeled", "--trials", "1"], "cannot reach the Dask scheduler"),
])
def test_bad_input_is_one_line_and_exit_1(wheel_python, client_dir, tmp_path, where, args, needle):
    out = tmp_path / "out"
    if where is None:
        where = ["--scheduler", f"tcp://127.0.0.1:{free_port()}", "--connect-timeout", "2"]
    t0 = time.monotonic()
    p = runner(wheel_python, client_dir, *where, *args, "--out", str(out))
    line = xcheck.one_error_line(p)
    assert needle in line, line
    assert not out.exists(), "nothing may be written"
    assert not list(tmp_path.iterdir()), list(tmp_path.iterdir())
    assert time.monotonic() - t0 < 60


def _pins(lines) -> dict:
    return {n.strip().lower(): v.strip() for n, _, v in
            (line.split(";")[0].partition("==") for line in lines) if v}


def test_the_dask_extra_requires_the_versions_the_runner_is_tested_with(wheel_python):
    """The wheel's `dask` extra pins dask and distributed to the tested versions, and the client
    venv that `pip install 'gos-fmi[dask]'` made runs exactly those."""
    import zipfile

    with zipfile.ZipFile(WHEEL) as z:
        meta = z.read(next(n for n in z.namelist() if n.endswith(".dist-info/METADATA"))).decode()
    extra = [line.split(":", 1)[1].strip() for line in meta.splitlines()
             if line.startswith("Requires-Dist:") and re.search(r"extra == ['\"]dask['\"]", line)]
    tested = _pins(REQUIREMENTS.read_text().splitlines())
    required = _pins(extra)
    for name in ("dask", "distributed"):
        assert required.get(name) == tested[name], (name, extra)
    installed = subprocess.run([str(wheel_python), "-c", "import dask, distributed; "
                                "print(dask.__version__, distributed.__version__)"],
                               capture_output=True, text=True, timeout=120, cwd=WHEEL.parent)
    assert installed.stdout.split() == [tested["dask"], tested["distributed"]], installed.stderr


def test_archives_unpack_safely_also_on_pythons_without_tarfile_filters(wheel_python, tmp_path):
    """On a Python without `tarfile.data_filter` (3.10 before .12, 3.11 before .4) the runner's
    extraction checks the members itself: plain files and folders unpack, a member outside
    the folder or a link is refused before anything is written."""
    code = """
import io, json, pathlib, sys, tarfile
del tarfile.data_filter
from gos_fmi.dask import _extract
out = {}
for name, members in [("good", [("a/b.txt", None)]), ("dotdot", [("ok.txt", None), ("../evil.txt", None)]),
                      ("absolute", [("/tmp/evil.txt", None)]), ("link", [("l", "/etc/passwd")])]:
    buf = io.BytesIO()
    with tarfile.open(fileobj=buf, mode="w") as t:
        for m, link in members:
            info = tarfile.TarInfo(m)
            if link:
                info.type, info.linkname = tarfile.SYMTYPE, link
                t.addfile(info)
            else:
                info.size = 2
                t.addfile(info, io.BytesIO(b"hi"))
    buf.seek(0)
    dest = pathlib.Path(sys.argv[1]) / name
    dest.mkdir()
    try:
        with tarfile.open(fileobj=buf) as t:
            _extract(t, dest)
        out[name] = sorted(str(p.relative_to(dest)) for p in dest.rglob("*"))
    except tarfile.TarError as e:
        out[name] = ["refused", sorted(str(p) for p in dest.rglob("*"))]
print(json.dumps(out))
"""
    p = subprocess.run([str(wheel_python), "-c", code, str(tmp_path)], capture_output=True, text=True,
                       timeout=120, cwd=tmp_path, env=clean_env())
    assert p.returncode == 0, p.stderr
    got = json.loads(p.stdout)
    assert got["good"] == ["a", "a/b.txt"], got
    assert got["dotdot"] == ["refused", []] and got["absolute"] == ["refused", []], got
    assert got["link"] == ["refused", []], got
    assert not (tmp_path / "evil.txt").exists()
