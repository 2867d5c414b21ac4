"""The Python package as a user installs it: `pip install target/dist/gos_fmi-*.whl` into a fresh venv that has
nothing but the wheel, NumPy and fmpy (pinned by tests/python/requirements.txt), every check run by that venv's
python from an empty folder with no PYTHONPATH and no LD_LIBRARY_PATH, so nothing of the source tree can be
imported. The referee for `simulate` is fmpy.simulate_fmu (bit for bit, also the field names and dtypes); for the
systems it is the CSV of the native `master simulate`."""

from __future__ import annotations

import hashlib
import json
import os
import pathlib
import shutil
import signal
import subprocess
import sys
import textwrap
import time

import numpy as np
import pytest

import xcheck
from conftest import MASTER, ROOT, TARGET, ChildLines

DIST = TARGET / "dist"
REQUIREMENTS = ROOT / "tests" / "python" / "requirements.txt"
SHIPPED = sorted(p.stem for p in (ROOT / "modelDescription").glob("*.xml"))
SYSTEMS = sorted(p.stem for p in (ROOT / "master" / "systems").glob("*.ssd"))


def wheel() -> pathlib.Path:
    wheels = sorted(DIST.glob("gos_fmi-*.whl"))
    assert wheels, f"no wheel in {DIST}: `cargo xtask dist` builds it (`cargo xtask test` runs it)"
    assert len(wheels) == 1, f"more than one wheel in {DIST}: {[w.name for w in wheels]}"
    return wheels[0]


def clean_env(**extra) -> dict:
    env = {k: v for k, v in os.environ.items()
           if k not in ("PYTHONPATH", "LD_LIBRARY_PATH", "PYTHONHOME", "VIRTUAL_ENV")}
    env.update(extra)
    return env


@pytest.fixture(scope="session")
def venv(tmp_path_factory) -> pathlib.Path:
    """A venv with only the wheel, numpy and fmpy (and their pinned dependencies), made anew whenever the wheel
    or the pins change."""
    whl = wheel()
    key = hashlib.sha256(whl.read_bytes() + REQUIREMENTS.read_bytes()).hexdigest()
    root = TARGET / "wheel-venv"
    stamp = root / "installed.sha256"
    if not (stamp.is_file() and stamp.read_text() == key):
        shutil.rmtree(root, ignore_errors=True)
        subprocess.run([sys.executable, "-m", "venv", str(root)], check=True, env=clean_env(), timeout=300)
        subprocess.run([str(root / "bin" / "python"), "-m", "pip", "install", "--quiet",
                        "--disable-pip-version-check", str(whl), "numpy", "FMPy", "plotly",
                        "-c", str(REQUIREMENTS)], check=True, env=clean_env(), cwd=tmp_path_factory.mktemp("pip"),
                       timeout=1200)
        stamp.write_text(key)
    return root


def run_py(venv: pathlib.Path, code: str, *args, cwd: pathlib.Path, timeout=600, check=True, **env):
    """Runs `code` in the venv's python from `cwd`; returns the CompletedProcess."""
    p = subprocess.run([str(venv / "bin" / "python"), "-c", textwrap.dedent(code), *map(str, args)],
                       cwd=cwd, env=clean_env(**env), capture_output=True, text=True, timeout=timeout)
    if check and p.returncode != 0:
        raise AssertionError(f"exit {p.returncode}\nstdout:\n{p.stdout[-4000:]}\nstderr:\n{p.stderr[-4000:]}")
    return p


def json_py(venv, code, *args, cwd, **kw):
    """`run_py` whose last stdout line is JSON."""
    return json.loads(run_py(venv, code, *args, cwd=cwd, **kw).stdout.strip().splitlines()[-1])


def test_the_package_comes_from_the_venv_with_every_fmu_and_system(venv, tmp_path):
    r = json_py(venv, """
        import json, os, gos_fmi, fmpy
        print(json.dumps({"file": gos_fmi.__file__, "fmus": gos_fmi.fmus(), "systems": gos_fmi.systems(),
                          "paths": [gos_fmi.fmu(n) for n in gos_fmi.fmus()] + [gos_fmi.ssp(n) for n in gos_fmi.systems()]}))
    """, cwd=tmp_path)
    assert pathlib.Path(r["file"]).is_relative_to(venv), r["file"]
    assert not pathlib.Path(r["file"]).is_relative_to(ROOT / "master"), r["file"]
    assert r["fmus"] == SHIPPED
    assert r["systems"] == SYSTEMS
    assert all(pathlib.Path(p).is_file() for p in r["paths"])
    err = run_py(venv, "import gos_fmi; gos_fmi.fmu('NoSuchRobot')", cwd=tmp_path, check=False)
    assert err.returncode == 1 and "ValueError: no FMU named 'NoSuchRobot'" in err.stderr, err.stderr


def test_the_package_bundles_every_fmu_also_as_fmi3(venv, tmp_path):
    r = json_py(venv, """
        import json, zipfile, gos_fmi
        out = {}
        for n in gos_fmi.fmus(fmi_version=3):
            with zipfile.ZipFile(gos_fmi.fmu(n, fmi_version=3)) as z:
                out[n] = 'fmiVersion="3.0"' in z.read("modelDescription.xml").decode()
        print(json.dumps(out))
    """, cwd=tmp_path)
    assert sorted(r) == SHIPPED
    assert all(r.values()), r
    err = run_py(venv, "import gos_fmi; gos_fmi.fmu('Hand', fmi_version=4)", cwd=tmp_path, check=False)
    assert err.returncode == 1 and "fmi_version must be 2 or 3" in err.stderr, err.stderr


def test_every_bundled_fmu_passes_fmpy_validate_and_runs_in_fmpy(venv, tmp_path):
    fmpy_cli = venv / "bin" / "fmpy"
    r = json_py(venv, """
        import json, gos_fmi
        print(json.dumps([gos_fmi.fmu(n) for n in gos_fmi.fmus()]))
    """, cwd=tmp_path)
    for path in r:
        p = subprocess.run([str(fmpy_cli), "validate", path], capture_output=True, text=True, env=clean_env(),
                           cwd=tmp_path, timeout=120)
        assert p.returncode == 0 and p.stdout.strip() == "No problems found.", f"{path}: {p.stdout}{p.stderr}"
    rows = json_py(venv, """
        import json, gos_fmi
        from fmpy import simulate_fmu
        out = {}
        for n in gos_fmi.fmus():
            r = simulate_fmu(gos_fmi.fmu(n), stop_time=0.5, output_interval=0.1)
            out[n] = [len(r), float(r["time"][-1])]
        print(json.dumps(out))
    """, cwd=tmp_path)
    assert sorted(rows) == SHIPPED
    for n, (count, last) in rows.items():
        assert count >= 5 and abs(last - 0.5) < 1e-9, (n, count, last)


# The inputs that make each FMU do more than pass constants through (as tests/python/test_master_vs_fmpy.py).
COMPARE = """
    import json, sys
    import numpy as np
    import gos_fmi
    from fmpy import read_model_description, simulate_fmu
    EXTRA = {"Postprocessing4": {"mode": "qlearning", "t_passive_end": 1.0},
             "Postprocessing15": {"mode": "schedule", "trigger": False}}
    h = 0.125
    report = {}
    for path in sys.argv[1:]:
        md = read_model_description(path)
        names = {v.name for v in md.modelVariables}
        stop = 3.0 if md.modelName in ("WheeledRobot", "Hand") else 10.0
        starts, k = {}, 0
        for v in md.modelVariables:
            if v.causality == "input" and v.type == "Real":
                x = (0.3 + 0.05 * (k // 2)) * (-1) ** k
                if v.start is not None and float(v.start) > 0:
                    x = abs(x)
                x = max(x, float(v.min)) if v.min is not None else x
                x = min(x, float(v.max)) if v.max is not None else x
                starts[v.name] = x
                k += 1
        starts.update(EXTRA.get(md.modelName, {}))
        if "physics_step" in names:
            starts["physics_step"] = h / 8
        outputs = [v.name for v in md.modelVariables if v.causality == "output" and v.type != "String"]
        for output in (None, outputs[::-1]):
            ref = simulate_fmu(path, fmi_type="CoSimulation", stop_time=stop, step_size=h, output_interval=h,
                               start_values=starts, output=output)
            ours = gos_fmi.simulate(path, stop_time=stop, step_size=h, start_values=starts, output=output)
            moving = [n for n in ref.dtype.names[1:] if len(set(ref[n].tolist())) > 1]
            report[f"{md.modelName} {'default' if output is None else 'listed'}"] = {
                "ref_dtype": str(ref.dtype.descr), "our_dtype": str(ours.dtype.descr),
                "rows": [len(ref), len(ours)], "same_bytes": ref.tobytes() == ours.tobytes(),
                "type": type(ours).__name__, "moving": moving}
    print(json.dumps(report))
"""


def test_simulate_equals_fmpy_simulate_fmu_bit_for_bit_on_every_fmu(venv, tmp_path):
    """Our FMUs (from the package) and the test FMUs: the same field names in the same order, the same dtypes,
    the same bytes; with the default outputs and with a list of outputs in another order (fmpy records in
    model-description order, grouped Real, Integer, Boolean, whatever the list's order)."""
    test_fmus = sorted((DIST / "fmu-test").glob("*.fmu"))
    assert {p.stem for p in test_fmus} >= {"Passthrough"}, test_fmus
    paths = json_py(venv, "import json, gos_fmi; print(json.dumps([gos_fmi.fmu(n) for n in gos_fmi.fmus()]))",
                    cwd=tmp_path) + [str(p) for p in test_fmus]
    report = json_py(venv, COMPARE, *paths, cwd=tmp_path)
    assert len(report) == 2 * len(paths)
    for case, r in report.items():
        assert r["ref_dtype"] == r["our_dtype"], (case, r)
        assert r["rows"][0] == r["rows"][1] and r["rows"][0] > 1, (case, r)
        assert r["same_bytes"], (case, r)
        assert r["type"] == "ndarray"
    # Not vacuous: the shipped FMUs' outputs move.
    for n in SHIPPED:
        assert report[f"{n} default"]["moving"], (n, report[f"{n} default"])


def test_simulate_on_each_bundled_system_equals_the_native_masters_csv(venv, tmp_path):
    """Every packaged system, recorded outputs, 2 s: the package's in-process master against the CSV of
    `master simulate` (native build) on the same system (target/ssp), every value's bits."""
    arrays = tmp_path / "arrays"
    arrays.mkdir()
    run_py(venv, """
        import sys, pathlib, numpy as np, gos_fmi
        for n in gos_fmi.systems():
            np.save(pathlib.Path(sys.argv[1]) / f"{n}.npy", gos_fmi.simulate(gos_fmi.ssp(n), stop_time=2.0))
    """, arrays, cwd=tmp_path)
    for name in SYSTEMS:
        ours = np.load(arrays / f"{name}.npy")
        csv = xcheck.master_simulate(xcheck.ssp(name), tmp_path / f"{name}.csv", "--stop-time", "2", "-q")
        assert list(ours.dtype.names) == list(csv), name
        assert len(ours) == len(csv["time"]) > 10, name
        # The CSV writes times with 15 significant digits and every value with the shortest digits that
        # read back to its bits.
        assert [float(f"{t:.15g}") for t in ours["time"]] == csv["time"], name
        for col in list(csv)[1:]:
            a = [float(x) for x in ours[col]]
            assert [xcheck.bits(x) for x in a] == [xcheck.bits(x) for x in csv[col]], (name, col)


def test_a_stepped_system_equals_simulate_and_a_restored_state_repeats_the_same_bits(venv, tmp_path):
    r = json_py(venv, """
        import json, numpy as np, gos_fmi
        path = gos_fmi.ssp("wheeled_framework")
        ref = gos_fmi.simulate(path, stop_time=4.0)
        cols = list(ref.dtype.names[1:])
        rows = []
        with gos_fmi.System(path, stop_time=4.0) as sys_:
            sys_.initialize()
            # float(): an Integer or Boolean among the columns makes get_values an object array.
            rows.append([sys_.time, *map(float, sys_.get_values(cols))])
            while sys_.time < 4.0 - 1e-9:
                sys_.step()
                rows.append([sys_.time, *map(float, sys_.get_values(cols))])
                if len(rows) == 21:
                    state = sys_.save_state()
                    t_saved = sys_.time
            end = sys_.get_values(cols)
            sys_.restore_state(state)
            back = sys_.time
            while sys_.time < 4.0 - 1e-9:
                sys_.step()
            again = sys_.get_values(cols)
            one = sys_.get(cols[0])
        flat = np.array([[float(x) for x in r] for r in ref.tolist()])
        print(json.dumps({"same": np.array(rows).tobytes() == flat.tobytes(), "rows": [len(rows), len(ref)],
                          "restored_at": [t_saved, back], "repeat": end.tolist() == again.tolist(),
                          "one": [one, float(end[0])], "closed": sys_.closed,
                          "moved": bool(np.ptp(flat[:, 1:], axis=0).max() > 0)}))
    """, cwd=tmp_path)
    assert r["rows"][0] == r["rows"][1] > 40, r
    assert r["same"], r
    assert r["moved"], r
    assert r["restored_at"][0] == r["restored_at"][1] > 0, r
    assert r["repeat"], r
    assert r["one"][0] == r["one"][1], r
    assert r["closed"], r


def test_values_set_before_and_after_initialization_reach_the_fmu(venv, tmp_path):
    passthrough = DIST / "fmu-test" / "Passthrough.fmu"
    r = json_py(venv, """
        import json, sys, gos_fmi
        with gos_fmi.System(sys.argv[1], step_size=0.1, start_values={"gain": 2.0}) as s:
            s.set("u", 1.5)
            s.step()
            before = s.get("y")
            s.set("u", -1.0)
            s.step()
            after = s.get("y")
            errors = []
            for bad in (("u", "text"), ("nosuch", 1.0)):
                try:
                    s.set(*bad)
                except Exception as e:
                    errors.append(f"{type(e).__name__}: {e}")
        print(json.dumps({"before": before, "after": after, "errors": errors}))
    """, passthrough, cwd=tmp_path)
    assert r["before"] == 3.0 and r["after"] == -2.0, r
    assert r["errors"][0].startswith("TypeError: u is a Real variable"), r
    assert r["errors"][1].startswith("MasterError:") and "nosuch" in r["errors"][1], r


def test_a_failing_fmu_raises_master_error_with_the_command_lines_message(venv, tmp_path):
    passthrough = DIST / "fmu-test" / "Passthrough.fmu"
    starts = ["fault_call=doStep", "fault_status=error", "fault_time=0.5"]
    cli = subprocess.run([str(MASTER), "simulate", str(passthrough), "--stop-time", "1", "--step-size", "0.1",
                          "--output", str(tmp_path / "cli.csv"), *[a for s in starts for a in ("--start-value", s)]],
                         capture_output=True, text=True, timeout=60)
    assert cli.returncode == 1, cli.stderr
    line = [l for l in cli.stderr.splitlines() if l.startswith("error: ")][-1][len("error: "):]
    r = json_py(venv, """
        import json, sys, gos_fmi
        try:
            gos_fmi.simulate(sys.argv[1], stop_time=1.0, step_size=0.1,
                             start_values={"fault_call": "doStep", "fault_status": "error", "fault_time": 0.5})
            print(json.dumps(None))
        except gos_fmi.MasterError as e:
            print(json.dumps({"type": type(e).__mro__[1].__name__, "message": str(e)}))
    """, passthrough, cwd=tmp_path)
    assert r == {"type": "RuntimeError", "message": line}, (r, line)
    assert "fmi2DoStep" in line and "t = 0.5" in line, line


def test_wrong_arguments_are_type_and_value_errors_naming_the_argument(venv, tmp_path):
    r = json_py(venv, """
        import json, gos_fmi
        path = gos_fmi.fmu("Homeokinesis1")
        out = []
        for kw in ({"stop_time": "soon"}, {"step_size": -1.0}, {"algorithm": "euler"}, {"start_values": [1]},
                   {"output": "y[1]"}, {"input": 3}, {"start_values": {"x[1]": object()}}, {"stepsize": 0.1}):
            try:
                gos_fmi.simulate(path, **kw)
                out.append("no error")
            except (TypeError, ValueError) as e:
                out.append(f"{type(e).__name__}: {e}")
        print(json.dumps(out))
    """, cwd=tmp_path)
    expect = [("TypeError", "stop_time"), ("ValueError", "step_size"), ("ValueError", "algorithm"),
              ("TypeError", "start_values"), ("TypeError", "output"), ("TypeError", "input"),
              ("TypeError", "x[1]"), ("TypeError", "stepsize")]
    assert len(r) == len(expect), r
    for got, (kind, name) in zip(r, expect):
        assert got.startswith(kind) and name in got, (got, kind, name)


def test_sigint_during_a_long_simulate_raises_keyboard_interrupt_fast_and_leaves_nothing(venv, tmp_path):
    """SIGINT 1 s into a run that would take minutes: KeyboardInterrupt within 0.5 s of the signal, no unpacked
    folder left in TMPDIR, and a second simulate in the same interpreter works."""
    tmp = tmp_path / "tmp"
    tmp.mkdir()
    # The child sets SIGINT's disposition itself: started from a shell that ignores SIGINT (a
    # background job, nohup), Python would inherit "ignore" and never raise KeyboardInterrupt.
    code = """
        import signal, sys, time, gos_fmi
        signal.signal(signal.SIGINT, signal.default_int_handler)
        path = gos_fmi.ssp("wheeled_framework")
        print("running", flush=True)
        try:
            gos_fmi.simulate(path, stop_time=1e6, output=[])
            print("finished?", flush=True)
        except KeyboardInterrupt:
            print(f"interrupted {time.time()!r}", flush=True)
        r = gos_fmi.simulate(gos_fmi.fmu("Homeokinesis1"), stop_time=1.0)
        print(f"second {len(r)}", flush=True)
    """
    p = subprocess.Popen([str(venv / "bin" / "python"), "-c", textwrap.dedent(code)], cwd=tmp_path,
                         env=clean_env(TMPDIR=str(tmp)), stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        out = ChildLines(p)
        assert out.next(timeout=60) == "running"
        time.sleep(1.5)
        assert any(tmp.iterdir()), "no unpacked folder while the system runs: TMPDIR is not where it unpacks"
        sent = time.time()
        p.send_signal(signal.SIGINT)
        line = out.next(timeout=30).split()
        assert line[0] == "interrupted", (line, "".join(out.err))
        assert float(line[1]) - sent < 0.5, f"KeyboardInterrupt {float(line[1]) - sent:.3f} s after SIGINT"
        assert out.next(timeout=60).split() == ["second", "11"]
        assert p.wait(timeout=60) == 0, "".join(out.err)
    finally:
        p.kill()
        p.wait(timeout=20)
    assert not list(tmp.iterdir()), f"left behind: {list(tmp.iterdir())}"


def test_two_threads_step_their_own_systems_at_the_same_time(venv, tmp_path):
    """Thread A makes one long native call (step(n)); thread B steps its own system one step at a time meanwhile.
    With the GIL held during A's call, B could not run a single Python line inside it."""
    r = json_py(venv, """
        import json, threading, time, gos_fmi
        path = gos_fmi.ssp("wheeled_framework")
        a, b = gos_fmi.System(path, stop_time=1e6), gos_fmi.System(path, stop_time=1e6)
        a.initialize(); b.initialize()
        t0 = time.perf_counter(); a.step(50); per_step = (time.perf_counter() - t0) / 50
        n = max(200, int(1.5 / per_step))
        span, b_times, started = {}, [], threading.Event()
        def run_a():
            started.set()
            span["start"] = time.perf_counter(); a.step(n); span["end"] = time.perf_counter()
        def run_b():
            started.wait()
            while "end" not in span:
                b.step(); b_times.append(time.perf_counter())
        ta, tb = threading.Thread(target=run_a), threading.Thread(target=run_b)
        tb.start(); ta.start(); ta.join(); tb.join()
        inside = [t for t in b_times if span["start"] < t < span["end"]]
        print(json.dumps({"a_s": span["end"] - span["start"], "b_steps_inside": len(inside), "n": n}))
        a.close(); b.close()
    """, cwd=tmp_path)
    assert r["a_s"] > 0.5, r
    assert r["b_steps_inside"] > 10, r


def test_console_script_runs_the_experiment_like_the_source_build(venv, tmp_path):
    script = venv / "bin" / "gos-master"
    ours = subprocess.run([str(script), "experiment", "wheeled", "--trials", "2", "--out", str(tmp_path / "py")],
                          cwd=tmp_path, env=clean_env(), capture_output=True, text=True, timeout=1800)
    assert ours.returncode == 0, ours.stderr[-3000:]
    ref = xcheck.run_master(["experiment", "wheeled", "--trials", "2", "--out", tmp_path / "native"])
    assert ref.returncode == 0
    a = (tmp_path / "py" / "summary.json").read_bytes()
    b = (tmp_path / "native" / "summary.json").read_bytes()
    assert a == b
    # Exit statuses are the program's: a bad option is clap's 2, a missing file 1.
    bad = subprocess.run([str(script), "simulate"], env=clean_env(), capture_output=True, text=True, cwd=tmp_path,
                         timeout=120)
    assert bad.returncode == 2, bad.stderr
    missing = subprocess.run([str(script), "simulate", "nosuch.fmu"], env=clean_env(), capture_output=True,
                             text=True, cwd=tmp_path, timeout=120)
    assert missing.returncode == 1 and missing.stderr.startswith("error: ") and "nosuch.fmu" in missing.stderr


def test_input_array_and_csv_give_the_same_run_and_fmpys_tools_take_the_result(venv, tmp_path):
    """fmpy's input format (a structured array) and the same signal as a CSV file drive the FMU alike; both
    follow fmpy's run (Real interpolated linearly, Integer held); fmpy.util.write_csv and the figure of
    fmpy.util.plot_result take the result unchanged."""
    passthrough = DIST / "fmu-test" / "Passthrough.fmu"
    r = json_py(venv, """
        import json, sys, numpy as np, gos_fmi
        from fmpy import simulate_fmu
        from fmpy.util import write_csv, create_plotly_figure
        path, out = sys.argv[1], sys.argv[2]
        signal = np.array([(0.0, 0.0, 1), (0.5, 4.5, 3), (1.0, -2.0, 2), (1.0, 7.0, 4), (2.0, 1.0, 4)],
                          dtype=[("time", np.float64), ("u", np.float64), ("k", np.int32)])
        with open(out + "/in.csv", "w") as f:
            f.write("time,u,k\\n" + "".join(f"{float(t)!r},{float(u)!r},{int(k)}\\n" for t, u, k in signal))
        a = gos_fmi.simulate(path, stop_time=2.0, step_size=0.1, input=signal, output=["y", "k_out"])
        b = gos_fmi.simulate(path, stop_time=2.0, step_size=0.1, input=out + "/in.csv", output=["y", "k_out"])
        ref = simulate_fmu(path, stop_time=2.0, step_size=0.1, input=signal, output=["y", "k_out"])
        write_csv(out + "/r.csv", a)
        fig = create_plotly_figure(a)
        print(json.dumps({"same": a.tobytes() == b.tobytes(), "dtype": [str(a.dtype), str(ref.dtype)],
                          "err": float(max(abs(a["y"] - ref["y"]).max(), abs(a["time"] - ref["time"]).max())),
                          "k": [a["k_out"].tolist(), ref["k_out"].tolist()], "traces": len(fig.data),
                          "moved": float(np.ptp(a["y"]))}))
    """, passthrough, tmp_path, cwd=tmp_path)
    assert r["same"], r
    assert r["dtype"][0] == r["dtype"][1], r
    assert r["err"] <= 1e-12 and r["moved"] > 1, r
    assert r["k"][0] == r["k"][1], r
    assert r["traces"] == 2, r
    lines = (tmp_path / "r.csv").read_text().splitlines()
    assert lines[0] == '"time","y","k_out"' and len(lines) == 22, lines[:3]


def test_timeout_returns_what_was_computed_with_a_warning(venv, tmp_path):
    """As fmpy's `timeout`: the run stops after that much wall time and the rows so far are the result."""
    r = json_py(venv, """
        import json, time, warnings, gos_fmi
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            t0 = time.perf_counter()
            res = gos_fmi.simulate(gos_fmi.ssp("wheeled_framework"), stop_time=1e6, timeout=1.0)
            wall = time.perf_counter() - t0
        print(json.dumps({"wall": wall, "rows": len(res), "last": float(res["time"][-1]),
                          "steps": float(res["time"][1] - res["time"][0]),
                          "warnings": [f"{w.category.__name__}: {w.message}" for w in caught]}))
    """, cwd=tmp_path)
    assert 1.0 <= r["wall"] < 3.0, r
    assert r["rows"] > 10 and r["last"] < 1e6, r
    assert abs(r["last"] - (r["rows"] - 1) * r["steps"]) < 1e-6 * r["last"], r
    assert len(r["warnings"]) == 1 and r["warnings"][0].startswith("RuntimeWarning: timeout: 1.000 s"), r


def test_isolated_faults_end_the_run_with_the_rows_before_them(venv, tmp_path):
    """`isolate=`: the same bytes as in-process; a crash (SIGSEGV, SIGABRT) raises `MasterError` with the CLI's
    line and the rows before it in `.result`; a hang ends by `timeout` with the rows; a leak beyond
    `isolate_memory` names the limit; no unpacked folder is left (the children are the package's master)."""
    passthrough = DIST / "fmu-test" / "Passthrough.fmu"
    temp = tmp_path / "tmp"
    temp.mkdir()
    r = json_py(venv, """
        import json, sys, warnings, gos_fmi
        fmu = sys.argv[1]
        base = dict(step_size=0.1, output=["y", "steps"])
        def starts(status):
            return {"fault_call": "doStep", "fault_status": status, "fault_time": 0.5, "u": 2.0}
        out = {}
        plain = gos_fmi.simulate(fmu, stop_time=1.0, **base)
        out["same"] = plain.tobytes() == gos_fmi.simulate(fmu, stop_time=1.0, isolate="all", **base).tobytes()
        stopped = gos_fmi.simulate(fmu, stop_time=0.5, start_values=starts("error"), **base)
        for status in ("segv", "abort"):
            try:
                gos_fmi.simulate(fmu, stop_time=1.0, isolate=True, start_values=starts(status), **base)
                out[status] = None
            except gos_fmi.MasterError as e:
                out[status] = [str(e), e.result.tobytes() == stopped.tobytes()]
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            res = gos_fmi.simulate(fmu, stop_time=1.0, isolate="all", start_values=starts("hang"), timeout=1.0,
                                   **base)
        out["hang"] = [res.tobytes() == stopped.tobytes(), [str(w.message) for w in caught]]
        try:
            gos_fmi.simulate(fmu, stop_time=1.0, isolate="all", isolate_memory="256M", start_values=starts("leak"),
                             **base)
            out["leak"] = None
        except gos_fmi.MasterError as e:
            out["leak"] = str(e)
        print(json.dumps(out))
    """, passthrough, cwd=tmp_path, TMPDIR=str(temp))
    assert r["same"], r
    for status, signal in (("segv", "SIGSEGV"), ("abort", "SIGABRT")):
        assert r[status] == [f"component Passthrough: the FMU crashed ({signal}) in fmi2DoStep at t = 0.5", True], r
    assert r["hang"][0] and r["hang"][1] == ["timeout: 1.000 s of wall time passed, stopped at t = 0.5"], r
    assert r["leak"].startswith("component Passthrough: the FMU crashed (SIGABRT)") and "256 MiB" in r["leak"], r
    assert list(temp.iterdir()) == [], list(temp.iterdir())



def test_the_isolation_spin_comes_from_the_environment_as_for_the_master_program(venv, tmp_path):
    """`$GOS_FMI_ISOLATE_SPIN_US` is mapped onto the engine's option by the package (the engine reads no
    environment variable): any spin gives the same bytes; a value that is not a number is a ValueError naming it."""
    passthrough = DIST / "fmu-test" / "Passthrough.fmu"
    code = """
        import json, sys, gos_fmi
        r = gos_fmi.simulate(sys.argv[1], stop_time=1.0, step_size=0.1, isolate="all", output=["y", "steps"])
        print(json.dumps(r.tobytes().hex()))
    """
    runs = {us: json_py(venv, code, passthrough, cwd=tmp_path, GOS_FMI_ISOLATE_SPIN_US=us) for us in ("", "0", "800")}
    assert runs[""] == runs["0"] == runs["800"], runs
    bad = run_py(venv, code, passthrough, cwd=tmp_path, check=False, GOS_FMI_ISOLATE_SPIN_US="soon")
    assert bad.returncode == 1 and "GOS_FMI_ISOLATE_SPIN_US must be a whole number of microseconds, not 'soon'" \
        in bad.stderr, bad.stderr

FMI3_CODE = """
    import json, sys, numpy as np, fmpy, gos_fmi
    path = sys.argv[1]
    # Small values for the wide integers, so that the float comparison below is exact (the 64-bit extremes:
    # FMI3_INT64_CODE).
    starts = {"p_UInt32": 7, "p_Int64": -3, "u_Int64": 5, "p_UInt64": 11, "u_UInt64": 2, "u_Float64": 1.5}
    ours = gos_fmi.simulate(path, start_values=starts)
    ref = fmpy.simulate_fmu(path, start_values=starts)
    # fmpy keeps an array as one field of that shape; the master has one column per element (`C[2,3]`).
    flat = {}
    for n in ref.dtype.names:
        col = ref[n]
        for idx in np.ndindex(*col.shape[1:]):
            key = n if not idx else f"{n}[{','.join(str(i + 1) for i in idx)}]"
            flat[key] = [float(row[idx]) if idx else float(row) for row in col]
    same = sorted(ours.dtype.names) == sorted(flat) and all(
        np.array([float(x) for x in ours[n]]).tobytes() == np.array(flat[n]).tobytes() for n in flat)
    with gos_fmi.System(path, stop_time=1.0, start_values=starts) as s:
        s.initialize()
        for _ in range(3):
            s.step()
        state = s.save_state()
        for _ in range(4):
            s.step()
        end = s.get_values(["y_Float64", "y_mat[2,3]", "y_dyn[3]"])
        s.restore_state(state)
        for _ in range(4):
            s.step()
        again = s.get_values(["y_Float64", "y_mat[2,3]", "y_dyn[3]"])
    print(json.dumps({"same": same, "rows": [len(ours), len(ref)], "repeat": end.tolist() == again.tolist(),
                      "end": [float(x) for x in end]}))
"""


FMI3_INT64_CODE = """
    import json, sys, numpy as np, fmpy, gos_fmi
    path = sys.argv[1]
    starts = {"u_UInt64": 2**64 - 1, "p_Int64": -2**63, "u_UInt32": 2**32 - 1}
    ours = gos_fmi.simulate(path, start_values=starts)
    ref = fmpy.simulate_fmu(path, start_values=starts)
    hooked = {}
    def finished(time, recorder):
        hooked["r"] = recorder.result()
        return True
    gos_fmi.simulate(path, start_values=starts, step_finished=finished)
    names = [f"y_{t}" for t in ("Int8", "UInt8", "Int16", "UInt16", "Int32", "UInt32", "Int64", "UInt64",
                                "Enumeration")]
    with gos_fmi.System(path, stop_time=1.0, start_values=starts) as s:
        s.initialize()
        s.step()
        stepped = [s.get("y_UInt64"), s.get("y_Int64")]
    print(json.dumps({
        "system": [str(x) for x in stepped] == [str(ours["y_UInt64"][1]), str(ours["y_Int64"][1])],
        "dtypes": {n: [ours[n].dtype.str, ref[n].dtype.str, hooked["r"][n].dtype.str] for n in names},
        "same": {n: ours[n].tolist() == ref[n].tolist() == hooked["r"][n].tolist() for n in names},
        "first": [str(ours["y_UInt64"][0]), str(ours["y_Int64"][0])]}))
"""


def test_simulate_gives_fmpys_integer_dtypes_and_64_bit_values_exactly(venv, tmp_path):
    """`gos_fmi.simulate` on AllTypes3 with its 64-bit inputs at the ends of their ranges: every integer column
    has fmpy's dtype (int8 ... uint64, FMI 3.0 section 2.4.7.4's types; an Enumeration int64, as fmpy reads it
    with fmi3GetInt64) and fmpy's values exactly, also the
    rows `step_finished`'s recorder holds and `System.get` (no float64 on the way, which is exact only up to
    2^53)."""
    r = json_py(venv, FMI3_INT64_CODE, xcheck.test_fmu3("AllTypes3"), cwd=tmp_path)
    for n, (ours, ref, hooked) in r["dtypes"].items():
        assert ours == ref == hooked, (n, ours, ref, hooked)
    assert r["dtypes"]["y_Int64"][0] == "<i8" and r["dtypes"]["y_UInt64"][0] == "<u8", r
    assert r["dtypes"]["y_Enumeration"][0] == "<i8", r
    assert all(r["same"].values()), r
    assert r["first"] == ["18446744073709551615", "-9223372036854775000"], r
    # System.get gives the same Python ints as the recorded row after the step.
    assert r["system"], r


def test_simulate_and_system_run_an_fmi3_fmu(venv, tmp_path):
    """The package on an FMI 3.0 FMU (the C test FMU AllTypes3: every type, arrays, a structural parameter,
    FMU states):
    `simulate` gives fmpy's values bit for bit, one column per array element; a `System` restores a saved
    state and repeats the same bits."""
    r = json_py(venv, FMI3_CODE, xcheck.test_fmu3("AllTypes3"), cwd=tmp_path)
    assert r["rows"] == [11, 11], r
    assert r["same"], r
    assert r["repeat"], r
    # After 7 steps: y_Float64 = u + 0.1*7, y_mat[2,3] = p_Int32*5 + 7 (wrapped to Int32), y_dyn[3] = 3*t.
    assert r["end"][:2] == [1.5 + 0.1 * 7, (-2000000000 * 5 + 7 + 2**31) % 2**32 - 2**31], r
    assert r["end"][2] == pytest.approx(3 * 0.7, abs=1e-12), r


FMI3_EXACT_CODE = """
    import json, sys, numpy as np, fmpy, gos_fmi
    alltypes, fmi2_mixed = sys.argv[1:3]
    def flat_names(ref):
        # fmpy's field names with each array split into the master's element columns, in fmpy's order.
        out = []
        for n in ref.dtype.names:
            shape = ref.dtype[n].shape
            out += [n] if not shape else [f"{n}[{','.join(str(i + 1) for i in idx)}]" for idx in np.ndindex(*shape)]
        return out
    order = {}
    for path in (alltypes, fmi2_mixed):
        ours, ref = gos_fmi.simulate(path, stop_time=0.2), fmpy.simulate_fmu(path, stop_time=0.2)
        order[path] = [list(ours.dtype.names), flat_names(ref)]
    ours, ref = gos_fmi.simulate(alltypes), fmpy.simulate_fmu(alltypes)
    hooked = {}
    def finished(time, recorder):
        hooked["r"] = recorder.result()
        return True
    gos_fmi.simulate(alltypes, step_finished=finished)
    f32 = [ours["y_Float32"].dtype.str, ref["y_Float32"].dtype.str, hooked["r"]["y_Float32"].dtype.str,
           ours["y_Float32"].tobytes() == ref["y_Float32"].tobytes() == hooked["r"]["y_Float32"].tobytes()]
    # Int64 and UInt64 input columns beyond 2**53 (float64 would round 2**62 + 1 to 2**62).
    big = 2**62 + 1
    signals = np.array([(0.0, big, 2**64 - 1), (0.5, -big, 2**63 + 1)],
                       dtype=[("time", np.float64), ("u_Int64", np.int64), ("u_UInt64", np.uint64)])
    starts = {"p_Int64": 3, "p_UInt64": 0}
    ours_in = gos_fmi.simulate(alltypes, input=signals, start_values=starts)
    ref_in = fmpy.simulate_fmu(alltypes, input=signals, start_values=starts)
    with gos_fmi.System(alltypes, start_values={"u_Int64": big, "p_Int64": 3}) as s:
        s.initialize()
        s.step()
        mixed = s.get_values(["y_Int64", "y_UInt64", "y_Boolean", "y_Float32"])
        reals = s.get_values(["y_Float64", "y_Float32"])
        one = [s.get("y_Int64"), s.get("y_Float32")]
    print(json.dumps({
        "order": order, "f32": f32,
        "in": {c: [[str(x) for x in ours_in[c]], [str(x) for x in ref_in[c]]] for c in ("y_Int64", "y_UInt64")},
        "mixed": [mixed.dtype.str, [type(x).__name__ for x in mixed], str(mixed[0]), str(mixed[1])],
        "reals": [reals.dtype.str, float(reals[1]) == one[1]], "one": str(one[0])}))
"""


def test_simulate_has_fmpys_column_order_float32_and_exact_integer_inputs(venv, tmp_path):
    """`gos_fmi.simulate` lays out the columns as fmpy's `Recorder` (fmpy/simulation.py): grouped by type in the
    order Float32, Float64, Int8 ... UInt64, Boolean (FMI 3.0, AllTypes3) or Real, Integer, Boolean (FMI 2.0,
    WheeledRobot, whose description interleaves them), each group in model-description order; a Float32 column
    is float32 with fmpy's bits (FMI 3.0 section 2.4.7.4: a Float32 is a C float). Int64/UInt64 input columns
    reach the FMU exactly (fmpy's too: both equal AllTypes3's y = u + p*n, n the steps done); `System.get_values`
    of non-Real variables is an object array of exact ints and bools, of Reals float64."""
    r = json_py(venv, FMI3_EXACT_CODE, xcheck.test_fmu3("AllTypes3"), xcheck.fmu("WheeledRobot"), cwd=tmp_path)
    for path, (ours, ref) in r["order"].items():
        assert ours == ref, (path, ours, ref)
    at3 = r["order"][str(xcheck.test_fmu3("AllTypes3"))][0]
    assert at3[:3] == ["time", "y_Float32", "y_Float64"] and at3[-3:] == ["y_Enumeration", "y_UInt64", "y_Boolean"]
    assert r["f32"] == ["<f4", "<f4", "<f4", True], r["f32"]
    big, m64 = 2**62 + 1, 2**64
    for c, (ours, ref) in r["in"].items():
        assert ours == ref, (c, ours, ref)
    # The row at t = 0.1 k holds u of the step before it (the input at t = 0.5 applies from that step on).
    want_i64 = [big + 3 * n if n <= 5 else -big + 3 * n for n in range(11)]
    assert r["in"]["y_Int64"][0] == [str(x) for x in want_i64], r["in"]
    assert r["in"]["y_UInt64"][0] == [str(m64 - 1)] * 6 + [str(2**63 + 1)] * 5, r["in"]
    assert r["mixed"][:2] == ["|O", ["int", "int", "bool", "float"]], r["mixed"]
    assert r["mixed"][2] == r["one"] == str(big + 3), r
    assert r["reals"] == ["<f8", True], r
